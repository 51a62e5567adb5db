// One state-derivative evaluation and one RK4 step of the assembled listing
// car against the reference FUNCT, on the same state (the listing's Y0 with
// the same rail inputs), in one benchmark run (docs/performance.md): the
// generic kernel (_Assembled), the compiled kernel (_Compiled, docs/model.md)
// and the reference.
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "core/assembler/assembler.hpp"
#include "core/integrator/rk4.hpp"
#include "core/kernel/compiled_kernel.hpp"
#include "core/kernel/force_kernel.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/rail_input.hpp"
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

void BM_Derivative_Assembled(benchmark::State& st) {
  const railcar::Model& m = listing_model();
  railcar::Data d(m);
  std::vector<double> y = assembled_state(m), ydot(y.size());
  for (auto _ : st) {
    railcar::derivative(m, d, y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Derivative_Assembled);

void BM_Derivative_Compiled(benchmark::State& st) {
  const railcar::Model* m = compiled_model();
  if (!m) return st.SkipWithError("the compiled kernel is unavailable");
  railcar::Data d(*m);
  std::vector<double> y = assembled_state(*m), ydot(y.size());
  for (auto _ : st) {
    railcar::derivative(*m, d, y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Derivative_Compiled);

void BM_Derivative_Reference(benchmark::State& st) {
  term::FlatTrack flat;
  term::Funct f(term::listing_parameters(), flat);
  term::State Y = term::listing_Y0(), V{};
  for (auto _ : st) {
    f.evaluate(Y.data(), V.data());
    benchmark::DoNotOptimize(V.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Derivative_Reference);

void BM_Rk4Step_Assembled(benchmark::State& st) {
  const railcar::Model& m = listing_model();
  railcar::Data d(m);
  railcar::FlatRail rail(m.rail_channels);
  railcar::Rk4 rk4(2 * m.nq);
  std::vector<double> y = assembled_state(m);
  double t = 0.0;
  for (auto _ : st) {
    rk4.step(m, d, rail, t, y.data(), 1e-4, false);
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_Rk4Step_Assembled);

void BM_Rk4Step_Compiled(benchmark::State& st) {
  const railcar::Model* m = compiled_model();
  if (!m) return st.SkipWithError("the compiled kernel is unavailable");
  railcar::Data d(*m);
  railcar::FlatRail rail(m->rail_channels);
  railcar::Rk4 rk4(2 * m->nq);
  std::vector<double> y = assembled_state(*m);
  double t = 0.0;
  for (auto _ : st) {
    rk4.step(*m, d, rail, t, y.data(), 1e-4, false);
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_Rk4Step_Compiled);

void BM_Rk4Step_Reference(benchmark::State& st) {
  term::FlatTrack flat;
  term::Funct f(term::listing_parameters(), flat);
  term::State Y = term::listing_Y0();
  double X = 1.0;  // away from X0: no initialisation block
  for (auto _ : st) {
    double H = 1e-4;
    term::rk4sys(f, X, Y, X + H, H);
    benchmark::DoNotOptimize(Y.data());
  }
}
BENCHMARK(BM_Rk4Step_Reference);

}  // namespace

BENCHMARK_MAIN();
