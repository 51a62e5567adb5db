// Wickens' sprung wheelset (the anchors, ../shared/notes/lateral-and-periodic-anchors.md;
// Wickens 1965, and the textbooks by Garg & Dukkipati and by Iwnicki): lateral
// y and yaw psi, linear creep f11, f22, springs k_y, k_psi to the ground,
//   m y'' + (a / V) y' + k_y y - a psi = 0,            a = 2 f22
//   I psi'' + (c / V) psi' + k_psi psi + e y = 0,      c = 2 f11 b^2, e = 2 f11 b lambda / r0.
// Its characteristic polynomial is
//   P(s) = (m s^2 + a s / V + k_y)(I s^2 + c s / V + k_psi) + a e.
// At the critical speed a root is s = i w (the damping of that mode crosses
// zero; the Routh-Hurwitz condition of the quartic is then an equality).
// P(i w) = 0 splits into
//   imaginary part: (w / V) [a (k_psi - I w^2) + c (k_y - m w^2)] = 0
//       =>  w^2 = (a k_psi + c k_y) / (a I + c m),
//   real part:      (k_y - m w^2)(k_psi - I w^2) - a c w^2 / V^2 + a e = 0
//       =>  V_c^2 = a c w^2 / [(k_y - m w^2)(k_psi - I w^2) + a e].
// The gravitational stiffness W lambda / b adds to k_y (the creep law's
// gravitational_stiffness, docs/lateral.md): the same closed form with
// k_y + W lambda / b. Checked against the analysis `railcar stability` runs
// (stability_scan) on assemblies/wheelset_sprung.toml, within 1 %; and its
// kinematic wavelength V_c / f against 2 pi V_c / w.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/stability.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The file's numbers, stated here independently (and checked against it).
constexpr double m = 1427.0, I = 850.0, f11 = 1e7, f22 = 1e7, b = 0.715, r0 = 0.4572, lambda = 0.05, ky = 5e5,
                 kpsi = 5e5, W = 13994.1;

struct ClosedForm {
  double speed, omega;
};

ClosedForm wickens(double k_y) {
  const double a = 2.0 * f22, c = 2.0 * f11 * b * b, e = 2.0 * f11 * b * lambda / r0;
  const double w2 = (a * kpsi + c * k_y) / (a * I + c * m);
  const double den = (k_y - m * w2) * (kpsi - I * w2) + a * e;
  return {std::sqrt(a * c * w2 / den), std::sqrt(w2)};
}

