#include "fra_psd.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <complex>
#include <cstring>
#include <list>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "fra_psd/shared_fft.hpp"

namespace railcar::fra_psd {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

[[noreturn]] void bad(const std::string& option, const std::string& what) {
  throw std::invalid_argument("fra_psd: option '" + option + "' " + what);
}

// Integral of f over [a, b] by 4-point Gauss-Legendre. A bin is ~5e-4 rad/m
// wide and the PSDs vary on the scale of Omega >= 0.02 rad/m, so the rule's
// error (~(width/Omega)^8) is far below rounding.
template <class F>
double gauss4(F f, double a, double b) {
  static constexpr double x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
  static constexpr double w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                  0.3478548451374538};
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  double sum = 0;
  for (int i = 0; i < 4; ++i) sum += w[i] * f(m + r * x[i]);
  return r * sum;
}

// Uniform in [0, 2 pi) from the top 53 bits of one draw: written out, not
// std::uniform_real_distribution, whose algorithm differs between standard
// libraries (the profile must be the same bit for bit wherever it is built).
double phase_from(std::mt19937_64& rng) { return kTwoPi * (static_cast<double>(rng() >> 11) * 0x1.0p-53); }

}  // namespace

FraClass fra_class(int track_class) {
  // Hamid and Yang (1981), FRA classes 1..6, as tabulated e.g. in Garg and
  // Dukkipati (1984) and Zhai (2020): A_v [cm^2 rad/m], Omega_s, Omega_c [rad/m].
  // A_a, the alignment column, is as that table is commonly reprinted; it was
  // not checked against the FRA report itself (docs/track-inputs.md).
  static constexpr double A_v_cm2[6] = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};
  static constexpr double A_a_cm2[6] = {3.3634, 1.2107, 0.4128, 0.3027, 0.0762, 0.0339};
  static constexpr double Omega_s[6] = {0.6046, 0.9308, 0.8520, 1.1312, 0.8209, 0.4380};
  constexpr double Omega_c = 0.8245;
  if (track_class < 1 || track_class > 6)
    bad("track_class", "must be an FRA class 1..6, got " + std::to_string(track_class));
  const int i = track_class - 1;
  return {A_v_cm2[i] * 1e-4, Omega_s[i], Omega_c, A_a_cm2[i] * 1e-4};  // cm^2 -> m^2
}

double alignment_psd(const FraClass& c, double k, double W) {
  const double Wc2 = c.Omega_c * c.Omega_c;
  return k * c.A_a * Wc2 / (W * W * (W * W + Wc2));
}

double gauge_psd(const FraClass& c, double k, double W) { return crosslevel_psd(c, k, W); }

double vertical_psd(const FraClass& c, double k, double W) {
  const double Wc2 = c.Omega_c * c.Omega_c;
  return k * c.A_v * Wc2 / (W * W * (W * W + Wc2));
}

double crosslevel_psd(const FraClass& c, double k, double W) {
  const double Wc2 = c.Omega_c * c.Omega_c, Ws2 = c.Omega_s * c.Omega_s;
  return 4.0 * k * c.A_v * Wc2 / ((W * W + Wc2) * (W * W + Ws2));
}

