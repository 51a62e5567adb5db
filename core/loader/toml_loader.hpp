// Reads a car file (and the truck sub-assembly files it refers to) with TOML++
// into an AssemblySpec, validating every component table against its schema.
// All problems are collected (docs/assembly-format.md lists them).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/spec/assembly_spec.hpp"

namespace railcar {

struct LoadResult {
  AssemblySpec spec;
  Diagnostics diagnostics;
  bool ok() const { return diagnostics.ok(); }
};

/// Command-line overrides of the file (core/app): `--track NAME` replaces the
/// [rail] table by `generator = NAME`; each `--track-param key=value` sets one
/// key of [rail] (a TOML value, or else the text as a string). Both are
/// validated with the file, their positions given as `--track:1:col` and
/// `--track-param:N:col` (N = the option's number, col the column in key=value).
struct LoadOptions {
  std::string track;
  std::vector<std::string> track_params;
};

LoadResult load_assembly(const std::filesystem::path& car_file, const LoadOptions& options = {});

/// Edit distance, for "did you mean" suggestions.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace railcar
