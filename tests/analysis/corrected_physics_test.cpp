// The corrected-physics options (docs/model.md, "Corrected physics"): off in the
// faithful cars, on in assemblies/listing_car_corrected.toml, with hand numbers;
// the `[options] set` key that switches them; the integrated friction memory.
#include <gtest/gtest.h>

#include <cmath>

#include "components/connectors/connector_law.hpp"
#include "core/analysis/modes.hpp"
#include "core/analysis/rest_start.hpp"
#include "core/analysis/static_equilibrium.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/rail/rail_input.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

constexpr double MC = 92915.0, H_CG = 1.75, G_LISTING = 9.8055;  // listing MC, LCGCAR, GRAV

TEST(CorrectedPhysics, TheFaithfulListingCarHasNone) {
  const Model m = test::shipped("listing_car.toml");
  EXPECT_EQ(m.stiffness[m.dof("carbody.roll")], 0.0);
  EXPECT_EQ(m.stiffness[m.dof("carbody.pitch")], 0.0);
  EXPECT_EQ(m.gravity_force[m.dof("carbody.bending")], 0.0);
  EXPECT_EQ(m.load_scale[m.dof("carbody.torsion")], 2.0);
  for (int law : m.batch(ConnectorType::clearance_spring).law) EXPECT_EQ(law, static_cast<int>(ClearanceLaw::listing));
  for (int law : m.batch(ConnectorType::sidebearer).law) EXPECT_EQ(law, static_cast<int>(ClearanceLaw::listing));
  for (int law : m.batch(ConnectorType::slider_friction).law) EXPECT_EQ(law, static_cast<int>(SliderMemory::numerics));
  EXPECT_TRUE(m.integrated_slip.empty());
}

TEST(CorrectedPhysics, TheCorrectedOverlaySwitchesEveryOptionOn) {
  const Model m = test::shipped("listing_car_corrected.toml");
  // -M_C h g = -92915 * 1.75 * 9.8055 = -1 594 386.5 N m/rad in roll and in pitch.
  EXPECT_DOUBLE_EQ(m.stiffness[m.dof("carbody.roll")], -MC * H_CG * G_LISTING);
  EXPECT_NEAR(m.stiffness[m.dof("carbody.roll")], -1594386.5, 0.1);
  EXPECT_DOUBLE_EQ(m.stiffness[m.dof("carbody.pitch")], -MC * H_CG * G_LISTING);
  // Weight on the bending mode: -0.4765 M_C g = -434 116 N.
  EXPECT_DOUBLE_EQ(m.gravity_force[m.dof("carbody.bending")], -(0.4765 * MC) * G_LISTING);
  EXPECT_EQ(m.load_scale[m.dof("carbody.torsion")], 1.0);
  for (int law : m.batch(ConnectorType::clearance_spring).law)
    EXPECT_EQ(law, static_cast<int>(ClearanceLaw::continuous));
  for (int law : m.batch(ConnectorType::sidebearer).law) EXPECT_EQ(law, static_cast<int>(ClearanceLaw::continuous));
  EXPECT_EQ(m.integrated_slip.size(), 8u);  // 2 trucks x (2 vertical + 2 lateral wedges)
  // Only the options change: the same numerics, masses and the other stiffnesses.
  const Model f = test::shipped("listing_car.toml");
  EXPECT_EQ(m.numerics, f.numerics);
  EXPECT_EQ(m.stiffness[m.dof("carbody.bending")], f.stiffness[f.dof("carbody.bending")]);
  EXPECT_EQ((m.mass - f.mass).cwiseAbs().maxCoeff(), 0.0);
}

