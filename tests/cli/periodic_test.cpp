// railcar periodic (cli/periodic_command.cpp, docs/cli.md): bad input is
// exit status 2 with railcar's message naming what was wrong, before anything
// is computed; and one speed of the corrected car on 12.7 mm twist_roll joints
// against the time-domain stepped sweep of --check (about 7 s of CPU: the one car check).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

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
      {{"--track", "harmonic", "--speeds", "4:12", "--stability-every", "0"}, "--stability-every"},
      {{"--track", "harmonic", "--speeds", "4:12", "--shooting", "picard"}, "--shooting"},
      {{"--track", "harmonic", "--speeds", "4:12", "--arclength-scale", "balanced"}, "--arclength-scale"},
      {{"--track", "harmonic", "--speeds", "4:12", "--tangent", "chord"}, "--tangent"},
      {{"--track", "harmonic", "--speeds", "4:12", "--differences", "backward"}, "--differences"},
      {{"--track", "harmonic", "--speeds", "4:12", "--lanes", "3"}, "--lanes"},
      {{"--track", "harmonic", "--speeds", "4:12", "--predictor-periods", "-1"}, "--predictor-periods"},
      {{"--track", "harmonic", "--speeds", "4:12", "--block", "0"}, "--block"},
      {{"--track", "harmonic", "--speeds", "4:12", "--block", "4", "--shooting", "newton-picard"}, "--block 4"},
      {{"--track", "harmonic", "--speeds", "4:12", "--plot"}, "--plot: needs --out"},
      {{"--track", "harmonic", "--speeds", "4:12", "--check-settle", "5"}, "only with --check"},
      {{"--track", "harmonic", "--speeds", "4:12", "--check", "--check-measure", "0"}, "--check-measure"},
      {{"--track", "harmonic", "--speeds", "4:12", "--classify-start", "carried"}, "only with --classify"},
      {{"--track", "harmonic", "--speeds", "4:12", "--classify", "--classify-start", "sideways"}, "--classify-start"},
      {{"--track", "harmonic", "--speeds", "4:12", "--classify", "--check"}, "not with --check or --plot"},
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

