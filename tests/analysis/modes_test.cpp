// Linearisation and modes (core/analysis/modes.hpp) against hand calculations:
// a body on springs (exact), the carbody's bending and bounce from EI and the
// listing's mass matrix (exact on a carbody on springs at the bending nodes;
// approximate on the listing car), the roll of a rigid car on four spring groups
// (exact), and the listing car's roll on its centreplates (approximate).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/analysis/modes.hpp"
#include "cli/equilibrium_command.hpp"
#include "cli/modes_command.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string spring(const std::string& name, const std::string& body, double x, double y, double z,
                   const std::string& dir, double k) {
  char b[512];
  std::snprintf(b, sizeof b,
                "[[connector]]\nname = \"%s\"\ntype = \"linear_spring\"\na = \"%s\"\nb = \"ground\"\npoint = [%.17g, "
                "%.17g, %.17g]\ndirection = \"%s\"\nstiffness = %.17g\n",
                name.c_str(), body.c_str(), x, y, z, dir.c_str(), k);
  return b;
}

/// "v1", "v2", ...: connector names without string concatenation (GCC 12's
/// -Wrestrict false positive on operator+ of short strings).
std::string numbered(char prefix) {
  static int n = 0;
  char b[32];
  std::snprintf(b, sizeof b, "%c%d", prefix, ++n);
  return b;
}

const Mode& named(const std::vector<Mode>& modes, const std::string& prefix) {
  for (const Mode& m : modes)
    if (m.name.compare(0, prefix.size(), prefix) == 0) return m;
  ADD_FAILURE() << "no mode named " << prefix;
  return modes.front();
}

/// Roots omega^2 of det(K - w2 M) = 0 for 2x2 K, M.
std::pair<double, double> roots2(double k11, double k12, double k22, double m11, double m12, double m22) {
  const double a = m11 * m22 - m12 * m12, b = -(k11 * m22 + k22 * m11 - 2 * k12 * m12), c = k11 * k22 - k12 * k12;
  const double s = std::sqrt(b * b - 4 * a * c);
  return {(-b - s) / (2 * a), (-b + s) / (2 * a)};
}

double hz(double w2) { return std::sqrt(w2) / (2 * kPi); }

// Central differences of piecewise-linear forces are exact up to round-off,
// eps |Q| / h ~ 1e-16 * 1e6 N / 1e-8 m = 1e-2 N/m against stiffnesses of 1e5
// and more: 1e-7 relative, with margin, for every exact comparison below.
constexpr double kExact = 1e-7;

TEST(Modes, ABodyOnSpringsHasTheHandFrequenciesAndDampingRatio) {
  const double m = 1000.0, I = 400.0, k = 1e5, kl = 2e5, b = 1.0, c = 3000.0;
  std::string toml = "[car]\ndescription = \"body on springs\"\n[[body]]\nname = \"block\"\ntype = \"bolster\"\n"
                     "position = [0.0, 0.0, 0.5]\nmass = 1000.0\nroll_inertia = 400.0\n";
  toml += spring("right", "block", 0, -b, 0.5, "vertical", k) + spring("left", "block", 0, b, 0.5, "vertical", k) +
          spring("lateral", "block", 0, 0, 0.5, "lateral", kl);
  toml += "[[connector]]\nname = \"damper\"\ntype = \"viscous_damper\"\na = \"block\"\nb = \"ground\"\n"
          "point = [0.0, 0.0, 0.5]\ndirection = \"vertical\"\ndamping = 3000.0\n";
  const Model model = test::inline_model("body_modes", toml);
  const ModalResult r = modal_analysis(model);
  ASSERT_TRUE(r.equilibrium.found) << r.equilibrium.status;
  ASSERT_EQ(r.modes.size(), 3u);
  const Mode& bounce = named(r.modes, "block bounce");
  // A damped single DOF: |lambda|^2 = k/m exactly, zeta = c / (2 sqrt(k m)).
  EXPECT_NEAR(bounce.frequency, hz(2 * k / m), kExact * bounce.frequency);
  EXPECT_NEAR(bounce.damping_ratio, c / (2 * std::sqrt(2 * k * m)), kExact);
  EXPECT_NEAR(named(r.modes, "block roll").frequency, hz(2 * k * b * b / I), kExact * hz(2 * k * b * b / I));
  EXPECT_EQ(named(r.modes, "block roll").damping_ratio, 0.0);  // the damper is on the roll axis
  EXPECT_NEAR(named(r.modes, "block lateral").frequency, hz(kl / m), kExact * hz(kl / m));
  EXPECT_EQ(bounce.dominant.size(), 1u);
  EXPECT_NEAR(bounce.dominant[0].fraction, 1.0, 1e-12);
}

