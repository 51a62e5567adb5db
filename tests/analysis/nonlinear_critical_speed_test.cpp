// The nonlinear critical speed (core/run/nonlinear_critical_speed.hpp) against
// the linear one on a smooth, nearly linear case: the sprung conical wheelset
// (assemblies/wheelset_sprung.toml, Kalker's linear creep, gravitational
// stiffness) with Shen-Hedrick-Elkins saturation, disturbed by 0.2 mm. Its
// only nonlinearity is the saturation, cubic in the creep force for small
// forces (|F| = mu N (beta - beta^2/3 + ...)), so at small amplitude the
// bisection on speed finds the linear critical speed; the issue asks for 3 %.
// (The case has weak flange contact too; this wheelset has no flange,
// which leaves the small-amplitude comparison as it is.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/analysis/rest_start.hpp"
#include "core/analysis/stability.hpp"
#include "core/run/nonlinear_critical_speed.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

Model saturated_sprung_wheelset() {
  LoadOptions o;
  o.sets = {"connector.creep.saturation=shen_hedrick_elkins"};
  return test::assembled(load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_sprung.toml", o));
}

/// The wheelsets' disturbance: 0.2 mm of lateral displacement, 8 s at 1 ms.
DisturbedRunOptions small_lateral_disturbance() {
  DisturbedRunOptions d;
  d.dof = "wheelset.lateral";
  d.disturbance = 2e-4;
  d.step = 1e-3;
  d.duration = 8.0;
  return d;
}

/// The linear critical speed of `m` and the bisection with the small
/// disturbance between 0.8 and 1.2 of it, checked to agree within 3 %.
struct LinearAndNonlinear {
  double vc = 0;
  NonlinearCriticalSpeed nl;
};
LinearAndNonlinear expect_bisection_at_the_linear_critical_speed(const Model& m) {
  LinearAndNonlinear r;
  const StabilityResult linear = stability_scan(m, {20.0, 40.0, 60.0, 80.0, 100.0});
  EXPECT_EQ(linear.critical.kind, CriticalSpeed::Kind::found);
  r.vc = linear.critical.speed;
  r.nl = nonlinear_critical_speed(m, 0.8 * r.vc, 1.2 * r.vc, small_lateral_disturbance(), 2e-3);
  EXPECT_EQ(r.nl.kind, NonlinearCriticalSpeed::Kind::found);
  EXPECT_NEAR(r.nl.speed / r.vc, 1.0, 0.03) << "nonlinear " << r.nl.speed << " m/s, linear " << r.vc << " m/s";
  ::testing::Test::RecordProperty("relative_error", std::to_string(r.nl.speed / r.vc - 1.0));
  return r;
}

TEST(NonlinearCriticalSpeed, SmallAmplitudeAgreesWithTheLinearCriticalSpeed) {
  const LinearAndNonlinear r = expect_bisection_at_the_linear_critical_speed(saturated_sprung_wheelset());
  ASSERT_GE(r.nl.runs.size(), 2u);
  EXPECT_FALSE(r.nl.runs.front().grows());
  EXPECT_TRUE(r.nl.runs[1].grows());
}

// The case: the same wheelset with a weak flange (assemblies/wheelset_flange.toml:
// a lateral clearance spring, 8 mm free, 2e6 N/m beyond). Open at rest, so the
// linear analysis leaves it out; a run disturbed by 0.2 mm decays without
// reaching it below the critical speed and grows onto a flange-bounded limit
// cycle above: the bisection agrees with the linear critical speed within 3 %.
TEST(NonlinearCriticalSpeed, WeakFlangeSmallAmplitudeAgreesWithTheLinearCriticalSpeed) {
  const Model m = test::shipped("wheelset_flange.toml");
  const LinearAndNonlinear r = expect_bisection_at_the_linear_critical_speed(m);
  // Above the critical speed the motion reaches the flange (8 mm) and stays bounded there.
  const DisturbedRun above = disturbed_run(m, 1.2 * r.vc, small_lateral_disturbance());
  EXPECT_FALSE(above.failed);
  EXPECT_GT(above.amplitude_end, 8e-3);
  EXPECT_LT(above.amplitude_end, 2e-2);
}

// The ramp-down method on the same wheelset: hunting on the flange at 1.1 V_c,
// the speed falling slowly (0.1 m/s per s), the limit cycle dies just below
// the linear critical speed (this loss of stability is supercritical: the
// bisection finds V_c at small and at large disturbances alike, and the cycle
// shrinks to nothing at V_c; the falling speed carries it a little below,
// since its decay near V_c is slow), within 5 % of it. A fast ramp (1 m/s per
// s) carries it further below: the method's answer depends on the rate.
TEST(NonlinearCriticalSpeed, RampDownLimitCycleDiesNearTheLinearCriticalSpeed) {
  const Model m = test::shipped("wheelset_flange.toml");
  const double vc = stability_scan(m, {20.0, 40.0, 60.0, 80.0, 100.0}).critical.speed;
  DisturbedRunOptions d;
  d.dof = "wheelset.lateral";
  d.disturbance = 2e-3;
  d.step = 1e-3;
  RampDownOptions r;
  r.v_start = 1.1 * vc;
  r.v_end = 0.8 * vc;
  r.decel = 0.1;
  r.settle = 8.0;
  const RampDown slow = ramp_down(m, d, r);
  ASSERT_EQ(slow.kind, RampDown::Kind::found) << slow.reason;
  EXPECT_GT(slow.hunting_amplitude, 8e-3);  // on the flange at the start
  EXPECT_LT(slow.speed, vc);
  EXPECT_GT(slow.speed, vc * 0.95) << "ramp-down " << slow.speed << " m/s, linear " << vc << " m/s";
  r.decel = 1.0;
  const RampDown fast = ramp_down(m, d, r);
  ASSERT_EQ(fast.kind, RampDown::Kind::found) << fast.reason;
  EXPECT_LT(fast.speed, slow.speed);
  // Started below the critical speed there is no hunting state to ramp from.
  r.v_start = 0.8 * vc;
  r.v_end = 0.5 * vc;
  EXPECT_EQ(ramp_down(m, d, r).kind, RampDown::Kind::no_hunting_at_start);
  RecordProperty("ramp_down_relative", std::to_string(slow.speed / vc - 1.0));
}

TEST(NonlinearCriticalSpeed, ABracketThatDoesNotStraddleIsSaid) {
  const Model m = saturated_sprung_wheelset();
  DisturbedRunOptions d;
  d.dof = "wheelset.lateral";
  d.disturbance = 2e-4;
  d.duration = 8.0;  // quarters of 2 s: several periods of the motion at these speeds (1 s and less)
  EXPECT_EQ(nonlinear_critical_speed(m, 20.0, 30.0, d).kind, NonlinearCriticalSpeed::Kind::stable_throughout);
  EXPECT_THROW(disturbed_run(m, 10.0, DisturbedRunOptions{"wheelset.nothing"}), std::invalid_argument);
}


// The verdict (judge_disturbance) on one-DOF oscillators whose answers are
// known, measured as disturbed_run measures a car: half the peak-to-peak over
// the second, third and last quarters of the run, sampled at every step of a
// classical RK4 (dt = 0.01 s, a hundredth of the unit frequency's period /
// 6.3: the peak sampling error is under (pi f dt)^2 / 2 = 5e-5, far inside
// every margin below).
struct Quarters {
  double a1 = 0, a2 = 0, a3 = 0;
};
Quarters quarters_of(const std::function<double(double, double)>& accel, double x0, double duration) {
  const double dt = 0.01;
  double x = x0, v = 0.0;
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int i = 1; i <= n; ++i) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = accel(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = accel(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = accel(x + dt * k3x, v + dt * k3v);
    x += dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const int w = static_cast<int>(4.0 * i / n) - 1;  // quarter index - 1: 0, 1, 2 for the 2nd, 3rd, 4th
    if (w >= 0 && w <= 2) {
      lo[w] = std::min(lo[w], x);
      hi[w] = std::max(hi[w], x);
    }
  }
  return {0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]), 0.5 * (hi[2] - lo[2])};
}