// At 12.5 m/s on 12.7 mm twist_roll joints all four wedges of the corrected
// car stick all period: shooting holds their memories (docs/periodic.md, "Held
// memories") and lands on the response the stepped sweep settles on (20 s
// settle): roll p-p within 2 % (issue 27's branch-point tolerance; found: the
// same to the fourth digit, 2.2817 deg). The finite differences put a
// multiplier far outside the unit circle there (3.9), though the sweep
// settles: the verdict is checked by perturbations ("Stability near
// stick-slip"), which do not grow, and the point is stable. The second
// point, 12.51 m/s, is the sequential shooting's, here by Newton-Picard
// (--shooting newton-picard, docs/periodic.md "Newton-Picard shooting"): it
// too is stable and within 2 % of the sweep's roll p-p at its speed (at no
// cost beyond the Newton run this test made before).
TEST(CliPeriodic, TheCorrectedCarHoldsItsStuckWedgesAndMatchesTheSweepAtOneSpeed) {
  const fs::path d = scratch("periodic_car");
  const std::vector<std::string> track = {"--track", "harmonic", "--track-param", "input=twist_roll",
                                          "--track-param", "amplitude=0.0127"};
  // --check: the stepped sweep up and down over the same two speeds, 20 s settle, in the same command.
  std::vector<std::string> a = {"periodic", kCorrected, "--speeds", "12.5:12.51", "--points", "2",
                                "--settle-periods", "5", "--check", "--check-settle", "20", "--check-measure", "5",
                                "--shooting", "newton-picard", "--out", (d / "p").string()};
  if (have_gnuplot()) a.push_back("--plot");
  a.insert(a.end(), track.begin(), track.end());
  const Result p = railcar(a, d);
  ASSERT_EQ(p.status, 0) << p.out << p.err;
  EXPECT_NE(p.out.find("check: sweep up: peak at"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("check: peak speed down"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("sequential shooting by newton-picard"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("then sequential shooting"), std::string::npos) << p.out;  // 12.51 m/s is Newton-Picard's
  if (have_gnuplot()) {
    EXPECT_TRUE(fs::exists(d / "p" / "periodic.png")) << p.out << p.err;
  }

  const std::vector<std::string> prows = lines(slurp(d / "p" / "periodic.csv"));
  ASSERT_GE(prows.size(), 2u);
  const std::vector<std::string> ph = names(fields(prows[0]));
  const std::vector<std::string> first = fields(prows[1]);
  auto pcol = [&](const std::string& name) {
    const auto it = std::find(ph.begin(), ph.end(), name);
    EXPECT_NE(it, ph.end()) << name;
    return it == ph.end() ? std::string() : first[static_cast<size_t>(it - ph.begin())];
  };
  EXPECT_EQ(std::stod(pcol("speed")), 12.5);
  EXPECT_EQ(std::stod(pcol("stability_speed")), 12.5);  // judged at its own speed (--stability-every 1)
  EXPECT_EQ(pcol("held_memories"), "4");
  EXPECT_EQ(pcol("stable"), "1");
  EXPECT_GT(std::stod(pcol("max_multiplier")), 1.5);  // the differences' verdict alone: unstable
  ASSERT_FALSE(pcol("perturbation_growth").empty());   // so it was checked
  EXPECT_LE(std::stod(pcol("perturbation_growth")), 1.001);
  const double roll_periodic = std::stod(pcol("roll_p2p"));

  // The sweep's file: 12.5 and 12.51 m/s up, then 12.51 and 12.5 down; the first row is 12.5 m/s up.
  const std::vector<std::string> srows = lines(slurp(d / "p" / "stepped-sweep.csv"));
  ASSERT_EQ(srows.size(), 5u);
  const std::vector<std::string> sh = names(fields(srows[0]));
  const auto it = std::find(sh.begin(), sh.end(), "roll_p2p");
  ASSERT_NE(it, sh.end());
  EXPECT_EQ(fields(srows[1])[0], "up");
  EXPECT_EQ(fields(srows[4])[0], "down");
  EXPECT_EQ(std::stod(fields(srows[1])[1]), 12.5);
  const double roll_sweep = std::stod(fields(srows[1])[static_cast<size_t>(it - sh.begin())]);
  EXPECT_NEAR(roll_periodic, roll_sweep, 0.02 * roll_sweep);

  // 12.51 m/s: the Newton-Picard point against the sweep's (up) at its speed.
  ASSERT_EQ(prows.size(), 3u);
  const std::vector<std::string> second = fields(prows[2]);
  const size_t roll_col = static_cast<size_t>(std::find(ph.begin(), ph.end(), "roll_p2p") - ph.begin());
  const size_t stable_col = static_cast<size_t>(std::find(ph.begin(), ph.end(), "stable") - ph.begin());
  ASSERT_LT(roll_col, second.size());
  ASSERT_LT(stable_col, second.size());
  EXPECT_EQ(second[stable_col], "1");
  EXPECT_EQ(std::stod(fields(srows[2])[1]), 12.51);
  const double roll_sweep2 = std::stod(fields(srows[2])[static_cast<size_t>(it - sh.begin())]);
  EXPECT_NEAR(std::stod(second[roll_col]), roll_sweep2, 0.02 * roll_sweep2);
}

// Block shooting in speed (--block, docs/periodic.md "Block shooting") through
// the command's speed loop: the corrected car on 12.7 mm joints, 12.5-12.53
// m/s in 4 points (stability judged at the last), one speed at a time and with
// --block 2. The first two points are the start and one sequential point (a
// block needs a secant through two orbits), so the block takes the last two,
// and the command says so. Each point's roll p-p matches the sequential run's
// within 2.3e-4 deg, the continuation's own uncertainty (docs/periodic.md
// "Cost": its tolerance, 2e-3 of the scales, allows 2 urad of roll at each end
// of the peak to peak; the two paths may hold the stuck wedges' memories at
// other values, "Held memories"; found: 0 at 12.52 m/s, the block's first
// point, which starts as the sequential one does, and 1.3e-5 deg at 12.53),
// at the same speeds, with the same verdict. This checks the command's loop
// (the grid, the block's bookkeeping, the output); a lane integrated at
// another point's speed is caught by Shooting.ABlockOfFrequencies... and
// CarLanes.IntegrationsAtTheirOwnSpeeds... (here it changed the last point by
// 5e-9 deg only: the 12.52 m/s point converged first, and 12.53 then ran alone).
TEST(CliPeriodic, ABlockOfSpeedsGivesTheSequentialPointsAtTheSameSpeeds) {
  const fs::path d = scratch("periodic_block");
  std::map<std::string, std::vector<std::vector<std::string>>> runs;
  for (const std::string block : {"1", "2"}) {
    const std::vector<std::string> a = {"periodic", kCorrected, "--speeds", "12.5:12.53", "--points", "4",
                                        "--settle-periods", "5", "--stability-every", "4", "--block", block,
                                        "--track", "harmonic", "--track-param", "input=twist_roll",
                                        "--track-param", "amplitude=0.0127", "--out", (d / block).string()};
    const Result r = railcar(a, d);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.out.find("block shooting:") != std::string::npos, block == "2") << r.out;
    if (block == "2") {
      EXPECT_NE(r.out.find("gave 2 of the points"), std::string::npos) << r.out;
    }
    for (const std::string& row : lines(slurp(d / block / "periodic.csv"))) runs[block].push_back(fields(row));
  }
  ASSERT_EQ(runs["1"].size(), 5u);
  ASSERT_EQ(runs["2"].size(), 5u);
  const std::vector<std::string> h = names(runs["1"][0]);
  auto col = [&](const std::string& name) {
    const auto it = std::find(h.begin(), h.end(), name);
    EXPECT_NE(it, h.end()) << name;
    return static_cast<size_t>(it - h.begin());
  };
  const size_t speed = col("speed"), roll = col("roll_p2p"), stable = col("stable");
  for (size_t i = 1; i < 5; ++i) {
    const std::vector<std::string>& one = runs["1"][i];
    const std::vector<std::string>& two = runs["2"][i];
    ASSERT_LT(std::max({speed, roll, stable}), std::min(one.size(), two.size()));
    EXPECT_EQ(std::stod(two[speed]), std::stod(one[speed])) << i;
    EXPECT_NEAR(std::stod(two[roll]), std::stod(one[roll]), 2.3e-4) << i;
    EXPECT_EQ(two[stable], one[stable]) << i;
  }
}

}  // namespace
}  // namespace railcar::cli_test
