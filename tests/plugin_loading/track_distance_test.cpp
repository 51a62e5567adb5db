// The track as a function of distance (issue 4): every axle samples one
// profile at s_i(t) = s_0 + V t - (x_lead - x_i); under `listing` numerics
// term_random reproduces the listing's rail inputs exactly; the plugins'
// profiles are reproducible from their seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/plugins/plugin_registry.hpp"
#include "core/rail/profile_rail.hpp"
#include "core/rail/rail_check.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"

namespace railcar {
namespace {

/// z_left = s, z_right = -2 s: the rail height tells where it was sampled.
struct Ramp : RailProfile {
  RailPoint at(double s) const override { return {s, 1.0, -2.0 * s, -2.0}; }
};

TEST(ProfileRail, EveryAxleSamplesTheProfileAtItsOwnDistanceForAnyLayout) {
  // Three axles, unevenly spaced (no truck structure): x = 3, 1, -2 m.
  const std::vector<double> x = {3.0, 1.0, -2.0};
  const double V = 10.0, s0 = 1.5;
  ProfileRail rail(std::make_shared<Ramp>(), x, V, 1e-3, s0, false, "ramp");
  std::vector<double> z(6), zd(6);
  for (double t : {0.0, 0.37, 2.0}) {
    rail.update(t, t == 0.0, z.data(), zd.data());
    for (int i = 0; i < 3; ++i) {
      const double s = s0 + V * t - (x[0] - x[i]);  // the convention in profile_rail.hpp
      EXPECT_EQ(z[2 * i + 1], s) << "left, axle " << i << " t " << t;
      EXPECT_EQ(z[2 * i], -2.0 * s) << "right";
      EXPECT_EQ(zd[2 * i + 1], V * 1.0);   // V * slope
      EXPECT_EQ(zd[2 * i], V * -2.0);
    }
  }
  // The default s_0 puts the rear axle at s = 0 at t = 0.
  RailSpec spec;
  EXPECT_EQ(start_distance(spec, x), 5.0);
  spec.start_distance = 0.25;
  EXPECT_EQ(start_distance(spec, x), 0.25);
}

LoadResult listing_car(const LoadOptions& o = {}) {
  LoadResult r = load_assembly(RAILCAR_ASSEMBLIES_DIR "/listing_car.toml", o);
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  return r;
}

TEST(ProfileRail, ListingCarWithTermRandomUnderListingNumericsGivesTheReferenceAdaptersRailInputsExactly) {
  // The listing car file has numerics = "listing", V = 7 m/s, H = 1e-4, 5 s.
  LoadOptions o;
  o.track = "term_random";
  LoadResult gen = listing_car(o);
  LoadResult ref = listing_car();
  ASSERT_EQ(gen.spec.solver.numerics, "listing");
  Diagnostics diag;
  const auto m = assemble(gen.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  auto a = make_rail_input(gen.spec, *m);                                      // one profile, by index
  auto b = make_rail_input(ref.spec.rail, *m, ref.spec.solver.speed, ref.spec.solver.step);  // four filters
  const auto* pr = dynamic_cast<const ProfileRail*>(a.get());
  ASSERT_NE(pr, nullptr);
  ASSERT_TRUE(pr->listing_indices());
  const int n = m->rail_channels;
  ASSERT_EQ(n, 8);
  std::vector<double> za(n), zda(n), zb(n), zdb(n);
  // The whole run's pattern: the first call, then stages 2 and 4 of 50 000 steps.
  const long stages = 2 * 50000;
  for (long k = 0; k <= stages; ++k) {
    const double t = k * 5e-5;
    a->update(t, k == 0, za.data(), zda.data());
    b->update(t, k == 0, zb.data(), zdb.data());
    for (int c = 0; c < n; ++c) {
      ASSERT_EQ(za[c], zb[c]) << "channel " << c << " update " << k;
      ASSERT_EQ(zda[c], zdb[c]) << "channel " << c << " update " << k;
    }
  }
  // And so the runs are the same bit for bit (0.5 s keeps the test short; the
  // rail equality above covers the whole 5 s).
  a = make_rail_input(gen.spec, *m);
  b = make_rail_input(ref.spec.rail, *m, 7.0, 1e-4);
  RunSettings s;
  s.duration = 0.5;
  const RunOutput ra = run(*m, *a, s), rb = run(*m, *b, s);
  EXPECT_EQ(ra.y, rb.y);
  EXPECT_EQ(ra.ymax, rb.ymax);
}

TEST(ProfileRail, ExactNumericsSampleSection51AtSOfTAsTheReferenceHarmonicInput) {
  // harmonic section_5_1 with s_0 = 0 (lead axle at the profile's start) is the
  // reference's HarmonicTrack (s = V t - x_i). Tolerance 1e-12 m, 1e-10 m/s: the
  // reference sums the lags LS + LCEN where we take x_lead - x_rear, a few ulps
  // of 12 m apart; any error in the convention would show at 1e-3 or more.
  LoadOptions o;
  o.track = "harmonic";
  o.track_params = {"input=\"section_5_1\"", "start_distance=0"};
  LoadResult gen = listing_car(o);
  ASSERT_TRUE(gen.ok()) << gen.diagnostics.text();
  gen.spec.solver.numerics = "exact";
  LoadResult ref = listing_car();
  ref.spec.rail.type = "harmonic";
  Diagnostics diag;
  const auto m = assemble(gen.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  auto a = make_rail_input(gen.spec, *m);
  auto b = make_rail_input(ref.spec.rail, *m, 7.0, 1e-4);
  std::vector<double> za(8), zda(8), zb(8), zdb(8);
  double worst = 0;
  for (int k = 0; k <= 20000; ++k) {
    const double t = k * 2.5e-4;  // 5 s
    a->update(t, k == 0, za.data(), zda.data());
    b->update(t, k == 0, zb.data(), zdb.data());
    for (int c = 0; c < 8; ++c) {
      ASSERT_NEAR(za[c], zb[c], 1e-12) << "channel " << c << " t " << t;
      ASSERT_NEAR(zda[c], zdb[c], 1e-10) << "channel " << c << " t " << t;
      worst = std::max(worst, std::abs(zb[c]));
    }
  }
  EXPECT_GT(worst, 0.012);  // the input did reach its amplitude 0.0127 m
}

TEST(ProfileRail, TermRandomSampleSpacingRunsTheFilterAtThatStepAndListingNumericsRefuseIt) {
  LoadOptions o;
  o.track = "term_random";
  o.track_params = {"sample_spacing=0.025"};
  LoadResult r = listing_car(o);  // numerics = "listing" in the file
  Diagnostics diag;
  // The profile is made by the rail check after assembly; the listing's index
  // pattern needs V H / 2 = 7 * 5e-5 = 0.35 mm.
  const auto ml = assemble(r.spec, diag);
  ASSERT_TRUE(ml) << diag.text();
  check_generator_rail(r.spec, *ml, diag);
  EXPECT_FALSE(diag.ok());
  // The generator's position and label once, then the reason.
  EXPECT_NE(diag.text().find("1.1, " + std::string(RAILCAR_TEST_PLUGIN_DIR) + "/term_random.so): listing numerics need "
                             "samples every V H / 2 = 0.00035 m, the profile's are 0.025 m apart"),
            std::string::npos)
      << diag.text();
  diag = Diagnostics{};
  r.spec.solver.numerics = "exact";
  const auto me = assemble(r.spec, diag);
  ASSERT_TRUE(me) << diag.text();
  auto coarse = make_rail_input(r.spec, *me);
  // Between the nodes, s_i(t) falls anywhere: the rails are finite and move.
  std::vector<double> z(me->rail_channels), zd(me->rail_channels);
  double moved = 0;
  for (double t : {0.0, 0.01, 1.2345, 5.0}) {
    coarse->update(t, t == 0.0, z.data(), zd.data());
    for (int c = 0; c < me->rail_channels; ++c) {
      ASSERT_TRUE(std::isfinite(z[c]) && std::isfinite(zd[c]));
      moved += std::abs(zd[c]);
    }
  }
  EXPECT_GT(moved, 0.0);
}

TEST(ProfileRail, MeasuredProfileShorterThanTheRunIsRefusedWithItsPosition) {
  const std::filesystem::path dir = RAILCAR_TEST_TMP;
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "short.csv") << "s,left,right\n0,0,0\n20,0.001,0.002\n";
  LoadOptions o;
  o.track = "measured";
  o.track_params = {"file=" + (dir / "short.csv").string()};
  LoadResult r = listing_car(o);
  // The rail check makes the profile once (docs/robustness.md): a load error, before any run.
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  check_generator_rail(r.spec, *m, diag);
  // 5 s at 7 m/s from s_0 = x_lead - x_rear = 13.62 m (rear axle at 0).
  const std::string what = diag.text();
  EXPECT_EQ(what.rfind("--track:1:13: error: rail: track generator 'measured' (plugin 'measured' 1.0, ", 0), 0u) << what;
  EXPECT_NE(what.find("short.csv: error: the profile covers s = [0, 20] m but the run needs [0, 48.6"), std::string::npos)
      << what;
  EXPECT_EQ(diag.list().size(), 1u) << what;
}

/// Heights of a generator's profile at 500 points over 0..400 m.
std::vector<double> heights(const PluginTrackGenerator& g, const ParameterValues& v) {
  plugin::RunContext ctx;
  ctx.speed = 7.0;
  ctx.step = 1e-4;
  ctx.duration = 5.0;
  ctx.start_distance = 400.0;
  ctx.axle_x = {0.0};
  const auto p = g.make(v, ctx);
  std::vector<double> z;
  for (int i = 0; i < 500; ++i) {
    const RailPoint r = p->at(0.8 * i);
    z.insert(z.end(), {r.left_z, r.right_z, r.left_slope, r.right_slope});
  }
  return z;
}

ParameterValues defaults(const PluginTrackGenerator& g) {
  ParameterValues v;
  fill_defaults(g.schema, v);
  return v;
}

TEST(PluginReproducibility, SameSeedSameProfileBitForBitAnotherSeedAnotherThroughThePlugin) {
  PluginRegistry r({RAILCAR_TEST_PLUGIN_DIR});
  for (const std::string name : {"fra_psd", "term_random"}) {
    const PluginTrackGenerator* g = r.generator(name);
    ASSERT_NE(g, nullptr);
    ParameterValues v = defaults(*g);
    v.numbers["repeat_length"] = 2000.0;  // fra_psd: a smaller table (ignored key for term_random)
    if (name == "term_random") v.numbers.erase("repeat_length");
    const auto a = heights(*g, v), b = heights(*g, v);
    EXPECT_EQ(a, b) << name;
    v.numbers["seed"] = name == "fra_psd" ? 2.0 : 0.5;
    const auto c = heights(*g, v);
    int same = 0;
    for (size_t i = 0; i < a.size(); ++i) same += a[i] == c[i];
    EXPECT_LT(same, 10) << name << ": another seed gave " << same << " equal values of " << a.size();
  }
}

}  // namespace
}  // namespace railcar
