// What summary.json records so that a run can be redone (issue #17, docs/cli.md
// "reproduce"), and what `railcar rerun` reads back: the railcar version and
// git revision (CMake configure time); the command, the working directory and
// the argument vector that redoes it, rebuilt from the parsed options (so the
// record holds every option that changes a result); every file the assembly is
// made from (the car file, its extends chain, truck files, files named by
// track parameters such as a measured CSV), each with a hash of its bytes, and
// one hash over them all; the plugins in use with their versions and library
// hashes; the options as given, the resolved run conditions and the kernel.
#pragma once

#include <string>
#include <vector>

#include "core/case/case_options.hpp"
#include "core/output/json_text.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {

/// This build's version (CMake configure time) and git revision (HEAD when it was
/// built: cmake/git_revision.cmake; "unknown" outside a git checkout).
std::string railcar_version();
std::string railcar_git_revision();

/// FNV-1a 64-bit of a file's bytes, as 16 hex digits; "" if it cannot be read
/// (core/util/file_text.hpp: a regular file only), and then why in `why_not`.
std::string file_fnv1a64(const std::string& path, std::string* why_not = nullptr);

/// The command a record redoes: "run" or "sweep", and its own options (after
/// the case options of case_arguments), e.g. {"--every", "10"}.
struct RerunCommand {
  std::string command = "run";
  std::vector<std::string> arguments;
};

/// The argument vector of `o` as `run` and `sweep` read it: the assembly, then
/// every case option that was given (numbers as the shortest text that reads
/// back to the same double).
std::vector<std::string> case_arguments(const CaseOptions& o);

/// The files the assembly of `spec` is made from, in reading order, each once:
/// the TOML files read (`source_files`, LoadedCase::source_files) and the
/// file-valued parameters of its track generator.
std::vector<std::string> assembly_files(const AssemblySpec& spec, const std::vector<std::string>& source_files);

/// The "reproduce" object of summary.json.
Json reproduce_record(const CaseOptions& o, const AssemblySpec& spec, const std::string& kernel,
                      const RerunCommand& command = {}, const std::vector<std::string>& source_files = {});

/// reproduce_record as compact JSON text (one line, no trailing newline).
std::string reproduce_json(const CaseOptions& o, const AssemblySpec& spec, const std::string& kernel,
                           const RerunCommand& command = {}, const std::vector<std::string>& source_files = {});

}  // namespace railcar
