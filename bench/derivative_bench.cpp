// One state-derivative evaluation and one RK4 step of the assembled listing
// car against the reference FUNCT, on the same state (the listing's Y0 with
// the same rail inputs), in one benchmark run (docs/performance.md): the
// generic kernel (_Assembled), the compiled kernel (_Compiled, docs/model.md)
// and the reference.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/assembler/assembler.hpp"
#include "core/integrator/lane_rk4.hpp"
#include "core/integrator/rk4.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/rail_input.hpp"
#include "core/run/run_metrics.hpp"
#include "term_funct.hpp"
#include "term_run.hpp"

namespace {

const railcar::Model& listing_model() {
  static const railcar::Model m = [] {
    railcar::LoadResult r = railcar::load_assembly(RAILCAR_ASSEMBLIES_DIR "/listing_car.toml");
    railcar::Diagnostics diag;
    auto model = railcar::assemble(r.spec, diag);
    if (!r.ok() || !model) throw std::runtime_error(r.diagnostics.text() + diag.text());
    return *model;
  }();
  return m;
}

/// The same model with its compiled kernel; nullptr if it cannot be compiled (warned on stderr).
const railcar::Model* compiled_model() {
  static const railcar::Model* m = [] {
    static railcar::Model copy = listing_model();
    return railcar::attach_compiled_kernel(copy) ? &copy : nullptr;
  }();
  return m;
}

std::vector<double> assembled_state(const railcar::Model& m) {
  std::vector<double> y(2 * m.nq, 0.0);
  for (int k = 0; k < m.nq; ++k) y[k] = m.q0(k);
  return y;
}

/// One derivative of m (generic or compiled, as m has a kernel) per call.
struct RailcarDerivative {
  const railcar::Model& m;
  railcar::Data d{m};
  std::vector<double> y = assembled_state(m), ydot = std::vector<double>(y.size());
  void operator()() {
    railcar::derivative(m, d, y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
    benchmark::ClobberMemory();
  }
};

/// One RK4 step of m, H = 1e-4, level rails, per call.
struct RailcarRk4Step {
  const railcar::Model& m;
  railcar::Data d{m};
  railcar::FlatRail rail{m.rail_channels};
  railcar::Rk4 rk4{2 * m.nq};
  std::vector<double> y = assembled_state(m);
  double t = 0.0;
  void operator()() {
    rk4.step(m, d, rail, t, y.data(), 1e-4, false);
    benchmark::DoNotOptimize(y.data());
  }
};

/// One call of the reference FUNCT on the listing's Y0.
struct ReferenceDerivative {
  term::FlatTrack flat;
  term::Funct f{term::listing_parameters(), flat};
  term::State Y = term::listing_Y0(), V{};
  void operator()() {
    f.evaluate(Y.data(), V.data());
    benchmark::DoNotOptimize(V.data());
    benchmark::ClobberMemory();
  }
};

/// One RK4SYS step (4 FUNCT calls), H = 1e-4.
struct ReferenceRk4Step {
  term::FlatTrack flat;
  term::Funct f{term::listing_parameters(), flat};
  term::State Y = term::listing_Y0();
  double X = 1.0;  // away from X0: no initialisation block
  void operator()() {
    double H = 1e-4;
    term::rk4sys(f, X, Y, X + H, H);
    benchmark::DoNotOptimize(Y.data());
  }
};

template <class Run>
void repeat(benchmark::State& st, Run& run) {
  for (auto _ : st) run();
}

void BM_Derivative_Assembled(benchmark::State& st) {
  RailcarDerivative run{listing_model()};
  repeat(st, run);
}
BENCHMARK(BM_Derivative_Assembled);

void BM_Derivative_Compiled(benchmark::State& st) {
  const railcar::Model* m = compiled_model();
  if (!m) return st.SkipWithError("the compiled kernel is unavailable");
  RailcarDerivative run{*m};
  repeat(st, run);
}
BENCHMARK(BM_Derivative_Compiled);

void BM_Derivative_Reference(benchmark::State& st) {
  ReferenceDerivative run;
  repeat(st, run);
}
BENCHMARK(BM_Derivative_Reference);

void BM_Rk4Step_Assembled(benchmark::State& st) {
  RailcarRk4Step run{listing_model()};
  repeat(st, run);
}
BENCHMARK(BM_Rk4Step_Assembled);

void BM_Rk4Step_Compiled(benchmark::State& st) {
  const railcar::Model* m = compiled_model();
  if (!m) return st.SkipWithError("the compiled kernel is unavailable");
  RailcarRk4Step run{*m};
  repeat(st, run);
}
BENCHMARK(BM_Rk4Step_Compiled);

void BM_Rk4Step_Reference(benchmark::State& st) {
  ReferenceRk4Step run;
  repeat(st, run);
}
BENCHMARK(BM_Rk4Step_Reference);

/// The compiled kernel against FUNCT in short alternating blocks within one
/// benchmark: each iteration times `calls` of one and then of the other (the
/// order swapped every iteration), and the counters are the per-block time
/// ratios' median, 90th percentile and maximum. A block is about 0.1 ms, so a
/// change in the machine's state (this virtual CPU sharing its core, or the
/// process moving to the other CPU: either can double FUNCT's time for
/// seconds) falls on both halves of a block, which ten 0.5 s repetitions
/// cannot promise.
/// cases: how many cases one call of `compiled` advances (a lane step: its
/// lanes), so that the ratio is per case.
template <class Compiled, class Reference>
void paired_ratio(benchmark::State& st, Compiled& compiled, Reference& reference, int cases = 1) {
  using Clock = std::chrono::steady_clock;
  constexpr int calls = 1000;
  auto block = [](auto& run) {
    const Clock::time_point t0 = Clock::now();
    for (int i = 0; i < calls; ++i) run();
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  std::vector<double> ratio;
  bool compiled_first = true;
  for (auto _ : st) {
    double tc, tr;
    if (compiled_first) {
      tc = block(compiled);
      tr = block(reference);
    } else {
      tr = block(reference);
      tc = block(compiled);
    }
    compiled_first = !compiled_first;
    ratio.push_back(tc / cases / tr);
  }
  if (ratio.empty()) return;
  std::sort(ratio.begin(), ratio.end());
  auto at = [&](double q) { return ratio[static_cast<size_t>(q * static_cast<double>(ratio.size() - 1))]; };
  st.counters["ratio_median"] = at(0.5);
  st.counters["ratio_p90"] = at(0.9);
  st.counters["ratio_max"] = ratio.back();
  st.counters["blocks"] = static_cast<double>(ratio.size());
}

/// Railcar's step (RailcarDerivative, RailcarRk4Step) with the compiled kernel
/// paired with the reference's.
template <class Railcar, class Reference>
void compiled_over_reference(benchmark::State& st) {
  const railcar::Model* m = compiled_model();
  if (!m) return st.SkipWithError("the compiled kernel is unavailable");
  Railcar compiled{*m};
  Reference reference;
  paired_ratio(st, compiled, reference);
}
BENCHMARK(compiled_over_reference<RailcarDerivative, ReferenceDerivative>)
    ->Name("BM_DerivativeRatio_CompiledOverReference");
BENCHMARK(compiled_over_reference<RailcarRk4Step, ReferenceRk4Step>)->Name("BM_Rk4StepRatio_CompiledOverReference");

/// One lane RK4 step (core/integrator/lane_rk4.hpp) of W copies of the
/// listing car on level rails, H = 1e-4, per call: W cases a step. C: the
/// kernel reads every lane's constants interleaved, or one shared pack (the
/// copies' packs are the same bits, so either applies).
template <int W, railcar::LaneConstants C = railcar::LaneConstants::interleaved>
struct LaneRk4Step {
  const railcar::Model& m;
  std::shared_ptr<const railcar::LaneKernel> kernel = railcar::compile_lane_kernel(m, W, nullptr, C);
  std::unique_ptr<railcar::LaneBatch> batch;
  std::unique_ptr<railcar::LaneRk4> rk4;
  std::vector<railcar::Data> data;
  std::vector<railcar::Data*> data_ptr;
  std::vector<railcar::FlatRail> flat;
  std::vector<railcar::RailInput*> rails;
  std::vector<std::exception_ptr> error = std::vector<std::exception_ptr>(W);
  std::vector<double> y, t = std::vector<double>(W, 0.0), h = std::vector<double>(W, 1e-4);
  explicit LaneRk4Step(const railcar::Model& model) : m(model) {
    if (!kernel) return;
    batch = std::make_unique<railcar::LaneBatch>(kernel, std::vector<const railcar::Model*>(W, &m));
    rk4 = std::make_unique<railcar::LaneRk4>(*batch);
    const std::vector<double> y0 = assembled_state(m);
    for (int l = 0; l < W; ++l) data.emplace_back(m), flat.emplace_back(m.rail_channels);
    for (int l = 0; l < W; ++l) data_ptr.push_back(&data[l]), rails.push_back(&flat[l]);
    y.resize(y0.size() * W);
    for (size_t i = 0; i < y0.size(); ++i)
      for (int l = 0; l < W; ++l) y[i * W + l] = y0[i];
  }
  void operator()() {
    rk4->step(*batch, t.data(), y.data(), h.data(), rails, data_ptr, error);
    benchmark::DoNotOptimize(y.data());
  }
};

/// The lane step per case paired with the scalar compiled step (docs/performance.md: target <= 0.35).
template <int W, railcar::LaneConstants C = railcar::LaneConstants::interleaved>
void lane_over_scalar(benchmark::State& st) {
  const railcar::Model* m = compiled_model();
  if (!m) return st.SkipWithError("the compiled kernel is unavailable");
  LaneRk4Step<W, C> lanes{*m};
  if (!lanes.kernel) return st.SkipWithError("the lane kernel is unavailable");
  RailcarRk4Step scalar{*m};
  paired_ratio(st, lanes, scalar, W);
}
BENCHMARK(lane_over_scalar<4>)->Name("BM_Rk4StepRatio_Lanes4PerCaseOverScalar");
BENCHMARK(lane_over_scalar<8>)->Name("BM_Rk4StepRatio_Lanes8PerCaseOverScalar");
BENCHMARK(lane_over_scalar<4, railcar::LaneConstants::shared>)
    ->Name("BM_Rk4StepRatio_Lanes4SharedConstantsPerCaseOverScalar");
BENCHMARK(lane_over_scalar<8, railcar::LaneConstants::shared>)
    ->Name("BM_Rk4StepRatio_Lanes8SharedConstantsPerCaseOverScalar");

/// One LaneMetrics record of 8 lanes of the listing car (every lane
/// recorded, after its settling time), on the values of a lane step on level
/// rails: `form` as LaneMetrics::Form (core/run/run_metrics.hpp).
struct LaneMetricsRecord {
  std::vector<railcar::RunMetrics> runs;
  std::unique_ptr<railcar::LaneMetrics> metrics;
  const std::vector<double>& y;
  const std::vector<double>& force;
  std::vector<double> rail_z, t = std::vector<double>(8, 0.0);
  LaneMetricsRecord(const railcar::Model& m, const LaneRk4Step<8>& step, railcar::LaneMetrics::Form form)
      : y(step.y), force(step.batch->force), rail_z(step.batch->rail_z.size(), 0.0) {
    railcar::MetricsOptions o;
    o.carbodies = {"carbody"};
    o.settle_time_s = 0.0;
    for (int l = 0; l < 8; ++l) runs.emplace_back(m, o);
    std::vector<railcar::RunMetrics*> lanes;
    for (railcar::RunMetrics& r : runs) lanes.push_back(&r);
    metrics = std::make_unique<railcar::LaneMetrics>(lanes, 8, form);
  }
  void operator()() {
    for (double& x : t) x += 1e-4;
    metrics->record(t.data(), 0xffu, y.data(), force.data(), rail_z.data(), static_cast<int>(rail_z.size()) / 8);
    benchmark::DoNotOptimize(t.data());
  }
};

/// The 8-lane metrics record as one AVX-512 pass (Form::best, on a CPU with
/// AVX-512F) paired with the same record as two rows of 4 (Form::rows_of_4):
/// the ratio of their times (docs/performance.md).
void lane_metrics_avx512_over_rows_of_4(benchmark::State& st) {
  const railcar::Model* m = compiled_model();
  if (!m) return st.SkipWithError("the compiled kernel is unavailable");
  LaneRk4Step<8> step{*m};
  if (!step.kernel) return st.SkipWithError("the lane kernel is unavailable");
  step();  // the batch's forces of a step
  LaneMetricsRecord best{*m, step, railcar::LaneMetrics::Form::best};
  LaneMetricsRecord rows{*m, step, railcar::LaneMetrics::Form::rows_of_4};
  paired_ratio(st, best, rows);
}
BENCHMARK(lane_metrics_avx512_over_rows_of_4)->Name("BM_LaneMetricsRatio_Lanes8BestOverRowsOf4");

}  // namespace

BENCHMARK_MAIN();
