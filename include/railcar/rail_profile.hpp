// A rail input as a function of distance along the track: what a track-input
// generator provides. Each wheelset samples it at its own position
// s_i(t) = s_0 + V t - x_i, so the transport lag between wheelsets follows from
// the geometry, and one profile serves every wheelset.
#pragma once

#include <limits>

namespace railcar {

/// Vertical displacement [m] (positive up) and slope dz/ds [-] of both rails at
/// one distance. A rail's vertical velocity seen by a wheel at speed V is V * slope.
struct RailPoint {
  double left_z = 0, left_slope = 0;
  double right_z = 0, right_slope = 0;
};

class RailProfile {
 public:
  virtual ~RailProfile() = default;
  /// The rails at distance s [m] from the start of the profile.
  virtual RailPoint at(double s) const = 0;
  /// The range of s over which the profile is defined [m]; outside it `at`
  /// may throw std::out_of_range. Generators defined everywhere keep the defaults.
  virtual double first_s() const { return -std::numeric_limits<double>::infinity(); }
  virtual double last_s() const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace railcar
