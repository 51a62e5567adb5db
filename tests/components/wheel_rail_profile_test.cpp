// The profile contact law (components/connectors/wheel_rail_profile.hpp)
// against hand values on the analytical pair, a 1:20 cone on knife-edge rails
// 2 b = 1.43 m apart (assemblies/profiles/conical_wheel.csv, knife_edge_rail.csv),
// r0 = 0.4572 m, W = 1e5 N, V = 20 m/s:
// - its creep coefficients are Kalker's C11, C22, C23 on the Hertz ellipse of
//   each wheel's normal load W / (2 cos atan lambda) (A = cos(atan lambda) / (2 r0),
//   B = 1 / (2 R), R the stated 10 in crown radius of the knife edge);
// - centred (y = 0), for any rates and yaw, it is wheel_rail_creep with spin and
//   those coefficients (f33 = 0): the contact-angle parts of spin cancel;
// - off centre its forces are the hand sums over the two contacts that the
//   contact geometry finds (rolling radii, lever arms, contact angles): the
//   normal forces' push (W/2)(tan delta_R - tan delta_L), the contact angles'
//   spin creep and the cone's yaw moment -2 f11 b lambda_e y / r0;
// - saturation is Shen-Hedrick-Elkins per wheel on mu N;
// - bad profile files are refused with the file's position.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "components/connectors/connector_types.hpp"
#include "core/contact/contact_geometry.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/kalker_coefficients.hpp"
#include "core/contact/profile.hpp"
#include "tests/components/law_call.hpp"
#include "tests/components/profile_law_parameters.hpp"

