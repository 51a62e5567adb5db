// The model the linear analyses work on (`equilibrium`, `modes`,
// `frequency-response`, and the Python module's Model.equilibrium/modes/
// frequency_response): the car file with its --set overrides, the numerics
// chosen, assembled and its generator rail checked. Nothing of the run's
// start (no [solver] start, no kernel): the rest is found from the assembly alone.
#pragma once

#include <string>
#include <vector>

#include "core/assembler/model.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {

struct AnalysisModel {
  AssemblySpec spec;
  Model model;
  std::vector<std::string> source_files;  // LoadResult::source_files: the TOML files read
};

/// Throws BadInput (core/util/exit_codes.hpp) with the loader's or assembler's
/// diagnostics (`file:line:col: error:` lines). `numerics` "" keeps the file's.
AnalysisModel load_analysis_model(const std::string& file, const std::vector<std::string>& sets,
                                  const std::string& numerics, const std::vector<std::string>& unsets);

/// The sidebearers of `spec` with gap_at = "rest" get their unloaded gap
/// (core/analysis/rest_gaps.hpp); every command that assembles a car calls it
/// (load_case, load_analysis_model). Throws BadInput naming the file when the
/// car has no rest to measure the gap at.
void resolve_rest_gaps(const AssemblySpec& spec, Model& m);

/// The log-spaced frequencies of a response table [Hz]: `points` (>= 2) from `from` to `to`.
std::vector<double> log_spaced_frequencies(double from, double to, int points);

}  // namespace railcar
