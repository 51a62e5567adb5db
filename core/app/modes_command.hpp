// railcar modes ASSEMBLY.toml [--friction sliding|locked] [--numerics listing|exact] [--undamped]
// railcar equilibrium ASSEMBLY.toml [--numerics listing|exact]
// The static equilibrium on level track and the linear modes about it
// (core/analysis/, docs/model.md "Static equilibrium and modes"). args are the
// words after the command name. Exit codes (docs/cli.md): 0 done, 2 bad arguments or a
// load/assembly error, 3 no equilibrium, 1 an internal error.
#pragma once

#include <string>
#include <vector>

#include "core/analysis/modes.hpp"

namespace railcar {

/// The lines that say how friction and the Stucki dampers were linearised
/// (printed by modes and frequency-response above their tables).
std::string linearisation_header(const Model& m, const ModalOptions& o);

int modes_command(const std::vector<std::string>& args);
int equilibrium_command(const std::vector<std::string>& args);

}  // namespace railcar
