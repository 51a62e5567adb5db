// Diagnostic of the rigid contact table at flange contact (issue #25/#28):
// the wheelset's two-contact curve traced by ROLL, with a brute-force search
// independent of core/contact's (dense polylines of the same splines, every
// 2 um; no sampling-and-refinement, no regula falsi), beside the table
// (tabulate_contact, 0.01 mm rows) at the same y.
//   railcar_flange_fold_probe WHEEL.csv RAIL.csv ROLL_FROM ROLL_TO ROLL_STEP   (mrad)
// Placement as `railcar contact`'s defaults: 56.5 in gauge, 53 in back to back,
// 36 in wheel, 1:40 cant.
//
// At a fixed roll the left least vertical distance less the right one falls
// with y (its derivative is -(tan theta_L + tan theta_R), both contact angles
// leaning towards the track centre), so y(roll) is single-valued and found by
// bisection. Along that curve the rise is continuous; y is not monotone where
// the left contact angle theta_L (track frame) exceeds the angle at which
// b_L + b_R = r_L tan theta_L + r_R tan theta_R (b: lateral lever of each
// contact from the axle centre, r: its rolling radius). There the table in y,
// which follows the lower branch from y = 0, has no continuous continuation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/contact/contact_geometry.hpp"
#include "core/contact/profile.hpp"
#include "core/contact/profile_curve.hpp"

using namespace railcar::contact;

namespace {

struct Brute {
  const ProfileCurve& wheel;
  const ProfileCurve& rail;
  ContactSetup setup;
  std::vector<double> Y, Z, S;  // the wheel's polyline in the track frame (reused)

  /// The left wheel's least vertical distance to its rail at (y, roll), and the wheel's s there.
  double gap(double y, double roll, double* s_at = nullptr) {
    constexpr double ds = 2e-6;  // [m]
    const double cr = std::cos(roll), sr = std::sin(roll);
    Y.clear(), Z.clear(), S.clear();
    for (double s = wheel.first(); s <= wheel.last(); s += ds) {
      const double w = setup.tape_line_half_distance + s, v = wheel.height(s) - setup.nominal_radius;
      Y.push_back(y + w * cr - v * sr), Z.push_back(w * sr + v * cr), S.push_back(s);
    }
    for (size_t i = 1; i < Y.size(); ++i)
      if (!(Y[i] > Y[i - 1])) {
        std::fprintf(stderr, "the wheel's track-frame Y is not increasing at s = %g m\n", S[i]);
        std::exit(1);
      }
    const double cc = std::cos(setup.rail_cant), sc = std::sin(setup.rail_cant);
    double best = 1e9;
    for (double sg = rail.first(); sg <= rail.last(); sg += ds) {
      const double zr = rail.height(sg), Yr = setup.rail_half_distance + sg * cc - zr * sc, Zr = sg * sc + zr * cc;
      if (Yr < Y.front() || Yr >= Y.back()) continue;
      const size_t k = static_cast<size_t>(std::upper_bound(Y.begin(), Y.end(), Yr) - Y.begin());
      const double t = (Yr - Y[k - 1]) / (Y[k] - Y[k - 1]);
      const double g = Z[k - 1] + t * (Z[k] - Z[k - 1]) - Zr;
      if (g < best) {
        best = g;
        if (s_at) *s_at = S[k - 1];
      }
    }
    return best;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s WHEEL.csv RAIL.csv ROLL_FROM ROLL_TO ROLL_STEP (mrad)\n", argv[0]);
    return 2;
  }
  try {
    const Profile wp = read_profile(argv[1]), rp = read_profile(argv[2]);
    const ContactSetup setup = placement_from_gauge(wp, rp, 1.4351, 1.3462, 0.0159, 0.4572, std::atan(1.0 / 40));
    const ProfileCurve w(wp), r(rp);
    Brute b{w, r, setup, {}, {}, {}};
    const double h0 = -b.gap(0.0, 0.0);  // the centred wheelset (roll 0 by symmetry)
    const ContactTable table = tabulate_contact(wp, rp, setup, {0.012, 1e-5});
    double v[3];
    for (int i = 0; i < 3; ++i) {
      char* end = nullptr;
      v[i] = std::strtod(argv[3 + i], &end);
      if (end == argv[3 + i] || *end != '\0' || !std::isfinite(v[i])) {
        std::fprintf(stderr, "argument %d: expected a number of mrad, got '%s'\n", 3 + i, argv[3 + i]);
        return 2;
      }
    }
    const double from = v[0] * 1e-3, to = v[1] * 1e-3, step = v[2] * 1e-3;
    if (!(step > 0.0) || !(to >= from) || (to - from) / step > 1e4) {
      std::fprintf(stderr, "need ROLL_FROM <= ROLL_TO, ROLL_STEP > 0 and at most 10000 steps\n");
      return 2;
    }
    std::printf("roll[mrad] y[mm] rise[mm] left_wheel_s[mm] left_angle_axle[deg] | table at y: roll[mrad] rise[mm]\n");
    for (int k = 0; from + k * step <= to + 1e-12; ++k) {
      const double roll = from + k * step;
      double lo = 0.0, hi = 0.012;
      for (int i = 0; i < 34; ++i) {  // 12 mm / 2^34: below 1e-12 m
        const double m = 0.5 * (lo + hi);
        (b.gap(m, roll) - b.gap(-m, -roll) > 0.0 ? lo : hi) = m;
      }
      const double y = 0.5 * (lo + hi);
      double s = 0;
      const double gl = b.gap(y, roll, &s), gr = b.gap(-y, -roll);
      const ContactState t = table.at(y);
      std::printf("%.3f %.4f %.4f %.2f %.2f | %.3f %.4f\n", roll * 1e3, y * 1e3, (-std::min(gl, gr) - h0) * 1e3,
                  s * 1e3, std::atan(w.slope(s)) * 57.29577951308232, t.roll * 1e3, t.rise * 1e3);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
