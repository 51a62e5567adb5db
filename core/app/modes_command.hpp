// railcar modes ASSEMBLY.toml [--friction locked|sliding] [--numerics listing|exact] [--undamped]
// railcar equilibrium ASSEMBLY.toml [--numerics listing|exact]
// The static equilibrium on level track and the linear modes about it
// (core/analysis/, docs/model.md "Static equilibrium and modes"). args are the
// words after the command name. Exit codes: 0 done, 1 load/assembly error or no
// equilibrium, 2 bad arguments.
#pragma once

#include <string>
#include <vector>

namespace railcar {

int modes_command(const std::vector<std::string>& args);
int equilibrium_command(const std::vector<std::string>& args);

}  // namespace railcar
