// The car's period map in lanes (core/studies/periodic/car_period_map.hpp,
// CarPeriodMap::advance_all; docs/periodic.md "Lanes"): the batches of period
// integrations the engine makes (the monodromy's columns, the continuation's
// parameter column, central differences, the perturbation check's runs) run
// 8 at a time in the car's lane kernel, and every result is the one-at-a-time
// map's bit for bit, the held slider memories included (each lane carries its
// own). The corrected car on 12.7 mm twist_roll joints at 12.5 m/s, where all
// four wedges stick all period (docs/periodic.md, "Held memories"), from two
// periods after rest: about 2 s of CPU (one monodromy each way, a short
// perturbation check).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/rail/profile_rail.hpp"

#include "core/case/case_options.hpp"
#include "core/case/case_run.hpp"
#include "core/studies/periodic/car_period_map.hpp"
#include "core/studies/periodic/floquet.hpp"
#include "core/studies/periodic/perturbation_growth.hpp"
#include "core/studies/periodic/shooting.hpp"

namespace railcar::periodic {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), static_cast<size_t>(a.size()) * sizeof(double)) == 0);
}

struct Car {
  LoadedCase lc;
  Car() {
    CaseOptions o;
    o.file = std::string(RAILCAR_ASSEMBLIES_DIR) + "/listing_car_corrected.toml";
    o.load.track = "harmonic";
    o.load.track_params = {"input=twist_roll", "amplitude=0.0127"};
    lc = load_case(o);
  }
  std::unique_ptr<CarPeriodMap> map(int lanes, bool shared_samples = false) const {
    return std::make_unique<CarPeriodMap>(lc.spec, *lc.model,
                                          case_metrics_options(lc.spec, *lc.model, AarCase::none, 0.0), lanes,
                                          shared_samples);
  }
};

constexpr double kSpeed = 12.5;

TEST(CarLanes, EveryBatchOfIntegrationsInLanesIsTheOneAtATimeMapsBitForBit) {
  const Car car;
  const std::unique_ptr<CarPeriodMap> one = car.map(1), lanes = car.map(8);
  if (lanes->lanes() != 8) GTEST_SKIP() << "no lane kernel here: " << lanes->lanes_note();
  // Two periods from rest, then the image of one more: the state the engine differentiates about.
  std::vector<double> x = one->rest_state();
  one->fix_discretisation(kSpeed), lanes->fix_discretisation(kSpeed);
  ASSERT_TRUE(one->advance(kSpeed, 2, x));
  std::vector<double> phi = x;
  ASSERT_TRUE(one->advance(kSpeed, 1, phi));
  // The memories are held: all four wedges stuck all period, so every lane of
  // a memory's column carries a memory of its own that comes back bit for bit.
  const std::vector<int> held = held_memories(*one, x, phi);
  ASSERT_EQ(held.size(), 4u);

  ShootingOptions so;
  so.fd_step = 1e-2;  // SpeedResponseOptions' step
  const long integrations = period_integrations();
  const long steps_one = one->steps_taken();
  const Eigen::MatrixXd M1 = monodromy(*one, kSpeed, x, phi, so);
  const long counted_one = period_integrations() - integrations;
  const Eigen::MatrixXd M8 = monodromy(*lanes, kSpeed, x, phi, so);
  EXPECT_TRUE(same_bits(M1, M8));
  EXPECT_EQ(period_integrations() - integrations, 2 * counted_one);  // counted as one at a time
  EXPECT_EQ(counted_one, one->dimension());
  EXPECT_EQ(lanes->steps_taken(), one->steps_taken() - steps_one);
  // Most columns in lanes (a short last chunk may run on its own), by fewer batch steps than lane steps.
  EXPECT_GT(lanes->lane_steps_taken(), lanes->steps_taken() / 2);
  EXPECT_LE(lanes->lane_steps_taken(), lanes->steps_taken());
  EXPECT_GT(lanes->batch_steps_taken(), 0);
  EXPECT_LT(lanes->batch_steps_taken(), lanes->lane_steps_taken() / 4);
  // A held memory's column: its lane's memory, stepped by h, comes back
  // exactly, and the other held memories (their own values in that lane) too.
  for (int k : held) {
    const double h = so.fd_step * one->scale()[k];
    EXPECT_EQ(M8(k, k), ((x[k] + h) - phi[k]) / h) << "memory " << k;
    for (int k2 : held) {
      if (k2 == k) continue;
      EXPECT_EQ(M8(k2, k), 0.0) << "memory " << k2 << " in memory " << k << "'s column";
    }
  }

  // Central differences with the parameter's column (the continuation's
  // linearisation): each column's + and - runs, the speed stepped in the last.
  so.central_differences = true;
  const int n = one->dimension();
  const std::vector<int> js = {held[0], 0, n};
  const std::vector<double> hs = {1e-5, 1e-5, 1e-4};
  auto what = [](int j) { return "column " + std::to_string(j); };
  const auto c1 = difference_columns(*one, kSpeed, x, phi, js, hs, so, what);
  const auto c8 = difference_columns(*lanes, kSpeed, x, phi, js, hs, so, what);
  for (size_t c = 0; c < js.size(); ++c) EXPECT_TRUE(same_bits(c1[c], c8[c])) << "column " << js[c];

  // The perturbation check's runs (the orbit and two sizes along each
  // direction the differences call unstable), a period at a time together.
  // Here the differences call the state stable (max |mu| 0.66), so the check
  // is given 2 M: the same directions, their multipliers outside the unit
  // circle, so that it runs (its verdict is not what is compared, its runs are).
  const Eigen::MatrixXd M2 = 2.0 * M1;
  Floquet f1 = floquet(M2, held), f8 = f1;
  ASSERT_FALSE(f1.stable) << "max |mu| " << f1.max_modulus;
  GrowthOptions go;
  go.periods = 4;  // the default 24 in a test would be 120 period integrations a map
  const long before_check = period_integrations();
  check_by_perturbation(*one, kSpeed, 1, x, M2, held, f1, go);
  const long check_one = period_integrations() - before_check;
  check_by_perturbation(*lanes, kSpeed, 1, x, M2, held, f8, go);
  EXPECT_EQ(period_integrations() - before_check, 2 * check_one);
  EXPECT_EQ(check_one, go.periods * (1 + 2 * go.max_directions));  // the orbit, and two sizes along two directions
  EXPECT_GT(f1.growth, 0);
  EXPECT_EQ(std::memcmp(&f1.growth, &f8.growth, sizeof(double)), 0);
  EXPECT_EQ(f1.stable, f8.stable);
}

