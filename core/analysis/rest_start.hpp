// Where a run starts (`[solver] start`, docs/assembly-format.md): at the file's
// [initial_state] (the listing's Y0, zero slider memories: how TERM starts) or
// at rest, the static equilibrium found from the assembly alone
// (static_equilibrium.hpp), with the slider memories that give the rest
// friction forces, so that a car started at rest on flat track stays there.
// "Rest" is the rest on the track as it is under the axles at t = 0 (issue
// #17): on level track when the track is faded in from 0 (a ramp-in, the
// default for a rest start, core/rail/ramp_in_rail.hpp), on the rail heights
// each wheel sees at t = 0 otherwise (`--ramp-in 0`: core/case/case_options.hpp
// samples the run's rail input at t = 0). The rails' rates at t = 0 (V dz/ds)
// are not part of a static rest: through the wheel dampers they act from the
// first step, as on any track entered at speed.
// The command line (`railcar run`) calls model_at_start once after assembling.
#pragma once

#include <string>
#include <vector>

#include "core/assembler/model.hpp"

namespace railcar {

/// The rest initial state: y = [q_rest, 0] (2 nq) and the slider memories
/// (Model::slip0 layout) that hold it. Throws std::runtime_error with the
/// equilibrium's status line if the car has no rest position.
struct RestStart {
  std::vector<double> y;
  std::vector<double> slip;
  std::string status;  // the equilibrium's one-line status
};
/// `rail_z`: the rail height under each wheel [m], one per rail channel (empty: level).
RestStart rest_initial_state(const Model& m, const std::vector<double>& rail_z = {});

/// The Model to integrate: `m` itself for start = "initial_state"; for "rest",
/// a copy whose q0 and slip0 are rest_initial_state(m). Throws
/// std::invalid_argument for another word, std::runtime_error without a rest.
/// `rail_z` as for rest_initial_state (ignored for "initial_state").
Model model_at_start(const Model& m, const std::string& start, const std::vector<double>& rail_z = {});

}  // namespace railcar
