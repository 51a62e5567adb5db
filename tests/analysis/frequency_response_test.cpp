// Frequency response about rest (core/analysis/frequency_response.hpp) against a
// hand case, and the rock-and-roll speed of the listing car.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/frequency_response.hpp"
#include "cli/frequency_response_command.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double M = 1400.0, I = 850.0, K = 1.75e7, A = 0.715;
// C so that the bounce damping ratio is exactly 0.1: zeta = 2C / (2 sqrt(2K M)).
const double C = 0.1 * std::sqrt(2.0 * K * M);

// One wheelset on its two wheel/rail contacts (K, C each, at y = -+A): bounce on
// k = 2K, c = 2C, mass M; roll on k = 2K A^2, c = 2C A^2, inertia I.
Model wheelset() {
  char text[1024];
  std::snprintf(text, sizeof text,
                "[car]\ndescription = \"wheelset on the rails\"\n"
                "[[body]]\nname = \"wheelset\"\ntype = \"wheelset\"\nposition = [0.0, 0.0, 0.46]\nmass = %.17g\n"
                "roll_inertia = %.17g\n"
                "[[connector]]\nname = \"wheel_right\"\ntype = \"wheel_rail_contact\"\na = \"wheelset\"\nrail = \"right\"\n"
                "point = [0.0, %.17g, 0.0]\nstiffness = %.17g\ndamping = %.17g\n"
                "[[connector]]\nname = \"wheel_left\"\ntype = \"wheel_rail_contact\"\na = \"wheelset\"\nrail = \"left\"\n"
                "point = [0.0, %.17g, 0.0]\nstiffness = %.17g\ndamping = %.17g\n",
                M, I, -A, K, C, A, K, C);
  return test::inline_model("wheelset_frf", text);
}

/// Base-excitation transmissibility of m x'' + c x' + k x = c u' + k u: x/u = (k + i w c) / (k - m w^2 + i w c).
std::complex<double> transmissibility(double m, double c, double k, double w) {
  return std::complex<double>(k, w * c) / std::complex<double>(k - m * w * w, w * c);
}

TEST(FrequencyResponse, AWheelsetOnItsContactsIsTheBaseExcitedOscillator) {
  const Model m = wheelset();
  ASSERT_EQ(m.rail_channels, 2);
  const double wn = std::sqrt(2.0 * K / M);
  std::vector<double> f;
  for (double r : {0.1, 0.5, 1.0, 1.5, 3.0}) f.push_back(r * wn / kTwoPi);
  const FrequencyResponseTable t = frequency_response_table(m, f, {}, "wheelset.roll", "wheelset.vertical");
  ASSERT_TRUE(t.modal.equilibrium.found) << t.modal.equilibrium.status;
  // Relative 1e-7: B, K and C are central differences of forces that are linear in the
  // contacts (round-off ~1e-16 x 1e5 N / 1e-8 m against 1e7 N/m, as in the modes test).
  for (size_t k = 0; k < f.size(); ++k) {
    const double w = kTwoPi * f[k];
    const std::complex<double> bounce = transmissibility(M, 2 * C, 2 * K, w);
    EXPECT_NEAR(std::abs(t.bounce_per_vertical[k] - bounce), 0.0, 1e-7 * std::abs(bounce)) << f[k] << " Hz";
    // A crosslevel u (left up u/2, right down u/2) is a rail roll angle u / (2A) (positive
    // lowers the right side, as the car frame's roll): roll / u = T_roll / (2A).
    const std::complex<double> roll = transmissibility(I, 2 * C * A * A, 2 * K * A * A, w) / (2.0 * A);
    EXPECT_NEAR(std::abs(t.roll_per_crosslevel[k] - roll), 0.0, 1e-7 * std::abs(roll)) << f[k] << " Hz";
  }
  // At resonance the base-excited oscillator's |x/u| = sqrt(1 + (2 zeta)^2) / (2 zeta) = 5.0990
  // for zeta = 0.1 (1 / (2 zeta) = 5 is the force-excited value, without the damper's input).
  EXPECT_NEAR(std::abs(t.bounce_per_vertical[2]), std::sqrt(1.04) / 0.2, 1e-6);
  // Low frequency: the wheelset follows the rail, roll = u / (2A) in phase.
  EXPECT_NEAR(t.roll_per_crosslevel[0].real() * 2.0 * A, 1.0, 0.02);  // (0.1 w_n)^2 below: |T| = 1.01
}

