// Run (b) of the reference (docs/term-listing.md): the Table 4 car without
// Stucki dampers on the Section 5.1 harmonic input, 6.7056 m/s, H = 1e-4, 17 s.
// The assembled car (assemblies/table4_car_no_stucki_harmonic.toml, `listing`
// numerics) gives the reference's YMAX/TMAX table.
//
// Tolerance: 1e-9 relative (+1e-12 absolute), every TMAX equal, as for run (a).
// Observed: 5.8e-12 relative at most (bolster_trailing.vertical), all 56 TMAX
// equal, final states within 9.4e-13. The two codes differ by round-off per
// evaluation (~1e-13, listing_derivative_test); over 170 000 steps the state
// difference grows linearly (1.8e-13 m at 16 s), in neutrally stable
// coordinates (kinematically tied sideframes, friction-held heights), not
// exponentially, and no stick/slip or contact decision flips. On the reference
// alone, a 1e-11 m change of Y0(ZC) or a 1e-9 relative change of FRICT moves
// YMAX by ~3e-9 and 8e-10, while a 1e-6 change of FRICT flips decisions and
// moves YMAX by O(1): 1e-9 is ~170 times the observed agreement and below the
// decision-flip level. docs/validation.md gives the measurements.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "core/run/run.hpp"
#include "listing_map.hpp"
#include "term_run.hpp"
#include "term_track.hpp"

namespace railcar {
namespace {

TEST(ListingRun, RunBGivesTheReferenceYmaxTable) {
  LoadResult r = load_assembly(testing::assembly_path("table4_car_no_stucki_harmonic.toml"));
  ASSERT_TRUE(r.ok()) << r.diagnostics.text();
  ASSERT_EQ(r.spec.solver.numerics, "listing");
  ASSERT_EQ(r.spec.rail.type, "harmonic");
  ASSERT_EQ(r.spec.solver.speed, 6.7056);
  ASSERT_EQ(r.spec.solver.step, 1e-4);
  ASSERT_EQ(r.spec.solver.duration, 17.0);
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  auto rail = make_rail_input(r.spec.rail, *m, r.spec.solver.speed, r.spec.solver.step);
  RunSettings s;
  s.step = r.spec.solver.step;
  s.duration = r.spec.solver.duration;
  const RunOutput got = run(*m, *rail, s);

  term::Parameters p = term::table4_parameters();
  term::remove_stucki_dampers(p);
  term::HarmonicTrackOptions ho;
  ho.amplitude = 0.0127;
  ho.period = 23.7744;
  term::HarmonicTrack track(p, 6.7056, ho);
  term::RunOptions o;
  o.VEL = 6.7056;
  o.H = 1e-4;
  o.XT = 17.0;
  const term::RunResult ref = term::run(p, track, o, term::listing_Y0());
  ASSERT_EQ(got.steps, ref.steps);
  ASSERT_EQ(got.steps, 170000);

  double worst = 0;
  const char* worst_name = "";
  int tmax_differ = 0;
  for (const auto& l : testing::listing_dofs()) {
    const int k = m->dof(l.dof);
    for (int rate = 0; rate < 2; ++rate) {
      const double want = l.sign * ref.YMAX[l.position_index + rate];
      const double have = got.ymax[rate * m->nq + k];
      const double rel = std::abs(have - want) / std::abs(want);
      if (rel > worst) worst = rel, worst_name = l.dof;
      EXPECT_NEAR(have, want, 1e-9 * std::abs(want) + 1e-12) << l.dof << (rate ? ".rate" : "");
      tmax_differ += got.tmax[rate * m->nq + k] != ref.TMAX[l.position_index + rate];
      EXPECT_EQ(got.tmax[rate * m->nq + k], ref.TMAX[l.position_index + rate]) << l.dof << (rate ? ".rate" : "");
    }
  }
  double worst_y = 0;
  for (const auto& l : testing::listing_dofs()) {
    const int k = m->dof(l.dof);
    for (int rate = 0; rate < 2; ++rate) {
      const double want = l.sign * ref.Y[l.position_index + rate];
      worst_y = std::max(worst_y, std::abs(got.y[rate * m->nq + k] - want));
    }
  }
  std::printf("[ run (b) ] worst YMAX relative difference %.3g (%s), TMAX differing %d, final state max abs diff %.3g\n",
              worst, worst_name, tmax_differ, worst_y);
}

}  // namespace
}  // namespace railcar
