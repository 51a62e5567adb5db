// harmonic: shapes at hand-computed points, the Section 5.1 input against the
// reference port's term::HarmonicTrack bit for bit, slopes against finite
// differences, option errors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "harmonic/harmonic.hpp"
#include "term_parameters.hpp"
#include "term_track.hpp"

namespace {

using railcar::harmonic::Case;
using railcar::harmonic::HarmonicOptions;
using railcar::harmonic::HarmonicTrack;
using railcar::harmonic::Shape;

constexpr double L = 11.8872;  // 39 ft
// Literals below are hand values to 12+ digits; 1e-14 m covers their rounding
// and the evaluation's (a few ulp of 0.01 m).
constexpr double tol = 1e-14;

TEST(Harmonic, Section51ReproducesTheReferencePortsProfileBitForBit) {
  term::HarmonicTrackOptions ro;  // amplitude 0.0127, period 23.7744, stagger P/4
  const term::HarmonicTrack ref(term::table4_parameters(), 6.7056, ro);
  HarmonicOptions o;
  o.input = Case::section_5_1;  // defaults: amplitude 0.0127, period 23.7744, stagger P/4
  const HarmonicTrack t(o);
  int n = 0;
  for (double s = -7.0; s < 120.0; s += 0.0731, ++n) {
    double zl, dl, zr, dr;
    ref.profile(s, zl, dl);
    ref.profile(s - ro.period / 4.0, zr, dr);  // HarmonicTrack::update: right rail lags by the stagger
    const auto p = t.at(s);
    ASSERT_EQ(p.left_z, zl) << s;
    ASSERT_EQ(p.left_slope, dl) << s;
    ASSERT_EQ(p.right_z, zr) << s;
    ASSERT_EQ(p.right_slope, dr) << s;
  }
  EXPECT_GT(n, 1700);
  // Hand values: the left rail at a quarter period is at the bottom, -A; the
  // right rail starts at P/4 = 5.9436 m; zero before each rail's start.
  EXPECT_NEAR(t.at(23.7744 / 4).left_z, -0.0127, tol);
  EXPECT_EQ(t.at(5.9).right_z, 0.0);
  EXPECT_EQ(t.at(-0.1).left_z, 0.0);
  EXPECT_NEAR(t.at(23.7744 / 2).right_z, -0.0127, tol);
}

TEST(Harmonic, TwistRollCuspedJointsAtHandComputedPoints) {
  HarmonicOptions o;  // twist_roll, cusped
  o.amplitude = 0.01;
  o.cycles = 2;
  o.lead_in = 5.0;
  const HarmonicTrack t(o);
  // Lead-in: level.
  auto p = t.at(3.0);
  EXPECT_EQ(p.left_z, 0.0);
  EXPECT_EQ(p.right_z, 0.0);
  // Left rail starts at s = 5 (mid-rail, level); a quarter rail on:
  // z = A (cos(pi/4) - 1), dz/ds = -A (pi/L) sin(pi/4); right rail not started.
  p = t.at(5.0 + L / 4);
  EXPECT_NEAR(p.left_z, 0.01 * (std::sqrt(0.5) - 1.0), tol);
  EXPECT_NEAR(p.left_slope, -0.01 * std::numbers::pi / L * std::sqrt(0.5), tol);
  EXPECT_EQ(p.right_z, 0.0);
  // Left joint at s = 5 + L/2: cusp of depth A; crosslevel z_R - z_L = +A.
  p = t.at(5.0 + L / 2);
  EXPECT_NEAR(p.left_z, -0.01, tol);
  EXPECT_NEAR(p.right_z - p.left_z, 0.01, tol);
  // x = 0.7 L on the left (past the joint, rising): z = -0.00412214747708, slope +0.00213809967541;
  // the right rail is at x = 0.2 L: A (cos(0.2 pi) - 1) = -0.00190983005625.
  p = t.at(5.0 + 0.7 * L);
  EXPECT_NEAR(p.left_z, -0.0041221474770753, tol);
  EXPECT_NEAR(p.left_slope, 0.0021380996754136, tol);
  EXPECT_NEAR(p.right_z, 0.01 * (std::cos(0.2 * std::numbers::pi) - 1.0), tol);
  // Right joint at s = 5 + L: crosslevel -A.
  p = t.at(5.0 + L);
  EXPECT_NEAR(p.right_z - p.left_z, -0.01, tol);
  // Two cycles: the left rail ends at 5 + 2L, the right at 5 + 2.5 L; level after.
  p = t.at(5.0 + 2.2 * L);
  EXPECT_EQ(p.left_z, 0.0);
  // The right rail is at x = 1.7 L: A (|cos(1.7 pi)| - 1) = -0.00412214747708.
  EXPECT_NEAR(p.right_z, -0.0041221474770753, tol);
  EXPECT_EQ(t.at(5.0 + 2.6 * L).right_z, 0.0);
}

TEST(Harmonic, JointDipsAtHandComputedPoints) {
  HarmonicOptions o;
  o.shape = Shape::joint_dips;
  o.amplitude = 0.01;
  o.dip_length = 2.0;
  o.cycles = 3;
  const HarmonicTrack t(o);
  // Left joints at L/2 + n L; right joints half a rail later, at (n + 1) L.
  EXPECT_NEAR(t.at(L / 2).left_z, -0.01, tol);
  EXPECT_EQ(t.at(L / 2).left_slope, 0.0);
  EXPECT_EQ(t.at(L / 2).right_z, 0.0);
  // d = 0.5 m = l/4 after the joint: -A (1 + cos(pi/2))/2 = -A/2, slope A pi / 2.
  auto p = t.at(L / 2 + 0.5);
  EXPECT_NEAR(p.left_z, -0.005, tol);
  EXPECT_NEAR(p.left_slope, 0.01 * std::numbers::pi / 2, tol);
  // d = -0.3 m before the second left joint: -A (1 + cos(0.3 pi))/2 = -0.00793892626146,
  // slope -A pi sin(0.3 pi)/2 = -0.0127080092308.
  p = t.at(1.5 * L - 0.3);
  EXPECT_NEAR(p.left_z, -0.0079389262614624, tol);
  EXPECT_NEAR(p.left_slope, -0.012708009230788, tol);
  // Between dips (|d| >= l/2): level.
  EXPECT_EQ(t.at(L / 2 + 1.0).left_z, 0.0);
  EXPECT_EQ(t.at(0.75 * L).left_z, 0.0);
  // Right joint at s = L: crosslevel -A.
  EXPECT_NEAR(t.at(L).right_z - t.at(L).left_z, -0.01, tol);
  // Three joints per rail: none at 3.5 L (left) or 4 L (right).
  EXPECT_EQ(t.at(3.5 * L).left_z, 0.0);
  EXPECT_EQ(t.at(4.0 * L).right_z, 0.0);
  EXPECT_NEAR(t.at(3.0 * L).right_z, -0.01, tol);
}

TEST(Harmonic, PitchBounceHasBothRailsInPhase) {
  for (Shape shape : {Shape::cusped, Shape::joint_dips}) {
    HarmonicOptions o;
    o.input = Case::pitch_bounce;
    o.shape = shape;
    o.lead_in = 2.0;
    const HarmonicTrack t(o);
    double deepest = 0;
    for (double s = 0; s < 12 * L; s += 0.0913) {
      const auto p = t.at(s);
      ASSERT_EQ(p.left_z, p.right_z) << s;
      ASSERT_EQ(p.left_slope, p.right_slope) << s;
      deepest = std::min(deepest, p.left_z);
    }
    EXPECT_NEAR(t.at(2.0 + L / 2).left_z, -o.amplitude, tol);  // first joint
    EXPECT_GE(deepest, -o.amplitude - tol);
  }
}

TEST(Harmonic, RampScalesTheAmplitudeLinearlyFromTheEndOfTheLeadIn) {
  HarmonicOptions o;
  o.amplitude = 0.01;
  o.lead_in = 1.0;
  o.ramp_length = L;
  const HarmonicTrack t(o);
  // x = L/4 on the left rail: ramp factor r = 1/4; unramped z_u = A (cos(pi/4) - 1),
  // z_u' = -A (pi/L) sin(pi/4); ramped z = r z_u, dz/ds = r z_u' + z_u / R.
  const double zu = 0.01 * (std::sqrt(0.5) - 1.0), du = -0.01 * std::numbers::pi / L * std::sqrt(0.5);
  const auto p = t.at(1.0 + L / 4);
  EXPECT_NEAR(p.left_z, 0.25 * zu, tol);
  EXPECT_NEAR(p.left_slope, 0.25 * du + zu / L, tol);
  EXPECT_EQ(t.at(0.5).left_z, 0.0);  // lead-in
  // Past the ramp the full amplitude: the right joint at x = L.
  EXPECT_NEAR(t.at(1.0 + L).right_z, -0.01, tol);
}

TEST(Harmonic, SlopesAreTheDerivativesOfTheProfiles) {
  // Central differences with delta = 1e-5 m: truncation delta^2 |z'''| / 6 <=
  // 1e-10 * A (2 pi / 2 m)^3 / 6 ~ 5e-11, rounding eps A / delta ~ 2e-13; 1e-9
  // away from the cusps (excluded: the slope jumps there).
  for (Case c : {Case::twist_roll, Case::pitch_bounce, Case::section_5_1})
    for (Shape shape : {Shape::cusped, Shape::joint_dips}) {
      HarmonicOptions o;
      o.input = c;
      o.shape = shape;
      o.lead_in = 3.0;
      o.ramp_length = 20.0;
      const HarmonicTrack t(o);
      const double d = 1e-5;
      for (double s = 0.05; s < 80.0; s += 0.173) {
        const double lz = t.at(s).left_z;
        if (std::abs(t.at(s + d).left_slope - t.at(s - d).left_slope) > 1e-6) continue;  // a cusp
        const double num = (t.at(s + d).left_z - t.at(s - d).left_z) / (2 * d);
        EXPECT_NEAR(t.at(s).left_slope, num, 1e-9) << "s = " << s << " z = " << lz;
      }
    }
}

TEST(Harmonic, InvalidOptionsAreRejectedWithTheOptionsName) {
  const std::vector<std::pair<std::string, std::function<void(HarmonicOptions&)>>> cases = {
      {"amplitude", [](HarmonicOptions& o) { o.amplitude = -0.01; }},
      {"lead_in", [](HarmonicOptions& o) { o.lead_in = -1; }},
      {"rail_length", [](HarmonicOptions& o) { o.rail_length = 0; }},
      {"cycles", [](HarmonicOptions& o) { o.cycles = 0; }},
      {"ramp_length", [](HarmonicOptions& o) { o.ramp_length = -2; }},
      {"dip_length", [](HarmonicOptions& o) { o.shape = Shape::joint_dips, o.dip_length = 6.0; }},
      {"period", [](HarmonicOptions& o) { o.input = Case::section_5_1, o.period = 0; }},
  };
  for (const auto& [name, mutate] : cases) {
    HarmonicOptions o;
    mutate(o);
    try {
      HarmonicTrack t(o);
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
