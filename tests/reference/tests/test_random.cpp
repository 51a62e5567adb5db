// RAN and GAUSS of the listing: exact sequence from the listing's seed.
#include <gtest/gtest.h>

#include <cmath>

#include "term_constants.hpp"
#include "term_random.hpp"

namespace {

// The listing's formula, written out again here: SEED <- frac((PI + SEED)**5),
// the power by square and multiply as FORTRAN expands it.
double ran_formula(double s) {
  const double pi = std::acos(-1.0);
  const double t = pi + s;
  const double t2 = t * t;
  const double t4 = t2 * t2;
  const double xx = t4 * t;
  return xx - std::trunc(xx);
}

TEST(Ran, FirstValuesFromListingSeedMatchTheFormulaExactly) {
  double seed = term::LISTING_SEED;
  double expect = term::LISTING_SEED;
  for (int i = 0; i < 1000; ++i) {
    expect = ran_formula(expect);
    const double got = term::ran(seed);
    ASSERT_EQ(got, expect) << "call " << i + 1;
    ASSERT_EQ(seed, expect) << "RAN must leave the new value in SEED";
  }
}

TEST(Ran, ValuesAreUniformOnTheUnitInterval) {
  // 100 000 values: mean 1/2 and variance 1/12; 5-sigma bounds of the sample
  // mean (sigma = sqrt(1/12/N)) and of the sample variance (sigma = sqrt(1/180/N)).
  double seed = term::LISTING_SEED, sum = 0, sum2 = 0;
  const int N = 100000;
  for (int i = 0; i < N; ++i) {
    const double y = term::ran(seed);
    ASSERT_GE(y, 0.0);
    ASSERT_LT(y, 1.0);
    sum += y;
    sum2 += y * y;
  }
  const double mean = sum / N, var = sum2 / N - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12.0 / N));
  EXPECT_NEAR(var, 1.0 / 12.0, 5 * std::sqrt(1.0 / 180.0 / N));
}

TEST(Ran, FromTheListingSeedTheSequenceIsEventuallyPeriodicButNotWithinRunA) {
  // RAN is a map on the doubles of [0,1), so every orbit ends in a cycle. Brent's
  // algorithm finds it; the reference run (a) (7 m/s, H = 1e-4, 5 s) makes
  // (NUM1 + 2*49 999) = 139 055 calls of RAILF1, each 24 RAN calls, = 3.34e6:
  // its track must come from the aperiodic head of the orbit.
  const double x0 = term::LISTING_SEED;
  long power = 1, lam = 1;
  double tortoise = x0, hare = x0;
  term::ran(hare);
  while (tortoise != hare) {
    if (power == lam) {
      tortoise = hare;
      power *= 2;
      lam = 0;
    }
    term::ran(hare);
    ++lam;
    ASSERT_LT(lam, 100000000L) << "no cycle shorter than 1e8";
  }
  double t = x0, h = x0;
  for (long i = 0; i < lam; ++i) term::ran(h);
  long mu = 0;
  while (t != h) {
    term::ran(t);
    term::ran(h);
    ++mu;
  }
  RecordProperty("cycle_length", std::to_string(lam));
  RecordProperty("cycle_start", std::to_string(mu));
  const long run_a_calls = 24L * (static_cast<long>((1.78 + 11.89) / 7.0 / 5e-5) + 2L * 49999);
  EXPECT_GT(mu, run_a_calls);
}

TEST(Gauss, IsTheSumOfTwelveRanValuesInOrderMinusSix) {
  double seed = term::LISTING_SEED;
  double expect_seed = term::LISTING_SEED;
  for (int call = 0; call < 200; ++call) {
    double v[2];
    term::gauss(seed, 2, v);
    for (int j = 0; j < 2; ++j) {
      double a = 0.0;
      for (int i = 0; i < 12; ++i) {
        expect_seed = ran_formula(expect_seed);
        a = a + expect_seed;
      }
      ASSERT_EQ(v[j], a - 6.0) << "call " << call << " value " << j;
    }
  }
}

}  // namespace
