// Layouts beyond the listing's without core changes: a body type with a new
// mode shape defined only here (a test-local registry entry) assembles and
// moves its connector points as it declares; the built-in rails feed six axles,
// each at its own distance along one track.
#include <gtest/gtest.h>

#include <cmath>

#include "components/bodies/flexible_carbody.hpp"
#include "components/registry.hpp"
#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "core/rail/reference_tracks.hpp"
#include "listing_map.hpp"

namespace railcar {
namespace {

/// A made-up carbody mode: a vertical "warp" u_z = (dx / 5.945)^3 dy, 1 kg modal mass, 1e6 N/m.
double warp_shape(const Eigen::Vector3d& r) { return std::pow(r.x() / 5.945, 3) * r.y(); }
BodyModel build_warped_carbody(const ParameterValues& v, const Eigen::Vector3d& position) {
  BodyModel b =
      carbody::flexible_part(v, position, {{"warp", DofKind::modal_translation(Axis::z, "(dx / 5.945)^3 dy"), &warp_shape, {}}});
  b.mass(6, 6) = 1.0;
  b.stiffness(6) = 1e6;
  return b;
}

LoadResult load(const std::string& file) {
  LoadResult r = load_assembly(testing::assembly_path(file));
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  return r;
}

TEST(BodyComponent, ANewModeShapeAssemblesAndMovesItsPointsAsDeclared) {
  LoadResult r = load("listing_car.toml");
  static const RegistryEntry warped{&flexible_carbody_schema(), &build_warped_carbody};
  for (auto& b : r.spec.bodies)
    if (b.name == "carbody") b.entry = &warped;
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  EXPECT_EQ(m->nq, 29);
  const int warp = m->dof("carbody.warp");
  ASSERT_EQ(warp, 6);
  EXPECT_EQ(m->stiffness[warp], 1e6);
  // centreplate_right_lead at (5.945, -0.178, 0.72), carbody origin (0, 0, 2.47):
  // d = u_bolster - u_carbody, so the warp enters with -(5.945/5.945)^3 (-0.178) = +0.178.
  const ConnectorBatch& cp = m->batches[static_cast<int>(ConnectorType::centreplate)];
  ASSERT_EQ(cp.names[0], "centreplate_right_lead");
  const int c = cp.coord[0];  // its vertical row
  double coeff = 0.0;
  for (int k = m->coords.start[c]; k < m->coords.start[c + 1]; ++k)
    if (m->coords.dof[k] == warp) coeff = m->coords.coeff[k];
  EXPECT_EQ(coeff, -warp_shape({5.945, -0.178, 0.72 - 2.47}));
  EXPECT_DOUBLE_EQ(coeff, 0.178);
}

TEST(AxleRails, SixAxlesEachSampleTheTrackAtTheirOwnDistance) {
  LoadResult r = load("six_axle_car.toml");
  Diagnostics diag;
  const auto m = assemble(r.spec, diag);
  ASSERT_TRUE(m) << diag.text();
  ASSERT_EQ(m->axle_x.size(), 6u);
  const double V = 20.0, H = 1e-4;
  // Harmonic: axle i at t is axle 0 at t - (x_0 - x_i)/V (round-off of V t - x: 1e-12 m).
  RailSpec h = r.spec.rail;
  h.type = "harmonic";
  auto rail = make_rail_input(h, *m, V, H);
  std::vector<double> z(12), zd(12), z0(12), zd0(12);
  const double t = 2.0;
  rail->update(t, false, z.data(), zd.data());
  for (int i = 0; i < 6; ++i) {
    rail->update(t - (m->axle_x[0] - m->axle_x[i]) / V, false, z0.data(), zd0.data());
    EXPECT_NEAR(z[2 * i], z0[0], 1e-12) << i;
    EXPECT_NEAR(z[2 * i + 1], z0[1], 1e-12) << i;
    EXPECT_NEAR(zd[2 * i + 1], zd0[1], 1e-9) << i;
  }
  EXPECT_NE(z[1], z[3]);  // the axles do see different heights
  // listing_random: one sequence; the front axle starts n_0 = INT((x_0 - x_5)/V/DT)
  // samples ahead of the rear one (the listing's NUM1 for its lead axle), so the
  // rear axle reaches the front axle's first value after n_0 - 1 steps, bit for bit.
  RailSpec lr = r.spec.rail;
  lr.type = "listing_random";
  auto random = make_rail_input(lr, *m, V, H);
  std::vector<double> first(12), now(12), dnow(12);
  random->update(0.0, true, first.data(), zd.data());
  const int n0 = static_cast<int>(((m->axle_x[0] - m->axle_x[5]) / V) / (H / 2.0));
  ASSERT_GT(n0, 1);
  for (int k = 0; k < n0 - 1; ++k) random->update(0.0, false, now.data(), dnow.data());
  EXPECT_EQ(now[10], first[0]);   // rear right = front right, n_0 - 1 steps later
  EXPECT_EQ(now[11], first[1]);
  EXPECT_NE(first[10], first[0]);
}

}  // namespace
}  // namespace railcar
