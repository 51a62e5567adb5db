// The one parameter-schema mechanism of railcar, public so that built-in
// components and plugins declare their parameters with the same types: every
// component type, track generator and connector law declares its parameters
// once (key, SI unit, required or default, valid range, one-line doc). The same
// declaration validates TOML and command-line input (core/loader) and generates
// docs/components.md. Part of the plugin ABI (include/railcar/plugin.hpp): any
// change to a type here needs a new railcar::plugin::kAbiVersion.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace railcar {

/// One scalar parameter.
struct ParameterSpec {
  std::string key;                 // TOML key, snake_case
  std::string unit;                // SI unit, e.g. "N/m", "kg m^2", "1" for a ratio
  std::optional<double> fallback;  // default; empty means required
  double min = -std::numeric_limits<double>::infinity();  // valid range, inclusive
  double max = std::numeric_limits<double>::infinity();
  std::string doc;                 // one line; cites the thesis symbol or listing variable
  bool integer = false;            // the value must be a whole number (a class, a count, a seed)

  bool required() const { return !fallback.has_value(); }
  bool in_range(double v) const { return v >= min && v <= max; }
};

/// Shorthands for declaring schemas: required(...) and with_default(..., default).
inline ParameterSpec required(std::string key, std::string unit, double min, double max, std::string doc) {
  return {std::move(key), std::move(unit), std::nullopt, min, max, std::move(doc)};
}
inline ParameterSpec with_default(std::string key, std::string unit, double fallback, double min, double max,
                                  std::string doc) {
  return {std::move(key), std::move(unit), fallback, min, max, std::move(doc)};
}
/// A whole-number parameter with a default (track classes, counts, integer seeds).
inline ParameterSpec integer_with_default(std::string key, double fallback, double min, double max, std::string doc) {
  return {std::move(key), "1", fallback, min, max, std::move(doc), true};
}
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// One free-text parameter (a file name, a column name).
struct TextSpec {
  std::string key;
  std::optional<std::string> fallback;  // default; empty means required
  std::string doc;
  bool is_path = false;  // a file name: resolved relative to the file that holds the key
};

/// Body, connector, constraint: components of an assembly; track_generator:
/// a plugin's rail-profile generator (its parameters are the [rail] table's keys).
enum class ComponentKind { body, connector, constraint, track_generator };

/// What a connector attaches to (structural keys, checked by the loader).
enum class ConnectorAxes {
  vertical_or_lateral,  // one axis, chosen by `direction`
  vertical_and_lateral, // centreplate: a vertical and a lateral row at one point
  vertical_to_rail,     // wheel/rail: body `a` against the rail input `rail`
};

/// The declaration of one component type (or track generator, or connector law).
struct ComponentSchema {
  std::string type;  // registry key, e.g. "clearance_spring"
  ComponentKind kind;
  std::string doc;   // one paragraph: what it models and which thesis equation
  std::vector<ParameterSpec> parameters;
  ConnectorAxes axes = ConnectorAxes::vertical_or_lateral;  // connectors only
  /// Named choices ("law = listing|continuous"): key -> allowed words, first is
  /// the default. A choice whose words are "true" and "false" also accepts a TOML boolean.
  std::map<std::string, std::vector<std::string>> choices = {};
  /// Free-text parameters (track generators only).
  std::vector<TextSpec> texts = {};

  const ParameterSpec* find(const std::string& key) const {
    for (const auto& p : parameters)
      if (p.key == key) return &p;
    return nullptr;
  }
};

/// Resolved parameter values of one instance (defaults filled in): numbers,
/// and words (the choices and the texts). Used only while assembling, never in
/// the force kernel.
struct ParameterValues {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> words;
  double at(const std::string& key) const { return numbers.at(key); }
  const std::string& word(const std::string& key) const { return words.at(key); }
};

/// Fills every default of `schema` into `v` (keys already present are kept).
inline void fill_defaults(const ComponentSchema& schema, ParameterValues& v) {
  for (const auto& p : schema.parameters)
    if (p.fallback && !v.numbers.count(p.key)) v.numbers[p.key] = *p.fallback;
  for (const auto& [key, words] : schema.choices)
    if (!v.words.count(key)) v.words[key] = words.front();
  for (const auto& t : schema.texts)
    if (t.fallback && !v.words.count(t.key)) v.words[t.key] = *t.fallback;
}

}  // namespace railcar
