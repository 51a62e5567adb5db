// Numerical failure in the run loop (core/run/run.hpp): a NaN, an infinite or a
// runaway state ends the run with status `failed`, the time, the state and the
// likely cause; the observers have every step up to the failure and none after.
#include <gtest/gtest.h>

#include <cmath>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "listing_map.hpp"
#include "tests/analysis/test_util.hpp"

namespace railcar {
namespace {

// A 1000 kg block on a 1e6 N/m spring (omega = 31.6 rad/s: RK4 is stable for
// h < 2.83 / 31.6 = 0.0894 s), plus `extra`.
std::string block_on_spring(const std::string& extra = "") {
  return R"(
[[body]]
name = "block"
type = "bolster"
position = [0.0, 0.0, 0.5]
mass = 1000.0
roll_inertia = 400.0

[[connector]]
name = "spring"
type = "linear_spring"
a = "block"
b = "ground"
point = [0.0, 0.0, 0.5]
direction = "vertical"
stiffness = 1.0e6
)" + extra;
}

struct Observed {
  std::vector<double> t_every, t_step;
  bool all_finite = true;
};

RunOutput run_observed(const Model& m, double step, double duration, Observed& seen, int every = 1) {
  FlatRail rail(m.rail_channels);
  RunSettings s;
  s.step = step;
  s.duration = duration;
  s.every = every;
  s.on_step = [&](double t, const std::vector<double>& y, const Data&) {
    seen.t_step.push_back(t);
    for (double v : y) seen.all_finite = seen.all_finite && std::isfinite(v);
  };
  return run(m, rail, s, [&](double t, const std::vector<double>&, const Data&) { seen.t_every.push_back(t); });
}

TEST(RunFailure, StepTooLargeNamesTheStateTimeAndCause) {
  const Model m = test::inline_model("run_failure", block_on_spring());
  Observed seen;
  // h omega = 0.2 x 31.6 = 6.3: |R| = 47 per step, 1 m is left within a few steps.
  const RunOutput out = run_observed(m, 0.2, 100.0, seen);
  ASSERT_EQ(out.status, RunStatus::failed);
  // The growing oscillation is in the block's vertical DOF: its position or
  // its rate is the state furthest beyond its bound (1 m, 100 m/s).
  const std::string state = state_names(m)[out.failed_state];
  EXPECT_EQ(state.rfind("block.vertical", 0), 0u) << state;
  EXPECT_NE(out.reason.find("failed at t = "), std::string::npos) << out.reason;
  EXPECT_NE(out.reason.find("state '" + state + "' "), std::string::npos) << out.reason;
  EXPECT_NE(out.reason.find("likely cause: the step 0.2 s is above the RK4 stability limit 0.0894427 s of connector "
                            "'spring' (linear_spring"),
            std::string::npos)
      << out.reason;
  EXPECT_LT(out.steps, 10);
  EXPECT_NEAR(out.t_end, 0.2 * static_cast<double>(out.steps), 1e-12);
}

TEST(RunFailure, ObserversHaveEveryStepUpToTheFailureAndNoneAfter) {
  const Model m = test::inline_model("run_failure", block_on_spring());
  Observed seen;
  const RunOutput out = run_observed(m, 0.2, 100.0, seen);
  ASSERT_EQ(out.status, RunStatus::failed);
  ASSERT_GT(out.steps, 0);
  ASSERT_EQ(seen.t_step.size(), static_cast<size_t>(out.steps));
  ASSERT_EQ(seen.t_every.size(), static_cast<size_t>(out.steps));  // every = 1
  EXPECT_EQ(seen.t_step.back(), out.t_end);
  EXPECT_TRUE(seen.all_finite);
  // The history every 3 steps: the last multiple of 3 before the failure.
  Observed every3;
  const RunOutput out3 = run_observed(m, 0.2, 100.0, every3, 3);
  EXPECT_EQ(every3.t_every.size(), static_cast<size_t>(out3.steps / 3));
}

TEST(RunFailure, RunawayWithNoRestoringForceIsNamed) {
  // A bolster that only a lateral spring holds: gravity pulls its vertical
  // DOF, which no connector resists; it leaves the 1 m bound after
  // sqrt(2 / 9.81) = 0.45 s, with a step far inside the stable range. (A body
  // that nothing connects at all is refused at load: bad_inputs/body_not_connected.toml.)
  const Model m = test::inline_model("run_failure", block_on_spring(R"(
[[body]]
name = "loose"
type = "bolster"
position = [2.0, 0.0, 0.46]
mass = 619.0
roll_inertia = 249.0

[[connector]]
name = "loose_lateral"
type = "linear_spring"
a = "loose"
b = "ground"
point = [2.0, 0.0, 0.46]
direction = "lateral"
stiffness = 1e5
)"));
  Observed seen;
  const RunOutput out = run_observed(m, 1e-3, 5.0, seen);
  ASSERT_EQ(out.status, RunStatus::failed);
  EXPECT_EQ(state_names(m)[out.failed_state], "loose.vertical");
  EXPECT_NEAR(out.t_end, std::sqrt(2.0 / 9.80665), 2e-3);  // one step of the bound crossing
  EXPECT_NE(out.reason.find("likely cause: a runaway with no restoring force: no connector or body stiffness acts on "
                            "'loose.vertical'"),
            std::string::npos)
      << out.reason;
}

TEST(RunFailure, ListingCarWithAHugeStepFailsNamingATruckState) {
  LoadResult r = load_assembly(testing::assembly_path("listing_car.toml"));
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  // 2e-3 s: 17x the Stucki dampers' limit (1.2e-4 s), twice the friction springs' (1.1e-3 s).
  auto rail = make_rail_input(r.spec.rail, *m, 7.0, 2e-3);
  RunSettings s;
  s.step = 2e-3;
  s.duration = 2.0;
  const RunOutput out = run(*m, *rail, s);
  ASSERT_EQ(out.status, RunStatus::failed);
  ASSERT_GE(out.failed_state, 0);
  const std::string state = state_names(*m)[out.failed_state];
  EXPECT_NE(out.reason.find("state '" + state + "'"), std::string::npos) << out.reason;
  EXPECT_NE(out.reason.find("likely cause: the step 0.002 s is above the RK4 stability limit 0.000120277 s of "
                            "connector 'stucki_right_lead' (stucki_damper"),
            std::string::npos)
      << out.reason;
  EXPECT_LT(out.t_end, 2.0);
}

TEST(RunFailure, ANormalRunCompletes) {
  LoadResult r = load_assembly(testing::assembly_path("listing_car.toml"));
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  auto rail = make_rail_input(r.spec.rail, *m, 7.0, 1e-4);
  RunSettings s;
  s.step = 1e-4;
  s.duration = 0.5;
  const RunOutput out = run(*m, *rail, s);
  EXPECT_EQ(out.status, RunStatus::completed);
  EXPECT_EQ(out.failed_state, -1);
  EXPECT_EQ(out.reason, "");
  EXPECT_EQ(out.steps, 5000);
}

}  // namespace
}  // namespace railcar
