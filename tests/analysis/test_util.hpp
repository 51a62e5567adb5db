// Loading assemblies for the analysis tests: shipped files, and tiny inline
// ones read from their text (load_assembly_text: no temporary files).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"

namespace railcar::test {

inline Model assembled(LoadResult r, const std::string& numerics = "") {
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  if (!numerics.empty()) r.spec.solver.numerics = numerics;
  Diagnostics diag;
  auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m) << diag.text();
  return m ? *m : Model{};
}

inline Model load_model(const std::filesystem::path& file, const std::string& numerics = "") {
  return assembled(load_assembly(file), numerics);
}

inline Model shipped(const std::string& name, const std::string& numerics = "") {
  return load_model(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / name, numerics);
}

/// Messages name it `<name>.toml`.
inline Model inline_model(const std::string& name, const std::string& toml) {
  return assembled(load_assembly_text(toml, name + ".toml"));
}

}  // namespace railcar::test
