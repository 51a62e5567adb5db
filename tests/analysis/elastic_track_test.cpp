// The elastic wheel law with the track in series (docs/lateral.md, "The track
// in series"; components/connectors/track_in_series.hpp): the free 1:20 cone on
// knife edges (assemblies/wheelset_elastic_cone.toml) on the listing's track
// spring and damper, KRAIL 1.75e7 N/m and CRAIL 22 500 N s/m per wheel
// (listing PROGRAM MAIN; docs/term-listing.md), bouncing on its two contacts.
//
// The closed form, one DOF: centred, the two wheels' vertical forces change
// alike with the height and their lateral parts and roll moments cancel, so
// the bounce is m z'' + 2 C z' + 2 k_v z = 0, with per wheel (N = (W/2) /
// cos(theta) along the normal, theta the cone's angle atan(1/20))
//   k_v = cos^2(theta) dN/d(dn) = cos^2(theta) / ((2/3) c N^(-1/3) + cos^2(theta) / K)
// (dn = c N^(2/3) + lambda N, lambda = cos^2(theta) / K; Johnson 1985 section
// 4.2 for the Hertz part, c the approach at 1 N from the curvatures cos(theta) /
// (2 r0) and 1 / (2 R_crown)) and the vertical damping C (the support's normal
// damping C / cos^2(theta) at the approach rate cos(theta) z'). So
// omega_n^2 = 2 k_v / m and zeta = 2 C / (2 sqrt(2 k_v m)), here 24.56 Hz and
// 0.102 (the track alone: 24.93 Hz): the damped frequency omega_n sqrt(1 - zeta^2).
// With the creep forces in the contact plane (contact_plane.hpp, 2026-12-25) two
// terms join, both derived here: (1) at rest each wheel's contact-angle spin
// creep force, e f23 sin(theta)/r0 along its lateral tangent (e the
// Shen-Hedrick-Elkins factor at beta = f23 sin(theta) / (r0 mu N), which does
// not depend on N since f23 = k23 N), has the vertical part e k23 N
// sin^2(theta)/r0, up, proportional to N: so each wheel's vertical force is
// N (cos(theta) + e k23 sin^2(theta)/r0), the rest's N is W/2 over that, and the
// stiffness is k_v (1 + eps), eps = e k23 sin^2(theta) / (r0 cos(theta));
// (2) a vertical velocity z' slides each contact along its lateral tangent at
// s z' sin(theta), a creep force -f22 s z' sin(theta)/V times SHE's slope
// 1 - 2 beta/3 + beta^2/9 along the spin force, whose vertical part is a
// damping f22 sin^2(theta) slope / V per wheel (the lateral parts cancel). The
// support's damping C acts on N, so the spin force's vertical part takes (1 + eps) of it too: the
// bounce is m z'' + 2 ((1 + eps) C + c_creep) z' + 2 k_v (1 + eps) z = 0: 24.58 Hz,
// zeta 0.110 at 3 m/s. (The creepage's z' is the wheel's against its rail's
// input, not against the rail as its support gives: docs/lateral.md.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/analysis/modes.hpp"
#include "core/contact/hertz.hpp"
#include "core/contact/kalker_coefficients.hpp"
#include "test_util.hpp"

namespace railcar {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ElasticTrack, ConeWheelsetBouncesOnItsTwoContactsAtTheSeriesFrequencyAndDamping) {
  LoadOptions o;
  o.sets = {"options.set.\"wheel_rail_elastic.track_stiffness\"=1.75e7",
            "options.set.\"wheel_rail_elastic.track_damping\"=22500"};
  const Model model = test::assembled(
      load_assembly(std::filesystem::path(RAILCAR_ASSEMBLIES_DIR) / "wheelset_elastic_cone.toml", o));
  const ModalResult r = modal_analysis(model);
  ASSERT_TRUE(r.equilibrium.found) << r.equilibrium.status;
  const double m = 1427.0, W = m * 9.80665, K = 1.75e7, C = 22500.0, r0 = 0.4572, V = 3.0, mu = 0.3;
  const double theta = std::atan(0.05), sn = std::sin(theta);
  const double A = 0.5 * std::cos(theta) / r0, B = 0.5 / 0.254, E = 2.1e11, nu = 0.3, G = E / (2.0 * (1.0 + nu));
  // Kalker's coefficients at 1 N (f22 = k22 N^(2/3), f23 = k23 N: the semi-axes ~ N^(1/3) at a place).
  const contact::ContactEllipse e1 = contact::hertz_ellipse(A, B, 1.0, E, nu);
  const contact::CreepCoefficients k1 =
      contact::creep_coefficients(G, e1.a, e1.b, contact::kalker_coefficients(e1.a / e1.b, nu));
  const double beta = k1.f23 * sn / (r0 * mu);  // = f23 sin(theta) / (r0 mu N) at any N
  const double she = 1.0 - beta / 3.0 + beta * beta / 27.0, slope = 1.0 - 2.0 * beta / 3.0 + beta * beta / 9.0;
  ASSERT_LT(beta, 3.0);
  const double N = 0.5 * W / (std::cos(theta) + she * k1.f23 * sn * sn / r0);
  const double eps = she * k1.f23 * sn * sn / (r0 * std::cos(theta));
  const double c_creep = k1.f22 * std::pow(N, 2.0 / 3.0) * sn * sn * slope / V;
  const double c = e1.approach;
  const double c2 = std::cos(theta) * std::cos(theta);
  const double kv = (1.0 + eps) * c2 / (2.0 / 3.0 * c * std::pow(N, -1.0 / 3.0) + c2 / K);
  const double wn = std::sqrt(2.0 * kv / m), zeta = ((1.0 + eps) * C + c_creep) / std::sqrt(2.0 * kv * m);
  // Both terms are there and matter at the test's tolerance (the creep damping is about 8 % of C here).
  EXPECT_GT(eps, 1e-4);
  EXPECT_GT(c_creep, 0.01 * C);
  // The bounce: the mode whose largest share is the wheelset's vertical DOF.
  const Mode* bounce = nullptr;
  for (const Mode& mode : r.modes)
    if (!mode.dominant.empty() && mode.dominant.front().dof.find("vertical") != std::string::npos) bounce = &mode;
  ASSERT_NE(bounce, nullptr);
  // Tolerances: the linearisation is by central differences of a smooth force (Hertz's N^(3/2) in
  // series; relative error (h / dn)^2 ~ 1e-10 at dn = 0.4 mm) and the rest to the equilibrium's
  // tolerance; 1e-6 relative leaves margin for both. The Hertz term is 3 % of the compliance here, so a
  // law without it (or with the track alone) misses the frequency by 1.5 %.
  EXPECT_NEAR(bounce->frequency, wn / (2.0 * kPi), 1e-6 * wn / (2.0 * kPi));
  EXPECT_NEAR(bounce->damping_ratio, zeta, 1e-6 * zeta);
  EXPECT_NEAR(bounce->damped_frequency, wn * std::sqrt(1.0 - zeta * zeta) / (2.0 * kPi), 1e-6 * wn);
  RecordProperty("bounce_hz", std::to_string(bounce->frequency));
  RecordProperty("zeta", std::to_string(bounce->damping_ratio));
}

}  // namespace
}  // namespace railcar
