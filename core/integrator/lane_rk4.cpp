#include "core/integrator/lane_rk4.hpp"
#include "core/integrator/rk4.hpp"

#include <typeinfo>

#include "core/integrator/wide_loop.hpp"

namespace railcar {

namespace {

/// The stage updates of Rk4::step, lane by lane (h per lane): the same
/// expressions on each element, so the same bits; W a constant, so the inner
/// loop over the lanes is one vector operation (with h[0..W) one vector),
/// compiled for AVX2 too (wide_loop.hpp) so that 4 lanes are one register.
template <int W>
inline __attribute__((always_inline)) void half_stage_of(double* __restrict yt, const double* __restrict y,
                                                         const double* __restrict k, const double* __restrict h,
                                                         int n) {
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < W; ++l) yt[i * W + l] = y[i * W + l] + (h[l] * k[i * W + l]) * 0.5;
}
template <int W>
inline __attribute__((always_inline)) void full_stage_of(double* __restrict yt, const double* __restrict y,
                                                         const double* __restrict k, const double* __restrict h,
                                                         int n) {
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < W; ++l) yt[i * W + l] = y[i * W + l] + (h[l] * k[i * W + l]);
}
template <int W>
inline __attribute__((always_inline)) void combine_of(double* __restrict y, const double* __restrict a,
                                                      const double* __restrict b, const double* __restrict c,
                                                      const double* __restrict e, const double* __restrict h, int n) {
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < W; ++l) {
      const int j = i * W + l;
      y[j] = y[j] + h[l] * (a[j] + 2.0 * (b[j] + c[j]) + e[j]) / 6.0;
    }
}
#define RAILCAR_LANE_STAGES(W)                                                                                   \
  RAILCAR_WIDE_LOOP void half_stage##W(double* yt, const double* y, const double* k, const double* h, int n) {   \
    half_stage_of<W>(yt, y, k, h, n);                                                                            \
  }                                                                                                              \
  RAILCAR_WIDE_LOOP void full_stage##W(double* yt, const double* y, const double* k, const double* h, int n) {   \
    full_stage_of<W>(yt, y, k, h, n);                                                                            \
  }                                                                                                              \
  RAILCAR_WIDE_LOOP void combine##W(double* y, const double* a, const double* b, const double* c, const double* e, \
                                    const double* h, int n) {                                                    \
    combine_of<W>(y, a, b, c, e, h, n);                                                                          \
  }
RAILCAR_LANE_STAGES(4)
RAILCAR_LANE_STAGES(8)
#undef RAILCAR_LANE_STAGES
#ifdef RAILCAR_HAVE_AVX512_LOOP
// The 8-lane loops with a row of 8 lanes one AVX-512 register (wide_loop.hpp).
RAILCAR_AVX512_LOOP void half_stage8z(double* yt, const double* y, const double* k, const double* h, int n) {
  half_stage_of<8>(yt, y, k, h, n);
}
RAILCAR_AVX512_LOOP void full_stage8z(double* yt, const double* y, const double* k, const double* h, int n) {
  full_stage_of<8>(yt, y, k, h, n);
}
RAILCAR_AVX512_LOOP void combine8z(double* y, const double* a, const double* b, const double* c, const double* e,
                                   const double* h, int n) {
  combine_of<8>(y, a, b, c, e, h, n);
}
#endif

using Stage = void (*)(double*, const double*, const double*, const double*, int);
using Combine = void (*)(double*, const double*, const double*, const double*, const double*, const double*, int);

}  // namespace

LaneRk4::LaneRk4(const LaneBatch& b) {
  const size_t n = static_cast<size_t>(2 * b.model(0).nq) * b.lanes();
  k1.assign(n, 0.0), k2 = k3 = k4 = ytemp = k1;
  const size_t ns = b.model(0).integrated_slip.size() * b.lanes();
  s0.assign(ns, 0.0), r1 = r2 = r3 = s0;
}

