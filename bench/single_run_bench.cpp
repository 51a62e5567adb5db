// A single run's whole cost (issue #26, "No fixed cost per case"): `railcar
// run` as the real executable, as a user starts it, wall time per process.
//  - BM_Overhead: the listing car for one step (--duration = --dt = 1e-4):
//    load, assemble, rest, kernel lookup (the compiled kernel from its cache)
//    and writing the outputs, with next to no integration.
//  - BM_ListingRun: the default run, the listing car for 5 s on its own
//    track (run (a) of docs/performance.md).
//  - BM_FraPsdRun: the listing car for 5 s on fra_psd with its defaults
//    (its tables in blocks); BM_FraPsdRunPeriodTables: the same with
//    `table=period`, the whole 10 km period's FFT (fra_psd 1.1's tables).
//  - BM_Paired: every program above, and the one-step and fra_psd runs with
//    RAILCAR_RESULT_CACHE=0 (each process solving its rest and drawing the
//    listing track's pre-run, as before results were kept across processes),
//    once an iteration, in turn (the order
//    rotated each iteration), and, where gfortran built them, the listing's
//    FORTRAN transcription (tests/reference/fortran/term.f) for run (a) at -O2
//    and at -O3 -march=native: the medians of each program's CPU time and
//    their ratios, all from one run of this program, so that the load of a
//    shared machine falls on all of them alike.
// Reported: the wall time and, as child_cpu_ms, the process's CPU time
// (BM_Paired: the medians of both, NAME_cpu_ms and NAME_wall_ms).
// Each iteration writes into a new folder under the system's temporary
// folder, which this program made and removes. docs/performance.md gives the
// command and the figures. The children are started from an argument vector
// (railcar::spawn_child, no shell).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "bench/child_cpu.hpp"
#include "core/util/child_process.hpp"

