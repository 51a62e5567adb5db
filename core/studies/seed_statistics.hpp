// Statistics of one metric over the track seeds of a sweep grid point
// (`railcar sweep --seeds`, sweep-stats.csv, docs/cli.md).
#pragma once

#include <vector>

namespace railcar {

struct SeedStatistics {
  int n = 0;          // values used
  double mean = 0;    // arithmetic mean
  double sd = 0;      // sample standard deviation (divisor n - 1); NaN for n < 2
  double p5 = 0, p50 = 0, p95 = 0;  // percentile(values, 0.05 / 0.5 / 0.95)
};

/// The p-quantile (0 <= p <= 1) of `sorted` (ascending, no NaN) by linear
/// interpolation between order statistics (Hyndman and Fan type 7, R's and
/// NumPy's default): h = (n - 1) p, x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]),
/// 0-based. NaN for an empty input.
double percentile_type7(const std::vector<double>& sorted, double p);

/// Mean, sample standard deviation and the 5/50/95 % percentiles of `values`.
/// Any NaN among them (a metric a case could not give) makes every statistic
/// NaN rather than silently dropping that seed; an empty input is all NaN.
SeedStatistics seed_statistics(std::vector<double> values);

}  // namespace railcar
