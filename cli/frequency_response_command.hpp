// railcar frequency-response ASSEMBLY.toml [--from Hz] [--to Hz] [--points N]
//                             [--speed V] [--input travelling|common]
//                             [--friction sliding|locked | --amplitude X] [--numerics listing|exact]
// The carbody roll per crosslevel and bounce per vertical rail input of the
// linear model about rest (or, with --amplitude, of the describing functions at X), travelling at V (default the file's [solver] speed)
// or common to all axles, the roll per staggered joints, and the rock-and-roll
// critical speed from the roll mode and from the response (core/analysis/frequency_response.hpp). args are the words after the
// command name (cli/modes_subcommand.cpp wires it). Exit codes as modes:
// 0 done, 2 bad arguments or a load/assembly error, 3 no static equilibrium.
#pragma once

#include <string>
#include <vector>

namespace railcar {

int frequency_response_command(const std::vector<std::string>& args);

}  // namespace railcar