TEST(CorrectedPhysics, TheWeightBendsTheCarbodyByItsModalForceOverItsModalStiffness) {
  // The centreplates and sidebearers sit at x = +-L_cen/2, the nodes of cos(pi x/L_cen),
  // so nothing else loads the mode at rest: q = -0.4765 M_C g / K_q with the listing's
  // STIFF = .412 EI pi^4 / (LRATIO^4 LCAR^3) = 8.883e6 N/m -> q = -48.9 mm.
  const Model m = test::shipped("listing_car_corrected.toml");
  const double PI = std::acos(-1.0), LR = 11.89 / 14.75;
  const double Kq = 0.412 * 3e8 * std::pow(PI, 4) / (std::pow(LR, 4) * std::pow(14.75, 3));
  const double q_hand = -(0.4765 * MC * G_LISTING) / Kq;
  EXPECT_NEAR(q_hand, -0.04887, 5e-5);
  const EquilibriumResult r = static_equilibrium(m);
  ASSERT_TRUE(r.found) << r.status;
  // cos(pi/2) in floating point is 6e-17, not 0: the supports' share is ~1e-16 relative.
  EXPECT_NEAR(r.q[m.dof("carbody.bending")], q_hand, 1e-9 * std::abs(q_hand));
  // The faithful car's bending rests at 0 (no load on the mode at all).
  const EquilibriumResult f = static_equilibrium(test::shipped("listing_car.toml"));
  ASSERT_TRUE(f.found) << f.status;
  EXPECT_NEAR(f.q[m.dof("carbody.bending")], 0.0, 1e-12);
}

// A carbody on four vertical springs k at (+-L_cen/2, +-b) in the centreplate plane,
// h = cg_height below the cg, laterally free: its roll is decoupled (the springs'
// torsion terms cancel by symmetry) with stiffness 4 k b^2, and the gravity
// stiffness takes M_C g h off it: f = sqrt((4 k b^2 - M_C g h) / I_Cr) / 2 pi.
double carbody_frequency(const std::string& dof, const std::string& options) {
  std::string t = "[car]\ndescription = \"carbody on four springs\"\n"
                  "[[body]]\nname = \"carbody\"\ntype = \"flexible_carbody\"\nposition = [0.0, 0.0, 0.72]\n"
                  "cg_height = 1.75\nmass = 92915.0\npitch_inertia = 1684568.3\nroll_inertia = 94850.7\n"
                  "length = 14.75\nmode_length = 11.89\nbending_stiffness = 3e8\ntorsional_stiffness = 2e8\n"
                  + options;
  for (const char* x : {"5.945", "-5.945"})
    for (const char* y : {"1.0", "-1.0"})
      t += std::string("[[connector]]\nname = \"spring_") + x + "_" + y +
           "\"\ntype = \"linear_spring\"\na = \"carbody\"\nb = \"ground\"\npoint = [" + x + ", " + y +
           ", 0.72]\ndirection = \"vertical\"\nstiffness = 1e6\n";
  const Model m = test::inline_model("four_springs", t);
  const ModalResult r = modal_analysis(m);
  EXPECT_TRUE(r.equilibrium.found) << r.equilibrium.status;
  for (const Mode& md : r.modes)
    if (md.oscillatory && !md.dominant.empty() && md.dominant[0].dof == dof) return md.frequency;
  ADD_FAILURE() << "no mode of " << dof;
  return 0.0;
}

TEST(CorrectedPhysics, GravityStiffnessLowersTheRollFrequencyByHand) {
  const double TWO_PI = 2.0 * std::acos(-1.0), Mgh = 92915.0 * 9.80665 * 1.75;
  // 4 k b^2 = 4e6 N m/rad; M_C g h = 1.5946e6 N m/rad: 1.0335 Hz without, 0.8015 Hz with.
  const double f0 = std::sqrt(4e6 / 94850.7) / TWO_PI, fg = std::sqrt((4e6 - Mgh) / 94850.7) / TWO_PI;
  EXPECT_NEAR(f0, 1.0335, 1e-4);
  EXPECT_NEAR(fg, 0.8015, 1e-4);
  // 1e-7 relative: the modes test's bound for central differences of linear forces.
  EXPECT_NEAR(carbody_frequency("carbody.roll", "gravity_stiffness = false\n"), f0, 1e-7 * f0);
  EXPECT_NEAR(carbody_frequency("carbody.roll", "gravity_stiffness = true\n"), fg, 1e-7 * fg);
}

