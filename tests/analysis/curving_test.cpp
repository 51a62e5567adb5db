// Quasi-static curving (core/analysis/curving.hpp, docs/curving.md "Checks"),
// each against a closed form derived here, independently of the code.
//
// 1. The linear steady curving of a two-axle truck (the classic problem of
//    Boocock 1969 and Wickens' "Fundamentals of Rail Vehicle Dynamics", 2003;
//    the closed form below is our derivation of that linear problem, not a
//    transcription of theirs). A frame at x = 0 and two wheelsets at x = +-a,
//    each wheelset held to the frame by a lateral spring k_y and a yaw spring
//    k_psi at its centre; conical wheels (lambda, r0, contacts +-b), linear
//    creep f11, f22, no spin, no gravitational stiffness; a curve of curvature
//    k at the balance speed of its cant, so that no body force acts in the track
//    plane. In the track frame (each body against the track under it; the
//    track at x = +-a lies k a^2/2 off the frame's tangent and heads +-k a)
//    the springs' deflections are
//      u_i = y_i + k a^2/2 - y_f - x_i psi_f,   v_i = psi_i + k x_i - psi_f,
//    and the creep forces at rest (rates zero) F_i = 2 f22 psi_i,
//    M_i = -2 f11 b (b k + lambda y_i / r0). Equilibrium:
//      wheelset i, lateral: 2 f22 psi_i - k_y u_i = 0;  yaw: M_i - k_psi v_i = 0
//      frame, lateral: k_y (u_1 + u_2) = 0;  yaw: k_y a (u_1 - u_2) + k_psi (v_1 + v_2) = 0.
//    So u_1 = -u_2 = u, psi_1 = -psi_2 = k_y u / (2 f22), psi_f = k_y a u / k_psi,
//    and the wheelsets' yaw equations, summed and subtracted, give
//      u = -(k_psi r0 k a / (f11 b lambda)) / [2 (1 + a^2 k_y / k_psi) + k_psi k_y r0 / (2 f11 f22 b lambda)],
//      y_1 + y_2 = (r0 / lambda)(k_y a u / (f11 b) - 2 b k),
//      y_1 - y_2 = 2 u (1 + a^2 k_y / k_psi).
//    The leading wheelset's angle of attack is -psi_1 (> 0: its front points
//    outwards), the trailing one's -psi_2; the net lateral force of the rails
//    on each is 2 f22 psi_i = +-k_y u: the steering forces, equal and opposite.
//    Limits: k_psi -> 0 gives psi_i -> 0 and y_i -> -b k r0 / lambda (pure
//    rolling); that radial case is checked too.
// 2. A free wheelset (assemblies/wheelset_free.toml) on a canted curve: the
//    rails' net lateral force balances the d'Alembert force, F = m (V^2 k cos
//    theta - g sin theta): zero to round-off at the balance speed, m V^2 k
//    without cant; and it runs at the pure-rolling offset y = -b k r0 / lambda.
// 3. The sum of the net lateral forces over every wheelset of the 3-D hopper is
//    zero to round-off at the balance speed (each wheelset's is not: the
//    steering forces of its truck, as in 1), and equals the car's mass times
//    V^2 k cos theta - g sin theta off it; the car on tangent track is the
//    car without the curve, bit for bit.
// 4. Friction that holds (docs/curving.md "Friction in the steady state"): a
//    body of mass m on a lateral spring k and, beside it, a friction slider
//    (friction spring K_F, breakaway F_C) to the ground, on a curve without
//    cant at V: the curve's load P = m V^2 k_c pushes it outwards. Entering the
//    curve from the tangent (the slider unloaded there), the slider sticks
//    while it can: y = P / (k + K_F), its force K_F y, if that is below F_C;
//    beyond, it slides at F_C and y = (P - F_C) / k. With the friction
//    unloaded (the rule at rest) y = P / k.
// 5. On tangent track friction holding changes nothing: the hopper's state is
//    the rest's, bit for bit, every friction element stuck.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/analysis/curving.hpp"
#include "core/analysis/force_evaluation.hpp"
#include "core/analysis/rest_start.hpp"
#include "core/assembler/metric_sources.hpp"
#include "core/plotting/history_channels.hpp"
#include "core/rail/track_geometry.hpp"
#include "core/run/curved_track.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

// The truck's numbers (representative: a freight wheelset's, a stiff primary suspension).
constexpr double a = 0.9, ky = 2e6, kpsi = 2e6, f11 = 1e7, f22 = 1e7, b = 0.715, r0 = 0.4572, lambda = 0.05;

