// JSON literals for the run's output files (summary.json, metrics.json,
// sweep.json): one escaping rule and one number format for all of them.
#pragma once

#include <string>

namespace railcar {

/// A JSON string literal: quotes and backslashes escaped, a newline as \n,
/// other control characters as \u00XX.
std::string json_string(const std::string& s);

/// A JSON number, %.17g (every double round-trips exactly); null for NaN and
/// infinities, which JSON cannot write.
std::string json_number(double v);

}  // namespace railcar
