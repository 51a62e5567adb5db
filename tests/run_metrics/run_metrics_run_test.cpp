// RunMetrics on a real run: the listing car on its class-4 random track for
// 0.5 s, recorded through RunSettings::on_step, agrees with what the run loop
// itself keeps (RunOutput); and the static reference from the equilibrium solver.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/case/static_reference.hpp"
#include "core/rail/reference_tracks.hpp"
#include "tests/run_metrics/metrics_test_util.hpp"

namespace railcar {
namespace {

struct Recorded {
  RunOutput out;
  MetricsSummary summary;
};

Recorded run_listing_car(const MetricsOptions& o) {
  LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "listing_car.toml");
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m) << diag.text();
  auto rail = make_rail_input(r.spec, *m);
  RunMetrics metrics(*m, o);
  RunSettings s;
  s.step = r.spec.solver.step;
  s.duration = 0.5;
  s.on_step = [&](double t, const std::vector<double>& y, const Data& d) { metrics.record(t, y, d); };
  Recorded rec;
  rec.out = run(*m, *rail, s);
  rec.summary = metrics.summary();
  return rec;
}

TEST(RunMetricsRun, AgreesWithTheRunOutputOfTheListingCar) {
  const Model m = test::listing_car();
  const Recorded rec = run_listing_car(test::carbody_options());
  const RunOutput& out = rec.out;
  const MetricsSummary& s = rec.summary;
  ASSERT_EQ(out.status, RunStatus::completed) << out.reason;
  EXPECT_EQ(s.steps, out.steps);
  EXPECT_EQ(s.time_s, out.t_end);
  const double P = total_weight(m) / 8.0;
  ASSERT_EQ(s.wheels.size(), out.wheel_force_max.size());
  for (size_t w = 0; w < s.wheels.size(); ++w) {  // the same forces, the same division: bit for bit
    EXPECT_EQ(s.wheels[w].force_max_N, out.wheel_force_max[w]) << s.wheels[w].name;
    EXPECT_EQ(s.wheels[w].force_min_N, out.wheel_force_min[w]) << s.wheels[w].name;
    EXPECT_EQ(s.wheels[w].ratio_max, out.wheel_force_max[w] / P) << s.wheels[w].name;
    EXPECT_EQ(s.wheels[w].ratio_min, out.wheel_force_min[w] / P) << s.wheels[w].name;
  }
  // YMAX is max |y - y0| with its sign, ties to the later time, like ours; the
  // initial roll is 0, so |YMAX(roll)| is the largest |roll|.
  const int roll = m.dof("carbody.roll"), bounce = m.dof("carbody.vertical");
  ASSERT_EQ(m.q0(roll), 0.0);
  EXPECT_EQ(s.roll_abs_max_rad, std::abs(out.ymax[roll]));
  EXPECT_EQ(s.roll_abs_max_time_s, out.tmax[roll]);
  EXPECT_EQ(s.bounce_from_initial_max_m, std::abs(out.ymax[bounce]));
  EXPECT_EQ(s.bounce_from_initial_time_s, out.tmax[bounce]);
  EXPECT_GE(s.roll_p2p_rad, s.roll_abs_max_rad);  // the roll crosses 0 (it starts there)
  // Something happened: the random track moves the car (a check that cannot pass on a blank summary).
  EXPECT_GT(s.roll_abs_max_rad, 0.0);
  EXPECT_GT(s.wheel_load_ratio_max, 1.0);
  EXPECT_LT(s.wheel_load_ratio_min, 1.0);
  EXPECT_GT(s.suspension_travel_max_m, 0.0);

  std::ostringstream os;
  write_metrics_json(os, s);
  const auto obj = test::FlatJsonReader(os.str()).object();
  ASSERT_TRUE(obj) << os.str();
  EXPECT_EQ(obj->at("steps").number, static_cast<double>(out.steps));
  EXPECT_EQ(obj->at("roll_abs_max_rad").number, s.roll_abs_max_rad);  // %.17g round-trips
  const AarVerdict v = aar_verdict(s, {});
  EXPECT_FALSE(v.applies);
}

TEST(RunMetricsRun, StaticReferenceFromTheEquilibriumSolver) {
  const Model m = test::listing_car();
  const StaticReference ref = static_reference(m);
  ASSERT_EQ(ref.wheel_load.size(), 8u) << ref.source;
  EXPECT_EQ(ref.q.size(), static_cast<size_t>(m.nq));
  // The listing car is symmetric: each wheel carries W/8 at rest (the solver's
  // tolerance is 1e-11 W on the residual; tests/analysis checks 1e-9 W).
  for (double load : ref.wheel_load) EXPECT_NEAR(load, total_weight(m) / 8.0, 1e-9 * total_weight(m));
  EXPECT_EQ(ref.source.rfind("static equilibrium (rest", 0), 0u) << ref.source;

  MetricsOptions o = test::carbody_options();
  o.statics = ref;
  const Recorded rec = run_listing_car(o);
  for (size_t w = 0; w < rec.summary.wheels.size(); ++w)
    EXPECT_EQ(rec.summary.wheels[w].ratio_max, rec.out.wheel_force_max[w] / ref.wheel_load[w]);
  EXPECT_NE(rec.summary.static_load_source.find("static equilibrium"), std::string::npos);
}

TEST(RunMetricsRun, StaticReferenceFallsBackWhenThereIsNoRest) {
  // The Table 4 car has no rest with its friction unloaded under the listing's
  // K*delta law (docs/model.md): the metrics fall back to W / 8 and say why.
  const Model m = [] {
    LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "table4_car.toml");
    Diagnostics diag;
    return *assemble(r.spec, diag);
  }();
  const StaticReference ref = static_reference(m);
  EXPECT_TRUE(ref.wheel_load.empty());
  EXPECT_TRUE(ref.q.empty());
  MetricsOptions o = test::carbody_options();
  o.statics = ref;
  const MetricsSummary s = RunMetrics(m, o).summary();
  EXPECT_NE(s.static_load_source.find("total weight / 8 wheels"), std::string::npos) << s.static_load_source;
  EXPECT_NE(s.static_load_source.find("found no rest"), std::string::npos) << s.static_load_source;
}

}  // namespace
}  // namespace railcar
