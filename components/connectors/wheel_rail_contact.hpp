// Wheel/rail vertical contact (listing FWRFR1.., eq. 3.4.25): a spring and a
// damper against the rail input while the wheel presses on it (d > 0), nothing
// once it lifts. d = z_rail - z_wheel (compression), v its rate. As in the
// listing, K d + C v may be negative while d > 0 (the damper may pull).
#pragma once

namespace railcar {

inline double wheel_rail_contact_force(double stiffness, double damping, double d, double v) {
  return (d > 0.0) ? stiffness * d + damping * v : 0.0;
}

}  // namespace railcar