FraPsdTrack::FraPsdTrack(const FraPsdOptions& o) : o_(o) {
  FraClass cls = fra_class(o.track_class);
  if (!(o.alignment_roughness >= 0) || !std::isfinite(o.alignment_roughness))
    bad("alignment_roughness", "must be >= 0 (0: the class's)");
  if (o.alignment_roughness > 0) cls.A_a = o.alignment_roughness;
  if (!(o.safety_factor > 0) || !std::isfinite(o.safety_factor)) bad("safety_factor", "must be > 0");
  if (!(o.min_wavelength > 0) || !std::isfinite(o.min_wavelength)) bad("min_wavelength", "must be > 0 m");
  if (!(o.max_wavelength > o.min_wavelength) || !std::isfinite(o.max_wavelength))
    bad("max_wavelength", "must be finite and greater than min_wavelength");
  // Ten steps per shortest wavelength keep the Hermite error below 1e-4 of
  // that wavelength's amplitude (docs/track-inputs.md); also keeps the band
  // well below the table's Nyquist wavenumber pi / h.
  if (!(o.grid_step > 0) || !(o.grid_step <= o.min_wavelength / 10.0))
    bad("grid_step", "must be > 0 and at most min_wavelength / 10");
  if (!(o.repeat_length >= o.max_wavelength) || !(o.repeat_length <= 1e7))
    bad("repeat_length", "must be between max_wavelength and 1e7 m");

  // Table size: the smallest power of two with M h >= repeat_length (FFT size).
  const double h = o.grid_step;
  M_ = 1;
  while (static_cast<double>(M_) * h < o.repeat_length) M_ *= 2;
  if (M_ > (std::size_t{1} << 26)) bad("repeat_length", "/ grid_step needs more than 2^26 table points");
  period_ = static_cast<double>(M_) * h;
  inv_h_ = 1.0 / h;
  inv_M_ = 1.0 / static_cast<double>(M_);  // M is a power of two: exact, u * inv_M == u / M
  line_spacing_ = kTwoPi / period_;

  // Lines Omega_k = k dW on the uniform grid of the period's harmonics (so the
  // tabulated sum is exact and periodic); line k owns the bin
  // [Omega_k - dW/2, Omega_k + dW/2] clipped to the band [Omega_lo, Omega_hi].
  const double W_lo = kTwoPi / o.max_wavelength, W_hi = kTwoPi / o.min_wavelength, dW = line_spacing_;
  const auto k_first = static_cast<std::size_t>(std::floor(W_lo / dW + 0.5));
  const auto k_last = static_cast<std::size_t>(std::ceil(W_hi / dW - 0.5));
  std::mt19937_64 rng(o.lateral ? o.seed ^ kLateralStream : o.seed);
  auto make = [&](auto psd) {
    std::vector<SpectralLine> lines;
    for (std::size_t k = std::max<std::size_t>(k_first, 1); k <= k_last; ++k) {
      const double W = static_cast<double>(k) * dW;
      const double a = std::max(W - 0.5 * dW, W_lo), b = std::min(W + 0.5 * dW, W_hi);
      if (!(b > a)) continue;
      // amplitude^2 / 2 (the mean square of the cosine) = the PSD's bin integral.
      const double power = gauss4(psd, a, b);
      lines.push_back({W, std::sqrt(2.0 * power), phase_from(rng)});
    }
    return lines;
  };
  // Vertical phases first, then crosslevel: both are drawn whatever the
  // switches say, so turning one off leaves the other unchanged.
  // The lateral pair: alignment in the first signal's place, gauge in the second's.
  if (o.lateral) {
    vertical_ = make([&](double W) { return alignment_psd(cls, o.safety_factor, W); });
    crosslevel_ = make([&](double W) { return gauge_psd(cls, o.safety_factor, W); });
  } else {
    vertical_ = make([&](double W) { return vertical_psd(cls, o.safety_factor, W); });
    crosslevel_ = make([&](double W) { return crosslevel_psd(cls, o.safety_factor, W); });
  }
  if (!o.vertical)
    for (auto& l : vertical_) l.amplitude = 0;
  if (!o.crosslevel)
    for (auto& l : crosslevel_) l.amplitude = 0;
  if (o.table == Table::blocks) {
    auto bins = [&](const std::vector<SpectralLine>& lines) {
      std::vector<Bin> b;
      for (const auto& l : lines)
        b.push_back({static_cast<std::size_t>(std::lround(l.omega / dW)), 0.5 * std::polar(l.amplitude, l.phase)});
      return b;
    };
    blocks_ = std::make_unique<NodeBlocks>(M_, dW, bins(vertical_), bins(crosslevel_));
  }
}

bool FraPsdTrack::tabulated() const {
  return blocks_ ? blocks_->blocks_made() > 0 : tabulated_.load(std::memory_order_acquire);
}

std::size_t FraPsdTrack::bytes() const {
  const std::size_t lines = sizeof(SpectralLine) * (vertical_.size() + crosslevel_.size());
  if (blocks_) return lines + blocks_->bytes();
  return lines + (tabulated() ? 2 * M_ * sizeof(std::complex<double>) : 0);
}

void FraPsdTrack::node(std::size_t j, std::complex<double>& v, std::complex<double>& c) const {
  if (blocks_) return blocks_->node(j, v, c);
  tabulate();
  v = v_[j], c = c_[j];
}

void FraPsdTrack::tabulate() const {
  if (tabulated_.load(std::memory_order_acquire)) return;
  std::call_once(tabulating_, [&] {
    // Tabulate value and slope at s_j = j h by inverse FFT. A real cosine sum is
    // the transform of a Hermitian spectrum,
    //   sum_k a_k cos(Omega_k s_j + phi_k) = sum_k (C_k e^{2 pi i j k / M} + conj(C_k) e^{-2 pi i j k / M}),
    // C_k = a_k e^{i phi_k} / 2 (line k at bin k, its conjugate at bin M - k;
    // k < M / 2, the band being below the table's Nyquist wavenumber), so a
    // signal's value and slope come out of one complex transform as its real
    // and imaginary parts. One transform per signal, so that switching one
    // signal off leaves the other's tables unchanged bit for bit.
    const double dW = line_spacing_;
    auto transform = [&](const std::vector<SpectralLine>& lines, std::vector<std::complex<double>>& out) {
      std::vector<std::complex<double>> spectrum(M_);
      const std::complex<double> i(0.0, 1.0);
      for (const auto& l : lines) {
        const auto k = static_cast<std::size_t>(std::lround(l.omega / dW));
        const std::complex<double> C = 0.5 * std::polar(l.amplitude, l.phase);
        const std::complex<double> D = std::complex<double>(0.0, l.omega) * C;  // d/ds of e^{i Omega s}
        spectrum[k] += C + i * D;                                // value + i slope
        spectrum[M_ - k] += std::conj(C) + i * std::conj(D);
      }
      inverse_fft(out, spectrum);
    };
    transform(vertical_, v_);
    transform(crosslevel_, c_);
    tabulated_.store(true, std::memory_order_release);
  });
}

