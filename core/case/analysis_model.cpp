#include "core/case/analysis_model.hpp"

#include <cmath>

#include "core/analysis/rest_gaps.hpp"
#include "core/util/exit_codes.hpp"
#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/rail_check.hpp"

namespace railcar {

AnalysisModel load_analysis_model(const std::string& file, const std::vector<std::string>& sets,
                                  const std::string& numerics, const std::vector<std::string>& unsets) {
  LoadOptions lo;
  lo.sets = sets;
  lo.unsets = unsets;
  LoadResult loaded = load_assembly(file, lo);
  if (!loaded.ok()) throw DiagnosedInput(loaded.diagnostics.text());
  if (!numerics.empty()) loaded.spec.solver.numerics = numerics;
  Diagnostics diag;
  auto model = assemble(loaded.spec, diag);
  if (model) check_generator_rail(loaded.spec, *model, diag);
  if (!diag.ok()) throw DiagnosedInput(diag.text());
  resolve_rest_gaps(loaded.spec, *model);
  return AnalysisModel{std::move(loaded.spec), std::move(*model), std::move(loaded.source_files)};
}

void resolve_rest_gaps(const AssemblySpec& spec, Model& m) {
  try {
    apply_rest_gaps(m, rest_gap_sidebearers(spec));
  } catch (const std::exception& e) {
    throw BadInput(spec.file + ": " + e.what());
  }
}

std::vector<double> log_spaced_frequencies(double from, double to, int points) {
  std::vector<double> f;
  for (int k = 0; k < points; ++k) f.push_back(from * std::pow(to / from, k / double(points - 1)));
  return f;
}

}  // namespace railcar
