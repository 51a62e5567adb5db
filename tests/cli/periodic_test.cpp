// railcar periodic (cli/periodic_command.cpp, docs/cli.md): bad input is
// exit status 2 with railcar's message naming what was wrong, before anything
// is computed. (A run on a shipped car takes over a minute: not in ctest yet.)
#include <gtest/gtest.h>

#include "command.hpp"

namespace railcar::cli_test {
namespace {

const std::string kCorrected = std::string(RAILCAR_ASSEMBLIES_DIR) + "/listing_car_corrected.toml";

TEST(CliPeriodic, BadInputIsExitTwoNamingTheProblem) {
  const fs::path d = scratch("periodic_bad");
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"--track", "harmonic", "--speeds", "12"}, "--speeds: expected FIRST:LAST"},
      {{"--track", "harmonic", "--speeds", "12:12"}, "the same speed"},
      {{"--track", "harmonic", "--speeds", "12:x"}, "--speeds: expected FIRST:LAST"},
      {{"--track", "harmonic", "--speeds", "0:12"}, "bounds of [solver] speed"},
      {{"--track", "harmonic", "--speeds", "4:12:1"}, "--speeds: expected FIRST:LAST"},
      {{"--speeds", "4:12"}, "--track harmonic"},  // the file's random track does not repeat
      {{"--track", "fra_psd", "--speeds", "4:12"}, "--track harmonic"},
      {{"--track", "harmonic", "--speeds", "4:12", "--points", "1"}, "--points"},
      {{"--track", "harmonic", "--speeds", "4:12", "--periods", "0"}, "--periods"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"periodic", kCorrected};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Result r = railcar(args, d);
    EXPECT_EQ(r.status, 2) << c.says << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace railcar::cli_test
