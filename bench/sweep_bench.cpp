// Sweep throughput (issue 5): `railcar sweep` of the listing car over eight
// speeds (6 to 7.75 m/s, 2 s each, class-4 random track, the file's listing
// numerics), on 1 and on 2 jobs, run as the real executable so that what is
// measured is what a user runs (loading, assembling, the compiled kernel from
// its cache, metrics, threads). Wall time (UseRealTime: the work is in the
// child's threads); the counter is simulated car-seconds per wall second.
// docs/performance.md gives the command and the ratio of the two. And the
// Monte Carlo of issue #17 (BM_MonteCarlo, below). The child is started from
// an argument vector (railcar::run_child, no shell).
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/util/child_process.hpp"

namespace {

constexpr int kCases = 8;
constexpr double kDuration = 2.0;

/// Runs `args`, stdout to /dev/null (stderr kept: --quiet leaves only errors
/// there); true if it exited with status 0.
bool run(const std::vector<std::string>& args) { return railcar::run_child(args, {}, "/dev/null") == 0; }

void BM_Sweep(benchmark::State& st) {
  const std::vector<std::string> cmd = {RAILCAR_EXE, "sweep", RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", "--speeds",
                                       "6:7.75:0.25", "--duration", std::to_string(kDuration), "--quiet", "--jobs",
                                       std::to_string(st.range(0))};
  if (!run(cmd)) throw std::runtime_error("failed: railcar sweep ... (run it by hand)");  // also warms the kernel cache
  for (auto _ : st)
    if (!run(cmd)) st.SkipWithError("railcar sweep failed");
  st.counters["sim_s_per_s"] =
      benchmark::Counter(kCases * kDuration * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sweep)->Arg(1)->Arg(2)->ArgName("jobs")->UseRealTime()->Unit(benchmark::kMillisecond);

// Issue #17's Monte Carlo: the listing car (its listing numerics) on fra_psd
// (class 4, the generator's defaults: a 10 km period), 50 seeds x 17 speeds
// (4 to 12 m/s by 0.5) x 5 s = 850 cases, on 2 jobs: the target is under 30 s
// on the 2-core machine. One iteration per repetition (each is ~half a minute).
void BM_MonteCarlo(benchmark::State& st) {
  const std::vector<std::string> cmd = {RAILCAR_EXE, "sweep", RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", "--track",
                                       "fra_psd", "--seeds", "1:50", "--speeds", "4:12:0.5", "--duration", "5",
                                       "--quiet", "--jobs", "2"};
  for (auto _ : st)
    if (!run(cmd)) st.SkipWithError("railcar sweep failed");
  st.counters["cases"] = 850;
  st.counters["sim_s_per_s"] = benchmark::Counter(850 * 5.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MonteCarlo)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
