// fra_psd: the FRA table against the listing's White constants, the lines'
// power against the closed-form PSD integral, the tabulation against the direct
// cosine sum, the Welch estimate against the 95 % chi-square band,
// reproducibility (a seed's track whatever the run's length, the blocks against
// the period's tables) and option errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <string>

#include "fra_psd/fra_psd.hpp"
#include "welch.hpp"

namespace {

using railcar::fra_psd::FraClass;
using railcar::fra_psd::FraPsdOptions;
using railcar::fra_psd::FraPsdTrack;
using railcar::fra_psd::SpectralLine;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Closed-form antiderivatives of S_v and S_c (partial fractions), written
// independently of the generator's numerical bin integration.
double vertical_antiderivative(const FraClass& c, double k, double W) {
  return k * c.A_v * (-1.0 / W - std::atan(W / c.Omega_c) / c.Omega_c);
}
double crosslevel_antiderivative(const FraClass& c, double k, double W) {
  const double Wc = c.Omega_c, Ws = c.Omega_s;
  return 4.0 * k * c.A_v * Wc * Wc / (Ws * Ws - Wc * Wc) * (std::atan(W / Wc) / Wc - std::atan(W / Ws) / Ws);
}
double band_variance(const FraPsdTrack& t, bool vertical) {
  const auto& o = t.options();
  FraClass c = railcar::fra_psd::fra_class(o.track_class);
  // The lateral pair: the alignment is the vertical form with A_a, the gauge the crosslevel's.
  if (o.lateral && vertical) c.A_v = o.alignment_roughness > 0 ? o.alignment_roughness : c.A_a;
  const double lo = kTwoPi / o.max_wavelength, hi = kTwoPi / o.min_wavelength;
  auto F = vertical ? vertical_antiderivative : crosslevel_antiderivative;
  return F(c, o.safety_factor, hi) - F(c, o.safety_factor, lo);
}
double line_power(const std::vector<SpectralLine>& lines) {
  double p = 0;
  for (const auto& l : lines) p += 0.5 * l.amplitude * l.amplitude;
  return p;
}

TEST(FraPsdTable, AgreesWithTheWhiteConstantsOfTheListingForClasses4To6) {
  // RAILF1 (White et al. 1978, from the same FRA analysis) codes BOMEGC = 0.8246
  // and BOMEGS = 1.13, 0.821, 0.438, AV = 2.39e-5, 9.35e-6, 1.5e-6 for classes
  // 4, 5, 6: an independent check of the table typed in fra_psd.cpp.
  const double listing_Ws[3] = {1.13, 0.821, 0.438}, listing_AV[3] = {2.39e-5, 9.35e-6, 1.5e-6};
  // Tolerances: half a unit of the listing's last printed digit for Omega_s;
  // one unit of the fourth decimal for Omega_c (0.8245 against 0.8246, the two
  // sources round differently).
  const double tol_Ws[3] = {0.005, 0.0005, 0.0005};
  double ratio[3];
  for (int i = 0; i < 3; ++i) {
    const FraClass c = railcar::fra_psd::fra_class(4 + i);
    EXPECT_NEAR(c.Omega_s, listing_Ws[i], tol_Ws[i]) << "class " << 4 + i;
    EXPECT_NEAR(c.Omega_c, 0.8246, 1.0001e-4);
    ratio[i] = listing_AV[i] / c.A_v;
  }
  // The listing's AV is proportional to A_v with one factor for all three
  // classes (0.4446, 0.4463, 0.4425 found); 1 % allows for its 2-3 significant
  // digits (1.5e-6 is only known to 3 %). A mistyped table entry breaks this.
  RecordProperty("AV_over_Av_class4", std::to_string(ratio[0]));
  EXPECT_NEAR(ratio[1] / ratio[0], 1.0, 0.01);
  EXPECT_NEAR(ratio[2] / ratio[0], 1.0, 0.01);
}

TEST(FraPsdTable, RejectsClassesOutside1To6) {
  EXPECT_THROW(railcar::fra_psd::fra_class(0), std::invalid_argument);
  EXPECT_THROW(railcar::fra_psd::fra_class(7), std::invalid_argument);
}

class FraPsdClasses : public ::testing::TestWithParam<int> {};

TEST_P(FraPsdClasses, LinePowerEqualsTheClosedFormPsdIntegralOverTheBand) {
  FraPsdOptions o;
  o.track_class = GetParam();
  const FraPsdTrack t(o);
  // 1e-10: the 4-point Gauss rule per bin is exact to ~1e-20 relative, summing
  // ~9 000 positive terms loses ~1e-12; the closed forms lose ~1e-14.
  EXPECT_NEAR(line_power(t.vertical_lines()) / band_variance(t, true), 1.0, 1e-10);
  EXPECT_NEAR(line_power(t.crosslevel_lines()) / band_variance(t, false), 1.0, 1e-10);
  // The first and last lines' bins are clipped to the band edges.
  EXPECT_LE(std::abs(t.vertical_lines().front().omega - kTwoPi / o.max_wavelength), 0.5 * t.line_spacing());
  EXPECT_LE(std::abs(t.vertical_lines().back().omega - kTwoPi / o.min_wavelength), 0.5 * t.line_spacing());
}

TEST_P(FraPsdClasses, RmsOverOnePeriodEqualsThePsdIntegral) {
  // The tabulated profile is a trigonometric polynomial of period L_p sampled
  // at M points per period with every line below Nyquist, so its mean square
  // over the table is exactly sum a^2/2 (discrete Parseval). 1e-9: the FFT's
  // rounding (~1e-15 log2 M of the largest amplitude) squared and summed.
  FraPsdOptions o;
  o.track_class = GetParam();
  // Class 4 on the default tables (every block of the period), the others on
  // the period's one FFT, the same lines (a third of the time).
  if (o.track_class != 4) o.table = railcar::fra_psd::Table::period;
  const FraPsdTrack t(o);
  for (bool vertical : {true, false}) {
    const auto& z = vertical ? t.vertical_table() : t.crosslevel_table();
    double ms = 0;
    for (std::size_t j = 0; j + 1 < z.size(); ++j) ms += z[j] * z[j];
    ms /= static_cast<double>(z.size() - 1);
    const double var = band_variance(t, vertical);
    EXPECT_NEAR(ms / var, 1.0, 1e-9) << (vertical ? "vertical" : "crosslevel");
    std::printf("[ rms      ] class %d %s: RMS %.6g m, sqrt(PSD integral) %.6g m, |ratio - 1| of squares %.2g\n",
                GetParam(), vertical ? "vertical" : "crosslevel", std::sqrt(ms), std::sqrt(var), std::abs(ms / var - 1));
    RecordProperty(vertical ? "vertical_rms_m" : "crosslevel_rms_m", std::to_string(std::sqrt(ms)));
  }
}

INSTANTIATE_TEST_SUITE_P(AllClasses, FraPsdClasses, ::testing::Values(1, 2, 3, 4, 5, 6));

TEST(FraPsd, InterpolationMatchesTheDirectCosineSumWithinTheHermiteBound) {
  FraPsdOptions o;
  o.track_class = 4;
  o.seed = 7;
  const FraPsdTrack t(o);
  const double h = o.grid_step;
  // Cubic Hermite with exact node slopes: |e| <= h^4/384 max|f''''| and
  // |e'| <= sqrt(3)/216 h^3 max|f''''| (Birkhoff-Priver); max|f''''| <= sum a Omega^4.
  // Plus 1e-12 m for the FFT's rounding.
  auto bounds = [&](const std::vector<SpectralLine>& lines) {
    double f4 = 0;
    for (const auto& l : lines) f4 += l.amplitude * std::pow(l.omega, 4);
    return std::pair{std::pow(h, 4) / 384.0 * f4 + 1e-12, std::sqrt(3.0) / 216.0 * std::pow(h, 3) * f4 + 1e-11};
  };
  const auto [ev, ev1] = bounds(t.vertical_lines());
  const auto [ec, ec1] = bounds(t.crosslevel_lines());
  auto direct = [](const std::vector<SpectralLine>& lines, double s, double& z, double& d) {
    z = d = 0;
    for (const auto& l : lines) {
      z += l.amplitude * std::cos(l.omega * s + l.phase);
      d -= l.amplitude * l.omega * std::sin(l.omega * s + l.phase);
    }
  };
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> pick(-2.0 * t.period(), 2.0 * t.period());  // periodic in s
  double worst_v = 0, worst_c = 0;
  for (int i = 0; i < 300; ++i) {
    const double s = pick(rng);
    const auto p = t.at(s);
    double v, vd, c, cd;
    direct(t.vertical_lines(), s, v, vd);
    direct(t.crosslevel_lines(), s, c, cd);
    // The direct sum at |s| ~ 2.6e4 m loses ~|s| Omega eps in each phase: 1e-12 m, inside the bounds.
    EXPECT_NEAR(0.5 * (p.left_z + p.right_z), v, ev) << "s = " << s;
    EXPECT_NEAR(p.right_z - p.left_z, c, ec) << "s = " << s;
    EXPECT_NEAR(0.5 * (p.left_slope + p.right_slope), vd, ev1) << "s = " << s;
    EXPECT_NEAR(p.right_slope - p.left_slope, cd, ec1) << "s = " << s;
    worst_v = std::max(worst_v, std::abs(0.5 * (p.left_z + p.right_z) - v));
    worst_c = std::max(worst_c, std::abs(p.right_z - p.left_z - c));
  }
  std::printf("[ interp   ] max |error| vertical %.3g m (bound %.3g), crosslevel %.3g m (bound %.3g)\n", worst_v, ev,
              worst_c, ec);
  RecordProperty("max_vertical_error_m", std::to_string(worst_v));
  RecordProperty("max_crosslevel_error_m", std::to_string(worst_c));
  RecordProperty("vertical_bound_m", std::to_string(ev));
}

TEST(FraPsd, AtNodesTheRailsAreTheTabulatedValuesExactly) {
  // t = 0 in a cell: the power form's value is its c_0, the rail's table value
  // z = v -+ c/2 at that node, bit for bit; at the far end of the cell (t -> 1)
  // the cubic reaches the next node's value to rounding (c_0 + c_1 + c_2 + c_3
  // = z_1 in exact arithmetic; 1e-15 m against values of ~1e-2 m: a few ulps).
  FraPsdOptions o;
  o.repeat_length = 1000.0;
  o.seed = 11;
  o.grid_step = 1.0 / 16.0;  // a power of two: s = j h and s / h are exact, so t is exactly 0 at a node
  const FraPsdTrack t(o);
  const auto& v = t.vertical_table();
  const auto& c = t.crosslevel_table();
  const double h = o.grid_step;
  for (std::size_t j : {std::size_t{0}, std::size_t{1}, std::size_t{777}, v.size() - 2}) {
    const auto p = t.at(static_cast<double>(j) * h);
    EXPECT_EQ(p.left_z, v[j] - 0.5 * c[j]) << "node " << j;
    EXPECT_EQ(p.right_z, v[j] + 0.5 * c[j]) << "node " << j;
    const auto q = t.at(std::nextafter(static_cast<double>(j + 1) * h, 0.0));  // the end of cell j
    EXPECT_NEAR(q.left_z, v[j + 1] - 0.5 * c[j + 1], 1e-15) << "node " << j + 1;
    EXPECT_NEAR(q.right_z, v[j + 1] + 0.5 * c[j + 1], 1e-15) << "node " << j + 1;
  }
}

TEST(FraPsd, SamplingManyDistancesAtOnceGivesTheBitsOfAt) {
  // RailProfile::sample (the run's call, every axle at once) against at(),
  // over the first period, beyond it and before 0 (the periodic reduction).
  FraPsdOptions o;
  o.repeat_length = 1000.0;
  const FraPsdTrack t(o);
  std::vector<double> s;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pick(-1.5 * t.period(), 2.5 * t.period());
  for (int i = 0; i < 200; ++i) s.push_back(pick(rng));
  s.push_back(0.0);
  s.push_back(t.period());
  std::vector<railcar::RailPoint> out(s.size());
  t.sample(s.data(), static_cast<int>(s.size()), out.data());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto p = t.at(s[i]);
    EXPECT_EQ(out[i].left_z, p.left_z) << "s = " << s[i];
    EXPECT_EQ(out[i].right_z, p.right_z) << "s = " << s[i];
    EXPECT_EQ(out[i].left_slope, p.left_slope) << "s = " << s[i];
    EXPECT_EQ(out[i].right_slope, p.right_slope) << "s = " << s[i];
  }
}

