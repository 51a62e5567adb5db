// railcar frequency-response ASSEMBLY.toml [--from Hz] [--to Hz] [--points N]
//                             [--friction locked|sliding] [--numerics listing|exact]
// The carbody roll per crosslevel and bounce per vertical rail input of the
// linear model about rest, and the rock-and-roll critical speed from the roll
// mode (core/analysis/frequency_response.hpp). args are the words after the
// command name (core/app/analysis_commands.cpp wires it). Exit codes as modes:
// 0 done, 2 bad arguments or a load/assembly error, 3 no static equilibrium.
#pragma once

#include <string>
#include <vector>

namespace railcar {

int frequency_response_command(const std::vector<std::string>& args);

}  // namespace railcar