/// The listing car's carbody alone on four vertical springs at the nodes of the
/// bending shape (x = +-LCEN/2, where cos(pi x/LCEN) = 0) and two lateral
/// springs at the cg: bounce and bending couple through the mass only.
std::string carbody_on_springs(const std::string& numerics, double k) {
  std::string t = "[car]\ndescription = \"carbody on springs\"\n[solver]\nnumerics = \"" + numerics +
                  "\"\n[[body]]\nname = \"carbody\"\ntype = \"flexible_carbody\"\nposition = [0.0, 0.0, 0.72]\n"
                  "cg_height = 1.75\nmass = 92915.0\npitch_inertia = 1684568.3072916667\nroll_inertia = "
                  "94850.72916666667\nlength = 14.75\nmode_length = 11.89\nbending_stiffness = 3.0e8\n"
                  "torsional_stiffness = 2.0e8\n";
  for (double x : {5.945, -5.945})
    for (double y : {0.178, -0.178}) t += spring(numbered('v'), "carbody", x, y, 0.72, "vertical", k);
  for (double x : {5.945, -5.945}) t += spring(numbered('l'), "carbody", x, 0.0, 2.47, "lateral", 1e7);
  return t;
}

struct Bending {  // listing: STIFF = .4120 EI pi^4 / (LRATIO^4 LCAR^3), modal mass .4118 MC, coupling .4765 MC
  double MC = 92915.0, EI = 3e8, LCAR = 14.75, LCEN = 11.89;
  double stiff() const {
    const double lr = LCEN / LCAR;
    return 0.4120 * EI * std::pow(kPi, 4) / (std::pow(lr, 4) * std::pow(LCAR, 3));
  }
};

TEST(Modes, CarbodyBendingAndBounceFollowFromEIAndTheListingMassMatrix) {
  const Bending B;
  const double k = 1.78e7;  // per spring: 4k = 7.1e7, the listing car's locked suspension in series
  // Uncoupled: f = sqrt(STIFF / 0.4118 MC) / 2 pi = 2.425 Hz (docs/term-listing.md "about 2.4 Hz").
  EXPECT_NEAR(hz(B.stiff() / (0.4118 * B.MC)), 2.4254, 1e-4);
  // Coupled: det(diag(4k, STIFF) - w^2 MC [[1, .4765], [.4765, .4118]]) = 0.
  const auto [w_bend, w_bounce] = roots2(4 * k, 0.0, B.stiff(), B.MC, 0.4765 * B.MC, 0.4118 * B.MC);
  for (const char* numerics : {"exact", "listing"}) {  // listing: the lagged coupling is put back in M
    const Model m = test::inline_model("carbody", carbody_on_springs(numerics, k));
    ModalOptions o;
    o.damping = false;
    const ModalResult r = modal_analysis(m, o);
    ASSERT_TRUE(r.equilibrium.found) << r.equilibrium.status;
    const Mode& bend = named(r.modes, "carbody bending");
    const Mode& bounce = named(r.modes, "carbody bounce");
    EXPECT_NEAR(bend.frequency, hz(w_bend), kExact * bend.frequency) << numerics;
    EXPECT_NEAR(bounce.frequency, hz(w_bounce), kExact * bounce.frequency) << numerics;
    // The coupling is what moves it: 2.22 Hz against the uncoupled 2.43.
    EXPECT_LT(bend.frequency, 0.95 * hz(B.stiff() / (0.4118 * B.MC))) << numerics;
  }
}