/// Each lane of RailProfile::sample_lanes against its own sample() and at(),
/// bit for bit: lane l's points out[l n + i].
void expect_lanes_are_each_lanes_sample(const std::vector<const railcar::RailProfile*>& lanes,
                                        const std::vector<double>& s, int n) {
  const int W = static_cast<int>(lanes.size());
  std::vector<railcar::RailPoint> out(s.size()), own(static_cast<std::size_t>(n));
  railcar::RailPoint untouched;
  untouched.left_z = -7.0;
  std::fill(out.begin(), out.end(), untouched);
  const railcar::RailProfile* first = nullptr;
  for (const auto* p : lanes) first = first ? first : p;
  first->sample_lanes(lanes.data(), W, s.data(), n, out.data());
  for (int l = 0; l < W; ++l) {
    if (!lanes[l]) {
      for (int i = 0; i < n; ++i) EXPECT_EQ(out[l * n + i].left_z, -7.0) << "lane " << l << " was left out";
      continue;
    }
    lanes[l]->sample(s.data() + l * n, n, own.data());
    for (int i = 0; i < n; ++i) {
      const auto& q = out[l * n + i];
      const double x = s[l * n + i];
      for (const auto& p : {own[i], lanes[l]->at(x)}) {
        EXPECT_EQ(q.left_z, p.left_z) << "lane " << l << ", s = " << x;
        EXPECT_EQ(q.right_z, p.right_z) << "lane " << l << ", s = " << x;
        EXPECT_EQ(q.left_slope, p.left_slope) << "lane " << l << ", s = " << x;
        EXPECT_EQ(q.right_slope, p.right_slope) << "lane " << l << ", s = " << x;
        EXPECT_EQ(q.left_y, p.left_y) << "lane " << l << ", s = " << x;
        EXPECT_EQ(q.right_y_slope, p.right_y_slope) << "lane " << l << ", s = " << x;
      }
    }
  }
}

