// Klingel (1883; the anchors, ../shared/notes/lateral-and-periodic-anchors.md):
// a free wheelset with conical wheels rolling slowly oscillates kinematically
// with wavelength L = 2 pi sqrt(b r0 / lambda), whatever the speed. Checked in
// the time domain: assemblies/wheelset_free.toml (linear creep, no guidance,
// the gravitational stiffness off as in the anchors' model) started 3 mm off
// centre at 3 m/s, the distance V T between its lateral displacement's upward
// zero crossings (linear interpolation between steps) over its first two
// periods, against the formula from the file's b, r0 and lambda, within 0.5 %.
// Why the slow run is kinematic: the free wheelset's characteristic equation
// (m s^2 + a s)(I s^2 + c s) + a e = 0 (a = 2 f22 / V, c = 2 f11 b^2 / V,
// e = 2 f11 b lambda / r0) without its inertia terms is a c s^2 + a e = 0,
// s^2 = -V^2 lambda / (b r0); the inertia shifts it by a relative
// omega (m V / 2 f22 + I V / 2 f11 b^2), 5e-4 here, mostly into the (growing) real part.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/contact/contact_geometry.hpp"
#include "core/contact/equivalent_conicity.hpp"
#include "core/contact/profile.hpp"
#include "core/rail/rail_input.hpp"
#include "core/run/run.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Klingel, FreeConicalWheelsetRollsWithKlingelsWavelength) {
  LoadOptions o;
  o.sets = {"connector.creep.gravitational_stiffness=false"};
  const Model m =
      test::assembled(load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_free.toml", o));
  // The file's numbers, stated here independently of it (and checked against it).
  const double b = 0.715, r0 = 0.4572, lambda = 0.05, V = 3.0;
  const ConnectorBatch& creep = m.batch(ConnectorType::wheel_rail_creep);
  ASSERT_EQ(creep.count, 1);
  ASSERT_EQ(creep.param(0, "contact_half_distance"), b);
  ASSERT_EQ(creep.param(0, "rolling_radius"), r0);
  ASSERT_EQ(creep.param(0, "conicity"), lambda);
  ASSERT_EQ(creep.p(0)[connector_info(ConnectorType::wheel_rail_creep).speed_slot], V);  // [solver] speed
  const double klingel = 2.0 * kPi * std::sqrt(b * r0 / lambda);                       // 16.0657 m

  const int lateral = m.dof("wheelset.lateral");
  ASSERT_GE(lateral, 0);
  FlatRail rail(m.rail_channels);
  RunSettings s;
  s.step = 2e-4;
  s.duration = 12.0;  // V T = 16 m at 3 m/s: T = 5.36 s, two periods
  std::vector<double> up;  // upward zero crossings of y [s]
  double t_prev = 0.0, y_prev = m.q0[lateral];
  s.on_step = [&](double t, const std::vector<double>& y, const Data&) {
    const double yl = y[static_cast<size_t>(lateral)];
    if (y_prev < 0.0 && yl >= 0.0) up.push_back(t_prev + (t - t_prev) * (-y_prev) / (yl - y_prev));
    t_prev = t;
    y_prev = yl;
  };
  const RunOutput out = run(m, rail, s);
  ASSERT_EQ(out.status, RunStatus::completed) << out.reason;
  ASSERT_GE(up.size(), 2u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  const double wavelength = V * period;
  EXPECT_NEAR(wavelength / klingel, 1.0, 0.005) << "wavelength " << wavelength << " m, Klingel " << klingel << " m";
  RecordProperty("relative_error", std::to_string(wavelength / klingel - 1.0));
}

/// The distance travelled per period of the lateral displacement of a run of `m` [m].
double travelled_per_period(const Model& m, double V, double step, double duration) {
  const int lateral = m.dof("wheelset.lateral");
  EXPECT_GE(lateral, 0);
  FlatRail rail(m.rail_channels);
  RunSettings s;
  s.step = step;
  s.duration = duration;
  std::vector<double> up;  // upward zero crossings of y [s]
  double t_prev = 0.0, y_prev = m.q0[lateral];
  s.on_step = [&](double t, const std::vector<double>& y, const Data&) {
    const double yl = y[static_cast<size_t>(lateral)];
    if (y_prev < 0.0 && yl >= 0.0) up.push_back(t_prev + (t - t_prev) * (-y_prev) / (yl - y_prev));
    t_prev = t;
    y_prev = yl;
  };
  const RunOutput out = run(m, rail, s);
  EXPECT_EQ(out.status, RunStatus::completed) << out.reason;
  if (up.size() < 2u) return NAN;
  return V * (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

// The same kinematic oscillation with the profile contact law
// (assemblies/wheelset_cone_profile.toml: the 1:20 cone on knife-edge rails,
// creep coefficients from Kalker and Hertz, the normal forces' push and the
// contact angles' spin as the profiles give them). Klingel's lambda is the
// effective conicity (r_L - r_R) / 2y of the pair, which on knife edges the
// wheelset's roll makes lambda / (1 - lambda r0 / b), 3.3 % above the taper
// (docs/lateral.md): taken from the contact geometry (its equivalent
// conicity at 1 mm amplitude), not from the taper.
TEST(Klingel, ProfileLawConeOnKnifeEdgesRollsWithKlingelsWavelength) {
  const Model m = test::assembled(
      load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_cone_profile.toml", LoadOptions{}));
  const double b = 0.715, r0 = 0.4572, V = 3.0;
  const ConnectorBatch& c = m.batch(ConnectorType::wheel_rail_profile);
  ASSERT_EQ(c.count, 1);
  ASSERT_EQ(c.param(0, "gauge"), 2.0 * b);
  ASSERT_EQ(c.param(0, "nominal_radius"), r0);
  ASSERT_EQ(c.p(0)[WheelRailProfile::kSpeed], V);
  using namespace contact;
  const std::string dir = std::string(RAILCAR_ASSEMBLIES_DIR) + "/profiles/";
  ContactSetup setup;
  setup.nominal_radius = r0;
  setup.rail_half_distance = setup.tape_line_half_distance = b;
  const ContactTable table = tabulate_contact(read_profile(dir + "conical_wheel.csv"),
                                              read_profile(dir + "knife_edge_rail.csv"), setup, {0.004, 1e-4});
  const double lambda = equivalent_conicity(table, 0.001);
  EXPECT_NEAR(lambda / (0.05 / (1.0 - 0.05 * r0 / b)), 1.0, 1e-3);
  const double klingel = 2.0 * kPi * std::sqrt(b * r0 / lambda);  // 15.81 m
  const double wavelength = travelled_per_period(m, V, 2e-4, 12.0);
  EXPECT_NEAR(wavelength / klingel, 1.0, 0.005) << "wavelength " << wavelength << " m, Klingel " << klingel << " m";
  RecordProperty("relative_error", std::to_string(wavelength / klingel - 1.0));
}

// The same with the elastic wheel law (assemblies/wheelset_elastic_cone.toml:
// the cone on knife edges, each wheel on its own Hertz contacts with the
// wheelset's height and roll free). Its lateral creepage is the contact
// point's, (y' + r0 phi')/V - psi (the roll rate moves the contact, r0 below
// the axle), which the profile law, with no roll of its own, leaves out. With
// the wheels on the rails phi = lambda y / b', b' = b - r0 lambda (the rigid
// contact's roll, docs/lateral.md "Gravitational stiffness"), so pure rolling
// gives psi = (1 + r0 lambda / b') y'/V, and the longitudinal creepages give
// psi' = -V lambda_e y / (b r0), lambda_e = lambda / (1 - lambda r0 / b) =
// lambda b / b'. Together y'' = -V^2 (lambda_e / (1 + r0 lambda / b')) y /
// (b r0) = -V^2 lambda y / (b r0): the two roll corrections cancel, and the
// wavelength is Klingel's with the taper, 2 pi sqrt(b r0 / lambda) = 16.066 m
// (our derivation). Step 1e-4 s (the law's stable-step estimate at its stated
// largest load, 1e5 N, is about 1e-3 s).
TEST(Klingel, ElasticWheelLawConeOnKnifeEdgesRollsWithKlingelsWavelength) {
  const Model m = test::assembled(
      load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_elastic_cone.toml", LoadOptions{}));
  const double b = 0.715, r0 = 0.4572, V = 3.0;
  ASSERT_EQ(m.batch(ConnectorType::wheel_rail_elastic).count, 2);
  using namespace contact;
  const std::string dir = std::string(RAILCAR_ASSEMBLIES_DIR) + "/profiles/";
  ContactSetup setup;
  setup.nominal_radius = r0;
  setup.rail_half_distance = setup.tape_line_half_distance = b;
  const ContactTable table = tabulate_contact(read_profile(dir + "conical_wheel.csv"),
                                              read_profile(dir + "knife_edge_rail.csv"), setup, {0.004, 1e-4});
  // The pair's effective conicity is lambda_e (the profile law's Klingel above); the taper is lambda.
  EXPECT_NEAR(equivalent_conicity(table, 0.001) / (0.05 / (1.0 - 0.05 * r0 / b)), 1.0, 1e-3);
  const double klingel = 2.0 * kPi * std::sqrt(b * r0 / 0.05);  // 16.066 m
  const double wavelength = travelled_per_period(m, V, 1e-4, 12.0);
  EXPECT_NEAR(wavelength / klingel, 1.0, 0.005) << "wavelength " << wavelength << " m, Klingel " << klingel << " m";
  RecordProperty("relative_error", std::to_string(wavelength / klingel - 1.0));
}

}  // namespace
}  // namespace railcar
