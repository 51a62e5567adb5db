// Bodies: point kinematics coefficients, mass matrices and the carbody's modal
// numbers against the listing's COEFF/STIFF/TWIST expressions.
#include <gtest/gtest.h>

#include <cmath>

#include "components/bodies/flexible_carbody.hpp"
#include "components/bodies/rigid_bodies.hpp"

namespace railcar {
namespace {

double coeff(const AxisCoefficients& a, int dof) {
  double c = 0.0;
  for (size_t k = 0; k < a.dof.size(); ++k)
    if (a.dof[k] == dof) c += a.coeff[k];
  return c;
}

ParameterValues listing_carbody() {
  ParameterValues v;
  v.numbers = {{"mass", 92915.0},        {"pitch_inertia", 92915.0 * 14.75 * 14.75 / 12.0},
               {"roll_inertia", 92915.0 * 3.5 * 3.5 / 12.0}, {"length", 14.75},
               {"mode_length", 11.89},   {"cg_height", 1.75},
               {"bending_stiffness", 3e8}, {"torsional_stiffness", 2e8},
               {"torsion_damping", 250000.0}, {"torsion_load_factor", 2.0}};
  fill_defaults(flexible_carbody_schema(), v);
  return v;
}

TEST(FlexibleCarbody, CentreplatePointKinematicsMatchTheListing) {
  // Front right centreplate edge: x = LCEN/2, y = -DCEN/2 (right), on the centreplate plane.
  const BodyModel b = build_flexible_carbody(listing_carbody(), {0.0, 0.0, 0.72});
  const PointKinematics k = b.point({11.89 / 2.0, -0.178, 0.72});
  EXPECT_EQ(coeff(k.vertical, b.dof_index("vertical")), 1.0);
  EXPECT_DOUBLE_EQ(coeff(k.vertical, b.dof_index("pitch")), -5.945);      // -x theta (pitch about +y)
  EXPECT_DOUBLE_EQ(coeff(k.vertical, b.dof_index("roll")), -0.178);       // y phi
  EXPECT_DOUBLE_EQ(coeff(k.vertical, b.dof_index("torsion")), -0.089);    // y (x/Lcen) r = -0.178/2
  EXPECT_EQ(coeff(k.vertical, b.dof_index("bending")), 0.0);              // node of cos(pi x/Lcen)
  EXPECT_EQ(coeff(k.lateral, b.dof_index("lateral")), 1.0);
  EXPECT_DOUBLE_EQ(coeff(k.lateral, b.dof_index("roll")), 1.75);          // -dz phi, dz = -LCGCAR
  EXPECT_DOUBLE_EQ(coeff(k.lateral, b.dof_index("torsion")), 0.875);      // -dz (x/Lcen) r
  // Mid-car: the bending shape is 1.
  EXPECT_DOUBLE_EQ(coeff(b.point({0.0, 0.0, 0.72}).vertical, b.dof_index("bending")), 1.0);
}

TEST(FlexibleCarbody, ModalNumbersAreTheListingCoefficients) {
  const BodyModel b = build_flexible_carbody(listing_carbody(), {0.0, 0.0, 0.72});
  const double MC = 92915.0, LR = 11.89 / 14.75, PI = std::acos(-1.0);
  EXPECT_DOUBLE_EQ(b.mass(b.dof_index("bending"), b.dof_index("bending")), .4118 * MC);
  EXPECT_DOUBLE_EQ(b.mass(b.dof_index("vertical"), b.dof_index("bending")), .4765 * MC);  // COEFF(2)
  EXPECT_DOUBLE_EQ(b.lagged_mass(b.dof_index("bending"), b.dof_index("vertical")), .4765 * MC);
  EXPECT_DOUBLE_EQ(1.0 / b.mass(b.dof_index("torsion"), b.dof_index("torsion")), 12.0 * LR * LR / (MC * 3.5 * 3.5 / 12.0));  // COEFF(11)
  EXPECT_DOUBLE_EQ(b.stiffness(b.dof_index("bending")), .4120 * 3e8 * std::pow(PI, 4) / (std::pow(LR, 4) * std::pow(14.75, 3)));
  EXPECT_DOUBLE_EQ(b.stiffness(b.dof_index("torsion")), 2e8 / (LR * LR * 14.75));  // TWIST
  EXPECT_EQ(b.load_scale(b.dof_index("torsion")), 2.0);
  EXPECT_EQ(b.gravity_mass(b.dof_index("vertical")), MC);
  EXPECT_EQ(b.gravity_mass(b.dof_index("bending")), 0.0);
  // Symmetric positive definite.
  EXPECT_TRUE(b.mass.isApprox(b.mass.transpose()));
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(b.mass).info(), Eigen::Success);
}

TEST(RigidBodies, WheelsetContactPointAndBolsterLateral) {
  ParameterValues w;
  w.numbers = {{"mass", 1427.0}, {"roll_inertia", 850.0}};
  const BodyModel ws = build_wheelset(w, {5.945 + 0.89, 0.0, 0.46});
  const PointKinematics right_wheel = ws.point({5.945 + 0.89, -0.715, 0.0});
  EXPECT_DOUBLE_EQ(coeff(right_wheel.vertical, ws.dof_index("roll")), -0.715);
  // No lateral DOF, but rolling moves the contact point (0.46 below the axle) sideways: -dz phi.
  EXPECT_DOUBLE_EQ(coeff(right_wheel.lateral, ws.dof_index("roll")), 0.46);
  EXPECT_EQ(right_wheel.lateral.dof.size(), 1u);
  EXPECT_EQ(ws.mass(ws.dof_index("roll"), ws.dof_index("roll")), 850.0);

  ParameterValues bv;
  bv.numbers = {{"mass", 619.0}, {"roll_inertia", 249.0}};
  const BodyModel bo = build_bolster(bv, {5.945, 0.0, 0.60});
  // Centreplate 0.12 above the bolster centre of gravity (LCGB): u_y = y - 0.12 beta.
  EXPECT_NEAR(coeff(bo.point({5.945, 0.178, 0.72}).lateral, bo.dof_index("roll")), -0.12, 1e-15);
  ParameterValues sv;
  sv.numbers = {{"mass", 447.0}, {"pitch_inertia", 158.0}};
  const BodyModel sf = build_sideframe(sv, {5.945, -1.005, 0.46});
  EXPECT_DOUBLE_EQ(coeff(sf.point({5.945 + 0.89, -1.005, 0.46}).vertical, sf.dof_index("pitch")), -0.89);
}

}  // namespace
}  // namespace railcar