const char* kTruck = R"(
[car]
description = "two-axle truck for the steady-curving closed form"
[parameters]
R0 = 0.4572
KY = 2e6
KPSI = 2e6
[solver]
step = 1e-4
duration = 1.0
speed = 20.0
start = "rest"
[[body]]
name = "frame"
type = "lateral_bolster"
position = [0.0, 0.0, "$R0"]
mass = 2000.0
roll_inertia = 800.0
yaw_inertia = 1500.0
[[repeat]]
for = { AX = ["lead", "trail"], X = [0.9, -0.9] }
[[repeat.body]]
name = "wheelset_{AX}"
type = "lateral_wheelset"
position = ["{X}", 0.0, "$R0"]
mass = 1427.0
roll_inertia = 850.0
yaw_inertia = 850.0
[[repeat.connector]]
name = "wheel_right_{AX}"
type = "wheel_rail_contact"
a = "wheelset_{AX}"
rail = "right"
point = ["{X}", -0.715, 0.0]
stiffness = 1.75e7
damping = 22500.0
[[repeat.connector]]
name = "wheel_left_{AX}"
type = "wheel_rail_contact"
a = "wheelset_{AX}"
rail = "left"
point = ["{X}", 0.715, 0.0]
stiffness = 1.75e7
damping = 22500.0
[[repeat.connector]]
name = "creep_{AX}"
type = "wheel_rail_creep"
a = "wheelset_{AX}"
b = "ground"
point = ["{X}", 0.0, "$R0"]
longitudinal_creep = 1e7
lateral_creep = 1e7
conicity = 0.05
rolling_radius = 0.4572
contact_half_distance = 0.715
axle_load = 20000.0
gravitational_stiffness = "false"
[[repeat.connector]]
name = "primary_{AX}"
type = "lateral_yaw_spring"
a = "wheelset_{AX}"
b = "frame"
point = ["{X}", 0.0, "$R0"]
lateral_stiffness = "$KY"
yaw_stiffness = "$KPSI"
[[repeat.connector]]
name = "support_right_{AX}"
type = "linear_spring"
a = "wheelset_{AX}"
b = "frame"
point = ["{X}", -0.9, "$R0"]
direction = "vertical"
stiffness = 1e6
[[repeat.connector]]
name = "support_left_{AX}"
type = "linear_spring"
a = "wheelset_{AX}"
b = "frame"
point = ["{X}", 0.9, "$R0"]
direction = "vertical"
stiffness = 1e6
)";

Model truck(double k_psi) {
  LoadOptions o;
  o.sets = {"parameters.KY=" + std::to_string(ky), "parameters.KPSI=" + std::to_string(k_psi)};
  return test::assembled(load_assembly_text(std::string(kTruck), "two_axle_truck.toml", o));
}

struct Closed {
  double y1, y2, psi1, psi2, force1;
};

Closed closed_form(double k, double k_psi) {
  const double u = -(k_psi * r0 * k * a / (f11 * b * lambda)) /
                   (2.0 * (1.0 + a * a * ky / k_psi) + k_psi * ky * r0 / (2.0 * f11 * f22 * b * lambda));
  const double sum = (r0 / lambda) * (ky * a * u / (f11 * b) - 2.0 * b * k);
  const double diff = 2.0 * u * (1.0 + a * a * ky / k_psi);
  const double psi1 = ky * u / (2.0 * f22);
  return {(sum + diff) / 2.0, (sum - diff) / 2.0, psi1, -psi1, ky * u};
}

const WheelsetCurving& wheelset(const CurvingPoint& p, const std::string& law) {
  for (const WheelsetCurving& w : p.wheelsets)
    if (w.law == law) return w;
  ADD_FAILURE() << "no " << law;
  return p.wheelsets.front();
}

/// The steady curving state, which the solver must find.
CurvingPoint steady(const Model& m, double V, double k, double theta, const CurvingOptions& o = {}) {
  const CurvingPoint p = curving_at(m, V, k, theta, o);
  EXPECT_TRUE(p.equilibrium.found) << V << " m/s: " << p.equilibrium.status;
  return p;
}

// At the balance speed of a 1000 m curve (V = 20 m/s, theta = atan(V^2 k / g)).
CurvingPoint truck_on_curve(double k_psi) {
  const Model m = truck(k_psi);
  const double V = 20.0, k = 1e-3;
  const CurvingPoint p = steady(m, V, k, std::atan(V * V * k / m.gravity));
  EXPECT_NEAR(p.uncompensated, 0.0, 1e-15);
  return p;
}

TEST(Curving, TwoAxleTruckAgainstTheLinearClosedForm) {
  const CurvingPoint p = truck_on_curve(kpsi);
  const Closed c = closed_form(1e-3, kpsi);
  const WheelsetCurving& lead = wheelset(p, "creep_lead");
  const WheelsetCurving& trail = wheelset(p, "creep_trail");
  EXPECT_EQ(lead.x, a);
  // The model is the linear problem itself: far inside the 2 % the issue asks.
  EXPECT_NEAR(lead.lateral / c.y1, 1.0, 1e-6) << lead.lateral << " closed form " << c.y1;
  EXPECT_NEAR(trail.lateral / c.y2, 1.0, 1e-6) << trail.lateral << " closed form " << c.y2;
  EXPECT_NEAR(lead.yaw_from_radial / c.psi1, 1.0, 1e-6) << lead.yaw_from_radial << " closed form " << c.psi1;
  EXPECT_NEAR(trail.yaw_from_radial / c.psi2, 1.0, 1e-6);
  EXPECT_NEAR(lead.angle_of_attack, -c.psi1, 1e-6 * std::fabs(c.psi1));  // a left curve: outward is -y
  EXPECT_GT(lead.angle_of_attack, 0.0);  // the leading axle points outwards, the trailing one inwards
  EXPECT_LT(trail.angle_of_attack, 0.0);
  EXPECT_NEAR(lead.lateral_force / c.force1, 1.0, 1e-6);
  EXPECT_NEAR(trail.lateral_force / -c.force1, 1.0, 1e-6);
  EXPECT_NEAR(lead.lateral_force + trail.lateral_force, 0.0, 1e-9 * std::fabs(c.force1));  // balance: no net force
}