TEST(FrequencyResponse, ListingCarRollResonanceSitsAtItsRollModeAndGivesTheRockAndRollSpeed) {
  const Model m = test::shipped("listing_car.toml");
  std::vector<double> f;
  for (int k = 0; k <= 400; ++k) f.push_back(0.2 + 0.01 * k);  // 0.2-4.2 Hz in 0.01 Hz steps
  // Locked: the roll on the nests is at 36 Hz, out of the band. Sliding (the
  // default) its 3.0 Hz peak (zeta 0.0006) is the band's largest; the
  // lower-centre roll's is checked through the staggered joints below.
  ModalOptions locked;
  locked.friction = FrictionLinearisation::locked;
  const FrequencyResponseTable t = frequency_response_table(m, f, locked);
  ASSERT_TRUE(t.modal.equilibrium.found) << t.modal.equilibrium.status;
  ASSERT_GT(t.roll_frequency, 0.2);
  EXPECT_DOUBLE_EQ(t.rock_and_roll_speed, t.roll_frequency * 11.8872);
  size_t peak = 0;
  for (size_t k = 1; k < f.size(); ++k)
    if (std::abs(t.roll_per_crosslevel[k]) > std::abs(t.roll_per_crosslevel[peak])) peak = k;
  // Two independent computations: the eigenvalue's |lambda| / 2 pi and the peak of a
  // solve. A lightly damped mode peaks within its damping shift (zeta^2 of f_n) plus
  // the grid step; 10 % also covers the other modes' share of the response.
  EXPECT_NEAR(f[peak], t.roll_frequency, 0.1 * t.roll_frequency) << "peak " << f[peak];
  std::printf("listing car: lower-centre roll mode %.3f Hz, roll/crosslevel peak at %.2f Hz (%.3g rad/m), "
              "rock-and-roll speed %.2f m/s\n",
              t.roll_frequency, f[peak], std::abs(t.roll_per_crosslevel[peak]), t.rock_and_roll_speed);
}

// The travelling input's geometric filter. The listing car (exact numerics: no
// listing lag) is mirror-symmetric fore and aft, so its carbody bounce and roll
// answer only the symmetric part of the axle inputs. Axles at x = +-L_c/2 +- b/2,
// each lagging the lead by (x_lead - x_i) / V: the sum of the four phasors,
// over 4, is e^{-i w x_lead / V} cos(w b / 2V) cos(w L_c / 2V), so the travelling
// response is the common (all axles in phase) one times that factor.
TEST(FrequencyResponse, TravellingInputIsTheCommonResponseTimesTheWheelbaseAndTruckCentreFilter) {
  const Model m = test::shipped("listing_car.toml", "exact");
  ASSERT_EQ(m.axle_x.size(), 4u);
  const std::vector<double>& x = m.axle_x;
  // Mirror symmetry of the layout, the premise of the factor.
  ASSERT_NEAR(x[0], -x[3], 1e-12);
  ASSERT_NEAR(x[1], -x[2], 1e-12);
  const double b = x[0] - x[1], Lc = x[0] + x[1], V = 10.0;
  EXPECT_NEAR(Lc, 11.89, 1e-9);  // the listing's LCEN
  // The first truck-centre zero V / (2 L_c) = 0.4205 Hz, the first wheelbase zero
  // V / (2 b), a truck-centre peak V / L_c (the trucks in phase again) and others.
  const std::vector<double> f = {0.3, V / (2 * Lc), 0.7, V / Lc, 1.9, V / (2 * b)};
  TrackInput travelling{true, V, 0.0}, common{false, V, 0.0};
  const FrequencyResponseTable t = frequency_response_table(m, f, {}, "carbody.roll", "carbody.vertical", travelling);
  const FrequencyResponseTable c = frequency_response_table(m, f, {}, "carbody.roll", "carbody.vertical", common);
  ASSERT_TRUE(t.modal.equilibrium.found) << t.modal.equilibrium.status;
  for (size_t k = 0; k < f.size(); ++k) {
    const double w = kTwoPi * f[k];
    const std::complex<double> filter =
        std::exp(std::complex<double>(0.0, -w * x[0] / V)) * std::cos(w * b / (2 * V)) * std::cos(w * Lc / (2 * V));
    // Relative to the common response: the same linear solve with other input
    // weights, so only round-off of the solve (the 1e-7 bound of the hand case above).
    EXPECT_NEAR(std::abs(t.bounce_per_vertical[k] - filter * c.bounce_per_vertical[k]), 0.0,
                1e-7 * std::abs(c.bounce_per_vertical[k]))
        << f[k] << " Hz";
    EXPECT_NEAR(std::abs(t.roll_per_crosslevel[k] - filter * c.roll_per_crosslevel[k]), 0.0,
                1e-7 * std::abs(c.roll_per_crosslevel[k]))
        << f[k] << " Hz";
  }
  // The zeros: no bounce and no roll at V / (2 L_c) and V / (2 b).
  for (size_t k : {size_t(1), size_t(5)}) {
    EXPECT_LT(std::abs(t.bounce_per_vertical[k]), 1e-7 * std::abs(c.bounce_per_vertical[k])) << f[k];
    EXPECT_LT(std::abs(t.roll_per_crosslevel[k]), 1e-7 * std::abs(c.roll_per_crosslevel[k])) << f[k];
  }
  // At V / L_c the trucks are in phase again: only the wheelbase's cos(pi b / L_c) is left.
  EXPECT_NEAR(std::abs(t.bounce_per_vertical[3]) / std::abs(c.bounce_per_vertical[3]),
              std::abs(std::cos(kTwoPi * b / (2 * Lc))), 1e-7);
}

