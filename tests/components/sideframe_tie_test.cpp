// The sideframe tie (components/constraints/sideframe_on_wheelsets): two
// wheelsets give the listing's rows bit for bit (the arithmetic the assembler
// had before the tie became a component), three give the least-squares rows
// computed by hand.
#include <gtest/gtest.h>

#include "components/bodies/rigid_bodies.hpp"
#include "components/constraints/sideframe_on_wheelsets.hpp"

namespace railcar {
namespace {

BodyModel sideframe_at(double x, double y) {
  ParameterValues v;
  v.numbers = {{"mass", 447.0}, {"pitch_inertia", 158.0}};
  return build_sideframe(v, {x, y, 0.46});
}
BodyModel wheelset_at(double x) {
  ParameterValues v;
  v.numbers = {{"mass", 1427.0}, {"roll_inertia", 850.0}};
  return build_wheelset(v, {x, 0.0, 0.46});
}

/// The assembler's tie before this change (core/assembler/assembler.cpp at
/// ceae42b), kept here as the reference for bit identity.
std::vector<std::map<int, double>> tie_as_before(const PlacedBody& sf, const PlacedBody (&w)[2], int nq) {
  Eigen::Matrix2d A;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2, nq);
  for (int r = 0; r < 2; ++r) {
    const Eigen::Vector3d p(w[r].model->origin.x(), sf.model->origin.y(), sf.model->origin.z());
    const PointKinematics ks = sf.model->point(p), kw = w[r].model->point(p);
    A.row(r).setZero();
    for (size_t k = 0; k < ks.vertical.dof.size(); ++k) A(r, ks.vertical.dof[k]) += ks.vertical.coeff[k];
    for (size_t k = 0; k < kw.vertical.dof.size(); ++k) B(r, w[r].start + kw.vertical.dof[k]) += kw.vertical.coeff[k];
  }
  const Eigen::MatrixXd Tsf = A.inverse() * B;
  std::vector<std::map<int, double>> rows(2);
  for (int r = 0; r < 2; ++r)
    for (int k = 0; k < nq; ++k)
      if (Tsf(r, k) != 0.0) rows[r][k] = Tsf(r, k);
  return rows;
}

TEST(SideframeTie, TwoWheelsetsAreBitIdenticalToTheListingArithmetic) {
  // The listing car's lead right sideframe: truck at x = 5.945, axles at +-0.89, sideframe at y = -1.005.
  const BodyModel sf = sideframe_at(5.945, -1.005), wf = wheelset_at(5.945 + 0.89), wr = wheelset_at(5.945 - 0.89);
  const PlacedBody s{&sf, 10}, w[2] = {{&wf, 2}, {&wr, 6}};
  const ConstraintRows tie = sideframe_on_wheelsets(s, {w[0], w[1]}, 12);
  ASSERT_TRUE(tie.error.empty()) << tie.error;
  const auto before = tie_as_before(s, w, 12);
  ASSERT_EQ(tie.rows.size(), 2u);
  for (int r = 0; r < 2; ++r) {
    ASSERT_EQ(tie.rows[r].size(), before[r].size());
    for (const auto& [k, c] : before[r]) EXPECT_EQ(tie.rows[r].at(k), c) << "row " << r << " DOF " << k;
  }
  // And the listing's V(26): z_sf = (z_f + z_r)/2 + dy (phi_f + phi_r)/2, dy = -1.005, to round-off.
  EXPECT_NEAR(tie.rows[0].at(2), 0.5, 1e-15);
  EXPECT_NEAR(tie.rows[0].at(3), -1.005 / 2.0, 1e-15);
  EXPECT_NEAR(tie.rows[1].at(6), 1.0 / 1.78, 1e-15);  // pitch = (z_r - z_f) / LS, positive lowers the front
}

TEST(SideframeTie, ThreeWheelsetsTakeTheLeastSquaresLineByHand) {
  // Three-axle truck: axles at x = +1.7, 0, -1.7, sideframe at x = 0, y = -1.005.
  // Pedestal i: u_sf = z_sf - dx_i theta, u_w = z_i + dy phi_i (dy = -1.005).
  // Least squares over sum (u_sf - u_w)^2 with sum dx = 0, sum dx^2 = 2 * 1.7^2:
  //   z_sf  = (u_f + u_m + u_r) / 3
  //   theta = -sum dx_i u_i / sum dx^2 = (u_r - u_f) / 3.4
  const BodyModel sf = sideframe_at(0.0, -1.005), wf = wheelset_at(1.7), wm = wheelset_at(0.0), wr = wheelset_at(-1.7);
  const ConstraintRows tie = sideframe_on_wheelsets({&sf, 6}, {{&wf, 0}, {&wm, 2}, {&wr, 4}}, 8);
  ASSERT_TRUE(tie.error.empty()) << tie.error;
  ASSERT_EQ(tie.rows.size(), 2u);
  const double third = 1.0 / 3.0, dy = -1.005;
  // Round-off of the 2x2 normal-equation solve: a few ulps of coefficients of order 1.
  const double tol = 1e-15;
  const std::map<int, double> vertical = {{0, third}, {1, dy * third}, {2, third}, {3, dy * third}, {4, third}, {5, dy * third}};
  ASSERT_EQ(tie.rows[0].size(), vertical.size());
  for (const auto& [k, c] : vertical) EXPECT_NEAR(tie.rows[0].at(k), c, tol) << k;
  const std::map<int, double> pitch = {{0, -1 / 3.4}, {1, -dy / 3.4}, {4, 1 / 3.4}, {5, dy / 3.4}};
  for (const auto& [k, c] : pitch) EXPECT_NEAR(tie.rows[1].at(k), c, tol) << k;
  for (int k : {2, 3}) EXPECT_NEAR(tie.rows[1].count(k) ? tie.rows[1].at(k) : 0.0, 0.0, tol) << k;  // middle axle: no lever
}

TEST(SideframeTie, UndeterminedSideframesAreErrors) {
  const BodyModel sf = sideframe_at(0.0, -1.005), w = wheelset_at(0.0), w2 = wheelset_at(0.0), w3 = wheelset_at(0.0);
  EXPECT_NE(sideframe_on_wheelsets({&sf, 6}, {{&w, 0}, {&w2, 2}}, 8).error, "");              // same x: no pitch
  EXPECT_NE(sideframe_on_wheelsets({&sf, 6}, {{&w, 0}, {&w2, 2}, {&w3, 4}}, 8).error, "");    // three at one x
  EXPECT_NE(sideframe_on_wheelsets({&sf, 6}, {{&w, 0}}, 8).error, "");                        // one wheelset
}

}  // namespace
}  // namespace railcar
