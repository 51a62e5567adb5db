// Loading assemblies for the analysis tests: shipped files, and tiny inline
// ones written to a temporary folder (the loader reads files).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>  // getpid

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"

namespace railcar::test {

inline Model load_model(const std::filesystem::path& file, const std::string& numerics = "") {
  LoadResult r = load_assembly(file);
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  if (!numerics.empty()) r.spec.solver.numerics = numerics;
  Diagnostics diag;
  auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m) << diag.text();
  return m ? *m : Model{};
}

inline Model shipped(const std::string& name, const std::string& numerics = "") {
  return load_model(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / name, numerics);
}

inline Model inline_model(const std::string& name, const std::string& toml) {
  const auto dir = std::filesystem::temp_directory_path() / ("railcar_analysis_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".toml");
  {
    std::ofstream f(file, std::ios::binary | std::ios::trunc);
    f << toml;
  }
  Model m = load_model(file);
  std::filesystem::remove_all(dir);
  return m;
}

}  // namespace railcar::test
