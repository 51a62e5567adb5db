// Each wheel's lateral and vertical force (L and V) of a car with lateral
// wheel/rail laws, read at one evaluated state (docs/metrics.md, "Derailment
// quotients"): the run's derailment quotients and a quasi-static solver's
// report both call wheelset_forces on a state and the Data its evaluation filled.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/assembler/lateral_law_input.hpp"
#include "core/assembler/metric_sources.hpp"

namespace railcar {

/// A wheelset's wheel/rail law and the vertical contacts (role wheel_load) of
/// its two wheels: those on the same body, the left wheel on an odd rail
/// channel, the right on an even one. The law is either the wheelset's lateral
/// law (role axle_lateral, with a `wheels` hook: wheel_rail_profile,
/// wheel_rail_creep) or, for a law that carries one wheel whole (a
/// `wheel_side` hook: wheel_rail_elastic), its two instances on that body,
/// paired here by the same rule as the contacts (and themselves the contacts).
struct WheelsetSource {
  MetricSource law;           // the wheelset law (per_wheel: the left wheel's instance)
  bool per_wheel = false;     // the law carries one wheel (wheel[0] left, wheel[1] right)
  MetricSource wheel[2];
  int contact[2] = {-1, -1};  // left, right: index into metric_sources(m, wheel_load); -1: none
  std::string body;           // the wheelset body
  std::string name;           // its name in the reports: the wheelset law's, or (per_wheel) the body's
};

/// Every lateral wheel/rail law with a `wheels` hook, in metric_sources order,
/// then every wheelset whose two wheels have a per-wheel law with a
/// `wheel_side` hook, in the order of its first wheel in metric_sources.
std::vector<WheelsetSource> wheelset_sources(const Model& m);

/// Fills ConnectorBatch::load_from of every connector whose law reads its
/// wheels' loads in its mode (connector_law.hpp reads_wheel_loads): the
/// wheel_load contacts of its body's wheels as wheelset_sources pairs them.
/// Returns each connector it cannot serve (no contact on a wheel, or a contact
/// type evaluated after the law's) with what is wrong.
std::vector<std::pair<std::string, std::string>> resolve_wheel_loads(Model& m);

/// One wheelset's two wheels (0 left, 1 right) at the state of d's last evaluation.
struct WheelsetForces {
  double lateral[2];        // L [N]: the rail's lateral force on the wheel along +y (the law's wheels hook)
  double vertical[2];       // V [N]: the wheel_rail_contact's force where the wheel has one, else the law's own load
  double contact_angle[2];  // [rad], flange-ward positive; NaN where the law does not know it
  bool from_contact[2];     // V is the wheel_rail_contact's
  double flange_angle;      // [rad] NaN where the law has no flange
  double friction;          // the law's mu
  bool beyond_table[2];     // the wheel past its law's contact table on its flange's side (WheelPairForces)
};

/// The forces of w at state y = [q, qd] (the law's coordinates from y, as the
/// kernel forms them, with the lateral rail channels in d) and the vertical
/// contacts' forces that an evaluation of the model at y left in d (Data::force).
WheelsetForces wheelset_forces(const Model& m, const WheelsetSource& w, const std::vector<MetricSource>& contacts,
                               const double* y, const Data& d);

/// The wheelset's wheels at state y (its law's coordinates from y) and, where
/// d is given, d's rail channels and curve as the kernels give them; a
/// history channel evaluates it without d (the channel may outlive the run's
/// Data). A per-wheel law's two wheel_side hooks, paired.
WheelPairForces law_wheels(const Model& m, const WheelsetSource& w, const double* y, const Data* d = nullptr);

/// The wheelset's wheels at the law's zero input (every coordinate, rate and
/// rail 0): what a law states whatever the state, its flange angle and mu, and
/// its own load at rest (a wheelset law's W/2; a per-wheel law's, 0, replaced
/// by its own row 0 as the wheel's contact).
WheelPairForces wheelset_rest(const Model& m, const WheelsetSource& w);

/// A per-wheel law's instance `wheel` at state y: its four rows from y, its
/// rails and curve from d (may be null), its wheel_side hook.
WheelSideForces wheel_side_at(const Model& m, const MetricSource& wheel, const double* y, const Data* d);

/// A law's beyond_table hook, prepared once for the steps of a run (its rows'
/// terms, parameters, mode and rails looked up here, not at every step):
/// whether each wheel, left then right, stands past the law's contact table at
/// state y (its coordinates from y, d's lateral rail channels and curve as
/// law_wheels reads them), the flags of law_wheels at that state without the
/// forces. The model must outlive it.
/// A per-wheel law's two instances each ask their wheel_beyond_table hook
/// (their four rows, rails and curve as law_wheels reads them).
class BeyondTableProbe {
 public:
  BeyondTableProbe(const Model& m, const WheelsetSource& w);
  /// The law declares the hook (else operator() leaves out untouched).
  bool declared() const { return hook_ != nullptr || wheel_hook_ != nullptr; }
  void operator()(const double* y, const Data* d, bool out[2]) const {
    if (hook_ != nullptr) hook_(p_, mode_, lateral_law_input(rows_, y, nq_, d, rail_), out);
    if (wheel_hook_ == nullptr) return;
    for (int s = 0; s < 2; ++s)
      out[s] = wheel_hook_(wheels_[s].p, wheels_[s].mode,
                           law_input<4>(wheels_[s].rows, y, nq_, d, wheels_[s].vertical_rail, wheels_[s].rail));
  }
  /// The law's running speed V (its speed slot), NaN where it reads none.
  double speed() const;

 private:
  void (*hook_)(const double* p, int mode, const LawInput<2>& in, bool out[2]) = nullptr;
  bool (*wheel_hook_)(const double* p, int mode, const LawInput<4>& in) = nullptr;
  CoordinateTerms rows_[2] = {};
  struct Wheel {
    CoordinateTerms rows[4] = {};
    const double* p = nullptr;
    int mode = 0, vertical_rail = -1, rail = -1;
  };
  Wheel wheels_[2];
  const double* p_ = nullptr;
  int mode_, rail_, speed_slot_;
  size_t nq_;
};

}  // namespace railcar
