// Whole 5 s runs at 7 m/s, H = 1e-4 on class-4 track, side by side in one
// benchmark run (docs/performance.md): the reference port's run (a) with its
// four RAIL generators, and the assembled listing car with `exact` numerics on
// one profile per run (term_random: the listing's filter run once; fra_psd: the
// FRA class-4 PSD). "Setup" variants include building the track profile.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/assembler/assembler.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "term_run.hpp"

namespace {

// The machines are shared: other load only ever slows a repetition down, so
// beside the median the minimum over repetitions is reported (the run least
// disturbed; docs/performance.md gives both).
double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
#define RUN_BENCHMARK(f) BENCHMARK(f)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", minimum)

struct Case {
  railcar::AssemblySpec spec;
  railcar::Model model;
};

Case load(const std::string& numerics, const std::string& track, const std::vector<std::string>& params,
          bool compiled) {
  railcar::LoadOptions o;
  o.track = track;
  o.track_params = params;
  railcar::LoadResult r = railcar::load_assembly(RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", o);
  if (!r.ok()) throw std::runtime_error(r.diagnostics.text());
  r.spec.solver.numerics = numerics;
  railcar::Diagnostics diag;
  auto m = railcar::assemble(r.spec, diag);
  if (!m) throw std::runtime_error(diag.text());
  std::string why;
  if (compiled && !railcar::attach_compiled_kernel(*m, &why)) throw std::runtime_error("no compiled kernel: " + why);
  return {r.spec, std::move(*m)};
}

// Simulated seconds per CPU second of the 5 s runs.
void throughput(benchmark::State& st) {
  st.counters["sim_s_per_s"] = benchmark::Counter(5.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

railcar::RunSettings five_seconds(const railcar::AssemblySpec& spec) {
  railcar::RunSettings s;
  s.step = spec.solver.step;
  s.duration = 5.0;
  s.every = 1000000000;
  return s;
}

void BM_RunA_Reference(benchmark::State& st) {
  const term::Parameters p = term::listing_parameters();
  term::RunOptions o;  // 7 m/s, 1e-4, 5 s
  o.NFACT = 1000000000;
  for (auto _ : st) {
    term::ListingRandomTrack track(p, o.VEL, o.H);
    const auto r = term::run(p, track, o, term::listing_Y0());
    benchmark::DoNotOptimize(r.YMAX.data());
  }
  throughput(st);
}
RUN_BENCHMARK(BM_RunA_Reference);

// The assembled car on the listing's four generators (the reference adapter), listing numerics.
void BM_Run_Assembled_ListingRails_Listing(benchmark::State& st) {
  const Case c = load("listing", "", {}, false);
  for (auto _ : st) {
    auto rail = railcar::make_rail_input(c.spec, c.model);
    const auto r = railcar::run(c.model, *rail, five_seconds(c.spec));
    benchmark::DoNotOptimize(r.ymax.data());
  }
  throughput(st);
}
RUN_BENCHMARK(BM_Run_Assembled_ListingRails_Listing);

void run_profile(benchmark::State& st, const std::string& track, const std::vector<std::string>& params,
                 bool include_setup, bool compiled) {
  const Case c = load("exact", track, params, compiled);
  std::unique_ptr<railcar::RailInput> rail;
  if (!include_setup) rail = railcar::make_rail_input(c.spec, c.model);
  for (auto _ : st) {
    if (include_setup) rail = railcar::make_rail_input(c.spec, c.model);
    const auto r = railcar::run(c.model, *rail, five_seconds(c.spec));
    benchmark::DoNotOptimize(r.ymax.data());
  }
  throughput(st);
}

// Level rails (no profile to sample): what the run loop and kernel cost by themselves.
void BM_Run_Assembled_Flat_Exact(benchmark::State& st) {
  Case c = load("exact", "", {}, true);
  c.spec.rail = railcar::RailSpec{};  // type "flat"
  for (auto _ : st) {
    auto rail = railcar::make_rail_input(c.spec, c.model);
    const auto r = railcar::run(c.model, *rail, five_seconds(c.spec));
    benchmark::DoNotOptimize(r.ymax.data());
  }
  throughput(st);
}
RUN_BENCHMARK(BM_Run_Assembled_Flat_Exact);

const std::vector<std::string> kFra = {"track_class=4", "repeat_length=600"};

// The generic kernel, then the layout-specialised compiled kernel (docs/model.md).
void BM_Run_Assembled_TermRandom_Exact_Generic(benchmark::State& st) { run_profile(st, "term_random", {}, false, false); }
void BM_Run_Assembled_FraPsd_Exact_Generic(benchmark::State& st) { run_profile(st, "fra_psd", kFra, false, false); }
void BM_Run_Assembled_TermRandom_Exact(benchmark::State& st) { run_profile(st, "term_random", {}, false, true); }
void BM_Run_Assembled_TermRandom_Exact_WithSetup(benchmark::State& st) { run_profile(st, "term_random", {}, true, true); }
// term_random with its filter run every 25 mm (`sample_spacing`) instead of the listing's 0.35 mm.
void BM_Run_Assembled_TermRandom25mm_Exact_WithSetup(benchmark::State& st) {
  run_profile(st, "term_random", {"sample_spacing=0.025"}, true, true);
}
void BM_Run_Assembled_FraPsd_Exact(benchmark::State& st) { run_profile(st, "fra_psd", kFra, false, true); }
void BM_Run_Assembled_FraPsd_Exact_WithSetup(benchmark::State& st) { run_profile(st, "fra_psd", kFra, true, true); }
RUN_BENCHMARK(BM_Run_Assembled_TermRandom_Exact_Generic);
RUN_BENCHMARK(BM_Run_Assembled_FraPsd_Exact_Generic);
RUN_BENCHMARK(BM_Run_Assembled_TermRandom_Exact);
RUN_BENCHMARK(BM_Run_Assembled_TermRandom_Exact_WithSetup);
RUN_BENCHMARK(BM_Run_Assembled_TermRandom25mm_Exact_WithSetup);
RUN_BENCHMARK(BM_Run_Assembled_FraPsd_Exact);
RUN_BENCHMARK(BM_Run_Assembled_FraPsd_Exact_WithSetup);

}  // namespace

BENCHMARK_MAIN();
