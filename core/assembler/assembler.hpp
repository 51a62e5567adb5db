// Compiles an AssemblySpec into a Model: numbers the DOFs, builds the constant
// mass matrix and factorises it once, applies the constraints, and compiles
// connectors into flat per-type arrays. Problems (unknown body, a wheel/rail
// contact on a body that is not a wheelset, a mass matrix that is not SPD) are
// reported with the position of the offending key.
#pragma once

#include <optional>

#include "core/assembler/model.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {

std::optional<Model> assemble(const AssemblySpec& spec, Diagnostics& diag);

}  // namespace railcar
