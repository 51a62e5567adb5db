// Articulation (shared centre bowl): the vertical row carries compression only,
// the lateral row acts beyond the bowl's radial clearance and only while the
// end is seated; continuous at the clearance's edges; the stable-step tangent
// is each row's stiffness. Hand numbers: K_V = 1e8 N/m, K_L = 5e8 N/m, c = 3 mm.
#include <gtest/gtest.h>

#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double KV = 1e8, KL = 5e8, C = 0.003;

LawOutput<2> bowl(double dv, double dl, double c = C) {
  return call_law<Articulation>({KV, KL, c}, 0, {{dv, dl}, {0.0, 0.0}, 0.0});
}

TEST(Articulation, VerticalCarriesCompressionOnly) {
  // 1 mm into the bowl: 1e8 * 1e-3 = 1e5 N (both factors round; the product to 1 ulp).
  EXPECT_NEAR(bowl(0.001, 0.0).f[0], 1e5, 1e-9);
  EXPECT_EQ(bowl(0.0, 0.0).f[0], 0.0);
  EXPECT_EQ(bowl(-0.002, 0.0).f[0], 0.0);  // lifted out of the bowl
}

TEST(Articulation, LateralActsBeyondTheClearanceOnly) {
  for (double dl : {-C, -0.001, 0.0, 0.002, C}) EXPECT_EQ(bowl(0.001, dl).f[1], 0.0) << dl;
  // 5 mm: 2 mm beyond the 3 mm clearance, 5e8 * 2e-3 = 1e6 N, and the mirror image.
  EXPECT_NEAR(bowl(0.001, 0.005).f[1], 1e6, 1e-6);
  EXPECT_NEAR(bowl(0.001, -0.005).f[1], -1e6, 1e-6);
}

TEST(Articulation, LateralIsContinuousAtTheClearanceEdge) {
  const double eps = 1e-9;
  EXPECT_EQ(bowl(0.001, C).f[1], 0.0);
  EXPECT_NEAR(bowl(0.001, C + eps).f[1], KL * eps, 1e-6);  // 0.5 N: no jump on touching
}

TEST(Articulation, LiftedEndCarriesNoLateralForce) {
  EXPECT_EQ(bowl(-0.001, 0.01).f[1], 0.0);
  EXPECT_EQ(bowl(0.0, -0.01).f[1], 0.0);
}

TEST(Articulation, SlacklessConnectorIsALinearLateralSpring) {
  EXPECT_NEAR(bowl(0.001, 0.002, 0.0).f[1], 1e6, 1e-6);
  EXPECT_NEAR(bowl(0.001, -0.002, 0.0).f[1], -1e6, 1e-6);
}

TEST(Articulation, TangentIsEachRowsStiffness) {
  const double p[] = {KV, KL, C};
  EXPECT_EQ(Articulation::tangent(p, 0, 0).stiffness, KV);
  EXPECT_EQ(Articulation::tangent(p, 0, 1).stiffness, KL);
}

TEST(Articulation, RestGapsAndOpen) {
  double p[] = {KV, KL, C};
  const LawGap seated = Articulation::rest_gap(p, 0, 0, 0.001, 1e5);
  EXPECT_TRUE(seated.gap_element && seated.in_contact);
  EXPECT_FALSE(Articulation::rest_gap(p, 0, 0, -0.001, 0.0).in_contact);
  const LawGap floating = Articulation::rest_gap(p, 0, 1, 0.001, 0.0);  // 2 mm of clearance left
  EXPECT_NEAR(floating.clearance, 0.002, 1e-15);
  EXPECT_FALSE(floating.in_contact);
  Articulation::open(p);
  const LawOutput<2> o = Articulation::evaluate(p, 0, {{0.01, 0.01}, {0.0, 0.0}, 0.0});
  EXPECT_EQ(o.f[0], 0.0);
  EXPECT_EQ(o.f[1], 0.0);
}

}  // namespace
}  // namespace railcar