void FraPsdTrack::cell(std::size_t j, double* cell) const {
  // Cell j's cubic Hermite interpolant in powers of t = s / h - j, for the
  // rails (z_left = v - c/2, z_right = v + c/2): the same cubic as the Hermite
  // basis form, evaluated by Horner with a third of the operations.
  const double h = o_.grid_step;
  const std::size_t next = j + 1 < M_ ? j + 1 : 0;  // node M is node 0 (periodic)
  std::complex<double> v0, c0, v1, c1;
  node(j, v0, c0);
  node(next, v1, c1);
  auto cubic = [&](std::complex<double> a, std::complex<double> b, double* c) {
    const double z0 = a.real(), z1 = b.real(), hd0 = h * a.imag(), hd1 = h * b.imag();
    c[0] = z0;
    c[1] = hd0;
    c[2] = 3.0 * (z1 - z0) - (2.0 * hd0 + hd1);
    c[3] = 2.0 * (z0 - z1) + (hd0 + hd1);
  };
  double v[4], c[4];
  cubic(v0, v1, v);
  cubic(c0, c1, c);
  for (int p = 0; p < 4; ++p) {
    cell[2 * p] = v[p] - 0.5 * c[p];      // left
    cell[2 * p + 1] = v[p] + 0.5 * c[p];  // right
  }
}

const std::vector<double>& FraPsdTrack::vertical_table() const {
  std::call_once(listed_, [&] {
    zv_.resize(M_ + 1);
    zc_.resize(M_ + 1);
    for (std::size_t j = 0; j < M_; ++j) {
      std::complex<double> v, c;
      node(j, v, c);
      zv_[j] = v.real(), zc_[j] = c.real();
    }
    zv_[M_] = zv_[0], zc_[M_] = zc_[0];
  });
  return zv_;
}

const std::vector<double>& FraPsdTrack::crosslevel_table() const {
  (void)vertical_table();  // both are listed together
  return zc_;
}

namespace {

using Pair = double __attribute__((vector_size(2 * sizeof(double))));

}  // namespace

// The rails at s: the cell from `window` (cells first .. first + count - 1) if
// it is there, otherwise formed from the tables; inline in at() and sample().
inline RailPoint FraPsdTrack::evaluate(double s, const double* window, long first, long count) const {
  double u = s * inv_h_;
  const double Md = static_cast<double>(M_);
  // Within the first period (every s of an ordinary run) floor(u / M) is 0 and
  // the reduction would subtract 0: skip its dependent chain.
  if (!(u >= 0.0 && u < Md)) u -= Md * std::floor(u * inv_M_);
  // 0 <= u <= M here: a signed conversion, which needs no unsigned fix-up.
  auto j = static_cast<long>(u);
  if (j >= static_cast<long>(M_)) j = static_cast<long>(M_) - 1;  // u rounded up to M
  const double t = u - static_cast<double>(j);
  double formed[8];
  const double* c;  // c_p of the left rail at 2 p, of the right at 2 p + 1
  if (j >= first && j - first < count) {
    c = window + 8 * (j - first);
  } else {
    cell(static_cast<std::size_t>(j), formed);
    c = formed;
  }
  // z = c0 + t (c1 + t (c2 + t c3)); dz/ds = (c1 + t (2 c2 + 3 c3 t)) / h, for
  // both rails at once: their coefficients are adjacent, so each c_p is one
  // 2-wide vector, lane 0 the left rail and lane 1 the right (GCC's and
  // Clang's vector extension; the same operations in the same order per lane).
  Pair c0, c1, c2, c3;
  std::memcpy(&c0, c, sizeof c0);
  std::memcpy(&c1, c + 2, sizeof c1);
  std::memcpy(&c2, c + 4, sizeof c2);
  std::memcpy(&c3, c + 6, sizeof c3);
  const Pair z = c0 + t * (c1 + t * (c2 + t * c3));
  const Pair slope = (c1 + t * (2.0 * c2 + 3.0 * c3 * t)) * inv_h_;
  RailPoint p;
  p.left_z = z[0], p.left_slope = slope[0];
  p.right_z = z[1], p.right_slope = slope[1];
  return p;
}

RailPoint FraPsdTrack::at(double s) const { return evaluate(s, nullptr, 0, 0); }

void FraPsdTrack::sample(const double* s, int n, RailPoint* out) const {
  for (int i = 0; i < n; ++i) out[i] = evaluate(s[i], nullptr, 0, 0);
}

FraPsdWindow::FraPsdWindow(std::shared_ptr<const FraPsdTrack> track, double first_s, double last_s)
    : t_(std::move(track)) {
  // The cells of [first_s, last_s] within one period; a run longer than the
  // period keeps the cells from its first distance to the period's end, and
  // the rest is formed as sampled.
  const long M = static_cast<long>(t_->cells());
  double u0 = std::floor(first_s * t_->inv_h_);
  const double u1 = std::floor(last_s * t_->inv_h_) + 1.0;
  if (!(u1 > u0) || !std::isfinite(u0) || !std::isfinite(u1)) return;
  if (u0 < 0.0 && u1 > 0.0) u0 = 0.0;  // a start before 0: the cells from 0 on (the few before are formed)
  const double lo = u0 - static_cast<double>(M) * std::floor(u0 * t_->inv_M_);  // in [0, M)
  first_ = std::min(static_cast<long>(lo), M - 1);
  count_ = std::min(static_cast<long>(u1 - u0) + 1, M - first_);
}

