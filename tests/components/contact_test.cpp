// Wheel/rail contact (wheel lift) and centreplate lateral gating.
#include <gtest/gtest.h>

#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double KRAIL = 1.75e7, CRAIL = 22500.0;  // listing

TEST(WheelRailContact, PressedWheelCarriesSpringAndDamper) {
  // d = 8e-3, v = 0.1: 1.75e7*8e-3 + 22500*0.1 = 1.4e5 + 2.25e3.
  EXPECT_DOUBLE_EQ(wheel_rail_contact_force(KRAIL, CRAIL, 8e-3, 0.1), 142250.0);
}

TEST(WheelRailContact, DamperMayPullWhileInContactAsInTheListing) {
  // d = 1e-4, v = -1: 1750 - 22500 = -20750 N (listing keeps this negative force).
  EXPECT_DOUBLE_EQ(wheel_rail_contact_force(KRAIL, CRAIL, 1e-4, -1.0), -20750.0);
}

TEST(WheelRailContact, LiftedWheelHasNoForce) {
  EXPECT_EQ(wheel_rail_contact_force(KRAIL, CRAIL, -1e-3, 5.0), 0.0);
  EXPECT_EQ(wheel_rail_contact_force(KRAIL, CRAIL, 0.0, 5.0), 0.0);
}

constexpr double KV = 3.75e7, KL = 3.71e8;  // listing KCENV, KCENL

TEST(Centreplate, InContactBothSpringsAct) {
  const CentreplateForces f = centreplate_forces(KV, KL, 6e-3, -1e-4);
  EXPECT_DOUBLE_EQ(f.vertical, 2.25e5);
  EXPECT_DOUBLE_EQ(f.lateral, -3.71e4);
}

TEST(Centreplate, LiftedEdgeLosesItsLateralSpring) {
  const CentreplateForces f = centreplate_forces(KV, KL, -1e-3, -1e-4);
  EXPECT_EQ(f.vertical, 0.0);
  EXPECT_EQ(f.lateral, 0.0);
  EXPECT_EQ(centreplate_forces(KV, KL, 0.0, 1e-2).lateral, 0.0);  // touching at zero load: no grip
}

}  // namespace
}  // namespace railcar