void LaneRk4::step(LaneBatch& b, double* t, double* y, const double* h, const std::vector<RailInput*>& rails,
                   const std::vector<Data*>& data, std::vector<std::exception_ptr>& error) {
  const int W = b.lanes(), n = 2 * b.model(0).nq;
  Stage half = W == 8 ? &half_stage8 : &half_stage4, full = W == 8 ? &full_stage8 : &full_stage4;
  Combine comb = W == 8 ? &combine8 : &combine4;
#ifdef RAILCAR_HAVE_AVX512_LOOP
  if (W == 8 && railcar_avx512()) half = &half_stage8z, full = &full_stage8z, comb = &combine8z;
#endif
  // A lane that failed (its plugin law or rail input threw) leaves the batch.
  auto leave_failed = [&] {
    if (!(b.failed_lanes() & b.active)) return;
    for (int l = 0; l < b.cases(); ++l)
      if ((b.active >> l & 1u) && b.failed_connector(l) >= 0) {
        try {
          b.rethrow_failure(l);
        } catch (...) {
          error[l] = std::current_exception();
        }
        b.active &= ~(1u << l);
      }
  };
  // Each active lane's rail at its time: every lane in one call where the
  // inputs have a lane form (RailInput::update_lanes: straight into the batch),
  // else rails[l] into data[l], then the batch.
  // (The test is made again only where the lanes, their inputs or their Data are not the last step's.)
  if (kind.active != b.active || kind.rails != rails || kind.data != data) {
    kind.active = b.active, kind.rails = rails, kind.data = data;
    kind.first = nullptr;
    kind.one_kind = true;
    for (int l = 0; l < b.cases() && kind.one_kind; ++l) {
      if (!(b.active >> l & 1u)) continue;
      if (!kind.first) kind.first = rails[l];
      kind.one_kind = typeid(*rails[l]) == typeid(*kind.first) && data[l]->track_curve.empty();
    }
  }
  RailInput* const first = kind.first;
  const bool one_kind = kind.one_kind;
  const bool lateral = !b.rail_y.empty();
  const LaneRails into{W, b.rail_z.data(), b.rail_zd.data(), lateral ? b.rail_y.data() : nullptr,
                       lateral ? b.rail_yd.data() : nullptr};
  auto rails_at = [&](const double* time) {
    if (first && one_kind && first->update_lanes(rails.data(), time, b.active, into, error.data())) return;
    for (int l = 0; l < b.cases(); ++l) {
      if (!(b.active >> l & 1u)) continue;
      try {
        sample_rail(*data[l], *rails[l], time[l], false);
        b.gather_rails(l, *data[l]);
      } catch (...) {
        error[l] = std::current_exception();
        b.active &= ~(1u << l);
      }
    }
  };
  const std::vector<int>& slots = b.model(0).integrated_slip;
  const int ns = static_cast<int>(slots.size());
  auto slip = [&](int j, int l) -> double& { return b.slip[static_cast<size_t>(slots[j]) * W + l]; };
  auto rate = [&](int j, int l) { return b.slip_rate[static_cast<size_t>(slots[j]) * W + l]; };
  auto at = [W](std::vector<double>& a, int j, int l) -> double& { return a[static_cast<size_t>(j) * W + l]; };
  for (int j = 0; j < ns; ++j)
    for (int l = 0; l < W; ++l) at(s0, j, l) = slip(j, l);
  // Rk4::step's stages.
  b.derivative(y, k1.data());
  leave_failed();
  for (int j = 0; j < ns; ++j)
    for (int l = 0; l < W; ++l) at(r1, j, l) = rate(j, l), slip(j, l) = at(s0, j, l) + (h[l] * at(r1, j, l)) * 0.5;
  half(ytemp.data(), y, k1.data(), h, n);
  double thalf[8];
  for (int l = 0; l < W; ++l) thalf[l] = t[l] + h[l] * 0.5;
  rails_at(thalf);  // stage 2
  b.derivative(ytemp.data(), k2.data());
  leave_failed();
  for (int j = 0; j < ns; ++j)
    for (int l = 0; l < W; ++l) at(r2, j, l) = rate(j, l), slip(j, l) = at(s0, j, l) + (h[l] * at(r2, j, l)) * 0.5;
  half(ytemp.data(), y, k2.data(), h, n);
  b.derivative(ytemp.data(), k3.data());  // stage 3 reuses stage 2's rail
  leave_failed();
  for (int j = 0; j < ns; ++j)
    for (int l = 0; l < W; ++l) at(r3, j, l) = rate(j, l), slip(j, l) = at(s0, j, l) + (h[l] * at(r3, j, l));
  full(ytemp.data(), y, k3.data(), h, n);
  for (int l = 0; l < W; ++l) t[l] = t[l] + h[l];
  rails_at(t);  // stage 4
  b.derivative(ytemp.data(), k4.data());
  leave_failed();
  for (int j = 0; j < ns; ++j)
    for (int l = 0; l < W; ++l)
      slip(j, l) = at(s0, j, l) + h[l] * (at(r1, j, l) + 2.0 * (at(r2, j, l) + at(r3, j, l)) + rate(j, l)) / 6.0;
  comb(y, k1.data(), k2.data(), k3.data(), k4.data(), h, n);
  b.commit(y);
}

}  // namespace railcar
