// Static equilibrium of an assembled car on level track (or on given rail
// heights under the wheels, EquilibriumOptions::rail_z), from the assembly
// alone (docs/model.md, "Static equilibrium and modes"): Newton on the
// generalised forces Q_i(q_i) of the independent DOFs, with a finite-difference
// Jacobian and a mass-proportional (pseudo-transient) regularisation that lets
// the first iterations "fall" onto the contacts from q = 0; or, from a nearby
// converged state (EquilibriumOptions::from_nearby_state), Newton with a
// backtracking line search.
//
// Friction at rest: every slider_friction carries no load. Its memory is set
// from the current relative displacement at every evaluation, s = -d, so that
// K_F (d + s) = 0 exactly and the element adds neither force nor stiffness.
//
// Contacts (centreplates, sidebearers, clearance springs, wheels) are whatever
// the kernel's gates say at each iterate; the iteration stops only when the
// residual is small at a state, so the active set is consistent with the
// result. When a gap element with the listing's K*delta law keeps switching
// (the load it would need lies inside its jump K*gap, so there is no rest
// position with the friction unloaded), and friction acts on the same
// coordinate, the element is held at its clearance edge by that friction: the
// coordinate is pinned there (one extra equation), the slider carries the
// reaction, and the result is accepted only if the reaction is within the
// sliders' breakaway force. That is the rest position in which the friction
// carries the least load. Otherwise the result says why there is no rest.
//
// Friction that holds (EquilibriumOptions::stuck_memory; quasi-static curving,
// docs/curving.md "Friction in the steady state"): instead of the rule at rest,
// every friction element sticks at a given memory s, a spring K_F (d + s) with
// its own law's friction stiffness, up to its breakaway force; one whose
// holding force would exceed it slides, its force at + or - the breakaway at
// its d. That is the return mapping of an elastoplastic element over one load
// step, and it is applied inside the residual at every evaluation
// (ForceEvaluation::slider_return): each element's force is clamp(K_F (d + s),
// -F_b, F_b), continuous in d, so one Newton solve finds which elements slide
// together with the state (EquilibriumResult::friction_sliding: those whose
// trial force is beyond the breakaway, in its sense). A sliding element's
// force is at its breakaway in the sense of its slip by construction.
// The memory s is the element's state before the load step, so the result
// depends on the path: the caller chooses it (core/analysis/curving.cpp enters
// the curve from tangent track in steps). The gap elements' pinning above is
// not tried with friction holding.
#pragma once

#include <string>
#include <vector>

#include "core/assembler/model.hpp"

