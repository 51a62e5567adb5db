// The run's rail input: the built-in rail `[rail] type` names or the plugin
// generator `[rail] generator` names, both found in the one rail registry
// (core/plugins/plugin_registry.hpp; the built-in rails themselves are in
// core/plugins/builtin_rails.cpp: level rails, and the listing's random track and
// Section 5.1 harmonic input, bit for bit the reference port's on the
// listing's four axles), with the overlays and the ramp-in on top.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/assembler/model.hpp"
#include "core/rail/rail_input.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {

/// The built-in rail input named by rail.type for this model, at this speed and
/// step (a generator's rail needs the whole solver: the overload below); throws
/// std::invalid_argument (naming the problem) for a type the registry does not
/// have or a layout that cannot carry it.
std::unique_ptr<RailInput> make_rail_input(const RailSpec& rail, const Model& m, double speed, double step);

/// The track ramp-in [m]: `ramp_in` if given (`--ramp-in`), else 0 for a run
/// that starts from the file's [initial_state] (the listing's start: TERM had
/// no ramp, and the faithful runs reproduce it to round-off), kDefaultRampIn_m
/// for one that starts at rest, so that its level-track rest is the rest on
/// the track as it is at t = 0 (docs/track-inputs.md).
constexpr double kDefaultRampIn_m = 10.0;
double ramp_in_distance(const AssemblySpec& spec, std::optional<double> ramp_in = std::nullopt);

/// The run's rail input: a plugin track generator if spec.rail.generator is set
/// (core/rail/profile_rail.hpp, with the solver's speed, step, duration and
/// numerics), otherwise the built-in `type` above; faded in over
/// ramp_in_distance(spec, ramp_in) (core/rail/ramp_in_rail.hpp).
std::unique_ptr<RailInput> make_rail_input(const AssemblySpec& spec, const Model& m,
                                           std::optional<double> ramp_in = std::nullopt);

}  // namespace railcar
