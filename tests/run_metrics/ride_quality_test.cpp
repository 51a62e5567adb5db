// Sperling's Wz and the ISO 2631-1 weighted r.m.s. of pure sines against
// values computed by hand from the definitions (core/run/ride_quality.hpp),
// and the Welch PSD (core/run/welch_psd.hpp) of a sine: its peak and Parseval.
// Records: 400 Hz for 2 s (800 samples = 2^5 5^2, a length ride_indices uses
// whole), so 1 Hz and 4 Hz are exact bins and each sine is one component.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/run/ride_quality.hpp"
#include "core/run/welch_psd.hpp"

namespace railcar {
namespace {

constexpr double kDt = 1.0 / 400.0;
constexpr int kSamples = 800;

std::vector<double> sines(const std::vector<std::pair<double, double>>& amplitude_at_Hz, double offset = 0.0) {
  std::vector<double> a(kSamples, offset);
  for (int n = 0; n < kSamples; ++n)
    for (const auto& [amp, f] : amplitude_at_Hz) a[n] += amp * std::sin(2.0 * std::numbers::pi * f * n * kDt + 0.3);
  return a;
}

// Hand values are given to 6 significant digits: 1e-5 relative covers their rounding.
constexpr double kHand = 1e-5;

TEST(Sperling, VerticalSineAt4HzByHand) {
  // a = 1 m/s^2 = 100 cm/s^2 at f = 4 Hz; F(4) = 0.325 * 4^2 = 5.2 (0.5 <= f <= 5.9).
  // Wz = 0.896 (100^3 * 5.2 / 4)^(1/10) = 0.896 * (1.3e6)^0.1 = 0.896 * 4.08690 = 3.66187.
  const RideIndices r = ride_indices(sines({{1.0, 4.0}}), kDt, RideAxis::vertical);
  EXPECT_EQ(r.samples, kSamples);
  EXPECT_NEAR(r.sperling_wz, 3.66187, 3.66187 * kHand);
}

TEST(Sperling, LateralSineAt1HzByHandAndTheMeanDoesNotCount) {
  // a = 0.5 m/s^2 = 50 cm/s^2 at 1 Hz; lateral F(1) = 0.8 * 1^2 = 0.8.
  // Wz = 0.896 (50^3 * 0.8 / 1)^0.1 = 0.896 * (1e5)^0.1 = 0.896 * 3.16228 = 2.83340.
  // A constant 0.2 m/s^2 (a mean lateral acceleration in a curve) is removed first.
  const RideIndices r = ride_indices(sines({{0.5, 1.0}}, 0.2), kDt, RideAxis::lateral);
  EXPECT_NEAR(r.sperling_wz, 2.83340, 2.83340 * kHand);
}

TEST(Sperling, TwoComponentsSumAsTheTenthPowers) {
  // 1 Hz at 0.5 m/s^2 (vertical F(1) = 0.325): Wz1 = 0.896 (50^3 * 0.325)^0.1 = 2.58933;
  // 4 Hz at 1 m/s^2: Wz2 = 3.66187 (above). Wz = (Wz1^10 + Wz2^10)^0.1 = 3.67315.
  const RideIndices r = ride_indices(sines({{0.5, 1.0}, {1.0, 4.0}}), kDt, RideAxis::vertical);
  EXPECT_NEAR(r.sperling_wz, 3.67315, 3.67315 * kHand);
}

TEST(SperlingWeighting, BranchesMeetWhereTheDefinitionSplits) {
  // Vertical: 0.325 * 5.9^2 = 11.313 and 400 / 5.9^2 = 11.491 (the published
  // weighting's own small step); 400 / 20^2 = 1 meets the constant branch.
  EXPECT_DOUBLE_EQ(sperling_weighting(5.9, RideAxis::vertical), 0.325 * 5.9 * 5.9);
  EXPECT_DOUBLE_EQ(sperling_weighting(10.0, RideAxis::vertical), 4.0);
  EXPECT_DOUBLE_EQ(sperling_weighting(20.0, RideAxis::vertical), 1.0);
  EXPECT_DOUBLE_EQ(sperling_weighting(10.0, RideAxis::lateral), 6.5);
  EXPECT_DOUBLE_EQ(sperling_weighting(30.0, RideAxis::lateral), 1.0);
}

TEST(Iso2631, WkAt4HzFromTheAnnexAFilters) {
  // s = j 2 pi 4 = j 25.1327 rad/s, s^2 = -631.655.
  // High-pass (f1 = 0.4 Hz, w1 = 2.51327, Q1 = 1/sqrt 2): |s^2| / |s^2 + w1 s sqrt2 + w1^2|
  //   = 631.655 / |-625.338 + j 89.330| = 631.655 / 631.686 = 0.999950.
  // Low-pass (f2 = 100 Hz, w2 = 628.319): w2^2 / |w2^2 - 631.655 + j w2 25.1327 sqrt2|
  //   = 394784 / |394153 + j 22332| = 0.999999.
  // Transition (f3 = f4 = 12.5 Hz, w3 = w4 = 78.5398, Q4 = 0.63):
  //   |s + w3| w4^2 / w3 / |s^2 + w4 s / Q4 + w4^2| = 82.4631 * 78.5398 / |5536.85 + j 3133.21|
  //   = 6476.63 / 6361.89 = 1.01804.
  // Upward step (f5 = 2.37, Q5 = 0.91; f6 = 3.35, Q6 = 0.91; gain 1 above f6):
  //   |s^2 + w5 s / Q5 + w5^2| / |s^2 + w6 s / Q6 + w6^2| = |-409.908 + j 411.270| / |-188.608 + j 581.331|
  //   = 580.661 / 611.161 = 0.950095.
  // |W_k(4 Hz)| = 0.999950 * 0.999999 * 1.01804 * 0.950095 = 0.967181 (ISO 2631-1 Table 3: 0.967).
  EXPECT_NEAR(iso2631_weighting(4.0, RideAxis::vertical), 0.967181, 0.967181 * kHand);
  // A sine of 1 m/s^2 at 4 Hz: a_w = 0.967181 / sqrt 2 = 0.683900 m/s^2.
  const RideIndices r = ride_indices(sines({{1.0, 4.0}}), kDt, RideAxis::vertical);
  EXPECT_NEAR(r.iso_aw, 0.683900, 0.683900 * kHand);
}

TEST(Iso2631, WdAt1HzAndWkAt1HzFromTheAnnexAFilters) {
  // s = j 6.28319, s^2 = -39.4784. High-pass: 39.4784 / |-33.1619 + j 22.3323| = 0.987441.
  // Low-pass: 1 to 5e-9. W_d transition (f3 = f4 = 2 Hz, w3 = w4 = 12.5664, Q4 = 0.63):
  //   |s + w3| w4 / |s^2 + w4 s / 0.63 + w4^2| = 14.0496 * 12.5664 / |118.435 + j 125.328| = 1.02388.
  // |W_d(1 Hz)| = 0.987441 * 1.02388 = 1.01102 (Table 3: 1.011); a 0.5 m/s^2 sine:
  // a_w = 0.5 * 1.01102 / sqrt 2 = 0.357448 m/s^2.
  EXPECT_NEAR(iso2631_weighting(1.0, RideAxis::lateral), 1.01102, 1.01102 * kHand);
  const RideIndices r = ride_indices(sines({{0.5, 1.0}}), kDt, RideAxis::lateral);
  EXPECT_NEAR(r.iso_aw, 0.357448, 0.357448 * kHand);
  // W_k at 1 Hz: high-pass 0.987441, transition (12.5 Hz) 1.00151, step
  // |182.268 + j 102.817| / |403.568 + j 145.333| = 209.268 / 428.939 = 0.487873: 0.482473 (Table 3: 0.482).
  EXPECT_NEAR(iso2631_weighting(1.0, RideAxis::vertical), 0.482473, 0.482473 * kHand);
}

TEST(Iso2631, TwoComponentsAddInPower) {
  // 0.5 m/s^2 at 1 Hz and 1 m/s^2 at 4 Hz, vertical: a_w^2 = (0.5 * 0.482473)^2 / 2 + 0.967181^2 / 2,
  // a_w = 0.704853 m/s^2.
  const RideIndices r = ride_indices(sines({{0.5, 1.0}, {1.0, 4.0}}), kDt, RideAxis::vertical);
  EXPECT_NEAR(r.iso_aw, 0.704853, 0.704853 * kHand);
}

TEST(RideIndices, TooShortARecordIsNaNNotAFigure) {
  const RideIndices r = ride_indices(std::vector<double>(10, 1.0), kDt, RideAxis::vertical);
  EXPECT_TRUE(std::isnan(r.sperling_wz));
  EXPECT_TRUE(std::isnan(r.iso_aw));
  EXPECT_EQ(ride_record_length(801), 800);
  EXPECT_EQ(ride_record_length(7), 6);
}

TEST(WelchPsd, SinePeaksAtItsFrequencyAndIntegratesToItsVariance) {
  // 0.3 m at 5 Hz plus 0.1 m at 12.5 Hz, sampled at 100 Hz for 20 s, segments of
  // 2 s: both frequencies are bins (df = 0.5 Hz) with whole cycles per segment,
  // where the Hann-windowed sum of squares is exact, so sum psd df equals the
  // variance 0.3^2 / 2 + 0.1^2 / 2 = 0.05 to round-off.
  const double dt = 0.01;
  std::vector<double> x(2000);
  for (size_t n = 0; n < x.size(); ++n) {
    const double t = static_cast<double>(n) * dt;
    x[n] = 2.0 + 0.3 * std::sin(2 * std::numbers::pi * 5.0 * t + 0.4) + 0.1 * std::cos(2 * std::numbers::pi * 12.5 * t);
  }
  const WelchPsd p = welch_psd(x, dt, 200);
  EXPECT_EQ(p.segments, 19);  // (2000 - 200) / 100 + 1
  EXPECT_DOUBLE_EQ(p.df, 0.5);
  ASSERT_EQ(p.f.size(), 101u);
  size_t peak = 0;
  for (size_t k = 0; k < p.psd.size(); ++k)
    if (p.psd[k] > p.psd[peak]) peak = k;
  EXPECT_DOUBLE_EQ(p.f[peak], 5.0);
  double area = 0;
  for (double v : p.psd) area += v * p.df;
  EXPECT_NEAR(area, 0.05, 1e-12);  // round-off of 2000 samples
  // A Hann window spreads a bin's power over it and its two neighbours in the ratio 1/4 : 1 : 1/4
  // (|W|^2 of the window's three DFT terms 1/2, -1/4, -1/4), so the peak bin holds 2/3 of A^2 / 2.
  EXPECT_NEAR(p.psd[peak] * p.df, (2.0 / 3.0) * 0.045, 1e-12);
}

TEST(WelchPsd, ASegmentLongerThanTheRecordIsRefused) {
  EXPECT_THROW(welch_psd(std::vector<double>(10, 0.0), 0.01, 11), std::invalid_argument);
}

}  // namespace
}  // namespace railcar
