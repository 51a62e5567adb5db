// A wheelset's response to a step in the track's alignment (issue 25,
// components/connectors/track_relative.hpp): Wickens' sprung wheelset
// (assemblies/wheelset_sprung.toml: linear creep with gravitational stiffness,
// lateral and yaw springs k_y, k_psi to a frame fixed in the ground, here
// ten times the file's) runs
// onto a track whose centreline moves by a0 over 10 m (a raised cosine) and
// then stays. At rest again on the moved track (y' = psi' = 0, y_t' = 0) its
// creep forces and springs balance:
//   lateral  2 f22 psi - k_g (y - a0) - k_y y = 0     (k_g = W lambda / b)
//   yaw     -2 f11 b lambda (y - a0) / r0 - k_psi psi = 0
// so psi = -c (y - a0), c = 2 f11 b lambda / (r0 k_psi), and
//   y = (2 f22 c + k_g) a0 / (k_y + 2 f22 c + k_g):
// the springs hold it short of the new centreline by k_y / (...) of the step,
// yawed towards it. Hand values from the file's numbers, against the run's
// final state. And the same car on a track moved by a0 everywhere (a constant
// offset), started on it, stays there: no force.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/analysis/rest_start.hpp"
#include "core/rail/rail_input.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

/// Level rails whose alignment goes from 0 to a0 over s in [s1, s1 + L]
/// (a raised cosine), both rails alike; the single axle at s = V t.
class AlignmentStep : public RailInput {
 public:
  AlignmentStep(double V, double a0, double s1, double L) : V_(V), a0_(a0), s1_(s1), L_(L) {}
  void update(double, bool, double* z, double* zd) override { z[0] = z[1] = zd[0] = zd[1] = 0.0; }
  void update_with_lateral(double t, bool first, double* z, double* zd, double* y, double* yd, int) override {
    update(t, first, z, zd);
    const double u = (V_ * t - s1_) / L_;
    double a = u <= 0.0 ? 0.0 : (u >= 1.0 ? a0_ : 0.5 * a0_ * (1.0 - std::cos(std::numbers::pi * u)));
    double slope = (u <= 0.0 || u >= 1.0) ? 0.0 : 0.5 * a0_ * std::numbers::pi / L_ * std::sin(std::numbers::pi * u);
    y[0] = y[1] = a;
    yd[0] = yd[1] = V_ * slope;
  }

 private:
  double V_, a0_, s1_, L_;
};

struct Sprung {
  Model m;
  double f11 = 0, f22 = 0, b = 0, lambda = 0, r0 = 0, W = 0, ky = 0, kpsi = 0;  // read from the batches below
};

Sprung sprung_wheelset(double speed) {
  LoadOptions o;
  // Springs 10 times the file's: the slow kinematic mode then decays at
  // about V (k_y / 2 f22 + k_psi / 2 f11 b^2) / 2 = 3.7 /s at 10 m/s (0.37 /s with the file's).
  o.sets = {"solver.speed=" + std::to_string(speed), "connector.guidance.lateral_stiffness=5e6",
            "connector.guidance.yaw_stiffness=5e6"};
  Sprung s{test::assembled(load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_sprung.toml", o))};
  const ConnectorBatch& creep = s.m.batch(ConnectorType::wheel_rail_creep);
  const ConnectorBatch& spring = s.m.batch(ConnectorType::lateral_yaw_spring);
  s.f11 = creep.param(0, "longitudinal_creep");
  s.f22 = creep.param(0, "lateral_creep");
  s.b = creep.param(0, "contact_half_distance");
  s.lambda = creep.param(0, "conicity");
  s.r0 = creep.param(0, "rolling_radius");
  s.W = creep.param(0, "axle_load");
  s.ky = spring.param(0, "lateral_stiffness");
  s.kpsi = spring.param(0, "yaw_stiffness");
  return s;
}

TEST(AlignmentStep, TheSprungWheelsetSettlesAtTheQuasiStaticBalanceOfCreepAndSprings) {
  const double V = 10.0, a0 = 0.005;
  const Sprung w = sprung_wheelset(V);
  ASSERT_TRUE(w.m.lateral_rail);
  const double c = 2.0 * w.f11 * w.b * w.lambda / (w.r0 * w.kpsi);
  const double kg = w.W * w.lambda / w.b;
  const double y_ss = (2.0 * w.f22 * c + kg) * a0 / (w.ky + 2.0 * w.f22 * c + kg);  // 2.779 mm
  const double psi_ss = -c * (y_ss - a0);                                           // 0.695 mrad
  AlignmentStep rail(V, a0, 5.0, 10.0);
  RunSettings s;
  s.step = 1e-4;
  s.duration = 5.0;  // the step is over at 1.5 s; the slowest mode has decayed by e^-13 by the end
  const RunOutput out = run(model_at_start(w.m, "rest"), rail, s);
  ASSERT_EQ(out.status, RunStatus::completed);
  const int y = w.m.dof("wheelset.lateral"), psi = w.m.dof("wheelset.yaw");
  ASSERT_GE(y, 0);
  ASSERT_GE(psi, 0);
  RecordProperty("y_over_hand", std::to_string(out.y[static_cast<size_t>(y)] / y_ss));
  RecordProperty("psi_over_hand", std::to_string(out.y[static_cast<size_t>(psi)] / psi_ss));
  // 1e-4 relative: what is left of the transient and the integrator's error, far below the
  // 44 % by which the springs hold the wheelset short of the step (y_ss / a0 = 0.556).
  EXPECT_NEAR(out.y[static_cast<size_t>(y)] / y_ss, 1.0, 1e-4);
  EXPECT_NEAR(out.y[static_cast<size_t>(psi)] / psi_ss, 1.0, 1e-3);
  EXPECT_GT(std::abs(y_ss - a0), 10.0 * 1e-4 * a0);  // the test tells the balance from following the step exactly
}

TEST(AlignmentStep, AWheelsetStartedOnAConstantOffsetStaysThere) {
  const double V = 10.0, a0 = 0.005;
  const Sprung w = sprung_wheelset(V);
  // No springs: the wheelset alone on the moved track, placed on its centreline.
  Model m = model_at_start(w.m, "rest");
  ConnectorBatch& spring = m.batches[static_cast<int>(ConnectorType::lateral_yaw_spring)];
  spring.set_param(0, "lateral_stiffness", 0.0);
  spring.set_param(0, "yaw_stiffness", 0.0);
  const int y = m.dof("wheelset.lateral");
  m.q0(y) = a0;
  AlignmentStep rail(V, a0, -100.0, 1.0);  // moved long before the start: a constant offset
  RunSettings s;
  s.step = 1e-4;
  s.duration = 0.5;
  const RunOutput out = run(m, rail, s);
  ASSERT_EQ(out.status, RunStatus::completed);
  EXPECT_NEAR(out.y[static_cast<size_t>(y)], a0, 1e-12);
  EXPECT_NEAR(out.y[static_cast<size_t>(m.nq + y)], 0.0, 1e-12);
}

}  // namespace
}  // namespace railcar
