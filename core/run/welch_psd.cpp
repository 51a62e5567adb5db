#include "core/run/welch_psd.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/FFT>

namespace railcar {

std::vector<std::complex<double>> dft(const std::vector<double>& x) {
  // One FFT object a thread, kept: it keeps its plans (the twiddles, a sine
  // and cosine each, which cost about what the transform costs) for each
  // length it has seen, so that a sweep's cases, whose records have one
  // length, make them once. A plan is the same numbers whenever it is made,
  // so the transform's bits are those of a new object's.
  thread_local Eigen::FFT<double> fft = [] {
    Eigen::FFT<double> f;
    f.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    return f;
  }();
  std::vector<std::complex<double>> out;
  fft.fwd(out, x);  // bins 0 .. N/2 (the others are their conjugates)
  return out;
}

WelchPsd welch_psd(const std::vector<double>& x, double dt, int segment) {
  const int n = segment;
  if (n < 2 || static_cast<size_t>(n) > x.size())
    throw std::invalid_argument("welch_psd: the segment (" + std::to_string(n) + " samples) must be 2 .. " +
                                std::to_string(x.size()) + " samples, the record's length");
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("welch_psd: the sample interval must be > 0");
  // Periodic Hann window: w_j = sin^2(pi j / n).
  std::vector<double> w(static_cast<size_t>(n));
  double w2 = 0;
  for (int j = 0; j < n; ++j) {
    const double s = std::sin(std::numbers::pi * j / n);
    w[static_cast<size_t>(j)] = s * s;
    w2 += s * s * s * s;
  }
  WelchPsd r;
  const int bins = n / 2 + 1;
  r.psd.assign(static_cast<size_t>(bins), 0.0);
  std::vector<double> seg(static_cast<size_t>(n));
  const int hop = std::max(1, n / 2);
  for (size_t start = 0; start + static_cast<size_t>(n) <= x.size(); start += static_cast<size_t>(hop)) {
    double mean = 0;
    for (int j = 0; j < n; ++j) mean += x[start + static_cast<size_t>(j)];
    mean /= n;
    for (int j = 0; j < n; ++j) seg[static_cast<size_t>(j)] = w[static_cast<size_t>(j)] * (x[start + static_cast<size_t>(j)] - mean);
    const std::vector<std::complex<double>> X = dft(seg);
    for (int k = 0; k < bins; ++k) r.psd[static_cast<size_t>(k)] += std::norm(X[static_cast<size_t>(k)]);
    ++r.segments;
  }
  // Two-sided density dt |X_k|^2 / sum w^2 (Parseval: sum_k |X_k|^2 = n sum_j x_j^2);
  // one-sided: the bins 0 < k < n/2 carry their negative-frequency twin too.
  r.df = 1.0 / (n * dt);
  r.f.resize(static_cast<size_t>(bins));
  for (int k = 0; k < bins; ++k) {
    const bool single = k == 0 || (n % 2 == 0 && k == n / 2);
    r.psd[static_cast<size_t>(k)] *= (single ? 1.0 : 2.0) * dt / (w2 * r.segments);
    r.f[static_cast<size_t>(k)] = k * r.df;
  }
  return r;
}

}  // namespace railcar
