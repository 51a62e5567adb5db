// RunMetrics::record on the listing car (core/run/run_metrics.hpp): the cost
// the summary metrics add to every step (an RK4 step of the compiled kernel is
// ~350 ns, docs/performance.md). The state is Y0 with the forces of one
// derivative evaluation there; t advances so every call is a new step.
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "core/assembler/assembler.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/run/run.hpp"
#include "core/run/run_metrics.hpp"

namespace {

void BM_RunMetricsRecord(benchmark::State& st) {
  railcar::LoadResult r = railcar::load_assembly(RAILCAR_ASSEMBLIES_DIR "/listing_car.toml");
  railcar::Diagnostics diag;
  const auto m = railcar::assemble(r.spec, diag);
  if (!r.ok() || !m) throw std::runtime_error(r.diagnostics.text() + diag.text());
  railcar::Data d(*m);
  std::vector<double> y = railcar::initial_state(*m), ydot(y.size());
  railcar::derivative(*m, d, y.data(), ydot.data());
  railcar::RunMetrics metrics(*m);
  double t = 0.0;
  for (auto _ : st) {
    t += 1e-4;
    metrics.record(t, y, d);
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(metrics.summary().steps);
}
BENCHMARK(BM_RunMetricsRecord);

}  // namespace

BENCHMARK_MAIN();
