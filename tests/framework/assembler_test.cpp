// The assembled TERM car: 28 DOFs with the expected names and offsets, an SPD
// mass matrix, a constraint transformation of full column rank 20.
#include <gtest/gtest.h>

#include "core/assembler/assembler.hpp"
#include "core/loader/toml_loader.hpp"
#include "listing_map.hpp"

namespace railcar {
namespace {

Model load(const std::string& file) {
  LoadResult r = load_assembly(testing::assembly_path(file));
  EXPECT_TRUE(r.ok()) << r.diagnostics.text();
  Diagnostics diag;
  auto m = assemble(r.spec, diag);
  EXPECT_TRUE(m.has_value()) << diag.text();
  return m ? *m : Model{};
}

TEST(Assembler, ListingCarHas28NamedDofsInBodyOrder) {
  const Model m = load("listing_car.toml");
  ASSERT_EQ(m.nq, 28);
  EXPECT_EQ(m.dof_names[0], "carbody.vertical");
  EXPECT_EQ(m.dof_names[5], "carbody.torsion");
  EXPECT_EQ(m.dof_names[6], "bolster_lead.vertical");
  EXPECT_EQ(m.dof(std::string("bolster_trailing.vertical")), 6 + 11);  // carbody 6 + lead truck: bolster 3, 2 sideframes 2, 2 wheelsets 2
  EXPECT_EQ(m.body_names.size(), 11u);
  EXPECT_EQ(m.body_dof_start[1], 6);
  for (const auto& d : testing::listing_dofs()) EXPECT_GE(m.dof(d.dof), 0) << d.dof;
}

TEST(Assembler, MassMatrixIsSymmetricPositiveDefinite) {
  for (const char* f : {"listing_car.toml", "table3_car.toml"}) {
    const Model m = load(f);
    EXPECT_TRUE(m.mass.isApprox(m.mass.transpose(), 0.0)) << f;
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(m.mass).info(), Eigen::Success) << f;
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(m.reduced_mass).info(), Eigen::Success) << f;
  }
}

TEST(Assembler, SideframeConstraintRemovesEightDofsWithFullRank) {
  const Model m = load("listing_car.toml");
  EXPECT_EQ(m.ni, 20);
  EXPECT_EQ(m.T.rows(), 28);
  EXPECT_EQ(m.T.cols(), 20);
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(m.T).rank(), 20);
  // Listing V(26): sideframe_right_lead.vertical = mean of the wheelset points at y = -LB/2.
  const int sf = m.dof("sideframe_right_lead.vertical");
  const int wf = m.dof("wheelset_front_lead.vertical"), wfr = m.dof("wheelset_front_lead.roll");
  auto col = [&](int full) {
    for (int j = 0; j < m.ni; ++j)
      if (m.indep_full[j] == full) return j;
    return -1;
  };
  EXPECT_NEAR(m.T(sf, col(wf)), 0.5, 1e-15);            // one rounding in the 2x2 inverse
  EXPECT_NEAR(m.T(sf, col(wfr)), 0.5 * -1.005, 1e-15);  // (z - LB/2 phi)/2 on the right
  // Listing V(34): pitch = -(front - rear)/LS in the car frame.
  EXPECT_NEAR(m.T(m.dof("sideframe_right_lead.pitch"), col(wf)), -1.0 / 1.78, 1e-15);
}

TEST(Assembler, ListingNumericsLagTheBounceBendingCoupling) {
  const Model m = load("listing_car.toml");
  ASSERT_EQ(m.lag_value.size(), 2u);  // (vertical, bending) and (bending, vertical)
  EXPECT_DOUBLE_EQ(m.lag_value[0], .4765 * 92915.0);
  // Reduced mass is then diagonal: every block is one DOF (the listing's COEFF = 1/m).
  EXPECT_EQ(m.block_inv_start.size(), 20u);
}

}  // namespace
}  // namespace railcar
