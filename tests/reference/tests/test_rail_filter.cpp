// The rail shape filter (SUBROUTINE RAILF1): its long-run vertical-profile
// variance against the analytic stationary variance of its own discrete filter.
#include <gtest/gtest.h>

#include <cmath>

#include "term_constants.hpp"
#include "term_random.hpp"

namespace {

TEST(RailShapeFilter, RejectsTrackClassesOtherThan456) {
  term::RailShapeFilter f;
  double seed = term::LISTING_SEED;
  EXPECT_THROW(f.call(7.0, 3, 5e-5, .77, 0.0, 11.89, seed), std::invalid_argument);
}

TEST(RailShapeFilter, SinglePrecisionLiteralsKeepTheirRealStar4Values) {
  // With V = 1 and DT chosen so that P22 = exp(-OMEGC*DT) = exp(-BOMEGC*DT),
  // BOMEGC must be REAL*4 0.8246 (0.824599981...), not the double 0.8246.
  term::RailShapeFilter f;
  double seed = term::LISTING_SEED;
  const double DT = 0.5;
  f.call(1.0, 4, DT, .77, 0.0, 11.89, seed);
  EXPECT_EQ(f.P22, std::exp(-static_cast<double>(0.8246f) * DT));
  EXPECT_NE(f.P22, std::exp(-0.8246 * DT));
}

TEST(RailShapeFilter, SameSeedGivesTheSameTrackBitForBit) {
  term::RailShapeFilter a, b;
  double sa = term::LISTING_SEED, sb = term::LISTING_SEED;
  for (int i = 0; i < 10000; ++i) {
    const auto x = a.call(7.0, 4, 5e-5, .77, 0.0, 11.89, sa);
    const auto y = b.call(7.0, 4, 5e-5, .77, 0.0, 11.89, sb);
    ASSERT_EQ(x.YL, y.YL);
    ASSERT_EQ(x.YR, y.YR);
  }
}

class RailVariance : public ::testing::TestWithParam<int> {};

TEST_P(RailVariance, LongRunVerticalVarianceMatchesTheFiltersStationaryVariance) {
  // The vertical profile X1 = (YL + YR)/2 is, to a good approximation, a
  // first-order (AR(1)) process with time constant tau = 1/OMEGR, OMEGR = V*0.02061
  // (its second pole, OMEGC, is 40 times faster). For a sample of length T >> tau
  // the relative standard error of its mean square is sqrt(2 tau / T); the bound
  // is 4 standard errors (a false alarm about 1 in 15 000).
  // The sample must stay short of RAN's cycle (from the listing's seed the sequence
  // turns periodic after about 4.16e6 calls, see test RanCycle and
  // docs/term-listing.md): a 5 s run at 7 m/s uses 3.3e6. So: 2 000 warm-up calls
  // (41 tau) and 160 000 samples (3.89e6 RAN calls in all), at V = 20 m/s and
  // DT = 0.05 s (the filter is an exact zero-order-hold discretisation, valid for
  // any DT): T = 8 000 s = 3 300 tau, bound 4 * sqrt(2/3300) = 9.9 %.
  const double V = 20.0, DT = 0.05;
  const int warmup = 2000, N = 160000;
  term::RailShapeFilter f;
  double seed = term::LISTING_SEED;
  for (int i = 0; i < warmup; ++i) f.call(V, GetParam(), DT, .77, 0.0, 11.89, seed);
  double sum2 = 0;
  for (int i = 0; i < N; ++i) {
    const auto s = f.call(V, GetParam(), DT, .77, 0.0, 11.89, seed);
    const double x1 = 0.5 * (s.YL + s.YR);
    sum2 += x1 * x1;
  }
  const double measured = sum2 / N;
  const double analytic = f.vertical_variance();
  const double tau = 1.0 / (V * static_cast<double>(0.02061f));
  const double bound = 4.0 * std::sqrt(2.0 * tau / (N * DT));
  RecordProperty("measured_over_analytic", std::to_string(measured / analytic));
  EXPECT_NEAR(measured / analytic, 1.0, bound) << "measured " << measured << " analytic " << analytic;
}

INSTANTIATE_TEST_SUITE_P(TrackClasses, RailVariance, ::testing::Values(4, 5, 6));

}  // namespace
