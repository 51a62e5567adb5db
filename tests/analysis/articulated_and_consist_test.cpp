// The issue-13 layouts of more than one carbody (docs/layouts.md): the
// articulated two-unit car on three trucks (two `articulation` connectors in
// the middle bolster's bowl) and the two-car consist (two listing cars and a
// `coupler`). Each: DOF count, static axle loads against hand values summing
// to the weight, a rest, a carbody roll mode in 0.3-1.5 Hz, and a 1 s run on
// its built-in rail; the 5 s runs on listing_random and fra_psd through the
// command are in tests/plugin_loading (ShippedAxleLayouts).
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/modes.hpp"
#include "core/analysis/rest_start.hpp"
#include "core/analysis/static_equilibrium.hpp"
#include "core/assembler/total_weight.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

LoadResult shipped_spec(const std::string& file) {
  LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / file);
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  return r;
}

/// Sum of the rest forces of the wheels whose names end in `suffix`; `wheels` counts them.
double wheels_ending(const EquilibriumResult& r, const std::string& suffix, int& wheels) {
  double f = 0.0;
  wheels = 0;
  for (const auto& c : r.connectors)
    if (c.type == "wheel_rail_contact" && c.name.ends_with(suffix)) f += c.force, ++wheels;
  return f;
}

double rest_force(const EquilibriumResult& r, const std::string& name, const std::string& row) {
  for (const auto& c : r.connectors)
    if (c.name == name && c.row == row) return c.force;
  ADD_FAILURE() << "no connector row " << name << " " << row;
  return NAN;
}

/// Every carbody sway mode (lateral and roll together): modes.cpp names them
/// "... lower-centre roll (centre ..." or "... upper-centre roll (...".
std::vector<const Mode*> carbody_rolls(const ModalResult& r) {
  std::vector<const Mode*> v;
  for (const auto& mode : r.modes)
    if (mode.name.find("centre roll (centre") != std::string::npos) v.push_back(&mode);
  return v;
}

void expect_roll_mode_and_a_run(const Model& m, const AssemblySpec& spec) {
  const ModalResult modes = modal_analysis(m, ModalOptions{});
  ASSERT_TRUE(modes.equilibrium.found) << modes.equilibrium.status;
  const auto rolls = carbody_rolls(modes);
  ASSERT_FALSE(rolls.empty()) << modes_report(modes);
  EXPECT_GT(rolls.front()->frequency, 0.3) << rolls.front()->name;
  EXPECT_LT(rolls.front()->frequency, 1.5) << rolls.front()->name;
  const Model start = model_at_start(m, spec.solver.start);
  auto rail = make_rail_input(spec, start);
  RunSettings s;
  s.step = spec.solver.step;
  s.duration = 1.0;
  const RunOutput out = run(start, *rail, s);
  EXPECT_EQ(out.status, RunStatus::completed) << out.reason;
  for (double v : out.y) ASSERT_TRUE(std::isfinite(v));
}

TEST(ArticulatedTwoUnitCar, MiddleTruckCarriesTheTwoHalfUnits) {
  const LoadResult lr = shipped_spec("articulated_two_unit_car.toml");
  const Model m = test::assembled(lr);
  // Two rigid units 2 x 4 + three trucks 3 x (bolster 3 + sideframes 2 x 2 + wheelsets 2 x 2);
  // the six sideframes' 2 DOFs each are tied.
  EXPECT_EQ(m.nq, 2 * 4 + 3 * 11);
  EXPECT_EQ(m.ni, m.nq - 12);
  EXPECT_EQ(m.axle_x.size(), 6u);
  // By hand (file values, g = 9.80665): each unit (62 000 kg) stands on its outer
  // centreplate at x = +-12 m and on the bowl at x = 0, its centre of gravity
  // half-way: each support carries MU g / 2 (statically determinate in pitch).
  // End truck: per axle (MU/2 + MB + 2 MS) / 2 + MW = (31 000 + 619 + 894) / 2 + 1427 = 17 683.5 kg;
  // middle truck, both half-units: (62 000 + 619 + 894) / 2 + 1427 = 33 183.5 kg;
  // the six axles 137 101 kg = 2 MU + 3 (MB + 2 MS + 2 MW).
  const double g = 9.80665, end_axle = 17683.5 * g, middle_axle = 33183.5 * g, W = 137101.0 * g;
  ASSERT_EQ(lr.spec.solver.gravity, g);
  EXPECT_NEAR(total_weight(m), W, 1e-9 * W);
  const EquilibriumResult eq = static_equilibrium(m);
  ASSERT_TRUE(eq.found) << eq.status;
  // The rest residual is ~1e-11 of the weight; 1e-9 leaves room for the friction memories.
  double sum = 0.0;
  for (const auto& [truck, axle] : {std::pair{"_lead", end_axle}, {"_middle", middle_axle}, {"_trailing", end_axle}}) {
    int wheels = 0;
    const double f = wheels_ending(eq, truck, wheels);
    EXPECT_EQ(wheels, 4) << truck;
    EXPECT_NEAR(f, 2.0 * axle, 1e-9 * W) << truck;
    sum += f;
  }
  EXPECT_NEAR(sum, W, 1e-9 * W);
  // Each bowl carries its half-unit, MU g / 2 = 304 006.15 N, and the outer
  // centreplate edges as much between them (sidebearers open at rest).
  const double half_unit = 31000.0 * g;
  for (const std::string a : {"articulation_front", "articulation_rear"})
    EXPECT_NEAR(rest_force(eq, a, "vertical"), half_unit, 1e-9 * W) << a;
  EXPECT_NEAR(rest_force(eq, "centreplate_right_lead", "vertical") + rest_force(eq, "centreplate_left_lead", "vertical"),
              half_unit, 1e-9 * W);
  expect_roll_mode_and_a_run(m, lr.spec);
}