void FraPsdWindow::form() const {
  if (formed_.load(std::memory_order_acquire)) return;
  std::call_once(forming_, [&] {
    cells_.resize(8 * static_cast<std::size_t>(count_));
    for (long j = 0; j < count_; ++j) t_->cell(static_cast<std::size_t>(first_ + j), &cells_[8 * j]);
    formed_.store(true, std::memory_order_release);
  });
}

RailPoint FraPsdWindow::at(double s) const {
  form();
  return t_->evaluate(s, cells_.data(), first_, count_);
}

namespace {

// Four doubles (and four int32 cell indices) as one GCC vector: one AVX2
// register in that clone, two SSE2 registers in the baseline one; each
// element's operations are its own, so each distance gets evaluate()'s bits.
typedef double D4 __attribute__((vector_size(4 * sizeof(double))));
typedef double D2 __attribute__((vector_size(2 * sizeof(double))));
typedef std::int32_t J4 __attribute__((vector_size(4 * sizeof(std::int32_t))));
static_assert(sizeof(RailPoint) == 8 * sizeof(double) && offsetof(RailPoint, left_slope) == sizeof(double) &&
                  offsetof(RailPoint, right_z) == 2 * sizeof(double) &&
                  offsetof(RailPoint, right_slope) == 3 * sizeof(double),
              "sample_cells writes a RailPoint's first four fields as one vector");

}  // namespace

// Compiled twice, for AVX2 and for the x86-64 baseline, the loader picking
// one for the CPU (GCC target_clones, as core/integrator/wide_loop.hpp): the
// same IEEE operations in the same order either way (-ffp-contract=off holds
// in both; AVX2 has no fused multiply-add). Off under AddressSanitizer, whose
// start-up does not mix with the clone resolver.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define FRA_PSD_WIDE_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define FRA_PSD_WIDE_LOOP
#endif
// The vectors never cross a call (the lambda below is inlined): no ABI note
// (-Wpsabi, which GCC gives at the end of the file, so not popped).
#pragma GCC diagnostic ignored "-Wpsabi"
FRA_PSD_WIDE_LOOP void FraPsdWindow::sample_cells(const FraPsdTrack& tr, const double* cells, long first, long count,
                                                  const double* s, int n, RailPoint* out) {
  const double inv_h = tr.inv_h_;
  // u in [first, first + count) is within the first period too ([0, M): the
  // window is a part of it), so evaluate() would skip the periodic reduction,
  // take j = (long)u (< M: no clamp) and find cell j in the window; the
  // window's bounds as doubles are exact (count <= M <= 2^26).
  const double lo = static_cast<double>(first), hi = static_cast<double>(first + count);
  for (int i = 0; i < n; i += 4) {
    const int m = n - i < 4 ? n - i : 4;
    D4 sv;
    if (m == 4) {
      std::memcpy(&sv, s + i, sizeof sv);
    } else {  // a short last group repeats its last distance
      for (int k = 0; k < 4; ++k) sv[k] = s[i + (k < m ? k : m - 1)];
    }
    const D4 u = sv * inv_h;
    const auto inside = (u >= lo) & (u < hi);
    if (!(inside[0] & inside[1] & inside[2] & inside[3])) {
      for (int k = 0; k < m; ++k) out[i + k] = tr.evaluate(s[i + k], cells, first, count);
      continue;
    }
    // 0 <= u < M <= 2^26: truncation to int32 is (long)u's.
    const J4 j = __builtin_convertvector(u, J4);
    const D4 t = u - __builtin_convertvector(j, D4);
    // Two distances a vector: [left, right] of the first and of the second,
    // each c_p from its cell (8 doubles, FraPsdTrack::cell) and t broadcast
    // per distance; then evaluate()'s Horner forms, lane by lane.
    for (int k = 0; k < m; k += 2) {
      const double* a = cells + 8 * (static_cast<long>(j[k]) - first);
      const double* b = cells + 8 * (static_cast<long>(j[k + 1]) - first);
      auto pair = [](const double* x, const double* y) {  // [x[0], x[1], y[0], y[1]]
        D2 p, q;
        std::memcpy(&p, x, sizeof p);
        std::memcpy(&q, y, sizeof q);
        return __builtin_shufflevector(p, q, 0, 1, 2, 3);
      };
      const D4 c0 = pair(a, b), c1 = pair(a + 2, b + 2), c2 = pair(a + 4, b + 4), c3 = pair(a + 6, b + 6);
      const D4 tt = __builtin_shufflevector(t, t, 0, 0, 1, 1);
      const D4 tk = k == 0 ? tt : __builtin_shufflevector(t, t, 2, 2, 3, 3);
      const D4 z = c0 + tk * (c1 + tk * (c2 + tk * c3));
      const D4 slope = (c1 + tk * (2.0 * c2 + 3.0 * c3 * tk)) * inv_h;
      const D4 first_point = __builtin_shufflevector(z, slope, 0, 4, 1, 5);   // left z, left slope, right z, right slope
      const D4 second_point = __builtin_shufflevector(z, slope, 2, 6, 3, 7);
      const D4 zero = {0.0, 0.0, 0.0, 0.0};  // the lateral fields: a vertical track's 0
      char* p = reinterpret_cast<char*>(out + i + k);
      std::memcpy(p, &first_point, sizeof first_point);
      std::memcpy(p + sizeof first_point, &zero, sizeof zero);
      if (k + 1 < m) {
        std::memcpy(p + sizeof(RailPoint), &second_point, sizeof second_point);
        std::memcpy(p + sizeof(RailPoint) + sizeof second_point, &zero, sizeof zero);
      }
    }
  }
}
void FraPsdWindow::sample(const double* s, int n, RailPoint* out) const {
  form();
  sample_cells(*t_, cells_.data(), first_, count_, s, n, out);
}

