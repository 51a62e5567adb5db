// Starting a run at rest ([solver] start = "rest", core/analysis/rest_start.hpp):
// the loader's default, and a car started at rest on flat track staying there,
// which needs the slider memories the equilibrium found to survive the first
// step (core/integrator/rk4.cpp no longer clears them).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/analysis/rest_start.hpp"
#include "core/rail/rail_input.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

/// Largest |q - q0| over the run on flat track [m or rad].
double drift(const Model& m, double duration) {
  FlatRail rail(m.rail_channels);
  RunSettings s;
  s.step = 1e-4;
  s.duration = duration;
  const RunOutput out = run(m, rail, s);
  EXPECT_EQ(out.status, RunStatus::completed) << out.reason;
  double worst = 0.0;
  for (int k = 0; k < m.nq; ++k) worst = std::max(worst, std::abs(out.ymax[k]));
  return worst;
}

// Bound 1e-7 m (or rad): the rest residual is <= 1e-11 of the weight (~1e-5 N); on the
// lightest body (a 447 kg sideframe) with no restoring force that moves it by at most
// 0.5 (1e-5 / 447) 1^2 = 1e-8 m in 1 s. A run's motions are 1e-3 m and more.
constexpr double kAtRest = 1e-7;

/// Fixed rail heights per channel, rate 0 (a track frozen under the axles).
class FixedRail : public RailInput {
 public:
  explicit FixedRail(std::vector<double> z) : z_(std::move(z)) {}
  void update(double, bool, double* z, double* zd) override {
    for (size_t c = 0; c < z_.size(); ++c) z[c] = z_[c], zd[c] = 0.0;
  }

 private:
  std::vector<double> z_;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// Largest |qd| after ten steps (1 ms) of `m` on fixed rails z [m/s or rad/s].
double rate_after_ten_steps(const Model& m, const std::vector<double>& z) {
  FixedRail rail(z);
  RunSettings s;
  s.step = 1e-4;
  s.duration = 10.5e-4;
  const RunOutput out = run(m, rail, s);
  EXPECT_EQ(out.status, RunStatus::completed) << out.reason;
  double worst = 0.0;
  for (int k = m.nq; k < 2 * m.nq; ++k) worst = std::max(worst, std::abs(out.y[k]));
  return worst;
}

// Hand case: every rail raised by h. The car's connectors see relative
// coordinates only and gravity does not change with height, so the rest on the
// raised track is the level rest moved up by h: every ".vertical" DOF by h,
// every other DOF (roll, pitch, bending, lateral ...) unchanged, the same wheel loads.
// Bound 1e-9 m: Newton's residual (1e-11 of the weight) over the softest
// vertical stiffness (~1e6 N/m) is ~1e-11 m; 1e-9 leaves room for the pinned
// wedges' 1e-12 m and the finite-difference Jacobian, and is 5e-7 of h.
TEST(RestStart, OnARaisedTrackTheRestIsTheLevelRestMovedUpByTheRise) {
  const Model m = test::shipped("listing_car.toml", "exact");
  const double h = 0.002;
  const RestStart level = rest_initial_state(m);
  const RestStart raised = rest_initial_state(m, std::vector<double>(static_cast<size_t>(m.rail_channels), h));
  int vertical = 0;
  for (int k = 0; k < m.nq; ++k) {
    const bool up = ends_with(m.dof_names[k], ".vertical");
    vertical += up;
    EXPECT_NEAR(raised.y[k], level.y[k] + (up ? h : 0.0), 1e-9) << m.dof_names[k];
  }
  EXPECT_EQ(vertical, 11);  // carbody, 2 bolsters, 4 sideframes, 4 wheelsets
}

// Hand case with a different height under each truck: the lead truck's four
// rails at +h, the trailing truck's at -h. Each truck (wheelsets, sideframes,
// bolster) moves with its rails; the carbody, on its two centreplates 11.89 m
// apart, heaves by the mean (0) and pitches, and the wheel loads stay (the
// carbody is statically determinate on its centreplates). The test is the
// point of the rest on the track: started there, the first steps are at rest
// (accelerations ~0), while the level-track rest on the same rails drops 2 mm.
TEST(RestStart, OnTheRailsUnderEachAxleTheRestFollowsThemAndDoesNotDrop) {
  const Model m = test::shipped("listing_car.toml", "exact");
  ASSERT_EQ(m.axle_x.size(), 4u);
  const double h = 0.002;
  std::vector<double> z(static_cast<size_t>(m.rail_channels));
  for (size_t i = 0; i < m.axle_x.size(); ++i) z[2 * i] = z[2 * i + 1] = m.axle_x[i] > 0 ? h : -h;
  const RestStart level = rest_initial_state(m);
  const RestStart on_track = rest_initial_state(m, z);
  for (const char* truck : {"lead", "trailing"}) {
    const double rise = std::string(truck) == "lead" ? h : -h;
    for (const std::string body : {"bolster_", "sideframe_right_", "sideframe_left_", "wheelset_front_", "wheelset_rear_"}) {
      const int k = m.dof(body + truck + ".vertical");
      ASSERT_GE(k, 0) << body << truck;
      // Bound 1e-6 m: the carbody's pitch by 2h / 11.89 m = 3.4e-4 rad moves its
      // centreplate contacts' lever arms by ~1e-4 of their length: second order, ~h x 1e-4 = 2e-7 m.
      EXPECT_NEAR(on_track.y[k] - level.y[k], rise, 1e-6) << body << truck;
    }
  }
  EXPECT_NEAR(on_track.y[m.dof("carbody.vertical")], level.y[m.dof("carbody.vertical")], 1e-6);
  Model at_rest = model_at_start(m, "rest", z);
  Model dropped = model_at_start(m, "rest");
  // Hand bound as tests/analysis/ramp_in_test.cpp: at rest the residual force is
  // ~1e-5 N; on the lightest body (447 kg) that is ~1e-8 m/s after 1 ms. 1e-5 m/s
  // leaves room for the pinned wedges; the drop onto rails 2 mm off is ~0.1 m/s.
  const double resting = rate_after_ten_steps(at_rest, z);
  EXPECT_LT(resting, 1e-5);
  EXPECT_GT(rate_after_ten_steps(dropped, z), 1000.0 * resting);
}

TEST(RestStart, TheListingCarStartedAtRestStaysAtRestOnFlatTrack) {
  for (const char* numerics : {"listing", "exact"}) {
    SCOPED_TRACE(numerics);
    const Model m = test::shipped("listing_car.toml", numerics);
    const Model at_rest = model_at_start(m, "rest");
    ASSERT_EQ(static_cast<int>(at_rest.slip0.size()), m.slider_count);
    EXPECT_LT(drift(at_rest, 1.0), kAtRest);
    // The same rest position with the memories cleared (what the first step used to
    // do): the wedges holding the bottoming stops at their edge let go, and it moves.
    Model cleared = at_rest;
    cleared.slip0.clear();
    EXPECT_GT(drift(cleared, 1.0), 1e-4);
  }
}

TEST(RestStart, TheCorrectedCarAndTheLayoutsStayAtRest) {
  for (const char* file : {"listing_car_corrected.toml", "listing_car_hydraulic.toml", "listing_car_ccsb.toml",
                           "listing_car_pedestal.toml", "table4_car_table3_trucks.toml"}) {
    SCOPED_TRACE(file);
    LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / file);
    ASSERT_TRUE(r.ok()) << r.diagnostics.text();
    EXPECT_EQ(r.spec.solver.start, "rest");
    Diagnostics diag;
    const auto m = assemble(r.spec, diag);
    ASSERT_TRUE(m) << diag.text();
    EXPECT_LT(drift(model_at_start(*m, r.spec.solver.start), 1.0), kAtRest);
  }
}

