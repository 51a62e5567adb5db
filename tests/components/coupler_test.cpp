// Coupler: each row (vertical [m -> N], roll [rad -> N m]) carries nothing
// inside its slack and K (d -/+ c) beyond it, continuous at the edges; the two
// rows are independent; the stable-step tangent is each row's stiffness; the
// roll row is the relative roll of the two bodies at the point. Hand numbers:
// K_V = 2e7 N/m, c_V = 3 mm, K_R = 2e6 N m/rad, c_R = 0.01 rad.
#include <gtest/gtest.h>

#include "components/connectors/connector_types.hpp"
#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double KV = 2e7, CV = 0.003, KR = 2e6, CR = 0.01;

LawOutput<2> coupler(double dv, double droll) {
  return call_law<Coupler>({KV, CV, KR, CR}, 0, {{dv, droll}, {0.0, 0.0}, 0.0});
}

TEST(Coupler, NothingInsideTheSlack) {
  for (double d : {-CV, -0.001, 0.0, 0.002, CV}) EXPECT_EQ(coupler(d, 0.0).f[0], 0.0) << d;
  for (double r : {-CR, -0.005, 0.0, 0.004, CR}) EXPECT_EQ(coupler(0.0, r).f[1], 0.0) << r;
}

TEST(Coupler, VerticalBeyondTheSlack) {
  // 5 mm: 2 mm beyond the 3 mm slack, 2e7 * 2e-3 = 4e4 N; and the mirror image.
  EXPECT_NEAR(coupler(0.005, 0.0).f[0], 4e4, 1e-7);
  EXPECT_NEAR(coupler(-0.005, 0.0).f[0], -4e4, 1e-7);
}

TEST(Coupler, RollBeyondTheSlack) {
  // 0.03 rad: 0.02 rad beyond the slack, 2e6 * 0.02 = 4e4 N m.
  EXPECT_NEAR(coupler(0.0, 0.03).f[1], 4e4, 1e-7);
  EXPECT_NEAR(coupler(0.0, -0.03).f[1], -4e4, 1e-7);
}

TEST(Coupler, RowsAreIndependentAndContinuous) {
  const LawOutput<2> o = coupler(0.004, -0.002);  // vertical beyond, roll inside
  EXPECT_NEAR(o.f[0], 2e4, 1e-7);
  EXPECT_EQ(o.f[1], 0.0);
  const double eps = 1e-9;
  EXPECT_NEAR(coupler(CV + eps, 0.0).f[0], KV * eps, 1e-9);  // 0.02 N: no jump on taking up the slack
  EXPECT_NEAR(coupler(0.0, CR + eps).f[1], KR * eps, 1e-9);
}

TEST(Coupler, TangentAndOpen) {
  double p[] = {KV, CV, KR, CR};
  EXPECT_EQ(Coupler::tangent(p, 0, 0).stiffness, KV);
  EXPECT_EQ(Coupler::tangent(p, 0, 1).stiffness, KR);
  Coupler::open(p);
  const LawOutput<2> o = Coupler::evaluate(p, 0, {{0.1, 0.1}, {0.0, 0.0}, 0.0});
  EXPECT_EQ(o.f[0], 0.0);
  EXPECT_EQ(o.f[1], 0.0);
}

TEST(Coupler, DeclaresAVerticalAndARollRow) {
  const ConnectorTypeInfo& info = connector_info(ConnectorType::coupler);
  ASSERT_EQ(info.row_axes.size(), 2u);
  EXPECT_EQ(info.row_axes[0], RowAxis::vertical);
  EXPECT_EQ(info.row_axes[1], RowAxis::roll);
  // The two-row laws without row_axes keep vertical, lateral (the centreplate).
  const ConnectorTypeInfo& cp = connector_info(ConnectorType::centreplate);
  ASSERT_EQ(cp.row_axes.size(), 2u);
  EXPECT_EQ(cp.row_axes[1], RowAxis::lateral);
}

}  // namespace
}  // namespace railcar