TEST(CorrectedPhysics, TorsionLoadFactorOneGivesTheVirtualWorkStiffness) {
  // Same car. A spring at (+-L_cen/2, +-b) moves by +-b r / 2 under the twist r, so the four
  // give k b^2 = 1e6 N m on r by virtual work; the listing's factor 2 doubles it. With the
  // modal TWIST = GJ / (LRATIO^2 L_car) = 2.0866e7 and the modal inertia I_Cr / (12 LRATIO^2)
  // = 12 164 kg m^2: f = sqrt((TWIST + factor k b^2) / I_r) / 2 pi = 6.7480 Hz (1), 6.9006 Hz (2).
  const double TWO_PI = 2.0 * std::acos(-1.0), LR2 = (11.89 / 14.75) * (11.89 / 14.75);
  const double twist = 2e8 / (LR2 * 14.75), Ir = 94850.7 / (12.0 * LR2);
  const double f1 = std::sqrt((twist + 1e6) / Ir) / TWO_PI, f2 = std::sqrt((twist + 2e6) / Ir) / TWO_PI;
  EXPECT_NEAR(f1, 6.7480, 1e-4);
  EXPECT_NEAR(f2, 6.9006, 1e-4);
  // The torsion damping (300 000 N m s) leaves |lambda| = sqrt(K / M) of a single DOF.
  EXPECT_NEAR(carbody_frequency("carbody.torsion", "torsion_load_factor = 1.0\n"), f1, 1e-7 * f1);
  EXPECT_NEAR(carbody_frequency("carbody.torsion", "torsion_load_factor = 2.0\n"), f2, 1e-7 * f2);
}

// ---- [options] set: errors named at the key.
// An overlay of the listing car, as text (its `extends` resolved in the assemblies folder).
LoadResult listing_overlay(const std::string& set_lines) {
  return load_assembly_text("extends = \"listing_car.toml\"\n[options.set]\n" + set_lines, "car.toml", {},
                            RAILCAR_ASSEMBLIES_DIR);
}

std::string load_errors(const std::string& set_lines) {
  const LoadResult r = listing_overlay(set_lines);
  return r.ok() ? "" : r.diagnostics.text();
}

TEST(OptionsSet, RejectsUnknownTypesKeysWordsAndOutOfRangeNumbers) {
  EXPECT_NE(load_errors("\"clearance_sprung.law\" = \"continuous\"\n").find("not TYPE.KEY of a built-in component type"),
            std::string::npos);
  EXPECT_NE(load_errors("\"sidebearer.lawn\" = \"continuous\"\n").find("'sidebearer' has no parameter or choice 'lawn'"),
            std::string::npos);
  EXPECT_NE(load_errors("\"sidebearer.law\" = \"smooth\"\n").find("'smooth' is not one of continuous, listing"),
            std::string::npos);
  EXPECT_NE(load_errors("\"flexible_carbody.torsion_load_factor\" = -1.0\n").find("out of range"), std::string::npos);
  EXPECT_EQ(load_errors("\"flexible_carbody.gravity_stiffness\" = true\n"), "");
}

TEST(OptionsSet, SetsTheKeyOnEveryComponentOfTheType) {
  const Model m = test::assembled(listing_overlay("\"slider_friction.breakaway_force\" = 12345.0\n"));
  const ConnectorBatch& b = m.batch(ConnectorType::slider_friction);
  ASSERT_EQ(b.count, 8);
  for (int i = 0; i < b.count; ++i) EXPECT_EQ(b.param(i, "breakaway_force"), 12345.0) << b.names[i];
}