namespace {

namespace fs = std::filesystem;

/// The folder this program made for its runs (removed at the end of each benchmark).
struct Scratch {
  fs::path root = fs::temp_directory_path() / ("railcar_single_run_bench_" + std::to_string(::getpid()));
  long n = 0;
  // Never reuse a folder this program did not make: create_directory returns
  // false (it does not throw) when the folder is already there.
  Scratch() {
    if (!fs::create_directory(root)) throw std::runtime_error(root.string() + " exists: not made by this run");
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  fs::path next() { return root / ("run" + std::to_string(n++)); }
};

using railcar_bench::children_cpu_s;

bool railcar_run(Scratch& dir, const std::vector<std::string>& extra) {
  std::vector<std::string> cmd = {RAILCAR_EXE, "run", RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", "--quiet", "--out",
                                  dir.next().string()};
  cmd.insert(cmd.end(), extra.begin(), extra.end());
  return railcar::run_child(cmd, {}, "/dev/null") == 0;
}

/// railcar_run with RAILCAR_RESULT_CACHE=0: the process solves its rest and
/// draws the listing track's pre-run instead of reading them from the cache
/// folder (docs/robustness.md, "Results kept across processes"), as every
/// process did before. The child inherits the variable, set only around its
/// start (this program starts one child at a time).
bool railcar_run_uncached(Scratch& dir, const std::vector<std::string>& extra) {
  ::setenv("RAILCAR_RESULT_CACHE", "0", 1);
  const bool ok = railcar_run(dir, extra);
  ::unsetenv("RAILCAR_RESULT_CACHE");
  return ok;
}

const std::vector<std::string> kOneStep = {"--duration", "1e-4", "--dt", "1e-4"};
const std::vector<std::string> kFraPsd = {"--track", "fra_psd", "--duration", "5"};
const std::vector<std::string> kFraPsdPeriod = {"--track", "fra_psd", "--duration", "5", "--track-param", "table=period"};

void run_process(benchmark::State& st, const std::vector<std::string>& extra) {
  Scratch dir;
  if (!railcar_run(dir, extra))  // also warms the kernel cache
    throw std::runtime_error("failed: railcar run ... (run it by hand)");
  const double before = children_cpu_s();
  for (auto _ : st)
    if (!railcar_run(dir, extra)) st.SkipWithError("railcar run failed");
  st.counters["child_cpu_ms"] = 1e3 * (children_cpu_s() - before) / static_cast<double>(st.iterations());
}

void BM_Overhead(benchmark::State& st) { run_process(st, kOneStep); }
void BM_ListingRun(benchmark::State& st) { run_process(st, {}); }
void BM_FraPsdRun(benchmark::State& st) { run_process(st, kFraPsd); }
void BM_FraPsdRunPeriodTables(benchmark::State& st) { run_process(st, kFraPsdPeriod); }

/// The listing's FORTRAN for run (a): 7 m/s, H = 1e-4, 5 s, every 100th step, Stucki on (its prompts' answers on stdin).
bool fortran_run(Scratch& dir, const char* exe) {
  const fs::path where = dir.next();
  fs::create_directory(where);
  std::ofstream(where / "input.txt") << "7 1e-4 5 100 1\n";
  railcar::ChildStreams io;
  io.cwd = where;  // it writes YMAX.txt and HIST.txt there
  io.in = where / "input.txt";
  io.out = "/dev/null";
  const railcar::ChildEnd e = railcar::spawn_child({exe}, io);
  return e.exited && e.status == 0;
}

void BM_Paired(benchmark::State& st) {
  Scratch dir;
  using Program = std::pair<std::string, std::function<bool()>>;
  std::vector<Program> programs = {
      {"one_step", [&] { return railcar_run(dir, kOneStep); }},
      {"listing_run", [&] { return railcar_run(dir, {}); }},
      {"fra_psd", [&] { return railcar_run(dir, kFraPsd); }},
      {"fra_psd_period", [&] { return railcar_run(dir, kFraPsdPeriod); }},
      {"one_step_uncached", [&] { return railcar_run_uncached(dir, kOneStep); }},
      {"fra_psd_uncached", [&] { return railcar_run_uncached(dir, kFraPsd); }},
  };
#ifdef TERM_FORTRAN_O2
  programs.push_back({"gfortran_O2", [&] { return fortran_run(dir, TERM_FORTRAN_O2); }});
  programs.push_back({"gfortran_O3_native", [&] { return fortran_run(dir, TERM_FORTRAN_NATIVE); }});
#endif
  for (auto& [name, run] : programs)  // warm the kernel cache and the page cache
    if (!run()) throw std::runtime_error("failed: " + name);
  std::map<std::string, std::vector<double>> cpu_ms, wall_ms;
  size_t turn = 0;
  for (auto _ : st) {
    for (size_t k = 0; k < programs.size(); ++k) {
      auto& [name, run] = programs[(k + turn) % programs.size()];
      const double before = children_cpu_s();
      const auto start = std::chrono::steady_clock::now();
      if (!run()) st.SkipWithError(("failed: " + name).c_str());
      wall_ms[name].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      cpu_ms[name].push_back(1e3 * (children_cpu_s() - before));
    }
    ++turn;
  }
  std::map<std::string, double> median;
  for (auto& [name, v] : cpu_ms) {
    std::sort(v.begin(), v.end());
    median[name] = v[v.size() / 2];
    st.counters[name + "_cpu_ms"] = median[name];
  }
  for (auto& [name, v] : wall_ms) {  // the process as a user waits for it (start, run, exit)
    std::sort(v.begin(), v.end());
    st.counters[name + "_wall_ms"] = v[v.size() / 2];
  }
  st.counters["fra_psd_over_period_tables"] = median["fra_psd"] / median["fra_psd_period"];
  st.counters["one_step_over_listing_run"] = median["one_step"] / median["listing_run"];
  st.counters["one_step_over_uncached"] = median["one_step"] / median["one_step_uncached"];
  st.counters["fra_psd_over_uncached"] = median["fra_psd"] / median["fra_psd_uncached"];
  if (median.count("gfortran_O3_native")) {
    st.counters["listing_run_over_gfortran_O2"] = median["listing_run"] / median["gfortran_O2"];
    st.counters["listing_run_over_gfortran_O3_native"] = median["listing_run"] / median["gfortran_O3_native"];
  }
}

BENCHMARK(BM_Overhead)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ListingRun)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FraPsdRun)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FraPsdRunPeriodTables)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Paired)->Iterations(15)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
