// railcar equilibrium ASSEMBLY.toml [--numerics listing|exact] [--set PATH=VALUE]... [--unset PATH]...
// The static equilibrium on level track (core/analysis/static_equilibrium.hpp,
// docs/model.md "Static equilibrium and modes"). args are the words after the
// command name. Exit codes (docs/cli.md): 0 found, 2 bad arguments or a
// load/assembly error, 3 no equilibrium, 1 an internal error.
#pragma once

#include <string>
#include <vector>

namespace railcar {

int equilibrium_command(const std::vector<std::string>& args);

}  // namespace railcar
