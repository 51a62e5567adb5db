// The lateral laws on a track with lateral geometry (issue 25,
// components/connectors/track_relative.hpp): they read the wheelset relative
// to the track centreline at its axle (alignment y_t, heading y_t'/V) and the
// absolute yaw rate, and wheel_rail_profile each wheel against its own rail.
// Checked here against the definitions: a track with a constant lateral
// offset, or a constant heading, gives no force on a wheelset centred on it
// and aligned with it; no lateral input gives the rows' own bits; a gauge
// variation reads each wheel's columns where it stands on its rail.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <algorithm>
#include <cmath>

#include "components/connectors/connector_types.hpp"
#include "components/connectors/track_relative.hpp"
#include "tests/components/law_call.hpp"
#include "tests/components/profile_law_parameters.hpp"

namespace railcar {
namespace {

constexpr double kV = 20.0;

/// A wheelset at absolute y, psi with rates yd, psid on a track whose rails
/// are at y_right, y_left with rates yd_right, yd_left.
LawInput<2> on_track(double y, double psi, double yd, double psid, double y_right, double y_left, double yd_right,
                     double yd_left) {
  return {{-y, -psi}, {-yd, -psid}, 0.0, {y_right, y_left}, {yd_right, yd_left}};
}

/// wheel_rail_creep with spin, gravitational stiffness and saturation, V = 20 m/s.
LawOutput<2> creep(const LawInput<2>& in) {
  return call_law<WheelRailCreep>({1e7, 1e7, 1e4, 1e2, 0.05, 0.4572, 0.715, 1e5, 0.3, kV},
                                  WheelRailCreep::kSpin | WheelRailCreep::kGravitational | WheelRailCreep::kSaturation,
                                  in);
}

/// wheel_rail_profile for new AAR-1B wheels on 136 RE rail at the schema's defaults, V = 20 m/s.
std::vector<double> aar1b_parameters() {
  return profile_law_parameters("aar_1b_wheel.csv", "136re_rail.csv", 1.4351, 40.0, 0.012, kV);
}

TEST(TrackRelative, IsTheWheelsetLessTheAlignmentAndTheHeadingWithTheAbsoluteYawRate) {
  // Rails at 0.004, 0.006 (alignment 0.005, gauge 2 mm wider), rates 0.1, 0.3
  // (alignment rate 0.2: heading 0.01 at 20 m/s).
  const TrackRelative r = track_relative(on_track(0.007, 0.02, 0.5, 0.3, 0.004, 0.006, 0.1, 0.3), kV);
  EXPECT_DOUBLE_EQ(r.y, 0.002);
  EXPECT_DOUBLE_EQ(r.psi, 0.01);
  EXPECT_DOUBLE_EQ(r.yd, 0.3);
  EXPECT_EQ(r.psid, 0.3);  // absolute: the wheel material's slip against fixed rails
  EXPECT_DOUBLE_EQ(r.half_g, 0.001);
  // The lateral creepage is the same absolute or relative: y'/V - psi.
  EXPECT_NEAR(r.yd / kV - r.psi, 0.5 / kV - 0.02, 1e-16);
}

TEST(TrackRelative, NoLateralInputGivesTheRowsThemselvesBitForBit) {
  const LawInput<2> plain{{-0.0031, 0.0007}, {0.013, -0.021}, 0.0};
  const TrackRelative r = track_relative(plain, kV);
  EXPECT_EQ(r.y, 0.0031);
  EXPECT_EQ(r.psi, -0.0007);
  EXPECT_EQ(r.yd, -0.013);
  EXPECT_EQ(r.psid, 0.021);
  EXPECT_EQ(r.half_g, 0.0);
  // And the laws give the bits they gave without lateral channels.
  const LawOutput<2> with = creep(on_track(0.0031, -0.0007, -0.013, 0.021, 0.0, 0.0, 0.0, 0.0));
  const LawOutput<2> without = creep(plain);
  EXPECT_EQ(with.f[0], without.f[0]);
  EXPECT_EQ(with.f[1], without.f[1]);
}

TEST(WheelRailCreepOnTrack, AConstantLateralOffsetGivesNoForceOnAWheelsetCentredOnIt) {
  for (double offset : {0.005, -0.012}) {
    const LawOutput<2> o = creep(on_track(offset, 0.0, 0.0, 0.0, offset, offset, 0.0, 0.0));
    EXPECT_EQ(o.f[0], 0.0) << offset;
    EXPECT_EQ(o.f[1], 0.0) << offset;
  }
  // The same wheelset on the centred track is pushed back (k_g y = 35 N) and
  // yawed (2 f11 b lambda y / r0 = 7.8 kN m): the test can fail.
  const LawOutput<2> off = creep(on_track(0.005, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
  EXPECT_LT(off.f[0], -30.0);
  EXPECT_GT(std::abs(off.f[1]), 1e3);
}

TEST(WheelRailCreepOnTrack, AConstantHeadingGivesNoForceOnAWheelsetFollowingIt) {
  // The track turned by 2 mrad: the centreline at 0.03 m here, rate V psi_t;
  // the wheelset on it, aligned with it, moving sideways at V psi_t.
  const double psi_t = 0.002, yt = 0.03, rate = kV * psi_t;
  const LawOutput<2> o = creep(on_track(yt, psi_t, rate, 0.0, yt, yt, rate, rate));
  EXPECT_NEAR(o.f[0], 0.0, 1e-9);  // N: rounding of psi_t = (V psi_t) / V
  EXPECT_NEAR(o.f[1], 0.0, 1e-9);
  // Aligned with the ground instead, it meets the rails at 2 mrad: 2 f22 psi_t = 40 kN before saturation.
  const LawOutput<2> yawed = creep(on_track(yt, 0.0, rate, 0.0, yt, yt, rate, rate));
  EXPECT_GT(std::abs(yawed.f[0]), 1e4);
}

TEST(WheelRailProfileOnTrack, AConstantOffsetAndAConstantHeadingGiveNoForceOnAWheelsetOnThem) {
  const std::vector<double> p = aar1b_parameters();
  const auto law = [&](const LawInput<2>& in) { return WheelRailProfile::evaluate(p.data(), 0, in); };
  const LawOutput<2> centred = law(on_track(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
  const LawOutput<2> offset = law(on_track(0.004, 0.0, 0.0, 0.0, 0.004, 0.004, 0.0, 0.0));
  EXPECT_EQ(offset.f[0], centred.f[0]);
  EXPECT_EQ(offset.f[1], centred.f[1]);
  EXPECT_NEAR(centred.f[0], 0.0, 1e-6);  // the symmetric pair, centred
  const double psi_t = 0.0015, rate = kV * psi_t;
  const LawOutput<2> heading = law(on_track(0.01, psi_t, rate, 0.0, 0.01, 0.01, rate, rate));
  EXPECT_NEAR(heading.f[0], centred.f[0], 1e-6);
  EXPECT_NEAR(heading.f[1], centred.f[1], 1e-6);
  // Off the centre on the centred track: pushed back. At 11 mm, on the flange
  // (-34 kN). Not at 3-10 mm: in the AAR-1B's throat the zero-rate lateral
  // force is outward there (+129 N at 3 mm, +157 N at 4 mm, +12 kN at 10 mm),
  // the spin creep force of the throat's contact angle outweighing the normal
  // forces' push, since the profiles carry their full digits (docs/lateral.md,
  // "The profile contact law"); with the 0.1 um files it was -100 N or less at 4 mm.
  const LawOutput<2> off = law(on_track(0.011, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
  EXPECT_LT(off.f[0], -100.0);
}

TEST(WheelRailProfileOnTrack, SaturatedSpinTurnsTheThroatsOutwardForceRestoring) {
  // The throat finding above with FASTSIM (saturation = "fastsim";
  // docs/lateral.md, "The profile contact law"): at zero rates and yaw the
  // linear law's outward force at 3-10 mm becomes restoring, by more than
  // 5 kN, and the flanging (left) wheel's lateral creep force stays within its
  // mu N (linear: up to 3.4 mu N at 10 mm). The printed table of the doc is
  // this test's recorded properties.
  using P = WheelRailProfile;
  const std::vector<double> p = aar1b_parameters();
  for (double mm : {3.0, 4.0, 6.0, 8.0, 10.0}) {
    const LawInput<2> in = on_track(mm * 1e-3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    const double linear = P::evaluate(p.data(), 0, in).f[0];
    const double she = P::evaluate(p.data(), P::kSaturation, in).f[0];
    const double fastsim = P::evaluate(p.data(), P::kFastsim, in).f[0];
    const P::Creep c = P::creep(p.data(), P::kFastsim, in);
    const double mu_n = p[0] * P::at(p.data(), c.L.i, c.L.t, P::kNormalL);
    // Linear, the throat's outward force is left at 8 and 10 mm only: since the creep force acts along
    // the contact's lateral tangent (contact_plane.hpp, 2026-12-25) the spin creep force's lateral part
    // is cos(delta) of it, and at 3-6 mm the normal forces' push now outweighs it (docs/lateral.md).
    if (mm >= 8.0) {
      EXPECT_GT(linear, 100.0) << mm;
    } else {
      EXPECT_LT(linear, 0.0) << mm;
    }
    EXPECT_LT(fastsim, -5e3) << mm;
    EXPECT_LT(std::hypot(c.fxl, c.fyl), mu_n * (1 + 1e-12)) << mm;
    const std::string at = std::to_string(static_cast<int>(mm)) + "mm";
    RecordProperty("linear_" + at, std::to_string(linear));
    RecordProperty("she_" + at, std::to_string(she));
    RecordProperty("fastsim_" + at, std::to_string(fastsim));
    RecordProperty("fastsim_left_fy_" + at, std::to_string(c.fyl));
  }
}

TEST(WheelRailProfileOnTrack, EachWheelReadsItsColumnsWhereItStandsOnItsOwnRail) {
  using P = WheelRailProfile;
  const std::vector<double> p = aar1b_parameters();
  // The right rail moved 3 mm to the left (the gauge 3 mm tighter), the
  // wheelset centred on the left rail: the left wheel at its centred place,
  // the right one 3 mm to the right of its rail's centred place.
  const double d = 0.003;
  const LawOutput<2> o = P::evaluate(p.data(), 0, on_track(0.0, 0.0, 0.0, 0.0, d, 0.0, 0.0, 0.0));
  const P::Place L = P::place(p.data(), 0.0), R = P::place(p.data(), -d);
  // Standing still in yaw and sideways, the creepages are the radius terms only; each wheel's spin
  // creep force acts along its contact's lateral tangent, cos(delta) of it laterally (contact_plane.hpp),
  // delta from each wheel's own normal-force column, N = (W/2)/cos(delta), at its own place.
  const double xl = -P::at(p.data(), L.i, L.t, P::kRadiusL), xr = -P::at(p.data(), R.i, R.t, P::kRadiusR);
  const double cl = 0.5 * p[3] / P::at(p.data(), L.i, L.t, P::kNormalL), cr = 0.5 * p[3] / P::at(p.data(), R.i, R.t, P::kNormalR);
  const double fyl = -P::at(p.data(), L.i, L.t, P::kF23L) * P::at(p.data(), L.i, L.t, P::kSpinL) * cl;
  const double fyr = -P::at(p.data(), R.i, R.t, P::kF23R) * P::at(p.data(), R.i, R.t, P::kSpinR) * cr;
  const double push = P::at(p.data(), L.i, L.t_out, P::kPushL) + P::at(p.data(), R.i, R.t_out, P::kPushR);
  // 1e-9 of the terms: the law's cos(delta) is from the push column's tan, this one from the normal
  // force's; the two columns are one contact angle's to rounding at a row, and these places are rows.
  EXPECT_NEAR(o.f[0], fyl + fyr + push, 1e-9 * (std::fabs(fyl) + std::fabs(fyr) + std::fabs(push)));
  const double m = -P::at(p.data(), L.i, L.t, P::kArmL) * (-P::at(p.data(), L.i, L.t, P::kF11L) * xl) +
                   P::at(p.data(), R.i, R.t, P::kArmR) * (-P::at(p.data(), R.i, R.t, P::kF11R) * xr);
  EXPECT_DOUBLE_EQ(o.f[1], m);
  // A tighter gauge pushes the wheelset off the closing rail's flange side: not
  // the centred value (the gauge is read).
  const LawOutput<2> centred = P::evaluate(p.data(), 0, on_track(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
  EXPECT_GT(std::abs(o.f[0] - centred.f[0]), 1.0);
}

TEST(WheelRailProfileOnTrack, AWiderGaugeOnACentredWheelsetLeavesNoNetForceByTheSymmetry) {
  const std::vector<double> p = aar1b_parameters();
  const LawOutput<2> o = WheelRailProfile::evaluate(p.data(), 0, on_track(0.0, 0.0, 0.0, 0.0, -0.002, 0.002, 0.0, 0.0));
  EXPECT_NEAR(o.f[0], 0.0, 1e-6);
  EXPECT_NEAR(o.f[1], 0.0, 1e-6);
}

TEST(TrackRelative, TheLateralLawsDeclareTheirRailAndNoOtherLawDoes) {
  for (const ConnectorTypeInfo& t : connector_types()) {
    const bool lateral = t.type == ConnectorType::wheel_rail_creep || t.type == ConnectorType::wheel_rail_profile ||
                         t.type == ConnectorType::wheel_rail_elastic;
    EXPECT_EQ(t.uses_lateral_rail, lateral) << t.name;
  }
}

}  // namespace
}  // namespace railcar
