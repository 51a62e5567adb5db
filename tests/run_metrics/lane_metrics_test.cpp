// LaneMetrics (core/run/run_metrics.hpp): the summary metrics of 4 or 8 lanes
// recorded in one select-based pass over their interleaved blocks, against
// each lane's own RunMetrics recording the same values with the scalar law.
// The values are half the time from a few levels, so that ties, exact zeros
// (an unloaded centreplate, an idle bump stop), -0.0, lifts and NaN occur
// often, else normal draws that keep the extremes moving. Each step records
// a random subset of the lanes, each lane at its own time and with its own
// settling time: every metric must be its scalar run's, bit for bit (the
// time at which an extreme is reached included).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "tests/run_metrics/metrics_test_util.hpp"

namespace railcar {
namespace {

Model assembled(const std::string& file) {
  LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / file);
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m) << diag.text();
  return m ? *m : Model{};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Half the time one of a few levels (so that values repeat and extremes
/// tie), else a normal draw (so that the extremes keep moving: a value a lane
/// did not record shows in its extremes); now and then an exact 0, -0.0 or NaN.
double draw(std::mt19937_64& rng, double scale) {
  const int k = std::uniform_int_distribution<int>(0, 79)(rng);
  if (k == 0) return std::numeric_limits<double>::quiet_NaN();
  if (k <= 8) return 0.0;
  if (k <= 10) return -0.0;
  if (k < 45) return scale * (static_cast<double>(k % 7) - 3.0) * 0.25;
  return scale * std::normal_distribution<double>()(rng);
}

/// The signs of the values a test draws: any, or only those of one sign and
/// the zeros of both (a value of the other sign flipped, NaN kept), so that a
/// maximum (a minimum) stays at a zero for the whole run and 0.0 meets -0.0
/// at the extreme again and again: std::max(0.0, -0.0) is 0.0 and
/// std::max(-0.0, 0.0) is -0.0 (the first unless the second is larger), which
/// a select on <= instead of < would turn round. The random signs cannot
/// reach that tie once an extreme has moved off zero (docs/performance.md).
enum class Signs { any, not_positive, not_negative };
double signed_as(Signs s, double x) {
  if (s == Signs::not_positive && x > 0.0) return -x;
  if (s == Signs::not_negative && x < 0.0) return -x;
  return x;
}

/// W lanes of m's metrics (lane `absent` without a run, -1: none), `steps`
/// steps of random values, against W scalar RunMetrics fed each lane's values.
void check_lane_metrics(const Model& m, const std::vector<std::string>& carbodies, int W, int absent, int steps,
                        LaneMetrics::Form form = LaneMetrics::Form::best, Signs signs = Signs::any) {
  std::mt19937_64 rng(26);
  std::vector<RunMetrics> lane_runs, scalar_runs;
  for (int l = 0; l < W; ++l) {
    MetricsOptions o;
    o.carbodies = carbodies;
    o.settle_time_s = 0.01 * l;  // lane 0 counts from its first record, lane l after about 100 l records
    lane_runs.emplace_back(m, o);
    scalar_runs.emplace_back(m, o);
  }
  std::vector<RunMetrics*> runs;
  for (int l = 0; l < W; ++l) runs.push_back(l == absent ? nullptr : &lane_runs[l]);
  LaneMetrics lanes(runs, W, form);
  ASSERT_TRUE(lanes.usable());

  const Data d(m);
  const int n = 2 * m.nq, rows = static_cast<int>(d.force.all().size()), channels = static_cast<int>(d.rail_z.size());
  std::vector<double> y(static_cast<size_t>(n) * W), force(static_cast<size_t>(rows) * W),
      rail(static_cast<size_t>(channels) * W), t(W, 0.0), h(W);
  for (int l = 0; l < W; ++l) h[l] = 1e-4 * (1.0 + 0.01 * l);
  std::vector<long> recorded(W, 0);
  for (int k = 0; k < steps; ++k) {
    for (double& x : y) x = signed_as(signs, draw(rng, 0.01));
    for (double& x : force) x = signed_as(signs, draw(rng, 1e5));
    for (double& x : rail) x = signed_as(signs, draw(rng, 0.002));
    unsigned on = 0;
    for (int l = 0; l < W; ++l)
      if (std::uniform_int_distribution<int>(0, 9)(rng) != 0) {
        on |= 1u << l;
        t[l] = t[l] + h[l];
      }
    lanes.record(t.data(), on, y.data(), force.data(), rail.data(), channels);
    for (int l = 0; l < W; ++l)
      if (on >> l & 1u) {
        scalar_runs[l].record(t[l], StepValues{y.data() + l, force.data() + l, rail.data() + l, channels, W});
        ++recorded[l];
      }
  }
  lanes.store();
  for (int l = 0; l < W; ++l) {
    SCOPED_TRACE("lane " + std::to_string(l) + " of " + std::to_string(W));
    const MetricsSummary lane = lane_runs[l].summary();
    const MetricsSummary scalar = l == absent ? RunMetrics(m, {}).summary() : scalar_runs[l].summary();
    if (l == absent) {
      EXPECT_EQ(lane.steps, 0);  // never recorded, its block never stored
      continue;
    }
    EXPECT_GT(scalar.steps, steps / 2);
    const auto a = flat_metrics(lane), b = flat_metrics(scalar);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i)
      EXPECT_TRUE(same_bits(a[i].second, b[i].second)) << a[i].first << ": " << a[i].second << " against " << b[i].second;
    EXPECT_EQ(metrics_texts(lane), metrics_texts(scalar));
  }
}

// The listing car: a carbody, 8 wheels, sidebearers, centreplate edges,
// spring nests and bump stops; lane 5 has no run. The 8 lanes are one row
// of AVX-512 registers where the CPU has it, else two rows of 4; the second
// test is the rows of 4 on every CPU (a CPU without AVX-512 runs both so).
TEST(LaneMetrics, EachLaneIsItsScalarRecordListingCarEightLanes) {
  check_lane_metrics(test::listing_car(), {"carbody"}, 8, 5, 3000);
}
TEST(LaneMetrics, EachLaneIsItsScalarRecordListingCarEightLanesAsRowsOfFour) {
  check_lane_metrics(test::listing_car(), {"carbody"}, 8, 5, 3000, LaneMetrics::Form::rows_of_4);
}
TEST(LaneMetrics, EachLaneIsItsScalarRecordListingCarFourLanes) {
  check_lane_metrics(test::listing_car(), {"carbody"}, 4, -1, 3000);
}
// The tie of 0.0 and -0.0 at a maximum (roll, pitch, wheel force: every
// value not positive) and at a minimum (every value not negative), in each
// form of the pass: each lane keeps the zero its scalar run keeps.
TEST(LaneMetrics, ASignedZeroTieAtAnExtremeIsTheScalarRunsEightLanes) {
  for (Signs s : {Signs::not_positive, Signs::not_negative}) {
    SCOPED_TRACE(s == Signs::not_positive ? "values not positive" : "values not negative");
    check_lane_metrics(test::listing_car(), {"carbody"}, 8, -1, 3000, LaneMetrics::Form::best, s);
    check_lane_metrics(test::listing_car(), {"carbody"}, 8, -1, 3000, LaneMetrics::Form::rows_of_4, s);
  }
}
TEST(LaneMetrics, ASignedZeroTieAtAnExtremeIsTheScalarRunsFourLanes) {
  for (Signs s : {Signs::not_positive, Signs::not_negative}) {
    SCOPED_TRACE(s == Signs::not_positive ? "values not positive" : "values not negative");
    check_lane_metrics(test::listing_car(), {"carbody"}, 4, -1, 3000, LaneMetrics::Form::best, s);
  }
}
// A wheelset with lateral wheel/rail laws: the axles' force extremes and their times.
TEST(LaneMetrics, EachLaneIsItsScalarRecordAxleLateral) {
  const Model m = assembled("wheelset_free.toml");
  ASSERT_FALSE(metric_sources(m, MetricRole::axle_lateral).empty());
  check_lane_metrics(m, {}, 4, 3, 3000);
}

}  // namespace
}  // namespace railcar
