// The layouts of issue 13 that rest on the body and constraint components:
// the six-axle car on two three-axle trucks and the listing car with a rigid
// carbody (docs/layouts.md). Each: DOF count, static axle loads against hand
// values summing to the weight, a rest, a carbody roll mode in 0.3-1.5 Hz, and
// a run on its built-in rail (listing_random on six axles for the six-axle
// car). The 5 s runs on listing_random and fra_psd through the command are in
// tests/plugin_loading (ShippedAxleLayouts).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/analysis/modes.hpp"
#include "core/analysis/rest_start.hpp"
#include "core/analysis/static_equilibrium.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

/// A shipped file, loaded and assembled, with its spec (for the rail and the start).
struct Shipped {
  LoadResult loaded;
  std::optional<Model> model;
};
Shipped shipped(const std::string& file) {
  Shipped s{load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / file), std::nullopt};
  EXPECT_TRUE(s.loaded.ok()) << s.loaded.diagnostics.text();
  Diagnostics diag;
  s.model = assemble(s.loaded.spec, diag);
  EXPECT_TRUE(s.model) << diag.text();
  return s;
}

/// Sum of the rest forces of the wheels named `prefix`...`suffix`; `wheels` counts them.
double wheel_load(const EquilibriumResult& r, const std::string& prefix, const std::string& suffix, int& wheels) {
  double f = 0.0;
  wheels = 0;
  for (const auto& c : r.connectors)
    if (c.type == "wheel_rail_contact" && c.name.rfind(prefix, 0) == 0 && c.name.ends_with(suffix)) f += c.force, ++wheels;
  return f;
}

/// The lowest carbody roll mode: modes.cpp names a carbody's sway (lateral and
/// roll together) "lower-centre roll (centre ...)" or "upper-centre roll (...)".
const Mode* carbody_roll(const ModalResult& r) {
  for (const auto& mode : r.modes)
    if (mode.name.find("centre roll (centre") != std::string::npos) return &mode;
  return nullptr;
}

void expect_roll_mode_and_a_run(const Model& m, const AssemblySpec& spec) {
  const ModalResult modes = modal_analysis(m, ModalOptions{});
  ASSERT_TRUE(modes.equilibrium.found) << modes.equilibrium.status;
  const Mode* roll = carbody_roll(modes);
  ASSERT_NE(roll, nullptr) << modes_report(modes);
  EXPECT_GT(roll->frequency, 0.3) << roll->name;
  EXPECT_LT(roll->frequency, 1.5) << roll->name;
  // One second on the file's own built-in rail, from its start state.
  const Model start = model_at_start(m, spec.solver.start);
  auto rail = make_rail_input(spec, start);
  RunSettings s;
  s.step = spec.solver.step;
  s.duration = 1.0;
  const RunOutput out = run(start, *rail, s);
  EXPECT_EQ(out.status, RunStatus::completed) << out.reason;
  for (double v : out.y) ASSERT_TRUE(std::isfinite(v));
}

TEST(SixAxleCar, AxleLoadsAreOneThirdOfEachTruckPlusTheWheelset) {
  const Shipped car = shipped("six_axle_car.toml");
  const auto& m = car.model;
  const LoadResult& lr = car.loaded;
  ASSERT_TRUE(m);
  // Carbody 6 + per truck bolster 3, two sideframes 2 x 2, three wheelsets 3 x 2;
  // the four sideframes (2 DOFs each) are tied.
  EXPECT_EQ(m->nq, 6 + 2 * (3 + 4 + 6));
  EXPECT_EQ(m->ni, m->nq - 8);
  EXPECT_EQ(m->axle_x.size(), 6u);
  // By hand (files' values, default g = 9.80665): each truck carries half the
  // carbody, MC/2 = 68 000 kg, on its bolster (900 kg) and its two sideframes
  // (2 x 700 kg), all at the truck centre over the middle axle; the tie's
  // least-squares rows give each axle one third of that, plus its wheelset:
  //   per axle (68 000 + 900 + 1 400) / 3 + 1 427 = 24 860.33 kg = 243.79 kN,
  //   six axles 149 162 kg = MC + 2 MB + 4 MS + 6 MW.
  ASSERT_EQ(lr.spec.solver.gravity, 9.80665);
  const double g = 9.80665, per_axle = ((68000.0 + 900.0 + 1400.0) / 3.0 + 1427.0) * g;
  EXPECT_NEAR(total_weight(*m), 149162.0 * g, 1e-9 * total_weight(*m));
  const EquilibriumResult eq = static_equilibrium(*m);
  ASSERT_TRUE(eq.found) << eq.status;
  double sum = 0.0;
  for (const std::string truck : {"_lead", "_trailing"})
    for (const std::string axle : {"wheel_front_", "wheel_middle_", "wheel_rear_"}) {
      int wheels = 0;
      const double f = wheel_load(eq, axle, truck, wheels);
      EXPECT_EQ(wheels, 2) << axle << truck;
      // The rest residual is ~1e-11 of the weight; 1e-9 leaves room for the friction memories.
      EXPECT_NEAR(f, per_axle, 1e-9 * total_weight(*m)) << axle << truck;
      sum += f;
    }
  EXPECT_NEAR(sum, total_weight(*m), 1e-9 * total_weight(*m));
  expect_roll_mode_and_a_run(*m, lr.spec);
}

