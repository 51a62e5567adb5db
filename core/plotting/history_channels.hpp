// The columns history.csv can hold (docs/cli.md): every state (DOF positions
// `<dof>` and rates `<dof>.rate`), every acceleration `<dof>.acc`, the response
// of every body point `point.<body>.<point>.<vertical|lateral>[.rate|.acc]`
// (Model::points), the rail inputs `rail.<axle>.<right|left>`
// (axles numbered from the front, 1-based), and every connector force
// `force.<connector>` (a centreplate has `.vertical` and `.lateral` rows; plugin
// connectors too). Forces are the step's last evaluation, as the listing printed
// them, with the sign rule of docs/assembly-format.md (+F on body a).
// Accelerations are the state derivative at the output step's state
// (core/run/acceleration.hpp: the k1 of the next RK4 step), computed only when
// a chosen channel needs them. On a car with lateral wheel/rail laws, each
// wheel's lateral and vertical force `wheel.<law>.<left|right>.<lateral|vertical>`
// (core/assembler/wheel_forces.hpp, docs/metrics.md "Derailment quotients"),
// its contact angle `wheel.<law>.<side>.contact_angle`, and each wheelset's
// `wheelset.<law>.<lateral|yaw|angle_of_attack>` against the track under it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/assembler/model.hpp"
#include "core/output/json_text.hpp"

namespace railcar {

/// A wheel's L or V channel: a copy of its law's parameters and coordinate
/// terms (core/assembler/wheel_forces.hpp law_wheels), so that the channel may outlive the Model.
/// A per-wheel law (wheel_side: wheel_rail_elastic): the channel's wheel's own
/// instance, its four rows, and for the wheelset's place its lateral and yaw rows.
struct WheelChannel {
  int law_type = 0, mode = 0;
  std::vector<double> params;
  std::vector<int> dof[4];       // each row's coordinate terms: d = sum coeff q[dof] (a wheelset law: rows 0, 1)
  std::vector<double> coeff[4];
  bool per_wheel = false;     // the law carries this wheel alone (its four rows; wheel_side)
  int place_rows[2] = {0, 1};  // the rows that place the wheelset (lateral, yaw): track_relative's input
  int vertical_rail = -1;     // a per-wheel law's row-0 rail channel (uses_rail), -1 none
  int side = 0;               // 0 left, 1 right
  bool vertical = false;      // V rather than L
  int contact_type = -1, contact_offset = 0;  // the wheel's wheel_load contact's force, -1: the law's own load
  int rail = -1;  // the axle's right lateral rail channel in Data::rail_y (the law's uses_lateral_rail), -1 none
  std::vector<int> loads;  // the law's wheel-load sources (ConnectorBatch::loads), empty if it reads none
  /// What the channel gives: the wheel's L or V (by `vertical`), its contact
  /// angle [rad], or the wheelset's place against the track under its axle
  /// (after the rails' lateral channels and a run's curve, as the law reads it):
  /// its lateral position [m, + left], its yaw [rad, + about +z] and its
  /// angle of attack [rad]: the yaw, positive when the front points to the
  /// outside of the curve the car is on (to the right on tangent track).
  enum class Quantity { force, contact_angle, wheel_climb, position, yaw, angle_of_attack } quantity = Quantity::force;
  double value(const std::vector<double>& y, const Data& d) const;
};

struct HistoryChannel {
  enum class Source { state, acceleration, point, rail, force, plugin_force, wheel };
  std::string name, unit;
  Source source = Source::state;
  int type = 0;   // force: the ConnectorType batch; point: 0 vertical, 1 lateral
  int index = 0;  // into y, the DOFs (acceleration), Model::points, Data::rail_z, Data::force[type] or Data::plugin_force
  int order = 0;  // point: 0 displacement, 1 velocity, 2 acceleration
  BodyPoint point{};  // point: a copy of the Model's (a channel may outlive a Model copy)
  std::shared_ptr<const WheelChannel> wheel{};  // wheel: its law and contact
  /// ydot: the state derivative at y (AccelerationProbe), needed by
  /// acceleration and point-acceleration channels only (else may be null).
  double value(const std::vector<double>& y, const Data& d, const double* ydot = nullptr) const;
  bool needs_acceleration() const { return source == Source::acceleration || (source == Source::point && order == 2); }
};

/// True if some channel needs the state derivative.
bool needs_acceleration(const std::vector<HistoryChannel>& channels);

/// Every channel of the model, in the order above.
std::vector<HistoryChannel> all_history_channels(const Model& m);

/// The default columns (those history.csv had before --channels): the states,
/// then the wheel/rail contact forces, then the sidebearer forces.
std::vector<HistoryChannel> default_history_channels(const Model& m);

/// The channels matching any of the glob patterns (`*`, `?`, `[...]`), in model
/// order; each pattern against the whole name, `*` crossing dots, whatever the
/// channel's kind (so `wheelset.*` also gives a body named "wheelset"'s states: docs/cli.md); empty `patterns` gives the defaults. Throws BadInput naming a pattern
/// that matches nothing (a typo would otherwise drop a column silently).
std::vector<HistoryChannel> select_history_channels(const Model& m, const std::vector<std::string>& patterns);

/// summary.json's `plot_channels` (docs/cli.md): which of the written channels
/// each default figure of `railcar plot` draws, from the Model's declarations,
/// not the channels' names: "carbody_roll" and "carbody_vertical" (the state of the
/// car's one body of role "carbody" declared a rotation about x, a translation along z),
/// "wheel_rail_contact" (the forces of the laws declaring that report group,
/// by truck: {"lead": [...], ...}, "" for a wheel of no truck) and "sidebearer"
/// (the forces of the laws declaring that group). Made once, where the
/// channels are chosen, so a plot needs only the output folder.
Json plot_channels(const Model& m, const std::vector<HistoryChannel>& written);

/// The truck of a connector from the rest of its name after its own word: the
/// `_<truck>` suffix the truck expansion appends after the position words
/// (docs/assembly-format.md): "_front_right_lead" -> "lead"; "" if none. The
/// Model keeps no truck of its own, so this one rule names it (plot_channels,
/// and plot's fallback for folders without plot_channels).
std::string truck_suffix(const std::string& rest_of_name);

}  // namespace railcar
