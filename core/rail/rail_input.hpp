// Rail inputs seen by the wheel/rail contacts: 2 channels per axle (right,
// left), axles front to back (Model::axle_x). The integrator calls update() at
// the first evaluation (first_call, the listing's transport-lag pre-run) and on
// RK stages 2 and 4; stage 3 reuses stage 2's values and the next stage 1 reuses
// stage 4's, as the listing does (docs/model.md).
#pragma once

namespace railcar {

class RailInput {
 public:
  virtual ~RailInput() = default;
  /// z[c], zd[c]: rail height [m] and its rate [m/s] of channel c at time t [s].
  virtual void update(double t, bool first_call, double* z, double* zd) = 0;
};

/// Level, fixed rails.
class FlatRail : public RailInput {
 public:
  explicit FlatRail(int channels) : channels_(channels) {}
  void update(double, bool, double* z, double* zd) override {
    for (int c = 0; c < channels_; ++c) z[c] = zd[c] = 0.0;
  }

 private:
  int channels_;
};

}  // namespace railcar
