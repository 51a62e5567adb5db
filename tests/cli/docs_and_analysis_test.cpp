// The command table of docs/cli.md against `railcar --help` (every command
// documented, every documented command real), and what `modes` and
// `frequency-response` print about their linearisation and input through the
// real executable (docs/cli.md, docs/model.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <sstream>
#include <string>

#include "command.hpp"

namespace railcar::cli_test {
namespace {

/// The commands `railcar --help` lists: CLI11's "Subcommands:" block
/// ("SUBCOMMANDS:" in other CLI11 versions), one indented line per command,
/// its name the first word.
std::set<std::string> help_commands(const std::string& help) {
  std::set<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0 || line.rfind("SUBCOMMANDS:", 0) == 0) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.empty() || line[0] != ' ') break;  // the block ends at a blank or unindented line
    std::istringstream words(line);
    std::string name;
    words >> name;
    if (!name.empty()) names.insert(name);
  }
  return names;
}

/// The commands of docs/cli.md's table: rows "| `NAME ...` | what |" under "| command | what |".
std::set<std::string> documented_commands(const std::string& doc) {
  std::set<std::string> names;
  std::istringstream in(doc);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("| command | what |", 0) == 0) {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.rfind("|---", 0) == 0) continue;
    if (line.rfind("| `", 0) != 0) break;
    const size_t start = 3, end = line.find_first_of(" `", start);
    names.insert(line.substr(start, end - start));
  }
  return names;
}

TEST(CliDocs, EveryCommandOfTheHelpIsInTheCommandTableOfDocsCli) {
  const fs::path d = scratch("docs_commands");
  const Result r = railcar({"--help"}, d);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::set<std::string> help = help_commands(r.out);
  // The six of the first release and frequency-response: the parser above finds them at all.
  for (const char* c : {"run", "sweep", "describe", "plot", "equilibrium", "modes", "frequency-response"})
    EXPECT_EQ(help.count(c), 1u) << c << " not found in\n" << r.out;
  const std::set<std::string> doc = documented_commands(slurp(fs::path(RAILCAR_DOCS_DIR) / "cli.md"));
  for (const auto& c : help) EXPECT_EQ(doc.count(c), 1u) << "docs/cli.md's command table lacks '" << c << "'";
  for (const auto& c : doc) EXPECT_EQ(help.count(c), 1u) << "docs/cli.md's table has '" << c << "', not a command";
}

TEST(CliAnalysis, ModesSaysItsFrictionAndStuckiLinearisationDefaultSliding) {
  const fs::path d = scratch("modes_header");
  const std::string car = std::string(RAILCAR_ASSEMBLIES_DIR) + "/listing_car.toml";
  const Result r = railcar({"modes", car}, d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("linearisation: friction sliding (the default)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("linearisation: Stucki dampers (compression only) about v = 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("modes (friction sliding):"), std::string::npos) << r.out;
  const Result l = railcar({"modes", car, "--friction", "locked"}, d);
  ASSERT_EQ(l.status, 0) << l.err;
  EXPECT_NE(l.out.find("linearisation: friction locked"), std::string::npos) << l.out;
}

TEST(CliAnalysis, FrequencyResponseTravelsAtTheFileSpeedByDefault) {
  const fs::path d = scratch("frf_input");
  const std::string car = std::string(RAILCAR_ASSEMBLIES_DIR) + "/listing_car.toml";
  const Result r = railcar({"frequency-response", car, "--points", "3"}, d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("V = 7 m/s (the file's [solver] speed)"), std::string::npos) << r.out;  // listing_car: speed = 7.0
  EXPECT_NE(r.out.find("input: travelling"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rock-and-roll critical speed"), std::string::npos) << r.out;
  const Result c = railcar({"frequency-response", car, "--points", "3", "--input", "common", "--speed", "12"}, d);
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("V = 12 m/s\n"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("input: common"), std::string::npos) << c.out;
  const Result bad = railcar({"frequency-response", car, "--speed", "500"}, d);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--speed"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace railcar::cli_test

namespace railcar::cli_test {
namespace {

// Issue #14: gnuplot's "empty y range" warnings (a column that is the same at
// every speed) reached the terminal. plot captures gnuplot's stderr and shows
// it only when gnuplot fails.
TEST(CliPlot, GnuplotWarningsDoNotReachTheTerminal) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  const fs::path d = scratch("plot_quiet");
  fs::create_directories(d / "sweep");
  {
    std::ofstream f(d / "sweep" / "sweep.csv");
    // metrics.constant_m is the same in both rows: gnuplot warns "empty y range".
    f << "speed_m_s,metrics.roll_p2p_rad,metrics.constant_m\n6,0.01,0.5\n7,0.02,0.5\n";
  }
  const Result p = railcar({"plot", (d / "sweep").string(), "--force"}, d);
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(p.err, "");
  EXPECT_NE(p.out.find(".png"), std::string::npos) << p.out;
}

}  // namespace
}  // namespace railcar::cli_test