TEST(FraPsd, SamplingEveryLaneInOneCallGivesEachLanesOwnBits) {
  // A Monte Carlo's batch: one seed, windows of several lengths (speeds), the
  // lanes' distances inside and outside the widest window, before 0 and
  // beyond the period (each such group evaluated as at() does it); 3 axles
  // (a short last group of four) and a lane left out (null).
  FraPsdOptions o;
  o.repeat_length = 1000.0;
  o.seed = 11;
  auto track = std::make_shared<const FraPsdTrack>(o);
  std::vector<std::unique_ptr<railcar::fra_psd::FraPsdWindow>> windows;
  for (double last : {40.0, 90.0, 60.0, 120.0, 30.0})
    windows.push_back(std::make_unique<railcar::fra_psd::FraPsdWindow>(track, 0.0, last));
  std::vector<const railcar::RailProfile*> lanes;
  for (const auto& w : windows) lanes.push_back(w.get());
  lanes[2] = nullptr;
  const int n = 3;
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> in(0.0, 100.0);
  std::vector<double> s;
  for (int l = 0; l < 5; ++l)
    for (int i = 0; i < n; ++i) s.push_back(in(rng));
  s[4] = -2.5;                    // lane 1: before 0 (the periodic reduction)
  s[10] = 1.5 * track->period();  // lane 3: in the second period
  s[13] = 115.0;                  // lane 4: beyond its own window, inside the widest
  expect_lanes_are_each_lanes_sample(lanes, s, n);
  // Every lane inside, four axles a lane (one full group each).
  std::vector<double> s4;
  for (int l = 0; l < 5; ++l)
    for (int i = 0; i < 4; ++i) s4.push_back(in(rng) * 0.3);
  expect_lanes_are_each_lanes_sample(lanes, s4, 4);
  // Each lane its own seed (no track shared): one pass a lane.
  std::vector<std::unique_ptr<railcar::fra_psd::FraPsdWindow>> seeds;
  std::vector<const railcar::RailProfile*> own;
  for (int l = 0; l < 4; ++l) {
    FraPsdOptions q = o;
    q.seed = 20 + l;
    seeds.push_back(std::make_unique<railcar::fra_psd::FraPsdWindow>(std::make_shared<const FraPsdTrack>(q), 0.0, 50.0));
    own.push_back(seeds.back().get());
  }
  s4.resize(16);
  expect_lanes_are_each_lanes_sample(own, s4, 4);
  // The lateral rails (FraPsdRails): the vertical and the lateral windows each in one call.
  FraPsdOptions lat = o;
  lat.lateral = true;
  auto lateral = std::make_shared<const FraPsdTrack>(lat);
  std::vector<std::unique_ptr<railcar::fra_psd::FraPsdRails>> rails;
  std::vector<const railcar::RailProfile*> with_lateral;
  for (double last : {40.0, 90.0, 60.0}) {
    rails.push_back(std::make_unique<railcar::fra_psd::FraPsdRails>(
        std::make_unique<railcar::fra_psd::FraPsdWindow>(track, 0.0, last),
        std::make_unique<railcar::fra_psd::FraPsdWindow>(lateral, 0.0, last)));
    with_lateral.push_back(rails.back().get());
  }
  s.resize(9);
  expect_lanes_are_each_lanes_sample(with_lateral, s, n);
}

