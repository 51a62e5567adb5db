// railcar modes ASSEMBLY.toml [--friction locked|sliding] [--numerics listing|exact] [--undamped]
// railcar equilibrium ASSEMBLY.toml [--numerics listing|exact]
// The static equilibrium on level track and the linear modes about it
// (core/analysis/, docs/model.md "Static equilibrium and modes"). args are the
// words after the command name. Exit codes (docs/cli.md): 0 done, 2 bad arguments or a
// load/assembly error, 3 no equilibrium, 1 an internal error.
#pragma once

#include <string>
#include <vector>

namespace railcar {

int modes_command(const std::vector<std::string>& args);
int equilibrium_command(const std::vector<std::string>& args);

}  // namespace railcar