void FraPsdWindow::sample_lanes(const RailProfile* const* profiles, int lanes, const double* s, int n,
                                RailPoint* out) const {
  // Consecutive lanes on one track (a Monte Carlo batch: one seed at several
  // speeds) are one pass over their distances, s[l n + i] being contiguous,
  // through the widest of their windows: a cell is the track's whichever
  // window holds it (FraPsdTrack::cell; a cell outside it is formed as
  // sampled, as at() does), so each lane gets its own window's bits.
  int l = 0;
  while (l < lanes) {
    if (!profiles[l]) {
      ++l;
      continue;
    }
    const auto* w = static_cast<const FraPsdWindow*>(profiles[l]);  // the host's contract: this class
    w->form();
    const FraPsdWindow* widest = w;
    int end = l + 1;
    for (; end < lanes && profiles[end]; ++end) {
      const auto* x = static_cast<const FraPsdWindow*>(profiles[end]);
      if (x->t_ != w->t_) break;
      x->form();
      if (x->count_ > widest->count_) widest = x;
    }
    sample_cells(*w->t_, widest->cells_.data(), widest->first_, widest->count_, s + static_cast<long>(l) * n,
                 (end - l) * n, out + static_cast<long>(l) * n);
    l = end;
  }
}

namespace {

/// The rows from lane `offset` on (a null field stays null).
RailRows rows_from(const RailRows& r, long offset) {
  auto at = [offset](double* p) { return p ? p + offset : nullptr; };
  return {r.rate ? r.rate + offset : nullptr,
          at(r.left_z),
          at(r.left_slope),
          at(r.right_z),
          at(r.right_slope),
          at(r.left_y),
          at(r.left_y_slope),
          at(r.right_y),
          at(r.right_y_slope),
          r.axle_stride};
}

/// The lateral rows of `at` on, `width` lanes, where they are wanted: a
/// vertical window's 0 (sample()'s RailPoint), the slopes' times the lanes'
/// rates where given (rate[l] * 0.0, the product the host would form).
inline void zero_lateral(const RailRows& out, long at, int width) {
  for (double* p : {out.left_y, out.right_y})
    if (p) std::fill(p + at, p + at + width, 0.0);
  for (double* p : {out.left_y_slope, out.right_y_slope})
    if (p)
      for (int k = 0; k < width; ++k) p[at + k] = out.rate ? out.rate[k] * 0.0 : 0.0;
}

}  // namespace

void FraPsdWindow::row_entry(const FraPsdWindow& w, double s, int i, int k, const RailRows& out) {
  const RailPoint p = w.t_->evaluate(s, w.cells_.data(), w.first_, w.count_);  // at()'s own
  const long at = i * out.axle_stride + k;
  auto rated = [&](double slope) { return out.rate ? out.rate[k] * slope : slope; };
  out.left_z[at] = p.left_z, out.left_slope[at] = rated(p.left_slope);
  out.right_z[at] = p.right_z, out.right_slope[at] = rated(p.right_slope);
  if (out.left_y) out.left_y[at] = p.left_y;
  if (out.left_y_slope) out.left_y_slope[at] = rated(p.left_y_slope);
  if (out.right_y) out.right_y[at] = p.right_y;
  if (out.right_y_slope) out.right_y_slope[at] = rated(p.right_y_slope);
}