namespace railcar {
namespace {

using P = WheelRailProfile;
constexpr double kLambda = 0.05, kB = 0.715, kR0 = 0.4572, kW = 1e5, kV = 20.0, kMu = 0.3, kE = 2.1e11, kNu = 0.3,
                 kCrown = 0.254;

/// The law's parameters for the cone on knife edges.
std::vector<double> cone_parameters() {
  return profile_law_parameters("conical_wheel.csv", "knife_edge_rail.csv", 2.0 * kB, 0.0, 0.012, kV);
}

LawOutput<2> forces(const std::vector<double>& p, int mode, double y, double psi, double yd, double psid) {
  return P::evaluate(p.data(), mode, {{-y, -psi}, {-yd, -psid}, 0.0});
}

/// Kalker's coefficients of one cone wheel on the knife edge, by hand from the library's pieces.
contact::CreepCoefficients cone_coefficients() {
  const double delta = std::atan(kLambda);
  const double N = 0.5 * kW / std::cos(delta);
  const contact::ContactEllipse e =
      contact::hertz_ellipse(0.5 * std::cos(delta) / kR0, 0.5 / kCrown, N, kE, kNu);
  return contact::creep_coefficients(kE / (2.0 * (1.0 + kNu)), e.a, e.b, contact::kalker_coefficients(e.a / e.b, kNu));
}

TEST(WheelRailProfile, IsInTheTypeListWithATabulatedTableAndTheProfileTexts) {
  const ConnectorTypeInfo& info = connector_info(ConnectorType::wheel_rail_profile);
  EXPECT_NE(info.tabulate, nullptr);
  EXPECT_EQ(info.speed_slot, P::kSpeed);
  ASSERT_EQ(info.schema().texts.size(), 2u);
  EXPECT_TRUE(info.schema().texts[0].is_path);
  // The two laws read from profile files (the elastic wheel law's per-wheel table: wheel_rail_elastic_test.cpp).
  for (const ConnectorTypeInfo& t : connector_types())
    if (t.type != ConnectorType::wheel_rail_profile && t.type != ConnectorType::wheel_rail_elastic) {
      EXPECT_EQ(t.tabulate, nullptr) << t.name;
    }
}

TEST(WheelRailProfile, CentreRowHasKalkersCoefficientsOnTheHertzEllipse) {
  const std::vector<double> p = cone_parameters();
  EXPECT_NEAR(p[P::kHalfWidth], 0.012, 1e-15);
  const int centre = P::kRows / 2;
  const contact::CreepCoefficients f = cone_coefficients();
  EXPECT_NEAR(P::at(p.data(), centre, 0.0, P::kF11L) / f.f11, 1.0, 1e-9);
  EXPECT_NEAR(P::at(p.data(), centre, 0.0, P::kF22R) / f.f22, 1.0, 1e-9);
  EXPECT_NEAR(P::at(p.data(), centre, 0.0, P::kF23L) / f.f23, 1.0, 1e-9);
  // Of the order of a loaded freight wheel's (1e6..1e7 N): a sanity bound, not a reference value.
  EXPECT_GT(f.f11, 1e6);
  EXPECT_LT(f.f11, 1e8);
  EXPECT_NEAR(P::at(p.data(), centre, 0.0, P::kArmL), kB, 1e-12);
  EXPECT_NEAR(P::at(p.data(), centre, 0.0, P::kPush), 0.0, 1e-9);
}

// Centred on the cone the law is wheel_rail_creep with spin (its creep in the
// track plane) up to the contact plane's small-angle terms (contact_plane.hpp),
// derived here with c = cos(delta), delta = atan(lambda) on both wheels, the
// contact-angle spins -+ sin(delta)/r0 cancelling in the sums as before:
//   eta = y'/(V c) - psi c on both wheels (the contact point sliding along its
//   rail), F_t = -f22 eta - f23 (psi'/V -+ sin(delta)/r0), lateral c F_t:
//   F = -2 f22 (y'/V - psi c^2) - 2 f23 c psi'/V,
//   M = (wheel_rail_creep's longitudinal part) + 2 f23 (y'/(V c) - psi c),
// so the law less wheel_rail_creep is exactly
//   dF = 2 f22 psi (c^2 - 1) + 2 f23 (1 - c) psi'/V,
//   dM = 2 f23 (y'/V (1/c - 1) + psi (1 - c)):
// terms of order delta^2 = 2.5e-3 (1 - c^2 = sin^2 delta = 2.49e-3, 1 - c =
// 1.25e-3, 1/c - 1 = 1.25e-3 on the 1:20 cone), which the sums below carry to
// the old test's 1e-9 (rounding in the table's coefficients and the sums).
TEST(WheelRailProfile, CentredItIsTheLinearCreepLawWithSpinToTheContactPlanesSmallAngleOrder) {
  const std::vector<double> p = cone_parameters();
  const contact::CreepCoefficients f = cone_coefficients();
  const double c = std::cos(std::atan(kLambda));
  // wheel_rail_creep's parameters: f11, f22, f23, f33 = 0, lambda, r0, b, W, mu, V.
  const double q[] = {f.f11, f.f22, f.f23, 0.0, kLambda, kR0, kB, kW, kMu, kV};
  int moved = 0;
  for (const auto& m : {std::vector<double>{0.0, 0.002, 0.1, 0.0}, std::vector<double>{0.0, 0.0, 0.0, 0.04},
                        std::vector<double>{0.0, -0.001, 0.05, -0.02}}) {
    const double psi = m[1], yd = m[2], psid = m[3];
    const LawOutput<2> got = forces(p, 0, m[0], psi, yd, psid);
    const LawOutput<2> lin = call_law<WheelRailCreep>({q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], q[8], q[9]},
                                                      WheelRailCreep::kSpin | WheelRailCreep::kGravitational,
                                                      {{-m[0], -psi}, {-yd, -psid}, 0.0});
    const double dF = 2.0 * f.f22 * psi * (c * c - 1.0) + 2.0 * f.f23 * (1.0 - c) * psid / kV;
    const double dM = 2.0 * f.f23 * (yd / kV * (1.0 / c - 1.0) + psi * (1.0 - c));
    EXPECT_NEAR(got.f[0], lin.f[0] + dF, 1e-9 * std::fabs(lin.f[0]) + 1e-6);
    EXPECT_NEAR(got.f[1], lin.f[1] + dM, 1e-9 * std::fabs(lin.f[1]) + 1e-6);
    // The small-angle terms are there, and of the derived order: at most sin^2(delta) of the force.
    EXPECT_LE(std::fabs(dF), (1.0 - c * c) * std::fabs(lin.f[0]) + 1e-6);
    if (std::fabs(dF) > 1e3 * (1e-9 * std::fabs(lin.f[0]) + 1e-6)) ++moved;
  }
  EXPECT_EQ(moved, 3);  // each state's lateral force moves by far more than the tolerance
  // By hand: psi = 0.002, y' = 0.1: eta = 0.1/(20 c) - 0.002 c per wheel, F = 2 c F_t = -2 f22 (0.005 -
  // 0.002 c^2), M = 2 f23 eta.
  const LawOutput<2> o = forces(p, 0, 0.0, 0.002, 0.1, 0.0);
  const double F = -2.0 * f.f22 * (0.005 - 0.002 * c * c), eta = 0.1 / (kV * c) - 0.002 * c;
  EXPECT_NEAR(o.f[0], F, 1e-9 * std::fabs(F));
  EXPECT_NEAR(o.f[1], 2.0 * f.f23 * eta, 1e-6);
}

/// Kalker's coefficients of one contact point, by hand from its curvatures and normal load.
contact::CreepCoefficients point_coefficients(const contact::ContactPoint& c) {
  const double N = 0.5 * kW / std::cos(c.contact_angle);
  const contact::ContactEllipse e = contact::hertz_ellipse(0.5 * c.rolling_curvature,
                                                           0.5 * (c.wheel_curvature + 1.0 / kCrown), N, kE, kNu);
  return contact::creep_coefficients(kE / (2.0 * (1.0 + kNu)), e.a, e.b, contact::kalker_coefficients(e.a / e.b, kNu));
}

TEST(WheelRailProfile, OffCentreTheRollingRadiiContactAnglesAndSpinFromTheGeometry) {
  const std::vector<double> p = cone_parameters();
  const double y = 0.001;  // on a table row (the rows are 0.2 mm apart)
  // The contact at y from the contact geometry itself, and each wheel's forces by hand.
  const contact::ContactState s = cone_contact(y, kR0, kB);
  const contact::ContactPoint &L = s.left.contact, &R = s.right.contact;
  const contact::CreepCoefficients fl = point_coefficients(L), fr = point_coefficients(R);
  // Lateral: the normal forces' push and the spin creep of the contact angles (psi' = 0):
  // F_t,L = -f23,L (-sin delta_L / r0), F_t,R = -f23,R (sin delta_R / r0), each along its contact's
  // lateral tangent, so cos(delta) of it laterally (contact_plane.hpp).
  const double push = 0.5 * kW * (std::tan(R.contact_angle) - std::tan(L.contact_angle));
  const double spin = fl.f23 * std::sin(L.contact_angle) * std::cos(L.contact_angle) / kR0 -
                      fr.f23 * std::sin(R.contact_angle) * std::cos(R.contact_angle) / kR0;
  // Yaw: xi_x = -(r - r0) / r0 on each wheel, M_z = -b_L F_x,L + b_R F_x,R, F_x = -f11 xi_x.
  const double fxl = fl.f11 * (L.rolling_radius - kR0) / kR0, fxr = fr.f11 * (R.rolling_radius - kR0) / kR0;
  const double yaw = -(L.lateral - y) * fxl + (y - R.lateral) * fxr;
  const LawOutput<2> o = forces(p, 0, y, 0.0, 0.0, 0.0);
  EXPECT_NEAR(o.f[0], push + spin, 1e-7 * std::fabs(push));
  EXPECT_NEAR(o.f[1], yaw, 1e-7 * std::fabs(yaw));
  // The cone's linear statements, with its effective conicity lambda_e = (r_L - r_R) / 2y (the knife
  // edge's roll raises it: Delta r = 2 lambda (y cos phi + z_c sin phi), docs/lateral.md, with z_c ~ r0 and
  // phi = lambda_e y / b, so lambda_e = lambda / (1 - lambda r0 / b) to first order in y):
  // M_z = -2 f11 b lambda_e y / r0 to second order (the lever arms' -+y and the coefficients' difference
  // cancel to first order), and the push is -W phi (1 + lambda^2) to second order in phi.
  const double lambda_e = (L.rolling_radius - R.rolling_radius) / (2.0 * y);
  EXPECT_NEAR(lambda_e / (kLambda / (1.0 - kLambda * kR0 / kB)), 1.0, 1e-4);
  const contact::CreepCoefficients f = cone_coefficients();
  EXPECT_NEAR(o.f[1] / (-2.0 * f.f11 * kB * lambda_e * y / kR0), 1.0, 1e-4);
  EXPECT_NEAR(push / (-kW * s.roll * (1.0 + kLambda * kLambda)), 1.0, 1e-6);
}

TEST(WheelRailProfile, SaturatesEachWheelOnMuN) {
  const std::vector<double> p = cone_parameters();
  const contact::CreepCoefficients f = cone_coefficients();
  // A large lateral creepage, psi = 0.02: eta = -0.02 c in each contact's plane (c = cos delta), the
  // tangential force f22 0.02 c per wheel, of which c acts laterally (contact_plane.hpp).
  const LawOutput<2> lin = forces(p, 0, 0.0, 0.02, 0.0, 0.0);
  const LawOutput<2> sat = forces(p, P::kSaturation, 0.0, 0.02, 0.0, 0.0);
  const double c = std::cos(std::atan(kLambda)), N = 0.5 * kW / c;
  EXPECT_NEAR(lin.f[0], 2.0 * f.f22 * 0.02 * c * c, 1e-9 * std::fabs(lin.f[0]));
  const double beta = f.f22 * 0.02 * c / (kMu * N);  // per wheel, on the tangential force
  const double factor = beta > 3.0 ? 1.0 / beta : 1.0 - beta / 3.0 + beta * beta / 27.0;
  EXPECT_NEAR(sat.f[0], lin.f[0] * factor, 1e-9 * std::fabs(lin.f[0]));
  EXPECT_LE(std::fabs(sat.f[0]), 2.0 * kMu * N * c * (1.0 + 1e-12));
}

// A saturated flange's L/V is Nadal's (contact_plane.hpp; docs/lateral.md
// "Creepages and creep forces in the contact plane"): the new AAR-1B on 136 RE,
// the wheelset at the table's row where the left wheel's contact is steepest
// (on its flange, 64 deg), the lateral creepage saturated towards the field
// side (the rail's creep force on the wheel up the flange: psi = 0.05, eta =
// -psi cos(delta)) with f11 and f23 zeroed (no longitudinal or spin creep
// force), Shen-Hedrick-Elkins above beta = 3 gives |F_t| = mu N exactly, so
// with N = (W/2)/cos(delta) along the normal and F_t along the tangent:
//   L = N sin d - mu N cos d (flange-ward),  V = N cos d + mu N sin d,
//   L/V = (tan d - mu) / (1 + mu tan d),
// to rounding (1e-12 relative: a few products and one sqrt each way). The
// right wheel the mirror (-y, -psi). Nadal's identity holds only with the
// vertical part s F_t sin(d) in V and the lateral part F_t cos(d) in L: the
// track-plane law (before 2026-12-25) gave tan d - mu / cos d, and a flipped
// vertical sign (1 - mu tan d) or a cos for the sin give values many percent
// off, checked below to be far outside the tolerance.
TEST(WheelRailProfile, ASaturatedFlangesQuotientIsNadals) {
  std::vector<double> p = profile_law_parameters("aar_1b_wheel.csv", "136re_rail.csv", 1.4351, 40.0, 0.012, kV);
  for (int i = 0; i < P::kRows; ++i)
    for (int c : {P::kF11L, P::kF11R, P::kF23L, P::kF23R}) p[P::kTable + i * P::kColumns + c] = 0.0;
  int best = -1;
  for (int i = P::kRows / 2; i < P::kRows; ++i)
    if (best < 0 || P::row_tan(p.data(), i, 0) > P::row_tan(p.data(), best, 0)) best = i;
  const double y = -p[P::kHalfWidth] + best * p[P::kStep];
  const double d = std::atan(P::row_tan(p.data(), best, 0)), mu = 0.3, half = 0.5 * kW;
  ASSERT_GT(d, 1.0) << "the steepest row is on the flange";  // 64.2 deg near 10.7 mm (docs/lateral.md)
  const double nadal = (std::tan(d) - mu) / (1.0 + mu * std::tan(d));
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;  // the right wheel on its flange: the mirror state
    const LawInput<2> in{{-s * y, -s * 0.05}, {0.0, 0.0}, 0.0};
    // Saturated: beta = f22 |eta| / (mu N) above 3 (SHE's plateau), from the row's own coefficient
    // (the right wheel's at the mirror row).
    const int row = side == 0 ? best : P::kRows - 1 - best;
    const double N = P::row_value(p.data(), row, side == 0 ? P::kNormalL : P::kNormalR);
    ASSERT_NEAR(N, half / std::cos(d), 1e-9 * N);
    const double beta = P::row_value(p.data(), row, side == 0 ? P::kF22L : P::kF22R) * 0.05 * std::cos(d) / (mu * N);
    ASSERT_GT(beta, 3.0);
    // The mirror row: the right wheel's steepest contact at -y (the table's symmetry, to its rounding).
    ASSERT_NEAR(std::atan(P::row_tan(p.data(), P::kRows - 1 - best, 1)), d, 1e-9);
    const WheelPairForces w = P::wheels(p.data(), P::kSaturation, in);
    const double L = -s * w.lateral[side], V = w.vertical[side];  // L flange-ward
    const double dw = w.contact_angle[side];
    const double nadal_here = (std::tan(dw) - mu) / (1.0 + mu * std::tan(dw));
    EXPECT_NEAR(L / V, nadal_here, 1e-12 * nadal_here) << "side " << side << " at " << dw * 180.0 / std::numbers::pi << " deg";
    EXPECT_NEAR(nadal_here, nadal, 1e-9);
    // Its creep force's vertical part is the one V adds to W/2, and what the quotients add to a
    // vertical contact's load (wheel_forces.cpp): mu N sin(d), up.
    EXPECT_NEAR(w.creep_vertical[side], mu * N * std::sin(dw), 1e-9 * mu * N);
    EXPECT_NEAR(V, half + w.creep_vertical[side], 1e-9 * half);
    // The alternatives a slip of the law would give, far outside 1e-12: the track-plane creep force,
    // a flipped vertical part, a cos for the sin in the vertical part.
    const double t = std::tan(dw);
    for (const double wrong : {t - mu / std::cos(dw), (t - mu) / (1.0 - mu * t), (t - mu) / (1.0 + mu)})
      EXPECT_GT(std::fabs(wrong - L / V), 0.05 * nadal) << wrong;
  }
}