TEST(RestStart, TheListingCarsKeepTheirInitialState) {
  for (const char* file : {"listing_car.toml", "table4_car.toml", "table3_car_no_stucki.toml"}) {
    LoadResult r = load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / file);
    ASSERT_TRUE(r.ok()) << r.diagnostics.text();
    EXPECT_EQ(r.spec.solver.start, "initial_state") << file;
  }
  const Model m = test::shipped("listing_car.toml");
  const Model same = model_at_start(m, "initial_state");
  EXPECT_EQ((same.q0 - m.q0).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(same.slip0.empty());
  EXPECT_THROW(model_at_start(m, "settled"), std::invalid_argument);
}

TEST(RestStart, AFileWithoutInitialStateStartsAtRestAndBadWordsAreErrors) {
  const std::string body = "[car]\ndescription = \"x\"\n[[body]]\nname = \"block\"\ntype = \"bolster\"\n"
                           "position = [0.0, 0.0, 0.5]\nmass = 1.0\nroll_inertia = 1.0\n";
  auto load_text = [](const std::string& text) { return load_assembly_text(text, "car.toml"); };
  EXPECT_EQ(load_text(body).spec.solver.start, "rest");
  EXPECT_EQ(load_text("[initial_state]\n\"block.vertical\" = -0.01\n" + body).spec.solver.start, "initial_state");
  EXPECT_EQ(load_text("[solver]\nstart = \"initial_state\"\n" + body).spec.solver.start, "initial_state");
  const LoadResult bad = load_text("[solver]\nstart = \"settled\"\n" + body);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.diagnostics.text().find("key 'start': 'settled' is not one of rest, initial_state"), std::string::npos);
}

TEST(RestStart, NoRestIsAnErrorThatSaysWhy) {
  // Table 4's 22 kN wedges cannot hold its nests at the listing's K*delta stops.
  const Model m = test::shipped("table4_car.toml");
  try {
    (void)model_at_start(m, "rest");
    ADD_FAILURE() << "expected no rest";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start at rest: no equilibrium"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace railcar
