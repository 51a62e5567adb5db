// The parts of a sweep that do not shrink with more ranks (docs/scaling.md),
// in process: planning one grid point (parse, assemble, static equilibrium,
// the compiled kernel found in its cache), with a track plugin loaded, with
// the kernel compiled afresh (an empty cache), one case's run (the parallel
// work, for the ratio), a row to bytes and back (the gather's coding), and
// sweep.csv's text per row (rank 0 alone writes it).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/studies/sweep_runner.hpp"

namespace {

using namespace railcar;

SweepOptions listing(const std::string& speeds, double duration) {
  SweepOptions o;
  o.c.file = RAILCAR_ASSEMBLIES_DIR "/listing_car.toml";
  o.c.duration = duration;
  o.speeds = speeds;
  return o;
}

void BM_PlanGridPoint(benchmark::State& st) {
  SweepOptions o = listing("7", 10);
  if (st.range(0)) o.c.load.track = "fra_psd";  // a track generator plugin, loaded by the plan
  for (auto _ : st) benchmark::DoNotOptimize(SweepPlan(o).size());
}
BENCHMARK(BM_PlanGridPoint)->Arg(0)->Arg(1)->ArgName("fra_psd")->Unit(benchmark::kMillisecond);

void BM_PlanKernelCompiled(benchmark::State& st) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "railcar-serial-bench-cache";
  int n = 0;
  for (auto _ : st) {
    st.PauseTiming();
    const std::filesystem::path dir = root / std::to_string(n++);
    std::filesystem::remove_all(dir);
    setenv("RAILCAR_CACHE_DIR", dir.c_str(), 1);  // an empty cache: the kernel is compiled
    st.ResumeTiming();
    benchmark::DoNotOptimize(SweepPlan(listing("7", 10)).size());
  }
  unsetenv("RAILCAR_CACHE_DIR");
  std::filesystem::remove_all(root);
}
BENCHMARK(BM_PlanKernelCompiled)->Iterations(3)->Unit(benchmark::kMillisecond);

void BM_RunCase10s(benchmark::State& st) {
  const SweepPlan plan(listing("7", 10));
  for (auto _ : st) benchmark::DoNotOptimize(plan.run(0).values.size());
}
BENCHMARK(BM_RunCase10s)->Unit(benchmark::kMillisecond);

void BM_RowBytes(benchmark::State& st) {
  const SweepPlan plan(listing("7", 0.05));
  const SweepRow row = plan.run(0);
  st.counters["bytes_per_row"] = static_cast<double>(row_bytes(row).size());
  for (auto _ : st) benchmark::DoNotOptimize(rows_from_bytes(row_bytes(row)).size());
}
BENCHMARK(BM_RowBytes);

void BM_SweepCsvPerRow(benchmark::State& st) {
  const SweepPlan plan(listing("6:7.9:0.1", 0.05));  // 20 cases
  std::vector<size_t> all(plan.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  const std::vector<SweepRow> rows = run_sweep_cases(plan, all, 1, nullptr, nullptr);
  for (auto _ : st) benchmark::DoNotOptimize(sweep_csv(plan, rows).size());
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * rows.size()));
  st.counters["csv_bytes_per_row"] = static_cast<double>(sweep_csv(plan, rows).size()) / static_cast<double>(rows.size());
}
BENCHMARK(BM_SweepCsvPerRow);

}  // namespace

BENCHMARK_MAIN();
