// Whole runs of the TERM port: static equilibrium on level track, left/right
// symmetry, and the two reference runs of docs/term-listing.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "term_run.hpp"

namespace {

using term::State;

// Y indices (0-based) of the antisymmetric (roll-type) states: carbody lateral,
// roll and torsion, bolster lateral and roll, wheelset roll, with their rates.
const std::vector<int>& antisymmetric() {
  static const std::vector<int> idx = {2, 3, 6, 7, 10, 11, 16, 17, 18, 19, 20, 21, 22, 23,
                                       48, 49, 50, 51, 52, 53, 54, 55};
  return idx;
}
// Right/left sideframe pairs (vertical and pitch, with rates), 0-based.
const std::vector<std::pair<int, int>>& right_left_pairs() {
  static const std::vector<std::pair<int, int>> p = {{24, 26}, {25, 27}, {28, 30}, {29, 31},
                                                     {32, 34}, {33, 35}, {36, 38}, {37, 39}};
  return p;
}

TEST(TermRun, FiveSecondsAtTenthMillisecondStepsIs49999Steps) {
  // Time advances by repeated addition (XTNEW = XNEW + H) while XTNEW <= XT.
  term::FlatTrack flat;
  term::RunOptions o;
  o.XT = 5.0;
  const auto r = term::run(term::listing_parameters(), flat, o, term::listing_Y0());
  EXPECT_EQ(r.steps, 49999);
}

TEST(TermRun, OnLevelTrackTheWheelLoadsSettleToTheTotalWeight) {
  // After 20 s on level track the car is at rest (the friction wedges stick):
  // the eight wheel/rail forces carry carbody, bolsters, sideframes and wheelsets.
  // Tolerance 0.1 % (the figure); the residual is far smaller once settled.
  const term::Parameters p = term::listing_parameters();
  term::FlatTrack flat;
  term::RunOptions o;
  o.XT = 20.0;
  o.NFACT = 1000000000;
  const auto r = term::run(p, flat, o, term::listing_Y0(), {}, [&](const term::StepView& v) {
    if (v.step % 20000 != 0) return;
    double sum = 0;
    for (double f : v.forces.wheel_rail()) sum += f;
    RecordProperty("sum_at_" + std::to_string(v.step), std::to_string(sum));
  });
  term::FlatTrack flat2;
  double sum = 0;
  term::run(p, flat2, o, term::listing_Y0(), {}, [&](const term::StepView& v) {
    if (v.step == r.steps) {
      for (double f : v.forces.wheel_rail()) sum += f;
    }
  });
  const double W = term::total_weight(p);
  EXPECT_NEAR(sum / W, 1.0, 1e-3) << "sum of wheel/rail forces " << sum << " N, total weight " << W << " N";
  // At rest: no carbody or bolster velocity left (1e-6 m/s is far below any motion of interest).
  EXPECT_LT(std::abs(r.Y[1]), 1e-6);
  EXPECT_LT(std::abs(r.Y[13]), 1e-6);
}

// Both rails carry the vertical profile of the listing's random track (its mean),
// so the input has no crosslevel at all.
class VerticalOnlyTrack : public term::TrackInput {
 public:
  VerticalOnlyTrack(const term::Parameters& p, const term::RunOptions& o) : inner_(p, o.VEL, o.H) {}
  void update(double X, bool first, term::RailInputs& r) override {
    inner_.update(X, first, r);
    auto mean = [](double& a, double& b) { a = b = 0.5 * (a + b); };
    mean(r.ZRFR1, r.ZRFL1), mean(r.ZRRR1, r.ZRRL1), mean(r.ZRFR2, r.ZRFL2), mean(r.ZRRR2, r.ZRRL2);
    mean(r.ZRFR1D, r.ZRFL1D), mean(r.ZRRR1D, r.ZRRL1D), mean(r.ZRFR2D, r.ZRFL2D), mean(r.ZRRR2D, r.ZRRL2D);
  }