namespace railcar {
namespace {

TEST(FlexibleCarbody, CorrectionsAreOffByDefault) {
  const BodyModel b = build_flexible_carbody(listing_carbody(), {0.0, 0.0, 0.72});
  EXPECT_EQ(b.gravity_stiffness(b.dof_index("roll")), 0.0);
  EXPECT_EQ(b.gravity_stiffness(b.dof_index("pitch")), 0.0);
  EXPECT_EQ(b.gravity_mass(b.dof_index("bending")), 0.0);  // the listing's V(10) has no weight term
  EXPECT_EQ(b.gravity_mass(b.dof_index("vertical")), 92915.0);
}

TEST(FlexibleCarbody, GravityStiffnessIsMinusMassTimesCgHeightInRollAndPitch) {
  ParameterValues v = listing_carbody();
  v.words["gravity_stiffness"] = "true";
  const BodyModel b = build_flexible_carbody(v, {0.0, 0.0, 0.72});
  // Per unit g: -M_C h = -92915 * 1.75 = -162601.25 kg m (the assembler multiplies by g).
  EXPECT_EQ(b.gravity_stiffness(b.dof_index("roll")), -162601.25);
  EXPECT_EQ(b.gravity_stiffness(b.dof_index("pitch")), -162601.25);
  EXPECT_EQ(b.gravity_stiffness(b.dof_index("vertical")), 0.0);
  EXPECT_EQ(b.gravity_stiffness(b.dof_index("torsion")), 0.0);
}

TEST(FlexibleCarbody, WeightOnBendingIsTheCouplingMassTimesG) {
  ParameterValues v = listing_carbody();
  v.words["weight_on_bending"] = "true";
  const BodyModel b = build_flexible_carbody(v, {0.0, 0.0, 0.72});
  // (1/L_car) int_{-L_car/2}^{L_car/2} cos(pi x / L_cen) dx = (2 L_cen / (pi L_car)) sin(pi L_car / (2 L_cen))
  // = 0.51318 * sin(1.94865) = 0.47698 for the listing car; the listing's .4765 (eq. 3.3.13) is within 5e-4 of it.
  const double PI = std::acos(-1.0);
  const double exact = 2.0 * 11.89 / (PI * 14.75) * std::sin(PI * 14.75 / (2.0 * 11.89));
  EXPECT_NEAR(exact, 0.47698, 5e-6);
  EXPECT_NEAR(b.gravity_mass(b.dof_index("bending")) / 92915.0, exact, 6e-4);  // 0.4765 vs 0.47698: the listing's rounding
  EXPECT_EQ(b.gravity_mass(b.dof_index("bending")), b.mass(b.dof_index("vertical"), b.dof_index("bending")));  // Q = -M e_z g: free fall keeps q'' = 0
}

}  // namespace
}  // namespace railcar
