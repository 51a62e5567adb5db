// Reads a car file (and the truck sub-assembly files it refers to) with TOML++
// into an AssemblySpec, validating every component table against its schema.
// All problems are collected (docs/assembly-format.md lists them).
#pragma once

#include <filesystem>

#include "core/spec/assembly_spec.hpp"

namespace railcar {

struct LoadResult {
  AssemblySpec spec;
  Diagnostics diagnostics;
  bool ok() const { return diagnostics.ok(); }
};

LoadResult load_assembly(const std::filesystem::path& car_file);

/// Edit distance, for "did you mean" suggestions.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace railcar