TEST(ListingCarRigid, RigidCarbodyRestsAtTheHandDeflection) {
  const Shipped car = shipped("listing_car_rigid.toml");
  const auto& m = car.model;
  const LoadResult& lr = car.loaded;
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nq, 26);  // the listing car's 28 without bending and torsion
  EXPECT_EQ(m->dof("carbody.bending"), -1);
  EXPECT_EQ(m->dof("carbody.torsion"), -1);
  // Static chain by hand (as StaticEquilibrium.ListingCarHandComputedRest): the
  // wheels carry W/8 each, the sideframes follow the wheelsets, the bolsters are
  // held CSVT = 0.05 above them (nest at its stop edge, the wedges carry the
  // rest) and the rigid carbody sits MC g / (4 KCENV) lower on its centreplates.
  const double MC = 92915.0, MB = 619.0, MS = 447.0, MW = 1427.0, g = 9.8055;
  const double W = (MC + 2 * MB + 4 * MS + 4 * MW) * g;
  EXPECT_NEAR(total_weight(*m), W, 1e-9 * W);
  const EquilibriumResult eq = static_equilibrium(*m);
  ASSERT_TRUE(eq.found) << eq.status;
  double sum = 0.0;
  for (const auto& c : eq.connectors)
    if (c.type == "wheel_rail_contact") {
      EXPECT_NEAR(c.force, W / 8.0, 1e-9 * W) << c.name;
      sum += c.force;
    }
  EXPECT_NEAR(sum, W, 1e-9 * W);
  const double zw = -W / 8.0 / 1.75e7, zc = zw - 0.05 - MC * g / (4.0 * 3.75e7);
  EXPECT_NEAR(eq.q[m->dof("carbody.vertical")], zc, 1e-12);
  // The flexible listing car rests at the same height (its bending takes no load at the nodes).
  const Model flexible = test::shipped("listing_car.toml");
  const EquilibriumResult fe = static_equilibrium(flexible);
  ASSERT_TRUE(fe.found);
  EXPECT_NEAR(eq.q[m->dof("carbody.vertical")], fe.q[flexible.dof("carbody.vertical")], 1e-12);
  expect_roll_mode_and_a_run(*m, lr.spec);
}

TEST(FlexibleCarbody2b, SecondBendingModeOfTheListingCarAgainstTwoDofHand) {
  // The listing car with flexible_carbody_2b: its first six DOFs as before and
  // bending_2 (odd free-free beam mode, 1 at the car ends, phi2(5.945) = 0.24992
  // at the truck centres). The odd modes, pitch and bending_2, couple through the
  // trucks (locked: k_t = 1/(1/(2 K_CENV) + 1/(2 (K_SUSV + K_SUSFV)) + 1/(4 K_RAIL))
  // = 3.5566e7 N/m at x = +-5.945):
  //   K = 2 k_t [[x^2, x phi2], [x phi2, phi2^2]] + diag(0, EI (7.8532)^4 / (4 L^3)),
  //   M = diag(I_Cp, M_C / 4)  ->  5.921 Hz (pitch) and 10.224 Hz (bending_2).
  // Left out: the truck bodies' inertia, which lowers the pitch by ~2 % (the
  // flexible car's pitch is 6.032 Hz against 6.15 by the same hand formula) and
  // the bending_2 by less. Tolerances 3 % (pitch) and 1 % (bending_2).
  const Model m = test::inline_model("car2b", "extends = \"" RAILCAR_ASSEMBLIES_DIR "/listing_car.toml\"\n"
                                              "[[body]]\nname = \"carbody\"\ntype = \"flexible_carbody_2b\"\n"
                                              "position = [0.0, 0.0, 0.72]\ncg_height = 1.75\nmass = \"$MC\"\n"
                                              "pitch_inertia = \"$ICP\"\nroll_inertia = \"$ICR\"\nlength = \"$LCAR\"\n"
                                              "mode_length = \"$LCEN\"\nbending_stiffness = 3.0e8\n"
                                              "torsional_stiffness = 2.0e8\ntorsion_damping = \"$CTORS\"\n"
                                              "torsion_load_factor = 2.0\n");
  ASSERT_EQ(m.nq, 29);
  ModalOptions o;
  o.damping = false;
  o.friction = FrictionLinearisation::locked;
  const ModalResult r = modal_analysis(m, o);
  ASSERT_TRUE(r.equilibrium.found) << r.equilibrium.status;
  const Mode *pitch = nullptr, *bending_2 = nullptr;
  for (const auto& mode : r.modes) {
    if (!pitch && mode.name == "carbody pitch") pitch = &mode;
    if (!bending_2 && mode.name == "carbody bending_2") bending_2 = &mode;
  }
  ASSERT_NE(pitch, nullptr) << modes_report(r);
  ASSERT_NE(bending_2, nullptr) << modes_report(r);
  EXPECT_NEAR(pitch->frequency, 5.921, 0.03 * 5.921);
  EXPECT_NEAR(bending_2->frequency, 10.224, 0.01 * 10.224);
}

}  // namespace
}  // namespace railcar