// A batch that fails part way (a speed the track cannot be run at) ends
// there, as advance() in turn: the ones before it are advance()'s, the verdict
// false from it on, and the steps counted those of the runs made.
TEST(CarLanes, ABatchEndsAtItsFirstFailureAsOneAtATime) {
  const Car car;
  const std::unique_ptr<CarPeriodMap> one = car.map(1), lanes = car.map(8);
  if (lanes->lanes() != 8) GTEST_SKIP() << "no lane kernel here: " << lanes->lanes_note();
  const std::vector<double> x = one->rest_state();
  one->fix_discretisation(kSpeed), lanes->fix_discretisation(kSpeed);
  std::vector<std::vector<double>> a(5, x);
  for (int l = 0; l < 5; ++l) a[l][l] += 1e-4;
  std::vector<std::vector<double>> b = a;
  const std::vector<double> speeds = {kSpeed, kSpeed, kSpeed + 1e-4, 1e4, kSpeed};
  std::vector<char> ok1, ok8;
  one->advance_all(speeds, 1, a, ok1);  // PeriodicSystem's: advance() in turn
  lanes->advance_all(speeds, 1, b, ok8);
  EXPECT_EQ(ok1, (std::vector<char>{1, 1, 1, 0, 0}));
  EXPECT_EQ(ok8, ok1);
  for (int l = 0; l < 3; ++l) EXPECT_TRUE(same_bits(a[l], b[l])) << "lane " << l;
  EXPECT_EQ(lanes->steps_taken(), one->steps_taken());
}