TEST(Curving, SoftYawSteersRadially) {
  const double soft = 1.0;  // N m/rad: the wheelsets free to steer
  const CurvingPoint p = truck_on_curve(soft);
  const Closed c = closed_form(1e-3, soft);
  const double rolling = -b * 1e-3 * r0 / lambda;  // pure rolling
  EXPECT_NEAR(c.y1 / rolling, 1.0, 1e-5);
  EXPECT_NEAR(wheelset(p, "creep_lead").lateral / rolling, 1.0, 1e-5);
  EXPECT_NEAR(wheelset(p, "creep_trail").lateral / rolling, 1.0, 1e-5);
  EXPECT_LT(std::fabs(wheelset(p, "creep_lead").yaw_from_radial), 1e-8);
}

TEST(Curving, FreeWheelsetBalancesTheCurvesBodyForce) {
  const Model m = test::shipped("wheelset_free.toml");
  const double mass = 1427.0, W = 13994.1, V = 20.0, k = 1.0 / 500.0;
  const double theta = cant_angle(0.1, 1.5);
  const double vb = balance_speed(k, theta, m.gravity);
  const CurvingPoint at_balance = steady(m, vb, k, theta);
  ASSERT_EQ(at_balance.wheelsets.size(), 1u);
  EXPECT_LT(std::fabs(at_balance.wheelsets[0].lateral_force), 1e-8 * W) << at_balance.wheelsets[0].lateral_force;
  EXPECT_NEAR(at_balance.wheelsets[0].lateral / (-b * k * r0 / lambda), 1.0, 1e-6);
  const CurvingPoint flat = steady(m, V, k, 0.0);
  ASSERT_EQ(flat.wheelsets.size(), 1u);
  EXPECT_NEAR(flat.wheelsets[0].lateral_force / (mass * V * V * k), 1.0, 1e-8);
  const CurvingPoint canted = steady(m, V, -k, -theta);  // a right curve: the force to the right
  ASSERT_EQ(canted.wheelsets.size(), 1u);
  EXPECT_NEAR(canted.wheelsets[0].lateral_force / (mass * (-V * V * k * std::cos(theta) + m.gravity * std::sin(theta))),
              1.0, 1e-8);
  EXPECT_NEAR(canted.wheelsets[0].lateral / (b * k * r0 / lambda), 1.0, 1e-6);
}

TEST(Curving, HopperNetLateralForceAtTheBalanceSpeed) {
  const Model m = test::shipped("hopper_3d.toml");
  Eigen::VectorXd uy = Eigen::VectorXd::Zero(m.nq);  // every body moved 1 m to the left
  for (int r = 0; r < m.nq; ++r)
    if (m.dof_kinds[static_cast<size_t>(r)] == DofKind::translation(Axis::y)) uy[r] = 1.0;
  const double mass = uy.dot(m.mass * uy);
  const double k = 1.0 / 400.0, theta = cant_angle(0.05, 1.5), vb = balance_speed(k, theta, m.gravity);
  for (double V : {vb, 20.0}) {
    const CurvingPoint p = steady(m, V, k, theta);
    ASSERT_EQ(p.wheelsets.size(), 4u);
    double sum = 0.0;
    for (const WheelsetCurving& w : p.wheelsets) sum += w.lateral_force;
    const double want = mass * (V * V * k * std::cos(theta) - m.gravity * std::sin(theta));
    EXPECT_NEAR(sum, want, 1e-9 * m.gravity * mass) << V;
    EXPECT_EQ(p.trucks.size(), 2u);
  }
}

// ---- Dynamic curving: runs on track geometry (core/run/curved_track.hpp,
// docs/curving.md "Dynamic curving").
//
// 4. The two-axle truck of 1 runs at V along a tangent, a clothoid into a
//    1000 m curve at its balance cant, and the curve: once the transient of the
//    spiral has died out in the curve, each wheelset's place against the track
//    and its yaw from the radial are the quasi-static solver's (curving_at) and
//    the closed form's; the run and the solver share no code but the laws.
// 5. A free wheelset (wheelset_free.toml) through a spiral into a canted
//    curve at its balance speed: the rails' net lateral force on it in the
//    curve (its mean over a period of the kinematic oscillation the spiral
//    starts) is zero against the axle load, and m V^2 k without the cant.
// 6. On a geometry that is tangent track everywhere the run is the run without
//    geometry, bit for bit (every curve input zero: the tangent branches).

