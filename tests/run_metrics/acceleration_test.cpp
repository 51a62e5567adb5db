// The acceleration probe (core/run/acceleration.hpp) is the k1 of the next RK4
// step, bit for bit, and probing leaves the run's own trajectory unchanged, under
// both numerics (listing: the lagged mass terms and memories committed at every
// evaluation, which the probe must not touch).
#include <gtest/gtest.h>

#include <memory>

#include "core/integrator/rk4.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/acceleration.hpp"
#include "metrics_test_util.hpp"

namespace railcar {
namespace {

void check(const std::string& car, bool compiled = false) {
  LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / car);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  std::optional<Model> built = assemble(r.spec, diag);
  ASSERT_TRUE(built) << diag.text();
  if (compiled) {
    std::string why;
    ASSERT_TRUE(attach_compiled_kernel(*built, &why)) << why;
  }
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
// The compiled kernel: the probe's copy of the run's Data keeps its binding
// from sample to sample (rebind_after_copy), its pointers still its own.
TEST(AccelerationProbe, IsTheNextRk4StageOneAndLeavesTheRunAloneCompiledKernel) {
  check("listing_car.toml", true);
  check("six_axle_car.toml", true);
}

// One probe on two models of one layout (one compiled kernel) that differ in
// a value: the binding of the first is not kept for the second, so each
// sample is its own model's derivative (a fresh probe's), bit for bit.
TEST(AccelerationProbe, AProbeMovedToAnotherModelBindsItsOwnConstants) {
  LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "listing_car.toml");
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  LoadOptions heavier;
  heavier.sets = {"parameters.MC=95000.0"};
  LoadResult r2 = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "listing_car.toml", heavier);
  ASSERT_TRUE(r2.ok()) << r2.diagnostics.text();
  Diagnostics diag;
  std::optional<Model> a = assemble(r.spec, diag), b = assemble(r2.spec, diag);
  ASSERT_TRUE(a && b) << diag.text();
  std::string why;
  ASSERT_TRUE(attach_compiled_kernel(*a, &why)) << why;
  // One layout: one kernel, the values read from each model; shared, so that
  // only the model tells the two bindings apart.
  b->compiled_kernel = a->compiled_kernel;
  const Data da(*a), db(*b);
  const std::vector<double> y = initial_state(*a);
  AccelerationProbe shared;
  for (int round = 0; round < 3; ++round)
    for (const Model* m : {&*a, &*b}) {
      AccelerationProbe fresh;
      const std::vector<double> want = fresh(*m, m == &*a ? da : db, y);
      const std::vector<double>& got = shared(*m, m == &*a ? da : db, y);
      for (size_t i = 0; i < want.size(); ++i)
        ASSERT_EQ(got[i], want[i]) << "state " << i << (m == &*a ? " of the first model" : " of the second");
    }
  AccelerationProbe fresh;
  EXPECT_NE(fresh(*a, da, y), AccelerationProbe()(*b, db, y));  // the value changes the derivative
}

}  // namespace
}  // namespace railcar
