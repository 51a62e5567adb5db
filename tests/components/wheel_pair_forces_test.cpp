// Each lateral wheel/rail law's `wheels` hook (connector_law.hpp
// WheelPairForces; docs/metrics.md "Derailment quotients") against hand values:
// - wheel_rail_creep (cone-equivalent on knife-edge rails; the per-wheel normal
//   forces derived to first order, as the law's k_g): at y = 3 mm, no yaw or
//   rates, the creep forces are zero and each wheel carries -+(W/2)(lambda +- lambda y / b);
//   the two sum to the law's row 0, and the contact angles are atan(lambda) +- lambda y / b;
// - wheel_rail_profile on the 1:20 cone over knife edges: the two wheels'
//   lateral forces sum to row 0 (to rounding) at any state, centred each
//   wheel's contact angle is the cone's atan(1/20), its lateral force the normal
//   force's -(W/2)/20 plus the contact angle's spin creep f23 sin(delta)/r0 resolved
//   along the contact's tangent (times cos(delta)), and each wheel's V is W/2
//   plus that creep force's vertical part (times s sin(delta), up on both);
// - the flange angle of the shipped AAR-1B wheel (75 deg published; ours a
//   construction, its face straight at that angle) and of the cone (its tread).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "components/connectors/connector_types.hpp"
#include "core/contact/profile.hpp"

namespace railcar {
namespace {

std::string profile(const char* name) { return std::string(RAILCAR_ASSEMBLIES_DIR) + "/profiles/" + name; }

TEST(WheelPairForces, TheConeLawsWheelsSumToItsLateralRow) {
  using C = WheelRailCreep;
  const double lambda = 0.05, r0 = 0.4572, b = 0.7175, W = 2.4e5, y = 0.003;
  double p[C::stored] = {1e7, 1e7, 0.0, 0.0, lambda, r0, b, W, 0.3, 20.0};
  const LawInput<2> in{{-y, 0.0}, {0.0, 0.0}, 0.0};
  const WheelPairForces f = C::wheels(p, C::kGravitational, in);
  const double half = 0.5 * W, roll = lambda * y / b;
  EXPECT_NEAR(f.lateral[0], -half * (lambda + roll), 1e-9);
  EXPECT_NEAR(f.lateral[1], half * (lambda - roll), 1e-9);
  EXPECT_NEAR(f.lateral[0] + f.lateral[1], C::evaluate(p, C::kGravitational, in).f[0], 1e-9);
  EXPECT_NEAR(f.contact_angle[0], std::atan(lambda) + roll, 1e-15);
  EXPECT_NEAR(f.contact_angle[1], std::atan(lambda) - roll, 1e-15);
  EXPECT_EQ(f.vertical[0], half);
  EXPECT_TRUE(std::isnan(f.flange_angle));  // a cone has no flange
  EXPECT_EQ(f.friction, 0.3);
  // With rates and yaw, each wheel's creep F_y = -f22 (y'/V - psi) adds to both.
  const LawInput<2> moving{{-y, -0.002}, {-0.1, 0.0}, 0.0};
  const WheelPairForces g = C::wheels(p, C::kGravitational, moving);
  const double fy = -1e7 * (0.1 / 20.0 - 0.002);
  EXPECT_NEAR(g.lateral[0], fy - half * (lambda + roll), 1e-6);
  EXPECT_NEAR(g.lateral[0] + g.lateral[1], C::evaluate(p, C::kGravitational, moving).f[0], 1e-6);
  // The hook is what the type table exposes.
  EXPECT_EQ(connector_info(ConnectorType::wheel_rail_creep).wheels, &C::wheels);
}

TEST(WheelPairForces, TheProfileLawsWheelsSumToItsLateralRow) {
  using P = WheelRailProfile;
  std::vector<double> p(P::stored, 0.0);
  const double W = 1e5, keys[] = {0.3, 2.1e11, 0.3, W, 1.43, 1.3462, 0.4572, 0.0, 0.012, 0.254};
  std::copy(std::begin(keys), std::end(keys), p.begin());
  ParameterValues v;
  v.words = {{"wheel_profile", profile("conical_wheel.csv")}, {"rail_profile", profile("knife_edge_rail.csv")}};
  ASSERT_EQ(P::tabulate(p.data(), v), "");
  p[P::kSpeed] = 20.0;
  for (int mode : {0, P::kSaturation})
    for (const LawInput<2>& in : {LawInput<2>{{0.0, 0.0}, {0.0, 0.0}, 0.0}, LawInput<2>{{-0.0031, 0.001}, {0.05, -0.01}, 0.0},
                                  LawInput<2>{{0.0077, -0.002}, {-0.2, 0.03}, 0.0}}) {
      const WheelPairForces f = P::wheels(p.data(), mode, in);
      const double row0 = P::evaluate(p.data(), mode, in).f[0];
      EXPECT_NEAR(f.lateral[0] + f.lateral[1], row0, 1e-9 * (std::fabs(f.lateral[0]) + std::fabs(f.lateral[1]))) << in.x[0];
      // Each wheel's V: its normal force's W/2 and its creep force's vertical part (contact_plane.hpp).
      EXPECT_EQ(f.vertical[0], 0.5 * W + f.creep_vertical[0]);
      EXPECT_EQ(f.vertical[1], 0.5 * W + f.creep_vertical[1]);
    }
  const WheelPairForces c = P::wheels(p.data(), 0, {{0.0, 0.0}, {0.0, 0.0}, 0.0});
  EXPECT_NEAR(c.contact_angle[0], std::atan(0.05), 1e-9);
  EXPECT_NEAR(c.contact_angle[1], std::atan(0.05), 1e-9);
  // Centred and at rest: the normal force's lateral part -(W/2) tan(delta) on the
  // cone's tan(delta) = 1/20, besides the contact angle's spin creep F_t = -f23 (-sin(delta) / r0)
  // along the contact's lateral tangent: cos(delta) F_t laterally, s sin(delta) F_t vertically (up on
  // both wheels: the right wheel's F_t is the mirror's, -F_t, and its s is -1).
  const P::Creep k = P::creep(p.data(), 0, {{0.0, 0.0}, {0.0, 0.0}, 0.0});
  const double delta = std::atan(0.05), ft = P::row_value(p.data(), 60, P::kF23L) * std::sin(delta) / 0.4572;
  EXPECT_NEAR(k.fyl, ft * std::cos(delta), 1e-6);
  EXPECT_NEAR(c.lateral[0], k.fyl - 0.5 * W * 0.05, 1e-6);
  EXPECT_NEAR(c.lateral[1], -c.lateral[0], 1e-6);  // the mirror wheel
  EXPECT_NEAR(c.creep_vertical[0], ft * std::sin(delta), 1e-6);
  EXPECT_NEAR(c.creep_vertical[1], ft * std::sin(delta), 1e-6);
  EXPECT_GT(c.creep_vertical[0], 0.0);
  EXPECT_NEAR(c.flange_angle, std::atan(0.05), 1e-9);  // the cone's tread: it has no flange
  EXPECT_EQ(c.friction, 0.3);
}

TEST(WheelPairForces, TheFlangeAngleOfTheShippedWheels) {
  const double deg = 180.0 / std::numbers::pi;
  EXPECT_NEAR(contact::flange_angle(contact::read_profile(profile("aar_1b_wheel.csv"))) * deg, 75.0, 0.05);
  EXPECT_NEAR(contact::flange_angle(contact::read_profile(profile("conical_wheel.csv"))), std::atan(0.05), 1e-9);
}

}  // namespace
}  // namespace railcar