/// RailProfile::sample_lane_rows against each lane's own sample() and at(),
/// bit for bit (memcmp: -0.0 is not 0.0 here): the distances given lane by
/// lane, s[l n + i], passed axle by axle, s[i W + l]; the rows laid out as the
/// host lays them (axle i's fields at i * 2W, a second field W further on,
/// the way its right and left channels interleave), with the lateral rows
/// wanted or not; a lane left out (null) and the entries between the rows
/// keep what they held.
void expect_rows_are_each_lanes_sample(const std::vector<const railcar::RailProfile*>& lanes,
                                       const std::vector<double>& s, int n, bool lateral, bool rated = false) {
  const int W = static_cast<int>(lanes.size());
  const long stride = 2L * W;
  std::vector<double> rows_s(s.size());
  for (int l = 0; l < W; ++l)
    for (int i = 0; i < n; ++i) rows_s[static_cast<std::size_t>(i) * W + l] = s[static_cast<std::size_t>(l) * n + i];
  constexpr double kUntouched = -7.0;
  std::vector<double> z(static_cast<std::size_t>(stride) * n, kUntouched), zd(z), y(z), yd(z);
  railcar::RailRows out;
  out.right_z = z.data(), out.left_z = z.data() + W, out.right_slope = zd.data(), out.left_slope = zd.data() + W;
  if (lateral) out.right_y = y.data(), out.left_y = y.data() + W, out.right_y_slope = yd.data(), out.left_y_slope = yd.data() + W;
  out.axle_stride = stride;
  std::vector<double> V(static_cast<std::size_t>(W));
  for (int l = 0; l < W; ++l) V[static_cast<std::size_t>(l)] = 4.0 + 0.37 * l;  // each lane's speed [m/s]
  if (rated) out.rate = V.data();
  // What the slopes' rows hold: V_l * slope (the host's rail rate), or the slope.
  auto rate = [&](int l, double slope) { return rated ? V[static_cast<std::size_t>(l)] * slope : slope; };
  const railcar::RailProfile* first = nullptr;
  for (const auto* p : lanes) first = first ? first : p;
  ASSERT_TRUE(first->sample_lane_rows(lanes.data(), W, rows_s.data(), n, out));
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  std::vector<railcar::RailPoint> own(static_cast<std::size_t>(n));
  for (int l = 0; l < W; ++l) {
    if (lanes[l]) lanes[l]->sample(s.data() + l * n, n, own.data());
    for (int i = 0; i < n; ++i) {
      const long right = i * stride + l, left = right + W;
      if (!lanes[l]) {
        for (const auto* a : {&z, &zd, &y, &yd})
          EXPECT_EQ((*a)[right], kUntouched) << "lane " << l << " was left out";
        continue;
      }
      const double x = s[static_cast<std::size_t>(l) * n + i];
      for (const auto& p : {own[i], lanes[l]->at(x)}) {
        EXPECT_TRUE(same(z[left], p.left_z)) << "lane " << l << ", s = " << x;
        EXPECT_TRUE(same(z[right], p.right_z)) << "lane " << l << ", s = " << x;
        EXPECT_TRUE(same(zd[left], rate(l, p.left_slope))) << "lane " << l << ", s = " << x;
        EXPECT_TRUE(same(zd[right], rate(l, p.right_slope))) << "lane " << l << ", s = " << x;
        EXPECT_TRUE(same(y[left], lateral ? p.left_y : kUntouched)) << "lane " << l << ", s = " << x;
        EXPECT_TRUE(same(y[right], lateral ? p.right_y : kUntouched)) << "lane " << l << ", s = " << x;
        EXPECT_TRUE(same(yd[left], lateral ? rate(l, p.left_y_slope) : kUntouched)) << "lane " << l << ", s = " << x;
        EXPECT_TRUE(same(yd[right], lateral ? rate(l, p.right_y_slope) : kUntouched)) << "lane " << l << ", s = " << x;
      }
    }
  }
}

