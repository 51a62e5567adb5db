// Constant-contact sidebearer: a preloaded elastic pad (elastomer or spring
// cartridge) between carbody and bolster that stays in contact in normal
// running, in place of the listing's gapped sidebearer (FCBR1, eq. 3.4.19).
// d = u_bolster - u_carbody (approach, as for the sidebearer). The pad pushes
// preload + K d (preload: its force with both bodies at their nominal
// positions, d = 0) plus its damping C v, while compressed; it lifts off when
// the elastic force reaches zero (d = -preload/K), and its damper never pulls
// (Modelica ElastoGap): the force is never negative.
#pragma once

namespace railcar {

inline double constant_contact_sidebearer_force(double stiffness, double preload, double damping, double d,
                                                double v) {
  const double elastic = preload + stiffness * d;
  if (!(elastic > 0.0)) return 0.0;
  const double f = elastic + damping * v;
  return f > 0.0 ? f : 0.0;
}

}  // namespace railcar
