// The three-piece truck's lateral-plane laws (issue 25, docs/lateral.md "The
// three-piece truck in 3-D") against hand values: the pedestal adapter's pad
// and stops, the nest's shear rows, the Heller slider in yaw with the wedges'
// breakout moment, the warp stop's dead zone in yaw, the centreplate's
// (2/3) mu N R, the sidebearer's mu N, the frame brace's 2 k_a a^2/(a^2 + b^2);
// the longitudinal row of the new bodies (x - dy psi + dz theta) and a rigid
// yaw of a braced truck that loads nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "components/bodies/dof_shapes.hpp"
#include "components/bodies/lateral_truck_bodies.hpp"
#include "components/connectors/connector_types.hpp"
#include "components/connectors/row_kinematics.hpp"
#include "tests/components/law_call.hpp"

namespace railcar {
namespace {

constexpr int kNumerics = static_cast<int>(SliderMemory::numerics);

TEST(PedestalAdapter, PadInsideTheClearanceAndStopBeyond) {
  // k_x = 2e7, c_x = 1 mm; k_y = 5e6, c_y = 5 mm; k_stop = 1e8 N/m.
  auto f = [](double dx, double dy) {
    return call_law<PedestalAdapter>({2e7, 0.001, 5e6, 0.005, 1e8}, 0, {{dx, dy}, {0.0, 0.0}, 0.0});
  };
  EXPECT_NEAR(f(0.0005, 0.003).f[0], 2e7 * 0.0005, 1e-9);       // 1e4 N, pad only
  EXPECT_NEAR(f(0.0005, 0.003).f[1], 5e6 * 0.003, 1e-9);        // 1.5e4 N, pad only
  EXPECT_NEAR(f(0.003, 0.0).f[0], 2e7 * 0.003 + 1e8 * 0.002, 1e-7);   // 6e4 + 2e5 N
  EXPECT_NEAR(f(0.0, -0.007).f[1], -5e6 * 0.007 - 1e8 * 0.002, 1e-7);  // -3.5e4 - 2e5 N
  EXPECT_EQ(f(0.001, 0.005).f[0], 2e7 * 0.001);  // continuous at the edge: the stop adds 0
  const ConnectorTypeInfo& info = connector_info(ConnectorType::pedestal_adapter);
  EXPECT_EQ(info.row_axes, (std::vector<RowAxis>{RowAxis::longitudinal, RowAxis::lateral}));
  double p[5] = {2e7, 0.001, 5e6, 0.005, 1e8};
  EXPECT_EQ(PedestalAdapter::tangent(p, 0, 0).stiffness, 2e7 + 1e8);
  EXPECT_EQ(PedestalAdapter::tangent(p, 0, 1).stiffness, 5e6 + 1e8);
}

TEST(SpringNestShear, EachRowItsStiffness) {
  const LawOutput<3> o = call_law<SpringNestShear>({1.2e6, 3e6, 4e5}, 0, {{0.01, -0.002, 0.003}, {0, 0, 0}, 0.0});
  EXPECT_NEAR(o.f[0], 1.2e4, 1e-9);
  EXPECT_NEAR(o.f[1], -6e3, 1e-9);
  EXPECT_NEAR(o.f[2], 1.2e3, 1e-9);
  EXPECT_EQ(connector_info(ConnectorType::spring_nest_shear).row_axes,
            (std::vector<RowAxis>{RowAxis::lateral, RowAxis::longitudinal, RowAxis::yaw}));
}

TEST(WedgeWarp, SticksBelowBreakoutAndSlipsAtIt) {
  // K_w = 1e7 N m/rad, M_w = 2e4 N m: stuck up to 2 mrad of warp.
  const LawOutput<1> stuck = call_law<WedgeWarp>({1e7, 2e4}, kNumerics, {{0.001}, {0.1}, 0.0});
  EXPECT_NEAR(stuck.f[0], 1e4, 1e-9);
  EXPECT_EQ(stuck.memory, 0.0);
  const LawOutput<1> slips = call_law<WedgeWarp>({1e7, 2e4}, kNumerics, {{0.005}, {0.1}, 0.0});
  EXPECT_NEAR(slips.f[0], 2e4, 1e-9);
  EXPECT_NEAR(slips.memory, 2e4 / 1e7 - 0.005, 1e-15);  // s = M_w / K_w - d
  const LawOutput<1> back = call_law<WedgeWarp>({1e7, 2e4}, kNumerics, {{-0.005}, {-0.1}, 0.0});
  EXPECT_NEAR(back.f[0], -2e4, 1e-9);
  EXPECT_EQ(connector_info(ConnectorType::wedge_warp).row_axes, std::vector<RowAxis>{RowAxis::yaw});
  EXPECT_EQ(connector_info(ConnectorType::wedge_warp).memory_slots, 1);
}

TEST(WarpStop, FreeWithinTheClearanceAndStiffBeyondOnBothSides) {
  // K = 2e7 N m/rad, psi_c = 35 mrad: M = 0 for |d| <= psi_c, K (d -+ psi_c) beyond.
  // Tolerance 1e-9 N m: one subtraction and one product, each rounded once
  // (3e5 N m x 2e-16), where a wrong edge or factor is off by 1e4 N m or more.
  auto m = [](double d) { return call_law<WarpStop>({2e7, 0.035}, 0, {{d}, {0.0}, 0.0}).f[0]; };
  EXPECT_EQ(m(0.0), 0.0);
  EXPECT_EQ(m(0.02), 0.0);
  EXPECT_EQ(m(-0.02), 0.0);
  EXPECT_EQ(m(0.035), 0.0);   // continuous at each edge: no jump on touching
  EXPECT_EQ(m(-0.035), 0.0);
  EXPECT_NEAR(m(0.05), 2e7 * 0.015, 1e-9);    // +3e5 N m
  EXPECT_NEAR(m(-0.06), -2e7 * 0.025, 1e-9);  // -5e5 N m
  EXPECT_NEAR(m(0.045) + m(-0.045), 0.0, 1e-9);  // the two senses alike
  // The clearance spring's `law = listing` (K d, a jump) is not the stop's: any
  // mode gives the continuous law, and the words give no other mode.
  EXPECT_EQ(call_law<WarpStop>({2e7, 0.035}, static_cast<int>(ClearanceLaw::listing), {{0.05}, {0.0}, 0.0}).f[0],
            m(0.05));
  EXPECT_EQ(WarpStop::mode({{"law", "listing"}}), static_cast<int>(ClearanceLaw::continuous));
  double p[3] = {2e7, 0.035, 0.0};
  WarpStop::derive(p);
  EXPECT_EQ(p[2], 0.035);                            // both edges at psi_c
  EXPECT_EQ(WarpStop::tangent(p, 0, 0).stiffness, 2e7);  // the stable step's: the closed stop
  EXPECT_TRUE(std::isnan(WarpStop::pin_edge(p, 0, 0.05)));
  const LawGap g = WarpStop::rest_gap(p, 0, 0, -0.01, 0.0);
  EXPECT_TRUE(g.gap_element);
  EXPECT_NEAR(g.clearance, 0.025, 1e-17);  // open by psi_c - |d| at rest
  EXPECT_FALSE(g.in_contact);
  const ConnectorTypeInfo& info = connector_info(ConnectorType::warp_stop);
  EXPECT_EQ(info.row_axes, std::vector<RowAxis>{RowAxis::yaw});
  EXPECT_EQ(info.memory_slots, 0);
  EXPECT_TRUE(info.gated);
  EXPECT_FALSE(info.truck_warp);  // the warp is wedge_warp's row; the stop only limits it
  EXPECT_EQ(info.metric_role, MetricRole::none);
}

TEST(WarpStop, DescribingFunctionIsTheDeadZoneSpring) {
  // About rest 0 at amplitude X = 2 psi_c: the dead-zone spring's closed form
  // K [1 - (2/pi)(asin(c) + c sqrt(1 - c^2))], c = psi_c / X = 1/2, = 0.39100 K;
  // written out here, not with describing_function.hpp. 1e-12 relative: a few
  // roundings of asin and sqrt.
  const double pi = 3.14159265358979323846, c = 0.5;
  const double p[3] = {2e7, 0.035, 0.035}, rest[1] = {0.0};
  const LawDescribing d = WarpStop::describe(p, 0, 0, rest, 0.07, 10.0);
  const double k = 2e7 * (1.0 - (2.0 / pi) * (std::asin(c) + c * std::sqrt(1.0 - c * c)));
  EXPECT_NEAR(d.stiffness / k, 1.0, 1e-12);
  EXPECT_NEAR(k / 2e7, 0.39100, 1e-5);
}

TEST(CentreplateYawFriction, TurningMomentIsTwoThirdsMuNR) {
  // mu = 0.2, N = 150 kN, R = 0.178 m: M_C = (2/3)(0.2)(1.5e5)(0.178) = 3560 N m.
  double p[6] = {1e7, 0.2, 1.5e5, 0.178};
  CentreplateYawFriction::derive(p);
  EXPECT_NEAR(p[4], 3560.0, 1e-9);
  EXPECT_NEAR(CentreplateYawFriction::capacity(p, 0.0), 3560.0, 1e-9);
  const LawOutput<1> slips =
      call_law<CentreplateYawFriction>({1e7, 0.2, 1.5e5, 0.178}, kNumerics, {{0.01}, {0.05}, 0.0});
  EXPECT_NEAR(slips.f[0], 3560.0, 1e-8);
  const LawOutput<1> stuck =
      call_law<CentreplateYawFriction>({1e7, 0.2, 1.5e5, 0.178}, kNumerics, {{1e-4}, {0.05}, 0.0});
  EXPECT_NEAR(stuck.f[0], 1e3, 1e-9);
  EXPECT_EQ(connector_info(ConnectorType::centreplate_yaw_friction).report_group, ReportGroup::centreplate);
}

TEST(SidebearerYawFriction, BreakawayIsMuN) {
  // mu = 0.3, N = 20 kN: 6 kN along x; a pair at b = 0.635 m turns 2 x 6e3 x 0.635 = 7620 N m.
  const LawOutput<1> slips = call_law<SidebearerYawFriction>({5e6, 0.3, 2e4}, kNumerics, {{-0.01}, {-0.2}, 0.0});
  EXPECT_NEAR(slips.f[0], -6e3, 1e-9);
  EXPECT_EQ(connector_info(ConnectorType::sidebearer_yaw_friction).row_axes,
            std::vector<RowAxis>{RowAxis::longitudinal});
}

TEST(FrameBrace, DiagonalBarsGiveShearAndSpreadStiffness) {
  // k_a = 5e7 N/m, a = 0.8 m, b = 1.0 m: k_x = 2 (5e7)(0.64)/1.64, k_y = 2 (5e7)(1)/1.64.
  const LawOutput<2> o = call_law<FrameBrace>({5e7, 0.8, 1.0}, 0, {{0.001, 0.002}, {0, 0}, 0.0});
  EXPECT_NEAR(o.f[0], 2 * 5e7 * 0.64 / 1.64 * 0.001, 1e-7);
  EXPECT_NEAR(o.f[1], 2 * 5e7 * 1.0 / 1.64 * 0.002, 1e-7);
  // The same from the bars' elongations: a shear s of the left sideframe
  // stretches the bar along (a, b) by a s / l and shortens the other by as much.
  const double l = std::sqrt(0.64 + 1.0), s = 0.001, e = 0.8 * s / l;
  EXPECT_NEAR(o.f[0], 2.0 * 5e7 * e * (0.8 / l), 1e-7);  // each bar's axial force projected on x
}

ParameterValues values(std::map<std::string, double> numbers) {
  ParameterValues v;
  v.numbers = std::move(numbers);
  return v;
}

TEST(LongitudinalRow, TranslationYawAndPitchOfTheSideframe) {
  const BodyModel sf = build_lateral_sideframe(values({{"mass", 400.0}, {"pitch_inertia", 150.0}, {"yaw_inertia", 160.0}}),
                                               Eigen::Vector3d(6.0, 1.0, 0.46));
  ASSERT_EQ(sf.size(), 5);
  EXPECT_EQ(sf.dof_names, (std::vector<std::string>{"vertical", "pitch", "lateral", "longitudinal", "yaw"}));
  // A point 0.8 m ahead, 0.2 m inboard and 0.1 m above the sideframe's cg.
  const AxisCoefficients c = along_row(sf, Eigen::Vector3d(6.8, 0.8, 0.56), RowAxis::longitudinal);
  std::map<int, double> by_dof;
  for (size_t k = 0; k < c.dof.size(); ++k) by_dof[c.dof[k]] = c.coeff[k];
  EXPECT_EQ(by_dof.size(), 3u);
  EXPECT_NEAR(by_dof[1], 0.1, 1e-15);   // pitch: + dz
  EXPECT_EQ(by_dof[3], 1.0);            // longitudinal
  EXPECT_NEAR(by_dof[4], 0.2, 1e-15);   // yaw: - dy = -(-0.2)
  // Its lateral row carries the yaw's dx: u_y = y + dx psi.
  const AxisCoefficients lat = along_row(sf, Eigen::Vector3d(6.8, 0.8, 0.56), RowAxis::lateral);
  ASSERT_EQ(lat.dof.size(), 2u);
  EXPECT_NEAR(lat.coeff[1], 0.8, 1e-15);
}

/// The relative motion b - a along `axis` at p for the DOF values q of each body.
double relative(const BodyModel& a, const Eigen::VectorXd& qa, const BodyModel& b, const Eigen::VectorXd& qb,
                const Eigen::Vector3d& p, RowAxis axis) {
  auto along = [&](const BodyModel& m, const Eigen::VectorXd& q) {
    const AxisCoefficients c = along_row(m, p, axis);
    double u = 0.0;
    for (size_t k = 0; k < c.dof.size(); ++k) u += c.coeff[k] * q[c.dof[k]];
    return u;
  };
  return along(b, qb) - along(a, qa);
}

TEST(FrameBrace, RigidYawOfTheTruckLoadsNothingAndWarpDoes) {
  const ParameterValues v = values({{"mass", 400.0}, {"pitch_inertia", 150.0}, {"yaw_inertia", 160.0}});
  const double b = 1.0;
  const BodyModel right = build_lateral_sideframe(v, Eigen::Vector3d(0.0, -b, 0.46));
  const BodyModel left = build_lateral_sideframe(v, Eigen::Vector3d(0.0, b, 0.46));
  const Eigen::Vector3d centre(0.0, 0.0, 0.46);
  const double psi = 0.01;
  // Rigid yaw: each sideframe turns psi and moves along x by -dy psi of its centre (right +b psi, left -b psi).
  Eigen::VectorXd qr = Eigen::VectorXd::Zero(5), ql = Eigen::VectorXd::Zero(5);
  qr[4] = ql[4] = psi;
  qr[3] = b * psi;
  ql[3] = -b * psi;
  EXPECT_NEAR(relative(right, qr, left, ql, centre, RowAxis::longitudinal), 0.0, 1e-15);
  EXPECT_NEAR(relative(right, qr, left, ql, centre, RowAxis::lateral), 0.0, 1e-15);
  // Lozenging: the sideframes shift -+ b psi along x without turning: a shear 2 b psi... with the sign of left - right.
  qr[4] = ql[4] = 0.0;
  EXPECT_NEAR(relative(right, qr, left, ql, centre, RowAxis::longitudinal), -2.0 * b * psi, 1e-15);
}

}  // namespace
}  // namespace railcar
