// `railcar chapter11` end to end (docs/chapter11.md): the report's files and
// rows on a tiny regimen (a lone wheelset, half-second runs), a case that
// cannot be built a FAIL with its reason, rerun of a row's case folder, bad
// input exit 2, and the deliberately bad car failing twist and roll and hunting
// on a reduced regimen (the whole one is bench/chapter11_bench.sh).
#include <gtest/gtest.h>

#include <fstream>

#include "core/plotting/plot_data.hpp"
#include "tests/cli/command.hpp"

namespace railcar::cli_test {
namespace {

const std::string kCars = RAILCAR_ASSEMBLIES_DIR;

/// A regimen of two runs of the wheelset at 20 m/s over 10 m (one a sure pass, one a sure fail), one
/// whose track cannot be made, and one not run.
fs::path tiny_regimen(const fs::path& d) {
  const fs::path f = d / "tiny.toml";
  std::ofstream(f) << R"([regimen]
title = "tiny"
[[regime]]
name = "easy"
generator = "defect"
params.shape = "bump"
params.amplitude = { value = 0.001, source = "choice: test" }
params.length = { value = 2.0, source = "choice: test" }
params.at = { value = 4.0, source = "choice: test" }
speeds = { value = [20.0], source = "choice: test" }
distance = { value = 20.0, source = "choice: test" }
[[regime.criterion]]
name = "single-wheel L/V"
column = "derailment.single_wheel_l_v_5ft_max"
unit = "1"
pass_if = "<="
limit = { value = 100.0, source = "choice: test" }
[[regime]]
name = "hard"
generator = "defect"
params.shape = "bump"
params.amplitude = { value = 0.001, source = "unverified: test" }
params.length = { value = 2.0, source = "choice: test" }
params.at = { value = 4.0, source = "choice: test" }
speeds = { value = [20.0], source = "choice: test" }
distance = { value = 20.0, source = "choice: test" }
[[regime.criterion]]
name = "single-wheel L/V"
column = "derailment.single_wheel_l_v_5ft_max"
unit = "1"
pass_if = "<="
limit = { value = 1e-9, source = "unverified: test" }
[[regime]]
name = "broken"
generator = "measured"
params.file = "no_such_track.csv"
speeds = { value = [20.0], source = "choice: test" }
distance = { value = 20.0, source = "choice: test" }
[[regime.criterion]]
name = "single-wheel L/V"
column = "derailment.single_wheel_l_v_5ft_max"
pass_if = "<="
limit = { value = 100.0, source = "choice: test" }
[[regime]]
name = "spiral"
not_run = "needs spirals"
)";
  return f;
}

TEST(CliChapter11, TheReportHasARowPerRegimeLoadAndSpeedAndEveryIncompleteCaseFails) {
  const fs::path d = scratch("chapter11_tiny");
  const Result r = railcar({"chapter11", kCars + "/wheelset_aar1b.toml", "--regimen", tiny_regimen(d).string(), "--quiet",
                            "--jobs", "2", "--out", (d / "o").string()},
                           d);
  ASSERT_EQ(r.status, 3) << r.err << r.out;  // the regimen fails
  const CsvTable t = parse_csv(slurp(d / "o" / "chapter11.csv"));
  // Each case that ran has its criterion's line and the wheel climb's (the profile law has a flange:
  // docs/chapter11.md "Wheel climb"), here 0 m; a regime not built or not run one line.
  ASSERT_EQ(t.rows.size(), 6u) << slurp(d / "o" / "chapter11.csv");
  auto cell = [&](size_t row, const std::string& col) {
    for (size_t i = 0; i < t.header.size(); ++i)
      if (t.header[i] == col) return t.rows[row][i];
    return std::string("?");
  };
  EXPECT_EQ(cell(0, "regime"), "easy");
  EXPECT_EQ(cell(0, "pass"), "1");
  EXPECT_EQ(cell(0, "limit_verified"), "1");
  EXPECT_EQ(cell(1, "regime"), "easy");
  EXPECT_EQ(cell(1, "criterion"), "wheel climb: distance past the contact table");
  EXPECT_EQ(cell(1, "worst"), "0");
  EXPECT_EQ(cell(1, "pass"), "1");
  EXPECT_EQ(cell(1, "row_pass"), "1");
  EXPECT_EQ(cell(2, "regime"), "hard");
  EXPECT_EQ(cell(2, "pass"), "0");
  EXPECT_EQ(cell(2, "limit_verified"), "0");
  EXPECT_EQ(cell(4, "regime"), "broken");
  EXPECT_EQ(cell(4, "pass"), "0");
  EXPECT_NE(cell(4, "reason").find("not built"), std::string::npos) << cell(4, "reason");
  EXPECT_EQ(cell(5, "reason"), "not run: needs spirals");
  const Json j = json_file(d / "o" / "chapter11.json");
  EXPECT_FALSE(j["pass"].get<bool>());
  ASSERT_EQ(j["rows"].size(), 4u);
  EXPECT_TRUE(j["rows"][0]["pass"].get<bool>());
  EXPECT_EQ(j["rows"][0]["criteria"][0]["limit_source"], "choice: test");
  EXPECT_NE(r.out.find("UNVERIFIED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("regimen: FAIL"), std::string::npos) << r.out;
  // Any row reruns from its case folder, bit for bit.
  const std::string folder = j["rows"][0]["case_folder"];
  const Result again = railcar({"rerun", (d / "o" / folder).string(), "--out", (d / "again").string(), "--quiet"}, d);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(d / "again" / "ymax.csv"), slurp(d / "o" / folder / "ymax.csv"));
}

TEST(CliChapter11, BadInputExitsTwoNamingTheOption) {
  const fs::path d = scratch("chapter11_bad");
  const std::string car = kCars + "/wheelset_aar1b.toml";
  Result r = railcar({"chapter11", car, "--regimes", "hunting,wobble", "--out", (d / "o").string()}, d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("railcar: error: --regimes: unknown regime 'wobble' (the regimen's: hunting, "), std::string::npos) << r.err;
  r = railcar({"chapter11", car, "--loads", "heavy", "--out", (d / "o").string()}, d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("railcar: error: --loads: unknown load 'heavy' (expected empty and/or loaded"), std::string::npos) << r.err;
  r = railcar({"chapter11", car, "--loads", "empty", "--out", (d / "o").string()}, d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("railcar: error: --loads: 'empty' needs --empty FILE"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o"));  // nothing written
}

TEST(CliChapter11, TheBadCarFailsTwistAndRollAndHunting) {
  const fs::path d = scratch("chapter11_badcar");
  // The regimen's twist and roll and hunting, reduced to one speed each and shorter runs. Hunting at
  // 31.3 m/s, the regimen's top speed: since the creep forces act in each contact's plane (2026-12-25)
  // the bad car hunts there (truck frame 0.86 g r.m.s. after the kink, 250 m) and not at 26.8 m/s
  // (0.021 g), where it did before (0.80 g; at 31.3 m/s then 0.023 g): docs/chapter11.md.
  const fs::path f = d / "reduced.toml";
  std::ofstream(f) << R"([[regime]]
name = "twist_and_roll"
generator = "harmonic"
aar = "twist-and-roll"
params.input = "twist_roll"
params.amplitude = { value = 0.01905, source = "unverified: as the shipped regimen" }
params.cycles = { value = 6, source = "choice: reduced" }
params.lead_in = { value = 10.0, source = "choice: reduced" }
speeds = { value = [4.4704], source = "unverified: as the shipped regimen" }
distance = { value = 90.0, source = "choice: reduced" }
[[regime.criterion]]
name = "carbody roll peak-to-peak"
column = "metrics.roll_p2p_deg"
pass_if = "<="
limit = { value = 6.0, source = "unverified: as the shipped regimen" }
[[regime]]
name = "hunting"
generator = "defect"
params.shape = "kink"
params.amplitude = { value = 0.005, source = "choice: as the shipped regimen" }
params.length = { value = 6.0, source = "choice" }
params.at = { value = 20.0, source = "choice" }
speeds = { value = [31.2928], source = "unverified: as the shipped regimen" }
distance = { value = 250.0, source = "choice: reduced" }
[[regime.criterion]]
name = "carbody lateral acceleration peak-to-peak"
column = "lateral.carbody.lateral_acceleration_p2p_m_s2"
pass_if = "<="
limit = { value = 14.709975, source = "unverified: as the shipped regimen" }
[[regime.criterion]]
name = "truck-frame 213.333"
column = "lateral.sideframe_*.cfr213_333_rms_max_g"
pass_if = "<="
limit = { value = 0.4, source = "49 CFR 213.333 note 4" }
)";
  const Result bad = railcar({"chapter11", kCars + "/chapter11/bad_hopper.toml", "--regimen", f.string(), "--quiet",
                              "--jobs", "2", "--out", (d / "bad").string()},
                             d);
  ASSERT_EQ(bad.status, 3) << bad.err << bad.out;
  const Json j = json_file(d / "bad" / "chapter11.json");
  ASSERT_EQ(j["rows"].size(), 2u);
  for (const Json& row : j["rows"]) {
    EXPECT_EQ(row["status"], "completed") << row.dump();
    EXPECT_FALSE(row["pass"].get<bool>()) << row.dump();
  }
}


// The empty hopper's yaw-and-sway case at 31.3 m/s (docs/chapter11.md, "The empty hopper's yaw-and-sway
// runaway"): its lead wheelset flanges on the alignment and climbs over the rail; the run fails (exit 3)
// at 0.52 s with a derailment as its cause, not "nothing holds" the wheelset. The first 0.6 s only, on the
// generic kernel (no kernel to compile).
TEST(CliChapter11, TheEmptyHoppersYawAndSwayRunawayIsADerailment) {
  const fs::path d = scratch("chapter11_derailment");
  const Result r = railcar({"run", kCars + "/hopper_3d_empty.toml", "--speed", "31.2928", "--duration", "0.6",
                            "--kernel", "generic", "--track", "measured", "--track-param", "alignment_column=align",
                            "--track-param", "file=" + kCars + "/chapter11/yaw_and_sway_alignment.csv", "--quiet",
                            "--out", (d / "o").string()},
                           d);
  ASSERT_EQ(r.status, 3) << r.err << r.out;
  const std::string reason = json_file(d / "o" / "summary.json")["reason"].get<std::string>();
  EXPECT_NE(reason.find("state 'wheelset_front_lead.lateral' moved"), std::string::npos) << reason;
  EXPECT_NE(reason.find("likely cause: a derailment in the model"), std::string::npos) << reason;
  EXPECT_EQ(reason.find("nothing holds"), std::string::npos) << reason;
}

}  // namespace
}  // namespace railcar::cli_test
