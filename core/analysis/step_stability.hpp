// Stable-step estimate of the explicit RK4 integrator for an assembled model
// (docs/robustness.md). Each stiff element on its own: a connector row (or a
// body's modal stiffness) with tangent stiffness k and damping c acting on the
// relative coordinate d = g^T q_i, its generalised force on the independent
// DOFs -h F (h = T^T S c_full with the bodies' load scales S), sees the inverse
// effective mass w = g^T M^-1 h (M: the reduced mass the kernel factorises).
// Its eigenvalues solve s^2 + c w s + k w = 0 (undamped: omega^2 = k w), and
// RK4 is stable while every h s lies in RK4's stability region
// |1 + z + z^2/2 + z^3/6 + z^4/24| <= 1: up to |h omega| = 2.828 on the
// imaginary axis (a spring), 2.785 on the negative real axis (a damper), and
// as little as 2.62 in between (a damped spring); the estimate takes the exact
// limit along each eigenvalue's own direction.
//
// One element alone is a lower bound on the whole model's fastest eigenvalue
// (its rank-one stiffness is part of the model's, and the Rayleigh quotient of
// the sum is at least that of the part), so a step above `stable_step` is
// certainly unstable while that element acts (a sticking friction wedge, a
// closed gap, a Stucki damper in its first region); a step below it is stable
// unless several elements on the same DOFs add up, hence the recommended margin.
#pragma once

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "core/assembler/model.hpp"

namespace railcar {

/// RK4's stability limits |h lambda| on the negative real axis and the imaginary axis.
inline constexpr double kRk4RealAxisLimit = 2.785;
inline constexpr double kRk4ImaginaryAxisLimit = 2.828;
/// recommended_step = this fraction of stable_step: room for elements acting
/// together on the same DOFs (the listing's friction wedge, Stucki damper and
/// springs share one coordinate) and for the listing lag, which the per-element
/// estimate ignores.
inline constexpr double kRecommendedStepFraction = 0.5;

struct StiffElement {
  std::string name;           // "connector 'friction_right_vertical_lead'" or "body DOF 'carbody.bending'"
  std::string type;           // "slider_friction", "centreplate (lateral row)", "body stiffness", a plugin label
  double stiffness = 0.0;     // k: tangent stiffness [N/m, or N m/rad for a body DOF]
  double damping = 0.0;       // c: tangent damping [N s/m]
  double inverse_mass = 0.0;  // w = g^T M^-1 h [1/kg]
  double omega = 0.0;         // undamped natural frequency sqrt(k w) [rad/s]
  double eigenvalue = 0.0;    // |s| of its fastest eigenvalue [1/s] (= omega when undamped)
  double frequency = 0.0;     // eigenvalue / 2 pi [Hz]
  double stable_step = std::numeric_limits<double>::infinity();  // largest RK4-stable h for it alone [s]
};

struct StepStability {
  std::vector<StiffElement> elements;  // every element with k or c > 0, smallest stable_step first
  double stable_step = std::numeric_limits<double>::infinity();       // elements.front().stable_step [s]
  double recommended_step = std::numeric_limits<double>::infinity();  // kRecommendedStepFraction * stable_step [s]
  const StiffElement* limiting() const { return elements.empty() ? nullptr : &elements.front(); }
};

/// The per-element estimate for model m (stiffnesses as assembled: friction
/// sticking, gaps closed, Stucki in its steepest region; plugin laws by central
/// differences at d = 0, rate = 0 with zeroed memory).
StepStability step_stability(const Model& m);

/// The largest h such that RK4 is stable for the eigenvalue s (Re s <= 0):
/// |R(h' s)| <= 1 for every h' in (0, h]. Infinity for s = 0 or Re s > 0 (unstable anyway is not a step question).
double rk4_stable_step(std::complex<double> s);

/// "" if step <= s.stable_step; otherwise one line for rejecting the step, e.g.
/// "step 0.002 s is above the RK4 stability limit 0.000121 s of connector
/// 'stucki_right_lead' (stucki_damper, |lambda| = 2.29e+04 1/s, 3.65e+03 Hz);
/// a stable step: 6.07e-05 s or less".
std::string step_too_large_message(const StepStability& s, double step);

}  // namespace railcar
