// Welch's estimate of a one-sided power spectral density (docs/cli.md, `psd`):
// segments of n samples with 50 % overlap, each with its mean removed and a
// periodic Hann window, their periodograms averaged. The density is one-sided
// [unit^2/Hz]: the sum of psd over the bins times df is the variance of the
// record (exactly for a stationary record; Parseval per segment, the window's
// power normalised out), so a sine of amplitude A gives a peak whose area is A^2 / 2.
#pragma once

#include <complex>
#include <vector>

namespace railcar {

struct WelchPsd {
  std::vector<double> f, psd;  // bin frequencies [Hz] j / (n dt), j = 0 .. n / 2; density [unit^2/Hz]
  double df = 0;               // bin width [Hz]
  int segments = 0;
};

/// Forward DFT X_k = sum_n x_n e^{-2 pi i n k / N} of any length (a fast one for lengths of small prime factors).
std::vector<std::complex<double>> dft(const std::vector<double>& x);

/// The estimate of x sampled every dt with segments of `segment` samples (2 <=
/// segment <= x.size()); throws std::invalid_argument otherwise.
WelchPsd welch_psd(const std::vector<double>& x, double dt, int segment);

}  // namespace railcar
