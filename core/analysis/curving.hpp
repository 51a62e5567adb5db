// Quasi-static curving (issue 28, docs/curving.md "railcar curving"): the
// steady state of a car running at V on a constant curve of curvature k and
// cant angle theta, found by the static equilibrium solver (Newton on the
// generalised forces, core/analysis/static_equilibrium.hpp) on the Model put on
// the curve (set_running_speed, set_track_curve): with the rates zero, the
// creep forces are those of the steady run, so their equilibrium with the
// suspension and the curve's body forces is the steady curving state. It is
// not a transient run to rest; the curve is reached by continuation from
// tangent track (CurvingOptions::continuation_steps).
//
// Friction (docs/curving.md "Friction in the steady state"): the car's state on
// tangent track is the rest with the friction unloaded (the solver's rule at
// rest); from there the curve and cant grow in the continuation's steps, as in
// a spiral, and every friction element (wedges, warp, centreplate and
// sidebearer friction) holds on its friction spring from the state of the step
// before, up to its breakaway, and slides at it beyond (the solver's friction
// holding, core/analysis/static_equilibrium.hpp): the state a car reaches by
// running from the tangent into the curve. CurvingOptions::friction_holds = false
// keeps the rule at rest at every step (the friction unloaded: the trucks warp
// and turn on their elastic elements only).
//
// Reported per wheelset law (wheel_rail_creep or wheel_rail_profile), from
// what the law itself reads: the lateral position against the track under it,
// its yaw from the radial (and the angle of attack, the same signed towards the
// curve's outside), the net lateral force and yaw moment of the rails on the
// axle; for the profile law each wheel's contact angle and whether the contact
// is on the flange (contact angle at or above the flange threshold). Per pair
// of warp rows sharing a bolster (a three-piece truck: the laws that declare
// truck_warp, wedge_warp), the warp angle: their mean relative yaw of bolster and sideframes.
#pragma once

#include <string>
#include <vector>

#include "core/analysis/static_equilibrium.hpp"

namespace railcar {

struct CurvingOptions {
  EquilibriumOptions equilibrium;
  /// The curve and cant are reached in this many equal steps from tangent track, each solve
  /// starting from the last (1: straight from q = 0).
  int continuation_steps = 8;
  /// Friction holds from the tangent track's state, up to its breakaway; false (the
  /// default): every friction element unloaded at every step (the solver's rule at rest).
  /// On the shipped 3-D hoppers it converges on the 1, 6 and 10 degree curves at 10-20 m/s
  /// but the empty car on 10 degrees at 20 m/s; on 10 degrees its trucks lozenge
  /// (docs/curving.md, "Friction holding on the 6 and 10 degree curves", "Results").
  bool friction_holds = false;
  /// With friction holding, a continuation step that finds no steady state is halved
  /// and tried again, down to 1/2^max_step_halvings of a nominal step.
  int max_step_halvings = 8;
  /// A wheel's contact is on its flange at or above this contact angle [rad]
  /// (docs/curving.md: 20 degrees, our choice, past the tread's fillets of the shipped AAR-1B construction).
  double flange_contact_angle = 20.0 * 3.14159265358979323846 / 180.0;
};

struct WheelsetCurving {
  std::string law;               // the wheel/rail law's connector name
  std::string body;              // the wheelset
  double x = 0.0;                // its place along the car [m]
  double lateral = 0.0;          // y against the track centre line under it [m] (+ left)
  double yaw_from_radial = 0.0;  // psi against the track's direction under it [rad] (+ front to the left)
  double angle_of_attack = 0.0;  // the same, positive when the front points to the curve's outside [rad]
  double lateral_force = 0.0;    // net lateral force of the rails on the axle [N] (+ left)
  double yaw_moment = 0.0;       // their yaw moment on the axle [N m]
  /// Each wheel, 0 left, 1 right (core/assembler/wheel_forces.hpp): its lateral
  /// force L [N] (+ left) and vertical force V [N], its contact angle [rad]
  /// (flange-ward positive; NaN where the law does not know it) and whether it
  /// is on its flange (a law with a flange: the profile law).
  double wheel_lateral[2] = {0.0, 0.0}, wheel_vertical[2] = {0.0, 0.0};
  double contact_angle[2] = {0.0, 0.0};
  bool flange[2] = {false, false};
  /// The wheel stands past its law's contact table on its flange's side
  /// (the profile law beyond +-table_half_width): a wheel climb, the model's
  /// derailment; its contact angle, L and Nadal's limit are the table's end
  /// values there (docs/curving.md, "The contact table past the flange").
  bool beyond_table[2] = {false, false};
  bool profile = false;  // the law has a flange (its flange angle is known): flange contact is judged
  double friction = 0.0;  // the law's wheel/rail mu (Nadal's limit, core/run/curving_report.hpp)
};

struct TruckCurving {
  std::string bolster;
  double warp = 0.0;  // [rad] the mean relative yaw of its warp rows (sideframe less bolster, as each row's d)
  int warp_rows = 0, warp_sliding = 0;  // its warp rows, and how many slide at their breakout (friction holding)
};

struct CurvingPoint {
  double speed = 0.0;
  double uncompensated = 0.0;   // [m/s^2] V^2 k cos(theta) - g sin(theta)
  EquilibriumResult equilibrium;
  int continuation_solves = 0;  // with friction holding: the continuation's solves after the tangent's (halved steps too)
  std::vector<WheelsetCurving> wheelsets;
  std::vector<TruckCurving> trucks;
};

/// The steady curving state of m at speed V on the curve (k [1/m], theta [rad]).
CurvingPoint curving_at(const Model& m, double speed, double curvature, double cant_angle,
                        const CurvingOptions& o = {});

}  // namespace railcar
