// The Poincare-section classification (core/studies/periodic/poincare_section.hpp)
// on maps whose orbits are known in closed form, given to it as the "period
// map" of a PeriodicSystem: the logistic map x -> r x (1 - x), with its
// period-2 orbit at r = 3.2 (x = (r + 1 -+ sqrt((r - 3)(r + 1))) / 2r), its
// period-4 orbit at r = 3.5 (inside the period-4 window 3.4495 < r < 3.5441)
// and its chaos at r = 4 (Lyapunov exponent ln 2, the map being conjugate to
// the tent map: Ott 2002, Chaos in Dynamical Systems, 2nd ed., Cambridge,
// ch. 2), and the rotation of the plane by an irrational angle (quasi-periodic:
// no period, Lyapunov exponent 0, an isometry).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/studies/periodic/poincare_section.hpp"

namespace railcar::periodic {
namespace {

class Logistic : public PeriodicSystem {
 public:
  int dimension() const override { return 1; }
  double period(double) const override { return 1.0; }
  std::vector<double> scale() const override { return {1.0}; }
  bool advance(double r, int periods, std::vector<double>& x) override {
    for (int k = 0; k < periods; ++k) x[0] = r * x[0] * (1 - x[0]);
    return std::isfinite(x[0]);
  }
};

class Rotation : public PeriodicSystem {
 public:
  int dimension() const override { return 2; }
  double period(double) const override { return 1.0; }
  std::vector<double> scale() const override { return {1.0, 1.0}; }
  bool advance(double angle, int periods, std::vector<double>& x) override {
    for (int k = 0; k < periods; ++k) {
      const double a = std::cos(angle) * x[0] - std::sin(angle) * x[1];
      x[1] = std::sin(angle) * x[0] + std::cos(angle) * x[1];
      x[0] = a;
    }
    return true;
  }
};

/// Round-off maps: the orbits repeat to a few ulps, the separations start far below the motion.
SectionOptions map_options() {
  SectionOptions o;
  o.settle_periods = 2000;
  o.tolerance = 1e-10;     // a stable period-k orbit is reached to round-off after 2000 iterations (|mu| <= 0.8 here)
  o.lyapunov_size = 1e-9;  // far below the unit interval, far above round-off
  o.lyapunov_periods = 4000;
  return o;
}

TEST(PoincareSection, TheLogisticMapsPeriodTwoOrbitIsFoundAsPeriodTwo) {
  Logistic m;
  const double r = 3.2;
  const MotionClass c = classify_motion(m, r, {0.3}, map_options());
  ASSERT_TRUE(c.integrated);
  EXPECT_EQ(c.order, 2);
  EXPECT_EQ(c.kind, "period-2");
  EXPECT_GT(c.distance[0], 0.1);  // period one it is not: the two points are 0.31 apart
  const double lo = (r + 1 - std::sqrt((r - 3) * (r + 1))) / (2 * r), hi = (r + 1 + std::sqrt((r - 3) * (r + 1))) / (2 * r);
  EXPECT_NEAR(c.distance[0], hi - lo, 1e-12);  // d_1 is the distance between the orbit's two points
  const double x = c.last[0];
  EXPECT_LT(std::min(std::abs(x - lo), std::abs(x - hi)), 1e-12);
  EXPECT_NEAR(c.spread, hi - lo, 1e-12);
}

TEST(PoincareSection, TheLogisticMapsPeriodFourOrbitIsFoundAsPeriodFour) {
  Logistic m;
  const MotionClass c = classify_motion(m, 3.5, {0.3}, map_options());
  EXPECT_EQ(c.order, 4);
  EXPECT_GT(c.distance[1], 0.01);  // nor period two
}

TEST(PoincareSection, TheLogisticMapAtFourIsChaoticWithLyapunovExponentLnTwo) {
  Logistic m;
  const MotionClass c = classify_motion(m, 4.0, {0.3}, map_options());
  EXPECT_EQ(c.order, 0);
  EXPECT_EQ(c.kind, "chaotic");
  // ln 2 = 0.693; the estimate is a mean of 4000 samples of ln|f'| (standard
  // deviation about 0.9 under the invariant density), so 3 sigma is 0.045.
  EXPECT_NEAR(c.lyapunov, std::log(2.0), 0.045);
  ASSERT_FALSE(c.carriers.empty());
  EXPECT_EQ(c.carriers[0].name, "x[0]");
}

TEST(PoincareSection, AnIrrationalRotationIsQuasiPeriodic) {
  Rotation m;
  const double angle = 2 * std::numbers::pi * (std::sqrt(5.0) - 1) / 2;  // the golden angle: no k <= 8 comes near 2 pi
  const MotionClass c = classify_motion(m, angle, {1.0, 0.0}, map_options());
  EXPECT_EQ(c.order, 0);
  EXPECT_EQ(c.kind, "quasi-periodic");
  // An isometry: a separation keeps its Euclidean length, and the renormalised
  // max-norm ratios multiply to |R^N u|_max / |u|_max <= sqrt 2, so |lambda| <=
  // ln(sqrt 2) / N = 8.7e-5 (plus the round-off of b - a at 1e-9, about 1e-7 a
  // period): 1e-4, far inside the chaotic bound 3 ln(N) / N = 6.2e-3.
  EXPECT_LT(std::abs(c.lyapunov), 1e-4);
  // Every d_k is the chord 2 sin(k angle / 2) on the unit circle, none near 0 (the smallest, k = 5: 0.24).
  for (int k = 1; k <= 8; ++k) EXPECT_GT(c.distance[k - 1], 0.2) << k;
  EXPECT_GT(c.spread, 1.5);  // the last 16 points lie all round the unit circle (a chord of 2 at most)
  EXPECT_LE(c.spread, 2.0);
}

TEST(PoincareSection, ARationalRotationIsPeriodic) {
  Rotation m;
  const MotionClass c = classify_motion(m, 2 * std::numbers::pi * 3 / 7, {1.0, 0.0}, [] {
    SectionOptions o = map_options();
    o.tolerance = 1e-9;  // 2000 + 24 rotations accumulate round-off of about 1e-13 a step
    return o;
  }());
  EXPECT_EQ(c.order, 7);
}

}  // namespace
}  // namespace railcar::periodic
