// The shooting method, Floquet multipliers and pseudo-arclength continuation
// (core/studies/periodic/) on oscillators whose steady states are known:
// a linear oscillator (exact), a hardening Duffing oscillator (harmonic
// balance, and time-domain sweeps up and down in frequency), and a one-DOF
// oscillator with Coulomb friction (Den Hartog's exact solution, the
// describing function). Unit mass and stiffness throughout, so omega is the
// frequency ratio beta = omega / omega_n and x_st = F / k = F.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/studies/periodic/continuation.hpp"
#include "core/studies/periodic/floquet.hpp"
#include "core/studies/periodic/shooting.hpp"
#include "tests/periodic/forced_oscillator.hpp"
#include "tests/periodic/slider_oscillator.hpp"

namespace railcar::periodic {
namespace {

using testing::ForcedOscillator;
constexpr double pi = std::numbers::pi;

// x'' + 2 zeta x' + x = F cos(w t). Its steady state is x = X cos(w t - theta),
// X = F / sqrt((1 - w^2)^2 + (2 zeta w)^2), tan(theta) = 2 zeta w / (1 - w^2),
// so at t = 0: x = X cos(theta), x' = X w sin(theta). The monodromy is
// exp(A T), A = [[0, 1], [-1, -2 zeta]], whose eigenvalues are
// exp((-zeta +- i sqrt(1 - zeta^2)) T): |mu| = exp(-zeta T).
// Tolerance 1e-7: RK4 with 400 steps per period has a relative global error of
// about (w h)^4 / 120 per unit time, w h = 2 pi / 400, i.e. ~5e-10 per period
// (the map is linear, so the finite differences are exact up to rounding).
TEST(Shooting, LinearOscillatorHasTheExactSteadyStateAndMultipliers) {
  const double zeta = 0.05, F = 1.0;
  ForcedOscillator osc([&](double x, double v) { return -x - 2 * zeta * v; }, F, 400);
  for (const double w : {0.5, 0.97, 1.6}) {
    const Orbit o = shoot(osc, w, {0.0, 0.0});
    ASSERT_TRUE(o.converged) << o.reason;
    EXPECT_LE(o.iterations, 2);  // linear: one Newton step (and one more only if rounding asks)
    const double X = F / std::hypot(1 - w * w, 2 * zeta * w), theta = std::atan2(2 * zeta * w, 1 - w * w);
    EXPECT_NEAR(o.x[0], X * std::cos(theta), 1e-7 * X) << "w = " << w;
    EXPECT_NEAR(o.x[1], X * w * std::sin(theta), 1e-7 * X * w) << "w = " << w;
    const Floquet f = floquet(o.monodromy);
    EXPECT_TRUE(f.stable);
    EXPECT_NEAR(f.max_modulus, std::exp(-zeta * 2 * pi / w), 1e-6);
  }
}

// Harmonic balance of x'' + 2 zeta x' + x + g x^3 = F cos(w t) with
// x = a cos(w t - theta) (cos^3 = (3 cos + cos 3)/4, the third harmonic
// dropped): a^2 [(1 - w^2 + 3 g a^2 / 4)^2 + (2 zeta w)^2] = F^2. For a given a
// this is a quadratic in w^2,
//   w2^2 - 2 w2 (1 + c - 2 zeta^2) + (1 + c)^2 - F^2 / a^2 = 0,  c = 3 g a^2 / 4,
// so the curve a(w) is drawn exactly by sweeping a. Its two roots meet at the
// largest amplitude. The larger root w_hi(a), from small a (the tail right of
// resonance) upwards, falls to a minimum (the lower fold: the small response
// ends there and a sweep run down jumps up), rises to a maximum (the upper
// fold: the large response ends and a sweep run up jumps down) and falls
// again to the peak: the folds are where w_hi turns (dw/da = 0).
struct HarmonicBalanceFolds {
  double jump_down_w = NAN, jump_up_w = NAN;
};
HarmonicBalanceFolds duffing_folds(double zeta, double g, double F) {
  HarmonicBalanceFolds f;
  double prev = NAN, prev2 = NAN;
  for (double a = 0.01; a < 10; a += 1e-5) {
    const double c = 0.75 * g * a * a, b = 1 + c - 2 * zeta * zeta;
    const double disc = b * b - ((1 + c) * (1 + c) - F * F / (a * a));
    if (disc < 0) break;  // past the peak amplitude
    const double w = std::sqrt(b + std::sqrt(disc));
    if (!std::isnan(prev2)) {
      if (std::isnan(f.jump_up_w) && prev < prev2 && prev <= w) f.jump_up_w = prev;  // a minimum
      else if (!std::isnan(f.jump_up_w) && std::isnan(f.jump_down_w) && prev > prev2 && prev >= w)
        f.jump_down_w = prev;  // the maximum after it
    }
    prev2 = prev, prev = w;
  }
  return f;
}

// A sweep in time: at each w, settle with the state carried from the previous w.
std::vector<double> stepped_sweep(ForcedOscillator& osc, const std::vector<double>& ws, int settle) {
  std::vector<double> x = {0.0, 0.0}, a;
  for (double w : ws) {
    osc.advance(w, settle, x);
    a.push_back(osc.amplitude(w, x));
  }
  return a;
}

// The largest drop (up) or rise (down) between neighbouring w: where the sweep jumps.
double jump_at(const std::vector<double>& ws, const std::vector<double>& a) {
  size_t k = 1;
  for (size_t i = 1; i < a.size(); ++i)
    if (std::abs(a[i] - a[i - 1]) > std::abs(a[k] - a[k - 1])) k = i;
  return 0.5 * (ws[k] + ws[k - 1]);
}

TEST(Continuation, DuffingFoldsAreWhereHarmonicBalanceSaysAndMatchTheSweepsUpAndDown) {
  const double zeta = 0.05, g = 0.5, F = 0.1;
  ForcedOscillator osc([&](double x, double v) { return -x - 2 * zeta * v - g * x * x * x; }, F, 200);
  const double w0 = 0.8, w1 = 1.5;
  const Orbit start = shoot(osc, w0, {0.0, 0.0});
  ASSERT_TRUE(start.converged) << start.reason;
  ContinuationOptions o;
  o.p_first = w0, o.p_last = w1, o.max_parameter_step = 0.01, o.step = 0.02, o.max_step = 0.05;
  o.shooting.tolerance = 1e-10;
  const ContinuationResult c = continue_branch(osc, start, o);
  ASSERT_FALSE(c.points.empty());
  // The last predictor lands on w1; the corrector moves it by its Newton steps only.
  EXPECT_NEAR(c.points.back().p, w1, 1e-4) << c.stop;
  std::vector<double> folds;
  for (const BranchPoint& b : c.points)
    if (b.event == Event::fold) folds.push_back(b.event_p);
  ASSERT_EQ(folds.size(), 2u);
  // Stable - unstable - stable: the middle branch between the folds is a saddle (one multiplier > 1).
  for (const BranchPoint& b : c.points) {
    const bool between = b.dp_ds < 0;
    EXPECT_EQ(b.floquet.stable, !between) << "w = " << b.p << " growth " << b.floquet.growth << " mu " << b.floquet.max_modulus;
  }
  const HarmonicBalanceFolds hb = duffing_folds(zeta, g, F);
  // 0.2 %: the third harmonic that harmonic balance drops is about
  // g a^2 / (32 (9 w^2 - 1)) of the response (a ~ 0.8 at the upper fold: 1e-3),
  // and it moves the fold's w by the same order (found: 0.07 % and 0.02 %); the
  // parabola through the neighbouring branch points locates a fold far better.
  EXPECT_NEAR(folds[0], hb.jump_down_w, 2e-3 * hb.jump_down_w);
  EXPECT_NEAR(folds[1], hb.jump_up_w, 2e-3 * hb.jump_up_w);
  // The sweeps in time over 1.0-1.25 (one stable response at either end:
  // the folds are at 1.12-1.14), 0.005 steps in w, 200 periods of settle each
  // (the slowest multiplier near a fold is ~0.9 per period: 200 periods are ~1e-9).
  std::vector<double> up, down;
  for (int k = 0; k <= 50; ++k) up.push_back(1.0 + 0.005 * k);
  down.assign(up.rbegin(), up.rend());
  const double jump_up_sweep = jump_at(up, stepped_sweep(osc, up, 200));
  const double jump_down_sweep = jump_at(down, stepped_sweep(osc, down, 200));
  // The jump is between two neighbouring w (their midpoint here), the fold
  // between them: within half a step, plus half a step for a sweep that settles
  // a step late beside the fold (where the slowest multiplier nears 1).
  EXPECT_NEAR(jump_up_sweep, folds[0], 0.005);    // sweeping up: falls off the upper branch at its fold
  EXPECT_NEAR(jump_down_sweep, folds[1], 0.005);  // sweeping down: leaves the lower branch at its fold
}

// Coulomb friction: x'' + 2 zeta x' + x + f sgn(x') = F cos(w t).
//
// Den Hartog (1931), zeta = 0, motion without stops: over the half period
// 0 < t < pi/w the mass moves from -X to +X (x' > 0), so x'' + x = F cos(w t +
// phi) - f. With G = F / (1 - w^2), tau = t, theta = pi / w:
//   x = A cos tau + B sin tau + G cos(w tau + phi) - f,
// and x(0) = -X, x'(0) = 0, x(theta) = X, x'(theta) = 0. From x'(0): B = G w
// sin(phi); from x'(theta): A sin(theta) = B (1 + cos(theta)); the sum of the
// two position conditions gives B = f sin(theta) / (1 + cos(theta)), so A = f;
// their difference, X = -G cos(phi). Hence G sin(phi) = f U with
// U = sin(theta) / (w (1 + cos(theta))), and X^2 = G^2 - f^2 U^2:
//   X / x_st = sqrt(1 / (1 - w^2)^2 - (f / F)^2 U^2).
//
// The describing function: the friction's fundamental is (4 f / pi) in phase
// with the velocity, an equivalent viscous damping c_eq = 4 f / (pi w X), so
// ((1 - w^2) X)^2 + (2 zeta w X + 4 f / pi)^2 = F^2: a quadratic in X.
double den_hartog_amplitude(double w, double f, double F) {
  const double theta = pi / w, U = std::sin(theta) / (w * (1 + std::cos(theta))), G = F / (1 - w * w);
  return std::sqrt(G * G - f * f * U * U);
}
double describing_function_amplitude(double w, double zeta, double f, double F) {
  const double k = 1 - w * w, c = 2 * zeta * w, q = 4 * f / pi;
  // (k^2 + c^2) X^2 + 2 c q X + q^2 - F^2 = 0, the positive root.
  const double a = k * k + c * c, b = 2 * c * q, cc = q * q - F * F;
  return (-b + std::sqrt(b * b - 4 * a * cc)) / (2 * a);
}

double sgn(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }

TEST(Shooting, CoulombOscillatorHasDenHartogsExactAmplitude) {
  const double F = 1.0, f = 0.3;
  ForcedOscillator osc([&](double x, double v) { return -x - f * sgn(v); }, F, 4000);
  for (const double w : {0.7, 1.5}) {
    const Orbit o = shoot(osc, w, {0.0, 0.0}, {.settle_periods = 20});
    ASSERT_TRUE(o.converged) << o.reason;
    int reversals = 0;
    const double X = osc.amplitude(w, o.x, &reversals);
    EXPECT_EQ(reversals, 2) << "w = " << w << ": motion without stops, as the closed form assumes";
    // 1e-3: the sign switch falls inside an RK4 step (the force jumps by 2 f
    // within one step of T / 4000): an O(h^2) error per switch, ~1e-5 of X here;
    // max |x| sampled at the steps misses the peak by O((w h)^2) ~ 3e-6.
    EXPECT_NEAR(X, den_hartog_amplitude(w, f, F), 1e-3 * X) << "w = " << w;
    // The describing function neglects the friction's higher harmonics: from the
    // closed forms it is 3.9 % below Den Hartog at w = 0.7 and 2.5 % above at w =
    // 1.5 (f / F = 0.3); the shooting must show that same gap.
    const double df = describing_function_amplitude(w, 0.0, f, F);
    EXPECT_NEAR(X / df, den_hartog_amplitude(w, f, F) / df, 1e-3) << "w = " << w;
    EXPECT_TRUE(floquet(o.monodromy).stable);
    // Newton-Picard (newton_picard.hpp) from the same start: the same orbit
    // within the shooting tolerance (1e-8 of the scales, each converged to it)
    // and the same amplitude, stable on its dominant multipliers.
    const Orbit np = shoot(osc, w, {0.0, 0.0}, {.settle_periods = 20, .method = ShootingMethod::newton_picard});
    ASSERT_TRUE(np.converged) << np.reason;
    EXPECT_NEAR(np.x[0], o.x[0], 2e-8) << "w = " << w;
    EXPECT_NEAR(np.x[1], o.x[1], 2e-8) << "w = " << w;
    EXPECT_NEAR(osc.amplitude(w, np.x), den_hartog_amplitude(w, f, F), 1e-3 * X) << "w = " << w;
    EXPECT_TRUE(floquet_dominant(ritz_values(np.subspace), 0).stable);
  }
}

TEST(Shooting, CoulombAndViscousOscillatorIsNearTheDescribingFunctionAndTheSettledRun) {
  const double F = 1.0, f = 0.2, zeta = 0.1;
  ForcedOscillator osc([&](double x, double v) { return -x - 2 * zeta * v - f * sgn(v); }, F, 4000);
  for (const double w : {0.8, 1.0, 1.3}) {
    const Orbit o = shoot(osc, w, {0.0, 0.0}, {.settle_periods = 10});
    ASSERT_TRUE(o.converged) << o.reason;
    const double X = osc.amplitude(w, o.x);
    // The settled time-domain run (100 periods: the decay is at least exp(-zeta w T) = 0.53 per period).
    std::vector<double> x = {0.0, 0.0};
    osc.advance(w, 100, x);
    EXPECT_NEAR(osc.amplitude(w, x), X, 1e-6 * X) << "w = " << w;
    // 2 %: the describing function's error is that of the c = 0 case scaled by
    // the friction's share of the damping force (at most 4 % there, and here the
    // viscous force 2 zeta w X is comparable to 4 f / pi).
    EXPECT_NEAR(X, describing_function_amplitude(w, zeta, f, F), 0.02 * X) << "w = " << w;
  }
}

// A stuck friction memory (the cars' wedges, docs/periodic.md "Held
// memories"): x'' + 2 zeta x' + x + f_w = F cos(w t), f_w = k_f (x + s) the
// Heller slider's spring in series with a slip s (a state, integrated as the
// cars' memory = integrated: ds/dt = -x' while it slides, 0 while it sticks),
// its breakaway so high that it sticks all period. Then every s is a periodic
// response (x offset by -k_f s / (1 + k_f)), the monodromy has the row e_s^T
// and a multiplier exactly 1, and M - I is singular. Shooting must hold s
// where the start put it, and judge stability on the other two multipliers,
// those of x'' + 2 zeta x' + (1 + k_f) x: |mu| = exp(-zeta T).
// (tests/periodic/slider_oscillator.hpp, with k_f = 1 and a breakaway of 1e3.)
TEST(Shooting, AStuckMemoryIsHeldAndItsNeutralMultiplierExcluded) {
  constexpr double k_f = 1.0;
  testing::SliderOscillator osc(k_f, 1e3);
  const double w = 1.2, s0 = 0.3;
  const Orbit o = shoot(osc, w, {0.0, 0.0, s0});
  ASSERT_TRUE(o.converged) << o.reason;
  ASSERT_EQ(o.held, std::vector<int>{2});
  EXPECT_EQ(o.x[2], s0);  // the memory keeps the value the start gave it, bit for bit
  // The response about the stuck force's offset: x(0) = X cos(theta) - k_f s / (1 + k_f).
  const double k = 1 + k_f, zeta = testing::SliderOscillator::zeta;
  const double X = testing::SliderOscillator::force / std::hypot(k - w * w, 2 * zeta * w), theta = std::atan2(2 * zeta * w, k - w * w);
  EXPECT_NEAR(o.x[0], X * std::cos(theta) - k_f * s0 / k, 1e-6);
  // The full monodromy has the neutral multiplier 1; the judged ones are the oscillator's.
  EXPECT_NEAR(floquet(o.monodromy).max_modulus, 1.0, 1e-9);
  const Floquet f = floquet(o.monodromy, o.held);
  EXPECT_EQ(f.excluded, 1);
  ASSERT_EQ(f.multipliers.size(), 2u);
  EXPECT_TRUE(f.stable);
  EXPECT_NEAR(f.max_modulus, std::exp(-zeta * 2 * pi / w), 1e-6);
  // Continued in w, the memory stays held: every point keeps s0 and the same two multipliers' law.
  ContinuationOptions co;
  co.p_first = w, co.p_last = 1.3, co.parameter_scale = 0.05, co.max_parameter_step = 0.05, co.step = 1.0;
  co.shooting.tolerance = 1e-8;
  const ContinuationResult c = continue_branch(osc, o, co);
  ASSERT_NEAR(c.points.back().p, 1.3, 1e-3) << c.stop;  // the corrector lands on p_last within its tolerance
  for (const BranchPoint& b : c.points) {
    EXPECT_EQ(b.x[2], s0) << "w = " << b.p;
    EXPECT_EQ(b.floquet.excluded, 1) << "w = " << b.p;
    EXPECT_NEAR(b.floquet.max_modulus, std::exp(-zeta * 2 * pi / b.p), 1e-6) << "w = " << b.p;
  }
}

// Broyden's update along a branch (ShootingOptions::broyden, what
// speed_response's sequential shooting uses): the Duffing response at w = 1.2
// (the upper, resonant branch, a strongly nonlinear orbit) from its neighbour
// at w = 1.18, with that neighbour's monodromy as the first chord, converges
// to the orbit a fresh Newton finds, within the tolerance, without a fresh
// finite-difference monodromy, in fewer steps than the same chord without the
// update; without monodromy_at_solution it hands back the updated chord, not
// one made at the orbit.
TEST(Shooting, BroydenFromANeighboursMonodromyFindsTheSameOrbitWithoutAFreshOne) {
  const double zeta = 0.05, g = 0.5, F = 0.1;
  ForcedOscillator osc([&](double x, double v) { return -x - 2 * zeta * v - g * x * x * x; }, F, 200);
  ShootingOptions o;
  o.tolerance = 1e-10;
  o.settle_periods = 400;  // onto the large (resonant) response from rest, below its fold
  const Orbit near = shoot(osc, 1.18, {0.0, 0.0}, o);
  ASSERT_TRUE(near.converged) << near.reason;
  o.settle_periods = 0;
  const Orbit fresh = shoot(osc, 1.2, near.x, o);
  ASSERT_TRUE(fresh.converged) << fresh.reason;
  ASSERT_GT(std::abs(fresh.x[0] - near.x[0]), 1e-3);  // a real step along the branch
  ShootingOptions b = o;
  b.broyden = true;
  b.monodromy_at_solution = false;
  b.initial_monodromy = &near.monodromy;
  const Orbit updated = shoot(osc, 1.2, near.x, b);
  ASSERT_TRUE(updated.converged) << updated.reason;
  EXPECT_EQ(updated.jacobians, 0);
  EXPECT_FALSE(updated.monodromy_at_x);
  ASSERT_EQ(updated.monodromy.rows(), 2);
  EXPECT_NEAR(updated.x[0], fresh.x[0], 1e-8);
  EXPECT_NEAR(updated.x[1], fresh.x[1], 1e-8);
  // The update is what converges it: the same chord without it (found: 10 steps, Broyden 6) takes more.
  ShootingOptions c = o;
  c.initial_monodromy = &near.monodromy;
  c.monodromy_at_solution = false;
  const Orbit chord = shoot(osc, 1.2, near.x, c);
  ASSERT_TRUE(chord.converged) << chord.reason;
  EXPECT_EQ(chord.jacobians, 0);
  EXPECT_LT(updated.iterations, chord.iterations);
}

// Block shooting (shoot_block, docs/periodic.md "Block shooting"): the next
// four frequencies of a grid on the Duffing oscillator's resonant branch,
// each predicted on the secant through the last two orbits, shot together.
// (1) Each point is shoot()'s from the same guess, bit for bit: the block only
// batches the integrations. (2) Each is the orbit the sequential path (one
// frequency after the other, each from the secant through its two
// predecessors, the Broyden chord carried) finds at that frequency, within
// what the tolerance allows: both satisfy |phi(x) - x| < tol in every
// component, and phi(x) - x = (M - I)(x - x*) to first order about the orbit
// x*, so two such points are at most 2 tol ||(M - I)^-1||_inf apart; the
// bound is that with M the difference monodromy at the orbit (relative error
// about fd_step = 1e-6), widened by 10 % for it and for the second-order
// term (of order |x - x*|^2 = 1e-18 here). (3) A lane given its neighbour's
// frequency (one grid step off) would be 1e4 times further off than that.
TEST(Shooting, ABlockOfFrequenciesFindsTheSequentialOrbitsEachItsOwnShootBitForBit) {
  const double zeta = 0.05, g = 0.5, F = 0.1, dw = 0.01;
  ForcedOscillator osc([&](double x, double v) { return -x - 2 * zeta * v - g * x * x * x; }, F, 200);
  ShootingOptions o;
  o.tolerance = 1e-10;
  o.settle_periods = 400;  // onto the large (resonant) response from rest, below its fold
  const Orbit a = shoot(osc, 1.10, {0.0, 0.0}, o);
  ASSERT_TRUE(a.converged) << a.reason;
  o.settle_periods = 0;
  o.broyden = true;
  o.initial_monodromy = &a.monodromy;
  const Orbit b = shoot(osc, 1.10 + dw, a.x, o);
  ASSERT_TRUE(b.converged) << b.reason;
  o.initial_monodromy = &b.monodromy;
  // The sequential path over the next five frequencies.
  std::vector<Orbit> seq = {a, b};
  for (int k = 2; k < 7; ++k) {
    const Orbit& last = seq[k - 1];
    const Orbit& before = seq[k - 2];
    ShootingOptions sk = o;
    sk.initial_monodromy = &last.monodromy;
    seq.push_back(shoot(osc, 1.10 + k * dw, secant_guess(last.x, last.p, before.x, before.p, 1.10 + k * dw, last.held), sk));
    ASSERT_TRUE(seq.back().converged) << seq.back().reason;
  }
  // The block: the next four from a and b.
  std::vector<double> ps;
  std::vector<std::vector<double>> guesses;
  for (int j = 0; j < 4; ++j) {
    ps.push_back(1.10 + (2 + j) * dw);
    guesses.push_back(secant_guess(b.x, b.p, a.x, a.p, ps.back(), b.held));
  }
  const std::vector<Orbit> block = shoot_block(osc, ps, guesses, o, std::vector<char>(4, 1));
  ASSERT_EQ(block.size(), 4u);
  for (int j = 0; j < 4; ++j) {
    const Orbit& q = block[j];
    ASSERT_TRUE(q.converged) << "w = " << ps[j] << ": " << q.reason;
    EXPECT_EQ(q.p, ps[j]);
    const Orbit alone = shoot(osc, ps[j], guesses[j], o);
    ASSERT_TRUE(alone.converged) << alone.reason;
    EXPECT_EQ(q.x, alone.x) << "w = " << ps[j];  // bit for bit (operator== on doubles)
    EXPECT_EQ(q.iterations, alone.iterations);
    EXPECT_EQ(q.jacobians, alone.jacobians);
    EXPECT_TRUE(q.monodromy_at_x);
    EXPECT_EQ(q.monodromy, alone.monodromy);
    const Orbit& s = seq[2 + j];
    ASSERT_EQ(s.p, ps[j]);
    const Eigen::MatrixXd inv = (s.monodromy - Eigen::MatrixXd::Identity(2, 2)).inverse();
    const double bound = 1.1 * 2 * o.tolerance * inv.cwiseAbs().rowwise().sum().maxCoeff();
    EXPECT_LE(scaled_distance(q.x, s.x, {1.0, 1.0}), bound) << "w = " << ps[j];
    // Sensitivity: the orbit one grid step further is far outside the bound.
    EXPECT_GT(scaled_distance(q.x, seq[3 + j].x, {1.0, 1.0}), 1e4 * bound) << "w = " << ps[j];
  }
  // Further than the sequential path's one step: the block's guesses are farther off, and still converge.
  EXPECT_GT(scaled_distance(guesses[3], seq[5].x, {1.0, 1.0}), scaled_distance(
      secant_guess(seq[4].x, seq[4].p, seq[3].x, seq[3].p, ps[3], {}), seq[5].x, {1.0, 1.0}));
}

// The describing function of x'' + 2 zeta x' + x + g x^3 + f sgn(x') = F cos(w t)
// (the friction's fundamental, an equivalent viscous force 4 f / pi in phase
// with the velocity, and the cubic's 3 g a^2 / 4):
//   a^2 (1 - w^2 + 3 g a^2 / 4)^2 + (2 zeta w a + 4 f / pi)^2 = F^2.
// Its w(a) on the resonant side (w^2 > 1 + 3 g a^2 / 4, where its residual
// grows with w): its turning points in a are the folds, {jump up, jump down}.
std::pair<double, double> coulomb_duffing_folds(double zeta, double g, double F, double f) {
  auto w_of_a = [&](double a) {
    const double c3 = 0.75 * g * a * a, q = 4 * f / pi;
    auto h = [&](double w) { return std::pow(a * (1 - w * w + c3), 2) + std::pow(2 * zeta * w * a + q, 2) - F * F; };
    double lo = std::sqrt(1 + c3), hi = 3.0;
    if (h(lo) >= 0) return std::nan("");  // past the peak amplitude
    for (int k = 0; k < 60; ++k) (h(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  };
  double jump_up_w = NAN, jump_down_w = NAN, prev = NAN, prev2 = NAN;
  for (double a = 0.01; a < 10; a += 1e-5) {
    const double w = w_of_a(a);
    if (std::isnan(w)) break;
    if (!std::isnan(prev2)) {
      if (std::isnan(jump_up_w) && prev < prev2 && prev <= w) jump_up_w = prev;
      else if (!std::isnan(jump_up_w) && std::isnan(jump_down_w) && prev > prev2 && prev >= w) jump_down_w = prev;
    }
    prev2 = prev, prev = w;
  }
  return {jump_up_w, jump_down_w};
}

// A piecewise-smooth fold, the car's difficulty in small: the hardening
// Duffing oscillator of the test above with Coulomb friction added,
//   x'' + 2 zeta x' + x + g x^3 + f sgn(x') = F cos(w t),
// integrated by RK4 with a fixed number of steps per period and the sign taken
// as it is (no smoothing), so the period map has a kink wherever a velocity
// reversal crosses a step boundary (docs/periodic.md, "Pseudo-arclength
// continuation"). The arclength continuation goes round both folds, with the
// middle branch unstable. The folds against the describing function (the
// friction's fundamental, an equivalent viscous force 4 f / pi in phase with
// the velocity, and the cubic's 3 g a^2 / 4):
//   a^2 (1 - w^2 + 3 g a^2 / 4)^2 + (2 zeta w a + 4 f / pi)^2 = F^2,
// and against time-domain sweeps up and down (the model itself, no
// approximation). It does not reproduce the car's failure (docs/periodic.md,
// "Why the corrector fails on the car"): the corrector converges here, with
// the former chord-and-Newton corrector and with a Broyden one alike.
TEST(Continuation, FoldsOfAPiecewiseSmoothMapWithCoulombFriction) {
  const double zeta = 0.05, g = 0.5, F = 0.1, f = 0.01;
  ForcedOscillator osc([&](double x, double v) { return -x - 2 * zeta * v - g * x * x * x - f * sgn(v); }, F, 200);
  const double w0 = 0.8, w1 = 1.5;
  const Orbit start = shoot(osc, w0, {0.0, 0.0});
  ASSERT_TRUE(start.converged) << start.reason;
  ContinuationOptions o;
  o.p_first = w0, o.p_last = w1, o.max_parameter_step = 0.01, o.step = 0.02, o.max_step = 0.05;
  // The map's kinks: a reversal moved across a step boundary changes the
  // state after a period by about f h^2 (h = T / 200 ~ 0.03: 1e-5); the
  // tolerance is well above that and the difference step (1e-4 of the scale,
  // ten times the tolerance) sees the slope, not the kinks.
  o.shooting.tolerance = 1e-5;
  o.shooting.fd_step = 1e-4;
  const ContinuationResult c = continue_branch(osc, start, o);
  ASSERT_FALSE(c.points.empty());
  ASSERT_TRUE(c.reached_end) << c.stop;
  EXPECT_NEAR(c.points.back().p, w1, 1e-3) << c.stop;
  std::vector<double> folds;
  for (const BranchPoint& b : c.points)
    if (b.event == Event::fold) folds.push_back(b.event_p);
  ASSERT_EQ(folds.size(), 2u) << c.stop;
  // The outer branches stable as judged (the differences' multipliers there
  // are rough, 1.21 at w = 1.213, and the perturbations correct them); the
  // middle branch a saddle by the differences' multiplier, just above 1 (the
  // perturbation check's finite perturbations of 1e-3 leave the saddle's
  // linear range there and decay onto a stable branch: growth 0.96 at w =
  // 1.113, found, which reports a spurious pair of torus events).
  for (const BranchPoint& b : c.points) {
    if (b.dp_ds > 0) EXPECT_TRUE(b.floquet.stable) << "w = " << b.p << " growth " << b.floquet.growth;
    else EXPECT_GT(b.floquet.max_modulus, 1.0) << "w = " << b.p;
  }
  const auto [jump_up_w, jump_down_w] = coulomb_duffing_folds(zeta, g, F, f);
  ASSERT_FALSE(std::isnan(jump_up_w) || std::isnan(jump_down_w));
  // 0.5 %: the describing function drops the third harmonics, the cubic's
  // (0.07 % and 0.02 % on the folds without friction, the test above) and the
  // friction's square wave (4 f / (3 pi) at 3 w, against a response of 0.5-0.8).
  EXPECT_NEAR(folds[0], jump_down_w, 5e-3 * jump_down_w);
  EXPECT_NEAR(folds[1], jump_up_w, 5e-3 * jump_up_w);
  // The sweeps in time, as in the test above (0.005 steps in w, 200 periods of settle each).
  std::vector<double> up, down;
  for (int k = 0; k <= 50; ++k) up.push_back(1.0 + 0.005 * k);
  down.assign(up.rbegin(), up.rend());
  const double jump_up_sweep = jump_at(up, stepped_sweep(osc, up, 200));
  const double jump_down_sweep = jump_at(down, stepped_sweep(osc, down, 200));
  EXPECT_NEAR(jump_up_sweep, folds[0], 0.005);
  EXPECT_NEAR(jump_down_sweep, folds[1], 0.005);
}

// The continuation's remedies for the car's fold (docs/periodic.md, "Passing
// the fold on the car"): the speed's weight in the arclength from the branch's
// own slope (Keller's weighted arclength, balancing the first tangent), the
// secant predictor, and central differences, each alone and all together, on
// the two fold tests above. Each must find the same two folds as the default
// within the same tolerances of the closed forms (0.2 % of harmonic balance
// without friction, 0.5 % of the describing function with it: the tolerances'
// reasons are above), with the outer branches stable and the middle one a
// saddle; the slope scale must balance the first tangent (|dp/ds| = 1/sqrt 2,
// to rounding).
TEST(Continuation, TheFoldRemediesFindTheSameFoldsOnTheSmoothAndTheFrictionDuffing) {
  const double zeta = 0.05, g = 0.5, F = 0.1, f = 0.01;
  struct Case {
    double friction, tolerance, fd_step, relative;
    std::pair<double, double> folds;  // {jump up, jump down}: the closed form's
  };
  const HarmonicBalanceFolds hb = duffing_folds(zeta, g, F);
  const Case cases[] = {{0.0, 1e-10, 1e-6, 2e-3, {hb.jump_up_w, hb.jump_down_w}},
                        {f, 1e-5, 1e-4, 5e-3, coulomb_duffing_folds(zeta, g, F, f)}};
  struct Variant {
    const char* name;
    bool slope, secant, central;
  };
  const Variant variants[] = {{"slope", true, false, false},
                              {"secant", false, true, false},
                              {"central", false, false, true},
                              {"slope and central", true, false, true},
                              {"all three", true, true, true}};
  for (const Case& k : cases) {
    ForcedOscillator osc([&](double x, double v) { return -x - 2 * zeta * v - g * x * x * x - k.friction * sgn(v); }, F, 200);
    const Orbit start = shoot(osc, 0.8, {0.0, 0.0});
    ASSERT_TRUE(start.converged) << start.reason;
    for (const Variant& v : variants) {
      // The slope's weight with the null-vector predictor on the kinked map
      // reports a spurious fold pair (found: at w = 1.1132 and 1.1128 with
      // forward differences, alike with central ones: just past the lower
      // fold one point's null vector flips its dp/ds and the next flips it
      // back; docs/periodic.md). So it is not claimed there: on the kinked
      // map the weight is tested with the secant predictor ("all three").
      if (k.friction > 0 && v.slope && !v.secant) continue;
      SCOPED_TRACE(std::string(v.name) + (k.friction > 0 ? ", with friction" : ", smooth"));
      ContinuationOptions o;
      o.p_first = 0.8, o.p_last = 1.5, o.max_parameter_step = 0.01, o.step = 0.02, o.max_step = 0.05;
      // The default takes 194 of its 200 points on the smooth branch; another
      // weight in the arclength moves by other steps: room for twice as many.
      o.max_points = 400;
      o.shooting.tolerance = k.tolerance;
      o.shooting.fd_step = k.fd_step;
      o.scale_from_slope = v.slope, o.secant_tangent = v.secant, o.shooting.central_differences = v.central;
      const ContinuationResult c = continue_branch(osc, start, o);
      ASSERT_TRUE(c.reached_end) << c.stop;
      ASSERT_FALSE(c.points.empty());
      if (v.slope) {
        EXPECT_NEAR(std::abs(c.points.front().dp_ds), std::sqrt(0.5), 1e-12);
      }
      std::vector<double> folds;
      for (const BranchPoint& b : c.points)
        if (b.event == Event::fold) folds.push_back(b.event_p);
      ASSERT_EQ(folds.size(), 2u) << c.stop;
      std::printf("%s, %s: folds at %.5f and %.5f (closed form %.5f, %.5f), %zu points, %ld period integrations\n",
                  v.name, k.friction > 0 ? "friction" : "smooth", folds[0], folds[1], k.folds.second, k.folds.first,
                  c.points.size(), c.integrations);
      EXPECT_NEAR(folds[0], k.folds.second, k.relative * k.folds.second);
      EXPECT_NEAR(folds[1], k.folds.first, k.relative * k.folds.first);
      for (const BranchPoint& b : c.points) {
        if (b.dp_ds > 0) EXPECT_TRUE(b.floquet.stable) << "w = " << b.p;
        else EXPECT_GT(b.floquet.max_modulus, 1.0) << "w = " << b.p;
        if (b.dp_ds < 0 && k.friction == 0) {
          EXPECT_FALSE(b.floquet.stable) << "w = " << b.p;  // a saddle, checked (smooth map)
        }
      }
    }
  }
}

}  // namespace
}  // namespace railcar::periodic
