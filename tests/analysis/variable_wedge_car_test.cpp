// The listing car on variable-damped trucks (assemblies/listing_car_variable_wedge.toml):
// the load-proportional wedges' friction capacity at rest is mu k_c d of each
// nest's own rest deflection (hand value), the rest holds, and the carbody
// roll mode lies in the band of a freight car (0.3-1.5 Hz).
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/modes.hpp"
#include "core/analysis/static_equilibrium.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

constexpr double MUW = 0.6, KCW = 8.0e5;  // trucks/three_piece_truck_variable_wedge.toml

TEST(VariableWedgeCar, WedgeCapacityAtRestIsMuTimesTheControlSpringForce) {
  const Model m = test::shipped("listing_car_variable_wedge.toml");
  const ConnectorBatch& w = m.batch(ConnectorType::variable_friction_wedge);
  ASSERT_EQ(w.count, 4);  // two trucks x two sides, vertical
  EXPECT_EQ(m.batch(ConnectorType::slider_friction).count, 4);  // the lateral wedges stay constant
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  for (int i = 0; i < w.count; ++i) {
    const double d = m.coords.value(w.coord[i], r.q.data());
    // The nest carries (M_C/4 + M_B/2) g = 230.8 kN on 3.93 MN/m and rests 0.57 mm into
    // its 50 mm bottoming stop (continuous law): d = 50.57 mm, so mu k_c d = 24.27 kN.
    EXPECT_NEAR(d, 0.05057, 2e-4) << w.names[i];  // 0.2 mm: the carbody's pitch/bending share between nests
    EXPECT_NEAR(connector_info(w.type).capacity(w.p(i), d), MUW * KCW * d, 1e-6) << w.names[i];
    EXPECT_NEAR(MUW * KCW * d, 24.27e3, 0.1e3) << w.names[i];
  }
}

TEST(VariableWedgeCar, HasACarbodyRollModeInTheFreightBand) {
  const ModalResult r = modal_analysis(test::shipped("listing_car_variable_wedge.toml"));
  ASSERT_FALSE(r.modes.empty()) << r.equilibrium.status;
  bool roll = false;
  for (const Mode& mode : r.modes)
    if (mode.name.find("roll") != std::string::npos && mode.name.find("wheelset") == std::string::npos &&
        mode.frequency > 0.3 && mode.frequency < 1.5)
      roll = true;
  EXPECT_TRUE(roll) << modes_report(r);
}

}  // namespace
}  // namespace railcar