// A row of 4 lanes of one axle: each lane's distance u = s / h in its own
// window (else evaluate() for the row's lanes, one by one), its cell's 8
// coefficients loaded whole (two vectors of 4: c0, c1 of the left and right
// rails, then c2, c3) and the 4 lanes' cells transposed, so that each
// coefficient of each rail is one vector of the 4 lanes; then evaluate()'s
// Horner forms on them, each lane its own t and 1/h. The same operations as
// evaluate() on each lane (-ffp-contract=off holds in both clones).
FRA_PSD_WIDE_LOOP void FraPsdWindow::rows4(const FraPsdWindow* const* w, const double* s, long s_stride, int n,
                                           const RailRows& out) {
  // Each lane's 1/h, window and cells, as arrays first (then one load a
  // vector: element by element into a register is a chain of inserts).
  double inv_h_of[4], lo_of[4], hi_of[4], rate_of[4];
  const double* cells[4];
  long first[4];
  for (int k = 0; k < 4; ++k) {
    inv_h_of[k] = w[k]->t_->inv_h_;
    first[k] = w[k]->first_;
    lo_of[k] = static_cast<double>(w[k]->first_), hi_of[k] = static_cast<double>(w[k]->first_ + w[k]->count_);
    cells[k] = w[k]->cells_.data();
    rate_of[k] = out.rate ? out.rate[k] : 1.0;
  }
  D4 inv_h, lo, hi, rate;
  std::memcpy(&inv_h, inv_h_of, sizeof inv_h);
  std::memcpy(&lo, lo_of, sizeof lo);
  std::memcpy(&hi, hi_of, sizeof hi);
  std::memcpy(&rate, rate_of, sizeof rate);
  const bool rated = out.rate != nullptr;
  double* __restrict left_z = out.left_z;
  double* __restrict left_slope = out.left_slope;
  double* __restrict right_z = out.right_z;
  double* __restrict right_slope = out.right_slope;
  const long stride = out.axle_stride;
  auto load = [](const double* p) {
    D4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  auto store = [](double* p, D4 v) { std::memcpy(p, &v, sizeof v); };
  // [r0[i], r1[i], r2[i], r3[i]] for i = 0..3: the 4 x 4 transpose.
  auto transpose = [](D4 r0, D4 r1, D4 r2, D4 r3, D4& c0, D4& c1, D4& c2, D4& c3) {
    const D4 t0 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6), t1 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);
    const D4 t2 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6), t3 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);
    c0 = __builtin_shufflevector(t0, t2, 0, 1, 4, 5), c1 = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    c2 = __builtin_shufflevector(t0, t2, 2, 3, 6, 7), c3 = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
  };
  for (int i = 0; i < n; ++i) {
    const double* si = s + i * s_stride;
    const long at = i * stride;
    const D4 u = load(si) * inv_h;
    const auto inside = (u >= lo) & (u < hi);
    if (!(inside[0] & inside[1] & inside[2] & inside[3])) {
      for (int k = 0; k < 4; ++k) row_entry(*w[k], si[k], i, k, out);
      continue;
    }
    // 0 <= u < M <= 2^26: truncation to int32 is (long)u's (sample_cells).
    const J4 j = __builtin_convertvector(u, J4);
    const D4 t = u - __builtin_convertvector(j, D4);
    const double* a0 = cells[0] + 8 * (static_cast<long>(j[0]) - first[0]);
    const double* a1 = cells[1] + 8 * (static_cast<long>(j[1]) - first[1]);
    const double* a2 = cells[2] + 8 * (static_cast<long>(j[2]) - first[2]);
    const double* a3 = cells[3] + 8 * (static_cast<long>(j[3]) - first[3]);
    // c[p]: slot p of the lanes' cells (2 q: c_q of the left rail, 2 q + 1: of the right).
    D4 c[8];
    transpose(load(a0), load(a1), load(a2), load(a3), c[0], c[1], c[2], c[3]);
    transpose(load(a0 + 4), load(a1 + 4), load(a2 + 4), load(a3 + 4), c[4], c[5], c[6], c[7]);
    store(left_z + at, c[0] + t * (c[2] + t * (c[4] + t * c[6])));
    store(right_z + at, c[1] + t * (c[3] + t * (c[5] + t * c[7])));
    const D4 slope_left = (c[2] + t * (2.0 * c[4] + 3.0 * c[6] * t)) * inv_h;
    const D4 slope_right = (c[3] + t * (2.0 * c[5] + 3.0 * c[7] * t)) * inv_h;
    store(left_slope + at, rated ? rate * slope_left : slope_left);
    store(right_slope + at, rated ? rate * slope_right : slope_right);
  }
  for (int i = 0; i < n; ++i) zero_lateral(out, i * stride, 4);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define FRA_PSD_HAVE_AVX512 1
