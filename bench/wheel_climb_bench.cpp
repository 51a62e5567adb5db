// What the wheel-climb flag at every step costs (docs/metrics.md "Wheel climb"),
// in process, one core, as ratios within one run: on the 3-D hopper
// (assemblies/hopper_3d.toml, four wheel_rail_profile wheelsets, compiled
// kernel, its own step and speed), per integrator step:
//  - BM_Step: one RK4 step of the car (a 0.2 s run from the state a 0.5 s run
//    left, divided by its steps);
//  - BM_BeyondTable: the four laws' beyond_table at that state, each prepared
//    once (core/assembler/wheel_forces.hpp BeyondTableProbe), what the run
//    adds to every step;
//  - BM_WheelsetForces: the four wheelsets' L and V (wheelset_forces), what the
//    run does at each 400 Hz sample, for scale.
// Read BM_BeyondTable / BM_Step as the share of a step the flag costs.
//  - BM_EveryStepStateRatio_Lanes4 and _Scalar: what asking the flag at every
//    step costs a whole run, paired (alternating blocks, order swapped each
//    iteration, the per-pair ratios' median): a 0.1 s run (1000 steps) whose
//    on_state sees every step's state (state_every = 1) and asks the four
//    hooks, as the derailment recorder does, over the same run seeing only the
//    400 Hz samples (state_every 25 at the hopper's 1e-4 s step) with the same
//    on_state. In 4 lanes (--lanes 4: core/run/lane_run.cpp) each case's y and
//    Data are copied out of the batch at each step on_state sees; in the
//    scalar run there is nothing to copy, so the difference of the two ratios
//    is the copies' share.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/assembler/assembler.hpp"
#include "core/assembler/wheel_forces.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/lane_run.hpp"
#include "core/run/run.hpp"

