// Test helpers: Welch PSD estimate and the chi-square band it should lie in.
// Kept independent of the generators (its own radix-2 FFT) so that a bug in a
// generator's synthesis cannot hide behind the same bug in the check.
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace railcar::test {

/// In-place iterative radix-2 FFT, X_k = sum_n x_n e^{-2 pi i n k / N}; N a power of 2.
inline void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  if (n == 0 || (n & (n - 1)) != 0) throw std::invalid_argument("fft: size must be a power of 2");
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = -2.0 * std::numbers::pi / static_cast<double>(len);
    for (std::size_t i = 0; i < n; i += len)
      for (std::size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> w = std::polar(1.0, ang * static_cast<double>(k));
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
  }
}

/// Welch estimate of the one-sided PSD [unit^2/(rad/m)] of x sampled every ds
/// [m]: segments of `nseg` samples (power of 2), 50 % overlap, periodic Hann
/// window, segment mean removed. Bin j is at Omega_j = 2 pi j / (nseg ds),
/// j = 0..nseg/2. `segments` receives the number of segments averaged.
struct WelchResult {
  std::vector<double> omega, psd;
  std::size_t segments = 0;
};

inline WelchResult welch(const std::vector<double>& x, double ds, std::size_t nseg) {
  if (x.size() < nseg) throw std::invalid_argument("welch: record shorter than a segment");
  std::vector<double> w(nseg);
  double w2 = 0;
  for (std::size_t n = 0; n < nseg; ++n) {
    const double s = std::sin(std::numbers::pi * static_cast<double>(n) / static_cast<double>(nseg));
    w[n] = s * s;
    w2 += w[n] * w[n];
  }
  WelchResult r;
  r.psd.assign(nseg / 2 + 1, 0.0);
  std::vector<std::complex<double>> buf(nseg);
  for (std::size_t start = 0; start + nseg <= x.size(); start += nseg / 2) {
    double mean = 0;
    for (std::size_t n = 0; n < nseg; ++n) mean += x[start + n];
    mean /= static_cast<double>(nseg);
    for (std::size_t n = 0; n < nseg; ++n) buf[n] = w[n] * (x[start + n] - mean);
    fft(buf);
    for (std::size_t j = 0; j <= nseg / 2; ++j) r.psd[j] += std::norm(buf[j]);
    ++r.segments;
  }
  // One-sided in cycles/m: 2 ds |X|^2 / sum w^2; per rad/m: divide by 2 pi.
  const double scale = 2.0 * ds / (w2 * 2.0 * std::numbers::pi * static_cast<double>(r.segments));
  r.omega.resize(r.psd.size());
  for (std::size_t j = 0; j < r.psd.size(); ++j) {
    r.psd[j] *= scale;
    r.omega[j] = 2.0 * std::numbers::pi * static_cast<double>(j) / (static_cast<double>(nseg) * ds);
  }
  return r;
}

/// Equivalent degrees of freedom of a Welch average of K Hann segments at 50 %
/// overlap: 2K / (1 + 2 rho^2), rho = 0.1667 the correlation of adjacent
/// segments' periodograms (Welch 1967, Table 1); end effects neglected.
inline double welch_dof(std::size_t segments) {
  const double rho = 0.1667;
  return 2.0 * static_cast<double>(segments) / (1.0 + 2.0 * rho * rho);
}

/// Quantile of chi^2_nu / nu by Wilson-Hilferty, z the standard-normal quantile
/// (-1.959964 and +1.959964 for the 95 % band); relative error below 0.5 % for nu >= 20.
inline double chi2_over_nu_quantile(double nu, double z) {
  const double a = 2.0 / (9.0 * nu);
  const double c = 1.0 - a + z * std::sqrt(a);
  return c * c * c;
}

}  // namespace railcar::test