// rows4's pass on a row of 8 lanes, one AVX-512 register (512-bit vectors,
// as the host's RAILCAR_AVX512_LOOP passes: core/integrator/wide_loop.hpp),
// called only where the CPU has AVX-512F. AVX-512F has fused multiply-adds;
// -ffp-contract=off keeps every product and sum rounded on its own here too.
typedef double D8 __attribute__((vector_size(8 * sizeof(double))));
typedef std::int32_t J8 __attribute__((vector_size(8 * sizeof(std::int32_t))));
typedef std::int64_t I8 __attribute__((vector_size(8 * sizeof(std::int64_t))));
__attribute__((target("avx512f,prefer-vector-width=512"))) void FraPsdWindow::rows8_avx512(
    const FraPsdWindow* const* w, const double* s, long s_stride, int n, const RailRows& out) {
  // Each lane's 1/h, window and cells, as arrays first (then one load a
  // vector: element by element into a register is a chain of inserts).
  double inv_h_of[8], lo_of[8], hi_of[8], rate_of[8];
  const double* cells[8];
  long first[8];
  for (int k = 0; k < 8; ++k) {
    inv_h_of[k] = w[k]->t_->inv_h_;
    first[k] = w[k]->first_;
    lo_of[k] = static_cast<double>(w[k]->first_), hi_of[k] = static_cast<double>(w[k]->first_ + w[k]->count_);
    cells[k] = w[k]->cells_.data();
    rate_of[k] = out.rate ? out.rate[k] : 1.0;
  }
  D8 inv_h, lo, hi, rate;
  std::memcpy(&inv_h, inv_h_of, sizeof inv_h);
  std::memcpy(&lo, lo_of, sizeof lo);
  std::memcpy(&hi, hi_of, sizeof hi);
  std::memcpy(&rate, rate_of, sizeof rate);
  const bool rated = out.rate != nullptr;
  double* __restrict left_z = out.left_z;
  double* __restrict left_slope = out.left_slope;
  double* __restrict right_z = out.right_z;
  double* __restrict right_slope = out.right_slope;
  const long stride = out.axle_stride;
  auto load = [](const double* p) {
    D8 v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  auto store = [](double* p, D8 v) { std::memcpy(p, &v, sizeof v); };
  for (int i = 0; i < n; ++i) {
    const double* si = s + i * s_stride;
    const long at = i * stride;
    const D8 u = load(si) * inv_h;
    // Every lane inside its window: u >= lo and u < hi, ordered (false on NaN), as rows4's test.
    const I8 inside = (u >= lo) & (u < hi);
    const I8 half = inside & __builtin_shufflevector(inside, inside, 4, 5, 6, 7, 0, 1, 2, 3);
    if (!(half[0] & half[1] & half[2] & half[3])) {
      for (int k = 0; k < 8; ++k) row_entry(*w[k], si[k], i, k, out);
      continue;
    }
    const J8 j = __builtin_convertvector(u, J8);
    const D8 t = u - __builtin_convertvector(j, D8);
    D8 r[8];  // lane k's cell
    for (int k = 0; k < 8; ++k) r[k] = load(cells[k] + 8 * (static_cast<long>(j[k]) - first[k]));
    // The 8 x 8 transpose: c[p] = slot p of every lane's cell.
    D8 a[8], b[8], c[8];
    for (int k = 0; k < 8; k += 2) {
      a[k] = __builtin_shufflevector(r[k], r[k + 1], 0, 8, 2, 10, 4, 12, 6, 14);
      a[k + 1] = __builtin_shufflevector(r[k], r[k + 1], 1, 9, 3, 11, 5, 13, 7, 15);
    }
    for (int k = 0; k < 8; k += 4)
      for (int q = 0; q < 2; ++q) {
        b[k + q] = __builtin_shufflevector(a[k + q], a[k + q + 2], 0, 1, 8, 9, 4, 5, 12, 13);
        b[k + q + 2] = __builtin_shufflevector(a[k + q], a[k + q + 2], 2, 3, 10, 11, 6, 7, 14, 15);
      }
    for (int q = 0; q < 4; ++q) {
      c[q] = __builtin_shufflevector(b[q], b[q + 4], 0, 1, 2, 3, 8, 9, 10, 11);
      c[q + 4] = __builtin_shufflevector(b[q], b[q + 4], 4, 5, 6, 7, 12, 13, 14, 15);
    }
    store(left_z + at, c[0] + t * (c[2] + t * (c[4] + t * c[6])));
    store(right_z + at, c[1] + t * (c[3] + t * (c[5] + t * c[7])));
    const D8 slope_left = (c[2] + t * (2.0 * c[4] + 3.0 * c[6] * t)) * inv_h;
    const D8 slope_right = (c[3] + t * (2.0 * c[5] + 3.0 * c[7] * t)) * inv_h;
    store(left_slope + at, rated ? rate * slope_left : slope_left);
    store(right_slope + at, rated ? rate * slope_right : slope_right);
  }
  for (int i = 0; i < n; ++i) zero_lateral(out, i * stride, 8);
}
#endif

void FraPsdWindow::rows_of(const FraPsdWindow* const* w, int m, const double* s, long s_stride, int n,
                           const RailRows& out) {
  auto all = [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k)
      if (!w[k]) return false;
    return true;
  };
#ifdef FRA_PSD_HAVE_AVX512
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  if (m == 8 && avx512 && all(0, 8)) return rows8_avx512(w, s, s_stride, n, out);
#endif
  int k = 0;
  for (; k + 4 <= m; k += 4)
    if (all(k, k + 4)) rows4(w + k, s + k, s_stride, n, rows_from(out, k));
    else
      for (int q = k; q < k + 4; ++q)
        if (w[q])
          for (int i = 0; i < n; ++i) row_entry(*w[q], s[i * s_stride + q], i, q, out);
  for (; k < m; ++k)
    if (w[k])
      for (int i = 0; i < n; ++i) row_entry(*w[k], s[i * s_stride + k], i, k, out);
}

bool FraPsdWindow::sample_lane_rows(const RailProfile* const* profiles, int lanes, const double* s, int n,
                                    const RailRows& out) const {
  // Each lane through its own window (a cell is the track's whichever window
  // holds it, so each lane gets its sample()'s bits), 8 lanes at a time.
  for (int l0 = 0; l0 < lanes; l0 += 8) {
    const int m = std::min(8, lanes - l0);
    const FraPsdWindow* w[8] = {};
    for (int k = 0; k < m; ++k) {
      w[k] = static_cast<const FraPsdWindow*>(profiles[l0 + k]);  // the host's contract: this class (or null)
      if (w[k]) w[k]->form();
    }
    rows_of(w, m, s + l0, lanes, n, rows_from(out, l0));
  }
  return true;
}