TEST(TwoCarConsist, EachCarsWheelsCarryTheListingCarsLoads) {
  const LoadResult lr = shipped_spec("two_car_consist.toml");
  const Model m = test::assembled(lr);
  EXPECT_EQ(m.nq, 2 * 28);  // two listing cars
  EXPECT_EQ(m.axle_x.size(), 8u);
  // By hand: the identical cars stand level at rest, the coupler inside its 3 mm
  // slack carries nothing, so each wheel carries the listing car's W1 / 8,
  // W1 = (MC + 2 MB + 4 MS + 4 MW) g, g = 9.8055 (the listing's GRAV).
  const double g = 9.8055, W1 = (92915.0 + 2 * 619.0 + 4 * 447.0 + 4 * 1427.0) * g;
  EXPECT_NEAR(total_weight(m), 2.0 * W1, 1e-9 * W1);
  const EquilibriumResult eq = static_equilibrium(m);
  ASSERT_TRUE(eq.found) << eq.status;
  double sum = 0.0;
  int wheels = 0;
  for (const auto& c : eq.connectors)
    if (c.type == "wheel_rail_contact") {
      EXPECT_NEAR(c.force, W1 / 8.0, 1e-9 * W1) << c.name;
      sum += c.force, ++wheels;
    }
  EXPECT_EQ(wheels, 16);
  EXPECT_NEAR(sum, 2.0 * W1, 1e-9 * W1);
  EXPECT_EQ(rest_force(eq, "coupler", "vertical"), 0.0);
  EXPECT_EQ(rest_force(eq, "coupler", "roll"), 0.0);
  // And the single listing car's rest, body for body.
  const Model single = test::shipped("listing_car.toml");
  const EquilibriumResult se = static_equilibrium(single);
  ASSERT_TRUE(se.found) << se.status;
  for (const std::string car : {"carbody_front", "carbody_rear"})
    EXPECT_NEAR(eq.q[m.dof(car + ".vertical")], se.q[single.dof("carbody.vertical")], 1e-9) << car;
  expect_roll_mode_and_a_run(m, lr.spec);
}

TEST(TwoCarConsist, CouplerRollRowIsTheBodiesRelativeRoll) {
  const Model m = test::shipped("two_car_consist.toml");
  const ConnectorBatch& b = m.batch(ConnectorType::coupler);
  ASSERT_EQ(b.count, 1);
  const int vertical = b.coord[0], roll = b.coord[1];
  std::vector<double> q(m.nq, 0.0);
  q[m.dof("carbody_front.roll")] = 0.01;
  q[m.dof("carbody_rear.roll")] = 0.03;
  // d = phi_b - phi_a = phi_rear - phi_front; roll moves no point on the centreline vertically.
  EXPECT_NEAR(m.coords.value(roll, q.data()), 0.02, 1e-15);
  EXPECT_EQ(m.coords.value(vertical, q.data()), 0.0);
  std::fill(q.begin(), q.end(), 0.0);
  q[m.dof("carbody_front.vertical")] = 0.002;
  q[m.dof("carbody_front.pitch")] = 0.001;  // positive lowers the front: the coupler, 7.8 m behind, rises 7.8 mm
  EXPECT_EQ(m.coords.value(roll, q.data()), 0.0);
  EXPECT_NEAR(m.coords.value(vertical, q.data()), -(0.002 + 7.8 * 0.001), 1e-15);
}

}  // namespace
}  // namespace railcar
