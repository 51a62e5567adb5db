// term_random: the listing's sample pattern (four lagged copies as one
// sequence) against the reference port's four filters bit for bit, interpolation at the nodes, the Welch estimate of X1 against the
// discrete filter's analytic PSD, reproducibility and option errors.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>

#include "term_parameters.hpp"
#include "term_random.hpp"  // tests/reference: term::RailShapeFilter
#include "term_random/term_random.hpp"
#include "term_track.hpp"
#include "welch.hpp"

namespace {

using railcar::term_random::TermRandomOptions;
using railcar::term_random::TermRandomTrack;

TEST(TermRandom, SampleIndicesReproduceTheListingRandomTrackBitForBit) {
  // Run (a)'s rail: listing car, 7 m/s, H = 1e-4 (DT = H/2). After the first
  // FUNCT call the four copies hold samples NUM1, NUM2, NUM3 and 1; each later
  // update (RK stages 2 and 4) advances every copy by one.
  const term::Parameters p = term::listing_parameters();
  const double VEL = 7.0, H = 1e-4;
  term::ListingRandomTrack ref(p, VEL, H);
  const int stages = 4000;  // 2 000 RK steps
  TermRandomOptions o;
  o.speed = VEL;
  o.sample_interval = H / 2.0;
  o.length = (ref.NUM1() + stages + 1) * VEL * (H / 2.0);
  const TermRandomTrack t(o);
  ASSERT_EQ(ref.NUM1(), 39057);  // docs/term-listing.md
  term::RailInputs r;
  ref.update(0.0, true, r);
  auto check = [&](long k, double zl, double zr, double zld, double zrd, const char* who, int n) {
    const auto s = t.sample(k);
    ASSERT_EQ(s.YL, zl) << who << " stage " << n;
    ASSERT_EQ(s.YR, zr) << who << " stage " << n;
    ASSERT_EQ(s.YLD, zld) << who << " stage " << n;
    ASSERT_EQ(s.YRD, zrd) << who << " stage " << n;
  };
  for (int n = 0; n <= stages; ++n) {
    if (n > 0) ref.update(n * H / 2.0, false, r);
    check(ref.NUM1() + n, r.ZRFL1, r.ZRFR1, r.ZRFL1D, r.ZRFR1D, "F1", n);
    check(ref.NUM2() + n, r.ZRRL1, r.ZRRR1, r.ZRRL1D, r.ZRRR1D, "R1", n);
    check(ref.NUM3() + n, r.ZRFL2, r.ZRFR2, r.ZRFL2D, r.ZRFR2D, "F2", n);
    check(1 + n, r.ZRRL2, r.ZRRR2, r.ZRRL2D, r.ZRRR2D, "R2", n);
  }
}

// The filter's coefficients and outputs are the listing's: the reference port
// calls this same transcription (term::RailShapeFilter wraps ShapeFilter) and
// tests/reference/fortran cross-checks that port against term.f bit for bit.

TEST(TermRandom, ProfileAtTheNodesIsTheSamplesAndItsSlopeIsTheListingsDerivativeOverV) {
  TermRandomOptions o;
  o.sine_amplitude = 0.005;  // exercise the discrete sine too
  o.length = 20.0;
  const TermRandomTrack t(o);
  const double ds = t.sample_spacing();
  EXPECT_EQ(t.first_s(), 0.0);
  EXPECT_GE(t.last_s(), o.length);
  for (long k : {1L, 2L, 1000L, 30000L, t.samples()}) {
    const auto s = t.sample(k);
    const auto p = t.at(static_cast<double>(k - 1) * ds);
    // s / ds may round to the neighbouring cell with t = 1 - eps: 1e-15 m.
    EXPECT_NEAR(p.left_z, s.YL, 1e-15) << k;
    EXPECT_NEAR(p.right_z, s.YR, 1e-15) << k;
    EXPECT_NEAR(p.left_slope, s.YLD / o.speed, 1e-9 * std::abs(s.YLD / o.speed) + 1e-12) << k;
    EXPECT_NEAR(p.right_slope, s.YRD / o.speed, 1e-9 * std::abs(s.YRD / o.speed) + 1e-12) << k;
  }
  EXPECT_THROW(t.at(-1e-3), std::out_of_range);
  EXPECT_THROW(t.at(t.last_s() + 1e-3), std::out_of_range);
  EXPECT_THROW(t.sample(0), std::out_of_range);
  EXPECT_THROW(t.sample(t.samples() + 1), std::out_of_range);
}

// The Welch check below at sample spacing ds = speed * sample_interval.
// `warm` samples from the filter's zero state are dropped, then N are analysed;
// warm + N must stay short of RAN's cycle from the listing seed (173 402 filter
// calls, docs/term-listing.md).
void expect_welch_in_band(double speed, double sample_interval, long warm, long N) {
  // X1 = (YL + YR)/2 of the filter x_k = P x_{k-1} + q u_k (u ~ N(0,1) white):
  // H(z) = (Q11 (z - P22) + P12 Q21) / ((z - P11)(z - P22)) up to a factor z,
  // one-sided PSD in rad/m on the grid ds: G(Omega) = |H(e^{i Omega ds})|^2 ds / pi.
  // The filter is an exact zero-order-hold discretisation at any DT. At
  // V = 20 m/s, DT = 0.05 s (ds = 1 m): 2 000 warm-up samples (41 correlation lengths
  // 1/Omega_r = 48.5 m) and 160 000 samples: 3.9e6 RAN calls, short of RAN's
  // cycle from the listing seed (4.16e6, docs/term-listing.md).
  // Welch: 4096-sample Hann segments, 50 % overlap, K = 77, nu = 145.9, band
  // [0.78, 1.24]; all bins 1..2047 (the PSD is smooth on the bin scale: bias < 0.2 %).
  TermRandomOptions o;
  o.speed = speed;
  o.sample_interval = sample_interval;
  o.length = static_cast<double>(warm + N) * speed * sample_interval;
  const TermRandomTrack t(o);
  std::vector<double> x(N);
  for (long i = 0; i < N; ++i) {
    const auto s = t.sample(warm + 1 + i);
    x[static_cast<std::size_t>(i)] = 0.5 * (s.YL + s.YR);
  }
  const auto& f = t.filter();
  const double ds = t.sample_spacing();
  auto G = [&](double W) {
    const std::complex<double> z = std::polar(1.0, W * ds);
    const std::complex<double> H = (f.Q11 * (z - f.P22) + f.P12 * f.Q21) / ((z - f.P11) * (z - f.P22));
    return std::norm(H) * ds / std::numbers::pi;
  };
  const auto w = railcar::test::welch(x, ds, 4096);
  const double nu = railcar::test::welch_dof(w.segments);
  const double lo = railcar::test::chi2_over_nu_quantile(nu, -1.959964);
  const double hi = railcar::test::chi2_over_nu_quantile(nu, 1.959964);
  std::size_t inside = 0, tested = 0;
  double sum_ratio = 0;
  for (std::size_t j = 1; j + 1 < w.omega.size(); ++j) {
    const double r = w.psd[j] / G(w.omega[j]);
    ++tested;
    inside += (r >= lo && r <= hi);
    sum_ratio += r;
  }
  const double coverage = static_cast<double>(inside) / static_cast<double>(tested);
  const double mean_ratio = sum_ratio / static_cast<double>(tested);
  std::printf("[ welch    ] term_random class 4 X1, ds %g m: %zu segments, nu %.1f, band [%.3f, %.3f], %zu bins, "
              "%.1f %% inside, mean ratio %.4f\n", ds, w.segments, nu, lo, hi, tested, 100 * coverage, mean_ratio);
  EXPECT_GE(coverage, 0.90);           // 95 % expected; 90 % is > 5 binomial sd below
  EXPECT_NEAR(mean_ratio, 1.0, 0.03);  // sd of the mean ~0.005 (2 047 bins)

  // The PSD integrates to the filter's stationary variance (the reference
  // port's closed-form Lyapunov solution): trapezoid rule on a smooth periodic
  // integrand, exact to rounding once the grid resolves the peak at Omega_r
  // (its poles lie ~Omega_r ds inside the unit circle): 20 000 / ds[m] points;
  // tolerance 1e-9.
  term::RailShapeFilter ref;
  double seed = o.seed;
  ref.call(o.speed, 4, o.sample_interval, .77, 0.0, 11.89, seed);
  const double var = ref.vertical_variance();
  const int n = static_cast<int>(std::ceil(20000.0 / ds));
  const double Wn = std::numbers::pi / ds;
  double integral = 0;
  for (int i = 0; i <= n; ++i) integral += (i == 0 || i == n ? 0.5 : 1.0) * G(Wn * i / n);
  integral *= Wn / n;
  EXPECT_NEAR(integral / var, 1.0, 1e-9);
  // The record's mean square against it: relative standard error sqrt(2 tau/T)
  // with tau = 1/Omega_r = 48.5 m and T = N ds (ds = 1 m: 4 standard errors = 9.9 %).
  double ms = 0;
  for (double v : x) ms += v * v;
  ms /= static_cast<double>(N);
  const double tau = 1.0 / static_cast<double>(0.02061f) / ds;  // in samples
  std::printf("[ rms      ] term_random class 4 X1, ds %g m: RMS %.5f m, sqrt(variance) %.5f m, ratio of squares %.4f\n", ds,
              std::sqrt(ms), std::sqrt(var), ms / var);
  EXPECT_NEAR(ms / var, 1.0, 4.0 * std::sqrt(2.0 * tau / static_cast<double>(N)));
}

TEST(TermRandom, WelchEstimateOfTheVerticalProfileLiesInTheBandOfTheDiscreteFiltersPsd) {
  expect_welch_in_band(20.0, 0.05, 2000, 160000);  // ds = 1 m
}

TEST(TermRandom, AtA25mmSpacingTooTheWelchEstimateLiesInTheBand) {
  // The `sample_spacing` an `exact` run may ask for (docs/track-inputs.md):
  // the same discretisation at a finer step, here 25 mm (V = 20 m/s, DT = 1.25 ms).
  // Warm-up 19 400 samples = 485 m = 10 correlation lengths 1/Omega_r (the
  // start-up transient decays as exp(-2 s Omega_r): 2e-9); then 150 000 (3.75 km).
  expect_welch_in_band(20.0, 0.00125, 19400, 150000);
}

TEST(TermRandom, SameSeedGivesTheSameProfileBitForBitAndAnotherSeedAnother) {
  TermRandomOptions o;
  o.length = 5.0;
  const TermRandomTrack a(o), b(o);
  o.seed = 0.3;
  const TermRandomTrack c(o);
  int differ = 0;
  for (long k = 1; k <= a.samples(); ++k) {
    ASSERT_EQ(a.sample(k).YL, b.sample(k).YL);
    ASSERT_EQ(a.sample(k).YR, b.sample(k).YR);
    differ += (a.sample(k).YL != c.sample(k).YL);
  }
  EXPECT_EQ(differ, a.samples());
}

TEST(TermRandom, InvalidOptionsAreRejectedWithTheOptionsName) {
  const std::vector<std::pair<std::string, std::function<void(TermRandomOptions&)>>> cases = {
      {"track_class", [](TermRandomOptions& o) { o.track_class = 3; }},
      {"seed", [](TermRandomOptions& o) { o.seed = 1.5; }},
      {"semi_gauge", [](TermRandomOptions& o) { o.semi_gauge = 0; }},
      {"sine_wavelength", [](TermRandomOptions& o) { o.sine_wavelength = -1; }},
      {"speed", [](TermRandomOptions& o) { o.speed = 0; }},
      {"sample_interval", [](TermRandomOptions& o) { o.sample_interval = -1e-4; }},
      {"length", [](TermRandomOptions& o) { o.length = 0; }},
  };
  for (const auto& [name, mutate] : cases) {
    TermRandomOptions o;
    o.length = 1.0;
    mutate(o);
    try {
      TermRandomTrack t(o);
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