TEST(Modes, ARigidCarOnFourSpringGroupsHasTheHandRollFrequencies) {
  // The listing car's carbody and bolsters as one rigid body: M = MC + 2 MB,
  // cg at h_g, I = ICR + 2 IB + the parallel-axis terms; four spring groups at
  // x = +-LCEN/2, y = +-LB/2: vertical KSUSV, lateral KSUSL at the bolster height
  // z_l = 0.60. In (y, phi) at the cg, with e = z_l - h_g (lateral u = y - e phi):
  //   K = [[4 KSUSL, -4 KSUSL e], [-4 KSUSL e, 4 KSUSL e^2 + 4 KSUSV (LB/2)^2]],
  //   M = diag(M, I); no gravitational stiffness (as in the listing).
  const double MC = 92915.0, MB = 619.0, ICR = 94850.72916666667, IB = 249.0, zc = 2.47, zb = 0.60;
  const double M = MC + 2 * MB, hg = (MC * zc + 2 * MB * zb) / M;
  const double I = ICR + 2 * IB + MC * (zc - hg) * (zc - hg) + 2 * MB * (zb - hg) * (zb - hg);
  const double kv = 3.93e6, kl = 1.96e6, half_lb = 1.005, e = zb - hg;
  char head[512];
  std::snprintf(head, sizeof head,
                "[car]\ndescription = \"rigid car\"\n[[body]]\nname = \"car\"\ntype = \"bolster\"\nposition = [0.0, "
                "0.0, %.17g]\nmass = %.17g\nroll_inertia = %.17g\n",
                hg, M, I);
  std::string t = head;
  for (double x : {5.945, -5.945})
    for (double y : {half_lb, -half_lb}) {
      t += spring(numbered('v'), "car", x, y, 0.46, "vertical", kv);
      t += spring(numbered('l'), "car", x, y, zb, "lateral", kl);
    }
  const Model m = test::inline_model("rigid_car", t);
  ModalOptions o;
  o.damping = false;
  const ModalResult r = modal_analysis(m, o);
  ASSERT_TRUE(r.equilibrium.found) << r.equilibrium.status;
  const auto [w_low, w_up] = roots2(4 * kl, -4 * kl * e, 4 * kl * e * e + 4 * kv * half_lb * half_lb, M, 0.0, I);
  // The body type is a bolster (vertical, lateral, roll), so its modes are named "car roll"/"car lateral".
  ASSERT_EQ(r.modes.size(), 3u);
  EXPECT_NEAR(r.modes[0].frequency, hz(w_low), kExact * hz(w_low));
  EXPECT_NEAR(r.modes[2].frequency, hz(w_up), kExact * hz(w_up));
  EXPECT_NEAR(named(r.modes, "car bounce").frequency, hz(4 * kv / M), kExact * hz(4 * kv / M));
  std::printf("rigid car: lower-centre roll %.4f Hz, upper-centre roll %.4f Hz (hand %.4f, %.4f)\n",
              r.modes[0].frequency, r.modes[2].frequency, hz(w_low), hz(w_up));
}

TEST(Modes, ListingCarLowestModesAgainstHandEstimates) {
  const Model m = test::shipped("listing_car.toml");
  ModalOptions o;
  o.damping = false;
  o.friction = FrictionLinearisation::locked;
  const ModalResult r = modal_analysis(m, o);
  ASSERT_TRUE(r.equilibrium.found) << r.equilibrium.status;
  std::printf("%s", modes_report(r).c_str());
  // Roll, wedges locked: the nests (K_F = 1e9 in parallel) and the lateral
  // wedges are stiff, so the car rolls on its centreplate edges (DCEN/2 = 0.178 m)
  // in series with the wheels, about the centreplate plane, 1.75 m below the cg:
  //   w^2 = k_roll / (ICR + MC LCGCAR^2),
  //   1/k_roll = 1/(4 KCENV (DCEN/2)^2) + 1/(8 KRAIL (LW/2)^2) + 1/(4 (KSUSV + KSUSFV) (LB/2)^2).
  // Neglected: the lateral compliance (centreplate 4 x 3.71e8, wedges 4 x 1e9 N/m
  // against an inertia force ~MC w^2 1.75 m per rad: ~0.2 %), the truck bodies'
  // inertia (bolsters 2 x 249 kg m^2 at 0.12 m, wheelsets 4 x 850 kg m^2 at
  // roll ~1/15 of the car's: ~0.1 %) and the shift of the roll centre (the
  // mode's is 1.76 m below the cg). Tolerance 1 %.
  const double k_roll = 1.0 / (1.0 / (4 * 3.75e7 * 0.178 * 0.178) + 1.0 / (8 * 1.75e7 * 0.715 * 0.715) +
                               1.0 / (4 * (3.93e6 + 1e9) * 1.005 * 1.005));
  const double f_roll = hz(k_roll / (94850.72916666667 + 92915.0 * 1.75 * 1.75));
  const Mode& roll = r.modes[0];
  EXPECT_EQ(roll.name.compare(0, 17, "lower-centre roll"), 0) << roll.name;
  EXPECT_NEAR(roll.frequency, f_roll, 0.01 * f_roll);
  // Bending and bounce: the 2-DOF of the previous test with 4k the locked
  // suspension in series (centreplates 4 KCENV, nests, wheels 8 KRAIL). The car's
  // bolsters, sideframes and wheelsets (8 % of MC) are left out: they lower the
  // bounce by ~3 % and the bending, which couples to the bounce through the
  // 0.4765 MC mass term, by less. Tolerances 1 % (bending), 4 % (bounce).
  const Bending B;
  const double kz = 1.0 / (1.0 / (4 * 3.75e7) + 1.0 / (4 * (3.93e6 + 1e9)) + 1.0 / (8 * 1.75e7));
  const auto [w_bend, w_bounce] = roots2(kz, 0.0, B.stiff(), B.MC, 0.4765 * B.MC, 0.4118 * B.MC);
  EXPECT_NEAR(named(r.modes, "carbody bending").frequency, hz(w_bend), 0.01 * hz(w_bend));
  EXPECT_NEAR(named(r.modes, "carbody bounce").frequency, hz(w_bounce), 0.04 * hz(w_bounce));
  std::printf("hand: roll %.4f Hz, bending %.4f Hz, bounce %.4f Hz\n", f_roll, hz(w_bend), hz(w_bounce));
  // The lowest two modes by name: the roll, then the bending.
  EXPECT_EQ(r.modes[1].name, "carbody bending");
}

