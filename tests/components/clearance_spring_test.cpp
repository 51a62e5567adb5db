// Clearance spring, both laws, every regime. Numbers are exact in binary
// floating point up to one rounding of a product, hence DOUBLE_EQ (4 ulp).
#include <gtest/gtest.h>

#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double K = 5.62e7;  // listing KSUSCV [N/m]
constexpr double T = 0.05, C = 0.04;  // tension / compression clearances [m]

TEST(ClearanceSpring, InsideTheBandThereIsNoForce) {
  for (double d : {0.0, 0.049, -0.039, 0.05, -0.04})
    for (ClearanceLaw law : {ClearanceLaw::listing, ClearanceLaw::continuous})
      EXPECT_EQ(clearance_spring_force(K, T, C, law, d), 0.0) << "d = " << d;
}

TEST(ClearanceSpring, TensionClearanceClosedListingLawIsKTimesDelta) {
  // d = 0.06 > 0.05: listing K*d = 5.62e7 * 0.06 = 3.372e6 N.
  EXPECT_DOUBLE_EQ(clearance_spring_force(K, T, C, ClearanceLaw::listing, 0.06), 3.372e6);
}

TEST(ClearanceSpring, TensionClearanceClosedContinuousLawIsKTimesOvertravel) {
  // K*(0.06 - 0.05) = 5.62e5 N (0.06-0.05 is 0.01 to 1e-17: tolerance 1 N is 2e-6 relative).
  EXPECT_NEAR(clearance_spring_force(K, T, C, ClearanceLaw::continuous, 0.06), 5.62e5, 1e-3);
}

TEST(ClearanceSpring, CompressionClearanceClosedBothLaws) {
  // d = -0.05 < -0.04: listing K*d = -2.81e6 N; continuous K*(d + 0.04) = -5.62e5 N.
  EXPECT_DOUBLE_EQ(clearance_spring_force(K, T, C, ClearanceLaw::listing, -0.05), -2.81e6);
  EXPECT_NEAR(clearance_spring_force(K, T, C, ClearanceLaw::continuous, -0.05), -5.62e5, 1e-3);
}

TEST(ClearanceSpring, ContinuousLawIsContinuousAtTheClearanceListingJumps) {
  const double just_past = T + 1e-12;
  EXPECT_LT(clearance_spring_force(K, T, C, ClearanceLaw::continuous, just_past), 1e-3);
  EXPECT_GT(clearance_spring_force(K, T, C, ClearanceLaw::listing, just_past), 2.8e6);  // K*T = 2.81e6
}

TEST(LinearSpringAndDamper, AreProportional) {
  EXPECT_DOUBLE_EQ(linear_spring_force(3.93e6, -0.01), -3.93e4);
  EXPECT_DOUBLE_EQ(viscous_damper_force(2.0e4, 0.5), 1.0e4);
}

}  // namespace
}  // namespace railcar
