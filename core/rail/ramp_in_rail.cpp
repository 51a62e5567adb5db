#include "core/rail/ramp_in_rail.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <typeinfo>

namespace railcar {

RampInRail::RampInRail(std::unique_ptr<RailInput> inner, int channels, double speed, double ramp_in)
    : inner_(std::move(inner)), channels_(channels), speed_(speed), ramp_in_(ramp_in) {
  if (!(speed_ > 0)) throw std::invalid_argument("track ramp-in: speed must be > 0 m/s");
  if (!(ramp_in_ > 0) || !std::isfinite(ramp_in_)) throw std::invalid_argument("track ramp-in: must be a finite distance > 0 m");
}

namespace {
/// Rails c = 0..n-1 faded by w(u): x' = w x, xd' = w xd + x dw/dt.
void fade(double* x, double* xd, int n, double w, double wd) {
  for (int c = 0; c < n; ++c) {
    xd[c] = w * xd[c] + wd * x[c];
    x[c] = w * x[c];
  }
}
}  // namespace

bool RampInRail::weights(double t, double& w, double& wd) const {
  const double u = speed_ * t / ramp_in_;
  if (u >= 1.0) return false;  // past the ramp-in: the track as it is, bit for bit
  constexpr double kPi = std::numbers::pi;
  w = 0.5 * (1.0 - std::cos(kPi * u));
  wd = (speed_ / ramp_in_) * (0.5 * kPi) * std::sin(kPi * u);
  return true;
}

void RampInRail::update(double t, bool first_call, double* z, double* zd) {
  inner_->update(t, first_call, z, zd);
  double w, wd;
  if (weights(t, w, wd)) fade(z, zd, channels_, w, wd);
}

void RampInRail::update_with_lateral(double t, bool first_call, double* z, double* zd, double* y, double* yd,
                                     int channels) {
  inner_->update_with_lateral(t, first_call, z, zd, y, yd, channels);
  double w, wd;
  if (!weights(t, w, wd)) return;
  fade(z, zd, channels_, w, wd);
  fade(y, yd, channels, w, wd);  // the lateral rate stays V d(w y)/ds, the faded heading's
}

bool RampInRail::update_lanes(RailInput* const* inputs, const double* t, unsigned& active, const LaneRails& out,
                              std::exception_ptr* error) {
  const int W = out.lanes;
  // Every active input is a RampInRail (the caller's contract: this one's type).
  auto rail = [&](int l) -> const RampInRail& { return *static_cast<const RampInRail*>(inputs[l]); };
  lane_inner_.assign(static_cast<size_t>(W), nullptr);
  RailInput* first = nullptr;
  for (int l = 0; l < W; ++l) {
    if (!(active >> l & 1u)) continue;
    RailInput* inner = rail(l).inner_.get();
    if (!first) first = inner;
    else if (typeid(*inner) != typeid(*first)) return false;
    lane_inner_[static_cast<size_t>(l)] = inner;
  }
  if (!first) return true;
  if (!first->update_lanes(lane_inner_.data(), t, active, out, error)) return false;
  // fade() on lane l's channels, c at [c W + l].
  auto fade_lane = [W](double* x, double* xd, int l, int n, double w, double wd) {
    for (int c = 0; c < n; ++c) {
      double& v = x[static_cast<size_t>(c) * W + l];
      double& vd = xd[static_cast<size_t>(c) * W + l];
      vd = w * vd + wd * v;
      v = w * v;
    }
  };
  for (int l = 0; l < W; ++l) {
    if (!(active >> l & 1u)) continue;
    const RampInRail& r = rail(l);
    double w, wd;
    if (!r.weights(t[l], w, wd)) continue;
    fade_lane(out.z, out.zd, l, r.channels_, w, wd);
    if (out.y) fade_lane(out.y, out.yd, l, r.channels_, w, wd);
  }
  return true;
}

std::unique_ptr<RailInput> with_ramp_in(std::unique_ptr<RailInput> inner, int channels, double speed, double ramp_in) {
  if (ramp_in == 0.0) return inner;
  return std::make_unique<RampInRail>(std::move(inner), channels, speed, ramp_in);
}

}  // namespace railcar
