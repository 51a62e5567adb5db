// MPI sweep scaling (issue #15, docs/scaling.md): `mpirun -n R railcar sweep`
// of the listing car over 16 speeds (6 to 9.75 m/s, 10 s each, class-4 random
// track, the file's listing numerics, the compiled kernel from its cache),
// one thread per rank (--jobs 1), on 1 and 2 ranks, run as the real
// executables (mpirun, railcar) so that what is measured is what a user runs:
// mpirun's start, every rank's load and kernel lookup, the cases, the gather
// and rank 0's files. Wall time (UseRealTime: the work is in the children).
// Counter: cases per wall second. The plain `railcar sweep --jobs 1` beside
// them is what MPI's start and finish cost against no MPI at all.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/util/child_process.hpp"

namespace {

constexpr int kCases = 16;

/// Runs argv (argv[0] looked up on PATH, no shell), stdout and stderr to
/// /dev/null; returns its exit status (railcar::run_child's).
int run(const std::vector<std::string>& args) { return railcar::run_child(args, {}, "/dev/null", "/dev/null"); }

std::vector<std::string> sweep_args() {
  const std::string out = (std::filesystem::temp_directory_path() / ("railcar-mpi-bench-" + std::to_string(getpid()))).string();
  return {RAILCAR_EXE, "sweep", RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", "--speeds", "6:9.75:0.25", "--duration",
          "10", "--jobs", "1", "--quiet", "--out", out};
}

std::vector<std::string> mpirun(int ranks) {
  // As tests/mpi: root allowed, oversubscription allowed and unbound, shared memory only (pml ob1).
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  std::vector<std::string> a{RAILCAR_MPIEXEC, "-n", std::to_string(ranks), "--oversubscribe", "--bind-to", "none",
                             "--mca", "btl", "self,vader", "--mca", "btl_vader_single_copy_mechanism", "none",
                             "--mca", "pml", "ob1"};
  for (const auto& w : sweep_args()) a.push_back(w);
  return a;
}

void measure(benchmark::State& st, const std::vector<std::string>& cmd) {
  if (run(cmd) != 0) throw std::runtime_error("failed: " + cmd[0] + " ... (run it by hand)");  // also warms the cache
  for (auto _ : st)
    if (run(cmd) != 0) st.SkipWithError("railcar sweep failed");
  st.counters["cases_per_s"] = benchmark::Counter(kCases * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_PlainSweep(benchmark::State& st) { measure(st, sweep_args()); }
void BM_MpiSweep(benchmark::State& st) { measure(st, mpirun(static_cast<int>(st.range(0)))); }

BENCHMARK(BM_PlainSweep)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MpiSweep)->Arg(1)->Arg(2)->ArgName("ranks")->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
