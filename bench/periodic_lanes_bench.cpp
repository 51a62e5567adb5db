// The car's period map in lanes against one at a time (docs/periodic.md,
// "Lanes"): CarPeriodMap::advance_all of W states (a monodromy's columns:
// one state perturbed along W components), one period each at 14.5 m/s on
// 3 mm twist_roll joints, with the map in W lanes paired with the map one at
// a time in alternating blocks (the order swapped every block, as
// derivative_bench's paired ratios), and the per-block ratio of their times
// reported (median, 90th percentile): the cost of a period integration in
// lanes over its cost on its own, in this process, on this machine as loaded.
//   ./build/bench/railcar_periodic_lanes_bench --benchmark_min_time=5
// BM_PeriodBlock4AtFourSpeeds*: a block's batch (advance_each at four
// speeds) in 4 lanes over one at a time, with each lane's own rail samples
// and with the samples shared across the speeds (--shared-rail-samples).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>

#include "core/case/case_options.hpp"
#include "core/case/case_run.hpp"
#include "core/studies/periodic/car_period_map.hpp"

namespace {

using railcar::periodic::CarPeriodMap;

struct Car {
  railcar::LoadedCase lc;
  explicit Car(const std::string& file) {
    railcar::CaseOptions o;
    o.file = std::string(RAILCAR_ASSEMBLIES_DIR) + "/" + file;
    o.load.track = "harmonic";
    o.load.track_params = {"input=twist_roll", "amplitude=0.003"};
    lc = railcar::load_case(o);
  }
  std::unique_ptr<CarPeriodMap> map(int lanes, bool shared_samples = false) const {
    return std::make_unique<CarPeriodMap>(lc.spec, *lc.model,
                                          railcar::case_metrics_options(lc.spec, *lc.model, railcar::AarCase::none, 0.0),
                                          lanes, shared_samples);
  }
};

template <int W>
void lanes_over_one(benchmark::State& st, const char* file) {
  constexpr double speed = 14.5;
  const Car car(file);
  const std::unique_ptr<CarPeriodMap> one = car.map(1), lanes = car.map(W);
  if (lanes->lanes() != W) return st.SkipWithError(("no lane kernel: " + lanes->lanes_note()).c_str());
  std::vector<double> x = one->rest_state();
  one->fix_discretisation(speed), lanes->fix_discretisation(speed);
  one->advance(speed, 2, x);
  std::vector<std::vector<double>> start(W, x);
  for (int l = 0; l < W; ++l) start[l][l] += 1e-5;
  const std::vector<double> speeds(W, speed);
  using Clock = std::chrono::steady_clock;
  auto block = [&](CarPeriodMap& map) {
    std::vector<std::vector<double>> xs = start;
    std::vector<char> ok;
    const Clock::time_point t0 = Clock::now();
    map.advance_all(speeds, 1, xs, ok);
    benchmark::DoNotOptimize(xs.data());
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  std::vector<double> ratio;
  bool lanes_first = true;
  for (auto _ : st) {
    double tl, t1;
    if (lanes_first) tl = block(*lanes), t1 = block(*one);
    else t1 = block(*one), tl = block(*lanes);
    lanes_first = !lanes_first;
    ratio.push_back(tl / t1);
  }
  if (ratio.empty()) return;
  std::sort(ratio.begin(), ratio.end());
  auto at = [&](double q) { return ratio[static_cast<size_t>(q * static_cast<double>(ratio.size() - 1))]; };
  st.counters["ratio_median"] = at(0.5);
  st.counters["ratio_p90"] = at(0.9);
  st.counters["blocks"] = static_cast<double>(ratio.size());
  st.counters["steps_per_period"] = static_cast<double>(one->steps_per_period(speed));
}

// A block's batch (advance_each: four states at four speeds of the grid,
// 0.0339 m/s apart, 14.5 m/s down, one step count of the shared samples) in
// 4 lanes against one at a time, with the rails sampled per lane (shared =
// false: each lane its own) or once per stage across the speeds (true:
// --shared-rail-samples), the same map options on both sides.
void block4(benchmark::State& st, const char* file, bool shared) {
  const Car car(file);
  const std::unique_ptr<CarPeriodMap> one = car.map(1, shared), lanes = car.map(4, shared);
  if (lanes->lanes() != 4) return st.SkipWithError(("no lane kernel: " + lanes->lanes_note()).c_str());
  std::vector<double> speeds;
  for (int l = 0; l < 4; ++l) speeds.push_back(14.5 - 0.0339 * l);
  std::vector<double> x = one->rest_state();
  one->fix_discretisation(speeds[0]);
  one->advance(speeds[0], 2, x);
  const std::vector<std::vector<double>> start(4, x);
  using Clock = std::chrono::steady_clock;
  auto block = [&](CarPeriodMap& map) {
    std::vector<std::vector<double>> xs = start;
    std::vector<char> ok;
    const Clock::time_point t0 = Clock::now();
    map.advance_each(speeds, 1, xs, ok);
    benchmark::DoNotOptimize(xs.data());
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  std::vector<double> ratio;
  bool lanes_first = true;
  for (auto _ : st) {
    double tl, t1;
    if (lanes_first) tl = block(*lanes), t1 = block(*one);
    else t1 = block(*one), tl = block(*lanes);
    lanes_first = !lanes_first;
    ratio.push_back(tl / t1);
  }
  if (ratio.empty()) return;
  std::sort(ratio.begin(), ratio.end());
  auto at = [&](double q) { return ratio[static_cast<size_t>(q * static_cast<double>(ratio.size() - 1))]; };
  st.counters["ratio_median"] = at(0.5);
  st.counters["ratio_p90"] = at(0.9);
  st.counters["blocks"] = static_cast<double>(ratio.size());
  st.counters["one_step_count"] = one->steps_per_period(speeds[0]) == one->steps_per_period(speeds[3]) ? 1 : 0;
}

void lanes8(benchmark::State& st, const char* file) { lanes_over_one<8>(st, file); }
void block4_own(benchmark::State& st, const char* file) { block4(st, file, false); }
void block4_shared(benchmark::State& st, const char* file) { block4(st, file, true); }
void lanes4(benchmark::State& st, const char* file) { lanes_over_one<4>(st, file); }

}  // namespace

BENCHMARK_CAPTURE(lanes8, corrected, "listing_car_corrected.toml")
    ->Name("BM_PeriodLanes8OverOne_Corrected")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(lanes4, corrected, "listing_car_corrected.toml")
    ->Name("BM_PeriodLanes4OverOne_Corrected")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(lanes8, listing, "listing_car.toml")
    ->Name("BM_PeriodLanes8OverOne_Listing")
    ->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(block4_own, corrected, "listing_car_corrected.toml")
    ->Name("BM_PeriodBlock4AtFourSpeedsOverOne_OwnRails_Corrected")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(block4_shared, corrected, "listing_car_corrected.toml")
    ->Name("BM_PeriodBlock4AtFourSpeedsOverOne_SharedRails_Corrected")
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