/// A tangent of `tangent` m, a clothoid of `spiral` m to curvature k and cant e, then `curve` m of the curve.
TrackGeometry entry(double tangent, double spiral, double curve, double k, double e) {
  TrackSegment t, s, c;
  t.length = tangent;
  s.kind = TrackSegment::Kind::spiral, s.length = spiral, s.curvature = k, s.cant = e;
  c.kind = TrackSegment::Kind::curve, c.length = curve, c.curvature = k, c.cant = e;
  return TrackGeometry::from_segments({t, s, c});
}

/// m (at rest on level track) run for `duration` s at V on `g` (none: tangent track without geometry).
struct GeometryRun {
  RunOutput out;
  std::vector<double> y;
  std::unique_ptr<RunState> state;
};
GeometryRun run_on(Model m, double V, double duration, const std::optional<TrackGeometry>& g) {
  set_running_speed(m, V);
  m = model_at_start(m, "rest");
  if (g) m.track_geometry = std::make_shared<const TrackGeometry>(*g);
  std::unique_ptr<RailInput> rail = on_track_geometry(std::make_unique<FlatRail>(m.rail_channels), m, V);
  RunSettings s;
  s.step = 1e-4, s.duration = duration, s.every = 1000000;
  GeometryRun r;
  r.state = std::make_unique<RunState>(m);
  r.out = run_from(m, *rail, s, *r.state);
  r.y = r.state->y;
  return r;
}

TEST(DynamicCurving, TruckThroughASpiralSettlesToTheQuasiStaticCurve) {
  // At 20 m/s the truck's kinematic mode, started by the spiral, is lightly
  // damped (its amplitude falls by about half in 3 s): each quantity is taken
  // as its mean over the run's last 2 s, 5 to 7 s after the car's centre
  // entered the curve (at 3 s, after 20 m of tangent and a 40 m clothoid).
  const double V = 20.0, k = 1e-3, theta = std::atan(V * V * k / 9.81), duration = 10.0, window = 2.0;
  Model m = truck(kpsi);
  set_running_speed(m, V);
  m = model_at_start(m, "rest");
  m.track_geometry = std::make_shared<const TrackGeometry>(entry(20.0, 40.0, 400.0, k, 1.5 * std::sin(theta)));
  std::unique_ptr<RailInput> rail = on_track_geometry(std::make_unique<FlatRail>(m.rail_channels), m, V);
  const std::vector<HistoryChannel> all = all_history_channels(m);
  const char* names[] = {"wheelset.creep_lead.lateral", "wheelset.creep_trail.lateral", "wheelset.creep_lead.yaw",
                         "wheelset.creep_trail.yaw", "wheelset.creep_lead.angle_of_attack"};
  std::vector<const HistoryChannel*> chosen;
  for (const char* n : names)
    for (const HistoryChannel& c : all)
      if (c.name == n) chosen.push_back(&c);
  ASSERT_EQ(chosen.size(), 5u);
  std::vector<double> mean(5, 0.0);
  long n = 0;
  RunSettings s;
  s.step = 1e-4, s.duration = duration, s.every = 1000000;
  s.on_step = [&](double t, const std::vector<double>& y, const Data& d) {
    if (t <= duration - window) return;
    for (size_t i = 0; i < chosen.size(); ++i) mean[i] += chosen[i]->value(y, d, nullptr);
    ++n;
  };
  const RunOutput out = run(m, *rail, s);
  ASSERT_EQ(out.status, RunStatus::completed) << out.reason;
  for (double& v : mean) v /= static_cast<double>(n);
  const CurvingPoint p = truck_on_curve(kpsi);
  const Closed c = closed_form(k, kpsi);
  const WheelsetCurving& lead = wheelset(p, "creep_lead");
  const WheelsetCurving& trail = wheelset(p, "creep_trail");
  // Against the quasi-static solver and the closed form, which agree to 1e-6 (Curving.*).
  EXPECT_NEAR(mean[0] / lead.lateral, 1.0, 1e-3) << mean[0] << " quasi-static " << lead.lateral;
  EXPECT_NEAR(mean[1] / trail.lateral, 1.0, 1e-3) << mean[1] << " quasi-static " << trail.lateral;
  EXPECT_NEAR(mean[2] / lead.yaw_from_radial, 1.0, 5e-2) << mean[2] << " quasi-static " << lead.yaw_from_radial;
  EXPECT_NEAR(mean[3] / trail.yaw_from_radial, 1.0, 5e-2) << mean[3] << " quasi-static " << trail.yaw_from_radial;
  EXPECT_NEAR(mean[4] / -c.psi1, 1.0, 5e-2) << mean[4];  // a left curve: outward is -y
  EXPECT_NEAR(mean[0] / c.y1, 1.0, 1e-3);
}

