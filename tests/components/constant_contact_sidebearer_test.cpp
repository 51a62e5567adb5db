// Constant-contact sidebearer: preload + K d + C v while compressed, never
// pulling, lift-off at d = -preload / K (hand numbers).
#include <gtest/gtest.h>

#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr double K = 1.5e6, P = 1.0e4, C = 2.4e4;  // the layout's pad (assemblies/listing_car_ccsb.toml)

TEST(ConstantContactSidebearer, CarriesItsPreloadAtTheNominalPosition) {
  EXPECT_EQ(constant_contact_sidebearer_force(K, P, C, 0.0, 0.0), 1.0e4);
}

TEST(ConstantContactSidebearer, ElasticAndDampingTermsAdd) {
  // d = 4 mm, v = 0.05 m/s: 1e4 + 1.5e6 * 4e-3 + 2.4e4 * 0.05 = 1e4 + 6e3 + 1.2e3 = 17 200 N.
  EXPECT_NEAR(constant_contact_sidebearer_force(K, P, C, 4e-3, 0.05), 17200.0, 1e-9);  // 3 roundings of ~1e4
  // Extending (d = -4 mm, v = -0.1): 1e4 - 6e3 - 2.4e3 = 1600 N.
  EXPECT_NEAR(constant_contact_sidebearer_force(K, P, C, -4e-3, -0.1), 1600.0, 1e-9);
}

TEST(ConstantContactSidebearer, LiftsOffAndItsDamperNeverPulls) {
  // Lift-off at d = -P/K = -6.667 mm: beyond it no force, whatever the velocity.
  EXPECT_EQ(constant_contact_sidebearer_force(K, P, C, -7e-3, 1.0), 0.0);
  // In contact (elastic 1e4 - 1.5e6 * 6e-3 = 1000 N) but separating fast: 1000 - 2.4e4 * 0.1 < 0 -> 0.
  EXPECT_EQ(constant_contact_sidebearer_force(K, P, C, -6e-3, -0.1), 0.0);
}

}  // namespace
}  // namespace railcar
