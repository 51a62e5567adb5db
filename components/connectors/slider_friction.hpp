// Slider Coulomb friction of Heller et al. (thesis eqs. 3.6.1-3.6.5; listing
// QFSR1V, memories XR1OLD..ZL2OLD): a stiff friction spring K_F in series with
// a slip s. The trial force K_F (d + s_old) sticks while below the breakaway
// force F_C; otherwise the slip jumps so that the force is sign(v) F_C:
//   s_new = sign(v) F_C / K_F - d     (sign(v) = +1 for v > 0, else -1).
// The force is K_F (d + s_new). The caller decides when s_new is committed
// (the listing: at every evaluation; exact numerics: once per accepted step).
#pragma once

#include <cmath>

namespace railcar {

struct SliderResult {
  double force;
  double slip;  // s_new
};

inline SliderResult slider_friction(double stiffness, double breakaway, double d, double v, double slip_old) {
  const double trial = stiffness * (d + slip_old);
  const double direction = (v > 0.0) ? 1.0 : -1.0;
  const double slip = (std::abs(trial) < breakaway) ? slip_old : ((direction * breakaway) / stiffness) - d;
  return {stiffness * (d + slip), slip};
}

}  // namespace railcar
