// hydraulic_damper: hand-computed forces in every region (below and beyond
// blow-off, rebound and compression, symmetric and not), continuity at
// blow-off, option errors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "hydraulic_damper/hydraulic_damper.hpp"

namespace {

using railcar::hydraulic_damper::hydraulic_damper_force;
using railcar::hydraulic_damper::HydraulicDamper;
using railcar::hydraulic_damper::HydraulicDamperOptions;

// Forces of order 1e3 N from products of exact-ish decimals: 1e-9 N is rounding only.
constexpr double tol = 1e-9;

TEST(HydraulicDamper, SymmetricLawInEveryRegion) {
  // C1 = 10 000 N s/m, C2 = 2 000 N s/m, Fb = 1 000 N: blow-off at 0.1 m/s.
  const HydraulicDamper d(HydraulicDamperOptions::symmetric(10000, 2000, 1000));
  EXPECT_EQ(d.force(0.0), 0.0);
  EXPECT_NEAR(d.force(0.05), 500.0, tol);    // linear: 10 000 * 0.05
  EXPECT_NEAR(d.force(0.1), 1000.0, tol);    // at blow-off
  EXPECT_NEAR(d.force(0.3), 1400.0, tol);    // 1 000 + 2 000 * (0.3 - 0.1)
  EXPECT_NEAR(d.force(-0.05), -500.0, tol);  // compression, linear
  EXPECT_NEAR(d.force(-0.3), -1400.0, tol);  // compression, beyond blow-off
}

TEST(HydraulicDamper, SeparateReboundAndCompressionCoefficients) {
  // Rebound: C1 = 20 000, C2 = 5 000, Fb = 3 000 (blow-off at 0.15 m/s).
  // Compression: C1 = 8 000, C2 = 1 000, Fb = 800 (blow-off at 0.1 m/s).
  const HydraulicDamperOptions o{20000, 5000, 3000, 8000, 1000, 800};
  const HydraulicDamper d(o);
  EXPECT_NEAR(d.force(0.1), 2000.0, tol);     // 20 000 * 0.1
  EXPECT_NEAR(d.force(0.35), 4000.0, tol);    // 3 000 + 5 000 * (0.35 - 0.15)
  EXPECT_NEAR(d.force(-0.05), -400.0, tol);   // 8 000 * 0.05
  EXPECT_NEAR(d.force(-0.12), -820.0, tol);   // 800 + 1 000 * (0.12 - 0.1)
  EXPECT_NEAR(d.force(-0.5), -1200.0, tol);   // 800 + 1 000 * (0.5 - 0.1)
  // The pure function is the same law.
  EXPECT_EQ(hydraulic_damper_force(o, 0.35), d.force(0.35));
}

TEST(HydraulicDamper, ForceIsContinuousAtBlowOffAndTheSlopeDrops) {
  const HydraulicDamperOptions o{20000, 5000, 3000, 8000, 0, 800};  // C2c = 0: a pressure-relief cap
  const double e = 1e-7;
  for (double vb : {0.15, -0.1}) {
    const double below = hydraulic_damper_force(o, vb * (1 - e)), above = hydraulic_damper_force(o, vb * (1 + e));
    // Across 2e-7 |vb| the force moves by at most C1 * 2e-7 |vb| <= 6e-4 N.
    EXPECT_NEAR(below, above, 20000 * 2 * e * std::abs(vb));
  }
  EXPECT_NEAR(hydraulic_damper_force(o, 0.25) - hydraulic_damper_force(o, 0.2), 5000 * 0.05, tol);
  EXPECT_NEAR(hydraulic_damper_force(o, -0.3), -800.0, tol);  // C2c = 0: flat beyond blow-off
}

TEST(HydraulicDamper, InvalidOptionsAreRejectedWithTheOptionsName) {
  const std::vector<std::pair<std::string, std::function<void(HydraulicDamperOptions&)>>> cases = {
      {"c1_rebound", [](HydraulicDamperOptions& o) { o.c1_rebound = 0; }},
      {"c2_rebound", [](HydraulicDamperOptions& o) { o.c2_rebound = 2 * o.c1_rebound; }},
      {"blowoff_rebound", [](HydraulicDamperOptions& o) { o.blowoff_rebound = -1; }},
      {"c1_compression", [](HydraulicDamperOptions& o) { o.c1_compression = -5; }},
      {"c2_compression", [](HydraulicDamperOptions& o) { o.c2_compression = -1; }},
      {"blowoff_compression", [](HydraulicDamperOptions& o) { o.blowoff_compression = 0; }},
  };
  for (const auto& [name, mutate] : cases) {
    auto o = HydraulicDamperOptions::symmetric(10000, 2000, 1000);
    mutate(o);
    try {
      HydraulicDamper d(o);
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