TEST(Modes, ListingCarSlidingFrictionPrint) {
  const Model m = test::shipped("listing_car.toml");
  ModalOptions o;
  o.friction = FrictionLinearisation::sliding;
  const ModalResult r = modal_analysis(m, o);
  ASSERT_TRUE(r.equilibrium.found) << r.equilibrium.status;
  std::printf("%s", modes_report(r).c_str());
  // Sliding wedges: the suspension is softer, so roll and bounce drop against locked.
  ModalOptions lo;
  lo.friction = FrictionLinearisation::locked;
  const ModalResult l = modal_analysis(m, lo);
  EXPECT_LT(r.modes[0].frequency, l.modes[0].frequency);
  EXPECT_LT(named(r.modes, "carbody torsion").frequency, named(l.modes, "carbody torsion").frequency);
}

// Issue #14: locked, the wedges' K_F = 1e9 N/m stands in parallel with each
// nest, so a 30 % stiffer nest (KSUSV x 1.3 on both trucks, through --set as a
// user would) leaves the modes as they were; sliding (the default) the nests act
// and the carbody bounce and lower-centre roll rise. Undamped: with the Stucki
// dampers linearised at C1/2 = 1.75e6 N s/m the nests (3.93e6 N/m) are bypassed
// above K / C ~ 0.4 Hz, and the damped sliding modes barely move either
// (bounce 7.055 -> 7.045 Hz; docs/model.md). Bounds: the nest stands in series
// with the wheels and centreplates, so a mode on it rises by less than the
// sqrt(1.3) = 14 % of the nest alone; by more than 1 % if it carries a fair
// share (hand-run: bounce x 1.069, lower-centre roll x 1.026).
TEST(Modes, AStifferNestChangesTheSlidingModesAndNotTheLockedOnes) {
  const std::filesystem::path file = std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "listing_car.toml";
  LoadOptions stiff;
  stiff.sets = {"truck.lead.parameters.KSUSV=5.109e6", "truck.trailing.parameters.KSUSV=5.109e6"};  // 1.3 x 3.93e6
  const Model stock = test::load_model(file), stiffer = test::assembled(load_assembly(file, stiff));
  EXPECT_EQ(ModalOptions{}.friction, FrictionLinearisation::sliding);  // the default
  ModalOptions sliding_o;
  sliding_o.damping = false;
  const ModalResult s0 = modal_analysis(stock, sliding_o), s1 = modal_analysis(stiffer, sliding_o);
  ModalOptions locked = sliding_o;
  locked.friction = FrictionLinearisation::locked;
  const ModalResult l0 = modal_analysis(stock, locked), l1 = modal_analysis(stiffer, locked);
  for (const ModalResult* r : {&s0, &s1, &l0, &l1}) ASSERT_TRUE(r->equilibrium.found) << r->equilibrium.status;
  for (const char* mode : {"lower-centre roll", "carbody bounce"}) {
    const double sliding = named(s1.modes, mode).frequency / named(s0.modes, mode).frequency;
    const double locked_ratio = named(l1.modes, mode).frequency / named(l0.modes, mode).frequency;
    EXPECT_GT(sliding, 1.01) << mode;
    EXPECT_LT(sliding, std::sqrt(1.3)) << mode;
    // Locked: 3.93e6 against 1e9 in parallel, a 0.12 % stiffer nest group at most: 0.06 % in f.
    EXPECT_NEAR(locked_ratio, 1.0, 1e-3) << mode;
    std::printf("%s: x %.4f sliding, x %.6f locked\n", mode, sliding, locked_ratio);
  }
}

}  // namespace
}  // namespace railcar

namespace railcar {
namespace {

TEST(ModesCommand, ExitCodesForACarWithRestOneWithoutAndBadArguments) {
  const std::string dir = RAILCAR_ASSEMBLIES_DIR;
  EXPECT_EQ(modes_command({dir + "/listing_car.toml", "--friction", "sliding"}), 0);
  EXPECT_EQ(equilibrium_command({dir + "/listing_car.toml"}), 0);
  EXPECT_EQ(modes_command({dir + "/table4_car.toml"}), 3);  // no rest: the status says why
  EXPECT_EQ(modes_command({dir + "/listing_car.toml", "--friction", "stuck"}), 2);
  EXPECT_EQ(modes_command({}), 2);
  EXPECT_EQ(modes_command({dir + "/listing_car.toml", "--set", "truck.lead.parameters.KSUSV=5.109e6"}), 0);
}

}  // namespace
}  // namespace railcar
