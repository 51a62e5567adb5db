// What a connector type is, in one place (docs/contributing.md). Each built-in
// connector type is one header in this folder defining one struct that derives
// from ConnectorLawBase and declares, as static members:
//
//   name              the TOML type, e.g. "linear_spring"
//   rows              coordinates per instance (1; the centreplate: vertical, lateral)
//   row_axes          (optional, a law with several rows) each row's axis at the
//                     point: RowAxis::vertical, lateral, roll, yaw or longitudinal
//                     (the coupler: vertical, roll); default vertical then lateral;
//                     a one-row law that declares it has no `direction`
//   speed_slot        (optional) the index in p[] where the assembler writes the
//                     running speed V [m/s] ([solver] speed, set_running_speed):
//                     a law whose force depends on V (the creep law)
//   curve_slot        (optional) where in p[] set_track_curve (core/assembler/model.hpp)
//                     writes the constant curve at the law's wheelset: the
//                     curvature k [1/m], then the track centre line's lateral
//                     offset k x^2 / 2 [m] and heading k x [rad] at the wheelset's
//                     x in the car's frame (all 0 on tangent track; docs/curving.md)
//   truck_warp        (optional) the law's one row is a three-piece truck's warp: the
//                     relative yaw of a bolster (a) and a sideframe (b) (wedge_warp);
//                     `railcar curving` reports a truck's warp as the mean of the rows
//                     that share its bolster (core/analysis/curving.cpp)
//   rail_side_slot    (optional, a uses_rail law) where in p[] the assembler writes
//                     the side of the instance's `rail`: +1 left, -1 right (a law
//                     whose geometry is one wheel's: wheel_rail_elastic)
//   whole_wheel       (optional) the instance carries its wheel's whole contact
//                     (vertical and lateral): the assembler refuses, at key `a`,
//                     another connector with metric_role wheel_load on the same
//                     wheelset and rail, or with axle_lateral on the same wheelset
//   reads_rate        the law reads the coordinates' rates (the assembler evaluates them)
//   reads_position    the law reads the coordinates themselves (default true)
//   uses_rail         row 0 is measured against the rail input (d = z_rail + x)
//   uses_lateral_rail the law reads its axle's lateral rail input (LawInput::
//                     rail_y, rail_yd: the wheelset creep laws, track_relative.hpp);
//                     a law may have both (ConnectorBatch::rail, lateral_rail)
//   reads_wheel_loads(mode) (optional, default false) the instance of this mode
//                     reads its wheels' vertical loads (LawInput::load): the
//                     row-0 forces of the two connectors with metric_role
//                     wheel_load on its body a, left and right rail (the
//                     pairing of core/assembler/wheel_forces.cpp), whose type
//                     must come before the law's in connector_list.hpp (the
//                     kernels evaluate the types in that order); the
//                     assembler refuses an instance without both
//   memory_slots      0, or 1 for a friction memory (Data::slip)
//   keys              the schema keys in the order the law reads them, p[0..]
//   stored            doubles per instance: keys, then derived values (derive())
//   tabulate(p, values) (optional, outside the generated kernel) fills derived
//                     slots from files named by the schema's texts when the car
//                     is assembled: the profile contact law's contact tables
//                     (wheel_rail_profile.hpp); returns "" or what is wrong
//   evaluate(p, mode, in)   THE force law; the generic kernel and the generated
//                     kernel both call it (same operations, same bits)
//   lane_ready        (optional, default false) evaluate is a template over the
//                     value type T (LawInput<Rows, T>): the lane kernel calls it
//                     once for W cases on vectors. Such a law is written so that
//                     each lane does the scalar law's IEEE operations in its
//                     order: branches on values are selects (c ? a : b, both
//                     sides computed, each lane's mask picking), |x| is
//                     law_fabs; mode is one instance's constant, an ordinary
//                     if. A law that is not lane ready is called once per lane.
//   tangent(p, mode, row)   the steepest stiffness and damping (stable step)
//   describe(p, mode, row, rest, X, w)  (optional, outside the generated kernel)
//                     the describing function at relative amplitude X [m] about
//                     the rows' rest coordinates, frequency w (describing_function.hpp):
//                     modes and frequency-response --amplitude; a law without one
//                     is linearised about rest (its tangent) and said so
//   schema()          the parameter schema (outside the generated kernel only)
// and, where the base's default does not fit: mode(words) (a choice such as
// law = listing|continuous as a small int), derive(p), gated / rest_gap /
// pin_edge (static equilibrium), open(p) (linearisation with the element open),
// the friction-memory hooks, linearisation_note, metric_role, report_group and
// default_channel.
//
// This header and the law headers are also compiled into every generated
// kernel (core/kernel/kernel_codegen.cpp), where RAILCAR_GENERATED_KERNEL is
// defined: everything a kernel does not need (schemas, std::string) sits
// behind #ifndef RAILCAR_GENERATED_KERNEL, and the rest uses only <cmath>.
#pragma once