// ---- Integrated friction memory.
// A 1000 kg block on a lateral spring k = 1e5 N/m (omega = 10 rad/s) and a lateral
// friction wedge F_C = 1000 N to ground, released from x0 = 0.105 m. Coulomb free
// vibration (Den Hartog): each half cycle ends 2 F_C / k = 0.02 m closer to the
// centre, 0.105 -> -0.085 -> 0.065 -> -0.045 -> 0.025 -> -0.005, and there it stays
// (|k x| = 500 N < F_C). Vertically it hangs on two springs, decoupled.
std::string block_on_wedge(const std::string& memory) {
  std::string t = "[car]\ndescription = \"block on a friction wedge\"\n[solver]\nnumerics = \"listing\"\n"
                  "[initial_state]\n\"block.lateral\" = 0.105\n"
                  "[[body]]\nname = \"block\"\ntype = \"bolster\"\nposition = [0.0, 0.0, 0.5]\nmass = 1000.0\n"
                  "roll_inertia = 400.0\n";
  for (const char* side : {"right", "left"})
    t += std::string("[[connector]]\nname = \"hang_") + side +
         "\"\ntype = \"linear_spring\"\na = \"block\"\nb = \"ground\"\npoint = [0.0, " +
         (side[0] == 'r' ? "-1.0" : "1.0") + ", 0.5]\ndirection = \"vertical\"\nstiffness = 1e5\n";
  t += "[[connector]]\nname = \"spring\"\ntype = \"linear_spring\"\na = \"block\"\nb = \"ground\"\n"
       "point = [0.0, 0.0, 0.5]\ndirection = \"lateral\"\nstiffness = 1e5\n"
       "[[connector]]\nname = \"wedge\"\ntype = \"slider_friction\"\na = \"block\"\nb = \"ground\"\n"
       "point = [0.0, 0.0, 0.5]\ndirection = \"lateral\"\nstiffness = 1e9\nbreakaway_force = 1000.0\n"
       "memory = \"" + memory + "\"\n";
  return t;
}

TEST(IntegratedFriction, CoulombFreeVibrationLosesFourFcOverKPerCycleAndStops) {
  const Model m = test::inline_model("block_on_wedge", block_on_wedge("integrated"));
  ASSERT_EQ(m.integrated_slip.size(), 1u);
  const int y = m.dof("block.lateral");
  double first_min = 0.0;
  RunSettings s;
  s.step = 1e-4;
  s.duration = 3.0;
  s.on_step = [&](double t, const std::vector<double>& st, const Data&) {
    if (t < 0.4) first_min = std::min(first_min, st[y]);  // first half period pi/omega = 0.314 s
  };
  FlatRail rail(m.rail_channels);
  const RunOutput out = run(m, rail, s);
  ASSERT_EQ(out.status, RunStatus::completed);
  // Tolerance 1e-5 m: the friction spring's elastic travel 2 F_C / K_F = 2e-6 m and its
  // undamped ringing (~1e-6 m) at each reversal; RK4 at omega h = 1e-3 adds ~1e-10.
  EXPECT_NEAR(first_min, -0.085, 1e-5);
  EXPECT_NEAR(out.y[y], -0.005, 1e-5);  // at rest after 5 half cycles (1.57 s)
  EXPECT_NEAR(out.y[m.nq + y], 0.0, 2e-3);  // only the wedge spring's ringing is left: 1e-6 m x 1000 rad/s
}

TEST(IntegratedFriction, AnEvaluationReadsTheMemoryWithoutWritingIt) {
  // Sliding state (d = 0.01 m, v = 0.5 m/s, memory 0): the listing's memory jumps at the
  // evaluation itself; the integrated one stays and reports ds/dt = -v instead.
  for (const std::string memory : {"integrated", "numerics"}) {
    const Model m = test::inline_model("block_" + memory, block_on_wedge(memory));
    Data d(m);
    std::vector<double> st(2 * m.nq, 0.0), ydot(2 * m.nq);
    st[m.dof("block.lateral")] = -0.01;  // d = u_ground - u_block = +0.01
    st[m.nq + m.dof("block.lateral")] = -0.5;  // v = +0.5
    derivative(m, d, st.data(), ydot.data());
    derivative(m, d, st.data(), ydot.data());
    if (memory == "integrated") {
      EXPECT_EQ(d.slip[0], 0.0);
      EXPECT_EQ(d.slip_rate[0], -0.5);
      EXPECT_EQ(d.force[static_cast<int>(ConnectorType::slider_friction)][0], 1000.0);
    } else {
      EXPECT_DOUBLE_EQ(d.slip[0], 1000.0 / 1e9 - 0.01);  // s = F_C / K_F - d, overwritten per call
    }
  }
}

}  // namespace
}  // namespace railcar