TEST(FraPsd, SamplingEveryLaneAsRowsGivesEachLanesOwnBits) {
  // 8 lanes on one seed (a row of 8: one AVX-512 register where the CPU has
  // it), windows of several lengths, 4 axles; then a lane's distance outside
  // its own window (before 0, in the second period, beyond its window: that
  // axle's row lane by lane through evaluate()), a lane left out (the rows of
  // 4 and a lane on its own), 5 lanes (a row of 4 and one on its own), and a
  // Monte Carlo batch across a seed boundary (each lane its own track).
  FraPsdOptions o;
  o.repeat_length = 1000.0;
  o.seed = 11;
  auto track = std::make_shared<const FraPsdTrack>(o);
  std::vector<std::unique_ptr<railcar::fra_psd::FraPsdWindow>> windows;
  for (double last : {40.0, 90.0, 60.0, 120.0, 30.0, 75.0, 100.0, 55.0})
    windows.push_back(std::make_unique<railcar::fra_psd::FraPsdWindow>(track, 0.0, last));
  std::vector<const railcar::RailProfile*> lanes;
  for (const auto& w : windows) lanes.push_back(w.get());
  const int n = 4;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> in(0.0, 29.0);  // inside every window
  std::vector<double> s;
  for (int l = 0; l < 8; ++l)
    for (int i = 0; i < n; ++i) s.push_back(in(rng));
  for (bool rated : {false, true})
    for (bool lateral : {false, true}) {
      SCOPED_TRACE(std::string(lateral ? "lateral rows wanted" : "no lateral rows") + (rated ? ", rates" : ", slopes"));
      expect_rows_are_each_lanes_sample(lanes, s, n, lateral, rated);
      std::vector<double> out_of = s;
      out_of[1 * n + 0] = -2.5;                    // lane 1, axle 0: before 0
      out_of[3 * n + 2] = 1.5 * track->period();   // lane 3, axle 2: the second period
      out_of[4 * n + 3] = 45.0;                    // lane 4 (window to 30 m), axle 3: beyond its window
      expect_rows_are_each_lanes_sample(lanes, out_of, n, lateral, rated);
      std::vector<const railcar::RailProfile*> gap = lanes;
      gap[2] = nullptr;
      expect_rows_are_each_lanes_sample(gap, out_of, n, lateral, rated);
      std::vector<const railcar::RailProfile*> five(lanes.begin(), lanes.begin() + 5);
      expect_rows_are_each_lanes_sample(five, std::vector<double>(out_of.begin(), out_of.begin() + 5 * n), n, lateral,
                                        rated);
    }
  std::vector<std::unique_ptr<railcar::fra_psd::FraPsdWindow>> seeds;
  std::vector<const railcar::RailProfile*> mixed = lanes;
  for (int l = 5; l < 8; ++l) {
    FraPsdOptions q = o;
    q.seed = 20 + l;
    seeds.push_back(std::make_unique<railcar::fra_psd::FraPsdWindow>(std::make_shared<const FraPsdTrack>(q), 0.0, 50.0));
    mixed[l] = seeds.back().get();
  }
  expect_rows_are_each_lanes_sample(mixed, s, n, true, true);
}

TEST(FraPsd, TheLateralRailsHaveNoRowFormAndWriteNothing) {
  // FraPsdRails keeps sample_lanes (RailProfile's default sample_lane_rows
  // declines): the host then calls sample_lanes, as before ABI 6.
  FraPsdOptions o;
  o.repeat_length = 1000.0;
  auto vertical = std::make_shared<const FraPsdTrack>(o);
  o.lateral = true;
  auto lateral = std::make_shared<const FraPsdTrack>(o);
  railcar::fra_psd::FraPsdRails rails(std::make_unique<railcar::fra_psd::FraPsdWindow>(vertical, 0.0, 50.0),
                                      std::make_unique<railcar::fra_psd::FraPsdWindow>(lateral, 0.0, 50.0));
  const railcar::RailProfile* lanes[1] = {&rails};
  const double s[1] = {10.0};
  double z[2] = {-7.0, -7.0}, zd[2] = {-7.0, -7.0};
  railcar::RailRows out;
  out.right_z = z, out.left_z = z + 1, out.right_slope = zd, out.left_slope = zd + 1, out.axle_stride = 2;
  EXPECT_FALSE(rails.sample_lane_rows(lanes, 1, s, 1, out));
  EXPECT_EQ(z[0], -7.0);
  EXPECT_EQ(zd[1], -7.0);
}

struct WelchCase {
  int track_class;
  bool vertical;          // the first signal (vertical profile, or alignment), else the second
  bool lateral = false;   // the lateral pair: alignment and gauge variation
};

class FraPsdWelch : public ::testing::TestWithParam<WelchCase> {};