// The lateral track's evaluate() gives left = a - g/2, right = a + g/2 (the
// crosslevel convention c = right - left); the gauge widens to the left, so
// y_left = a + g/2 is its right lane and y_right = a - g/2 its left.
void FraPsdRails::lateral_from(const RailPoint& lat, RailPoint& p) {
  p.left_y = lat.right_z, p.left_y_slope = lat.right_slope;
  p.right_y = lat.left_z, p.right_y_slope = lat.left_slope;
}

RailPoint FraPsdRails::at(double s) const {
  RailPoint p = v_->at(s);
  lateral_from(l_->at(s), p);
  return p;
}

void FraPsdRails::sample(const double* s, int n, RailPoint* out) const {
  v_->sample(s, n, out);
  // In chunks on the stack: one profile may be sampled by several threads (a sweep's cases).
  constexpr int kChunk = 16;
  RailPoint lat[kChunk];
  for (int i0 = 0; i0 < n; i0 += kChunk) {
    const int m = std::min(kChunk, n - i0);
    l_->sample(s + i0, m, lat);
    for (int i = 0; i < m; ++i) lateral_from(lat[i], out[i0 + i]);
  }
}

void FraPsdRails::sample_lanes(const RailProfile* const* profiles, int lanes, const double* s, int n,
                               RailPoint* out) const {
  // Every non-null profiles[l] is a FraPsdRails (the host's contract).
  auto rails = [&](int l) { return static_cast<const FraPsdRails*>(profiles[l]); };
  // In groups of lanes whose lateral samples fit a chunk on the stack (one
  // profile may be sampled by several threads); a lane of more axles than a
  // chunk holds is sampled on its own.
  constexpr int kChunk = 64;
  if (n > kChunk) {
    RailProfile::sample_lanes(profiles, lanes, s, n, out);
    return;
  }
  const int per = kChunk / n;
  const RailProfile* v[kChunk];
  const RailProfile* lat[kChunk];
  RailPoint lateral[kChunk];
  for (int l0 = 0; l0 < lanes; l0 += per) {
    const int m = std::min(per, lanes - l0);
    const RailProfile* first_v = nullptr;
    for (int k = 0; k < m; ++k) {
      const FraPsdRails* r = rails(l0 + k);
      v[k] = r ? r->v_.get() : nullptr;
      lat[k] = r ? r->l_.get() : nullptr;
      if (!first_v && r) first_v = v[k];
    }
    if (!first_v) continue;
    const double* sl = s + static_cast<long>(l0) * n;
    RailPoint* o = out + static_cast<long>(l0) * n;
    first_v->sample_lanes(v, m, sl, n, o);
    first_v->sample_lanes(lat, m, sl, n, lateral);  // the lateral windows are FraPsdWindows too
    for (int k = 0; k < m; ++k)
      if (lat[k])
        for (int i = 0; i < n; ++i) lateral_from(lateral[k * n + i], o[k * n + i]);
  }
}

namespace {

bool same(const FraPsdOptions& a, const FraPsdOptions& b) {
  return a.track_class == b.track_class && a.seed == b.seed && a.min_wavelength == b.min_wavelength &&
         a.max_wavelength == b.max_wavelength && a.safety_factor == b.safety_factor && a.grid_step == b.grid_step &&
         a.repeat_length == b.repeat_length && a.vertical == b.vertical && a.crosslevel == b.crosslevel &&
         a.table == b.table && a.lateral == b.lateral && a.alignment_roughness == b.alignment_roughness;
}

}  // namespace

/// One FraPsdTrack per options, for the process: its tables depend on the
/// options alone, not on the run (speed, duration: it is periodic and defined
/// everywhere), so a seed's lines and the blocks its runs sampled are made once
/// per process: by a sweep's plan (its check of a grid point samples the rails
/// at rest) and reused by that point's cases, however many other seeds come
/// between. Kept: the most recent tracks up to kKeptBytes of lines and tables
/// (a 10 km period's blocks of one run about 0.6 MB, its whole table with
/// `table = period` 8 MB), and any other still in use by a profile.
std::shared_ptr<const FraPsdTrack> shared_track(const FraPsdOptions& o) {
  static std::mutex mutex;
  static std::list<std::shared_ptr<const FraPsdTrack>> made;  // most recent first
  static std::list<std::weak_ptr<const FraPsdTrack>> alive;   // every one made, while in use
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto it = made.begin(); it != made.end(); ++it)
      if (same((*it)->options(), o)) {
        made.splice(made.begin(), made, it);
        return made.front();
      }
    for (auto it = alive.begin(); it != alive.end();) {
      auto t = it->lock();
      if (!t) {
        it = alive.erase(it);
        continue;
      }
      if (same(t->options(), o)) return t;
      ++it;
    }
  }
  auto t = std::make_shared<const FraPsdTrack>(o);  // outside the lock; throws for bad options
  std::lock_guard<std::mutex> lock(mutex);
  made.push_front(t);
  alive.push_back(t);
  // The most recent first, up to the budget (at least the new one).
  std::size_t bytes = 0;
  for (auto it = made.begin(); it != made.end();) {
    bytes += (*it)->bytes();
    if (it != made.begin() && bytes > kKeptBytes)
      it = made.erase(it);
    else
      ++it;
  }
  return t;
}

}  // namespace railcar::fra_psd
