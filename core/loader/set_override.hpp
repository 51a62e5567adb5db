// `--set dotted.path=value` (LoadOptions::sets, docs/assembly-format.md): an
// override written into the parsed TOML tree before validation, so that the
// loader checks it exactly as if the file had it. Every node it creates carries
// the source position `--set:N:col` (N = the option's number, col = the column
// in its text), so messages point at the option.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/spec/diagnostics.hpp"

namespace railcar {

/// A dotted path as --set, --unset and the sweep's --vary and --load-case name
/// a key (initial_state."carbody.bending", body.carbody.mass): segments split at
/// dots outside double quotes, the quotes removed. The one parser of these
/// paths, so that a sweep compares keys as the loader resolves them.
struct DottedPath {
  std::vector<std::string> segments;
  std::vector<int> columns;      // 1-based column of each segment in the text
  size_t end = std::string::npos;  // the index of the '=' that ends it (until_equals)
  bool ok = false;               // no empty segment, quotes closed, '=' found iff until_equals
};

/// Parses `text` up to its first '=' outside quotes (`until_equals`: PATH=VALUE)
/// or whole (a PATH alone, in which an '=' outside quotes is an error).
DottedPath parse_dotted_path(const std::string& text, bool until_equals);

/// The path's one spelling: segments joined by '.', each in double quotes only
/// if it is not a bare TOML key (letters, digits, '_', '-'). parameters."MC"
/// and parameters.MC are both parameters.MC.
std::string dotted_path_text(const std::vector<std::string>& segments);

/// `text` as the body of a TOML basic string ('"' and '\\' escaped): how a
/// command-line value that is not a TOML value (a bare word, a file name) is
/// read as a string, by --set and --track-param alike.
std::string toml_string_body(const std::string& text);

class SetOverrides {
 public:
  /// Parses every `path=value`; malformed ones are reported and dropped.
  /// `unsets`: the `--unset PATH` options (the same paths, no value): each
  /// key, table or named entry is erased, before the --set ones apply.
  SetOverrides(const std::vector<std::string>& texts, Diagnostics& diag, const std::vector<std::string>& unsets = {});

  /// Applies them to the (merged) car file tree. One that enters [[body]],
  /// [[connector]] or [[constraint]] by a name the car file lacks is kept for
  /// the trucks (a truck's bodies are named `<body>_<truck>`).
  void apply_to_car(toml::table& root);
  /// Applies the kept ones naming `<x>_<truck_name>` to that truck's own tree.
  void apply_to_truck(toml::table& truck_root, const std::string& truck_name);
  /// Reports the ones no tree had a place for (unknown names, with suggestions).
  void report_unapplied();

 private:
  struct Override {
    int line = 0;                    // the option's number, 1-based
    const char* source = "--set";    // or "--unset": the option, as messages name it
    bool remove = false;             // --unset: erase the key
    std::string text;                // as given
    std::vector<std::string> path;   // segments, quotes removed
    std::vector<int> column;         // 1-based column of each segment in `text`
    toml::table holder;              // holds the parsed value under one key
    bool applied = false;
    // Kept for the trucks: the section and entry name the car file lacked.
    std::string section, missing_name;
  };
  enum class Outcome { applied, missing_entry, error };

  Outcome apply(toml::table& root, Override& o, const std::vector<std::string>& path);

  std::vector<Override> overrides_;
  std::map<std::string, std::vector<std::string>> names_;  // section -> entry names seen (suffixed)
  Diagnostics& diag_;
};

}  // namespace railcar