TEST_P(FraPsdWelch, EstimateLiesInsideThe95PercentChiSquareBandAcrossTheBand) {
  // Record: one full period (repeat_length 5e4 m -> L_p = 2^20 * 0.05 = 52 428.8 m)
  // sampled through at() every 0.25 m (Nyquist wavelength 0.5 m, below the
  // band's 1.5 m, so nothing aliases). Welch: 8192-sample (2048 m) Hann
  // segments at 50 % overlap, K = 50 segments, nu = 94.7: band [0.74, 1.29].
  // Bins tested: Omega_j from 2 bins above Omega_lo to 2 bins below Omega_hi (the
  // Hann main lobe is 2 bins wide each side), j >= 9; the curvature bias of the
  // Hann average, S''/S sigma^2/2 with sigma^2 = 1/3 bin^2, is at most 1/j^2 = 1.2 %.
  const auto [cls, vertical, lateral] = GetParam();
  FraPsdOptions o;
  o.track_class = cls;
  o.lateral = lateral;
  o.seed = 20240 + static_cast<std::uint64_t>(cls);
  o.repeat_length = 50000.0;
  // The whole period's one FFT: the blocks are its tables to rounding
  // (TheBlocksAreThePeriodsTablesToRounding), and this record needs them all.
  o.table = railcar::fra_psd::Table::period;
  const FraPsdTrack t(o);
  const double ds = 0.25;
  const auto n = static_cast<std::size_t>(t.period() / ds);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = t.at(static_cast<double>(i) * ds);
    x[i] = vertical ? 0.5 * (p.left_z + p.right_z) : p.right_z - p.left_z;
  }
  const auto w = railcar::test::welch(x, ds, 8192);
  const double nu = railcar::test::welch_dof(w.segments);
  const double lo = railcar::test::chi2_over_nu_quantile(nu, -1.959964);
  const double hi = railcar::test::chi2_over_nu_quantile(nu, 1.959964);
  const FraClass c = railcar::fra_psd::fra_class(cls);
  const double dW = w.omega[1];
  const double W_lo = kTwoPi / o.max_wavelength + 2 * dW, W_hi = kTwoPi / o.min_wavelength - 2 * dW;
  std::size_t tested = 0, inside = 0;
  double sum_ratio = 0, sum_ratio2 = 0;
  for (std::size_t j = 9; j < w.omega.size(); ++j) {
    const double W = w.omega[j];
    if (W < W_lo || W > W_hi) continue;
    const double S = lateral ? (vertical ? railcar::fra_psd::alignment_psd(c, o.safety_factor, W)
                                         : railcar::fra_psd::gauge_psd(c, o.safety_factor, W))
                             : (vertical ? railcar::fra_psd::vertical_psd(c, o.safety_factor, W)
                                         : railcar::fra_psd::crosslevel_psd(c, o.safety_factor, W));
    const double r = w.psd[j] / S;
    ++tested;
    inside += (r >= lo && r <= hi);
    sum_ratio += r;
    sum_ratio2 += r * r;
  }
  const double coverage = static_cast<double>(inside) / static_cast<double>(tested);
  const double mean_ratio = sum_ratio / static_cast<double>(tested);
  const double sd_ratio = std::sqrt(sum_ratio2 / static_cast<double>(tested) - mean_ratio * mean_ratio);
  RecordProperty("bins_tested", std::to_string(tested));
  RecordProperty("coverage", std::to_string(coverage));
  RecordProperty("mean_ratio", std::to_string(mean_ratio));
  std::printf("[ welch    ] class %d %s: %zu segments, nu %.1f, band [%.3f, %.3f], %zu bins, %.1f %% inside, "
              "mean ratio %.4f, sd %.4f (chi-square: %.4f)\n", cls,
              lateral ? (vertical ? "alignment" : "gauge") : (vertical ? "vertical" : "crosslevel"),
              w.segments, nu, lo, hi, tested, 100 * coverage, mean_ratio, sd_ratio, std::sqrt(2.0 / nu));
  ASSERT_GT(tested, 1000u);  // the band spans 1 350 bins at this resolution
  // 95 % expected inside; neighbouring Hann bins are correlated, which widens
  // the spread of the count; 90 % is > 5 binomial standard deviations below 95 %.
  EXPECT_GE(coverage, 0.90);
  // The mean of ~1 350 ratios (each with sd sqrt(2/nu) = 0.145, ~900 independent)
  // has sd ~0.005 plus <= 1.2 % bias at the lowest bins: 3 % is a wrong PSD level.
  EXPECT_NEAR(mean_ratio, 1.0, 0.03);
  // And the RMS of the record (one full period) is the band integral of the PSD:
  // exact by Parseval on the 0.25 m grid; 1e-6 allows for at() reproducing
  // the grid values only to ~1e-15 relative rounding and the sum's rounding.
  double ms = 0;
  for (double v : x) ms += v * v;
  ms /= static_cast<double>(n);
  EXPECT_NEAR(std::sqrt(ms / band_variance(t, vertical)), 1.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Classes4And6, FraPsdWelch,
                         ::testing::Values(WelchCase{4, true}, WelchCase{4, false}, WelchCase{6, true},
                                           WelchCase{6, false}, WelchCase{4, true, true}),
                         [](const auto& info) {
                           return "Class" + std::to_string(info.param.track_class) +
                                  (info.param.lateral ? (info.param.vertical ? "Alignment" : "Gauge")
                                                      : (info.param.vertical ? "Vertical" : "Crosslevel"));
                         });

// The lateral pair (issue 25): its own phase stream, so that switching it on
// changes nothing of the vertical rails, and the rails' lateral positions are
// y_left = a + g/2, y_right = a - g/2 of the lateral track's two signals.
TEST(FraPsd, TheLateralRailsAreAlignmentPlusAndMinusHalfTheGaugeOverTheVerticalRailsBitForBit) {
  FraPsdOptions o;
  o.repeat_length = 1000.0;
  auto vertical = railcar::fra_psd::shared_track(o);
  FraPsdOptions l = o;
  l.lateral = true;
  auto lateral = railcar::fra_psd::shared_track(l);
  EXPECT_NE(vertical.get(), lateral.get());
  EXPECT_NE(vertical->vertical_lines()[3].phase, lateral->vertical_lines()[3].phase);  // its own stream
  const railcar::fra_psd::FraPsdRails rails(std::make_unique<railcar::fra_psd::FraPsdWindow>(vertical, 0.0, 200.0),
                                            std::make_unique<railcar::fra_psd::FraPsdWindow>(lateral, 0.0, 200.0));
  std::vector<double> s;
  for (int i = 0; i < 37; ++i) s.push_back(3.7 * i + 0.123);
  std::vector<railcar::RailPoint> out(s.size());
  rails.sample(s.data(), static_cast<int>(s.size()), out.data());  // 37 > one stack chunk of 16
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto v = vertical->at(s[i]), a = lateral->at(s[i]);
    EXPECT_EQ(out[i].left_z, v.left_z);
    EXPECT_EQ(out[i].right_slope, v.right_slope);
    // The lateral track's left = a - g/2 and right = a + g/2 (crosslevel's c = right - left).
    EXPECT_EQ(out[i].left_y, a.right_z);
    EXPECT_EQ(out[i].right_y, a.left_z);
    EXPECT_EQ(out[i].left_y_slope, a.right_slope);
    EXPECT_EQ(out[i].right_y_slope, a.left_slope);
    const auto p = rails.at(s[i]);
    EXPECT_EQ(p.left_y, out[i].left_y);
    EXPECT_EQ(p.right_y_slope, out[i].right_y_slope);
  }
  EXPECT_EQ(vertical->at(5.0).left_y, 0.0);  // a vertical track has no lateral geometry
}