/// The law's parameters for the new AAR-1B wheel on 136 RE rail (the hoppers'
/// pair: the schema's defaults, 1:40 cant) with the table's half width `half`.
std::vector<double> aar1b_parameters(double half) {
  return profile_law_parameters("aar_1b_wheel.csv", "136re_rail.csv", 1.4351, 40.0, half, kV);
}

// The table past the flange (issue 28, docs/curving.md "The contact table past
// the flange"): the AAR-1B on 136 RE flanges from 10.7 mm, where the contact
// lands on the flange at its steepest angle and then climbs the flange tip's
// radius, the angle falling, until the tip is over the crown near 24 mm. A
// wheelset pushed to 14 mm (past the default 12 mm table) on a 25 mm table
// has the normal forces' push and the contact angle that core/contact finds
// at 14 mm; on the 12 mm table it has the end row's values and the push's
// end-slope continuation, and the law says its wheel is past the table.
TEST(WheelRailProfile, AWideTableFollowsTheFlangeClimbThatTheContactGeometryFinds) {
  const std::vector<double> wide = aar1b_parameters(0.025), narrow = aar1b_parameters(0.012);
  ASSERT_DOUBLE_EQ(wide[P::kHalfWidth], 0.025);  // not cut short: the search finds contact out to 25 mm
  // A row of the wide table near 14 mm (its rows 0.417 mm apart): the push and angle there are the
  // geometry's, not an interpolation.
  const int k = 94;
  const double y = -wide[P::kHalfWidth] + k * wide[P::kStep];
  ASSERT_GT(y, 0.014);
  const contact::Profile wheel = contact::read_profile(profile_file("aar_1b_wheel.csv"));
  const contact::Profile rail = contact::read_profile(profile_file("136re_rail.csv"));
  const contact::ContactSetup setup =
      contact::placement_from_gauge(wheel, rail, 1.4351, 1.3462, 0.0159, kR0, std::atan(1.0 / 40.0));
  const contact::ContactState s = contact::solve_contact(contact::ProfileCurve(wheel), contact::ProfileCurve(rail), setup, y);
  const contact::ContactState s12 =
      contact::solve_contact(contact::ProfileCurve(wheel), contact::ProfileCurve(rail), setup, 0.012);
  // On the flange (above 20 degrees, curving's threshold), climbing: the angle has fallen from 12 mm's.
  ASSERT_GT(s.left.contact.contact_angle, 0.35);
  ASSERT_LT(s.left.contact.contact_angle, s12.left.contact.contact_angle - 0.1);
  const double push = 0.5 * kW * (std::tan(s.right.contact.contact_angle) - std::tan(s.left.contact.contact_angle));
  // The table's rows come from core/contact's bracketed search (the full search's contacts to the
  // roll's tolerance: ContactSearch.BracketedIsTheFullSearchToTheRollsTolerance holds the gaps to
  // 1e-12 m) and the law's y of the row is rounded in its last bits: 1e-6 of the push (~5e4 N
  // here) and 1e-6 rad are far above both and far below the 12 mm table's error, a quarter or more.
  EXPECT_NEAR(P::row_value(wide.data(), k, P::kPush), push, 1e-6 * std::fabs(push));
  EXPECT_NEAR(P::contact_angle(wide.data(), y, true), s.left.contact.contact_angle, 1e-6);
  // The law's own push (psi, y', psi' = 0: the creep forces are the contact angles' spin) and the
  // wheels' normal-force parts: -(W/2) tan(delta_L) on the left wheel.
  const LawInput<2> at_y{{-y, 0.0}, {0.0, 0.0}, 0.0};
  const WheelPairForces w = P::wheels(wide.data(), 0, at_y);
  const P::Creep c = P::creep(wide.data(), 0, at_y);
  EXPECT_NEAR(w.lateral[0] - c.fyl, -0.5 * kW * std::tan(s.left.contact.contact_angle), 1e-6 * std::fabs(push));
  EXPECT_FALSE(w.beyond_table[0] || w.beyond_table[1]);
  // The 12 mm table at 14 mm: past it, said so for the flanging (left) wheel only, and its push is
  // not the geometry's (the end slope's continuation: off by more than a quarter here).
  const WheelPairForces wn = P::wheels(narrow.data(), 0, at_y);
  EXPECT_TRUE(wn.beyond_table[0]);
  EXPECT_FALSE(wn.beyond_table[1]);
  const P::Creep cn = P::creep(narrow.data(), 0, at_y);
  const double narrow_push = P::evaluate(narrow.data(), 0, at_y).f[0] - cn.fyl - cn.fyr;
  EXPECT_GT(std::fabs(narrow_push - push), 0.25 * std::fabs(push));
  // The right wheel on its flange, the wheelset at -14 mm, and both tables' far ends.
  const WheelPairForces wr = P::wheels(narrow.data(), 0, {{y, 0.0}, {0.0, 0.0}, 0.0});
  EXPECT_FALSE(wr.beyond_table[0]);
  EXPECT_TRUE(wr.beyond_table[1]);
  EXPECT_FALSE(P::wheels(wide.data(), 0, {{-0.025, 0.0}, {0.0, 0.0}, 0.0}).beyond_table[0]);  // on its last row
  EXPECT_TRUE(P::wheels(wide.data(), 0, {{-0.0251, 0.0}, {0.0, 0.0}, 0.0}).beyond_table[0]);
}

