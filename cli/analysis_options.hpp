// What the linear-analysis subcommands (equilibrium, modes, frequency-response)
// share: the car and its overrides, the numerics and friction choices, and
// --amplitude. Each subcommand's callback turns its options back into the
// argument list of its *_command function (cli/equilibrium_command.hpp, cli/modes_command.hpp,
// cli/frequency_response_command.hpp), which tests call directly.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace railcar {

/// equilibrium and modes.
struct AnalysisOptions {
  std::string file, numerics, friction;
  std::vector<std::string> sets, unsets;
  bool undamped = false;
  double amplitude = 0;
};

/// The argument list of modes_command / equilibrium_command for `o`.
std::vector<std::string> words(const AnalysisOptions& o);

/// ASSEMBLY.toml, --numerics, --set and --unset, as every analysis subcommand reads them.
void add_car_options(CLI::App* cmd, std::string& file, std::string& numerics, std::vector<std::string>& sets,
                     std::vector<std::string>& unsets);

/// --friction sliding|locked (modes, frequency-response).
CLI::Option* add_friction_option(CLI::App* cmd, std::string& friction);

/// --amplitude (modes, frequency-response), excluding --friction.
void add_amplitude_option(CLI::App* cmd, double& amplitude, CLI::Option* friction);

}  // namespace railcar
