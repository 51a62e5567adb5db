// Viscous damper along one relative coordinate: F = C v, v = du_b/dt - du_a/dt.
#pragma once

namespace railcar {

inline double viscous_damper_force(double damping, double v) { return damping * v; }

}  // namespace railcar
