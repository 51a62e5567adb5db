// The track generators whose track repeats: what periodic responses and the
// stepped speed sweep need (core/studies/periodic_track.cpp,
// core/studies/periodic/car_period_map.cpp; docs/periodic.md). A plugin's
// manifest cannot say it (the versioned plugin ABI, include/railcar/plugin.hpp,
// has no such field, and it stays unchanged), so the host declares it here,
// in one table keyed by the generator's registered name; no caller tests a
// generator by its name.
#pragma once

#include <string>
#include <vector>

namespace railcar {

/// Whether `[rail] generator = NAME` makes a periodic track (its period given by its parameters).
bool periodic_generator(const std::string& name);

/// The periodic generators' names, in the table's order (for messages).
const std::vector<std::string>& periodic_generator_names();

/// "--track harmonic" (each periodic generator as its option, joined by " or "), for messages.
std::string periodic_track_options();

}  // namespace railcar
