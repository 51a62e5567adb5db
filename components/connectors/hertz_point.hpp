// One elastic contact point's Hertz normal force and its resultant at the
// axle centre (docs/lateral.md, "Elastic normal contact"), for the elastic
// wheel law (wheel_rail_elastic.hpp), which the generated kernel compiles (so
// <cmath> only). The same few lines as core/contact's elastic_normal_forces
// (elastic_contact.cpp), which may not include a connector header (the source
// layering); wheel_rail_elastic_test.cpp checks the two against each other. Johnson, Contact Mechanics (1985), section 4.2: the approach
// of distant points grows as N^(2/3), so N = (dn / c)^(3/2), c the approach at
// 1 N from the point's own curvatures (core/contact/hertz.hpp).
#pragma once

#include <cmath>

namespace railcar {

struct HertzPointForce {
  double normal_penetration;  // dn = dv cos(theta) [m]
  double normal;              // N [N]
  double fy, fz, mx;          // at the axle centre, track frame [N, N, N m]
};

/// A normal force N [N] at a point with normal penetration dn [m], contact
/// angle theta, `arm` and `lever` as below: its resultant at the axle centre.
inline HertzPointForce point_force_resultant(double dn, double N, double theta, bool left, double arm,
                                             double lever) {
  HertzPointForce f;
  f.normal_penetration = dn;
  f.normal = N;
  f.fy = (left ? -1.0 : 1.0) * f.normal * std::sin(theta);
  f.fz = f.normal * std::cos(theta);
  f.mx = arm * f.fz - lever * f.fy;
  return f;
}

/// A point with vertical penetration dv > 0 [m] at contact angle theta (from
/// the track vertical, towards the track centre: the left wheel's push is
/// -N sin(theta) laterally, the right's +N sin(theta)), Hertz's approach at
/// 1 N `approach` [m], the point `arm` [m] lateral (Y - y) and `lever` [m]
/// vertical (Z - h) from the axle centre: Fy, Fz = N cos(theta) and the roll
/// moment Mx = arm Fz - lever Fy.
inline HertzPointForce hertz_point_force(double dv, double theta, double approach, bool left, double arm,
                                         double lever) {
  const double dn = dv * std::cos(theta), r = dn / approach;
  return point_force_resultant(dn, r * std::sqrt(r), theta, left, arm, lever);
}

}  // namespace railcar
