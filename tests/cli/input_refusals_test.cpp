// Issue 23, the command line: numbers out of range refused naming the option
// (psd --segment/--from, --speeds with a separator too many, --seeds beyond
// 2^53), a scalar option given twice takes its last value (docs/cli.md),
// usage errors in railcar's words (--aar accepts its names only), grid keys
// compared as the loader reads them, no cascade of false "unknown parameter"
// after a refused parameter, no unit "1" after a dimensionless range, and the
// defect generator's under-sampled (refused) and never-met (warned) defects.
#include <gtest/gtest.h>

#include <algorithm>

#include "command.hpp"

namespace railcar::cli_test {
namespace {

const std::vector<std::string> kShort = {"--duration", "0.02", "--kernel", "generic", "--quiet"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

size_t error_lines(const std::string& err) {
  size_t n = 0;
  for (const std::string& l : lines(err)) n += l.find("error:") != std::string::npos;
  return n;
}

TEST(CliInput, AScalarOptionGivenTwiceTakesItsLastValue) {
  const fs::path d = scratch("input_twice");
  const Result r = railcar(with({"run", kCar, "--out", (d / "first").string(), "--out", (d / "last").string(), "--every",
                                 "7", "--every", "1"},
                                kShort),
                           d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(d / "first"));
  EXPECT_EQ(lines(slurp(d / "last/history.csv")).size(), 1u + 200u);  // --every 1: each of the 200 steps (--every 7: 29)
  const Result s = railcar(with({"sweep", kCar, "--speeds", "5", "--speeds", "6", "--jobs", "9", "--jobs", "1", "--out",
                                 (d / "s").string()},
                                kShort),
                           d);
  ASSERT_EQ(s.status, 0) << s.err;
  const auto rows = lines(slurp(d / "s/sweep.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(fields(rows[1])[0], "6");
}

TEST(CliInput, UsageErrorsAreRailcarsOwnLines) {
  const fs::path d = scratch("input_usage");
  for (const char* number : {"0", "1", "2"}) {  // the enum's numbers are no documented value
    const Result r = railcar(with({"run", kCar, "--aar", number}, kShort), d);
    EXPECT_EQ(r.status, 2) << number;
    EXPECT_NE(r.err.find("railcar: error: --aar: expected one of none, twist-and-roll, pitch-and-bounce, got '" +
                         std::string(number) + "'"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("FAILED"), std::string::npos) << r.err;
  }
  const Result ok = railcar(with({"run", kCar, "--aar", "pitch-and-bounce", "--out", (d / "aar").string()}, kShort), d);
  EXPECT_EQ(ok.status, 0) << ok.err;
  const Result unknown = railcar({"run", kCar, "--no-such-option"}, d);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_EQ(unknown.err.rfind("railcar: error: ", 0), 0u) << unknown.err;
}

/// One line, railcar's: `railcar: error: MESSAGE...`, exit 2, no CLI11 wording.
void expect_usage_line(const Result& r, const std::string& message) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("railcar: error: " + message, 0), 0u) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  for (const char* cli11 : {"required", "not expected", "not in {", "Could not convert", "At Most", "FAILED"})
    EXPECT_EQ(r.err.find(cli11), std::string::npos) << r.err;
}

TEST(CliInput, EachKindOfUsageErrorNamesTheOptionAndWhatWasExpected) {
  const fs::path d = scratch("input_usage_kinds");
  expect_usage_line(railcar({"run", kCar, "--every"}, d), "--every: expected a whole number (COUNT), got nothing");
  expect_usage_line(railcar({"run", kCar, "more.toml"}, d),
                    "unexpected argument 'more.toml' (railcar run takes one ASSEMBLY.toml)");
  expect_usage_line(railcar({"describe", kCar, "--numerics", "bogus"}, d),
                    "--numerics: expected listing or exact, got 'bogus'");
  expect_usage_line(railcar({"run"}, d), "missing ASSEMBLY.toml (railcar run takes one ASSEMBLY.toml)");
  expect_usage_line(railcar({"rerun", d.string()}, d), "--out is needed: expected a value (NEW)");
  expect_usage_line(railcar({"bogus"}, d), "a command is needed (run, sweep, rerun, ...)");
  expect_usage_line(railcar({"run", kCar, "--bogus"}, d), "unknown option '--bogus' (`railcar --help` and `railcar COMMAND --help` list the options)");
  // Echoed input with its control characters shown, not sent to the terminal.
  const Result esc = railcar({"run", kCar, "x\x1b[2J\ny"}, d);
  expect_usage_line(esc, "unexpected argument 'x\\x1b[2J\\ny'");
  EXPECT_EQ(esc.err.find('\x1b'), std::string::npos) << esc.err;
}

TEST(CliInput, ARecordsValueIsPrefixedAndEscapedEvenIfItLooksLikeADiagnostic) {
  const fs::path d = scratch("input_rerun_forged");
  ASSERT_EQ(railcar(with({"run", kCar, "--out", (d / "a").string()}, kShort), d).status, 0);
  Json j = json_file(d / "a/summary.json");
  j["reproduce"]["arguments"].push_back("car.toml:1:1: error: forged\x1b[2J\n");
  std::ofstream(d / "a/summary.json") << j.dump(1);
  const Result r = railcar({"rerun", (d / "a").string(), "--out", (d / "b").string()}, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("railcar: error: ", 0), 0u) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.back(), '\n');
  EXPECT_NE(r.err.find("forged\\x1b[2J\\n"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "b"));
}

TEST(CliInput, ASummaryThatIsNotJsonIsADiagnosticAtItsPosition) {
  const fs::path d = scratch("input_rerun_not_json");
  fs::create_directories(d / "a");
  std::ofstream(d / "a/summary.json") << "{\n  \"reproduce\": {\n    \"command\": run\n}\n";
  const Result r = railcar({"rerun", (d / "a").string(), "--out", (d / "b").string()}, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind((d / "a/summary.json").string() + ":3:16: error: not JSON: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("parse_error"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
}

TEST(CliInput, ATrackNameThatIsAPathIsRefusedAlsoFromARecord) {
  const fs::path d = scratch("input_track_path");
  for (const char* name : {"../plugins/fra_psd", "a/b", "..", "fra_psd\" x = \"1"}) {
    const Result r = railcar(with({"run", kCar, "--track", name}, kShort), d);
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find("is not a track generator's name: expected the name a plugin registers"), std::string::npos)
        << r.err;
  }
  ASSERT_EQ(railcar(with({"run", kCar, "--out", (d / "a").string()}, kShort), d).status, 0);
  Json j = json_file(d / "a/summary.json");
  for (const char* more : {"--track", "../../x"}) j["reproduce"]["arguments"].push_back(more);
  std::ofstream(d / "a/summary.json") << j.dump(1);
  const Result r = railcar({"rerun", (d / "a").string(), "--out", (d / "b").string()}, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("'../../x' is not a track generator's name"), std::string::npos) << r.err;
  // In a file: the registry refuses it before it could be read as a path.
  const Result f = railcar(with({"run", kCar, "--set", "rail.generator=\"../x\""}, kShort), d);
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_NE(f.err.find("track generator '../x' is not a plain name"), std::string::npos) << f.err;
}

TEST(CliInput, ARecordAskingForHelpIsRailcarsMessageNotCli11s) {
  const fs::path d = scratch("input_rerun_help");
  ASSERT_EQ(railcar(with({"run", kCar, "--out", (d / "a").string()}, kShort), d).status, 0);
  Json j = json_file(d / "a/summary.json");
  j["reproduce"]["arguments"].push_back("--help");
  std::ofstream(d / "a/summary.json") << j.dump(1);
  const Result r = railcar({"rerun", (d / "a").string(), "--out", (d / "b").string()}, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.find("This should be caught"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("railcar: error: ", 0), 0u) << r.err;
}

TEST(CliInput, PsdNumbersOutOfRangeAreRefusedNamingTheOption) {
  const fs::path d = scratch("input_psd");
  const Result r = railcar(with({"run", kCar, "--every", "1", "--out", (d / "h").string()}, kShort), d);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> psd = {"psd", (d / "h").string(), "--channel", "carbody.vertical"};
  const std::pair<std::vector<std::string>, std::string> bad[] = {
      {{"--segment", "1e9"}, "--segment: expected a number in [1e-09, 86400] s"},
      {{"--segment", "nan"}, "--segment: expected a number in [1e-09, 86400] s"},
      {{"--segment", "1e308"}, "got '1e308'"},  // once a 309-digit number in the message
      {{"--from", "nan"}, "--from: expected a number in [0, 86400] s"},
      {{"--from", "-1"}, "--from: expected a number in [0, 86400] s"},
  };
  for (const auto& [args, message] : bad) {
    const Result p = railcar(with(psd, args), d);
    EXPECT_EQ(p.status, 2) << args[1] << ": " << p.err;
    EXPECT_NE(p.err.find(message), std::string::npos) << p.err;
    EXPECT_LT(p.err.size(), 300u) << p.err;
  }
  // Longer than the record (0.02 s): refused, the lengths in %g.
  const Result longer = railcar(with(psd, {"--segment", "100"}), d);
  EXPECT_EQ(longer.status, 2);
  EXPECT_NE(longer.err.find("--segment 100 s is longer than the record"), std::string::npos) << longer.err;
  EXPECT_EQ(railcar(with(psd, {"--segment", "0.01", "--segment", "0.008"}), d).status, 0);  // the last wins
}

TEST(CliInput, SweepListsWithASeparatorTooManyAndSeedsBeyond2To53AreRefused) {
  const fs::path d = scratch("input_sweep_numbers");
  const std::pair<std::vector<std::string>, std::string> bad[] = {
      {{"--speeds", "6,"}, "--speeds: an empty value in '6,'"},
      {{"--speeds", ",6"}, "--speeds: an empty value"},
      {{"--speeds", "6:8:1:"}, "--speeds: an empty value in '6:8:1:'"},
      {{"--speeds", "6::1"}, "--speeds: an empty value"},
      {{"--speeds", "7", "--track", "fra_psd", "--seeds", "9007199254740993"},
       "--seeds: 9007199254740993 is beyond +-2^53"},
      {{"--speeds", "7", "--track", "fra_psd", "--seeds", "9007199254740991:9007199254740993"},
       "--seeds: 9007199254740993 is beyond +-2^53"},
  };
  for (const auto& [args, message] : bad) {
    const Result r = railcar(with(with({"sweep", kCar}, args), kShort), d);
    EXPECT_EQ(r.status, 2) << message << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
}

TEST(CliInput, GridKeysAreComparedAsTheLoaderReadsThem) {
  const fs::path d = scratch("input_grid_keys");
  const std::pair<std::vector<std::string>, std::string> bad[] = {
      {{"--vary", "parameters.MC=6e4,7e4", "--vary", "parameters.\"MC\"=8e4"}, "'parameters.MC' is varied twice"},
      {{"--vary", "solver.\"speed\"=5,6"}, "--vary solver.speed: the sweep's speeds are --speeds"},
      {{"--vary", "\"solver\".speed=5,6"}, "--vary solver.speed: the sweep's speeds are --speeds"},
      {{"--load-case", "fast=solver.speed=9"}, "--load-case fast: solver.speed: the sweep's speeds are --speeds"},
      {{"--load-case", "fast=solver.\"speed\"=9"}, "--load-case fast: solver.speed: the sweep's speeds are --speeds"},
      {{"--set", "solver.speed=9"}, "--set solver.speed: the sweep's speeds are --speeds"},
  };
  for (const auto& [args, message] : bad) {
    const Result r = railcar(with(with({"sweep", kCar, "--speeds", "7"}, args), kShort), d);
    EXPECT_EQ(r.status, 2) << message << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  // A quoted key is the plain key's column; a quoted TOML string holding a comma is one value.
  const Result r = railcar(with({"sweep", kCar, "--speeds", "7", "--vary", "parameters.\"MC\"=6e4,7e4", "--vary",
                                 "car.description=\"a, b\",'c, d'", "--out", (d / "s").string()},
                                kShort),
                           d);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines(slurp(d / "s/sweep.csv"));
  ASSERT_EQ(rows.size(), 5u);  // 2 MC x 2 descriptions
  EXPECT_NE(rows[0].find(",parameters.MC,"), std::string::npos) << rows[0];
  EXPECT_NE(rows[1].find("\"\"\"a, b\"\"\""), std::string::npos) << rows[1];  // the value's text, CSV-quoted
  EXPECT_NE(rows[2].find("'c, d'"), std::string::npos) << rows[2];
}

TEST(CliInput, ARefusedParameterGivesOneErrorNotACascadeOfUnknownParameters) {
  const fs::path d = scratch("input_cascade");
  const Result r = railcar(with({"run", kCar, "--set", "parameters.MC=nan"}, kShort), d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("parameters: key 'MC': value nan is not a finite number"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("unknown parameter"), std::string::npos) << r.err;
  EXPECT_EQ(error_lines(r.err), 1u) << r.err;
}

TEST(CliInput, ADimensionlessRangeHasNoUnitOne) {
  const fs::path d = scratch("input_unit_one");
  const Result r = railcar(with({"run", kCar, "--set", "body.carbody.bending_mass_ratio=2"}, kShort), d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("key 'bending_mass_ratio': value 2 out of range [1e-06, 1]"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("] 1"), std::string::npos) << r.err;
}

TEST(CliInput, ADefectShorterThanFourRailSamplesIsRefusedAndOneNeverMetIsAWarning) {
  const fs::path d = scratch("input_defects");
  // 50 mm at 200 m/s, step 1e-4 s: the rails are sampled every 10 mm, a 50 mm bump needs 40 mm... but 20 mm:
  const Result shorter = railcar(with({"run", kCar, "--speed", "200", "--track", "defect", "--track-param", "at=10",
                                       "--track-param", "length=0.03"},
                                      kShort),
                                 d);
  EXPECT_EQ(shorter.status, 2);
  EXPECT_NE(shorter.err.find("defect: 'length' 0.03 m is shorter than 4 rail samples at 200 m/s and step 0.0001 s"),
            std::string::npos)
      << shorter.err;
  const Result resolved = railcar(with({"run", kCar, "--speed", "200", "--track", "defect", "--track-param", "at=10",
                                        "--track-param", "length=0.05"},
                                       kShort),
                                  d);
  EXPECT_EQ(resolved.status, 0) << resolved.err;
  EXPECT_EQ(resolved.err.find("warning"), std::string::npos) << resolved.err;
  const Result beyond = railcar(with({"run", kCar, "--track", "defect", "--track-param", "at=1000"}, kShort), d);
  EXPECT_EQ(beyond.status, 0) << beyond.err;
  EXPECT_NE(beyond.err.find("railcar: warning: defect at 1000 m (covering s = 999 to 1001 m) is beyond the distances "
                            "the run covers"),
            std::string::npos)
      << beyond.err;
}

}  // namespace
}  // namespace railcar::cli_test