TEST(DynamicCurving, FreeWheelsetAtTheBalanceSpeedFeelsNoNetLateralForce) {
  // A free wheelset keeps the kinematic oscillation the spiral starts (Klingel's
  // wavelength 2 pi sqrt(b r0 / lambda) = 16.07 m, undamped), so its force is
  // taken as the mean over the run's last period of it; a spiral two
  // wavelengths long starts little of it. At 5 m/s the oscillation barely grows.
  const Model m = test::shipped("wheelset_free.toml");
  const double mass = 1427.0, W = 13994.1, V = 5.0, k = 1.0 / 500.0;
  const double klingel = 2.0 * 3.14159265358979323846 * std::sqrt(b * r0 / lambda), period = klingel / V;
  const double e = 1.5 * std::sin(std::atan(V * V * k / m.gravity));  // the balance cant of V
  const double duration = (10.0 + 2.0 * klingel + 40.0) / V;           // 40 m into the curve
  auto mean_force = [&](double cant) {
    Model c = m;
    set_running_speed(c, V);
    c = model_at_start(c, "rest");
    c.track_geometry = std::make_shared<const TrackGeometry>(entry(10.0, 2.0 * klingel, 100.0, k, cant));
    std::unique_ptr<RailInput> rail = on_track_geometry(std::make_unique<FlatRail>(c.rail_channels), c, V);
    const MetricSource law = metric_sources(c, MetricRole::axle_lateral).at(0);
    double sum = 0.0;
    long n = 0;
    RunSettings s;
    s.step = 1e-4, s.duration = duration, s.every = 1000000;
    s.on_step = [&](double t, const std::vector<double>&, const Data& d) {
      if (t > duration - period) sum += *law.force(d), ++n;
    };
    const RunOutput out = run(c, *rail, s);
    EXPECT_EQ(out.status, RunStatus::completed) << out.reason;
    return sum / static_cast<double>(n);
  };
  const double balanced = mean_force(e);
  EXPECT_LT(std::fabs(balanced), 1e-4 * W) << balanced;
  // Without the cant the rails hold the whole centripetal force m V^2 k (71 N).
  const double level = mean_force(0.0);
  EXPECT_NEAR(level / (mass * V * V * k), 1.0, 1e-2) << level;
}

TEST(DynamicCurving, TangentGeometryIsTheRunWithoutGeometryBitForBit) {
  TrackSegment t;
  t.length = 100.0;
  const GeometryRun with = run_on(truck(kpsi), 20.0, 0.2, TrackGeometry::from_segments({t}));
  const GeometryRun without = run_on(truck(kpsi), 20.0, 0.2, std::nullopt);
  ASSERT_EQ(with.y.size(), without.y.size());
  for (size_t i = 0; i < with.y.size(); ++i) EXPECT_EQ(with.y[i], without.y[i]) << i;
}

// 4: a block on a lateral spring and a friction slider to the ground.
Model block_with_friction(double breakaway) {
  char f[256];
  std::snprintf(f, sizeof f, "parameters.FC=%.17g", breakaway);
  LoadOptions o;
  o.sets = {f};
  return test::assembled(load_assembly_text(std::string(R"(
[car]
description = "a block held by a spring and friction on a curve"
[parameters]
FC = 1000.0
[solver]
gravity = 9.81
[[body]]
name = "block"
type = "bolster"
position = [0.0, 0.0, 0.5]
mass = 1000.0
roll_inertia = 400.0
[[connector]]
name = "spring"
type = "linear_spring"
a = "block"
b = "ground"
point = [0.0, 0.0, 0.5]
direction = "lateral"
stiffness = 2.0e5
[[connector]]
name = "wedge"
type = "slider_friction"
a = "block"
b = "ground"
point = [0.0, 0.0, 0.5]
direction = "lateral"
stiffness = 1.0e6
breakaway_force = "$FC"
[[repeat]]
for = { SIDE = ["right", "left"], Y = [-1.0, 1.0] }
[[repeat.connector]]
name = "support_{SIDE}"
type = "linear_spring"
a = "block"
b = "ground"
point = [0.0, "{Y}", 0.5]
direction = "vertical"
stiffness = 1.0e5
)"),
                                            "block_with_friction.toml", o));
}

TEST(Curving, FrictionHoldsBelowItsBreakawayAndSlidesAtItAbove) {
  const double m = 1000.0, V = 20.0, kc = 1.0 / 500.0, k = 2e5, KF = 1e6;
  const double P = m * V * V * kc;  // 800 N, outwards (-y on a left curve)
  const auto block_y = [](const CurvingPoint& p) {
    for (const ConnectorRest& c : p.equilibrium.connectors)
      if (c.name == "spring") return -c.deflection;  // d = y_ground - y_block
    ADD_FAILURE() << "no spring";
    return 0.0;
  };
  CurvingOptions holding;
  holding.friction_holds = true;
  const CurvingPoint holds = steady(block_with_friction(1000.0), V, kc, 0.0, holding);
  EXPECT_NEAR(block_y(holds), -P / (k + KF), 1e-12);
  ASSERT_EQ(holds.equilibrium.friction_sliding.size(), 1u);
  EXPECT_EQ(holds.equilibrium.friction_sliding[0], 0);
  const CurvingPoint slides = steady(block_with_friction(300.0), V, kc, 0.0, holding);
  EXPECT_NEAR(block_y(slides), -(P - 300.0) / k, 1e-12);
  ASSERT_EQ(slides.equilibrium.friction_sliding.size(), 1u);
  EXPECT_NE(slides.equilibrium.friction_sliding[0], 0);
  for (const ConnectorRest& c : slides.equilibrium.connectors) {
    if (c.name == "wedge") {
      EXPECT_NEAR(std::fabs(c.force), 300.0, 1e-9);
    }
  }
  EXPECT_NEAR(block_y(steady(block_with_friction(1000.0), V, kc, 0.0)), -P / k, 1e-12);  // the default: unloaded
}

