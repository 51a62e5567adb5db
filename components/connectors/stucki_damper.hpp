// Stucki hydraulic stabiliser (listing DFSR1V, thesis Fig. 3.5): compression
// only (v > 0: the points approach), bilinear in the relative velocity:
//   C1 v          for 0 < v < v_b (v_b = 0.0254 m/s = 1 in/s),
//   C2 v + C0     for v >= v_b,
//   0             for v <= 0 (the cut: it never pulls).
#pragma once

namespace railcar {

inline double stucki_damper_force(double c1, double c2, double c0, double breakpoint, double v) {
  if (!(v > 0.0)) return 0.0;
  if (v < breakpoint) return c1 * v;
  return c2 * v + c0;
}

}  // namespace railcar
