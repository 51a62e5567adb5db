// JSON for the run's output files (summary.json, metrics.json, sweep.json) and
// what railcar reads back (`railcar rerun`): nlohmann-json (Debian
// nlohmann-json3-dev), objects as nlohmann::ordered_json so that keys keep
// their insertion order and outputs diff well. A result is built as a Json
// document and laid out by the functions below: compact (json_text), on one
// line with spaces (json_inline), or one member per line (json_lines); every
// number through nlohmann's text, which is exact_number's JSON form
// (core/util/exact_number.hpp), and null for a non-finite double.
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

/// `v` on one line, ", " between items and ": " after keys:
/// {"speed": 7.0, "track": "flat"}. Scalars as json_text.
std::string json_inline(const Json& v);

/// An object with one member per line, each indented by two spaces and laid
/// out by json_inline, the closing brace at the start of its line, no newline
/// after it: "{\n  \"a\": 1,\n  \"b\": [1, 2]\n}" (metrics.json).
std::string json_lines(const Json& object);

/// `v` as a Json value: a number, null if not finite.
Json json_value(double v);

}  // namespace railcar
