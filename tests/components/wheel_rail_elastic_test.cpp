// The elastic wheel law (components/connectors/wheel_rail_elastic.hpp,
// docs/lateral.md "The elastic wheel law") against core/contact's elastic
// normal contact and closed forms, on the analytical pair (a 1:20 cone on
// knife-edge rails 2 b = 1.43 m apart, r0 = 0.4572 m) and AAR 1:20 on 136 RE:
// - its vertical forces at the table's nodes are elastic_normal_forces' on a
//   WheelGapTable of the same resolution (the same minima, the same Hertz);
// - at the elastic rest of a wheelset under W (elastic_rest) the two wheels'
//   vertical forces carry W and their roll moments balance, centred with each
//   wheel's Hertz penetration in closed form;
// - on the cone at small y its yaw moment is -2 f11 b lambda_e y / r0;
// - it declares its rails, its side slot and that it carries its wheel whole;
// - with a track in series (track_in_series.hpp): at rest each wheel's
//   penetration is its Hertz approach plus the support's give under its load
//   (by hand), the vertical damping is the support's, and a wheel leaving its
//   rail faster than the damper lets the rail follow carries nothing;
// - one rail per wheel: the rail's give carries the sum of the wheel's
//   branches (built by hand), and in two-point contact on AAR 1:20 the
//   wheel's force is the support's K_z u, the flange entering unloaded.
#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "components/connectors/connector_types.hpp"
#include "core/contact/contact_geometry.hpp"
#include "core/contact/elastic_contact.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/kalker_coefficients.hpp"
#include "core/contact/profile.hpp"
#include "core/contact/profile_curve.hpp"
#include "tests/components/profile_law_parameters.hpp"

