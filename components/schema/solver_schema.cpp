#include "components/schema/solver_schema.hpp"

namespace railcar {

const ComponentSchema& solver_schema() {
  // Bounds (docs/robustness.md): a step above 1 s or a run longer than a day
  // is a typo, not a simulation of a car; 200 m/s is well above any freight
  // train; gravity between 0 and 100 m/s^2 covers every planet of interest.
  static const ComponentSchema s{
      "solver",
      ComponentKind::track_generator,  // not a component: only its parameters are used
      "Run settings of `[solver]` (the command line's --dt, --duration, --speed override them).",
      {with_default("gravity", "m/s^2", 9.80665, 1e-6, 100.0, "g (the listing's GRAV is 9.8055)"),
       with_default("step", "s", 1e-4, 1e-9, 1.0, "RK4 step h (listing H)"),
       with_default("duration", "s", 5.0, 1e-9, 86400.0, "simulated time (listing XT)"),
       with_default("speed", "m/s", 7.0, 1e-6, 200.0, "car speed V (listing VEL)")},
      ConnectorAxes::vertical_or_lateral,
      // start: where `railcar run` starts (core/analysis/rest_start.hpp); when
      // the key is absent the loader picks initial_state if the file has one, else rest.
      {{"numerics", {"exact", "listing"}}, {"start", {"rest", "initial_state"}}}};
  return s;
}

}  // namespace railcar
