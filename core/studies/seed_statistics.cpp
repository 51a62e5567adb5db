#include "core/studies/seed_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace railcar {

double percentile_type7(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const size_t lo = static_cast<size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

SeedStatistics seed_statistics(std::vector<double> values) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  SeedStatistics s;
  s.n = static_cast<int>(values.size());
  if (values.empty() || std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); })) {
    s.mean = s.sd = s.p5 = s.p50 = s.p95 = nan;
    return s;
  }
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) {
    s.sd = nan;
  } else {
    double ss = 0;  // two-pass: the squared deviations from the mean
    for (double v : values) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
  }
  std::sort(values.begin(), values.end());
  s.p5 = percentile_type7(values, 0.05);
  s.p50 = percentile_type7(values, 0.5);
  s.p95 = percentile_type7(values, 0.95);
  return s;
}

}  // namespace railcar