Model sprung(bool gravitational) {
  LoadOptions o;
  o.sets = {std::string("connector.creep.gravitational_stiffness=") + (gravitational ? "true" : "false")};
  Model model = test::assembled(load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_sprung.toml", o));
  const ConnectorBatch& creep = model.batch(ConnectorType::wheel_rail_creep);
  const ConnectorBatch& spring = model.batch(ConnectorType::lateral_yaw_spring);
  EXPECT_EQ(creep.param(0, "longitudinal_creep"), f11);
  EXPECT_EQ(creep.param(0, "lateral_creep"), f22);
  EXPECT_EQ(creep.param(0, "contact_half_distance"), b);
  EXPECT_EQ(creep.param(0, "rolling_radius"), r0);
  EXPECT_EQ(creep.param(0, "conicity"), lambda);
  EXPECT_EQ(creep.param(0, "axle_load"), W);
  EXPECT_EQ(spring.param(0, "lateral_stiffness"), ky);
  EXPECT_EQ(spring.param(0, "yaw_stiffness"), kpsi);
  return model;
}

void expect_critical(const Model& model, const ClosedForm& want) {
  std::vector<double> speeds;
  for (double v = 10.0; v <= 100.0; v += 10.0) speeds.push_back(v);
  const StabilityResult r = stability_scan(model, speeds);
  ASSERT_TRUE(r.equilibrium.found) << r.equilibrium.status;
  ASSERT_EQ(r.critical.kind, CriticalSpeed::Kind::found);
  EXPECT_NEAR(r.critical.speed / want.speed, 1.0, 0.01) << r.critical.speed << " m/s, closed form " << want.speed;
  EXPECT_NEAR(r.critical.mode.damped_frequency * 2.0 * kPi / want.omega, 1.0, 0.01);
  EXPECT_NEAR(r.critical.wavelength / (2.0 * kPi * want.speed / want.omega), 1.0, 0.01);
  EXPECT_LE(r.critical.below, r.critical.speed);
  EXPECT_GE(r.critical.above, r.critical.speed);
  // The hunting mode is lateral and yaw: the vertical and roll DOFs take no part.
  for (size_t j = 0; j < r.dof_names.size(); ++j) {
    if (r.dof_names[j] == "wheelset.vertical" || r.dof_names[j] == "wheelset.roll") {
      EXPECT_LT(std::abs(r.critical.mode.shape[static_cast<Eigen::Index>(j)]), 1e-6) << r.dof_names[j];
    }
  }
  ::testing::Test::RecordProperty("relative_error", std::to_string(r.critical.speed / want.speed - 1.0));
}

TEST(Wickens, SprungWheelsetCriticalSpeedIsTheClosedForm) {
  const ClosedForm want = wickens(ky);  // 55.94 m/s
  ASSERT_GT(want.speed, 50.0);
  ASSERT_LT(want.speed, 60.0);
  expect_critical(sprung(false), want);
}

TEST(Wickens, GravitationalStiffnessAddsToTheLateralSpring) {
  expect_critical(sprung(true), wickens(ky + W * lambda / b));
}

// `stability --amplitude X` (ModalOptions::amplitude, docs/lateral.md
// "Stability at an amplitude") on the hand-checkable case: wheelset_flange.toml
// is the sprung wheelset plus a flange, a lateral clearance spring K = 2e6 N/m
// free within c = 8 mm each side. About rest the flange is open and left out
// (Wickens' k_y); at X > c its describing function is the dead-zone spring's,
//   k_eq = K [1 - (2/pi)(asin(c/X) + (c/X) sqrt(1 - (c/X)^2))]
// (Gelb & Vander Velde 1968; docs/model.md), frequency-independent, so the
// wheelset at X is Wickens' with k_y + k_eq. Saturation (Shen-Hedrick-Elkins)
// has slope 1 at the centred run's zero creep force, so the linear creep stands.
TEST(Wickens, AtAnAmplitudeTheFlangeAddsItsDeadZoneStiffness) {
  LoadOptions o;
  o.sets = {"connector.creep.gravitational_stiffness=false"};
  const Model flange =
      test::assembled(load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_flange.toml", o));
  ASSERT_EQ(flange.batch(ConnectorType::clearance_spring).param(0, "stiffness"), 2e6);
  ASSERT_EQ(flange.batch(ConnectorType::clearance_spring).param(0, "tension_clearance"), 0.008);
  std::vector<double> speeds;
  for (double v = 10.0; v <= 150.0; v += 10.0) speeds.push_back(v);
  const StabilityResult rest = stability_scan(flange, speeds);
  ASSERT_EQ(rest.critical.kind, CriticalSpeed::Kind::found);
  EXPECT_NEAR(rest.critical.speed / wickens(ky).speed, 1.0, 0.01);  // the flange open: Wickens' k_y
  for (const double X : {0.012, 0.03}) {
    const double r = 0.008 / X;
    const double k_eq = 2e6 * (1.0 - (2.0 / kPi) * (std::asin(r) + r * std::sqrt(1.0 - r * r)));
    StabilityOptions so;
    so.modal.amplitude = X;
    const StabilityResult at = stability_scan(flange, speeds, so);
    ASSERT_EQ(at.critical.kind, CriticalSpeed::Kind::found) << X;
    const ClosedForm want = wickens(ky + k_eq);
    // 1 %: the Wickens tests' tolerance (the model's vertical and roll DOFs and
    // its contacts are not in the two-DOF closed form); the flange raises the
    // critical speed by 14 % (63.68 m/s) and 38 % (77.25 m/s), so a wrong k_eq is seen.
    EXPECT_NEAR(at.critical.speed / want.speed, 1.0, 0.01) << X << ": " << at.critical.speed << " m/s, closed form "
                                                           << want.speed << " (k_eq " << k_eq << " N/m)";
    EXPECT_NEAR(at.critical.mode.damped_frequency * 2.0 * kPi / want.omega, 1.0, 0.01) << X;
    ::testing::Test::RecordProperty(X < 0.02 ? "critical_speed_12mm" : "critical_speed_30mm",
                                    std::to_string(at.critical.speed));
  }
}

// The anchors' free wheelset (no springs, no gravitational stiffness) hunts at
// every speed. (With the gravitational stiffness W lambda / b it is stable
// below a low speed, about 1.4 m/s for the shipped numbers: the lateral
// stiffness it adds is what the sprung wheelset's k_y does.)
TEST(Wickens, FreeWheelsetIsUnstableAtEverySpeed) {
  LoadOptions o;
  o.sets = {"connector.creep.gravitational_stiffness=false"};
  const Model free =
      test::assembled(load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_free.toml", o));
  const StabilityResult r = stability_scan(free, {1.0, 5.0, 20.0, 60.0});
  ASSERT_TRUE(r.equilibrium.found);
  EXPECT_EQ(r.critical.kind, CriticalSpeed::Kind::unstable_throughout);
  for (const StabilityPoint& p : r.points) EXPECT_LT(p.modes[static_cast<size_t>(p.least_damped)].damping_ratio, 0.0);
}

}  // namespace
}  // namespace railcar