TEST(FraPsd, AlignmentRoughnessOverridesTheClasssValue) {
  FraPsdOptions o;
  o.repeat_length = 1000.0;
  o.lateral = true;
  o.crosslevel = false;
  o.table = railcar::fra_psd::Table::period;
  const FraPsdTrack table_value(o);
  o.alignment_roughness = 4.0 * railcar::fra_psd::fra_class(4).A_a;  // 4 A_a: twice the amplitudes
  const FraPsdTrack four(o);
  ASSERT_EQ(table_value.vertical_lines().size(), four.vertical_lines().size());
  for (std::size_t k = 0; k < four.vertical_lines().size(); k += 97)
    EXPECT_NEAR(four.vertical_lines()[k].amplitude, 2.0 * table_value.vertical_lines()[k].amplitude,
                1e-12 * four.vertical_lines()[k].amplitude);
  o.alignment_roughness = -1.0;
  EXPECT_THROW(FraPsdTrack{o}, std::invalid_argument);
}

TEST(FraPsd, SameSeedGivesTheSameProfileBitForBitAndAnotherSeedAnother) {
  FraPsdOptions o;
  o.track_class = 5;
  o.repeat_length = 1000.0;  // small table: the check is about the phases
  o.seed = 123;
  const FraPsdTrack a(o), b(o);
  o.seed = 124;
  const FraPsdTrack c(o);
  EXPECT_EQ(a.vertical_table(), b.vertical_table());
  EXPECT_EQ(a.crosslevel_table(), b.crosslevel_table());
  double diff = 0, rms = 0;
  for (std::size_t j = 0; j < a.vertical_table().size(); ++j) {
    diff = std::max(diff, std::abs(a.vertical_table()[j] - c.vertical_table()[j]));
    rms += a.vertical_table()[j] * a.vertical_table()[j];
  }
  rms = std::sqrt(rms / static_cast<double>(a.vertical_table().size()));
  for (double s : {0.0, 0.013, 17.5, 333.3, -40.0}) {
    const auto p = a.at(s), q = b.at(s);
    EXPECT_EQ(p.left_z, q.left_z);
    EXPECT_EQ(p.right_z, q.right_z);
    EXPECT_EQ(p.left_slope, q.left_slope);
    EXPECT_EQ(p.right_slope, q.right_slope);
  }
  // Independent phases: the largest difference is of the order of the RMS.
  EXPECT_GT(diff, 0.5 * rms);
}

TEST(FraPsd, AShortRunAndALongRunOnOneSeedSeeTheSameRailsBitForBit) {
  // The track is made from the options alone (one fixed spectral grid, the
  // period's FFT); a run keeps only the cells of the distances it samples
  // (FraPsdWindow). Over their common distance a 50 m run, a 2 km run and the
  // track itself give the same bits, and so do both beyond their windows.
  FraPsdOptions o;
  o.repeat_length = 1000.0;
  o.seed = 31;
  auto track = std::make_shared<const FraPsdTrack>(o);
  const railcar::fra_psd::FraPsdWindow short_run(track, -12.5, 50.0), long_run(track, -12.5, 2000.0);
  // Made but not sampled (a sweep plan's check of the options): no tables yet.
  EXPECT_FALSE(track->tabulated());
  EXPECT_LT(short_run.cell_count(), long_run.cell_count());
  EXPECT_LE(long_run.cell_count(), static_cast<long>(track->cells()));  // never more than a period
  const FraPsdTrack fresh(o);  // another object, the same options
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> pick(-12.5, 50.0);
  std::vector<double> s;
  for (int i = 0; i < 300; ++i) s.push_back(pick(rng));
  for (double x : {-12.5, 0.0, 49.999, 50.0, 75.0, 1500.0, -3000.0}) s.push_back(x);
  std::vector<railcar::RailPoint> a(s.size()), b(s.size());
  short_run.sample(s.data(), static_cast<int>(s.size()), a.data());
  EXPECT_TRUE(track->tabulated());
  long_run.sample(s.data(), static_cast<int>(s.size()), b.data());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto p = fresh.at(s[i]);
    for (const auto& q : {a[i], b[i], short_run.at(s[i])}) {
      EXPECT_EQ(q.left_z, p.left_z) << "s = " << s[i];
      EXPECT_EQ(q.right_z, p.right_z) << "s = " << s[i];
      EXPECT_EQ(q.left_slope, p.left_slope) << "s = " << s[i];
      EXPECT_EQ(q.right_slope, p.right_slope) << "s = " << s[i];
    }
  }
}

