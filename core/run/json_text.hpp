// JSON for the run's output files (summary.json, metrics.json, sweep.json) and
// what railcar reads back (`railcar rerun`): nlohmann-json (Debian
// nlohmann-json3-dev), objects as nlohmann::ordered_json so that keys keep
// their insertion order and outputs diff well. json_string and json_number are
// the literals of the writers that lay their text out by hand (one escaping
// rule and one number format for all of them), through the same library.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace railcar {

/// A JSON object or value whose keys stay in insertion order.
using Json = nlohmann::ordered_json;

/// `v` as compact JSON text (no spaces); bytes that are not UTF-8 are written
/// as U+FFFD (a path in another encoding must not make the output invalid).
std::string json_text(const Json& v);

/// A JSON string literal: quotes, backslashes and control characters escaped.
std::string json_string(const std::string& s);

/// A JSON number, the shortest text that reads back as the same double
/// (nlohmann's Grisu2); null for NaN and infinities, which JSON cannot write.
std::string json_number(double v);

/// `v` as a Json value: a number, null if not finite.
Json json_value(double v);

}  // namespace railcar