namespace railcar {

struct EquilibriumOptions {
  int max_iterations = 200;
  /// Converged when max |Q_i| <= tolerance * total weight (N and N m alike;
  /// the round-off of Q_i is ~1e-15 of the weight).
  double tolerance = 1e-11;
  /// Finite-difference step of the Jacobian [m or rad]: the connector laws are
  /// piecewise linear, so a forward difference is exact away from a gate.
  double fd_step = 1e-8;
  /// Let friction hold a switching K*delta gap element at its edge (see above).
  bool friction_may_hold = true;
  /// Pin a held element this far inside its clearance [m] (0: at the edge). The
  /// kernel's gate d > clearance then sees it open whatever the last bits of d
  /// (a run from the rest uses 1e-12 m, core/analysis/rest_start.cpp).
  double pin_inside = 0.0;
  /// The rail heights under the wheels [m], one per rail channel (Model::rail
  /// order: axle i right 2i, left 2i + 1); empty: level track. The rest on the
  /// track as it is at t = 0 (core/analysis/rest_start.hpp). The rails' rates
  /// are 0 here: a static equilibrium.
  std::vector<double> rail_z;
  /// Where Newton starts, as full DOFs (nq); empty: q = 0. Quasi-static curving
  /// continues its solution in curvature from the previous step's (core/analysis/curving.cpp).
  std::vector<double> start;
  /// Newton from `start`, a converged state close by, without the pseudo-transient
  /// start (which is for falling onto the contacts from q = 0), each step cut back by
  /// halving until the residual's norm decreases (a backtracking line search). Full
  /// steps on the profile law's contact table, linear between rows 0.2 mm apart, can
  /// cycle between two iterates on either side of a row, and the pseudo-transient
  /// start's first steps, restarted at a continuation step, can carry the state to
  /// another branch (docs/curving.md, "Why friction holding did not converge").
  /// Quasi-static curving with friction holding sets it after its tangent step.
  bool from_nearby_state = false;
  /// With from_nearby_state, a trust region: each Newton direction is scaled down, before the
  /// line search, so that no DOF moves by more than this [m or rad] in one step; 0 (the
  /// default): unbounded. The elastic wheel law's contacts cannot pull, so an iterate that lifts
  /// a wheel leaves its wheelset's vertical and roll with almost no stiffness, and the Newton
  /// direction there moves DOFs by metres or radians; the halving line search only shortens it
  /// by powers of two, and can accept a point far off the branch (docs/curving.md, "With the
  /// elastic wheel law"). `railcar curving --max-step`.
  double max_step = 0.0;
  /// Friction that holds (see the top): per friction memory slot (Model::slider_count),
  /// the memory each friction element sticks at; empty: the rule at rest, every
  /// friction element unloaded. A sliding element's memory in the result
  /// (EquilibriumResult::slip) is the one at its limit: the next step's.
  std::vector<double> stuck_memory;
};

/// One connector row at rest: its relative coordinate d (docs/assembly-format.md
/// sign rule) and force; for gap elements the clearance left.
struct ConnectorRest {
  std::string name, type;
  ReportGroup group = ReportGroup::none;  // its law's declarations (plugin laws: none)
  MetricRole role = MetricRole::none;
  std::string row;            // "vertical" or "lateral" (centreplate rows), else ""
  int row_index = 0;          // the row's index in its law (a wheel's load is row 0 of its wheel_rail_contact group)
  double deflection = 0.0;    // d [m]
  double force = 0.0;         // F [N] (+F on body a)
  double clearance = 0.0;     // gap left before contact [m] (gap elements; <= 0 in contact)
  bool gap_element = false;   // clearance_spring, sidebearer, centreplate (lift-off)
  bool in_contact = false;
};

/// A gap element held at its clearance edge by friction on its coordinate.
struct HeldElement {
  std::string clearance_element;
  std::vector<std::string> sliders;
  double edge = 0.0;          // d pinned at [m]
  double friction_force = 0.0;  // the sliders' force at rest [N]
  double capacity = 0.0;      // sum of their breakaway forces [N]
};

struct EquilibriumResult {
  bool found = false;
  /// One line: "rest with the friction unloaded", "rest with friction holding
  /// ...", or "no equilibrium ...: <reason>".
  std::string status;
  std::vector<double> q;      // full DOFs [m, rad] (the last iterate if not found)
  std::vector<double> slip;   // slider memories giving the rest friction forces
  int iterations = 0;
  double residual = 0.0;      // max |Q_i| at q [N or N m]
  double total_weight = 0.0;  // [N]
  std::vector<ConnectorRest> connectors;
  std::vector<HeldElement> held;
  /// With friction holding, per friction memory slot: 0 stuck, +1 or -1 sliding at
  /// + or - its breakaway force; empty without.
  std::vector<int> friction_sliding;
};

/// Solved once for equal inputs: the last 32 rests are kept in memory by their key (equilibrium_key.hpp:
/// every field of m and of the options, bit for bit), and across processes in the user's private cache
/// folder by that key and the code's identity (equilibrium_key.hpp, docs/robustness.md "The cache of rests");
/// an equal key returns the kept result, which is the solve's own (the solve reads nothing else). A car with
/// plugin connector laws or on track geometry is solved every time. Thread-safe.
EquilibriumResult static_equilibrium(const Model& m, const EquilibriumOptions& options = {});

/// How many static_equilibrium calls this process answered from its cache (tests).
long equilibrium_cache_hits();

/// The rest state as y = [q, 0] (2 nq), to use as an initial state.
std::vector<double> rest_state(const Model& m, const EquilibriumResult& r);

/// A copy of the model whose q0 is the rest position and slip0 the rest slider memories.
Model with_rest_initial_state(const Model& m, const EquilibriumResult& r);

/// The printed report: status, wheel loads and their sum against the weight,
/// every connector's deflection and force, centreplate and sidebearer loads and clearances.
std::string equilibrium_report(const Model& m, const EquilibriumResult& r);

}  // namespace railcar
