// Variable-friction (load-proportional) wedge: the breakaway force follows the
// control springs, mu max(N_0 + k_c d, 0); stick, slip at that force, no
// friction once the control springs are unloaded, the integrated memory's
// clamp. Hand numbers; products of short binary fractions, hence DOUBLE_EQ
// (4 ulp) where one rounding is involved.
#include <gtest/gtest.h>

#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double KF = 1e8;    // friction spring [N/m], as the listing's KSUSFV scale
constexpr double MU = 0.4;    // vertical friction per unit control-spring force
constexpr double KC = 1e6;    // control springs [N/m]
constexpr double N0 = 2e4;    // their force at d = 0 [N]

LawOutput<1> wedge(double d, double v, double s, SliderMemory mem = SliderMemory::numerics) {
  return call_law<VariableFrictionWedge>({KF, MU, KC, N0}, static_cast<int>(mem), {{d}, {v}, s});
}

TEST(VariableFrictionWedge, BreakawayIsProportionalToTheControlSpringForce) {
  const double p[] = {KF, MU, KC, N0};
  // d = 10 mm: N = 2e4 + 1e6 * 0.01 = 3e4 N, F_C = 0.4 * 3e4 = 1.2e4 N.
  EXPECT_DOUBLE_EQ(VariableFrictionWedge::breakaway(p, 0.01), 1.2e4);
  // d = 30 mm: N = 5e4 N, F_C = 2e4 N: more load, more friction (the point of the design).
  EXPECT_DOUBLE_EQ(VariableFrictionWedge::breakaway(p, 0.03), 2e4);
  // d = -30 mm: the control springs are unloaded (N < 0): no friction at all.
  EXPECT_EQ(VariableFrictionWedge::breakaway(p, -0.03), 0.0);
}

TEST(VariableFrictionWedge, SticksBelowTheBreakawayForce) {
  // s = -d + 5e-5: trial K_F (d + s) = 1e8 * 5e-5 = 5000 N < 1.2e4 N: stuck, memory kept.
  const double d = 0.01, s = -0.01 + 5e-5;
  const LawOutput<1> o = wedge(d, 0.3, s);
  EXPECT_EQ(o.memory, s);
  EXPECT_NEAR(o.f[0], 5000.0, 1e-6);  // K_F (d + s): d + s carries the rounding of -0.01 + 5e-5
}

TEST(VariableFrictionWedge, SlipsAtTheLoadDependentForceInTheDirectionOfMotion) {
  // s = 0: trial 1e6 N > F_C: slips to sign(v) F_C.
  EXPECT_NEAR(wedge(0.01, 0.1, 0.0).f[0], 1.2e4, 1e-6);
  EXPECT_NEAR(wedge(0.01, -0.1, 0.0).f[0], -1.2e4, 1e-6);
  EXPECT_NEAR(wedge(0.03, 0.1, 0.0).f[0], 2e4, 1e-6);
}

TEST(VariableFrictionWedge, UnloadedControlSpringsGiveExactlyNoFriction) {
  // F_C = 0: the slip jumps to s = 0/K - d = -d, and K (d + s) is exactly 0.
  const LawOutput<1> o = wedge(-0.03, 0.1, 0.0);
  EXPECT_EQ(o.f[0], 0.0);
  EXPECT_EQ(o.memory, 0.03);
}

TEST(VariableFrictionWedge, IntegratedMemoryClampsToTheLoadDependentForce) {
  const LawOutput<1> up = wedge(0.01, 0.1, 0.0, SliderMemory::integrated);
  EXPECT_DOUBLE_EQ(up.f[0], 1.2e4);  // clamped to F_C(d) itself
  EXPECT_EQ(up.memory_rate, -0.1);  // sliding with the motion: ds/dt = -v
  const LawOutput<1> back = wedge(0.01, -0.1, 0.0, SliderMemory::integrated);
  EXPECT_DOUBLE_EQ(back.f[0], 1.2e4);  // unloading: sticks
  EXPECT_EQ(back.memory_rate, 0.0);
}

TEST(VariableFrictionWedge, EqualsTheConstantSliderWhenTheControlSpringsDoNotMove) {
  // k_c = 0: F_C = mu N_0 = 8000 N whatever d: the constant-friction slider of the listing.
  for (double d : {-0.02, 0.0, 0.015})
    for (double s : {0.0, -d + 1e-5, -d - 2e-4}) {
      const LawOutput<1> w = call_law<VariableFrictionWedge>({KF, MU, 0.0, N0}, 0, {{d}, {0.2}, s});
      const SliderResult r = slider_friction(KF, MU * N0, d, 0.2, s);
      EXPECT_EQ(w.f[0], r.force) << d << " " << s;
      EXPECT_EQ(w.memory, r.slip) << d << " " << s;
    }
}

}  // namespace
}  // namespace railcar
