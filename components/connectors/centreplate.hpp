// Centreplate edge (listing FCER1V/FCER1L, eqs. 3.4.13-3.4.18): a vertical
// compression-only spring K_V (the bowl may lift) and a lateral spring K_L
// that acts only while its vertical partner is in contact (listing:
// IF(FCER1V .GT. 0) FCER1L = KCENL*DCER1L).
#pragma once

namespace railcar {

struct CentreplateForces {
  double vertical;
  double lateral;
};

inline CentreplateForces centreplate_forces(double vertical_stiffness, double lateral_stiffness, double d_vertical,
                                            double d_lateral) {
  const double fv = (d_vertical > 0.0) ? vertical_stiffness * d_vertical : 0.0;
  const double fl = (fv > 0.0) ? lateral_stiffness * d_lateral : 0.0;
  return {fv, fl};
}

}  // namespace railcar