namespace railcar {
namespace {

using E = WheelRailElastic;
constexpr double kV = 20.0, kR0 = 0.4572, kB = 0.715, kLambda = 0.05;

struct Pair {
  const char* wheel;
  const char* rail;
  double gauge, inclination;
};
constexpr Pair kCone{"conical_wheel.csv", "knife_edge_rail.csv", 1.43, 0.0};
constexpr Pair kAar{"aar_1_20_wheel.csv", "136re_rail.csv", 1.4351, 40.0};

/// The track under a wheel: vertical and lateral support stiffness and damping (0: rigid, none).
struct Track {
  double k = 0.0, c = 0.0, k_lateral = 0.0, c_lateral = 0.0;
};

/// One wheel's parameters (side +1 left, -1 right), tabulated as the assembler does.
std::vector<double> elastic_parameters(const Pair& q, double side, const Track& track = {}) {
  std::vector<double> p(E::stored, 0.0);
  const double keys[] = {0.3, 2.1e11, 0.3, q.gauge, 1.3462, kR0, q.inclination, 0.012, 0.008, 0.254, 5e5,
                         track.k, track.c, track.k_lateral, track.c_lateral};
  static_assert(std::size(keys) == std::size(E::keys));
  std::copy(std::begin(keys), std::end(keys), p.begin());
  ParameterValues v;
  v.words = {{"wheel_profile", profile_file(q.wheel)}, {"rail_profile", profile_file(q.rail)}};
  EXPECT_EQ(E::tabulate(p.data(), v), "");
  p[E::kSpeed] = kV;
  p[E::kSide] = side;
  return p;
}

/// core/contact's per-wheel table at the law's resolution (built once per pair in the process: 0.4 s on AAR).
const contact::WheelGapTable& gap_table(const Pair& q) {
  using namespace contact;
  static std::map<std::string, std::unique_ptr<WheelGapTable>> built;
  std::unique_ptr<WheelGapTable>& t = built[q.wheel];
  if (!t) {
    const Profile w = read_profile(profile_file(q.wheel)), r = read_profile(profile_file(q.rail));
    WheelGapTableSpec spec;
    spec.y_max = 0.012, spec.y_step = 0.024 / (E::kNy - 1);
    spec.roll_max = 0.008, spec.roll_step = 0.016 / (E::kNr - 1);
    t = std::make_unique<WheelGapTable>(ProfileCurve(w), ProfileCurve(r),
                                        placement_for_law(w, r, q.gauge, 1.3462, kR0, q.inclination), spec);
  }
  return *t;
}

/// Both wheels' forces (vertical, lateral, roll, yaw summed) at axle height h
/// above the crowns, lateral y, roll, yaw psi, no rates (mode: saturation).
struct Sum {
  double f[4];
};
Sum both(const std::vector<double>& l, const std::vector<double>& r, int mode, double h, double y, double roll,
         double psi, double h_rate = 0.0) {
  Sum s{{0, 0, 0, 0}};
  for (const std::vector<double>* p : {&l, &r}) {
    const LawInput<4> in{{(*p)[E::kH0] - h, -y, -roll, -psi}, {-h_rate, 0.0, 0.0, 0.0}, 0.0};
    const LawOutput<4> o = E::evaluate(p->data(), mode, in);
    for (int k = 0; k < 4; ++k) s.f[k] += o.f[k];
  }
  return s;
}

TEST(WheelRailElastic, DeclaresBothRailsItsSideAndItsWholeWheel) {
  const ConnectorTypeInfo& info = connector_info(ConnectorType::wheel_rail_elastic);
  EXPECT_TRUE(info.uses_rail);
  EXPECT_TRUE(info.uses_lateral_rail);
  EXPECT_TRUE(info.whole_wheel);
  EXPECT_EQ(info.rail_side_slot, E::kSide);
  EXPECT_EQ(info.speed_slot, E::kSpeed);
  EXPECT_EQ(info.curve_slot, E::kCurve);
  EXPECT_EQ(info.metric_role, MetricRole::wheel_load);
  EXPECT_EQ(info.report_group, ReportGroup::wheel_rail_contact);
  ASSERT_EQ(info.row_axes.size(), 4u);
  EXPECT_EQ(info.row_axes[2], RowAxis::roll);
  EXPECT_EQ(info.row_axes[3], RowAxis::yaw);
}

// Declared here, defined below: a copy of p without the creep coefficients of `columns`.
std::vector<double> without_creep(std::vector<double> p, std::initializer_list<int> columns);

TEST(WheelRailElastic, VerticalForcesAreTheElasticContactsAtTheNodes) {
  // The normal forces alone: the contact-angle spin's creep force F_t = -f23 spin, which the law
  // resolves in the contact plane with a vertical part s F_t sin(theta) (contact_plane.hpp; checked by
  // hand in RestsUnderTheAxleLoadWithEachWheelsHertzPenetration), is zeroed (f23 = 0; at no rates and
  // no yaw the other creep forces have no vertical part).
  const std::vector<double> l = without_creep(elastic_parameters(kAar, 1.0), {E::kK23}),
                            r = without_creep(elastic_parameters(kAar, -1.0), {E::kK23});
  const contact::WheelGapTable& t = gap_table(kAar);
  const contact::ElasticMaterial m;
  const double h0 = l[E::kH0];
  // Nodes (y, roll) = (i * 0.25 mm, j * 0.5 mrad): the law's node values are the table's minima, so
  // the vertical force is the same sum of the same Hertz forces (to rounding: 1e-9 relative).
  for (const double y : {0.0, 0.001, -0.0025, 0.006})
    for (const double roll : {0.0, 0.001, -0.0015}) {
      const double h = h0 - 6e-5;  // 60 um below touching: about the empty hopper's axle load
      const contact::ElasticForces f = contact::elastic_normal_forces(t, m, y, h, roll);
      const Sum s = both(l, r, 0, h, y, roll, 0.0);
      EXPECT_NEAR(s.f[0], f.Fz, 1e-9 * f.Fz + 1e-6) << y << " " << roll;
    }
  // Between nodes the law is bilinear where core/contact is cubic Hermite in g: the difference is
  // bounded by (hy^2 |g_yy| + hr^2 |g_rr|) / 8 in g, with |g_yy| = 0 on a cone tread and |g_rr| about
  // the contact's depth below the axle (0.46 m): 1.4e-8 m, 2.4e-4 of a 60 um penetration, 3.6e-4 of
  // its force (N ~ dv^1.5). Tolerance 1e-3 of the force.
  for (const double y : {0.00037, -0.00211})
    for (const double roll : {0.00023, -0.00071}) {
      const double h = h0 - 6e-5;
      const contact::ElasticForces f = contact::elastic_normal_forces(t, m, y, h, roll);
      const Sum s = both(l, r, 0, h, y, roll, 0.0);
      EXPECT_NEAR(s.f[0], f.Fz, 1e-3 * f.Fz) << y << " " << roll;
    }
}

/// The closed form of a centred wheel's vertical penetration under W/2 at
/// angle theta: N = (W/2)/cos(theta), dv = c N^(2/3) / cos(theta) (Johnson
/// 1985, section 4.2), c Hertz's approach at 1 N.
double closed_form_penetration(const contact::ContactPoint& c, double W) {
  contact::ContactPoint hc = c;
  if (std::isinf(hc.rail_curvature)) hc.rail_curvature = 1.0 / 0.254;
  const contact::RelativeCurvatures k = contact::relative_curvatures(hc);
  const double approach = contact::hertz_ellipse(k.A, k.B, 1.0, 2.1e11, 0.3).approach;
  return approach * std::pow(0.5 * W / std::cos(c.contact_angle), 2.0 / 3.0) / std::cos(c.contact_angle);
}

TEST(WheelRailElastic, RestsUnderTheAxleLoadWithEachWheelsHertzPenetration) {
  for (const Pair& q : {kCone, kAar})
    for (const double W : {66e3, 292e3}) {
      const std::vector<double> lc = elastic_parameters(q, 1.0), rc = elastic_parameters(q, -1.0);
      // The normal forces alone (f23 zeroed: the contact-angle spin's creep force has a vertical
      // part, checked by hand below); at no rates and no yaw no other creep force has one.
      const std::vector<double> l = without_creep(lc, {E::kK23}), r = without_creep(rc, {E::kK23});
      const contact::WheelGapTable& t = gap_table(q);
      const contact::ElasticMaterial m;
      // Centred: roll 0, each wheel at the closed form's penetration below touching (h0); the law's
      // forces there are the node's: W to 1e-9, no roll moment (1e-9 W m), no net lateral force
      // (1e-9 W: the two wheels mirror each other, their spin creep forces cancel).
      const contact::ContactPoint tread = t.branch(contact::ContactBranch::tread, 0.0, 0.0).contact;
      const double dv = closed_form_penetration(tread, W);
      const Sum c = both(l, r, 0, l[E::kH0] - dv, 0.0, 0.0, 0.0);
      EXPECT_NEAR(c.f[0], W, 1e-9 * W) << q.wheel << " " << W;
      EXPECT_NEAR(c.f[2], 0.0, 1e-9 * W) << q.wheel;
      EXPECT_NEAR(c.f[1], 0.0, 1e-9 * W) << q.wheel;
      // With the spin's creep force: each wheel's F_t = -f23 (-+ sin(theta)/r0) = +- f23 sin(theta)/r0
      // along its lateral tangent (cos theta, s sin theta) has the vertical part f23 sin^2(theta)/r0, up
      // on both wheels (f23 = k23 N at N = (W/2)/cos theta, k23 the centred tread node's, r0 the law's,
      // the pair's centred rolling radius), so the
      // wheelset carries W + 2 f23 sin^2(theta)/r0 (0.2 % more than W on these pairs), its lateral
      // parts and roll moments cancelling as the mirror's. 1e-9: the node's values and rounding.
      const double theta = tread.contact_angle;
      const double k23 = E::node(lc.data(), /* tread */ 1, (E::kNy - 1) / 2, (E::kNr - 1) / 2, E::kK23);
      const double up = 2.0 * k23 * (0.5 * W / std::cos(theta)) * std::sin(theta) * std::sin(theta) / lc[E::kR0];
      const Sum cs = both(lc, rc, 0, lc[E::kH0] - dv, 0.0, 0.0, 0.0);
      EXPECT_NEAR(cs.f[0], W + up, 1e-9 * W) << q.wheel << " " << W;
      EXPECT_GT(up, 1e-4 * W) << q.wheel;  // there, and far above the tolerance
      EXPECT_NEAR(cs.f[2], 0.0, 1e-9 * W) << q.wheel;
      EXPECT_NEAR(cs.f[1], 0.0, 1e-9 * W) << q.wheel;
      // Off centre, at core/contact's elastic rest (the rigid contact's roll and rise less each wheel's
      // Hertz approach: tests/contact/elastic_contact_test.cpp): the law carries W and balances its
      // roll moment to the bilinear roll interpolation's error (above: 1e-3 of the force; the moment's
      // imbalance is that of one wheel's force at its arm, 1e-3 W b). The creep forces' roll moment
      // (their lateral forces at the contact, 0.46 m below the axle) is left out of the comparison by
      // taking the vertical row and the normal forces' moment from core/contact.
      for (const double y : {0.001, 0.002}) {
        const contact::ElasticRest rest = contact::elastic_rest(t, m, y, W);
        const Sum s = both(l, r, 0, rest.h, y, rest.roll, 0.0);
        EXPECT_NEAR(s.f[0], W, 1e-3 * W) << q.wheel << " " << y;
      }
    }
}

TEST(WheelRailElastic, ConesYawMomentAtSmallYIsTheClosedForm) {
  // M = -2 f11 b lambda_e y / r0 to first order in y: the two wheels' longitudinal creep forces
  // -f11 xi with xi = -(r - r0)/r0 = -+ lambda_e y / r0 at arms b (the loads' transfer changes f11 by
  // -+ the same amount on the two wheels, a second-order change of the sum), lambda_e = lambda / (1 -
  // lambda r0 / b) with the roll (docs/lateral.md), f11 Kalker's at each wheel's W / (2 cos delta).
  const std::vector<double> l = elastic_parameters(kCone, 1.0), r = elastic_parameters(kCone, -1.0);
  const contact::WheelGapTable& t = gap_table(kCone);
  const contact::ElasticMaterial m;
  const double W = 1e5, delta = std::atan(kLambda), N = 0.5 * W / std::cos(delta);
  const contact::ContactEllipse e = contact::hertz_ellipse(0.5 * std::cos(delta) / kR0, 0.5 / 0.254, N, 2.1e11, 0.3);
  const double f11 = contact::creep_coefficients(2.1e11 / 2.6, e.a, e.b, contact::kalker_coefficients(e.a / e.b, 0.3)).f11;
  const double lambda_e = kLambda / (1.0 - kLambda * kR0 / kB);
  for (const double y : {0.0005, 0.001}) {
    const contact::ElasticRest rest = contact::elastic_rest(t, m, y, W);
    const Sum s = both(l, r, 0, rest.h, y, rest.roll, 0.0);
    // Tolerance 1 %: terms of order y/b (0.14 % at 1 mm), lambda^2 in lambda_e's first-order form
    // (0.25 %) and the roll's bilinear interpolation (0.1 % of the loads).
    EXPECT_NEAR(s.f[3], -2.0 * f11 * kB * lambda_e * y / kR0, 0.01 * std::fabs(2.0 * f11 * kB * lambda_e * y / kR0))
        << y;
  }
}

/// A copy of p with the creep coefficients of `columns` zeroed at every node of every branch: no
/// creep force of that kind at any load (f = k N^(2/3) or k N), the closed forms' "no creepage".
std::vector<double> without_creep(std::vector<double> p, std::initializer_list<int> columns) {
  for (int k = 0; k < E::kBranches; ++k)
    for (int i = 0; i < E::kNy; ++i)
      for (int j = 0; j < E::kNr; ++j)
        for (int c : columns) p[static_cast<size_t>(E::kTable + ((k * E::kNy + i) * E::kNr + j) * E::kColumns + c)] = 0.0;
  return p;
}

TEST(WheelRailElastic, ItsWheelsQuotientsAreTheClosedFormsOnTheTreadAndSaturatedOnTheFlange) {
  // The wheel_side hook (the derailment quotients' L, V and contact angle of one wheel), AAR 1:20 on
  // 136 RE, each wheel at a node of the law's table (y, roll = 0), whose node values are core/contact's
  // WheelGapTable's (VerticalForcesAreTheElasticContactsAtTheNodes; read here from the law's table, so
  // that this test does not build the WheelGapTable again: the law's is cached).
  const std::vector<double> l = elastic_parameters(kAar, 1.0), r = elastic_parameters(kAar, -1.0);
  const double* p0 = l.data();
  enum { kFlange = 0, kTread = 1, kField = 2 };  // the law's branches
  const int ic = (E::kNy - 1) / 2, jc = (E::kNr - 1) / 2;
  const double h0 = l[E::kH0];
  // The flange angle: the wheel profile's (Nadal's delta, as wheel_rail_profile states it).
  const double flange = contact::flange_angle(contact::read_profile(profile_file(kAar.wheel)));
  // 1. Centred on the treads, 60 um below touching, at rest and without creep forces (every creep
  // coefficient zeroed: the centred wheel's contact-angle spin -+ sin(delta)/r0 would otherwise give
  // a lateral f23 spin): each wheel's only force is its tread's normal force, so its L/V (L towards
  // the field side, -L on the left wheel) is tan(delta_tread) to rounding (1e-12 relative: one sin,
  // cos and division each way); V = N cos(delta) > 0.
  const double tread = E::node(p0, kTread, ic, jc, E::kAngle);
  // Where the centred wheel touches, AAR 1:20's tread is its 1:20 cone (its file): delta = atan(1/20);
  // 1e-9 rad: the slope of the file's straight tread from its points' printed digits, with margin.
  EXPECT_NEAR(tread, std::atan(1.0 / 20.0), 1e-9);
  for (const std::vector<double>* p : {&l, &r}) {
    const double side = (*p)[E::kSide];
    const std::vector<double> q = without_creep(*p, {E::kK11, E::kK22, E::kK23});
    const LawInput<4> in{{6e-5, 0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 0.0}, 0.0};
    const WheelSideForces w = E::wheel_side(q.data(), WheelRailProfile::kSaturation, in);
    ASSERT_GT(w.vertical, 0.0) << side;
    EXPECT_NEAR(side * -w.lateral / w.vertical, std::tan(tread), 1e-12 * std::tan(tread)) << side;
    EXPECT_NEAR(w.contact_angle, tread, 1e-12) << side;
    EXPECT_NEAR(w.flange_angle, flange, 1e-12) << side;
    EXPECT_EQ(w.friction, 0.3);
    EXPECT_FALSE(w.beyond_table);
  }
  // 2. The left wheel on its flange alone, its lateral creepage saturated towards the field side
  // (the climbing direction: the rail's creep force on the wheel up the flange, along the contact's
  // lateral tangent t = (cos d, sin d), eta = -psi cos d < 0) with no longitudinal or spin creep force
  // (f11 and f23 zeroed): Shen-Hedrick-Elkins above 3 mu N gives exactly mu N (f_lin / beta), and the
  // law resolves it in the contact plane (contact_plane.hpp), so L = -N sin(d) + mu N cos(d),
  // V = N cos(d) + mu N sin(d):
  //   L/V = (tan d - mu) / (1 + mu tan d), Nadal's,
  // to rounding (1e-12 relative). Until 2026-12-25 the law's creep force acted in the track plane and
  // this test expected tan(d) - mu / cos(d) (1.386 against Nadal's 1.095 at the node's 64.3 deg): the
  // flange could hold an L/V above Nadal's limit without climbing. That value, a flipped vertical part
  // and a cos for the sin in the vertical part are checked below to be far from the law's.
  int best = -1;
  for (int i = ic; i + 1 < E::kNy; ++i) {
    bool ok = true;
    for (int a = i - 1; a <= i + 1; ++a)
      for (int b = jc - 1; b <= jc + 1; ++b) ok = ok && E::node(p0, kFlange, a, b, E::kValid) == 1.0;
    if (!ok) continue;
    const double g = E::node(p0, kFlange, i, jc, E::kGap);
    for (int k : {kTread, kField})  // the flange alone penetrates
      for (int a = i - 1; a <= i + 1 && ok; ++a)
        for (int b = jc - 1; b <= jc + 1 && ok; ++b)
          ok = E::node(p0, k, a, b, E::kValid) != 1.0 || E::node(p0, k, a, b, E::kGap) > g + 2e-4;
    if (ok && (best < 0 || E::node(p0, kFlange, i, jc, E::kAngle) > E::node(p0, kFlange, best, jc, E::kAngle)))
      best = i;
  }
  ASSERT_GE(best, 0) << "no node with the flange alone in contact";
  const double d = E::node(p0, kFlange, best, jc, E::kAngle), gap = E::node(p0, kFlange, best, jc, E::kGap), mu = 0.3;
  EXPECT_GT(d, 1.0) << "a flange contact, not the throat";  // 64.3 deg on AAR 1:20 (the node found)
  const double y = -0.012 + best * (0.024 / (E::kNy - 1));
  const std::vector<double> q = without_creep(l, {E::kK11, E::kK23});
  // 50 um below the flange's touching height; yaw psi = 0.05 rad: eta = -0.05 cos(d), f22 |eta| many times
  // mu N; saturated, so psi = 0.1 gives the same quotient (to rounding).
  const double nadal = (std::tan(d) - mu) / (1.0 + mu * std::tan(d));
  double quotient[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    const LawInput<4> in{{h0 + gap + 5e-5, -y, 0.0, k == 0 ? -0.05 : -0.1}, {0.0, 0.0, 0.0, 0.0}, 0.0};
    const WheelSideForces w = E::wheel_side(q.data(), WheelRailProfile::kSaturation, in);
    ASSERT_GT(w.vertical, 0.0);
    EXPECT_NEAR(w.contact_angle, d, 1e-12);
    quotient[k] = -w.lateral / w.vertical;
    EXPECT_NEAR(quotient[k], nadal, 1e-12 * nadal) << "at " << d * 180.0 / 3.14159265358979 << " deg";
  }
  EXPECT_NEAR(quotient[1], quotient[0], 1e-12 * nadal);
  const double t = std::tan(d);
  for (const double wrong : {t - mu / std::cos(d), (t - mu) / (1.0 - mu * t), (t - mu) / (1.0 + mu)})
    EXPECT_GT(std::fabs(wrong - quotient[0]), 0.05 * nadal) << wrong;
}

// The track in series (track_in_series.hpp, docs/lateral.md "The track in
// series"): a centred wheel under W/2 at contact angle theta carries N = (W/2)
// / cos(theta) along its normal, which the Hertz spring takes with an approach
// c N^(2/3) and the support with a give N lambda along the normal, lambda =
// sin^2 / K_y + cos^2 / K_z; the vertical penetration is their sum over
// cos(theta). With a rigid lateral support that is the Hertz penetration plus
// W / (2 K_z): the track's deflection under the wheel load. The listing's
// KRAIL 1.75e7 N/m; the lateral 4e7 N/m only a second value to test the
// projection with (no source claimed).
TEST(WheelRailElastic, TrackInSeriesRestsAtTheHertzApproachPlusTheTracksDeflection) {
  const contact::ElasticMaterial m;
  for (const Pair& q : {kCone, kAar})
    for (const Track& track : {Track{1.75e7, 0.0, 0.0, 0.0}, Track{1.75e7, 0.0, 4e7, 0.0}})
      for (const double W : {66e3, 292e3}) {
        // The normal forces alone: f23 zeroed, as in the rest test above (the spin's creep force has a
        // vertical part, checked there by hand).
        const std::vector<double> l = without_creep(elastic_parameters(q, 1.0, track), {E::kK23}),
                                  r = without_creep(elastic_parameters(q, -1.0, track), {E::kK23});
        const contact::ContactPoint& c = gap_table(q).branch(contact::ContactBranch::tread, 0.0, 0.0).contact;
        const double theta = c.contact_angle, N = 0.5 * W / std::cos(theta);
        const double give = N * (std::pow(std::sin(theta), 2) * (track.k_lateral > 0.0 ? 1.0 / track.k_lateral : 0.0) +
                                 std::pow(std::cos(theta), 2) / track.k);
        const double dv = closed_form_penetration(c, W) + give / std::cos(theta);
        if (track.k_lateral == 0.0) {
          EXPECT_NEAR(give / std::cos(theta), 0.5 * W / track.k, 1e-15) << q.wheel;
        }
        // The series is solved to rounding (Newton until it stops falling): W to 1e-9, as Hertz alone above.
        const Sum s = both(l, r, 0, l[E::kH0] - dv, 0.0, 0.0, 0.0);
        EXPECT_NEAR(s.f[0], W, 1e-9 * W) << q.wheel << " " << W << " " << track.k_lateral;
        EXPECT_NEAR(s.f[1], 0.0, 1e-9 * W) << q.wheel;
        EXPECT_NEAR(s.f[2], 0.0, 1e-9 * W) << q.wheel;
        // The track's give dominates on the listing's KRAIL: 7 mm at 124.6 kN against Hertz's 0.1 mm.
        EXPECT_GT(give, 10.0 * closed_form_penetration(c, W) * std::cos(theta)) << q.wheel << " " << W;
      }
}

// The support's damping: on a vertical support (rigid laterally) the normal
// damping is C_z / cos^2(theta) and the approach rate cos(theta) h', so the
// vertical force's rate part is C_z h' per wheel whatever the contact angle
// (track_in_series.hpp); with a lateral support too it is C_n cos^2(theta),
// C_n = (sin^2 C_y / K_y^2 + cos^2 C_z / K_z^2) / lambda^2. Both exact to
// rounding (1e-9 relative: the rest force is subtracted). A wheel rising
// faster than the damper's force can follow (C v > the spring's N) carries
// nothing: the law's force is never a pull (the listing's K d + C v may be).
TEST(WheelRailElastic, TrackInSeriesDampsTheApproachRateAndNeverPulls) {
  // On the cone only (its table builds in milliseconds; AAR's costs about 1.5 s per test process, and
  // the rate term's algebra does not depend on the pair: the rest test above covers AAR 1:20).
  const double W = 124.6e3 * 2.0, K = 1.75e7, C = 22500.0, rate = 0.01;
  for (const Pair& q : {kCone}) {
    const contact::ContactPoint& c = gap_table(q).branch(contact::ContactBranch::tread, 0.0, 0.0).contact;
    const double theta = c.contact_angle, sn = std::sin(theta), cs = std::cos(theta);
    for (const Track& track : {Track{K, C, 0.0, 0.0}, Track{K, C, 4e7, 6e4}}) {
      // The support's damping alone: the creep forces zeroed (the lateral creepage in the contact plane
      // has the vertical rate's part s v_z sin(theta)/V, contact_plane.hpp, so a falling wheelset's creep
      // force has a vertical part f22 sin^2(theta) h'/V: creep damping, not the track's).
      const std::vector<double> l = without_creep(elastic_parameters(q, 1.0, track), {E::kK11, E::kK22, E::kK23}),
                                r = without_creep(elastic_parameters(q, -1.0, track), {E::kK11, E::kK22, E::kK23});
      const double h = l[E::kH0] - 0.5 * W / K;
      const Sum rest = both(l, r, 0, h, 0.0, 0.0, 0.0);
      const Sum moving = both(l, r, 0, h, 0.0, 0.0, 0.0, -rate);  // falling: h' < 0, the approach grows
      double per_wheel = C;
      if (track.k_lateral > 0.0) {
        const double ay = 1.0 / track.k_lateral, az = 1.0 / K, lambda = sn * sn * ay + cs * cs * az;
        per_wheel = cs * cs * (sn * sn * track.c_lateral * ay * ay + cs * cs * C * az * az) / (lambda * lambda);
      }
      EXPECT_NEAR(moving.f[0] - rest.f[0], 2.0 * per_wheel * rate, 1e-9 * rest.f[0]) << q.wheel;
      // Rising at 10 m/s: C v = 225 kN per wheel against the spring's 125 kN.
      const Sum leaving = both(l, r, 0, h, 0.0, 0.0, 0.0, 10.0);
      EXPECT_EQ(leaving.f[0], 0.0) << q.wheel;
    }
  }
}

// One rail per wheel (track_in_series.hpp shared_rail_give, docs/lateral.md
// "The track in series"): a wheel's branches share one rail on the vertical
// support, pushed down by u, K_z u = sum N_k cos(theta_k), each branch's
// approach into it (dv_k - u) cos(theta_k) = c_k N_k^(2/3) + lam_k N_k. Built
// backwards by hand: choose u and the branches' forces (a tread at 3 degrees
// and a flange at 69, 90 and 40 kN: a flanging wheel's split), then each
// branch's penetration dv_k into the undeflected rail and K_z follow in closed
// form, and the solve must return that u: to 1e-12 relative (the root to
// rounding; u's terms are of its own size, the slope K_z plus the Hertz
// stiffnesses). With lateral gives lam_k too (a 4e7 N/m support: a test
// value). With one branch the root is the series with the whole normal
// compliance lam + cos^2 / K_z (series_normal_force), as the per-point model
// had it: the same force to 1e-12.
TEST(WheelRailElastic, OneRailPerWheelCarriesTheSumOfItsBranchesByHand) {
  const double theta[] = {0.0524, 1.2043}, N[] = {90e3, 40e3}, c[] = {5.1e-8, 3.7e-8}, u = 7.1e-3;
  for (const double a_y : {0.0, 1.0 / 4e7}) {
    double dv[2], cs[2], lam[2], load = 0.0;
    for (int k = 0; k < 2; ++k) {
      cs[k] = std::cos(theta[k]), lam[k] = std::pow(std::sin(theta[k]), 2) * a_y;
      dv[k] = u + (c[k] * std::cbrt(N[k] * N[k]) + lam[k] * N[k]) / cs[k];
      load += N[k] * cs[k];
    }
    const double a_z = u / load;  // K_z u carries the sum
    EXPECT_NEAR(shared_rail_give(2, dv, cs, c, lam, a_z), u, 1e-12 * u) << a_y;
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(series_normal_force((dv[k] - u) * cs[k], c[k], lam[k]), N[k], 1e-12 * N[k]) << k;
    // A branch clear of the rail as pushed down (dv below u) carries nothing and does not move it.
    const double dv3[] = {dv[0], dv[1], 0.5 * u}, cs3[] = {cs[0], cs[1], 1.0}, c3[] = {c[0], c[1], 5e-8},
                 lam3[] = {lam[0], lam[1], 0.0};
    EXPECT_NEAR(shared_rail_give(3, dv3, cs3, c3, lam3, a_z), u, 1e-12 * u) << a_y;
    // One branch: the per-point series with the whole normal compliance.
    const double one = shared_rail_give(1, dv, cs, c, lam, a_z);
    EXPECT_NEAR(series_normal_force((dv[0] - one) * cs[0], c[0], lam[0]),
                series_normal_force(dv[0] * cs[0], c[0], lam[0] + cs[0] * cs[0] * a_z), 1e-12 * N[0]);
  }
  const double dv0[] = {1e-3, 1e-3}, cs0[] = {1.0, 1.0}, c0[] = {5e-8, 5e-8}, lam0[] = {0.0, 0.0};
  EXPECT_EQ(shared_rail_give(2, dv0, cs0, c0, lam0, 0.0), 0.0);  // a rigid vertical support does not give
}

// The same in the law, in two-point contact on AAR 1:20 / 136 RE (the shipped
// elastic car's pair) on the listing's KRAIL: the wheel at its rest height
// under 124.6 kN (Hertz plus the track's W/2K), moved towards its flange until
// both tread and flange carry load. The wheel's vertical force is the rail's
// support force K_z u (by hand: the rail's deflection carries the sum), each
// branch's approach into the rail as pushed down is its own Hertz approach
// c N^(2/3) (rigid laterally), and the flange carries nothing where it enters
// the table (its gap function gains a minimum there): with a rail per contact
// point it entered 6.9 mm deep against a rail the tread had not pushed down, a
// 120 kN jump in the wheel's force (bench/elastic_track_branch_probe.cpp,
// docs/curving.md), which the curving solver could not cross.
TEST(WheelRailElastic, OneRailPerWheelInTwoPointContactOnAar120) {
  const double K = 1.75e7, W = 2.0 * 124.6e3;
  // The normal forces alone: the contact-angle spin's creep force (f23), whose vertical part s F_t
  // sin(theta) the law applies (contact_plane.hpp), zeroed; at no rates and no yaw no other creep force
  // has a vertical part.
  const std::vector<double> l = without_creep(elastic_parameters(kAar, 1.0, Track{K, 0.0, 0.0, 0.0}), {E::kK23});
  const double* p = l.data();
  const contact::ContactPoint& c = gap_table(kAar).branch(contact::ContactBranch::tread, 0.0, 0.0).contact;
  const double h = p[E::kH0] - closed_form_penetration(c, W) - 0.5 * W / K;
  int two_point = 0;
  bool flange_was_valid = false;
  for (double y = 0.0; y <= 0.012; y += 2e-5) {
    const E::Cell q = E::cell(p, y, 0.0);
    const E::RailGive g = E::rail_give(p, q, h, 0.0, 1.0 / K);
    const bool flange_valid = E::valid(p, 0, q);  // branch 0: the flange
    if (flange_valid && !flange_was_valid) {
      EXPECT_EQ(g.elastic[0], 0.0) << "the flange enters loaded at " << y;
    }
    flange_was_valid = flange_valid;
    const LawInput<4> in{{p[E::kH0] - h, -y, 0.0, 0.0}, {0.0, 0.0, 0.0, 0.0}, 0.0};
    const LawOutput<4> o = E::evaluate(p, 0, in);
    EXPECT_NEAR(o.f[0], K * g.u, 1e-9 * W) << y;
    if (!(g.elastic[0] > 0.0 && g.elastic[1] > 0.0)) continue;
    ++two_point;
    for (int k : {0, 1}) {
      const double dv = -(E::value(p, k, q, E::kGap) + h), cs = std::cos(E::value(p, k, q, E::kAngle));
      const double approach = E::value(p, k, q, E::kApproach) * std::cbrt(g.elastic[k] * g.elastic[k]);
      EXPECT_NEAR((dv - g.u) * cs, approach, 1e-12) << k << " at " << y;
    }
  }
  EXPECT_GT(two_point, 5);  // the scan crosses a range of two-point contact
}

// A track damping without its stiffness would be a damper under a rigid rail,
// which does not move: the law refuses it when tabulated (the assembler's
// file:line:col error), rather than dropping it silently.
TEST(WheelRailElastic, TrackDampingWithoutItsStiffnessIsRefused) {
  for (const Track& track : {Track{0.0, 22500.0, 0.0, 0.0}, Track{1.75e7, 0.0, 0.0, 1e4}}) {
    std::vector<double> p(E::stored, 0.0);
    const double keys[] = {0.3, 2.1e11, 0.3, kCone.gauge, 1.3462, kR0, 0.0, 0.012, 0.008, 0.254, 5e5,
                           track.k, track.c, track.k_lateral, track.c_lateral};
    std::copy(std::begin(keys), std::end(keys), p.begin());
    ParameterValues v;
    v.words = {{"wheel_profile", profile_file(kCone.wheel)}, {"rail_profile", profile_file(kCone.rail)}};
    EXPECT_NE(E::tabulate(p.data(), v).find("needs track"), std::string::npos);
  }
}

}  // namespace
}  // namespace railcar