// Van der Pol, x'' - mu (1 - x^2) x' + x = 0 with mu = 0.02: its limit cycle's
// amplitude is 2 + O(mu^2) (averaging: a' = (mu/2) a (1 - a^2/4), so
// a(t) = 2 / sqrt(1 + (4/a0^2 - 1) e^{-mu t}); Strogatz, Nonlinear Dynamics
// and Chaos, section 7.6). Disturbed by 4 (outside the cycle) the envelope
// falls onto the cycle within the run: its growth is under 1 (the old
// growth test said "decays"), and the verdict is a sustained oscillation whose
// asymptote is the cycle's 2, within 1 % (the extrapolation from three windows
// of 50 s, a quarter of the 200 s run, against the closed form; its residual
// here is about 0.3 %). Disturbed by 0.5 (inside) it grows towards the same
// cycle, along the averaged envelope.
TEST(DisturbanceVerdict, VanDerPolSettlesOntoItsLimitCycle) {
  const double mu = 0.02;
  const auto vdp = [mu](double x, double v) { return mu * (1.0 - x * x) * v - x; };
  const Quarters outside = quarters_of(vdp, 4.0, 200.0);
  EXPECT_LT(outside.a3 / outside.a1, 1.0);                      // falling: the old test's "decays"
  EXPECT_GT(outside.a3 / outside.a1, 0.8);                      // but not by much: still settling
  const DisturbanceJudgement j = judge_disturbance(outside.a1, outside.a2, outside.a3, 4.0);
  EXPECT_EQ(j.verdict, DisturbanceVerdict::sustained);
  EXPECT_NEAR(j.asymptote, 2.0, 0.02) << outside.a1 << " " << outside.a2 << " " << outside.a3;
  const Quarters inside = quarters_of(vdp, 0.5, 200.0);
  const DisturbanceJudgement g = judge_disturbance(inside.a1, inside.a2, inside.a3, 0.5);
  EXPECT_EQ(g.verdict, DisturbanceVerdict::grows);
  // still growing at the end: the averaged envelope there, 2 / sqrt(1 + 15 e^{-4}) = 1.771, within 2 %
  // (the window's largest peak is within a period of the end; averaging is first order in mu)
  EXPECT_NEAR(inside.a3 / (2.0 / std::sqrt(1.0 + 15.0 * std::exp(-mu * 200.0))), 1.0, 0.02);
}

