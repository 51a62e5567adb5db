// The profile contact law with each wheel's normal force from its vertical
// load (normal_load = "wheel_loads", components/connectors/wheel_rail_profile.hpp
// load_scale; docs/lateral.md "The wheels' own loads") against hand values on
// the analytical pair of wheel_rail_profile_test.cpp, a 1:20 cone on knife-edge
// rails 2 b = 1.43 m apart, r0 = 0.4572 m, reference load W = 1e5 N, V = 20 m/s:
// - at the reference loads Q_L = Q_R = W/2 it is the quasi-static law (every
//   saturation), to round-off;
// - a lifted wheel (Q <= 0) has no force of any kind;
// - with a load transfer the push is Q_R tan(delta_R) - Q_L tan(delta_L) from
//   the contact geometry, and each wheel's coefficients are core/contact's
//   Hertz ellipse and Kalker's coefficients at its own N = Q / cos(delta)
//   (f11, f22 ~ N^(2/3), f23 ~ N), saturated on its own mu N;
// - FASTSIM runs on the ellipse of the wheel's own load.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "components/connectors/connector_types.hpp"
#include "core/contact/contact_geometry.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/kalker_coefficients.hpp"
#include "core/contact/profile.hpp"
#include "tests/components/profile_law_parameters.hpp"

