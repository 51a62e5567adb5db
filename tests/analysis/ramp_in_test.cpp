// The track ramp-in (core/rail/ramp_in_rail.hpp) on hand values, and what it is
// for: a car started at rest on a rough track starts at rest on the track as it
// is at t = 0 (every rail faded to 0 there), so its first steps do not drop it
// onto the track.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/analysis/rest_start.hpp"
#include "core/rail/ramp_in_rail.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

/// Every channel at z = 0.01 m rising at 0.002 m/s, whatever t.
class ConstantRail : public RailInput {
 public:
  void update(double, bool, double* z, double* zd) override {
    for (int c = 0; c < 2; ++c) z[c] = 0.01, zd[c] = 0.002;
  }
};

TEST(RampIn, RaisedCosineOverTheDistanceTravelled) {
  // V = 5 m/s, L = 10 m: u = V t / L; at t = 1 s, u = 1/2: w = 1/2,
  // dw/dt = (V / L)(pi / 2) sin(pi / 2) = pi / 4 per second.
  RampInRail r(std::make_unique<ConstantRail>(), 2, 5.0, 10.0);
  double z[2], zd[2];
  r.update(0.0, true, z, zd);
  EXPECT_EQ(z[0], 0.0);  // w(0) = 0 exactly (cos 0 = 1)
  EXPECT_EQ(zd[0], 0.0);  // and dw/dt(0) = 0 (sin 0 = 0): no jump in the rate either
  r.update(1.0, false, z, zd);
  // Tolerances: cos(pi/2) is 6e-17, not 0; a few ulps of 0.01.
  EXPECT_NEAR(z[1], 0.005, 1e-17);
  EXPECT_NEAR(zd[1], 0.5 * 0.002 + std::numbers::pi / 4.0 * 0.01, 1e-17);
  r.update(2.0, false, z, zd);  // u = 1: past the ramp-in, the track as it is, bit for bit
  EXPECT_EQ(z[0], 0.01);
  EXPECT_EQ(zd[0], 0.002);
  EXPECT_THROW(RampInRail(std::make_unique<ConstantRail>(), 2, 5.0, 0.0), std::invalid_argument);
  EXPECT_THROW(RampInRail(std::make_unique<ConstantRail>(), 2, 0.0, 10.0), std::invalid_argument);
}

TEST(RampIn, DefaultIsTenMetresAtRestAndNoneFromTheInitialState) {
  AssemblySpec spec;
  spec.solver.start = "rest";
  EXPECT_EQ(ramp_in_distance(spec), kDefaultRampIn_m);
  spec.solver.start = "initial_state";
  EXPECT_EQ(ramp_in_distance(spec), 0.0);
  EXPECT_EQ(ramp_in_distance(spec, 3.0), 3.0);
  spec.solver.start = "rest";
  EXPECT_EQ(ramp_in_distance(spec, 0.0), 0.0);  // asked for none
}

/// Largest |qd| after `steps` steps of the listing car started at rest on the
/// listing's random track, faded in over `ramp_in` metres [m/s or rad/s].
double rate_after(double ramp_in, int steps) {
  LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "listing_car.toml");
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  r.spec.solver.numerics = "exact";
  r.spec.solver.start = "rest";
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m) << diag.text();
  const Model at_rest = model_at_start(*m, "rest");
  auto rail = make_rail_input(r.spec, at_rest, ramp_in);
  RunSettings s;
  s.step = 1e-4;
  s.duration = steps * 1e-4 + 0.5e-4;
  const RunOutput out = run(at_rest, *rail, s);
  EXPECT_EQ(out.status, RunStatus::completed) << out.reason;
  double worst = 0.0;
  for (int k = at_rest.nq; k < 2 * at_rest.nq; ++k) worst = std::max(worst, std::abs(out.y[k]));
  return worst;
}

TEST(RampIn, ARestStartOnTheRampedTrackHasNearZeroInitialAccelerations) {
  // Ten steps (1 ms). With the ramp, the rails start at 0 with rate 0 and rise
  // as (1 - cos)/2: after 1 ms at 7 m/s over 10 m, w = (pi u)^2/4 ~ 1.2e-6, so the
  // rails have moved ~1e-8 m and the rates stay ~1e-5 m/s or less (hand bound:
  // contact stiffness x 1e-8 m / wheelset mass x 1 ms ~ 1e-5). Without it the car,
  // at rest on level track, meets the rough rails at once: the rates after 1 ms
  // are the drop's, orders of magnitude larger.
  const double ramped = rate_after(10.0, 10);
  const double abrupt = rate_after(0.0, 10);
  EXPECT_LT(ramped, 1e-4);
  EXPECT_GT(abrupt, 100.0 * ramped);
}

}  // namespace
}  // namespace railcar
