#include "core/run/lane_run.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>

#include "core/integrator/wide_loop.hpp"
#ifdef RAILCAR_HAVE_AVX512_LOOP
#include <immintrin.h>
#endif

#include "core/integrator/lane_rk4.hpp"
#include "core/integrator/rk4.hpp"
#include "core/kernel/lane_batch.hpp"
#include "core/run/run_metrics.hpp"

namespace railcar {

namespace {

/// RunLoop::after_step's state pass (run.cpp's check_step and update_ymax) for
/// every lane at once, on the interleaved y: the same bit-pattern tests and
/// the same selects on each element, so each lane's verdict and YMAX are its
/// scalar run's. A row of W lanes is one GCC vector (the lanes side by side,
/// each lane's operations its own), so that the pass costs a lane less than
/// the scalar pass costs its run, and no case's y is copied out of the batch for it.
// Four lanes are one GCC vector (an AVX2 register in that clone): a row of 8
// lanes is two of them, since GCC lowers a wider vector's compare element by
// element where the registers are narrower.
typedef double D4 __attribute__((vector_size(32)));
typedef std::int64_t I4 __attribute__((vector_size(32)));
// These helpers are always inlined into the passes below, so the vector ABI
// they would have as calls (GCC's -Wpsabi note) never applies.
#pragma GCC diagnostic ignored "-Wpsabi"
inline __attribute__((always_inline)) D4 load4(const double* a) {
  D4 v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
inline __attribute__((always_inline)) I4 load4(const std::int64_t* a) {
  I4 v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
inline __attribute__((always_inline)) void store4(double* a, D4 v) { std::memcpy(a, &v, sizeof v); }

/// The pass for every lane at once: check_step's bound test (out_of_bounds[l]
/// < 0: lane l left its bounds or became NaN) and update_ymax's selects (e =
/// |dy| as std::abs, the sign bit cleared; larger where e >= |YMAX|, an
/// ordered compare, false on NaN, as __builtin_isgreaterequal), each lane at
/// its own time t[l]. One pass, not a check and then an update: for a lane
/// within its bounds (no NaN, so the bit order of |dy| and |YMAX| is their
/// value order) some e >= |YMAX| exactly where check_step's reaches_ymax
/// test holds, so updating every element where e >= |YMAX| is update_ymax
/// where the scalar run calls it and nothing where it does not. A group of 4
/// lanes none of whose elements is larger (most of them, once a run has
/// settled) is not stored. A lane that left its bounds keeps the YMAX it had
/// (the scalar run does not update it on its failed step): each group that
/// is stored is logged first (its index at undo_at[k], its YMAX, |YMAX| and
/// TMAX before at undo[0], undo[1], undo[2] + 4 k), so that the caller can
/// put that lane's back (undo_lanes). Returns the number logged. A lane that is not active is
/// updated too, and never read again.
template <int W>
inline __attribute__((always_inline)) int state_pass_of(const double* __restrict y, const double* __restrict y0,
                                                        const double* __restrict bound, const double* __restrict t,
                                                        int n, double* __restrict ymax, double* __restrict ymax_abs,
                                                        double* __restrict tmax, double* const* undo,
                                                        int* __restrict undo_at,
                                                        std::int64_t* __restrict out_of_bounds) {
  double* __restrict undo_y = undo[0];
  double* __restrict undo_abs = undo[1];
  double* __restrict undo_t = undo[2];
  I4 oob[W / 4] = {}, tv[W / 4];
  for (int q = 0; q < W / 4; ++q) tv[q] = (I4)load4(t + 4 * q);
  int logged = 0;
  for (int i = 0; i < n; ++i)
    for (int q = 0; q < W / 4; ++q) {
      const int j = i * W + 4 * q;
      const D4 dy = load4(y + j) - load4(y0 + j);
      const I4 magnitude = (I4)dy & INT64_MAX;  // |dy|, bit for bit
      oob[q] |= (I4)load4(bound + j) - magnitude;
      const D4 e = (D4)magnitude, old_abs = load4(ymax_abs + j);
      const I4 larger = e >= old_abs;
      if (!((larger[0] | larger[1]) | (larger[2] | larger[3]))) continue;
      const D4 old = load4(ymax + j), old_t = load4(tmax + j);
      store4(undo_y + 4 * logged, old), store4(undo_abs + 4 * logged, old_abs), store4(undo_t + 4 * logged, old_t);
      undo_at[logged++] = j;
      store4(ymax + j, (D4)(((I4)dy & larger) | ((I4)old & ~larger)));
      store4(ymax_abs + j, (D4)(((I4)e & larger) | ((I4)old_abs & ~larger)));
      store4(tmax + j, (D4)((tv[q] & larger) | ((I4)old_t & ~larger)));
    }
  std::memcpy(out_of_bounds, oob, sizeof oob);
  return logged;
}

#ifdef RAILCAR_HAVE_AVX512_LOOP
/// state_pass_of<8> on an AVX-512 CPU: a row of 8 lanes is one register and
/// the test for a new YMAX one mask (GCC compiles the 4-lane vectors above
/// into two registers and four extracts a test). The same operations on each
/// element: the difference, the sign bit cleared, the bit-pattern bound test,
/// the ordered e >= |YMAX| compare (false on NaN), the three selects; and the
/// same log, a row as its two groups of 4 lanes.
RAILCAR_AVX512_LOOP int state_pass8_avx512(const double* __restrict y, const double* __restrict y0,
                                                          const double* __restrict bound, const double* __restrict t,
                                                          int n, double* __restrict ymax,
                                                          double* __restrict ymax_abs, double* __restrict tmax,
                                                          double* const* undo, int* __restrict undo_at,
                                                          std::int64_t* __restrict out_of_bounds) {
  const __m512i sign_off = _mm512_set1_epi64(INT64_MAX);
  const __m512d tv = _mm512_loadu_pd(t);
  __m512i oob = _mm512_setzero_si512();
  int logged = 0;
  for (int i = 0; i < n; ++i) {
    const int j = 8 * i;
    const __m512d dy = _mm512_sub_pd(_mm512_loadu_pd(y + j), _mm512_loadu_pd(y0 + j));
    const __m512i magnitude = _mm512_and_si512(_mm512_castpd_si512(dy), sign_off);  // |dy|, bit for bit
    oob = _mm512_or_si512(oob, _mm512_sub_epi64(_mm512_loadu_si512(bound + j), magnitude));
    const __m512d e = _mm512_castsi512_pd(magnitude), old_abs = _mm512_loadu_pd(ymax_abs + j);
    const __mmask8 larger = _mm512_cmp_pd_mask(e, old_abs, _CMP_GE_OQ);
    if (!larger) continue;
    const __m512d old = _mm512_loadu_pd(ymax + j), old_t = _mm512_loadu_pd(tmax + j);
    _mm512_storeu_pd(undo[0] + 4 * logged, old);
    _mm512_storeu_pd(undo[1] + 4 * logged, old_abs);
    _mm512_storeu_pd(undo[2] + 4 * logged, old_t);
    undo_at[logged] = j, undo_at[logged + 1] = j + 4;
    logged += 2;
    _mm512_storeu_pd(ymax + j, _mm512_mask_blend_pd(larger, old, dy));
    _mm512_storeu_pd(ymax_abs + j, _mm512_mask_blend_pd(larger, old_abs, e));
    _mm512_storeu_pd(tmax + j, _mm512_mask_blend_pd(larger, old_t, tv));
  }
  _mm512_storeu_si512(out_of_bounds, oob);
  return logged;
}
#endif

/// The lanes of `lanes` (bit l) back to their YMAX, |YMAX| and TMAX before
/// the pass that logged `logged` groups (state_pass_of).
void undo_lanes(unsigned lanes, int W, int logged, double* const* undo, const int* undo_at, double* ymax,
                double* ymax_abs, double* tmax) {
  for (int k = 0; k < logged; ++k)
    for (int c = 0; c < 4; ++c) {
      const int j = undo_at[k] + c;
      if (!(lanes >> (j % W) & 1u)) continue;
      ymax[j] = undo[0][4 * k + c], ymax_abs[j] = undo[1][4 * k + c], tmax[j] = undo[2][4 * k + c];
    }
}

/// RunLoop::after_step's wheel-force extremes for every lane whose bit of
/// `on` is set: for wheel w, F = its force row rows[w] of the lane,
/// max = std::max(max, F) and min = std::min(min, F), written as those
/// functions are defined ((max < F) ? F : max, (F < min) ? F : min: the
/// same value whatever F, NaN included), a row of 4 lanes at once; the other
/// lanes keep theirs. max and min are [wheel][lane].
template <int W>
inline __attribute__((always_inline)) void wheel_pass_of(const double* __restrict force, const int* __restrict rows,
                                                         int wheels, unsigned on, double* __restrict max,
                                                         double* __restrict min) {
  I4 lane_on[W / 4];
  for (int q = 0; q < W / 4; ++q)
    for (int k = 0; k < 4; ++k) lane_on[q][k] = (on >> (4 * q + k) & 1u) ? -1 : 0;
  for (int w = 0; w < wheels; ++w)
    for (int q = 0; q < W / 4; ++q) {
      const int j = w * W + 4 * q;
      const D4 F = load4(force + static_cast<size_t>(rows[w]) * W + 4 * q), a = load4(max + j), b = load4(min + j);
      const I4 up = lane_on[q] & (a < F), down = lane_on[q] & (F < b);
      store4(max + j, (D4)(((I4)F & up) | ((I4)a & ~up)));
      store4(min + j, (D4)(((I4)F & down) | ((I4)b & ~down)));
    }
}

#define RAILCAR_LANE_PASSES(W)                                                                                    \
  RAILCAR_WIDE_LOOP int state_pass##W(const double* y, const double* y0, const double* bound, const double* t,    \
                                      int n, double* ymax, double* ymax_abs, double* tmax, double* const* undo,   \
                                      int* undo_at, std::int64_t* oob) {                                          \
    return state_pass_of<W>(y, y0, bound, t, n, ymax, ymax_abs, tmax, undo, undo_at, oob);                        \
  }                                                                                                               \
  RAILCAR_WIDE_LOOP void wheel_pass##W(const double* force, const int* rows, int wheels, unsigned on, double* max, \
                                       double* min) {                                                             \
    wheel_pass_of<W>(force, rows, wheels, on, max, min);                                                          \
  }
RAILCAR_LANE_PASSES(4)
RAILCAR_LANE_PASSES(8)
#undef RAILCAR_LANE_PASSES

}  // namespace

std::vector<LaneCaseEnd> run_lanes(const std::shared_ptr<const LaneKernel>& kernel, const std::vector<LaneCase>& cases) {
  const int C = static_cast<int>(cases.size());
  std::vector<const Model*> models;
  for (const LaneCase& c : cases) models.push_back(c.model);
  LaneBatch batch(kernel, models);
  const int W = batch.lanes(), n = 2 * models[0]->nq;
  std::vector<LaneCaseEnd> end(C);
  std::vector<std::exception_ptr> error(W);
  std::vector<std::unique_ptr<RunState>> state;
  std::vector<std::unique_ptr<RunLoop>> loop;
  std::vector<RailInput*> rails(W, nullptr);
  std::vector<Data*> data(W, nullptr);
  std::vector<double> y(static_cast<size_t>(n) * W), t(W, 0.0), h(W, cases[0].settings.step);
  batch.active = 0;
  for (int l = 0; l < C; ++l) {
    const LaneCase& c = cases[l];
    state.push_back(std::make_unique<RunState>(*c.model));
    RunState& st = *state.back();
    loop.push_back(std::make_unique<RunLoop>(*c.model, *c.rail, c.settings, st, c.observer));
    rails[l] = c.rail;
    data[l] = &st.data;
    h[l] = c.settings.step;
    if (!loop[l]->more()) continue;  // no step to take
    try {
      start_run(*c.model, st.data, *c.rail, loop[l]->t(), st.y.data());  // Rk4::step's first call
    } catch (...) {
      end[l].error = std::current_exception();
      continue;
    }
    batch.gather(l, st.data);
    batch.active |= 1u << l;
  }
  // The state pass's arrays, [index][lane], as each case's RunLoop has them.
  // Lanes without a case (and cases that never step) carry lane 0's state:
  // finite values, never looked at.
  std::vector<double> pass(5 * y.size(), 0.0);
  double* const y0 = pass.data();
  double* const bound = y0 + y.size();
  double* const ymax = bound + y.size();
  double* const ymax_abs = ymax + y.size();
  double* const tmax = ymax_abs + y.size();
  // The pass's log of the groups it stored (state_pass_of): at most every group of 4 lanes.
  std::vector<double> undo_log(3 * y.size());
  double* const undo[3] = {undo_log.data(), undo_log.data() + y.size(), undo_log.data() + 2 * y.size()};
  std::vector<int> undo_at(y.size() / 4);
  for (int l = 0; l < W; ++l) {
    const int c = l < C ? l : 0;
    const std::vector<double>& yl = state[c]->y;
    for (int i = 0; i < n; ++i) {
      const size_t j = static_cast<size_t>(i) * W + l;
      y[j] = yl[i];
      y0[j] = loop[c]->y0()[i];
      bound[j] = loop[c]->bounds()[i];
    }
  }
  auto state_pass = W == 8 ? &state_pass8 : &state_pass4;
#ifdef RAILCAR_HAVE_AVX512_LOOP
  if (W == 8 && railcar_avx512()) state_pass = &state_pass8_avx512;
#endif
  auto wheel_pass = W == 8 ? &wheel_pass8 : &wheel_pass4;
  // The wheel-force extremes, [wheel][lane], from each case's RunLoop (every
  // case's wheels are the same rows: one layout), back into it when the case leaves.
  const std::vector<int>& wheel_rows = loop[0]->wheel_rows();
  const int wheels = static_cast<int>(wheel_rows.size());
  std::vector<double> wheel_max(static_cast<size_t>(wheels) * W), wheel_min(wheel_max.size());
  for (int l = 0; l < W; ++l)
    for (int w = 0; w < wheels; ++w) {
      const RunOutput& out = loop[l < C ? l : 0]->out;
      wheel_max[static_cast<size_t>(w) * W + l] = out.wheel_force_max[w];
      wheel_min[static_cast<size_t>(w) * W + l] = out.wheel_force_min[w];
    }
  // A case's y and Data out of the batch, once a step, only when something
  // reads them (RunLoop::after_lane_step): the observer, on_state, a
  // failure's report, the end of its run.
  std::vector<char> fetched(W, 0);
  std::vector<std::function<const std::vector<double>&()>> fetch;
  for (int l = 0; l < C; ++l)
    fetch.push_back([&, l]() -> const std::vector<double>& {
      std::vector<double>& yl = state[l]->y;
      if (!fetched[l]) {
        for (int i = 0; i < n; ++i) yl[i] = y[static_cast<size_t>(i) * W + l];
        batch.scatter(l, state[l]->data);
        fetched[l] = 1;
      }
      return yl;
    });
  // A case that leaves the batch: its end state and its YMAX into its RunLoop.
  std::int64_t out_of_bounds[8];
  auto leave = [&](int l) {
    batch.active &= ~(1u << l);
    fetch[l]();
    RunOutput& out = loop[l]->out;
    for (int i = 0; i < n; ++i) {
      const size_t j = static_cast<size_t>(i) * W + l;
      out.ymax[i] = ymax[j];
      out.tmax[i] = tmax[j];
    }
    for (int w = 0; w < wheels; ++w) {
      out.wheel_force_max[w] = wheel_max[static_cast<size_t>(w) * W + l];
      out.wheel_force_min[w] = wheel_min[static_cast<size_t>(w) * W + l];
    }
  };
  const int rail_channels = static_cast<int>(batch.rail_z.size()) / W;
  // The cases' summary metrics as one lane-wide object (one layout, the
  // lanes' accumulators side by side), recorded for every lane in one pass
  // after each step; where the cases' metrics differ in layout, each case's
  // RunLoop records its own, as before.
  std::vector<RunMetrics*> run_metrics(W, nullptr);
  for (int l = 0; l < C; ++l) run_metrics[l] = cases[l].settings.metrics;
  LaneMetrics metrics(run_metrics, W);
  const bool lane_metrics = metrics.usable();
  LaneRk4 rk4(batch);
  double t_new[8];
  while (batch.active) {
    for (int l = 0; l < C; ++l) t[l] = loop[l]->t();
    rk4.step(batch, t.data(), y.data(), h.data(), rails, data, error);
    for (int l = 0; l < W; ++l) t_new[l] = l < C && (batch.active >> l & 1u) ? loop[l]->t_new() : 0.0;
    const int logged =
        state_pass(y.data(), y0, bound, t_new, n, ymax, ymax_abs, tmax, undo, undo_at.data(), out_of_bounds);
    unsigned within = 0;  // bit l: lane l stepped and stayed within its bounds (its RunLoop goes on to after_lane_step)
    unsigned failed = 0;  // bit l: lane l stepped and left its bounds (its YMAX goes back to before the step)
    for (int l = 0; l < W; ++l) {
      const bool stepped = l < C && (batch.active >> l & 1u);
      if (stepped) (out_of_bounds[l] >= 0 ? within : failed) |= 1u << l;
      fetched[l] = 0;
    }
    if (failed) undo_lanes(failed, W, logged, undo, undo_at.data(), ymax, ymax_abs, tmax);
    wheel_pass(batch.force.data(), wheel_rows.data(), wheels, within, wheel_max.data(), wheel_min.data());
    if (lane_metrics) metrics.record(t_new, within, y.data(), batch.force.data(), batch.rail_z.data(), rail_channels);
    for (int l = 0; l < C; ++l) {
      if (!(batch.active >> l & 1u)) continue;
      try {
        bool more;
        if (out_of_bounds[l] < 0) {
          more = loop[l]->after_step(fetch[l]());  // the scalar pass names the state that failed
        } else {
          const StepValues v{y.data() + l, batch.force.data() + l,
                             rail_channels > 0 ? batch.rail_z.data() + l : nullptr, rail_channels, W};
          more = loop[l]->after_lane_step(v, fetch[l], lane_metrics, true);
        }
        if (!more) leave(l);
      } catch (...) {  // an observer that throws ends its case, as it ends run()
        error[l] = std::current_exception();
        batch.active &= ~(1u << l);
      }
    }
  }
  metrics.store();  // each lane's metrics into its case's RunMetrics
  for (int l = 0; l < C; ++l) {
    if (!end[l].error) end[l].error = error[l];
    if (!end[l].error) end[l].output = loop[l]->finish(state[l]->y);
  }
  return end;
}

}  // namespace railcar
