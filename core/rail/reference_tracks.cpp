#include "core/rail/reference_tracks.hpp"

#include <stdexcept>

#include "core/plugins/plugin_registry.hpp"
#include "core/rail/overlaid_rail.hpp"
#include "core/rail/profile_rail.hpp"
#include "core/rail/ramp_in_rail.hpp"
#include "core/util/comma_list.hpp"

namespace railcar {

namespace {

/// The built-in rail `rail.type` from the rail registry, made for the run:
/// the one way from a type's name to its rail input (core/plugins/builtin_rail.hpp).
std::unique_ptr<RailInput> builtin_rail_input(const RailSpec& rail, const Model& m, RailRun run) {
  const BuiltinRail* builtin = plugin_registry().find_rail(rail.type);
  if (!builtin)
    throw std::invalid_argument("rail type '" + rail.type + "' is not one of " + comma_list(plugin_registry().rail_names()));
  if (builtin->needs_axles && m.axle_x.empty())
    throw std::invalid_argument("rail type '" + rail.type + "' needs at least one axle (a wheel_rail_contact), the car has none");
  run.axle_x = m.axle_x;
  run.rail_channels = m.rail_channels;
  run.start_distance = start_distance(rail, m.axle_x);
  return builtin->make(rail, run);
}

}  // namespace

std::unique_ptr<RailInput> make_rail_input(const RailSpec& rail, const Model& m, double speed, double step) {
  RailRun run;  // the duration is not known here (no built-in rail reads it)
  run.speed = speed;
  run.step = step;
  return builtin_rail_input(rail, m, run);
}

double ramp_in_distance(const AssemblySpec& spec, std::optional<double> ramp_in) {
  if (ramp_in) return *ramp_in;
  return spec.solver.start == "rest" ? kDefaultRampIn_m : 0.0;
}

std::unique_ptr<RailInput> make_rail_input(const AssemblySpec& spec, const Model& m, std::optional<double> ramp_in) {
  std::unique_ptr<RailInput> rail;
  if (spec.rail.generator.empty()) {
    RailRun run;
    run.speed = spec.solver.speed;
    run.step = spec.solver.step;
    run.duration = spec.solver.duration;
    rail = builtin_rail_input(spec.rail, m, run);
  } else {
    rail = make_generator_rail(spec.rail, spec.solver, m.axle_x);
  }
  rail = with_overlays(std::move(rail), spec.rail, spec.solver, m.axle_x);
  return with_ramp_in(std::move(rail), m.rail_channels, spec.solver.speed, ramp_in_distance(spec, ramp_in));
}

}  // namespace railcar