namespace railcar {
namespace {

using P = WheelRailProfile;
constexpr double kLambda = 0.05, kB = 0.715, kR0 = 0.4572, kW = 1e5, kV = 20.0, kMu = 0.3, kE = 2.1e11, kNu = 0.3,
                 kCrown = 0.254;
constexpr int kLoads = P::kWheelLoads;

std::vector<double> cone_parameters() {
  return profile_law_parameters("conical_wheel.csv", "knife_edge_rail.csv", 2.0 * kB, 0.0, 0.012, kV);
}

LawInput<2> state(double y, double psi, double yd, double psid, double q_left, double q_right) {
  LawInput<2> in{{-y, -psi}, {-yd, -psid}, 0.0};
  in.load[0] = q_left;
  in.load[1] = q_right;
  return in;
}

/// One cone wheel's ellipse and coefficients at normal force N, by hand from core/contact.
struct Hand {
  contact::ContactEllipse e;
  contact::CreepCoefficients f;
};
Hand at_normal(double delta, double N) {
  const contact::ContactEllipse e = contact::hertz_ellipse(0.5 * std::cos(delta) / kR0, 0.5 / kCrown, N, kE, kNu);
  return {e, contact::creep_coefficients(kE / (2.0 * (1.0 + kNu)), e.a, e.b,
                                         contact::kalker_coefficients(e.a / e.b, kNu))};
}

TEST(WheelRailProfileLoads, TheModeIsChosenByTheWordAndReadsTheLoads) {
  const ConnectorTypeInfo& info = connector_info(ConnectorType::wheel_rail_profile);
  EXPECT_EQ(info.mode({{"saturation", "fastsim"}, {"normal_load", "wheel_loads"}}), P::kFastsim | kLoads);
  EXPECT_EQ(info.mode({{"saturation", "shen_hedrick_elkins"}, {"normal_load", "axle_load"}}), P::kSaturation);
  EXPECT_TRUE(info.reads_wheel_loads(P::kSaturation | kLoads));
  EXPECT_FALSE(info.reads_wheel_loads(P::kSaturation));
  // No other law reads wheel loads.
  for (const ConnectorTypeInfo& t : connector_types())
    if (t.type != ConnectorType::wheel_rail_profile) {
      for (int mode = 0; mode < 8; ++mode) EXPECT_FALSE(t.reads_wheel_loads(mode)) << t.name;
    }
}

TEST(WheelRailProfileLoads, AtTheReferenceLoadsItIsTheQuasiStaticLaw) {
  const std::vector<double> p = cone_parameters();
  // Centred, on a row, between rows, beyond the table's end (the push's extrapolation); with rates and yaw.
  for (const auto& s : {std::vector<double>{0.0, 0.002, 0.1, 0.0}, std::vector<double>{0.001, -0.001, 0.05, -0.02},
                        std::vector<double>{-0.00331, 0.0005, -0.2, 0.03}, std::vector<double>{0.0131, 0.0, 0.0, 0.0}}) {
    for (int mode : {0, P::kSaturation, P::kFastsim}) {
      const LawOutput<2> q = P::evaluate(p.data(), mode, state(s[0], s[1], s[2], s[3], 0.0, 0.0));
      const LawOutput<2> w = P::evaluate(p.data(), mode | kLoads, state(s[0], s[1], s[2], s[3], 0.5 * kW, 0.5 * kW));
      // The scale is exactly 1 (s = 1, cbrt(1) = 1), so the creep forces are the same
      // bits; the push is the two wheels' halves summed rather than the tabulated
      // difference: about ten roundings (the columns' products and their interpolations)
      // of numbers no larger than the halves, 2e-15 of them; a wrong scale is 1e-3 or more.
      const P::Creep c = P::creep(p.data(), mode, state(s[0], s[1], s[2], s[3], 0.0, 0.0));
      const double halves = std::fabs(P::at(p.data(), c.L.i, c.L.t_out, P::kPushL)) +
                            std::fabs(P::at(p.data(), c.R.i, c.R.t_out, P::kPushR));
      EXPECT_NEAR(w.f[0], q.f[0], 2e-15 * (halves + std::fabs(q.f[0]))) << s[0] << " mode " << mode;
      EXPECT_EQ(w.f[1], q.f[1]) << s[0] << " mode " << mode;
    }
  }
}

TEST(WheelRailProfileLoads, ALiftedWheelHasNoForce) {
  const std::vector<double> p = cone_parameters();
  for (int mode : {0, P::kSaturation, P::kFastsim})
    for (double lifted : {0.0, -2.0e3}) {  // unloaded, and a pulling damper (K d + C v < 0)
      const LawInput<2> in = state(0.002, 0.003, 0.1, 0.02, lifted, 0.6 * kW);
      const P::Creep c = P::creep(p.data(), mode | kLoads, in);
      EXPECT_EQ(c.fxl, 0.0) << mode;
      EXPECT_EQ(c.fyl, 0.0) << mode;
      EXPECT_EQ(c.mzl, 0.0) << mode;
      EXPECT_NE(c.fyr, 0.0) << mode;
      const WheelPairForces w = P::wheels(p.data(), mode | kLoads, in);
      EXPECT_EQ(w.lateral[0], 0.0) << mode;
      EXPECT_EQ(w.vertical[0], 0.0) << mode;
      // Its V: its load and its creep force's vertical part (contact_plane.hpp), which is there.
      EXPECT_NEAR(w.vertical[1], 0.6 * kW + w.creep_vertical[1], 1e-9);
      EXPECT_NE(w.creep_vertical[1], 0.0) << mode;
      EXPECT_EQ(w.creep_vertical[0], 0.0) << mode;
      // The axle's force is the right wheel's alone: its creep and its push, and its yaw moment.
      const LawOutput<2> o = P::evaluate(p.data(), mode | kLoads, in);
      EXPECT_EQ(o.f[0], c.fyr + P::at(p.data(), c.R.i, c.R.t_out, P::kPushR) * c.sr) << mode;
      EXPECT_EQ(o.f[1], P::at(p.data(), c.R.i, c.R.t, P::kArmR) * c.fxr + c.mzr) << mode;
    }
  // Both lifted: nothing at all.
  const LawOutput<2> none = P::evaluate(p.data(), P::kSaturation | kLoads, state(0.004, 0.01, 0.3, 0.1, 0.0, 0.0));
  EXPECT_EQ(none.f[0], 0.0);
  EXPECT_EQ(none.f[1], 0.0);
}

TEST(WheelRailProfileLoads, ALoadTransferGivesTheHandPushCoefficientsAndSaturation) {
  const std::vector<double> p = cone_parameters();
  const double ql = 0.3 * kW, qr = 0.7 * kW;
  // Off centre, on a table row: the push from the contact geometry's angles at each wheel's load.
  const double y = 0.001;
  const contact::ContactState s = cone_contact(y, kR0, kB);
  const double push = qr * std::tan(s.right.contact.contact_angle) - ql * std::tan(s.left.contact.contact_angle);
  const LawInput<2> off = state(y, 0.0, 0.0, 0.0, ql, qr);
  const P::Creep c = P::creep(p.data(), kLoads, off);
  // 1e-9: the table's angles are the same geometry's, to its solver's digits (wheel_rail_profile_test.cpp).
  EXPECT_NEAR(P::evaluate(p.data(), kLoads, off).f[0] - c.fyl - c.fyr, push, 1e-9 * std::fabs(push));

  // Centred, each wheel's coefficients from its own creepages: f23 from the contact-angle spin
  // alone (psi = 0: F_t = -f23 spin, spin = -+sin(delta)/r0), f22 from a yaw's lateral creepage,
  // f11 from a yaw rate's longitudinal creepage (xi_x = -+b psi'/V at the centre). The creep force
  // F_t acts along the contact's lateral tangent, its lateral part cd F_t (cd = cos delta), and a yaw psi
  // gives the creepage eta = -psi cd there (contact_plane.hpp): so F_t = F_y / cd and f22 = dF_y / (cd^2 dpsi).
  const double delta = std::atan(kLambda), spin = std::sin(delta) / kR0, cd = std::cos(delta);
  const P::Creep c0 = P::creep(p.data(), kLoads, state(0.0, 0.0, 0.0, 0.0, ql, qr));
  const P::Creep cy = P::creep(p.data(), kLoads, state(0.0, 1e-4, 0.0, 0.0, ql, qr));  // xi_y = -1e-4
  const P::Creep cr = P::creep(p.data(), kLoads, state(0.0, 0.0, 0.0, 0.01, ql, qr));
  const double arm[2] = {P::at(p.data(), P::kRows / 2, 0.0, P::kArmL), P::at(p.data(), P::kRows / 2, 0.0, P::kArmR)};
  for (int side = 0; side < 2; ++side) {
    const double q = side == 0 ? ql : qr;
    const Hand h = at_normal(delta, q / std::cos(delta));
    const double f23 = side == 0 ? c0.fyl / (spin * cd) : -c0.fyr / (spin * cd);
    const double f22 = ((side == 0 ? cy.fyl : cy.fyr) - (side == 0 ? c0.fyl : c0.fyr)) / (1e-4 * cd * cd);
    const double f11 = (side == 0 ? cr.fxl : -cr.fxr) / (arm[side] * 0.01 / kV);
    // 1e-9: the table's centre row is these formulas at W/2 to the geometry's digits, and Hertz's
    // semi-axes at a fixed place scale exactly as N^(1/3) (the ellipse's shape does not depend on N).
    EXPECT_NEAR(f23 / h.f.f23, 1.0, 1e-9) << side;
    EXPECT_NEAR(f22 / h.f.f22, 1.0, 1e-9) << side;
    EXPECT_NEAR(f11 / h.f.f11, 1.0, 1e-9) << side;
    // The exponents themselves, against the reference load's coefficients.
    const Hand ref = at_normal(delta, 0.5 * kW / std::cos(delta));
    const double s_ = q / (0.5 * kW);
    EXPECT_NEAR(h.f.f22 / ref.f.f22, std::pow(s_, 2.0 / 3.0), 1e-12);
    EXPECT_NEAR(h.f.f23 / ref.f.f23, s_, 1e-12);
  }

  // Saturation on each wheel's own mu N: a large lateral creepage, eta = -0.02 cd.
  const P::Creep lin = P::creep(p.data(), kLoads, state(0.0, 0.02, 0.0, 0.0, ql, qr));
  const P::Creep sat = P::creep(p.data(), P::kSaturation | kLoads, state(0.0, 0.02, 0.0, 0.0, ql, qr));
  for (int side = 0; side < 2; ++side) {
    const double q = side == 0 ? ql : qr, N = q / std::cos(delta);
    const double fy = side == 0 ? lin.fyl : lin.fyr, fx = side == 0 ? lin.fxl : lin.fxr;
    const double beta = std::hypot(fx, fy / cd) / (kMu * N);  // on the tangential force F_t = F_y / cd
    ASSERT_GT(beta, 1.0);  // well into saturation at both loads
    const double factor = beta > 3.0 ? 1.0 / beta : 1.0 - beta / 3.0 + beta * beta / 27.0;
    // 1e-12: the same Shen-Hedrick-Elkins factor on the same numbers.
    EXPECT_NEAR((side == 0 ? sat.fyl : sat.fyr) / fy, factor, 1e-12) << side;
    EXPECT_LE(std::fabs(side == 0 ? sat.fyl : sat.fyr), kMu * N * cd * (1.0 + 1e-12)) << side;
  }

  // FASTSIM on the wheel's own ellipse and coefficients.
  const P::Creep fs = P::creep(p.data(), P::kFastsim | kLoads, state(0.0, 0.004, 0.0, 0.0, ql, qr));
  for (int side = 0; side < 2; ++side) {
    const double q = side == 0 ? ql : qr;
    const Hand h = at_normal(delta, q / std::cos(delta));
    const double phi = side == 0 ? -spin : spin;
    const FastsimForces f =
        fastsim(h.e.a, h.e.b, h.f.f11, h.f.f22, h.f.f23, 0.0, -0.004 * cd, phi, kMu * q / std::cos(delta), P::kFastsimStrips);
    // 1e-8: FASTSIM's inputs agree to 1e-9 (above); its forces are continuous in them. F_y = cd F_t.
    EXPECT_NEAR((side == 0 ? fs.fyl : fs.fyr) / (cd * f.fy), 1.0, 1e-8) << side;
  }
}

}  // namespace
}  // namespace railcar
