// railcar modes ASSEMBLY.toml [--friction sliding|locked | --amplitude X] [--numerics listing|exact] [--undamped]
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

/// The line that names what the figures below are linear about (linearised_about),
/// and, about rest, what that leaves out and that --amplitude adds it.
std::string linearisation_point(const Model& m, const ModalResult& r);

/// --amplitude X [m] (modes, frequency-response): the relative displacement
/// amplitude across each friction and gap connector. 1 um to 0.1 m: below, the
/// stiff friction springs' yield travel (F_C / K_F ~ 10-50 um) is not resolved
/// anyway; above, no suspension element travels that far.
inline constexpr double kMinAmplitude = 1e-6, kMaxAmplitude = 0.1;
inline constexpr const char* kAmplitudeExpected =
    "--amplitude: expected a number in [1e-06, 0.1] m (the relative displacement amplitude across each friction "
    "and gap connector)";
/// The value of --amplitude's text, NaN if it is not a number within the bounds.
double amplitude_value(const std::string& text);

int modes_command(const std::vector<std::string>& args);
int equilibrium_command(const std::vector<std::string>& args);

}  // namespace railcar
