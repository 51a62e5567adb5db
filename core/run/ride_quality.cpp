#include "core/run/ride_quality.hpp"

#include <cmath>
#include <complex>
#include <cstring>
#include <limits>
#include <numbers>

#include "core/run/welch_psd.hpp"

namespace railcar {

double sperling_weighting(double f, RideAxis axis) {
  if (axis == RideAxis::vertical) {
    if (f <= 5.9) return 0.325 * f * f;
    if (f <= 20.0) return 400.0 / (f * f);
    return 1.0;
  }
  if (f <= 5.4) return 0.8 * f * f;
  if (f <= 26.0) return 650.0 / (f * f);
  return 1.0;
}

namespace {

using cd = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// s^2 + (w / Q) s + w^2 at s, w = 2 pi f.
cd quadratic(cd s, double f, double Q) {
  const double w = kTwoPi * f;
  return s * s + (w / Q) * s + w * w;
}

}  // namespace

double iso2631_weighting(double f, RideAxis axis) {
  const double f1 = 0.4, f2 = 100.0, q12 = 1.0 / std::numbers::sqrt2;
  const bool k = axis == RideAxis::vertical;
  const double f3 = k ? 12.5 : 2.0, f4 = f3, Q4 = 0.63;
  const cd s(0.0, kTwoPi * f);
  const double w2 = kTwoPi * f2, w3 = kTwoPi * f3, w4 = kTwoPi * f4;
  const cd high_pass = s * s / quadratic(s, f1, q12);
  const cd low_pass = w2 * w2 / quadratic(s, f2, q12);
  const cd transition = (s + w3) / quadratic(s, f4, Q4) * (w4 * w4 / w3);
  cd step = 1.0;
  if (k) {
    // Gain 1 at high frequency, (f5 / f6)^2 = 0.50 at low: the values of
    // ISO 2631-1 Table 3 (W_k = 0.482 at 1 Hz, 0.967 at 4 Hz, 1.036 at 8 Hz).
    const double f5 = 2.37, Q5 = 0.91, f6 = 3.35, Q6 = 0.91;
    step = quadratic(s, f5, Q5) / quadratic(s, f6, Q6);
  }
  return std::abs(high_pass * low_pass * transition * step);
}

namespace {

/// iso2631_weighting(k / (n dt), axis) for k = 0 .. n/2 (k = 0 unused), for
/// the last n and dt this thread asked for on that axis: a sweep's cases have
/// records of one length and interval, so each case's ride indices reuse the
/// weights (the same calls with the same arguments, so the same bits) and
/// only the first case of a thread makes them.
const std::vector<double>& iso2631_weights(int n, double dt, RideAxis axis) {
  struct Weights {
    int n = -1;
    double dt = 0;
    std::vector<double> w;
  };
  thread_local Weights by_axis[2];
  Weights& t = by_axis[axis == RideAxis::vertical ? 0 : 1];
  if (t.n == n && std::memcmp(&t.dt, &dt, sizeof dt) == 0) return t.w;
  t.w.assign(static_cast<size_t>(n / 2 + 1), 0.0);
  for (int k = 1; k <= n / 2; ++k) t.w[static_cast<size_t>(k)] = iso2631_weighting(k / (n * dt), axis);
  t.n = n, t.dt = dt;
  return t.w;
}

}  // namespace

int ride_record_length(int n) {
  for (int m = n; m > 0; --m) {
    int r = m;
    for (int p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
  return 0;
}

RideIndices ride_indices(const std::vector<double>& a, double dt, RideAxis axis) {
  RideIndices out;
  const int n = ride_record_length(static_cast<int>(a.size()));
  out.samples = n;
  if (n < 16) {
    out.sperling_wz = out.iso_aw = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  std::vector<double> x(a.end() - n, a.end());
  double mean = 0;
  for (double v : x) mean += v;
  mean /= n;
  for (double& v : x) v -= mean;
  const std::vector<std::complex<double>> X = dft(x);
  const std::vector<double>& weight = iso2631_weights(n, dt, axis);
  double wz10 = 0, aw2 = 0;
  for (int k = 1; k <= n / 2; ++k) {
    const double f = k / (n * dt);
    const bool nyquist = n % 2 == 0 && k == n / 2;
    // Peak amplitude of the component; its mean square is a^2 / 2 (the Nyquist bin: |X|^2 / n^2).
    const double amp = (nyquist ? 1.0 : 2.0) * std::abs(X[static_cast<size_t>(k)]) / n;
    const double power = nyquist ? amp * amp : amp * amp / 2.0;
    const double w = weight[static_cast<size_t>(k)];  // iso2631_weighting(f, axis)
    aw2 += w * w * power;
    if (f >= 0.5 && f <= 30.0) {
      const double a_cm = 100.0 * amp;  // Sperling's a is in cm/s^2
      wz10 += std::pow(0.896, 10.0) * a_cm * a_cm * a_cm * sperling_weighting(f, axis) / f;
    }
  }
  out.sperling_wz = std::pow(wz10, 0.1);
  out.iso_aw = std::sqrt(aw2);
  return out;
}

}  // namespace railcar
