// The run loop's per-step passes (core/run/run.cpp): YMAX/TMAX, which skips
// its update on the steps where no state reaches its YMAX, and the bounds
// check, which compares bit patterns. Both are checked against the plain
// definitions evaluated on every step through the observer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "listing_map.hpp"

namespace railcar {
namespace {

struct ListingCar {
  AssemblySpec spec;
  Model model;
};

ListingCar listing_car() {
  LoadResult r = load_assembly(testing::assembly_path("listing_car.toml"));
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m) << diag.text();
  return {r.spec, m ? *m : Model{}};
}

// 0.05 s of run (a)'s car on its own rails at 7 m/s, H = 1e-4.
RunSettings short_run() {
  RunSettings s;
  s.step = 1e-4;
  s.duration = 0.05;
  return s;
}
RunOutput run_on_its_rails(const ListingCar& car, const RunSettings& s) {
  auto rail = make_rail_input(car.spec.rail, car.model, 7.0, s.step);
  return run(car.model, *rail, s);
}

TEST(RunStepChecks, YmaxAndTmaxEqualTheListingsDefinitionOnEveryStep) {
  // 2 s of run (a)'s car and rails: some state sets a new maximum on every
  // step of the Y0 start-up transient and on fewer later, so both paths of
  // the YMAX pass (update, skip) run. The listing's MAIN: after each step, for
  // every state, if |y - y0| >= |YMAX| then YMAX = y - y0, TMAX = t. Exact
  // equality: the same comparisons on the same doubles.
  const ListingCar car = listing_car();
  const Model& m = car.model;
  auto rail = make_rail_input(car.spec.rail, m, 7.0, 1e-4);
  const std::vector<double> y0 = initial_state(m);
  const int n = 2 * m.nq;
  std::vector<double> ymax(n, 0.0), tmax(n, 0.0);
  int steps_with_a_new_max = 0, steps = 0;
  RunSettings s;
  s.step = 1e-4;
  s.duration = 2.0;
  s.on_step = [&](double t, const std::vector<double>& y, const Data&) {
    bool any = false;
    for (int i = 0; i < n; ++i)
      if (std::abs(y[i] - y0[i]) >= std::abs(ymax[i])) ymax[i] = y[i] - y0[i], tmax[i] = t, any = true;
    steps_with_a_new_max += any;
    ++steps;
  };
  const RunOutput out = run(m, *rail, s);
  ASSERT_EQ(out.status, RunStatus::completed);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(out.ymax[i], ymax[i]) << "state " << i;
    EXPECT_EQ(out.tmax[i], tmax[i]) << "state " << i;
  }
  // Both paths ran (else the test would not check the skip).
  EXPECT_GT(steps_with_a_new_max, 0);
  EXPECT_LT(steps_with_a_new_max, steps);
  std::printf("[ ymax     ] %d of %d steps set a new maximum\n", steps_with_a_new_max, steps);
}

// The bounds check fails a run on the first step where some |y - y0| exceeds
// its bound: with the bound set just below the largest deviation a run
// reaches, it fails at the step where that deviation first exceeds it, and with
// the bound at exactly that deviation it completes (the bound itself is
// within, `<=`).
TEST(RunStepChecks, TheBoundIsInclusiveAndTheFirstStepBeyondItFails) {
  const ListingCar car = listing_car();
  const Model& m = car.model;
  RunSettings s = short_run();
  const RunOutput free_run = run_on_its_rails(car, s);
  ASSERT_EQ(free_run.status, RunStatus::completed);
  // The largest displacement deviation of the free run and its state.
  int worst = 0;
  for (int i = 0; i < m.nq; ++i)
    if (std::abs(free_run.ymax[i]) > std::abs(free_run.ymax[worst])) worst = i;
  const double reach = std::abs(free_run.ymax[worst]);
  ASSERT_GT(reach, 0.0);

  s.max_displacement = reach;  // exactly the largest |y - y0|: within
  EXPECT_EQ(run_on_its_rails(car, s).status, RunStatus::completed);

  s.max_displacement = std::nextafter(reach, 0.0);  // one ulp below: fails where it is reached
  const RunOutput failed = run_on_its_rails(car, s);
  ASSERT_EQ(failed.status, RunStatus::failed);
  EXPECT_EQ(failed.failed_state, worst);
  // t_end is the last completed step, one before the first step beyond the
  // bound; the free run's TMAX of that state is its first time at the reach
  // (no later step ties it exactly here, else TMAX would be the later one).
  EXPECT_NEAR(failed.t_end + s.step, free_run.tmax[worst], 1e-12);
  EXPECT_NE(failed.reason.find("moved"), std::string::npos) << failed.reason;
}

TEST(RunStepChecks, ARateBeyondItsBoundFailsTheRunNamingTheRate) {
  const ListingCar car = listing_car();
  RunSettings s = short_run();
  s.max_rate = 1e-3;  // m/s or rad/s: the start-up transient is far faster
  const RunOutput out = run_on_its_rails(car, s);
  ASSERT_EQ(out.status, RunStatus::failed);
  EXPECT_GE(out.failed_state, car.model.nq);  // a rate
  EXPECT_NE(out.reason.find(".rate' reached"), std::string::npos) << out.reason;
  EXPECT_NE(out.reason.find("(bound |rate| <= 0.001)"), std::string::npos) << out.reason;
}

}  // namespace
}  // namespace railcar
