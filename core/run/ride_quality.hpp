// Ride quality of an acceleration record (docs/metrics.md, "Ride quality"):
// Sperling's ride index Wz and the ISO 2631-1 frequency-weighted r.m.s.
// acceleration a_w, both for the vertical and the lateral direction. Both are
// computed in the frequency domain from one discrete Fourier transform of the
// record (mean removed, the record taken as one period), so that a sine with a
// whole number of cycles in the record gives each exactly:
//   Sperling (Sperling 1941; Garg & Dukkipati 1984, sec. 11.3): per frequency
//     component of peak amplitude a_i [cm/s^2] at f_i [Hz] in [0.5, 30] Hz,
//       Wz_i = 0.896 (a_i^3 F(f_i) / f_i)^(1/10),   Wz = (sum Wz_i^10)^(1/10),
//     with the frequency weighting F(f) (sperling_weighting below);
//   ISO 2631-1:1997 (Annex A): a_w = sqrt(sum |W(f_i)|^2 a_i^2 / 2) over every
//     component (Parseval), |W| the magnitude of the product of the band-limiting
//     high-pass and low-pass, the acceleration-velocity transition and the upward
//     step: W_k for vertical, W_d for lateral (iso2631_weighting below).
#pragma once

#include <vector>

namespace railcar {

enum class RideAxis { vertical, lateral };

/// Sperling's frequency weighting F(f) [-]: vertical 0.325 f^2 on [0.5, 5.9] Hz,
/// 400 / f^2 on (5.9, 20], 1 above 20; lateral 0.8 f^2 on [0.5, 5.4], 650 / f^2
/// on (5.4, 26], 1 above 26 (f in Hz). Below 0.5 Hz the low-frequency branch
/// continues (ride_indices leaves those components out).
double sperling_weighting(double f_Hz, RideAxis axis);

/// |W(j 2 pi f)| of ISO 2631-1 Annex A: W_k (vertical, seated and standing
/// z-axis: f1 = 0.4, f2 = 100, f3 = f4 = 12.5, Q4 = 0.63, f5 = 2.37, Q5 = 0.91,
/// f6 = 3.35, Q6 = 0.91 Hz) or W_d (lateral: f1 = 0.4, f2 = 100, f3 = f4 = 2.0,
/// Q4 = 0.63, no upward step); Q1 = Q2 = 1/sqrt(2). The band limits and the
/// transition have gain 1 in the pass band; the upward step has gain 1 above f6.
double iso2631_weighting(double f_Hz, RideAxis axis);

struct RideIndices {
  double sperling_wz = 0;  // [-]
  double iso_aw = 0;       // [m/s^2]
  int samples = 0;         // the record length used (ride_record_length)
};

/// The largest n' <= n whose only prime factors are 2, 3 and 5 (a fast
/// transform); ride_indices uses the last n' samples of a record.
int ride_record_length(int n);

/// Wz and a_w of the acceleration record a [m/s^2] sampled every dt [s]. NaN
/// for a record shorter than 16 samples.
RideIndices ride_indices(const std::vector<double>& a, double dt, RideAxis axis);

}  // namespace railcar
