// A single run's whole cost (issue #26, "No fixed cost per case"): `railcar
// run` as the real executable, as a user starts it, wall time per process.
//  - BM_Overhead: the listing car for one step (--duration = --dt = 1e-4):
//    load, assemble, rest, kernel lookup (the compiled kernel from its cache)
//    and writing the outputs, with next to no integration.
//  - BM_ListingRun: the default run, the listing car for 5 s on its own
//    track (run (a) of docs/performance.md).
//  - BM_FraPsdRun: the listing car for 5 s on fra_psd with its defaults.
// Reported: the wall time and, as child_cpu_ms, the process's CPU time.
// Each iteration writes into a new folder under the system's temporary
// folder, which this program made and removes. docs/performance.md gives the
// command and the figures. The child is started from an argument vector
// (railcar::run_child, no shell).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#include "core/util/child_process.hpp"

namespace {

namespace fs = std::filesystem;

void run_process(benchmark::State& st, const std::vector<std::string>& extra) {
  const fs::path root = fs::temp_directory_path() / ("railcar_single_run_bench_" + std::to_string(::getpid()));
  fs::create_directory(root);  // throws if it is there: never reuse a folder this program did not make
  long n = 0;
  auto once = [&] {
    std::vector<std::string> cmd = {RAILCAR_EXE, "run", RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", "--quiet",
                                    "--out", (root / ("run" + std::to_string(n++))).string()};
    cmd.insert(cmd.end(), extra.begin(), extra.end());
    return railcar::run_child(cmd, {}, "/dev/null") == 0;
  };
  if (!once()) {  // also warms the kernel cache
    fs::remove_all(root);
    throw std::runtime_error("failed: railcar run ... (run it by hand)");
  }
  // The children's CPU time (user + system) besides the wall time: on a
  // shared machine the wall time includes waiting for a core.
  auto cpu_s = [] {
    rusage u{};
    getrusage(RUSAGE_CHILDREN, &u);
    auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
    return s(u.ru_utime) + s(u.ru_stime);
  };
  const double before = cpu_s();
  for (auto _ : st)
    if (!once()) st.SkipWithError("railcar run failed");
  st.counters["child_cpu_ms"] = 1e3 * (cpu_s() - before) / static_cast<double>(st.iterations());
  fs::remove_all(root);
}

void BM_Overhead(benchmark::State& st) { run_process(st, {"--duration", "1e-4", "--dt", "1e-4"}); }
void BM_ListingRun(benchmark::State& st) { run_process(st, {}); }
void BM_FraPsdRun(benchmark::State& st) { run_process(st, {"--track", "fra_psd", "--duration", "5"}); }

BENCHMARK(BM_Overhead)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ListingRun)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FraPsdRun)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
