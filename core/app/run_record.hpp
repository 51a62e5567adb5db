// What summary.json records so that a run can be redone (issue #17, docs/cli.md
// "reproduce"): the railcar version and git revision (CMake configure time),
// the assembly file and a hash of its bytes, every command-line override
// (--set, --track, --track-param, --speed, --duration, --dt, --numerics,
// --ramp-in, --settle-time, --aar), the plugin libraries loaded, the resolved
// run conditions and the kernel.
#pragma once

#include <string>

#include "core/app/case_options.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {

/// FNV-1a 64-bit of a file's bytes, as 16 hex digits; "" if it cannot be read.
std::string file_fnv1a64(const std::string& path);

/// The "reproduce" object of summary.json (one JSON object, no trailing newline).
std::string reproduce_json(const CaseOptions& o, const AssemblySpec& spec, const std::string& kernel);

}  // namespace railcar