TEST(Curving, TangentTrackIsTheRestWithFrictionHolding) {
  Model m = test::shipped("hopper_3d.toml");
  const double V = 20.0;
  CurvingOptions holding;
  holding.friction_holds = true;
  const CurvingPoint p = steady(m, V, 0.0, 0.0, holding);
  set_running_speed(m, V);
  const EquilibriumResult rest = static_equilibrium(m);
  ASSERT_TRUE(rest.found);
  EXPECT_EQ(p.equilibrium.q, rest.q);  // bit for bit
  ASSERT_EQ(p.equilibrium.friction_sliding.size(), static_cast<size_t>(m.slider_count));
  for (int s : p.equilibrium.friction_sliding) EXPECT_EQ(s, 0);
}

// Regression (docs/curving.md "Why friction holding did not converge"): on the
// loaded 3-D hopper in a 1746 m curve at 20 m/s, Newton with full steps cycled
// between two iterates across the contact table's rows (residual 1.8e4 N m),
// after the pseudo-transient restart at a continuation step had thrown the
// stiff car 17 mm out. From each step's state with a line search it converges,
// the centreplates and sidebearers slide (the trucks turn under the carbody)
// and the angles of attack stay within the kinematic bound of a truck on the
// chord (half the axle spacing over R: 0.51 mrad) plus its play.
TEST(Curving, HopperConvergesWithFrictionHolding) {
  const Model m = test::shipped("hopper_3d.toml");
  CurvingOptions holding;
  holding.friction_holds = true;
  const CurvingPoint p = steady(m, 20.0, 1.0 / 1746.0, 0.0, holding);
  ASSERT_TRUE(p.equilibrium.found) << p.equilibrium.status;
  int sliding = 0;
  for (int s : p.equilibrium.friction_sliding) sliding += s != 0;
  EXPECT_GT(sliding, 0);
  ASSERT_EQ(p.wheelsets.size(), 4u);
  for (const WheelsetCurving& w : p.wheelsets) EXPECT_LT(std::fabs(w.angle_of_attack), 2e-3) << w.law;
}

}  // namespace
}  // namespace railcar