// A linear oscillator, x'' + 2 zeta x' + x = 0 with zeta = 0.002: its envelope
// e^{-zeta t} is still 0.74 of the disturbance in the last quarter (above the
// tenth that counts as died out), but it is geometric, so its asymptote is 0
// (to the sampling: under 1 % of the disturbance) and the verdict is decays.
// With Coulomb damping (x'' + x + F sign(x') = 0, F = 0.002: the amplitude
// falls by 4F per cycle, linearly, and the motion stops in finite time;
// den Hartog, Mechanical Vibrations) the fall does not slow, and it decays too.
TEST(DisturbanceVerdict, DecayingOscillatorsDieOut) {
  const double zeta = 0.002;
  const Quarters lin = quarters_of([zeta](double x, double v) { return -2.0 * zeta * v - x; }, 1.0, 200.0);
  EXPECT_GT(lin.a3, 0.7);
  const DisturbanceJudgement j = judge_disturbance(lin.a1, lin.a2, lin.a3, 1.0);
  EXPECT_EQ(j.verdict, DisturbanceVerdict::decays);
  EXPECT_LT(j.asymptote, 0.01);
  const double f = 0.002;
  const Quarters coulomb =
      quarters_of([f](double x, double v) { return -x - f * std::tanh(v / 1e-4); }, 1.0, 200.0);
  EXPECT_GT(coulomb.a3, 0.5);
  EXPECT_EQ(judge_disturbance(coulomb.a1, coulomb.a2, coulomb.a3, 1.0).verdict, DisturbanceVerdict::decays);
}

