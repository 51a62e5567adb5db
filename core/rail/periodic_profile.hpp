// One period of a track, repeated without end (a jointed track of any length,
// issue #27): the rails at distance s are the inner profile's at
//
//   origin + ((s - origin) mod period)   in [origin, origin + period),
//
// so a profile that is periodic over one window (the harmonic generator's
// joints between its lead-in and its last rail, core/studies/periodic_track.hpp)
// is defined for every s, and a stepped speed sweep or a shooting method can
// run as long as it needs on exactly the same input period after period.
#pragma once

#include <memory>

#include "railcar/rail_profile.hpp"

namespace railcar {

class PeriodicProfile : public RailProfile {
 public:
  /// `inner` must be defined on [origin, origin + period] and take the same
  /// values at both ends (the caller's promise: it is not checked here).
  /// Throws std::invalid_argument for a period that is not finite and > 0.
  PeriodicProfile(std::shared_ptr<const RailProfile> inner, double origin_m, double period_m);
  RailPoint at(double s) const override;
  double period() const { return period_; }
  double origin() const { return origin_; }
  /// The distance within the window of s: origin + ((s - origin) mod period).
  double folded(double s) const;

 private:
  std::shared_ptr<const RailProfile> inner_;
  double origin_, period_;
};

}  // namespace railcar
