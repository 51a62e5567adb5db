#include "core/rail/ramp_in_rail.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace railcar {

RampInRail::RampInRail(std::unique_ptr<RailInput> inner, int channels, double speed, double ramp_in)
    : inner_(std::move(inner)), channels_(channels), speed_(speed), ramp_in_(ramp_in) {
  if (!(speed_ > 0)) throw std::invalid_argument("track ramp-in: speed must be > 0 m/s");
  if (!(ramp_in_ > 0) || !std::isfinite(ramp_in_)) throw std::invalid_argument("track ramp-in: must be a finite distance > 0 m");
}

void RampInRail::update(double t, bool first_call, double* z, double* zd) {
  inner_->update(t, first_call, z, zd);
  const double u = speed_ * t / ramp_in_;
  if (u >= 1.0) return;  // past the ramp-in: the track as it is, bit for bit
  constexpr double kPi = std::numbers::pi;
  const double w = 0.5 * (1.0 - std::cos(kPi * u));
  const double wd = (speed_ / ramp_in_) * (0.5 * kPi) * std::sin(kPi * u);
  for (int c = 0; c < channels_; ++c) {
    zd[c] = w * zd[c] + wd * z[c];
    z[c] = w * z[c];
  }
}

std::unique_ptr<RailInput> with_ramp_in(std::unique_ptr<RailInput> inner, int channels, double speed, double ramp_in) {
  if (ramp_in == 0.0) return inner;
  return std::make_unique<RampInRail>(std::move(inner), channels, speed, ramp_in);
}

}  // namespace railcar
