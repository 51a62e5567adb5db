// Pseudo-arclength continuation of periodic responses in a parameter (the
// car's speed): Keller's method (Keller 1977; Seydel 2010, ch. 4; Allgower and
// Georg 1990, ch. 2). The unknowns are z = (x0, p), the curve is
//   F(x0, p) = phi_T(p)(x0; p) - x0 = 0,
// followed by arclength s: from a point z_k with unit tangent t_k (the null
// vector of [F_x F_p], oriented as the previous one), the predictor is
// z_k + ds t_k and the corrector solves F = 0 with t_k . (z - z_pred) = 0, so
// the step goes round a fold where p alone could not (where F_x = M - I is
// singular and a continuation in p stops). Everything is scaled (x / scale, p /
// parameter_scale) so that the arclength weighs millimetres and m/s alike.
//
// Cost: the corrector is a chord iteration with the previous point's Jacobian
// (one period integration per iteration, no update of the Jacobian), then,
// after `chord_iterations`, Newton with a fresh finite-difference Jacobian at
// the current iterate; the full finite-difference Jacobian (n + 1
// integrations, shooting.hpp) is made once per accepted point, where it also
// gives the Floquet multipliers (floquet.hpp) and the next tangent. A
// corrector that fails halves the arclength step, down to min_step.
//
// Events between two neighbouring points: a sign change of dp/ds is a fold
// (its speed from a parabola through the two points with their slopes dp/ds);
// a change of stability (judged_floquet: the differences' verdict checked by
// perturbations) with a sign change of det(M + I), a period doubling; one
// without, a Neimark-Sacker (torus) bifurcation. Crossings on an unstable
// branch that leave it unstable are not reported: near stick-slip the
// differences' multipliers outside the unit circle are not the map's
// (perturbation_growth.hpp), and only the checked verdict is trusted.
#pragma once

#include <string>
#include <vector>

#include "core/studies/periodic/floquet.hpp"
#include "core/studies/periodic/perturbation_growth.hpp"
#include "core/studies/periodic/shooting.hpp"

namespace railcar::periodic {

struct ContinuationOptions {
  double p_first = 0, p_last = 1;  // the range; the branch is followed from p_first towards p_last until it leaves it
  double parameter_scale = 1;      // the size of p in the arclength
  double max_parameter_step = 0.1; // |p_{k+1} - p_k| at most this
  double step = 0.1;               // first arclength step (scaled)
  double max_step = 1.0, min_step = 1e-5;
  int max_points = 200;
  int max_corrector = 8;
  int chord_iterations = 3;        // then a fresh Jacobian
  /// Keller's weighted pseudo-arclength with the parameter's weight taken
  /// from the branch's own slope: at the first point, parameter_scale is
  /// replaced by 1 / |dx/dp| (dx in the state's scales, from the first
  /// tangent), so that the tangent's state and parameter parts are equal
  /// (|t_p| = 1/sqrt(2)) and a step of arclength moves the state and the
  /// parameter alike. Held for the rest of the branch (re-taken at every
  /// point, it would go to zero at a fold, where dx/dp is infinite, and the
  /// arclength would become the parameter alone). The parameter's finite-difference step
  /// stays fd_step * parameter_scale. Off: parameter_scale as given.
  bool scale_from_slope = false;
  /// The predictor's direction from the second point on: the secant through
  /// the last two accepted points (Allgower and Georg 1990, ch. 2) instead of
  /// the null vector of the point's Jacobian. The secant needs no derivative,
  /// so a Jacobian that is wrong along the branch (a kinked map) does not tilt
  /// it; the corrector and the stability still use the Jacobian. The first
  /// step (no secant yet) is corrected at its predicted parameter (a
  /// natural-parameter step), so it must not start at a fold.
  bool secant_tangent = false;
  ShootingOptions shooting;        // periods, tolerance, fd_step, central_differences (and the first point's settle)
  GrowthOptions growth;            // an "unstable" from the differences checked by perturbations (perturbation_growth.hpp)
};

/// The Floquet verdict of the orbit x at p with monodromy M and held memories
/// `held`: floquet(), an "unstable" checked by perturbations (check_by_perturbation).
Floquet judged_floquet(PeriodicSystem& sys, double p, int periods, const std::vector<double>& x, const Eigen::MatrixXd& M,
                       const std::vector<int>& held, const GrowthOptions& o);

enum class Event { none, fold, period_doubling, torus };
const char* to_string(Event e);

struct BranchPoint {
  double p = 0;
  std::vector<double> x;
  Floquet floquet;
  double dp_ds = 0;      // the tangent's parameter component (scaled): its sign changes at a fold
  int corrector = 0;     // corrector iterations (0 for the first point)
  Event event = Event::none;  // between the previous point and this one
  double event_p = 0;         // where (the fold's parabola vertex; else the midpoint)
};

struct ContinuationResult {
  std::vector<BranchPoint> points;
  std::string stop;  // why the branch ended ("reached p_last", ...)
  bool reached_end = false;  // it ended on an end of the range (p_last, or p_first after turning back at two folds)
  long integrations = 0;  // period integrations spent
};

/// Follows the branch through the converged orbit `start` (shoot()).
ContinuationResult continue_branch(PeriodicSystem& sys, const Orbit& start, const ContinuationOptions& o);

}  // namespace railcar::periodic