#include <cmath>

namespace railcar {

/// The axis of one row of a several-row law at its point: displacement along
/// +z, +y or +x [m], or the relative roll about +x or yaw about +z [rad] (d =
/// roll_b - roll_a, yaw_b - yaw_a; its force is a moment [N m]). A one-row
/// law's axis is its `direction`, unless the law declares row_axes (a yaw or
/// longitudinal friction law, which has no `direction` key).
enum class RowAxis : int { vertical = 0, lateral = 1, roll = 2, yaw = 3, longitudinal = 4 };

/// A law's inputs for one instance: each row's coordinate d and rate (0 for a
/// law that reads no rate), and the committed memory (0 without one). T: the
/// value type, one case's double or, in a lane kernel, a vector of W cases'
/// (a lane-ready law, lane_ready below). A law with uses_lateral_rail also
/// gets its axle's rails' lateral positions [m] and rates [m/s], right then
/// left (core/rail/rail_input.hpp); 0 for every other law and for a car whose
/// rails have no lateral channels.
template <int Rows, class T = double>
struct LawInput {
  T x[Rows];
  T v[Rows];
  T memory;
  T rail_y[2] = {};
  T rail_yd[2] = {};
  /// A law that reads its wheels' loads (reads_wheel_loads(mode) below): the
  /// vertical force [N] of each wheel's wheel_load contact on the law's own
  /// body (its row 0, evaluated before it in the same step), left then right;
  /// 0 for every other law.
  T load[2] = {};
  /// A run on track geometry (core/run/curved_track.hpp, docs/curving.md
  /// "Dynamic curving"), the track under the axle in the frame that follows
  /// the car: the frame's curvature k_f [1/m] (its yaw rate over V), the track
  /// centre line's offset r [m], heading h [rad] and offset rate r' [m/s].
  /// Zero (the kernels' default) everywhere else.
  T curve[4] = {};
};

/// A law's outputs: each row's force (+F on body a, -F on body b), and for a
/// law with memory its new memory (numerics memory) or its rate (integrated memory).
template <int Rows, class T = double>
struct LawOutput {
  T f[Rows];
  T memory{};  // +0.0
  T memory_rate{};
};

/// |x| of a law's value: std::fabs for a double; for a lane vector each
/// lane's sign bit cleared, which is what fabs does (NaN and -0.0 included),
/// so every lane gets the scalar call's bits.
inline double law_fabs(double x) { return std::fabs(x); }
template <class T>
inline T law_fabs(T x) {
  using Bits = decltype(x < x);  // the signed integer vector of T's lanes
  Bits b;
  __builtin_memcpy(&b, &x, sizeof b);
  b &= 0x7fffffffffffffffLL;
  __builtin_memcpy(&x, &b, sizeof x);
  return x;
}

/// Tangent stiffness and damping of one row where the law is steepest.
struct LawTangent {
  double stiffness = 0.0;
  double damping = 0.0;
};

/// A gap element's state at rest (static equilibrium's report): the distance to
/// its edge (> 0: open by that much) and whether it is in contact.
struct LawGap {
  bool gap_element = false;
  double clearance = 0.0;
  bool in_contact = false;
};

/// How a clearance element pushes once its gap is closed. The TERM listing uses
/// K*delta (the whole relative displacement, so the force jumps from 0 to K*gap
/// on touching: a sidebearer jumps to ~4 MN); the continuous law K*(delta - gap)
/// is the Modelica ElastoGap statement. Chosen per connector by `law`.
enum class ClearanceLaw : int { listing = 0, continuous = 1 };

/// How a friction memory evolves (choice `memory`): as the numerics says
/// (listing: overwritten at every evaluation; exact: once per accepted step), or
/// integrated with the state by the integrator (corrected physics, docs/model.md).
enum class SliderMemory : int { numerics = 0, integrated = 1 };

/// How the linearisation (core/analysis/modes.cpp) is asked to treat friction and
/// damping, so that a law can say in `railcar modes` what it became.
struct LinearisationChoice {
  bool friction_sliding = true;  // false: --friction locked
  bool damping = true;           // false: --undamped
  double amplitude = 0.0;        // > 0: --amplitude [m], describing functions (describe()) instead of about rest
};

/// What the run metrics (core/run/run_metrics.cpp, docs/cli.md "metrics") read
/// from a law's row 0, one role per law:
/// - wheel_load: the wheel/rail force, its extremes over the wheel's static
///   load, lift while it is not compressive (eq. 3.4.25);
/// - contact_time: a contact whose time in contact (F > 0) and peak force count
///   (the sidebearers, eq. 3.4.19);
/// - plate_lift: a plate whose edge, unloaded (F = 0 exactly), opens by -d
///   (the centreplate's edges, eqs. 3.4.13-3.4.18);
/// - suspension_travel: a spring whose vertical travel from rest is the
///   suspension travel (the nests);
/// - bottoming: a stop that, acting vertically (F != 0), is bottoming;
/// - axle_lateral: a wheelset's lateral wheel/rail law whose row 0 is the net
///   lateral force of the rails on the axle (the creep laws): its extremes.
enum class MetricRole : int { none, wheel_load, contact_time, plate_lift, suspension_travel, bottoming, axle_lateral };

/// The group a law's rows are reported under by the static equilibrium and
/// `railcar describe` (and the words of docs/metrics.md), one per law:
/// - wheel_rail_contact: a wheel on its rail, whose loads are the wheel and
///   axle loads at rest;
/// - centreplate: a bolster's plate, its load, d and clearance listed with the
///   sidebearers; a row that is not a gap element (the plate's lateral row) is
///   in contact while it carries force;
/// - sidebearer: a contact between carbody and bolster off the centre line
///   (a roller sidebearer, a constant-contact one, a pad), listed with the plates.
/// none: reported only in the list of every connector.
enum class ReportGroup : int { none, wheel_rail_contact, centreplate, sidebearer };

/// Defaults of every hook; a law overrides what applies to it.
template <int Rows>
struct ConnectorLawBase {
  static constexpr int rows = Rows;
  static constexpr bool reads_position = true;
  static constexpr bool reads_rate = false;
  static constexpr bool uses_rail = false;
  static constexpr bool uses_lateral_rail = false;
  static constexpr int memory_slots = 0;
  /// Where in p[] the law reads the running speed V (a derived slot, written by
  /// set_running_speed, core/assembler/model.hpp); -1: the law does not read it.
  static constexpr int speed_slot = -1;
  /// evaluate is generic over the value type (the lane kernel's vectors); see the top.
  static constexpr bool lane_ready = false;
  /// History channels written by default (`railcar run` without --channels).
  static constexpr bool default_channel = false;
  /// A gap element or contact: static equilibrium watches its gate (row 0's
  /// force != 0) and the linearisation leaves it out where it is open at rest.
  static constexpr bool gated = false;
  /// What the run metrics read from the law (none: nothing).
  static constexpr MetricRole metric_role = MetricRole::none;
  /// How the reports group the law's rows (none: only in the list of every connector).
  static constexpr ReportGroup report_group = ReportGroup::none;
  /// How the linearisation treats the law, said in `railcar modes` and
  /// `frequency-response` (nullptr: nothing to say).
  static const char* linearisation_note(const LinearisationChoice&) { return nullptr; }

