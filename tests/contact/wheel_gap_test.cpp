// One wheel over its rail with the roll given (core/contact wheel_gap and
// WheelGapTable, docs/lateral.md "Per-wheel contact geometry"): the least
// vertical distance g(y, roll) against closed forms (cone on knife edge,
// circular arcs) to 1e-9 m, and on AAR-1B/136 RE across the rigid table's fold.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/contact/contact_geometry.hpp"
#include "tests/contact/profile_builders.hpp"

namespace railcar::contact {
namespace {

using test::cone;
using test::knife_edge;
using test::sampled;

// ---- Cone on knife edge -----------------------------------------------------
// The left wheel's point at profile s, axle centre at (y, 0), roll phi:
// w = b + s, v = lambda s - r0 across the axle; Y = y + w cos phi - v sin phi,
// Z = w sin phi + v cos phi. Over the knife at (br, 0): Y = br gives
// s = (br - y - b cos phi - r0 sin phi) / (cos phi - lambda sin phi) and
// g = Z(s), linear in y at a fixed roll. The contact angle is atan(lambda) + phi.
struct ConeGap {
  double g, s;
};
ConeGap cone_gap(double lambda, double r0, double b, double br, double y, double phi) {
  const double c = std::cos(phi), sn = std::sin(phi);
  const double s = (br - y - b * c - r0 * sn) / (c - lambda * sn);
  return {(b + s) * sn + (lambda * s - r0) * c, s};
}

TEST(WheelGap, ConeOnKnifeEdgeIsTheClosedFormTo1e9) {
  const double lambda = 0.05, r0 = 0.45, b = 0.75, br = 0.752;
  const ProfileCurve wheel(cone(lambda)), rail(knife_edge());
  ContactSetup setup;
  setup.nominal_radius = r0, setup.tape_line_half_distance = b, setup.rail_half_distance = br;
  for (double y : {-0.02, -0.004, 0.0, 0.003, 0.011})
    for (double phi : {-0.012, -0.002, 0.0, 0.005, 0.015}) {
      const ConeGap e = cone_gap(lambda, r0, b, br, y, phi);
      const WheelGap l = wheel_gap(wheel, rail, setup, y, phi);
      EXPECT_NEAR(l.contact.gap, e.g, 1e-9) << y << " " << phi;
      EXPECT_NEAR(l.contact.wheel_s, e.s, 1e-9) << y << " " << phi;
      EXPECT_NEAR(l.contact.lateral, br, 1e-12);
      EXPECT_NEAR(l.contact.contact_angle, std::atan(lambda) + phi, 1e-9);
      EXPECT_NEAR(l.contact.rolling_radius, r0 - lambda * e.s, 1e-9);
      EXPECT_FALSE(l.has_second);
      // The right wheel is the mirror: g_right(y, phi) = g_left(-y, -phi), its point at -br.
      const ConeGap m = cone_gap(lambda, r0, b, br, -y, -phi);
      const WheelGap r = wheel_gap(wheel, rail, setup, y, phi, WheelSide::right);
      EXPECT_NEAR(r.contact.gap, m.g, 1e-9);
      EXPECT_NEAR(r.contact.lateral, -br, 1e-12);
      EXPECT_NEAR(r.contact.contact_angle, std::atan(lambda) - phi, 1e-9);
    }
  // The table at the default resolution, between its nodes: g is linear in y (Hermite is exact there)
  // and smooth in roll (Hermite's remainder h^4 |d4g/droll4| / 384 with h = 1 mrad: far below 1e-9 m).
  const WheelGapTable t(wheel, rail, setup);
  for (double y : {-0.01937, -0.00411, 0.00023, 0.01359})
    for (double phi : {-0.01234, -0.00051, 0.00777}) {
      EXPECT_NEAR(t.at(y, phi).contact.gap, cone_gap(lambda, r0, b, br, y, phi).g, 1e-9) << y << " " << phi;
      EXPECT_NEAR(t.at(y, phi, WheelSide::right).contact.gap, cone_gap(lambda, r0, b, br, -y, -phi).g, 1e-9);
      EXPECT_FALSE(t.at(y, phi).across_jump);
    }
  EXPECT_THROW(t.at(0.0251, 0.0), std::out_of_range);
  EXPECT_THROW(t.at(0.0, -0.0151), std::out_of_range);
  WheelGapTableSpec narrow;
  narrow.y_max = 1e-4;  // under one 0.2 mm step: no cell
  EXPECT_THROW((void)WheelGapTable(wheel, rail, setup, narrow), std::invalid_argument);
}

// ---- Circular arcs ------------------------------------------------------------
// A concave wheel arc (radius Rw, centre Ow below it, fixed in the wheelset at
// (Wc, Vc) from the axle centre) over a rail crown (radius Rr < Rw, centre Or
// = (br, -Rr)). The least vertical distance is where the two arcs are
// parallel, at the same angle from both centres: the common direction n has
// n_Y = (Or_Y - Ow_Y) / (Rw - Rr), and g = Ow_Z - Or_Z + (Rw - Rr) n_Z with
// Ow in the track frame (axle centre at the crowns' height). The contact lies
// at Or_Y + Rr n_Y, at the angle atan2(-n_Y, n_Z).
TEST(WheelGap, CircularArcsAreTheClosedFormTo1e9) {
  const double Rw = 0.5, Rr = 0.3, d0 = 0.04, r0 = 0.45, br = 0.75;
  const double P0Y = br - Rr * std::sin(d0), P0Z = -Rr + Rr * std::cos(d0);
  const double OwY = P0Y + Rw * std::sin(d0), OwZ = P0Z - Rw * std::cos(d0);
  const Profile wp = sampled(ProfileKind::wheel, -0.03, 0.03, 1e-4, [&](double s) {
    const double Y = P0Y + s;
    return OwZ + std::sqrt(Rw * Rw - (Y - OwY) * (Y - OwY)) - P0Z;
  });
  const Profile rp = sampled(ProfileKind::rail, -0.035, 0.035, 1e-4, [&](double s) { return std::sqrt(Rr * Rr - s * s) - Rr; });
  ContactSetup setup;
  setup.nominal_radius = r0, setup.tape_line_half_distance = P0Y, setup.rail_half_distance = br;
  const ProfileCurve wheel(wp), rail(rp);
  const double Wc = OwY, Vc = OwZ - P0Z - r0;  // the wheel centre from the axle centre
  // Conformal arcs: the contact moves by Rr / (Rw - Rr) = 1.5 times the wheel centre's offset from the
  // crown's, which is about y + 0.95 phi here; within +-4 mm and +-4 mrad it stays on both profiles.
  for (double y : {-0.004, -0.001, 0.0, 0.002, 0.004})
    for (double phi : {-0.004, 0.0, 0.002, 0.004}) {
      const double oY = y + Wc * std::cos(phi) - Vc * std::sin(phi), oZ = Wc * std::sin(phi) + Vc * std::cos(phi);
      const double nY = (br - oY) / (Rw - Rr), nZ = std::sqrt(1.0 - nY * nY);
      const WheelGap l = wheel_gap(wheel, rail, setup, y, phi);
      EXPECT_NEAR(l.contact.gap, oZ + Rr + (Rw - Rr) * nZ, 1e-9) << y << " " << phi;
      EXPECT_NEAR(l.contact.lateral, br + Rr * nY, 1e-9) << y << " " << phi;
      EXPECT_NEAR(l.contact.contact_angle, std::atan2(-nY, nZ), 1e-9) << y << " " << phi;
      // One rail point's distance (the overlap strips' input): at the contact it is g, and the rail's
      // inclination there is the contact angle (the surfaces are parallel at the least distance).
      const RailPointGap q = rail_point_gap(wheel, rail, setup, y, phi, l.contact.rail_s);
      ASSERT_TRUE(q.valid);
      EXPECT_NEAR(q.gap, l.contact.gap, 1e-12);
      EXPECT_NEAR(q.angle, l.contact.contact_angle, 1e-9);
      EXPECT_NEAR(q.lateral, l.contact.lateral, 1e-12);
      // Beside it the distance is larger by about (1/Rr - 1/Rw) ds^2 / 2 / cos^3: the least, checked.
      EXPECT_GT(rail_point_gap(wheel, rail, setup, y, phi, l.contact.rail_s + 1e-3).gap, q.gap);
      EXPECT_GT(rail_point_gap(wheel, rail, setup, y, phi, l.contact.rail_s - 1e-3).gap, q.gap);
    }
}

// ---- AAR-1B on 136 RE: the table, and the rigid fold ---------------------------
struct Shipped {
  Profile wp, rp;
  ContactSetup setup;
  Shipped() {
    const std::filesystem::path dir = RAILCAR_PROFILES_DIR;
    wp = read_profile(dir / "aar_1b_wheel.csv");
    rp = read_profile(dir / "136re_rail.csv");
    setup = placement_from_gauge(wp, rp, 1.4351, 1.3462, 0.0159, 0.4572, std::atan(1.0 / 40));
  }
};

// The rigid table's fold (docs/lateral.md): at y = 10.58 mm the two wheels'
// gaps are equal at three rolls (the two-contact constraint has three
// solutions there), yet each wheel's g(y, roll) is one least value: the table
// of it, at the shipped resolution (0.2 mm, 1 mrad), meets the direct search
// at off-grid points inside the fold to its interpolation error.
TEST(WheelGap, IsOneValuePerRollAcrossTheRigidFoldOfAar1b) {
  const Shipped k;
  const ProfileCurve w(k.wp), r(k.rp);
  const double y = 0.01058;
  int roots = 0;
  double previous = 0;
  for (int i = 0; i <= 120; ++i) {  // 3 .. 9 mrad every 0.05 mrad
    const double phi = 3e-3 + i * 5e-5;
    const double imbalance = wheel_gap(w, r, k.setup, y, phi).contact.gap -
                             wheel_gap(w, r, k.setup, y, phi, WheelSide::right).contact.gap;
    if (i > 0 && (imbalance > 0.0) != (previous > 0.0)) ++roots;
    previous = imbalance;
  }
  EXPECT_EQ(roots, 3) << "the rigid two-contact constraint's three rolls at y = 10.58 mm";

  WheelGapTableSpec spec;
  spec.y_max = 0.012, spec.roll_max = 0.01;  // the region of the fold only: a test's cost
  const WheelGapTable t(w, r, k.setup, spec);
  // Off-grid points in the fold band, and a sweep over the table (off the marked jump cells). g is
  // cubic Hermite in each cell with its exact node derivatives (measured 1.5e-6 m worst in the band,
  // 4.2e-7 m over the sweep; bilinear with the same nodes: 2.8e-5 m in the band). Tolerance: 1% of a
  // face contact's vertical penetration (3.4e-4 m empty, docs/lateral.md), i.e. 1.5% of its Hertz force.
  const double tolerance = 3.4e-6;
  int checked = 0;
  const auto check = [&](double yq, double phi) {
    const WheelGapTable::Value v = t.at(yq, phi);
    if (v.across_jump) return;  // the contact point's jump is reported, not interpolated
    ++checked;
    EXPECT_NEAR(v.contact.gap, wheel_gap(w, r, k.setup, yq, phi).contact.gap, tolerance) << yq << " " << phi;
  };
  for (double yq : {0.01049, 0.01058, 0.01067})
    for (double phi : {0.00345, 0.0051, 0.00787}) check(yq, phi);
  for (int iy = 0; iy < 40; ++iy)
    for (int ir = 0; ir < 10; ++ir) check(-0.0117 + iy * 0.000593, -0.0097 + ir * 0.00197);
  EXPECT_GT(checked, 350);  // of 409: the marked cells are few
  // At roll 3.44 mrad the least distance jumps from the throat (45 degrees) to the face (75 degrees)
  // between y = 10.690 and 10.691 mm (the constructed throat arc and the rail's gauge corner have the
  // same 0.5 in radius, so the gap is flat along the arc): the cell across it is marked.
  EXPECT_TRUE(t.at(0.0107, 0.00344).across_jump);
  EXPECT_FALSE(t.at(0.0095, 0.00344).across_jump);
}

}  // namespace
}  // namespace railcar::contact