// Block shooting's integrations (advance_each, docs/periodic.md "Block
// shooting"): eight states at eight speeds of a grid (0.0339 m/s apart, the
// bench's step) in one batch, each lane with the discretisation fixed at its
// own speed, are the one-at-a-time map's fix_discretisation then advance()
// bit for bit, every lane's verdict its own (a speed the track cannot be run
// at fails alone), and the steps counted those of the runs made.
TEST(CarLanes, IntegrationsAtTheirOwnSpeedsInLanesAreEachOnesOwnBitForBit) {
  const Car car;
  const std::unique_ptr<CarPeriodMap> one = car.map(1), lanes = car.map(8);
  if (lanes->lanes() != 8) GTEST_SKIP() << "no lane kernel here: " << lanes->lanes_note();
  const std::vector<double> x = one->rest_state();
  std::vector<double> speeds;
  std::vector<std::vector<double>> a;
  for (int l = 0; l < 8; ++l) {
    speeds.push_back(kSpeed + 0.0339 * l);
    a.push_back(x);
    a.back()[l] += 1e-4;
  }
  speeds[5] = 1e4;  // cannot be run: fails alone
  // Their step counts differ: the lanes leave the batch after their own steps.
  ASSERT_NE(one->steps_per_period(speeds[0]), one->steps_per_period(speeds[7]));
  std::vector<std::vector<double>> b = a;
  std::vector<char> ok1(8, 0), ok8;
  for (int l = 0; l < 8; ++l) {
    one->fix_discretisation(speeds[l]);
    ok1[l] = one->advance(speeds[l], 1, a[l]);
  }
  lanes->fix_discretisation(kSpeed + 1);  // another discretisation held: each lane fixes its own
  lanes->advance_each(speeds, 1, b, ok8);
  EXPECT_EQ(ok1, (std::vector<char>{1, 1, 1, 1, 1, 0, 1, 1}));
  EXPECT_EQ(ok8, ok1);
  for (int l = 0; l < 8; ++l) {
    if (ok1[l]) {
      EXPECT_TRUE(same_bits(a[l], b[l])) << "lane " << l;
    }
  }
  EXPECT_EQ(lanes->steps_taken(), one->steps_taken());
  EXPECT_EQ(lanes->lane_steps_taken(), lanes->steps_taken());  // seven in lanes, none on its own
}

// Shared rail samples (docs/periodic.md, "Shared rail samples"): the rails
// of lanes at their own speeds but one step count per period, sampled once at
// the first lane's distances, each lane's rates scaled by its own speed
// (ProfileRail::update_lanes_at_distance), against each lane's own update().
// Four ProfileRails on one harmonic profile at four speeds 0.0339 m/s apart
// (the bench's grid step), each at stage c of step k of a period of N steps
// from t0 = n0 T: at one distance in exact arithmetic.
TEST(SharedRailSamples, LanesAtOneDistanceGetTheirOwnRailsToTheRoundingOfTheirDistances) {
  const Car car;
  const Model& m = *car.lc.model;
  const std::shared_ptr<const RailProfile> profile =
      make_generator_profile(car.lc.spec.rail, car.lc.spec.solver, m.axle_x);
  const double L = track_wavelength(car.lc.spec), s0 = start_distance(car.lc.spec.rail, m.axle_x);
  constexpr int W = 4;
  constexpr long N = 9728, n0 = 3;
  const int channels = static_cast<int>(m.axle_x.size()) * 2;
  std::vector<std::unique_ptr<ProfileRail>> rails;
  std::vector<const ProfileRail*> ptr(W);
  for (int l = 0; l < W; ++l) {
    const double V = kSpeed + 0.0339 * l;
    rails.push_back(std::make_unique<ProfileRail>(profile, m.axle_x, V, L / V / N, s0, false, "harmonic"));
    ptr[l] = rails.back().get();
  }
  std::vector<double> z(channels * W), zd(channels * W), own_z(channels), own_zd(channels);
  double worst_z = 0, worst_zd = 0;
  int compared = 0;
  // Stages 2 and 4 (c = 1/2, 1) of a few steps over the period, the rails in every phase of the joints.
  for (long k = 0; k < N; k += 97)
    for (double c : {0.5, 1.0}) {
      std::vector<double> t(W);
      for (int l = 0; l < W; ++l) {
        const double T = L / (kSpeed + 0.0339 * l), h = T / N;
        t[l] = n0 * T + (k + c) * h;
      }
      unsigned active = (1u << W) - 1;
      std::vector<std::exception_ptr> error(W);
      const LaneRails out{W, z.data(), zd.data(), nullptr, nullptr};
      ASSERT_TRUE(rails[0]->update_lanes_at_distance(t[0], ptr.data(), active, active, out, error.data()));
      ASSERT_EQ(active, (1u << W) - 1);
      for (int l = 0; l < W; ++l) {
        rails[l]->update(t[l], false, own_z.data(), own_zd.data());
        for (int ch = 0; ch < channels; ++ch) {
          const double dz = std::abs(z[ch * W + l] - own_z[ch]), dzd = std::abs(zd[ch * W + l] - own_zd[ch]);
          if (l == 0) {
            // The lead lane's own distances: its own update's bits.
            EXPECT_EQ(dz, 0.0);
            EXPECT_EQ(dzd, 0.0);
          }
          worst_z = std::max(worst_z, dz), worst_zd = std::max(worst_zd, dzd);
          ++compared;
        }
      }
    }
  // The distances s_0 + V_l t_l (about 50 m) agree to a few ulps of 50 m
  // (7e-15 m each: |ds| <= 3e-14 m): z differs by at most the slope (A pi / L
  // = 3.4e-3 at 12.7 mm) times that, 1e-16 m, and zd = V slope by V A (pi /
  // L)^2 |ds| = 3.4e-16 m/s (or by the jump of the slope where a sample is
  // within |ds| of a cusp: none at these k). Found 6.8e-17 m and 2.3e-16 m/s;
  // the bounds below are ten times the estimates. A lane whose rates are
  // scaled by the lead lane's speed (0.27-0.81 % off) is 3.4e-4 m/s off.
  EXPECT_LE(worst_z, 1e-15);
  EXPECT_LE(worst_zd, 3e-15);
  EXPECT_GT(compared, 0);
  // Another profile object (or axles, or s_0) is not at one distance: no lane form.
  const auto other = std::make_unique<ProfileRail>(
      make_generator_profile(car.lc.spec.rail, car.lc.spec.solver, m.axle_x), m.axle_x, kSpeed, 1e-4, s0 + 1.0,
      false, "harmonic");
  ptr[2] = other.get();
  unsigned active = (1u << W) - 1;
  std::vector<std::exception_ptr> error(W);
  const LaneRails out{W, z.data(), zd.data(), nullptr, nullptr};
  EXPECT_FALSE(rails[0]->update_lanes_at_distance(1.0, ptr.data(), active, active, out, error.data()));
}