// The `beyond_table` hook (what the run asks at every step, docs/metrics.md
// "Wheel climb") against the flag of the law's full evaluation, wheels(), as
// the type list gives both to the run (connector_info), on a grid of states:
// the wheelset's y across both tables' ends (+-16 mm, on the 12 mm table, in
// 0.25 mm steps, plus each wheel's exact end of the table), yaw and rates;
// the rails centred, apart (gauge 6 mm wider), closer (4 mm narrower) and
// offset with rates; tangent track, a constant curve (set_track_curve's
// slots: k = 1/175 m, the 10-degree curve, with the wheelset 1.5 m ahead of
// the car's centre: offset k x^2/2, heading k x) and a run on track geometry
// (LawInput::curve: frame curvature, the track's offset 5 mm, heading and
// offset rate); every saturation and normal-load mode. The law's rows are its
// wheelset's lateral and yaw, so a roll of the wheelset reaches it only
// through them (the model's coordinate terms: BeyondTableProbe's test in
// tests/analysis/beyond_table_probe_test.cpp). They must agree everywhere
// (one placement, where()); the grid must also have each wheel past its table
// and not, and the gauge and the curves must move the flag somewhere, or it
// checks nothing.
TEST(WheelRailProfile, TheBeyondTableHookIsTheFullEvaluationsFlagOnTheGrid) {
  const ConnectorTypeInfo& info = connector_info(ConnectorType::wheel_rail_profile);
  ASSERT_NE(info.beyond_table, nullptr);
  ASSERT_NE(info.wheels, nullptr);
  struct Rails {
    double y[2], yd[2];  // right, left
  };
  const Rails rails[] = {{{0.0, 0.0}, {0.0, 0.0}},
                         {{-0.003, 0.003}, {0.0, 0.0}},        // gauge 6 mm wider
                         {{0.002, -0.002}, {0.01, -0.01}},     // 4 mm narrower, narrowing
                         {{0.004, 0.006}, {0.1, 0.3}},         // offset 5 mm, 2 mm wider, with rates
                         {{-0.0015, 0.0045}, {-0.05, 0.02}}};  // offset 1.5 mm, 6 mm wider
  constexpr double k = 1.0 / 175.0, x = 1.5;
  // Every saturation and normal-load choice once (FASTSIM, the costly one, once).
  const int modes[] = {0, P::kSaturation, P::kWheelLoads | P::kSaturation, P::kMomentBalance | P::kFastsim};
  for (const char* wheel : {"aar_1b_wheel.csv", "aar_1_20_wheel.csv"}) {
    const std::vector<double> base = profile_law_parameters(wheel, "136re_rail.csv", 1.4351, 40.0, 0.012, kV);
    const double half = base[P::kHalfWidth];
    int past[2] = {0, 0}, inside[2] = {0, 0}, points = 0, moved_by_gauge = 0, moved_by_curve = 0;
    for (int curve = 0; curve < 3; ++curve) {
      std::vector<double> p = base;
      if (curve == 1) p[P::kCurve] = k, p[P::kCurve + 1] = 0.5 * k * x * x, p[P::kCurve + 2] = k * x;
      std::vector<double> ys;
      for (int i = -64; i <= 64; ++i) ys.push_back(0.00025 * i);
      for (const Rails& r : rails) {
        // Each wheel exactly at its end of the table, and one step past it.
        const double yt = 0.5 * (r.y[0] + r.y[1]), hg = 0.5 * (r.y[1] - r.y[0]);
        const double off = curve == 1 ? 0.5 * k * x * x : (curve == 2 ? 0.005 : 0.0);
        for (double end : {half + hg, -half - hg})
          for (double e : {0.0, 1e-9}) ys.push_back(yt + off + end + std::copysign(e, end));
      }
      for (const Rails& r : rails)
        for (double y : ys)
          for (double psi : {-0.02, 0.0, 0.015})
            for (double rate : {0.0, 0.3}) {
              LawInput<2> in{{-y, -psi}, {-rate, 0.5 * rate}, 0.0, {r.y[0], r.y[1]}, {r.yd[0], r.yd[1]}, {0.8 * kW, 0.3 * kW}};
              if (curve == 2) in.curve[0] = k, in.curve[1] = 0.005, in.curve[2] = k * x, in.curve[3] = 0.02;
              for (int mode : modes) {
                bool hook[2] = {true, true};
                info.beyond_table(p.data(), mode, in, hook);
                const WheelPairForces w = info.wheels(p.data(), mode, in);
                for (int s = 0; s < 2; ++s) {
                  ASSERT_EQ(hook[s], w.beyond_table[s]) << wheel << " side " << s << " y " << y << " psi " << psi
                                                        << " rails " << r.y[0] << "," << r.y[1] << " curve " << curve
                                                        << " mode " << mode;
                  ++(hook[s] ? past : inside)[s];
                }
                ++points;
              }
              // The same state on centred tangent rails: the flag the gauge, offset and curve moved.
              bool plain[2] = {false, false};
              info.beyond_table(base.data(), 0, LawInput<2>{{-y, -psi}, {-rate, 0.5 * rate}, 0.0}, plain);
              bool here[2] = {false, false};
              info.beyond_table(p.data(), 0, in, here);
              if (plain[0] != here[0] || plain[1] != here[1]) ++(curve == 0 ? moved_by_gauge : moved_by_curve);
            }
    }
    EXPECT_GT(points, 10000) << wheel;
    for (int s = 0; s < 2; ++s) {
      EXPECT_GT(past[s], 0) << wheel << " side " << s;
      EXPECT_GT(inside[s], 0) << wheel << " side " << s;
    }
    EXPECT_GT(moved_by_gauge, 0) << wheel;
    EXPECT_GT(moved_by_curve, 0) << wheel;
  }
}

TEST(WheelRailProfile, RefusesABadProfileNamingTheFile) {
  std::vector<double> p(P::stored, 0.0);
  const double keys[] = {kMu, kE, kNu, kW, 2.0 * kB, 1.3462, kR0, 0.0, 0.012, kCrown};
  std::copy(std::begin(keys), std::end(keys), p.begin());
  ParameterValues v;
  v.words = {{"wheel_profile", profile_file("knife_edge_rail.csv")}, {"rail_profile", profile_file("knife_edge_rail.csv")}};
  const std::string wrong = P::tabulate(p.data(), v);
  EXPECT_NE(wrong.find("is a rail profile"), std::string::npos) << wrong;
  v.words["wheel_profile"] = profile_file("no_such_wheel.csv");
  EXPECT_NE(P::tabulate(p.data(), v).find("no_such_wheel.csv"), std::string::npos);
}

}  // namespace
}  // namespace railcar