TEST(FraPsd, TheBlocksAreThePeriodsTablesToRounding) {
  // The default 10 km period: the blocks (the default) against the whole
  // period's FFT (table = period, fra_psd 1.1's tables) at the nodes of the
  // first block, one in the middle and the last (s < 0 wraps there).
  FraPsdOptions o;
  o.seed = 7;
  const FraPsdTrack blocks(o);
  o.table = railcar::fra_psd::Table::period;
  const FraPsdTrack period(o);
  const std::size_t N = blocks.block_nodes(), M = blocks.cells();
  ASSERT_LT(N, M);
  ASSERT_EQ(M % N, 0u);
  double diff = 0, rms = 0;
  int nodes = 0;
  for (std::size_t first : {std::size_t{0}, M / 2 - 3, M - N})
    for (std::size_t j = first; j < first + N; j += 7) {
      const double s = static_cast<double>(j) * o.grid_step;
      const auto a = blocks.at(s), b = period.at(s);
      for (const auto& [x, y] : {std::pair{a.left_z, b.left_z}, {a.right_z, b.right_z}}) {
        diff = std::max(diff, std::abs(x - y));
        rms += y * y, ++nodes;
      }
      // Slopes to the same relative rounding (their scale is the profile's over ~1 m).
      EXPECT_NEAR(a.left_slope, b.left_slope, 1e-11 * (1e-3 + std::abs(b.left_slope)));
    }
  rms = std::sqrt(rms / nodes);
  EXPECT_GT(rms, 1e-4);                 // class 4: millimetres
  EXPECT_LT(diff, 1e-12 * rms);         // rounding, not another track
  // Blocks 0, 1 (the first range's last cell ends at node N), 31 and 32 (the
  // middle range straddles them) and 63: only the blocks of the nodes asked for.
  EXPECT_EQ(blocks.blocks_made(), 5u);
}

TEST(FraPsd, ARunMakesOnlyTheBlocksOfTheDistancesItSamples) {
  // A 5 s run at 7 m/s with the listing car's axle lags (-12.5 m to 35 m):
  // block 0, and the period's last for the rear axles' s < 0, not the 64 of
  // the 10 km period.
  FraPsdOptions o;
  auto track = std::make_shared<const FraPsdTrack>(o);
  const railcar::fra_psd::FraPsdWindow run(track, -12.5, 35.0);
  EXPECT_EQ(track->blocks_made(), 0u);
  (void)run.at(10.0);
  EXPECT_EQ(track->blocks_made(), 1u);
  (void)run.at(-12.5);
  EXPECT_EQ(track->blocks_made(), 2u);
  EXPECT_EQ(track->cells() / track->block_nodes(), 64u);
}

TEST(FraPsd, ASeedsTrackIsKeptForTheProcessWhateverSeedsComeBetween) {
  // A sweep's plan samples a grid point's rails (a start at rest on the track), then
  // the cases run grid point by grid point: a seed's track, and the blocks the
  // plan made, must still be there after the plan's 50 other seeds (the
  // 4-track cache before missed on every case).
  FraPsdOptions o;
  o.repeat_length = 1000.0;  // small tracks: the test is about the keeping
  o.seed = 1000;
  std::size_t blocks = 0;
  {
    const auto first = railcar::fra_psd::shared_track(o);  // the plan's profile, then dropped
    (void)first->at(3.0);
    blocks = first->blocks_made();
  }
  ASSERT_GE(blocks, 1u);
  for (std::uint64_t seed = 1001; seed <= 1050; ++seed) {
    o.seed = seed;
    (void)railcar::fra_psd::shared_track(o)->at(3.0);
  }
  o.seed = 1000;
  const auto again = railcar::fra_psd::shared_track(o);
  // Kept: a track made again would have no block before its first sampling.
  EXPECT_EQ(again->blocks_made(), blocks);
  o.table = railcar::fra_psd::Table::period;  // other options: another track
  EXPECT_NE(railcar::fra_psd::shared_track(o).get(), again.get());
}

TEST(FraPsd, SwitchingCrosslevelOffLeavesTheVerticalProfileUnchanged) {
  FraPsdOptions o;
  o.repeat_length = 1000.0;
  const FraPsdTrack both(o);
  o.crosslevel = false;
  const FraPsdTrack vert(o);
  EXPECT_EQ(both.vertical_table(), vert.vertical_table());
  const auto p = vert.at(12.345);
  EXPECT_EQ(p.left_z, p.right_z);  // no crosslevel: both rails the profile
  o.crosslevel = true;
  o.vertical = false;
  const FraPsdTrack cross(o);
  EXPECT_EQ(both.crosslevel_table(), cross.crosslevel_table());
  const auto q = cross.at(12.345);
  EXPECT_EQ(q.left_z, -q.right_z);
}

TEST(FraPsd, InvalidOptionsAreRejectedWithTheOptionsName) {
  const std::vector<std::pair<std::string, std::function<void(FraPsdOptions&)>>> cases = {
      {"track_class", [](FraPsdOptions& o) { o.track_class = 7; }},
      {"safety_factor", [](FraPsdOptions& o) { o.safety_factor = 0; }},
      {"min_wavelength", [](FraPsdOptions& o) { o.min_wavelength = -1; }},
      {"max_wavelength", [](FraPsdOptions& o) { o.max_wavelength = 1.0; }},
      {"grid_step", [](FraPsdOptions& o) { o.grid_step = 0.2; }},
      {"repeat_length", [](FraPsdOptions& o) { o.repeat_length = 100.0; }},
  };
  for (const auto& [name, mutate] : cases) {
    FraPsdOptions o;
    mutate(o);
    try {
      FraPsdTrack t(o);
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + name + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
