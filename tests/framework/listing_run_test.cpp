// Run (a) of the reference (listing car, class-4 random track, 7 m/s, H = 1e-4,
// 5 s): the assembled car with `listing` numerics gives the reference's YMAX
// table. Observed agreement is ~1e-13 relative; the tolerance 1e-9 relative
// (plus 1e-12 absolute for states that hardly move) leaves room for round-off
// amplified by the friction and contact gates over 49 999 steps, while any
// modelling difference shows at 1e-3 or more.
#include <gtest/gtest.h>

#include <cmath>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "listing_map.hpp"
#include "term_run.hpp"

namespace railcar {
namespace {

TEST(ListingRun, RunAGivesTheReferenceYmaxTable) {
  LoadResult r = load_assembly(testing::assembly_path("listing_car.toml"));
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  auto rail = make_rail_input(r.spec.rail, *m, 7.0, 1e-4);
  RunSettings s;
  s.step = 1e-4;
  s.duration = 5.0;
  const RunOutput got = run(*m, *rail, s);

  const term::Parameters p = term::listing_parameters();
  term::ListingRandomTrack track(p, 7.0, 1e-4);
  term::RunOptions o;
  const term::RunResult ref = term::run(p, track, o, term::listing_Y0());
  ASSERT_EQ(got.steps, ref.steps);
  for (const auto& l : testing::listing_dofs()) {
    const int k = m->dof(l.dof);
    for (int rate = 0; rate < 2; ++rate) {
      const double want = l.sign * ref.YMAX[l.position_index + rate];
      const double have = got.ymax[rate * m->nq + k];
      EXPECT_NEAR(have, want, 1e-9 * std::abs(want) + 1e-12) << l.dof << (rate ? ".rate" : "");
      EXPECT_EQ(got.tmax[rate * m->nq + k], ref.TMAX[l.position_index + rate]) << l.dof << (rate ? ".rate" : "");
    }
  }
}

}  // namespace
}  // namespace railcar
