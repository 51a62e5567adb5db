// Slider friction of Heller et al.: stick, slip both ways, and the return to
// stick with the slip kept from the slip phase.
#include <gtest/gtest.h>

#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double KF = 1.0e9, FC = 55000.0;  // listing KSUSFV, FRICTV

TEST(SliderFriction, SticksBelowBreakawayAndKeepsTheSlip) {
  // d + s = 2e-5 + 1e-5 = 3e-5: trial 3e4 N < 5.5e4 N -> stick, F = 3e4 N, s unchanged.
  const SliderResult r = slider_friction(KF, FC, 2e-5, 0.3, 1e-5);
  EXPECT_NEAR(r.force, 3.0e4, 1e-6);  // 1e9 * (3e-5 with one rounding of ~1e-21) -> < 1e-11 N
  EXPECT_EQ(r.slip, 1e-5);
}

TEST(SliderFriction, SlipsAtBreakawayInTheDirectionOfTheVelocity) {
  // d = 1e-3, s = 0: trial 1e6 N >= F_C -> slip. v > 0: F = +F_C, s = F_C/K - d = 5.5e-5 - 1e-3.
  const SliderResult up = slider_friction(KF, FC, 1e-3, 0.1, 0.0);
  EXPECT_NEAR(up.force, FC, 1e-6 * FC);  // K*(d + (F/K - d)) loses ~K*eps*d = 2e-10 relative
  EXPECT_DOUBLE_EQ(up.slip, 5.5e-5 - 1e-3);
  // v <= 0 (including v = 0, the listing's SIN = -1): F = -F_C.
  const SliderResult down = slider_friction(KF, FC, 1e-3, 0.0, 0.0);
  EXPECT_NEAR(down.force, -FC, 1e-6 * FC);
  EXPECT_DOUBLE_EQ(down.slip, -5.5e-5 - 1e-3);
}

TEST(SliderFriction, ReturnsToStickWhenTheMotionReverses) {
  // Slipping upward leaves s = 5.5e-5 - 1e-3 (force +F_C at d = 1e-3). Moving back by
  // 5e-5 to d = 9.5e-4: trial K*(d + s) = K*5e-6 = 5e3 N < F_C: stuck again, s kept.
  const SliderResult slip = slider_friction(KF, FC, 1e-3, 0.1, 0.0);
  const SliderResult back = slider_friction(KF, FC, 9.5e-4, -0.1, slip.slip);
  EXPECT_EQ(back.slip, slip.slip);
  EXPECT_NEAR(back.force, 5.0e3, 1e-3);  // rounding of d + s ~ 1e-19 m -> 1e-10 N
}

}  // namespace
}  // namespace railcar

namespace railcar {
namespace {

// Integrated memory (memory = integrated): force clamped to F_C, ds/dt = -v while sliding.
TEST(IntegratedSliderFriction, SticksBelowBreakawayWithZeroRate) {
  // d + s = 3e-5: K (d + s) = 3e4 N < F_C: stuck, ds/dt = 0 whatever v.
  const SliderRate r = integrated_slider_friction(KF, FC, 2e-5, 0.3, 1e-5);
  EXPECT_NEAR(r.force, 3.0e4, 1e-6);  // one rounding of d + s: < 1e-11 N
  EXPECT_EQ(r.slip_rate, 0.0);
}

TEST(IntegratedSliderFriction, SlidesWhenLoadedBeyondBreakawayAndClampsTheForce) {
  // d = 1e-4, s = 0: trial 1e5 N >= F_C and v trial > 0: sliding, F = F_C, ds/dt = -v.
  const SliderRate up = integrated_slider_friction(KF, FC, 1e-4, 0.1, 0.0);
  EXPECT_EQ(up.force, FC);
  EXPECT_EQ(up.slip_rate, -0.1);
  const SliderRate down = integrated_slider_friction(KF, FC, -1e-4, -0.2, 0.0);
  EXPECT_EQ(down.force, -FC);
  EXPECT_EQ(down.slip_rate, 0.2);
  // Exactly at the bound, still loading: sliding (the listing's test is |trial| < F_C for stick).
  const SliderRate edge = integrated_slider_friction(1.0, 2.0, 2.0, 1e-3, 0.0);
  EXPECT_EQ(edge.force, 2.0);
  EXPECT_EQ(edge.slip_rate, -1e-3);
}

TEST(IntegratedSliderFriction, UnloadingBeyondTheBoundSticksAtTheBound) {
  // Same overshoot, moving back (v trial < 0): stuck (rate 0), the force held at F_C until
  // K (d + s) falls below it.
  const SliderRate back = integrated_slider_friction(KF, FC, 1e-4, -0.1, 0.0);
  EXPECT_EQ(back.force, FC);
  EXPECT_EQ(back.slip_rate, 0.0);
  const SliderRate at_rest = integrated_slider_friction(KF, FC, 1e-4, 0.0, 0.0);  // v = 0: not sliding
  EXPECT_EQ(at_rest.slip_rate, 0.0);
}

}  // namespace
}  // namespace railcar
