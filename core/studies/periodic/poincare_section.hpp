// What a forced system's motion is where it has no period-one response: its
// Poincare section (the state sampled once per forcing period, by the
// system's own advance) after a long settle, classified by the distances
// d_k = max_n |x_{n+k} - x_n| (the engine's scaled max norm, shooting.hpp's
// scaled_distance) over the last `window` section points, k = 1..max_order:
// period k where d_k falls below the tolerance at some k (the smallest such k
// is the period, in forcing periods); otherwise quasi-periodic or chaotic by
// the largest Lyapunov exponent of the section map, estimated from two nearby
// starts (Benettin et al. 1980, "Lyapunov characteristic exponents for smooth
// dynamical systems ...", Meccanica 15, 9-20: the second start renormalised to
// the same small distance after every period, the logarithms of the growth
// averaged). Nayfeh and Balachandran (1995), Applied Nonlinear Dynamics,
// Wiley, ch. 7 (Poincare sections, the classification by them) and ch. 8
// (Lyapunov exponents). docs/periodic.md, "Where the motion is not period one".
#pragma once

#include <string>
#include <vector>

#include "core/studies/periodic/periodic_system.hpp"

namespace railcar::periodic {

struct SectionOptions {
  int settle_periods = 200;  // time integration before the first section point
  int window = 16;           // the d_k are maxima over this many last section points
  int max_order = 8;         // periods k = 1..max_order are looked for
  /// d_k below this (of the scales) is "repeats": the shooting's tolerance
  /// (2e-3 on the car: its period map is rough below about 1e-3 of the scales,
  /// docs/periodic.md), so that period k here is what `--periods k` shooting
  /// could converge to.
  double tolerance = 2e-3;
  /// The Lyapunov estimate: the second start's distance [of the scales, max
  /// norm], renormalised to it after every period, over this many periods
  /// (0: no estimate). The car's is 1e-2 (the shooting's difference step: ten
  /// times the map's roughness floor, far below the motion's millimetres).
  double lyapunov_size = 1e-2;
  int lyapunov_periods = 64;
};

struct SectionComponent {
  int index = 0;
  std::string name;      // PeriodicSystem::component_name
  double change = 0;     // max_n |x_{n+1,i} - x_{n,i}| / s_i over the window: how much it fails to repeat
};

struct MotionClass {
  bool integrated = false;       // false: an integration failed (reason)
  std::string reason;
  std::vector<double> distance;  // distance[k - 1] = d_k, k = 1..max_order
  /// d_k over the components outside PeriodicSystem::lateral_components() alone
  /// (vertical, roll, pitch, memories: empty where the system names no lateral
  /// ones), and over the lateral ones alone: whether only the lateral part wanders.
  std::vector<double> distance_rest, distance_lateral;
  int rest_order = 0;            // the smallest k with distance_rest[k - 1] < tolerance; 0: none (or no lateral ones named)
  int order = 0;                 // the period in forcing periods (the smallest k with d_k < tolerance); 0: none
  /// "period-k"; else by the Lyapunov estimate "chaotic" (above the bound),
  /// "quasi-periodic" (within it) or "contracting" (below -bound: not yet
  /// settled onto a response the window saw repeat); "not periodic" without
  /// an estimate; "failed" when an integration failed.
  std::string kind;
  /// The largest Lyapunov exponent of the section map, per forcing period
  /// (ln of the mean growth of a small separation a period); NaN if not estimated.
  double lyapunov = 0;
  /// The bound it is judged against: a separation on a torus grows at most
  /// polynomially (the shear along it), so over N periods by at most N^3 (a
  /// generous power): chaotic where lyapunov > 3 ln(N) / N, quasi-periodic otherwise.
  double lyapunov_bound = 0;
  double spread = 0;             // max_i (max - min of x_i over the window) / s_i: the section's extent
  std::vector<SectionComponent> carriers;  // the components that do not repeat, largest first (up to 5)
  std::vector<double> last;      // the last section point (a settled state to shoot from)
};

/// The motion at parameter p from x: o.settle_periods, then o.window +
/// o.max_order section points, classified; then (not period k, and
/// o.lyapunov_periods > 0) the Lyapunov estimate from the last section point.
MotionClass classify_motion(PeriodicSystem& sys, double p, std::vector<double> x, const SectionOptions& o = {});

/// "period-2", "quasi-periodic", ... with the evidence in one line (for consoles).
std::string describe(const MotionClass& c);

}  // namespace railcar::periodic