// The law on exact envelopes: a_i = A + c r^i gives A to round-off, a_i = c r^i
// gives 0; a flat envelope is sustained; a run under a tenth of the
// disturbance has died out, even if its last window rose.
TEST(DisturbanceVerdict, TheLawOnExactEnvelopes) {
  const double A = 3e-3, c = 4e-3, r = 0.6;
  const DisturbanceJudgement s = judge_disturbance(A + c * r, A + c * r * r, A + c * r * r * r, 6e-3);
  EXPECT_EQ(s.verdict, DisturbanceVerdict::sustained);
  EXPECT_NEAR(s.asymptote, A, 1e-15);
  const DisturbanceJudgement d = judge_disturbance(c * r, c * r * r, c * r * r * r, 6e-3);
  EXPECT_EQ(d.verdict, DisturbanceVerdict::decays);
  EXPECT_NEAR(d.asymptote, 0.0, 1e-15);
  EXPECT_EQ(judge_disturbance(5e-3, 5.001e-3, 4.9999e-3, 6e-3).verdict, DisturbanceVerdict::sustained);
  EXPECT_EQ(judge_disturbance(5e-3, 5e-3, 5.1e-3, 6e-3).verdict, DisturbanceVerdict::grows);
  EXPECT_EQ(judge_disturbance(1e-4, 2e-4, 5e-4, 6e-3).verdict, DisturbanceVerdict::decays);
  EXPECT_EQ(judge_disturbance(5e-3, 4e-3, 3e-3, 6e-3).verdict, DisturbanceVerdict::decays);  // a linear fall
  // a rise, then a fall (the loaded control-wedge hopper at 45 m/s, 6 mm: a settled 7.2 mm cycle): no decay shown
  EXPECT_EQ(judge_disturbance(7.349e-3, 7.418e-3, 7.248e-3, 6e-3).verdict, DisturbanceVerdict::sustained);
}

// The car case that the growth test got wrong (docs/lateral.md, "The
// variable-damping wedge"): the loaded control-wedge hopper with worn wheels,
// its lead wheelset disturbed by 6 mm from the centred run (as `stability
// --nonlinear` starts it), 8 s at the assembly's step. At 46 m/s it settles on
// a limit cycle of about 5.2 mm on the flanges whose growth is under 1
// (0.908: the old test's "decays"); the verdict is sustained, its asymptote
// the cycle (over 5 mm, well above a tenth of the disturbance). At 35 m/s the
// disturbance dies out (its last quarter under a tenth of it). About 1.5 s.
// (Until 2026-12-25 this was at 40 m/s, a 5.9 mm cycle of growth 0.9986; with
// the creep forces in each contact's plane the car's nonlinear critical speed
// for this disturbance rose from 39.65 to 41.09 m/s and at 40 m/s the
// disturbance decays: `railcar stability assemblies/hopper_3d_worn_control_wedge.toml
// --speeds 40:50:2 --nonlinear 6e-3 --dof wheelset_front_lead.lateral`.)
TEST(DisturbanceVerdict, LoadedControlWedgeHopperSettlesOnALimitCycleAt46) {
  LoadResult car = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "hopper_3d_worn_control_wedge.toml");
  DisturbedRunOptions d;
  d.step = car.spec.solver.step;  // the assembly's step, as the command takes it
  const Model m = model_at_start(test::assembled(std::move(car)), "rest");
  d.dof = "wheelset_front_lead.lateral";
  d.disturbance = 6e-3;
  d.duration = 8.0;
  const DisturbedRun at40 = disturbed_run(m, 46.0, d);  // (named at40 for the 40 m/s case it was before)
  ASSERT_FALSE(at40.failed) << at40.reason;
  EXPECT_LT(at40.growth, 1.0);
  EXPECT_EQ(at40.verdict, DisturbanceVerdict::sustained);
  EXPECT_GT(at40.asymptote, 5e-3);
  EXPECT_TRUE(at40.grows());
  const DisturbedRun at35 = disturbed_run(m, 35.0, d);
  EXPECT_EQ(at35.verdict, DisturbanceVerdict::decays);
  EXPECT_LT(at35.amplitude_end, kDiedOutFraction * d.disturbance);
}

}  // namespace
}  // namespace railcar