  static void derive(double*) {}
  static LawGap rest_gap(const double*, int, int, double, double) { return {}; }
  /// The edge d at which a K*delta law jumps, to pin it there (static
  /// equilibrium); NaN where the law has no jump.
  static double pin_edge(const double*, int, double) { return NAN; }
  /// Parameters that make the element exert nothing (open), for the linearisation.
  static void open(double*) {}
  /// A memory that is integrated with the state (its rate in LawOutput::memory_rate).
  static bool integrated(int) { return false; }
  /// The law reads its wheels' loads in this mode (LawInput::load; see the top).
  static bool reads_wheel_loads(int) { return false; }
};

/// Hooks shared by the friction laws with a slip memory s: p[0] is the friction
/// spring K_F, the force K_F (d + s), the breakaway capacity(p, d) as the law
/// says. The analyses hold a friction element at a chosen force through these;
/// a friction law also defines capacity, hold (never break away) and project_memory.
struct FrictionLawBase : ConnectorLawBase<1> {
  static constexpr int memory_slots = 1;
  static constexpr bool reads_rate = true;
  static const char* linearisation_note(const LinearisationChoice& c) {
    if (c.amplitude > 0.0)
      return "friction by its describing function at the amplitude (Heller slider: stuck below the yield travel "
             "F_C/K_F; above it, memory = numerics slides as Coulomb friction, damping 4 F_C/(pi w X), and "
             "memory = integrated runs a stick-slip loop, stiffness K_F/pi (beta - sin beta cos beta) and damping "
             "4 F_C (X - x_y)/(pi w X^2); --friction does not apply)";
    return c.friction_sliding
               ? "friction sliding (the default): each wedge carries its rest force as a constant, no stiffness and no "
                 "damping, so the spring nests act; --friction locked freezes the wedges on their K_F springs instead"
               : "friction locked: each wedge stays stuck, its slider spring K_F in parallel with the nest, which it "
                 "hides; the default --friction sliding lets the nests act";
  }
  /// The memory s that gives force F at d: K_F (d + s) = F (s = -d exactly for F = 0).
  static double memory_for_force(const double* p, double d, double F) { return F == 0.0 ? -d : F / p[0] - d; }
  /// The force of memory s at d (0 exactly where s = -d).
  static double force_of_memory(const double* p, double d, double s) { return s == -d ? 0.0 : p[0] * (d + s); }
  static bool integrated(int mode) { return mode == static_cast<int>(SliderMemory::integrated); }
};

}  // namespace railcar

