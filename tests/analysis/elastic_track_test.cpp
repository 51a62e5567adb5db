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
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/analysis/modes.hpp"
#include "core/contact/hertz.hpp"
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
  const double m = 1427.0, W = m * 9.80665, K = 1.75e7, C = 22500.0, r0 = 0.4572;
  const double theta = std::atan(0.05), N = 0.5 * W / std::cos(theta);
  const double c = contact::hertz_ellipse(0.5 * std::cos(theta) / r0, 0.5 / 0.254, 1.0, 2.1e11, 0.3).approach;
  const double c2 = std::cos(theta) * std::cos(theta);
  const double kv = c2 / (2.0 / 3.0 * c * std::pow(N, -1.0 / 3.0) + c2 / K);
  const double wn = std::sqrt(2.0 * kv / m), zeta = C / std::sqrt(2.0 * kv * m);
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
