// Rail inputs seen by the wheel/rail contacts: 2 channels per axle (right,
// left), axles front to back (Model::axle_x). The integrator calls update() at
// the first evaluation (first_call, the listing's transport-lag pre-run) and on
// RK stages 2 and 4; stage 3 reuses stage 2's values and the next stage 1 reuses
// stage 4's, as the listing does (docs/model.md).
//
// Lateral channels (issue 25, docs/track-inputs.md "Lateral geometry"): the
// same 2 channels per axle, each rail's lateral position y [m] (positive to the
// left) and its rate yd [m/s]. Only a car with a law that reads them
// (uses_lateral_rail: the wheelset creep laws) asks for them, through
// update_with_lateral; every other car calls update() and pays nothing for them.
#pragma once

#include <exception>

namespace railcar {

/// The rails of a lane run's W lanes (core/integrator/lane_rk4.cpp), written
/// straight into the lane batch's arrays: channel c of lane l at [c * W + l].
/// y and yd are null for a car without lateral channels (update(), not
/// update_with_lateral).
struct LaneRails {
  int lanes = 0;  // W
  double *z = nullptr, *zd = nullptr, *y = nullptr, *yd = nullptr;
};

class RailInput {
 public:
  virtual ~RailInput() = default;
  /// z[c], zd[c]: rail height [m] and its rate [m/s] of channel c at time t [s].
  virtual void update(double t, bool first_call, double* z, double* zd) = 0;
  /// update(), and y[c], yd[c]: rail c's lateral position [m] and its rate
  /// [m/s], for `channels` channels. The default, a vertical-only input: y = yd = 0.
  virtual void update_with_lateral(double t, bool first_call, double* z, double* zd, double* y, double* yd,
                                   int channels) {
    update(t, first_call, z, zd);
    for (int c = 0; c < channels; ++c) y[c] = yd[c] = 0.0;
  }
  /// A run on track geometry only (Model::track_geometry; core/run/curved_track.hpp):
  /// the track's curve under each axle and the gravity terms with the curve's
  /// body forces at t (Data::track_curve, track_gravity), after update_with_lateral
  /// at the same t. Other inputs have no curve: nothing to write.
  virtual void update_curve(double /*t*/, double* /*axle_curve*/, double* /*gravity*/) {}
  /// A later update (not a first call) of every lane l of a lane run with bit
  /// l set in `active`, lane l's input being inputs[l] at time t[l], in one
  /// call, into `out` (LaneRails). Called on one of the inputs only when every
  /// active lane's input has its dynamic type (so an override may cast them to
  /// its own) and no lane has a track curve (update_curve). Each lane must get
  /// the bits its own update() or update_with_lateral() would give; a lane
  /// whose input throws gets what that update would have thrown in error[l]
  /// and its bit cleared, the other lanes go on. Returns false, having done
  /// nothing, where this input has no lane form (the default): the lane run
  /// then updates each lane on its own.
  virtual bool update_lanes(RailInput* const* /*inputs*/, const double* /*t*/, unsigned& /*active*/,
                            const LaneRails& /*out*/, std::exception_ptr* /*error*/) {
    return false;
  }
  /// True where a later update's values are a function of t alone, with no
  /// state carried from one call to the next: then two inputs built from one
  /// track at one speed give the same bits at the same t, and a caller running
  /// several copies of one case (the period map's lanes,
  /// core/studies/periodic/car_period_map.cpp) may sample one for all. The
  /// default: not known to be.
  virtual bool stateless_updates() const { return false; }
};

/// Level, fixed rails.
class FlatRail : public RailInput {
 public:
  explicit FlatRail(int channels) : channels_(channels) {}
  void update(double, bool, double* z, double* zd) override {
    for (int c = 0; c < channels_; ++c) z[c] = zd[c] = 0.0;
  }
  /// Every lane's channels 0 (the lateral ones too, as update_with_lateral's default).
  bool update_lanes(RailInput* const* inputs, const double*, unsigned& active, const LaneRails& out,
                    std::exception_ptr*) override {
    const int W = out.lanes;
    for (int l = 0; l < W; ++l) {
      if (!(active >> l & 1u)) continue;
      const int channels = static_cast<const FlatRail*>(inputs[l])->channels_;
      for (int c = 0; c < channels; ++c) {
        const int j = c * W + l;
        out.z[j] = out.zd[j] = 0.0;
        if (out.y) out.y[j] = out.yd[j] = 0.0;
      }
    }
    return true;
  }

 private:
  int channels_;
};

}  // namespace railcar
