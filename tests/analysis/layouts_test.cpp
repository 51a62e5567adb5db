// The alternative layouts in assemblies/ (docs/layouts.md): each assembles with its
// DOF count, has a rest, runs 1 s from it on its rail without failure, and passes
// one physical check against a hand value.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/rest_start.hpp"
#include "core/analysis/static_equilibrium.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

constexpr double G = 9.8055;  // the listing's GRAV, inherited by every layout

struct Layout {
  const char* file;
  int nq, ni;
};

class Layouts : public ::testing::TestWithParam<Layout> {};

TEST_P(Layouts, AssemblesRestsAndRunsOneSecond) {
  const Layout& l = GetParam();
  LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / l.file);
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  EXPECT_EQ(m->nq, l.nq);
  EXPECT_EQ(m->ni, l.ni);
  const Model start = model_at_start(*m, r.spec.solver.start);  // throws if there is no rest
  auto rail = make_rail_input(r.spec, start);
  RunSettings s;
  s.step = r.spec.solver.step;
  s.duration = 1.0;
  const RunOutput out = run(start, *rail, s);
  EXPECT_EQ(out.status, RunStatus::completed) << out.reason;
  EXPECT_EQ(out.steps, 10000);
  for (double v : out.y) ASSERT_TRUE(std::isfinite(v));
  // Static axle load, every layout: the weight over the four axles, (M_C + 2 M_B + 4 M_S + 4 M_W) g / 4,
  // equal on each axle by symmetry (the rest residual is 1e-11 of the weight).
  const EquilibriumResult eq = static_equilibrium(*m);
  ASSERT_TRUE(eq.found) << eq.status;
  double wheels = 0.0;
  for (const auto& c : eq.connectors)
    if (c.type == "wheel_rail_contact") wheels += c.force;
  EXPECT_NEAR(wheels, total_weight(*m), 1e-9 * total_weight(*m));
  for (const std::string truck : {"_lead", "_trailing"})
    for (const std::string axle : {"wheel_front_", "wheel_rear_"}) {
      double f = 0.0;
      int wheels_on_axle = 0;
      for (const auto& c : eq.connectors)
        if (c.type == "wheel_rail_contact" && c.name.rfind(axle, 0) == 0 &&
            c.name.ends_with(truck))
          f += c.force, ++wheels_on_axle;
      EXPECT_EQ(wheels_on_axle, 2);
      EXPECT_NEAR(f, total_weight(*m) / 4.0, 1e-6 * total_weight(*m)) << axle << truck;
    }
}

INSTANTIATE_TEST_SUITE_P(Files, Layouts,
                         ::testing::Values(Layout{"listing_car_pedestal.toml", 28, 28},
                                           Layout{"listing_car_ccsb.toml", 28, 20},
                                           Layout{"listing_car_hydraulic.toml", 28, 20},
                                           Layout{"table4_car_table3_trucks.toml", 28, 20},
                                           Layout{"listing_car_corrected.toml", 28, 20}));

double force_of(const EquilibriumResult& r, const std::string& name, const std::string& row = "") {
  for (const auto& c : r.connectors)
    if (c.name == name && c.row == row) return c.force;
  ADD_FAILURE() << "no connector " << name;
  return 0.0;
}
double deflection_of(const EquilibriumResult& r, const std::string& name) {
  for (const auto& c : r.connectors)
    if (c.name == name) return c.deflection;
  ADD_FAILURE() << "no connector " << name;
  return 0.0;
}

TEST(LayoutPhysics, PedestalSpringsCarryTheSprungAndSideframeWeightOverEight) {
  // Each pedestal carries (M_C + 2 M_B + 4 M_S) g / 8 = (92915 + 1238 + 1788) 9.8055 / 8
  // = 117 595 N and deflects by that over K_SW = 1.75e8 N/m: 0.672 mm.
  const Model m = test::shipped("listing_car_pedestal.toml");
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  const double F = (92915.0 + 2 * 619.0 + 4 * 447.0) * G / 8.0;
  for (const char* p : {"pedestal_right_front_lead", "pedestal_left_rear_lead", "pedestal_right_rear_trailing"}) {
    EXPECT_NEAR(force_of(r, p), F, 1e-6 * F) << p;  // residual 1e-11 of the weight
    EXPECT_NEAR(deflection_of(r, p), F / 1.75e8, 1e-9) << p;
  }
}

TEST(LayoutPhysics, HydraulicTruckNestsRestOnTheirStops) {
  // No friction: a nest carries (M_C/4 + M_B/2) g = 230.80 kN on KSUSV and, past 50 mm,
  // the bottoming spring: d = (F + KSUSCV 0.05) / (KSUSV + KSUSCV) = 50.571 mm.
  const Model m = test::shipped("listing_car_hydraulic.toml");
  EXPECT_EQ(m.slider_count, 0);
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  const double F = (92915.0 / 4 + 619.0 / 2) * G;
  const double d = (F + 5.62e7 * 0.05) / (3.93e6 + 5.62e7);
  EXPECT_NEAR(d, 0.050571, 1e-6);
  EXPECT_NEAR(deflection_of(r, "nest_right_vertical_lead"), d, 1e-9);
  EXPECT_NEAR(deflection_of(r, "nest_left_vertical_trailing"), d, 1e-9);
}

TEST(LayoutPhysics, HeavyCarbodyBottomsTheLightTrucks) {
  // Table 4 carbody on Table 3 trucks: (92900/4 + 527/2) g = 230.32 kN per nest, 64.7 mm on
  // KSUSV = 3.56e6 alone; with the stop past 50 mm: (F + 5.62e7 x 0.05) / (3.56e6 + 5.62e7) = 50.875 mm.
  const Model m = test::shipped("table4_car_table3_trucks.toml");
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  const double F = (92900.0 / 4 + 527.0 / 2) * G;
  const double d = (F + 5.62e7 * 0.05) / (3.56e6 + 5.62e7);
  EXPECT_NEAR(d, 0.050875, 1e-6);
  EXPECT_NEAR(deflection_of(r, "nest_right_vertical_lead"), d, 1e-9);
  EXPECT_NEAR(deflection_of(r, "bottoming_right_lead"), d, 1e-9);
}

TEST(LayoutPhysics, ConstantContactSidebearersShareTheCarbodyWeightWithTheCentreplates) {
  // Per truck the centreplate edges and the two pads carry M_C g / 2 = 455 535 N; each pad
  // pushes preload + K d = 1e4 + 1.5e6 d at its rest approach d.
  const Model m = test::shipped("listing_car_ccsb.toml");
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  for (const char* truck : {"lead", "trailing"}) {
    const std::string t = truck;
    const double pads = force_of(r, "sidebearer_right_" + t) + force_of(r, "sidebearer_left_" + t);
    const double plates = force_of(r, "centreplate_right_" + t, "vertical") + force_of(r, "centreplate_left_" + t, "vertical");
    EXPECT_NEAR(pads + plates, 92915.0 * G / 2.0, 1e-6 * 92915.0 * G) << truck;
    const double d = deflection_of(r, "sidebearer_right_" + t);
    EXPECT_NEAR(force_of(r, "sidebearer_right_" + t), 1e4 + 1.5e6 * d, 1e-6) << truck;
    EXPECT_GT(force_of(r, "sidebearer_right_" + t), 1e4);  // the carbody settles onto them
    std::printf("%s: pad load at rest %.0f N (d = %.2f mm), centreplates %.0f N\n", truck,
                force_of(r, "sidebearer_right_" + t), 1e3 * d, plates);
  }
}

}  // namespace
}  // namespace railcar
