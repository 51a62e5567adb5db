// The acceleration probe (core/run/acceleration.hpp) is the k1 of the next RK4
// step, bit for bit, and probing leaves the run's own trajectory unchanged, under
// both numerics (listing: the lagged mass terms and memories committed at every
// evaluation, which the probe must not touch).
#include <gtest/gtest.h>

#include <memory>

#include "core/integrator/rk4.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/acceleration.hpp"
#include "metrics_test_util.hpp"

namespace railcar {
namespace {

void check(const std::string& car) {
  LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / car);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  const std::optional<Model> built = assemble(r.spec, diag);
  ASSERT_TRUE(built) << diag.text();
  const Model& m = *built;
  const int n = 2 * m.nq;
  auto rail_a = make_rail_input(r.spec, m), rail_b = make_rail_input(r.spec, m);
  Data da(m), db(m);
  Rk4 a(n), b(n);
  std::vector<double> ya = initial_state(m), yb = ya;
  double ta = 0, tb = 0;
  AccelerationProbe probe;
  for (int step = 0; step < 3000; ++step) {
    std::vector<double> ydot;
    if (step > 0 && step % 7 == 0) ydot = probe(m, da, ya);
    a.step(m, da, *rail_a, ta, ya.data(), 1e-4, step == 0);
    b.step(m, db, *rail_b, tb, yb.data(), 1e-4, step == 0);
    if (!ydot.empty()) {
      for (int i = 0; i < n; ++i) ASSERT_EQ(ydot[i], a.k1[i]) << "state " << i << " at step " << step;
    }
  }
  for (int i = 0; i < n; ++i) EXPECT_EQ(ya[i], yb[i]) << "probing changed state " << i;
}

// listing_car.toml: listing numerics; listing_car_corrected.toml: listing numerics
// with the wedges' memories integrated with the state; six_axle_car.toml: exact
// numerics, the sliders' trial memories committed after each step.
TEST(AccelerationProbe, IsTheNextRk4StageOneAndLeavesTheRunAloneListingNumerics) { check("listing_car.toml"); }
TEST(AccelerationProbe, IsTheNextRk4StageOneAndLeavesTheRunAloneIntegratedMemories) {
  check("listing_car_corrected.toml");
}
TEST(AccelerationProbe, IsTheNextRk4StageOneAndLeavesTheRunAloneExactNumerics) { check("six_axle_car.toml"); }

}  // namespace
}  // namespace railcar
