// Reads a car file (and the truck sub-assembly files it refers to) with TOML++
// into an AssemblySpec, validating every component table against its schema.
// All problems are collected (docs/assembly-format.md lists them).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/spec/assembly_spec.hpp"

namespace railcar {

struct LoadResult {
  AssemblySpec spec;
  Diagnostics diagnostics;
  /// Every TOML file read: the car file, its extends chain, a consist's car files, truck files (summary.json's record).
  std::vector<std::string> source_files;
  bool ok() const { return diagnostics.ok(); }
};

/// Command-line overrides of the file (cli/): `--track NAME` replaces the
/// [rail] table by `generator = NAME`; each `--track-param key=value` sets one
/// key of [rail] (a TOML value, or else the text as a string). Both are
/// validated with the file, their positions given as `--track:1:col` and
/// `--track-param:N:col` (N = the option's number, col the column in key=value).
///
/// Each `--set dotted.path=value` overrides one key anywhere in the assembly,
/// written into the parsed TOML tree before anything is validated, so that it
/// is checked exactly as the file would be (positions `--set:N:col`). Paths:
/// `solver.speed`, `parameters.MC`, `rail.seed`, `body.<name>.<key>`,
/// `connector.<name>.<key>`, `truck.<name>.parameters.<NAME>`, a consist's
/// `car.<name>.parameters.<NAME>` (docs/assembly-format.md), ...: an array of
/// tables ([[body]], [[truck]]) is entered by an entry's `name`; a body or
/// connector of a truck by its suffixed name (`bolster_lead`), which edits that
/// truck's copy of its file. A segment may be quoted (`initial_state."carbody.roll"`).
/// A `[parameters]` name must already exist (a new one would change nothing).
struct LoadOptions {
  std::string track;
  std::vector<std::string> track_params;
  std::vector<std::string> sets;
  /// `--unset PATH`: the same paths; the key (or a named entry) is removed
  /// before the --set ones apply (docs/assembly-format.md).
  std::vector<std::string> unsets;
};

LoadResult load_assembly(const std::filesystem::path& car_file, const LoadOptions& options = {});

/// The same for TOML text (tests, tools): messages name it `shown_name`
/// (`shown_name:line:col`). Files it names by relative path (`extends`,
/// [[truck]] file, [plugins] load, a measured track's file) are resolved in
/// `base_dir`; the default "" is the current working directory. Files those
/// files name are resolved relative to them, as always.
LoadResult load_assembly_text(std::string_view text, std::string shown_name, const LoadOptions& options = {},
                              const std::filesystem::path& base_dir = {});

/// Edit distance, for "did you mean" suggestions.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace railcar
