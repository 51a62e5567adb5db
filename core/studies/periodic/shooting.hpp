// Shooting for a steady periodic response: Newton on
//   F(x0) = phi_kT(x0) - x0 = 0,
// phi_kT the state after k forcing periods (k = 1 for the response at the
// forcing period, k > 1 for a subharmonic of order k), the Jacobian
// M - I from the monodromy matrix M = d phi_kT / d x0 by forward finite
// differences (one integration per state component). Seydel (2010), ch. 7.1;
// Nayfeh and Balachandran (1995), ch. 7.
//
// The finite-difference step. The friction wedges and gaps make phi piecewise
// smooth: within one period a slider sticks and slips, a sidebearer opens and
// closes. Where those switches are crossed transversally their times move
// smoothly with x0, so phi is differentiable there and a forward difference
// has an error of order its step times phi's curvature; the step must also be
// far above the rounding of phi (about 1e-16 of the state, carried through
// one period). A step of 1e-6 of each component's scale (scale(): 1 mm, 1 mrad,
// 1 cm/s for the car) is 1 nm against responses of millimetres: a thousand
// times below the amplitude, so the difference sees the local slope, not the
// next switch, and ten orders above the rounding. At a grazing switch (a
// contact that just touches) phi has a kink and no step gives "the" slope; the
// Newton iteration below only needs a Jacobian good enough to contract (its
// residual is always the exact one), so it converges there too, linearly.
//
// Getting close first: the iteration starts after `settle_periods` of plain
// time integration (the response decays onto a stable orbit by itself), and
// each Newton step is damped (halved until the residual falls); when halving
// does not help, a few more periods of time integration are taken instead.
// Held memories. A slider that sticks all period leaves a continuum of
// orbits: its memory comes back bit for bit whatever its value (within the
// stick band), so M has the row e_k^T, a multiplier exactly 1, and M - I is
// singular. Such a component is not solved for: its equation (phi_k = x_k,
// satisfied exactly) is replaced by du_k = 0, so Newton keeps the memory the
// history gave it (the settled start, the previous branch point: what a car
// sweeping in speed carries) and solves for the rest, whose Jacobian is
// regular. A memory that slips somewhere in the period is an unknown like
// any other (the slip fixes it). docs/periodic.md, "Held memories". The
// linear solves still use a complete orthogonal decomposition (minimum norm)
// for what other singularity is left.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "core/studies/periodic/newton_picard.hpp"
#include "core/studies/periodic/periodic_system.hpp"

