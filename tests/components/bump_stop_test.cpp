// Progressive bump stop: open below the gap, linear to the knee, then
// k e + h (e - e_k)^2; force and slope continuous at the knee; the stable-step
// tangent at the design travel. Hand numbers (k = 1e6 N/m, gap 10 mm, knee
// 5 mm, h = 1e9 N/m^2).
#include <gtest/gtest.h>

#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double K = 1e6, GAP = 0.01, KNEE = 0.005, H = 1e9, TRAVEL = 0.05;

double stop(double d) { return call_law<BumpStop>({K, GAP, KNEE, H, TRAVEL}, 0, {{d}, {0.0}, 0.0}).f[0]; }

TEST(BumpStop, NoForceUntilTheGapCloses) {
  for (double d : {-0.1, 0.0, 0.009, GAP}) EXPECT_EQ(stop(d), 0.0) << d;
}

TEST(BumpStop, LinearUpToTheKnee) {
  // e = 12 mm - 10 mm = 2 mm: k e = 2000 N (e carries the rounding of 0.012 - 0.01).
  EXPECT_NEAR(stop(0.012), 2000.0, 1e-9);
}

TEST(BumpStop, HardensBeyondTheKnee) {
  // e = 10 mm, e - e_k = 5 mm: 1e6 * 0.01 + 1e9 * 2.5e-5 = 1e4 + 2.5e4 = 3.5e4 N.
  EXPECT_NEAR(stop(0.02), 3.5e4, 1e-6);
  // e = 20 mm, e - e_k = 15 mm: 2e4 + 1e9 * 2.25e-4 = 2.45e5 N: the slope keeps growing.
  EXPECT_NEAR(stop(0.03), 2.45e5, 1e-5);
}

TEST(BumpStop, ForceAndSlopeAreContinuousAtTheKnee) {
  const double knee = GAP + KNEE, eps = 1e-7;
  EXPECT_NEAR(stop(knee), K * KNEE, 1e-9);
  const double below = (stop(knee) - stop(knee - eps)) / eps, above = (stop(knee + eps) - stop(knee)) / eps;
  // Beyond the knee the slope is k + 2 h (e - e_k): at e - e_k = eps it exceeds k by 2 h eps = 200 N/m.
  EXPECT_NEAR(below, K, 1e-2 * K);
  EXPECT_NEAR(above, K, 1e-2 * K);
}

TEST(BumpStop, StableStepTangentIsTheSlopeAtTheDesignTravel) {
  const double p[] = {K, GAP, KNEE, H, TRAVEL};
  // k + 2 h (0.05 - 0.005) = 1e6 + 2e9 * 0.045 = 9.1e7 N/m.
  EXPECT_NEAR(BumpStop::tangent(p, 0, 0).stiffness, 9.1e7, 1e-6);
  EXPECT_EQ(BumpStop::tangent(p, 0, 0).damping, 0.0);
}

}  // namespace
}  // namespace railcar
