// Where a run starts (`[solver] start`, docs/assembly-format.md): at the file's
// [initial_state] (the listing's Y0, zero slider memories: how TERM starts) or
// at rest, the static equilibrium on level track found from the assembly alone
// (static_equilibrium.hpp), with the slider memories that give the rest
// friction forces, so that a car started at rest on flat track stays there.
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
RestStart rest_initial_state(const Model& m);

/// The Model to integrate: `m` itself for start = "initial_state"; for "rest",
/// a copy whose q0 and slip0 are rest_initial_state(m). Throws
/// std::invalid_argument for another word, std::runtime_error without a rest.
Model model_at_start(const Model& m, const std::string& start);

}  // namespace railcar