namespace railcar::periodic {

/// newton: Newton (or the Broyden chord) on the whole state with the full
/// finite-difference monodromy (n integrations each); newton_picard:
/// Newton on the dominant Floquet subspace and Picard on its complement
/// (newton_picard.hpp), the monodromy never made in full.
enum class ShootingMethod { newton, newton_picard };

/// The methods' names, as the command line and Python take them ("newton",
/// "newton-picard"), in ShootingMethod's order.
inline constexpr const char* kShootingMethodNames[] = {"newton", "newton-picard"};

/// The method named `name` (kShootingMethodNames); false if none is.
bool shooting_method_named(const std::string& name, ShootingMethod& method);

struct ShootingOptions {
  int periods = 1;             // k: Newton on phi_kT (a subharmonic of order k)
  int max_iterations = 25;     // Newton steps
  double tolerance = 1e-8;     // converged: max_i |phi(x)_i - x_i| / scale_i below this
  double fd_step = 1e-6;       // finite-difference step, relative to scale()
  /// The monodromy's columns (and the continuation's parameter column) by
  /// central differences, (phi(x + h e_j) - phi(x - h e_j)) / 2h, instead of
  /// forward ones: twice the integrations, and across a kink of phi at x (a
  /// stick-slip or contact switch that the step moves one way and not the
  /// other) the mean of the two one-sided slopes instead of one of them.
  bool central_differences = false;
  int settle_periods = 0;      // time integration before Newton
  int fallback_periods = 4;    // time integration when a damped step does not reduce the residual
  /// A monodromy to start Newton with (a neighbouring orbit's, in sequential
  /// shooting along a branch): kept while each step at least halves the
  /// residual (a chord iteration, one integration per step), replaced by a
  /// fresh finite-difference one when a step does not.
  const Eigen::MatrixXd* initial_monodromy = nullptr;
  /// Differentiate at the converged orbit (n integrations: its Floquet
  /// multipliers). Without it, the orbit's `monodromy` is the last Jacobian
  /// Newton used (the given one, or one made at an iterate), for a caller that
  /// carries it along a branch and judges stability only at some points
  /// (speed_response.hpp, `stability_every`).
  bool monodromy_at_solution = true;
  /// Broyden's rank-one update of the chord after every step (one period
  /// integration a step, no line search), a fresh finite-difference monodromy
  /// only after `broyden_stalls` (6: found a little cheaper than 3 on
  /// listing_car_corrected, 3 mm joints, 14.5-15 m/s) steps in a row that did not halve the
  /// residual. Without it, a fresh monodromy whenever a step does not halve
  /// the residual, and a halving line search. C. G. Broyden (1965), "A class
  /// of methods for solving nonlinear simultaneous equations", Math. Comp. 19,
  /// 577-593; Kelley (1995), Iterative Methods for Linear and Nonlinear
  /// Equations, SIAM, ch. 7.
  bool broyden = false;
  int broyden_stalls = 6;
  ShootingMethod method = ShootingMethod::newton;
  /// Newton-Picard (newton_picard.hpp): the multipliers above this modulus
  /// are in the basis; the Picard part converges at the largest below it.
  double picard_threshold = 0.5;
  int picard_guard = 2;            // basis directions beyond the dominant ones
  double picard_contraction = 0.7; // a step contracting by less, twice running, refreshes the basis
  /// The subspace iteration at a judged orbit stops when the dominant Ritz
  /// values' moduli change by less than this between sweeps, or span V's
  /// invariance residual max_j |M v_j - V S e_j| is below it, or after
  /// picard_sweeps sweeps (p integrations each). 1e-2: on the car the
  /// directional derivatives carry the map's roughness (1e-3 of the scales
  /// over a step of 1e-2: up to 0.1 in M v), and a verdict near the unit
  /// circle is the perturbation check's anyway (perturbation_growth.hpp).
  double picard_ritz_tolerance = 1e-2;
  int picard_sweeps = 3;
  /// A basis to start with (a neighbouring orbit's); without it, one from
  /// initial_monodromy, or from a fresh full monodromy.
  const DominantSubspace* initial_subspace = nullptr;
};

struct Orbit {
  double p = 0;
  std::vector<double> x;       // the state at the start of the period
  Eigen::MatrixXd monodromy;   // d phi_kT / d x at x (empty if not computed); see monodromy_at_solution
  bool monodromy_at_x = false; // `monodromy` was made at x (not carried from an iterate or a neighbour)
  std::vector<int> held;       // memory components held (stuck all period at x: held_memories)
  double residual = 0;         // max_i |phi(x)_i - x_i| / scale_i
  int iterations = 0;
  int jacobians = 0;           // finite-difference monodromies made during Newton (Newton-Picard: basis refreshes)
  int settles = 0;             // times a step did not help and o.fallback_periods of time integration were taken
  /// Newton-Picard: the basis and its image (at x when monodromy_at_x), and
  /// `monodromy` its rank-p dominant_monodromy.
  DominantSubspace subspace;
  bool converged = false;
  std::string reason;          // why not, when not converged
};

/// Scaled residual norm max_i |a_i - b_i| / s_i.
double scaled_distance(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& s);

/// The memory components (sys.memory_components()) that the period from x
/// gives back bit for bit (phi_x[k] == x[k]): their elements hold all period.
std::vector<int> held_memories(const PeriodicSystem& sys, const std::vector<double>& x, const std::vector<double>& phi_x);

/// In a scaled Newton matrix (n rows, n or n + 1 columns), each held
/// component's row becomes e_k^T: its equation is du_k = 0 (the memory keeps
/// its value; its residual phi_k - x_k is exactly 0).
void hold_rows(Eigen::MatrixXd& J, const std::vector<int>& held);

/// One column of a difference Jacobian of the period map phi(x, p) over
/// o.periods periods, along state component j (j < n) or the parameter
/// (j == n, p stepped) by h: (phi(x + h e_j) - phi_x) / h, or with
/// o.central_differences (phi(x + h e_j) - phi(x - h e_j)) / 2h. The one place
/// both the monodromy's columns and the continuation's parameter column are
/// made. Throws std::runtime_error("the integration failed on " + what).
std::vector<double> difference_column(PeriodicSystem& sys, double p, const std::vector<double>& x,
                                      const std::vector<double>& phi_x, int j, double h, const ShootingOptions& o,
                                      const std::string& what);

/// Columns js[c] stepped by hs[c] (each as difference_column), their
/// integrations made together (integrate_all: the car's lanes), in the order
/// difference_column one column after the other would make them. Throws as
/// the first column (in js's order) whose integration failed would, what(j)
/// naming it.
std::vector<std::vector<double>> difference_columns(PeriodicSystem& sys, double p, const std::vector<double>& x,
                                                    const std::vector<double>& phi_x, const std::vector<int>& js,
                                                    const std::vector<double>& hs, const ShootingOptions& o,
                                                    const std::function<std::string(int)>& what);

/// The monodromy by forward differences (central with o.central_differences) about x, whose image phi_x = phi_kT(x) is given.
/// Throws std::runtime_error if a perturbed integration fails.
Eigen::MatrixXd monodromy(PeriodicSystem& sys, double p, const std::vector<double>& x,
                          const std::vector<double>& phi_x, const ShootingOptions& o);

/// The periodic response at p from the guess x0 (see above); the monodromy at
/// the converged orbit is returned with it (for floquet()).
/// With o.method == newton_picard, shoot_newton_picard (newton_picard.hpp).
Orbit shoot(PeriodicSystem& sys, double p, std::vector<double> x0, const ShootingOptions& o = {});

/// shoot() with o.broyden (Newton with the Broyden chord; o.method newton) at
/// every ps[i] from x0s[i] together: block shooting, several points of a
/// branch at once (docs/periodic.md, "Block shooting"). Each point's iteration
/// is shoot()'s, step for step, each integration made at its own parameter
/// with the discretisation fixed there, so each orbit is what
/// shoot(sys, ps[i], x0s[i], o) gives (with o.monodromy_at_solution =
/// at_solution[i]) bit for bit where the system's advance_each keeps its
/// promise; but the integrations of one step of all the points not yet
/// finished go through one integrate_each call (the car: in its lanes, each
/// at its own speed), and a finished point leaves the batch. A fresh monodromy
/// (after o.broyden_stalls steps that did not halve the residual, or at an
/// orbit) is made for one point at a time, its columns together as always.
/// Throws std::invalid_argument unless o.broyden and o.method == newton.
std::vector<Orbit> shoot_block(PeriodicSystem& sys, const std::vector<double>& ps,
                               std::vector<std::vector<double>> x0s, const ShootingOptions& o,
                               const std::vector<char>& at_solution);

/// The secant predictor along a branch: the guess at p on the line through
/// the orbits x_before (at p_before) and x (at p_x), the memories `held` at x
/// keeping their value (a stuck wedge keeps its force, as in a sweep); x
/// itself where there is no x_before (empty) or p_before == p_x.
std::vector<double> secant_guess(const std::vector<double>& x, double p_x, const std::vector<double>& x_before,
                                 double p_before, double p, const std::vector<int>& held);

/// The start both shooting methods share: o.settle_periods of time
/// integration from x, then phi = the image of x over one period, and r their
/// scaled distance. On a failed integration, orbit.reason says which and false.
bool start_orbit(PeriodicSystem& sys, double p, std::vector<double>& x, std::vector<double>& phi, double& r,
                 const ShootingOptions& o, Orbit& orbit);

/// When a method's step does not help: the dynamics bring x nearer the
/// (stable) orbit (o.fallback_periods from phi), then phi and r anew. On a failed
/// integration, orbit.reason says which (`method`'s steps) and false.
bool settle_between_steps(PeriodicSystem& sys, double p, std::vector<double>& x, std::vector<double>& phi, double& r,
                          const ShootingOptions& o, Orbit& orbit, const std::string& method);

/// A method's iteration `it` at residual r: records both in orbit and says
/// whether the iteration ends, converged (r below o.tolerance) or out of
/// steps (then orbit.reason names `method`, and orbit.x = x).
bool iteration_ends(Orbit& orbit, int it, double r, const std::vector<double>& x, const ShootingOptions& o,
                    const std::string& method);

/// sys.advance, counted in period_integrations(): every integration the engine makes goes through it.
bool integrate_periods(PeriodicSystem& sys, double p, int periods, std::vector<double>& x);

/// sys.advance_all of each xs[i] at ps[i] (up to the first that fails),
/// counted as integrate_periods would count them one after the other.
std::vector<char> integrate_all(PeriodicSystem& sys, const std::vector<double>& ps, int periods,
                                std::vector<std::vector<double>>& xs);

/// sys.advance_each of each xs[i] at ps[i] (all of them), counted as
/// integrate_periods would count them one after the other.
std::vector<char> integrate_each(PeriodicSystem& sys, const std::vector<double>& ps, int periods,
                                 std::vector<std::vector<double>>& xs);

/// Counts the period integrations the engine asked for (cost reports, bench/).
long period_integrations();

/// Of those, the ones monodromy() asked for (its columns; cost reports:
/// speed_response.hpp's breakdown).
long monodromy_integrations();

}  // namespace railcar::periodic
