// core/studies/seed_statistics: against values worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/studies/seed_statistics.hpp"

namespace railcar {
namespace {

TEST(SeedStatistics, FiveValuesByHand) {
  // Sorted 1 2 3 4 10; mean 20 / 5 = 4; squared deviations 9 4 1 0 36 = 50,
  // sd = sqrt(50 / 4). Type 7: h = 4 p; p5: h = 0.2, 1 + 0.2 (2 - 1) = 1.2;
  // p50: h = 2, x = 3; p95: h = 3.8, 4 + 0.8 (10 - 4) = 8.8.
  const SeedStatistics s = seed_statistics({4, 1, 3, 2, 10});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(s.p5, 1.2);
  EXPECT_DOUBLE_EQ(s.p50, 3.0);
  EXPECT_DOUBLE_EQ(s.p95, 8.8);
}

TEST(SeedStatistics, TwoValuesInterpolateAndOneHasNoDeviation) {
  // {0, 1}: h = p, so p5 = 0.05, p95 = 0.95; sd = sqrt(0.5 / 1).
  const SeedStatistics two = seed_statistics({1, 0});
  EXPECT_DOUBLE_EQ(two.mean, 0.5);
  EXPECT_DOUBLE_EQ(two.sd, std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(two.p5, 0.05);
  EXPECT_DOUBLE_EQ(two.p50, 0.5);
  EXPECT_DOUBLE_EQ(two.p95, 0.95);
  const SeedStatistics one = seed_statistics({7});
  EXPECT_EQ(one.mean, 7.0);
  EXPECT_TRUE(std::isnan(one.sd));  // n - 1 = 0
  EXPECT_EQ(one.p5, 7.0);
  EXPECT_EQ(one.p95, 7.0);
}

TEST(SeedStatistics, ANanOrNothingIsNanNotDropped) {
  const SeedStatistics s = seed_statistics({1, NAN, 3});
  EXPECT_EQ(s.n, 3);
  EXPECT_TRUE(std::isnan(s.mean) && std::isnan(s.sd) && std::isnan(s.p50));
  EXPECT_TRUE(std::isnan(seed_statistics({}).mean));
  EXPECT_TRUE(std::isnan(percentile_type7({}, 0.5)));
  EXPECT_EQ(percentile_type7({1, 2, 3}, 1.0), 3.0);
  EXPECT_EQ(percentile_type7({1, 2, 3}, 0.0), 1.0);
}

}  // namespace
}  // namespace railcar