namespace railcar {
namespace {

// Friction holding on a 6 degree curve (R = 5729.58 ft / 6 = 291.1 m, 50 mm
// cant; docs/curving.md "Friction holding on the 6 and 10 degree curves"). The
// active-set loop (a Newton solve per guess of which elements slide) found no
// downhill step there, or did not settle at 15 m/s; with each element's return
// mapping inside the residual, clamp(K_F (d + s), -F_b, F_b), it converges. The
// state is checked as an equilibrium independently of that clamp: every
// friction element held at the memory the result gives (its force K_F (d + s),
// no clamp), the generalised forces are within the solver's own convergence
// criterion (1e-11 of the weight; the memories are the result's bits, so the
// forces are the solve's last evaluation to round-off of K_F (F/K_F - d + d),
// ~1e-16 of F); each force is within its breakaway (to 1e-9 relative: the
// round-off of that same identity, far below), and each element the result
// says slides is at its breakaway in the sense it says. The leading wheelset
// flanges on the outer (right) rail with its front outwards: a positive angle
// of attack below the kinematic bound of a truck on the chord (a / R = 3.1
// mrad) plus its play across the flangeways (2 x 10.6 mm, the AAR-1B's flange
// contact on 136 RE, over the 1.78 m wheelbase: 11.9 mrad), i.e. 15 mrad.
void expect_true_equilibrium(const Model& m, const CurvingPoint& p, double V, double k, double theta,
                             bool lead_flanges_outward = true) {
  ASSERT_TRUE(p.equilibrium.found) << V << " m/s: " << p.equilibrium.status;
  Model at = m;
  set_running_speed(at, V);
  set_track_curve(at, k, theta, V);
  ForceEvaluation ev(at);
  for (const FrictionElement& f : ev.friction) {
    ev.hold(f);
    ev.slider_fixed[f.slot] = 1;
    ev.slider_memory[f.slot] = p.equilibrium.slip[static_cast<size_t>(f.slot)];
  }
  Eigen::VectorXd qi(at.ni);
  for (int j = 0; j < at.ni; ++j) qi[j] = p.equilibrium.q[static_cast<size_t>(at.indep_full[static_cast<size_t>(j)])];
  const Eigen::VectorXd Q = ev.forces(qi, Eigen::VectorXd::Zero(at.ni));
  EXPECT_LE(Q.cwiseAbs().maxCoeff(), 1e-11 * p.equilibrium.total_weight) << V << " m/s";
  const Eigen::VectorXd q = ev.full(qi);
  int sliding = 0;
  for (const FrictionElement& f : ev.friction) {
    const ConnectorTypeInfo& info = connector_info(f.type);
    const double* par = m.batch(f.type).p(f.index);
    const double d = ev.coordinate(f.coord, q);
    const double force = info.force_of_memory(par, d, p.equilibrium.slip[static_cast<size_t>(f.slot)]);
    const double limit = info.capacity(par, d);
    const int state = p.equilibrium.friction_sliding[static_cast<size_t>(f.slot)];
    EXPECT_LE(std::fabs(force), limit * (1.0 + 1e-9)) << m.batch(f.type).names[static_cast<size_t>(f.index)];
    if (state != 0) {
      ++sliding;
      EXPECT_NEAR(force, state * limit, 1e-9 * limit) << m.batch(f.type).names[static_cast<size_t>(f.index)];
    }
  }
  EXPECT_GT(sliding, 0);
  ASSERT_EQ(p.wheelsets.size(), 4u);
  const WheelsetCurving& lead = p.wheelsets.front();
  EXPECT_EQ(lead.law, "contact_front_lead");
  EXPECT_TRUE(lead.flange[1] && !lead.flange[0]) << V << " m/s";
  if (!lead_flanges_outward) return;
  EXPECT_GT(lead.angle_of_attack, 0.0) << V << " m/s";
  EXPECT_LT(lead.angle_of_attack, 15e-3) << V << " m/s";
}

TEST(Curving, HoppersConvergeWithFrictionHoldingOnASixDegreeCurve) {
  const double k = 1.0 / 291.1, theta = std::asin(0.05 / 1.5);
  CurvingOptions holding;
  holding.friction_holds = true;
  const Model loaded = test::shipped("hopper_3d.toml");
  // At 10 m/s the angle of attack is not checked: since the creep forces act in each contact's plane
  // (contact_plane.hpp, 2026-12-25) the friction-holding continuation ends there in another true
  // equilibrium, the lead truck lozenged by -157 mrad (the lead wheelset's angle of attack -156 mrad),
  // three wheels past their contact table as in the state before (-4.1 mrad warp, +4.4 mrad): both are
  // derailments in the model (docs/curving.md), and which one the continuation finds is not a property
  // of the contact law that this test can pin. The equilibrium's checks above still hold there.
  for (double V : {10.0, 15.0})
    expect_true_equilibrium(loaded, curving_at(loaded, V, k, theta, holding), V, k, theta, V == 15.0);
  const Model empty = test::shipped("hopper_3d_empty.toml");
  expect_true_equilibrium(empty, curving_at(empty, 15.0, k, theta, holding), 15.0, k, theta);
}

// The shipped elastic car (hopper_3d_elastic: wheel_rail_elastic, the
// listing's KRAIL and CRAIL in series with each wheel's contacts) on a 1000 m
// curve, 50 mm cant, 15 m/s, friction holding (docs/curving.md, "With the
// elastic wheel law"). With one rail per contact point the solve stalled at
// 0.235 of the curve (residual 49.8 N): the front lead wheelset's outer flange
// entered the table 6.9 mm deep against a rail its tread had pushed down, a
// jump of 1.39e5 N in the residual over a 1e-11 m step (docs/curving.md,
// bench/elastic_track_branch_probe.cpp). With one rail per wheel it converges;
// checked as an equilibrium independently of the friction clamp (as on six
// degrees above: the generalised forces with every friction element held at
// the result's memory within the solver's 1e-11 of the weight, every force
// within its breakaway, the sliding ones at it), and the balance: the rails'
// net lateral forces on the four wheelsets sum to the car's mass times the
// curve's lateral acceleration in the track plane, m (V^2 k cos(theta) - g
// sin(theta)) (every body's curve force; the sum over the 51 DOFs' residuals
// of 1e-11 of the weight each is below 1e-9 of it, as in
// HopperNetLateralForceAtTheBalanceSpeed). The lead axle flanges on the outer
// (right) rail, its front outwards, within the table (the table's +-20 mm).
TEST(Curving, ElasticCarWithTheTrackInSeriesConvergesWithFrictionHolding) {
  const Model m = test::shipped("hopper_3d_elastic.toml");
  const double V = 15.0, k = 1.0 / 1000.0, theta = std::asin(0.05 / 1.5);
  CurvingOptions holding;
  holding.friction_holds = true;
  const CurvingPoint p = curving_at(m, V, k, theta, holding);
  ASSERT_TRUE(p.equilibrium.found) << p.equilibrium.status;
  Model at = m;
  set_running_speed(at, V);
  set_track_curve(at, k, theta, V);
  ForceEvaluation ev(at);
  for (const FrictionElement& f : ev.friction) {
    ev.hold(f);
    ev.slider_fixed[f.slot] = 1;
    ev.slider_memory[f.slot] = p.equilibrium.slip[static_cast<size_t>(f.slot)];
  }
  Eigen::VectorXd qi(at.ni);
  for (int j = 0; j < at.ni; ++j) qi[j] = p.equilibrium.q[static_cast<size_t>(at.indep_full[static_cast<size_t>(j)])];
  const Eigen::VectorXd Q = ev.forces(qi, Eigen::VectorXd::Zero(at.ni));
  EXPECT_LE(Q.cwiseAbs().maxCoeff(), 1e-11 * p.equilibrium.total_weight);
  const Eigen::VectorXd q = ev.full(qi);
  for (const FrictionElement& f : ev.friction) {
    const ConnectorTypeInfo& info = connector_info(f.type);
    const double* par = m.batch(f.type).p(f.index);
    const double d = ev.coordinate(f.coord, q);
    const double force = info.force_of_memory(par, d, p.equilibrium.slip[static_cast<size_t>(f.slot)]);
    const double limit = info.capacity(par, d);
    const int state = p.equilibrium.friction_sliding[static_cast<size_t>(f.slot)];
    EXPECT_LE(std::fabs(force), limit * (1.0 + 1e-9)) << m.batch(f.type).names[static_cast<size_t>(f.index)];
    if (state != 0) {
      EXPECT_NEAR(force, state * limit, 1e-9 * limit) << m.batch(f.type).names[static_cast<size_t>(f.index)];
    }
  }
  Eigen::VectorXd uy = Eigen::VectorXd::Zero(m.nq);  // every body moved 1 m to the left
  for (int r = 0; r < m.nq; ++r)
    if (m.dof_kinds[static_cast<size_t>(r)] == DofKind::translation(Axis::y)) uy[r] = 1.0;
  const double mass = uy.dot(m.mass * uy);
  ASSERT_EQ(p.wheelsets.size(), 4u);
  double sum = 0.0;
  for (const WheelsetCurving& w : p.wheelsets) {
    sum += w.lateral_force;
    EXPECT_LT(std::fabs(w.lateral), 0.02) << w.body;  // within the table
  }
  EXPECT_NEAR(sum, mass * (V * V * k * std::cos(theta) - m.gravity * std::sin(theta)), 1e-9 * m.gravity * mass);
  const WheelsetCurving& lead = p.wheelsets.front();
  EXPECT_EQ(lead.body, "wheelset_front_lead");
  EXPECT_TRUE(lead.flange[1] && !lead.flange[0]);
  EXPECT_GT(lead.angle_of_attack, 0.0);
}

// The warp stop on a 10 degree curve (R = 174.6 m, 50 mm cant, 10 m/s;
// docs/curving.md "The warp stop on 6 and 10 degrees"). Without it the loaded
// hopper's trucks lozenge to -106 and -134 mrad once the wedges' warp breaks
// out; with the stops (hopper_3d_warp_stop.toml, psi_c = 2 deg) each truck's
// warp is held just past psi_c: beyond it by at most 0.5 mrad, because the
// largest warp moment the two wheelsets' creep can put on a bolster end is
// about mu x axle load x a / 2 = 0.3 x 249 kN x 0.89 m = 6.6e4 N m, which
// closes the 1.68e8 N m/rad stop by 0.4 mrad. Every axle's angle of attack is
// then within the warp plus the truck's chord a / R (5.1 mrad) plus its play
// across the flangeways (2 x 10.6 mm over 1.78 m, 11.9 mrad): 52 mrad.
TEST(Curving, WarpStopHoldsTheLoadedHoppersWarpOnATenDegreeCurve) {
  const double k = 1.0 / 174.6, theta = std::asin(0.05 / 1.5), psi_c = 2.0 * 3.14159265358979323846 / 180.0;
  CurvingOptions holding;
  holding.friction_holds = true;
  const Model m = test::shipped("hopper_3d_warp_stop.toml");
  const CurvingPoint p = curving_at(m, 10.0, k, theta, holding);
  ASSERT_TRUE(p.equilibrium.found) << p.equilibrium.status;
  ASSERT_EQ(p.trucks.size(), 2u);
  for (const TruckCurving& t : p.trucks) {
    EXPECT_GT(std::fabs(t.warp), psi_c) << t.bolster;  // the stop is closed: the wedges alone let it lozenge
    EXPECT_LT(std::fabs(t.warp), psi_c + 0.5e-3) << t.bolster;
  }
  ASSERT_EQ(p.wheelsets.size(), 4u);
  for (const WheelsetCurving& w : p.wheelsets) EXPECT_LT(std::fabs(w.angle_of_attack), 52e-3) << w.law;
  // Every axle flanges on the outer (right) rail 16 to 18.4 mm out, past the contact table's
  // 12 mm (docs/curving.md "The contact table past the flange"): the right wheel is said to be
  // past it (a wheel climb), the left is not.
  for (const WheelsetCurving& w : p.wheelsets) {
    ASSERT_LT(w.lateral, -0.012) << w.law;
    EXPECT_TRUE(w.beyond_table[1]) << w.law;
    EXPECT_FALSE(w.beyond_table[0]) << w.law;
  }
}

}  // namespace
}  // namespace railcar
