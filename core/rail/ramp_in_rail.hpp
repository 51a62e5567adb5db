// The track ramp-in (issue #17, docs/track-inputs.md): any rail input, built-in
// or plugin, faded in over a ramp-in distance L, so that a run starts on level
// rails and meets the track's full heights only after the car has travelled L:
//
//   z'(t) = w(u) z(t),   zd'(t) = w(u) zd(t) + z(t) dw/dt,
//   u = V t / L,  w = (1 - cos(pi u)) / 2 on [0, 1], 1 beyond,
//   dw/dt = (V / L) (pi / 2) sin(pi u).
//
// w is the same for every axle (a function of the distance travelled, not of
// the position on the track), so at t = 0 every rail is at 0: a car started at
// rest on level track (core/analysis/rest_start.hpp) starts at rest on the track
// as it is. The raised cosine has a continuous slope, so the ramp itself adds no
// jump in the rail rate. The lateral channels (alignment and gauge) fade in
// alike, so their rate stays V times the slope of the faded rail. Applied by the host (make_rail_input), never by a plugin.
#pragma once

#include <memory>
#include <vector>

#include "core/rail/rail_input.hpp"

namespace railcar {

class RampInRail : public RailInput {
 public:
  /// `channels` rail channels of `inner`, speed V > 0 [m/s], ramp-in L > 0 [m].
  RampInRail(std::unique_ptr<RailInput> inner, int channels, double speed, double ramp_in);
  void update(double t, bool first_call, double* z, double* zd) override;
  /// The lateral channels faded alike (y' = w y, yd' = w yd + y dw/dt).
  void update_with_lateral(double t, bool first_call, double* z, double* zd, double* y, double* yd,
                           int channels) override;
  /// The inner inputs' lane form (when they have one and are of one type),
  /// then each lane faded at its own time, as update() and update_with_lateral() fade it.
  bool update_lanes(RailInput* const* inputs, const double* t, unsigned& active, const LaneRails& out,
                    std::exception_ptr* error) override;

 private:
  /// w and dw/dt at t; false past the ramp-in (w = 1).
  bool weights(double t, double& w, double& wd) const;

  std::unique_ptr<RailInput> inner_;
  int channels_;
  double speed_, ramp_in_;
  std::vector<RailInput*> lane_inner_;  // update_lanes' scratch: each lane's inner input
};

/// `inner` faded in over `ramp_in` metres at `speed`; `inner` itself when ramp_in == 0.
std::unique_ptr<RailInput> with_ramp_in(std::unique_ptr<RailInput> inner, int channels, double speed, double ramp_in);

}  // namespace railcar