// Staggered joints at their fundamental f = V / L: the right rail lags the
// left by half a period, so the rails are in anti-phase, left u and right -u:
// a crosslevel 2u, twice the crosslevel pattern (left +u/2, right -u/2).
TEST(FrequencyResponse, StaggeredJointsAtTheRailLengthFrequencyAreTwiceTheCrosslevel) {
  const Model m = test::shipped("listing_car.toml", "exact");
  const double V = 8.0;
  const std::vector<double> f = {V / kJointedRailLength, 2 * V / kJointedRailLength};
  const FrequencyResponseTable t =
      frequency_response_table(m, f, {}, "carbody.roll", "carbody.vertical", TrackInput{true, V, 0.0});
  ASSERT_TRUE(t.modal.equilibrium.found) << t.modal.equilibrium.status;
  ASSERT_EQ(t.roll_per_staggered.size(), 2u);
  EXPECT_NEAR(std::abs(t.roll_per_staggered[0] - 2.0 * t.roll_per_crosslevel[0]), 0.0,
              1e-9 * std::abs(t.roll_per_crosslevel[0]));
  // At 2 V / L the rails are in phase: a vertical input, which a symmetric car does not roll on.
  EXPECT_LT(std::abs(t.roll_per_staggered[1]), 1e-7 * std::abs(t.roll_per_crosslevel[1]));
}

// The rock-and-roll speed from the response (staggered joints met at V / L,
// swept over the frequency grid) against the one from the roll mode, f_roll x L.
TEST(FrequencyResponse, ResponseRockAndRollSpeedLiesAtTheRollModeSpeed) {
  const Model m = test::shipped("listing_car.toml");
  std::vector<double> f;
  for (int k = 0; k <= 300; ++k) f.push_back(0.2 + 0.005 * k);  // 0.2-1.7 Hz in 0.005 Hz steps
  const FrequencyResponseTable t = frequency_response_table(m, f);
  ASSERT_TRUE(t.modal.equilibrium.found) << t.modal.equilibrium.status;
  ASSERT_GT(t.roll_frequency, 0.2);
  EXPECT_FALSE(t.response_peak_at_grid_end);
  // At V / L the axle phases 2 pi (x_lead - x_i) / L do not depend on V, so the
  // sweep is one fixed input pattern over frequency: it peaks at the roll mode
  // within its damping shift (zeta^2 ~ 0.4 % for zeta 0.064) plus the grid step
  // (0.005 x L = 0.06 m/s); 5 % also covers the other modes' share.
  EXPECT_NEAR(t.response_rock_and_roll_speed, t.rock_and_roll_speed, 0.05 * t.rock_and_roll_speed);
  std::printf("listing car: rock-and-roll speed %.2f m/s from the roll mode, %.2f m/s from the response\n",
              t.rock_and_roll_speed, t.response_rock_and_roll_speed);
}

TEST(FrequencyResponseCommand, ExitCodes) {
  const std::string dir = RAILCAR_ASSEMBLIES_DIR;
  EXPECT_EQ(frequency_response_command({dir + "/listing_car.toml", "--points", "5"}), 0);
  EXPECT_EQ(frequency_response_command({dir + "/table4_car.toml"}), 3);  // no rest (as modes)
  EXPECT_EQ(frequency_response_command({dir + "/listing_car.toml", "--points", "1.5"}), 2);
  EXPECT_EQ(frequency_response_command({dir + "/listing_car.toml", "--from", "3", "--to", "1"}), 2);
  EXPECT_EQ(frequency_response_command({}), 2);
  EXPECT_EQ(frequency_response_command({dir + "/listing_car.toml", "--points", "5", "--input", "common"}), 0);
  EXPECT_EQ(frequency_response_command({dir + "/listing_car.toml", "--points", "5", "--speed", "12"}), 0);
  EXPECT_EQ(frequency_response_command({dir + "/listing_car.toml", "--input", "rolling"}), 2);
  EXPECT_EQ(frequency_response_command({dir + "/listing_car.toml", "--speed", "0"}), 2);
  EXPECT_EQ(frequency_response_command({dir + "/listing_car.toml", "--speed", "300"}), 2);
}

}  // namespace
}  // namespace railcar
