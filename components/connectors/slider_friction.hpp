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

/// How a slider's memory evolves (choice `memory`): as the numerics says
/// (listing: overwritten at every evaluation; exact: once per accepted step), or
/// integrated with the state by the integrator (integrated_slider_friction).
enum class SliderMemory : int { numerics = 0, integrated = 1 };

struct SliderRate {
  double force;
  double slip_rate;  // ds/dt
};

/// Integrated memory (corrected physics, docs/model.md): the stuck position
/// x_s = -s is a state. The friction spring's force K_F (d + s) is bounded by
/// the breakaway force; while it is at the bound and the motion loads it further
/// (v (d + s) > 0) the wedge slides and x_s follows x, ds/dt = -v, so the force
/// stays at F_C; otherwise it sticks, ds/dt = 0. The force is clamped to
/// [-F_C, F_C] so that a stage that overshoots the bound never exceeds it.
/// Rate-independent (elastoplastic) friction: the memory is a function of the
/// trajectory, not of how often the law is called.
inline SliderRate integrated_slider_friction(double stiffness, double breakaway, double d, double v, double slip) {
  const double trial = stiffness * (d + slip);
  const bool sliding = !(std::abs(trial) < breakaway) && (v * trial > 0.0);
  const double force = trial > breakaway ? breakaway : (trial < -breakaway ? -breakaway : trial);
  return {force, sliding ? -v : 0.0};
}

inline SliderResult slider_friction(double stiffness, double breakaway, double d, double v, double slip_old) {
  const double trial = stiffness * (d + slip_old);
  const double direction = (v > 0.0) ? 1.0 : -1.0;
  const double slip = (std::abs(trial) < breakaway) ? slip_old : ((direction * breakaway) / stiffness) - d;
  return {stiffness * (d + slip), slip};
}

}  // namespace railcar
