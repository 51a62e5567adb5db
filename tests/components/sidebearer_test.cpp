// Sidebearer: gap open and closed, both laws.
#include <gtest/gtest.h>

#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double K = 6.27e8, GAP = 0.0065;  // listing KCB, CCB

TEST(Sidebearer, GapOpenNoForce) {
  EXPECT_EQ(sidebearer_force(K, GAP, ClearanceLaw::listing, 0.006), 0.0);
  EXPECT_EQ(sidebearer_force(K, GAP, ClearanceLaw::listing, GAP), 0.0);  // listing: DCBR1 .GT. CCB
  EXPECT_EQ(sidebearer_force(K, GAP, ClearanceLaw::continuous, -0.02), 0.0);
}

TEST(Sidebearer, GapClosedListingLawJumpsToKTimesDelta) {
  // d = 0.007: 6.27e8 * 0.007 = 4.389e6 N (the ~4 MN jump of docs/model.md).
  EXPECT_DOUBLE_EQ(sidebearer_force(K, GAP, ClearanceLaw::listing, 0.007), 4.389e6);
}

TEST(Sidebearer, GapClosedContinuousLawIsKTimesOvertravel) {
  // 6.27e8 * (0.007 - 0.0065) = 3.135e5 N; the difference 0.0005 carries ~1e-19 m of rounding.
  EXPECT_NEAR(sidebearer_force(K, GAP, ClearanceLaw::continuous, 0.007), 3.135e5, 1e-3);
}

}  // namespace
}  // namespace railcar