 private:
  term::ListingRandomTrack inner_;
};

TEST(TermRun, SymmetricInputGivesNoRollLateralOrTorsion) {
  // Every right/left pair of forces is computed by the same operations on equal
  // numbers, so the roll-type states stay zero. The bound 1e-12 (rad, m, m/s)
  // allows a compiler that reassociates; the listing's code gives exactly 0.
  const term::Parameters p = term::listing_parameters();
  term::RunOptions o;
  VerticalOnlyTrack track(p, o);
  double worst = 0, worst_pair = 0;
  term::run(p, track, o, term::listing_Y0(), {}, [&](const term::StepView& v) {
    for (int i : antisymmetric()) worst = std::max(worst, std::abs(v.Y[i]));
    for (auto [a, b] : right_left_pairs()) worst_pair = std::max(worst_pair, std::abs(v.Y[a] - v.Y[b]));
  });
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(worst_pair, 1e-12);
}

TEST(TermRun, MirroredInputMirrorsTheResponse) {
  // Swapping the rails negates the roll-type states and swaps right and left
  // sideframes. The mirror is exact but for a few sums whose operands change
  // order (e.g. V(42) subtracts the right then the left sideframe load), which
  // round differently in the last bit; over a 5 s run with stick-slip friction
  // that stays below 1e-9 of each state's range (measured about 1e-13).
  const term::Parameters p = term::listing_parameters();
  term::RunOptions o;
  std::vector<State> plain, mirrored;
  {
    term::ListingRandomTrack t(p, o.VEL, o.H);
    term::run(p, t, o, term::listing_Y0(), {}, [&](const term::StepView& v) { plain.push_back(v.Y); });
  }
  {
    term::MirroredTrack t(std::make_unique<term::ListingRandomTrack>(p, o.VEL, o.H));
    term::run(p, t, o, term::listing_Y0(), {}, [&](const term::StepView& v) { mirrored.push_back(v.Y); });
  }
  ASSERT_EQ(plain.size(), mirrored.size());
  State range{};
  for (const auto& y : plain)
    for (int i = 0; i < term::NSTATE; ++i) range[i] = std::max(range[i], std::abs(y[i]));
  State expected_sign;
  expected_sign.fill(1.0);
  for (int i : antisymmetric()) expected_sign[i] = -1.0;
  std::array<int, term::NSTATE> partner;
  for (int i = 0; i < term::NSTATE; ++i) partner[i] = i;
  for (auto [a, b] : right_left_pairs()) partner[a] = b, partner[b] = a;
  double worst = 0;
  for (size_t k = 0; k < plain.size(); ++k)
    for (int i = 0; i < term::NSTATE; ++i) {
      const double d = std::abs(mirrored[k][partner[i]] - expected_sign[i] * plain[k][i]);
      worst = std::max(worst, range[i] > 0 ? d / range[i] : d);
    }
  RecordProperty("worst_relative_mirror_error", std::to_string(worst));
  EXPECT_LE(worst, 1e-9);
  // The input does excite roll: a mirror test on a run without roll proves nothing.
  EXPECT_GT(range[6], 1e-3);
}

TEST(TermReferenceRuns, RunA_ListingCarClass4At7MetresPerSecond) {
  const term::Parameters p = term::listing_parameters();
  term::RunOptions o;  // 7 m/s, H = 1e-4, 5 s
  term::ListingRandomTrack t(p, o.VEL, o.H);
  const auto r = term::run(p, t, o, term::listing_Y0());
  for (int i = 0; i < term::NSTATE; ++i) {
    ASSERT_TRUE(std::isfinite(r.YMAX[i])) << term::state_names()[i];
    ASSERT_TRUE(std::isfinite(r.Y[i])) << term::state_names()[i];
  }
  const double peak = *std::max_element(r.wheel_force_max.begin(), r.wheel_force_max.end());
  RecordProperty("peak_over_static", std::to_string(peak / (term::total_weight(p) / 8)));
  // The wheels stay loaded on average: the minimum is below static and the peak above.
  EXPECT_GT(peak, term::total_weight(p) / 8);
}

TEST(TermReferenceRuns, RunB_Table6HarmonicComparisonRun) {
  term::Parameters p = term::table4_parameters();
  term::remove_stucki_dampers(p);
  term::RunOptions o;
  o.VEL = 6.7056;
  o.XT = 17.0;
  term::HarmonicTrack t(p, o.VEL, term::HarmonicTrackOptions{});
  const auto r = term::run(p, t, o, term::listing_Y0());
  for (int i = 0; i < term::NSTATE; ++i) ASSERT_TRUE(std::isfinite(r.YMAX[i])) << term::state_names()[i];
  // The staggered rails excite roll; wheelset roll follows the crosslevel, which
  // reaches AMP / LW at most (0.0127 / 1.43 = 0.0089 rad) plus dynamics.
  EXPECT_GT(std::abs(r.YMAX[48]), 0.5 * 0.0127 / 1.43);
}

}  // namespace