// The car's period map with shared rail samples: one period of four states
// at four speeds of one step count, in four lanes (advance_each, the block's
// batch), against each state on its own (fix_discretisation then advance(),
// its own rail samples at the same step count). The lane that leads the
// group (its own distances) and a lane at its speed are advance()'s bit for
// bit; the others within the rounding of their distances carried through a
// period.
TEST(SharedRailSamples, ABlocksLanesAtTheirOwnSpeedsAreEachOnesOwnToRounding) {
  const Car car;
  const std::unique_ptr<CarPeriodMap> one = car.map(1, true), lanes = car.map(4, true);
  if (lanes->lanes() != 4) GTEST_SKIP() << "no lane kernel here: " << lanes->lanes_note();
  std::vector<double> x = one->rest_state();
  one->fix_discretisation(kSpeed);
  ASSERT_TRUE(one->advance(kSpeed, 2, x));
  const std::vector<double> speeds = {kSpeed, kSpeed, kSpeed + 0.0339, kSpeed + 2 * 0.0339};
  // One step count: the unshared counts differ, the shared ones are one multiple of 128.
  const std::unique_ptr<CarPeriodMap> plain = car.map(1);
  ASSERT_NE(plain->steps_per_period(speeds[0]), plain->steps_per_period(speeds[3]));
  for (double v : speeds) {
    ASSERT_EQ(one->steps_per_period(v), one->steps_per_period(speeds[0]));
    ASSERT_EQ(one->steps_per_period(v) % CarPeriodMap::kSharedStepQuantum, 0);
    ASSERT_GE(one->steps_per_period(v), plain->steps_per_period(v));
  }
  std::vector<std::vector<double>> a(4, x);
  a[1][3] += 1e-4, a[2][5] += 1e-4;
  std::vector<std::vector<double>> b = a;
  std::vector<char> ok1(4, 0), ok4;
  for (int l = 0; l < 4; ++l) {
    one->fix_discretisation(speeds[l]);
    ok1[l] = one->advance(speeds[l], 1, a[l]);
  }
  lanes->advance_each(speeds, 1, b, ok4);
  ASSERT_EQ(ok1, (std::vector<char>{1, 1, 1, 1}));
  ASSERT_EQ(ok4, ok1);
  EXPECT_TRUE(same_bits(a[0], b[0]));
  EXPECT_TRUE(same_bits(a[1], b[1]));
  const std::vector<double> s = one->scale();
  for (int l = 2; l < 4; ++l) {
    EXPECT_FALSE(same_bits(a[l], b[l])) << "lane " << l << " (another speed: not its own distances' bits)";
    // Rails within 1e-16 m of the lane's own (the test above) carried
    // through one period of 9728 steps: found 2.3e-11 and 7.1e-12 of the
    // scales (lanes 2 and 3). 1e-8 leaves a factor of 400 for another
    // compiler's rounding and is 1e-5 of the shooting's tolerance (2e-3); a
    // lane whose rates are scaled by the lead lane's speed is 1.5e-3 and
    // 3.7e-3 of the scales off (made to fail so).
    EXPECT_LE(scaled_distance(a[l], b[l], s), 1e-8) << "lane " << l;
  }
  EXPECT_EQ(lanes->lane_steps_taken(), lanes->steps_taken());
}

}  // namespace
}  // namespace railcar::periodic
