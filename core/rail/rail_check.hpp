// The rail input checked before a run, after assembly (the assembler builds no
// track profiles): a plugin track generator's profile is made once for this
// car, speed, step and duration, so that its problems (a malformed measured
// CSV, a profile that does not cover the run) are load errors at the
// generator key's position (exit 2), not a failure at run time. The command
// line calls it after its own --speed/--duration/--dt overrides.
#pragma once

#include "core/assembler/model.hpp"
#include "core/spec/assembly_spec.hpp"
#include "core/spec/diagnostics.hpp"

namespace railcar {

/// Reports the generator's problem (if any) at spec.rail.generator_pos.
void check_generator_rail(const AssemblySpec& spec, const Model& m, Diagnostics& diag);

}  // namespace railcar
