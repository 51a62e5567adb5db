// Starting a run at rest ([solver] start = "rest", core/analysis/rest_start.hpp):
// the loader's default, and a car started at rest on flat track staying there,
// which needs the slider memories the equilibrium found to survive the first
// step (core/integrator/rk4.cpp no longer clears them).
#include <gtest/gtest.h>

#include <cmath>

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
