// The track in series with one elastic contact point (docs/lateral.md, "The
// track in series"), for the elastic wheel law (wheel_rail_elastic.hpp),
// which the generated kernel compiles (so <cmath> only).
//
// The model: a massless rail on a support with a vertical and a lateral
// stiffness and damping (per wheel: the listing's KRAIL and CRAIL vertically,
// TERM's FWRFR1 = KRAIL d + CRAIL d'), the contact's Hertz spring between
// the wheel and that rail. Under a contact force N along the contact's normal
// n = (-s sin(theta), cos(theta)) (on the wheel; s the side) the rail, free
// in both directions, gives way by N (sin^2 / K_y + cos^2 / K_z) along n: the
// normal compliance lambda. The total normal approach dn of the wheel's
// surface into the undeflected rail is the Hertz approach plus the rail's
// give, dn = c N^(2/3) + lambda N (c Hertz's approach at 1 N), solved for N
// per evaluation (no state: the rail has no mass). The support's damping acts
// in parallel with the whole stack along the normal, C_n dn', C_n the
// support's normal impedance to first order in the frequency (below), so a
// massless node between a spring and a Kelvin-Voigt element, which would need
// a state of its own, is not made: the difference is of order
// (K_t + i w C_t) / k_hertz, 1-2 % below 100 Hz on the listing's values
// (the law's docs). With a rigid support (both compliances 0) the force is
// Hertz's alone, bit for bit.
#pragma once

#include <cmath>

namespace railcar {

/// The support's normal compliance and damping under a contact at angle
/// theta: lambda = sin^2 a_y + cos^2 a_z (a = 1/K, 0 for a rigid direction)
/// and C_n = (sin^2 C_y a_y^2 + cos^2 C_z a_z^2) / lambda^2, the damping of
/// the normal impedance 1 / (sin^2 / Z_y + cos^2 / Z_z), Z = K + i w C, to
/// first order in w (exactly C_z on a tread with a rigid lateral support, and
/// tau K_n when both directions share tau = C/K). A rigid support: 0, 0.
struct NormalSupport {
  double compliance;  // lambda [m/N]
  double damping;     // C_n [N s/m]
};
inline NormalSupport normal_support(double theta, double a_y, double a_z, double c_y, double c_z) {
  const double s = std::sin(theta), c = std::cos(theta), s2 = s * s, c2 = c * c;
  const double lambda = s2 * a_y + c2 * a_z;
  if (!(lambda > 0.0)) return {0.0, 0.0};
  return {lambda, (s2 * c_y * a_y * a_y + c2 * c_z * a_z * a_z) / (lambda * lambda)};
}

/// N from dn = c N^(2/3) + lambda N (dn > 0, c > 0, lambda >= 0): with x =
/// N^(1/3), f(x) = lambda x^3 + c x^2 - dn, increasing and convex for x > 0,
/// so Newton from above, x0 = min((dn/lambda)^(1/3), (dn/c)^(1/2)) (each
/// term alone bounds the root), falls monotonically to the root; it stops
/// when a step no longer lowers x (the root to rounding, so a finite
/// difference of the force is smooth). lambda = 0: Hertz, (dn/c)^(3/2), as
/// hertz_point_force computes it.
inline double series_normal_force(double dn, double c, double lambda) {
  const double r = dn / c;
  if (!(lambda > 0.0)) return r * std::sqrt(r);
  double x = std::fmin(std::cbrt(dn / lambda), std::sqrt(r));
  for (int k = 0; k < 100; ++k) {
    const double f = (lambda * x + c) * x * x - dn, df = (3.0 * lambda * x + 2.0 * c) * x;
    const double next = x - f / df;
    if (!(next < x)) break;
    x = next;
  }
  return x * x * x;
}

/// One rail per wheel (docs/lateral.md, "The track in series"): the rail's
/// vertical give u [m] under all n of a wheel's contact branches at once, the
/// rail on a vertical support of compliance a_z = 1/K_z > 0. Branch k
/// penetrates the undeflected rail by dv_k vertically (cs_k = cos(theta_k) >
/// 0, Hertz's approach at 1 N c_k, its own lateral give lam_k = sin^2(theta_k)
/// a_y: the lateral support stays per contact point); the rail pushed down by
/// u leaves it the normal approach (dv_k - u) cs_k, on which it carries N_k =
/// series_normal_force((dv_k - u) cs_k, c_k, lam_k) (0 where dv_k <= u). u is
/// the root of f(u) = u / a_z - sum_k N_k cs_k, the rail's vertical balance.
/// Each N_k is convex and nondecreasing in its approach (the inverse of the
/// concave, increasing c N^(2/3) + lam N; N = 0 below contact joins it with
/// slope 0), the approach falls linearly in u, so f is increasing and
/// concave, and f(0) = -sum N_k(dv_k cs_k) cs_k <= 0: Newton from u = 0 never
/// passes the root (a concave function lies below its tangents) and rises
/// monotonically to it; it stops when a step no longer raises u (the root to
/// rounding, as series_normal_force's). With one branch the root is that
/// of dv cs = c N^(2/3) + (lam + cs^2 a_z) N: series_normal_force with the
/// full normal compliance, to round-off.
inline double shared_rail_give(int n, const double* dv, const double* cs, const double* c, const double* lam,
                               double a_z) {
  if (n <= 0 || !(a_z > 0.0)) return 0.0;
  double u = 0.0;
  for (int it = 0; it < 100; ++it) {
    double f = u / a_z, df = 1.0 / a_z;
    for (int k = 0; k < n; ++k) {
      const double dn = (dv[k] - u) * cs[k];
      if (!(dn > 0.0)) continue;
      const double N = series_normal_force(dn, c[k], lam[k]), x = std::cbrt(N);
      f -= N * cs[k];
      df += cs[k] * cs[k] * x / (2.0 / 3.0 * c[k] + lam[k] * x);  // dN/d(dn) = 1 / ((2/3) c N^(-1/3) + lam)
    }
    const double next = u - f / df;
    if (!(next > u)) break;
    u = next;
  }
  return u;
}

/// The rate of the normal approach of a contact point: the wheel's contact
/// point moves against its rail at (v_y, v_z) (track frame, y to the left, z
/// up), the normal on the wheel is (-s sin(theta), cos(theta)), so dn' =
/// s sin(theta) v_y - cos(theta) v_z. The point's velocity from the
/// wheelset's: v_y = y_w' - (Z - h) phi' and v_z = z' - z_rail' + (Y - y)
/// phi' (a rigid wheel rolling about its axle: the same rates as the lateral
/// creepage's). By the envelope theorem this is the time derivative of the
/// penetration at the contact (the contact moves along the surfaces, which
/// changes the gap only to second order).
inline double normal_approach_rate(double side, double theta, double vy, double vz) {
  return side * std::sin(theta) * vy - std::cos(theta) * vz;
}

}  // namespace railcar