#ifndef RAILCAR_GENERATED_KERNEL
#include <map>
#include <string>
#include <vector>

#include "components/connectors/describing_function.hpp"
#include "components/schema/parameter_spec.hpp"
#include "components/schema/physical_bounds.hpp"

namespace railcar {
/// One wheelset's two wheels as its lateral wheel/rail law sees them at one
/// state (a law's `wheels` hook; the derailment quotients, docs/metrics.md
/// "Derailment quotients"). Index 0 is the left wheel, 1 the right.
struct WheelPairForces {
  double lateral[2];        // [N] lateral force of the rail on each wheel along +y (creep and normal force)
  double vertical[2];       // [N] the law's own vertical load on each wheel (the normal force's vertical part)
  double contact_angle[2];  // [rad] each contact's angle from the track vertical, flange-ward positive; NaN if unknown
  double flange_angle;      // [rad] the wheel's flange angle (Nadal's delta); NaN where the law has no flange
  double friction;          // mu, the law's wheel/rail friction coefficient
  /// The wheel stands past the law's contact table (the profile law beyond
  /// +-table_half_width, where its columns are end values: docs/lateral.md):
  /// its flange has climbed past what the table covers, a wheel climb. A law
  /// with a table also declares `beyond_table(p, mode, in, out)`, these two
  /// flags alone from the same placement, without the forces: the run asks it
  /// at every step (docs/metrics.md "Wheel climb").
  bool beyond_table[2] = {false, false};
  /// [N] the part of `vertical` that is the creep force's vertical part (the
  /// lateral creep force in the contact plane, contact_plane.hpp), which a
  /// law without a vertical row does not apply: the quotients add it to a
  /// vertical contact's load where they read V from one (wheel_forces.cpp).
  double creep_vertical[2] = {0.0, 0.0};
};

/// One wheel as a law that carries it whole, one instance per wheel
/// (whole_wheel, four rows vertical, lateral, roll, yaw: wheel_rail_elastic),
/// sees it at one state: the law's `wheel_side(p, mode, in)` hook, which
/// core/assembler/wheel_forces.cpp pairs by axle (the two instances on one
/// wheelset body, left and right rail) into the wheelset's WheelPairForces, so
/// that the derailment quotients, the wheel channels and the reports read a
/// per-wheel law as they read a wheelset law. The law's
/// `wheel_beyond_table(p, mode, in)` gives `beyond_table` alone, cheaply (the
/// run asks it at every step, as WheelPairForces' beyond_table hook).
struct WheelSideForces {
  double lateral;        // [N] the rail's lateral force on the wheel along +y (track frame)
  double vertical;       // [N] its vertical force
  double contact_angle;  // [rad] of its contact carrying the most normal load, flange-ward positive; NaN: none
  double flange_angle;   // [rad] the wheel's flange angle (Nadal's delta); NaN where the law has no flange
  double friction;       // mu
  bool beyond_table = false;  // past the law's contact table on its flange's side (WheelPairForces)
};

/// The `law` choice of the clearance elements (first word: the default).
inline const std::map<std::string, std::vector<std::string>>& clearance_law_choice() {
  static const std::map<std::string, std::vector<std::string>> c = {{"law", {"continuous", "listing"}}};
  return c;
}
inline int clearance_law_mode(const std::map<std::string, std::string>& words) {
  const auto it = words.find("law");
  return static_cast<int>(it != words.end() && it->second == "listing" ? ClearanceLaw::listing
                                                                       : ClearanceLaw::continuous);
}
inline int slider_memory_mode(const std::map<std::string, std::string>& words) {
  const auto it = words.find("memory");
  return static_cast<int>(it != words.end() && it->second == "integrated" ? SliderMemory::integrated
                                                                          : SliderMemory::numerics);
}
}  // namespace railcar
#endif
