// Linear spring along one relative coordinate: F = K d.
// d = u_b - u_a (displacement of point b minus point a along the axis); the
// force acts +F on body a and -F on body b. Listing: FSR1V = KSUSV*DBSR1V,
// FSR1L = KSUSL*DBSR1L (eqs. 3.4.1-3.4.4).
#pragma once

namespace railcar {

inline double linear_spring_force(double stiffness, double d) { return stiffness * d; }

}  // namespace railcar