namespace {

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

struct Hopper {
  railcar::AssemblySpec spec;
  railcar::Model model;
  std::vector<railcar::WheelsetSource> sets;
  std::vector<railcar::MetricSource> contacts;
};

Hopper& hopper() {
  static Hopper* h = [] {
    railcar::LoadResult r = railcar::load_assembly(std::string(RAILCAR_ASSEMBLIES_DIR) + "/hopper_3d.toml");
    if (!r.ok()) throw std::runtime_error(r.diagnostics.text());
    railcar::Diagnostics diag;
    auto m = railcar::assemble(r.spec, diag);
    if (!m) throw std::runtime_error(diag.text());
    std::string why;
    if (!railcar::attach_compiled_kernel(*m, &why)) throw std::runtime_error("no compiled kernel: " + why);
    auto* x = new Hopper{r.spec, std::move(*m), {}, {}};
    x->sets = railcar::wheelset_sources(x->model);
    x->contacts = railcar::metric_sources(x->model, railcar::MetricRole::wheel_load);
    if (x->sets.size() != 4) throw std::runtime_error("expected the hopper's four wheelsets");
    return x;
  }();
  return *h;
}

/// The state and Data a 0.5 s run leaves (the rails and forces of its last step).
struct Settled {
  railcar::RunState state;
  Settled() : state(hopper().model) {
    Hopper& h = hopper();
    railcar::RunSettings s;
    s.step = h.spec.solver.step;
    s.duration = 0.5;
    s.every = 1000000000;
    auto rail = railcar::make_rail_input(h.spec, h.model);
    railcar::run_from(h.model, *rail, s, state);
  }
};

void BM_Step(benchmark::State& st) {
  Hopper& h = hopper();
  railcar::RunSettings s;
  s.step = h.spec.solver.step;
  s.duration = 0.2;
  s.every = 1000000000;
  long steps = 0;
  for (auto _ : st) {
    railcar::RunState state(h.model);
    auto rail = railcar::make_rail_input(h.spec, h.model);
    const railcar::RunOutput r = railcar::run_from(h.model, *rail, s, state);
    steps = r.steps;
    benchmark::DoNotOptimize(r.ymax.data());
  }
  st.counters["steps"] = static_cast<double>(steps);
  st.counters["per_step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate |
                                                                              benchmark::Counter::kInvert);
}

void BM_BeyondTable(benchmark::State& st) {
  Hopper& h = hopper();
  Settled x;
  std::vector<railcar::BeyondTableProbe> probes;  // prepared once, as the run's recorder does
  for (const railcar::WheelsetSource& w : h.sets) probes.emplace_back(h.model, w);
  bool out[2];
  for (auto _ : st) {
    for (const railcar::BeyondTableProbe& probe : probes) {
      probe(x.state.y.data(), &x.state.data, out);
      benchmark::DoNotOptimize(out);
    }
  }
}

void BM_WheelsetForces(benchmark::State& st) {
  Hopper& h = hopper();
  Settled x;
  for (auto _ : st)
    for (const railcar::WheelsetSource& w : h.sets) {
      const railcar::WheelsetForces f = railcar::wheelset_forces(h.model, w, h.contacts, x.state.y.data(), x.state.data);
      benchmark::DoNotOptimize(f);
    }
}

/// One 0.1 s run of the hopper, in 4 lanes (four copies) or scalar (one),
/// whose on_state asks the four hooks at the steps it sees (every `every`).
struct EveryStepRun {
  int lanes;  // 1: scalar
  long every;
  std::shared_ptr<const railcar::LaneKernel> kernel;
  std::vector<railcar::BeyondTableProbe> probes;
  long past = 0;
  EveryStepRun(int w, long e, std::shared_ptr<const railcar::LaneKernel> k) : lanes(w), every(e), kernel(std::move(k)) {
    for (const railcar::WheelsetSource& s : hopper().sets) probes.emplace_back(hopper().model, s);
  }
  railcar::RunSettings settings() {
    railcar::RunSettings s;
    s.step = hopper().spec.solver.step;
    s.duration = 0.1;
    s.every = 1000000000;
    s.state_every = every;
    s.on_state = [this](double, const std::vector<double>& y, const railcar::Data& d) {
      bool out[2] = {false, false};
      for (const railcar::BeyondTableProbe& p : probes) {
        p(y.data(), &d, out);
        past += out[0] + out[1];
      }
    };
    return s;
  }
  void operator()() {
    Hopper& h = hopper();
    std::vector<std::unique_ptr<railcar::RailInput>> rails;
    if (lanes == 1) {
      auto rail = railcar::make_rail_input(h.spec, h.model);
      const railcar::RunOutput r = railcar::run(h.model, *rail, settings());
      benchmark::DoNotOptimize(r.ymax.data());
      return;
    }
    std::vector<railcar::LaneCase> cases;
    for (int l = 0; l < lanes; ++l) {
      rails.push_back(railcar::make_rail_input(h.spec, h.model));
      cases.push_back({&h.model, rails.back().get(), settings(), {}});
    }
    const std::vector<railcar::LaneCaseEnd> ends = railcar::run_lanes(kernel, cases);
    benchmark::DoNotOptimize(ends.data());
  }
};

/// every-step (state_every 1) over sampled (state_every 25) runs, paired as
/// derivative_bench.cpp's paired_ratio: each iteration one run of each, the
/// order swapped every iteration; the per-iteration ratios' median and spread.
void every_step_ratio(benchmark::State& st, int lanes) {
  std::shared_ptr<const railcar::LaneKernel> kernel;
  if (lanes > 1) {
    std::string why;
    kernel = railcar::compile_lane_kernel(hopper().model, lanes, &why);
    if (!kernel) return st.SkipWithError(("no lane kernel: " + why).c_str());
  }
  EveryStepRun every_step(lanes, 1, kernel), sampled(lanes, 25, kernel);
  using Clock = std::chrono::steady_clock;
  auto timed = [](EveryStepRun& r) {
    const Clock::time_point t0 = Clock::now();
    r();
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  std::vector<double> ratio;
  bool first = true;
  for (auto _ : st) {
    double a, b;
    if (first) a = timed(every_step), b = timed(sampled);
    else b = timed(sampled), a = timed(every_step);
    first = !first;
    ratio.push_back(a / b);
  }
  if (ratio.empty()) return;
  std::sort(ratio.begin(), ratio.end());
  auto at = [&](double q) { return ratio[static_cast<size_t>(q * static_cast<double>(ratio.size() - 1))]; };
  st.counters["ratio_median"] = at(0.5);
  st.counters["ratio_p10"] = at(0.1);
  st.counters["ratio_p90"] = at(0.9);
  st.counters["pairs"] = static_cast<double>(ratio.size());
}
void BM_EveryStepStateRatio_Lanes4(benchmark::State& st) { every_step_ratio(st, 4); }
void BM_EveryStepStateRatio_Scalar(benchmark::State& st) { every_step_ratio(st, 1); }

}  // namespace

BENCHMARK(BM_EveryStepStateRatio_Lanes4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EveryStepStateRatio_Scalar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)->Unit(benchmark::kMillisecond)->Repetitions(3)->ComputeStatistics("min", minimum);
BENCHMARK(BM_BeyondTable)->Unit(benchmark::kNanosecond)->Repetitions(3)->ComputeStatistics("min", minimum);
BENCHMARK(BM_WheelsetForces)->Unit(benchmark::kNanosecond)->Repetitions(3)->ComputeStatistics("min", minimum);
BENCHMARK_MAIN();
