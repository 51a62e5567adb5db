// A rail input as a function of distance along the track: what a track-input
// generator provides. Each wheelset samples it at its own position
// s_i(t) = s_0 + V t - x_i, so the transport lag between wheelsets follows from
// the geometry, and one profile serves every wheelset. Part of the plugin ABI
// (include/railcar/plugin.hpp): a change here needs a new kAbiVersion.
#pragma once

#include <limits>

namespace railcar {

/// Vertical displacement [m] (positive up) and slope dz/ds [-] of both rails at
/// one distance. A rail's vertical velocity seen by a wheel at speed V is V * slope.
/// ABI version 4 added each rail's lateral position y [m] (positive to the
/// left, the track's y) and its slope dy/ds [-]: the alignment is the mean
/// (y_left + y_right) / 2, the gauge variation y_left - y_right (positive:
/// wider); the track centreline's heading is d(alignment)/ds. A vertical-only
/// generator leaves them 0 (docs/track-inputs.md, "Lateral geometry").
struct RailPoint {
  double left_z = 0, left_slope = 0;
  double right_z = 0, right_slope = 0;
  double left_y = 0, left_y_slope = 0;
  double right_y = 0, right_y_slope = 0;
};

/// Where RailProfile::sample_lane_rows writes (ABI version 6): one row of
/// lanes a field and axle, field f of axle i of lane l at f[i * axle_stride + l]
/// (the host passes its lane batch's own arrays). A null lateral field is
/// not wanted (a car without lateral rail channels); the four vertical ones
/// are never null. Where `rate` is given, each slope field holds
/// rate[l] * slope (that product: the host's rail rate V * dz/ds, so that
/// the host need not go over the rows again); else the slopes themselves.
struct RailRows {
  const double* rate = nullptr;
  double* left_z = nullptr;
  double* left_slope = nullptr;
  double* right_z = nullptr;
  double* right_slope = nullptr;
  double* left_y = nullptr;
  double* left_y_slope = nullptr;
  double* right_y = nullptr;
  double* right_y_slope = nullptr;
  long axle_stride = 0;
};

class RailProfile {
 public:
  virtual ~RailProfile() = default;
  /// The rails at distance s [m] from the start of the profile.
  virtual RailPoint at(double s) const = 0;
  /// The rails at n distances at once: out[i] = at(s[i]), bit for bit. The
  /// host samples every axle with one call per rail update (twice per RK4
  /// step), so a generator that overrides this saves a virtual call per axle
  /// and can share work between the axles (fra_psd). Added in ABI version 2.
  virtual void sample(const double* s, int n, RailPoint* out) const {
    for (int i = 0; i < n; ++i) out[i] = at(s[i]);
  }
  /// The rails of the lanes of a lane run (W cases stepped together, each
  /// on its own profile) in one call: lane l's profile is profiles[l] (null:
  /// the lane is skipped, its out left alone), sampled at its n distances
  /// s[l n + i] into out[l n + i], which must be
  /// profiles[l]->sample(s + l n, n, out + l n)'s values bit for bit. The
  /// host calls it on one lane's profile, and only where every non-null
  /// profiles[l] has this one's dynamic type, so an override may cast them to
  /// its own class and share work between the lanes (fra_psd: one pass over
  /// every lane's distances, the cell search done once where lanes share
  /// their distances). If it throws, the host samples each lane on its own
  /// (sample), so that only the lanes whose own sampling throws fail; a
  /// profile is const, so that repeats nothing but the work. Added in ABI
  /// version 5; the default calls each lane's sample.
  virtual void sample_lanes(const RailProfile* const* profiles, int lanes, const double* s, int n,
                            RailPoint* out) const {
    for (int l = 0; l < lanes; ++l)
      if (profiles[l]) profiles[l]->sample(s + static_cast<long>(l) * n, n, out + static_cast<long>(l) * n);
  }
  /// sample_lanes with the lanes side by side, as a lane run keeps them: the
  /// distances axle by axle, lane l's axle i at s[i lanes + l], and each
  /// field of the samples written as rows of lanes (RailRows), so that a
  /// generator may evaluate the lanes of one axle as one vector and the host
  /// needs no transpose. Each lane's values must be its sample()'s bit for
  /// bit; a lane whose profiles[l] is null is not written. The host calls it
  /// as sample_lanes (one lane's profile, every non-null one of its dynamic
  /// type) and first: returning false, having written nothing, says the
  /// generator has no such form, and the host calls sample_lanes instead (the
  /// default: false). If it throws, the host samples each lane on its own
  /// (sample), as for sample_lanes. Added in ABI version 6.
  virtual bool sample_lane_rows(const RailProfile* const* profiles, int lanes, const double* s, int n,
                                const RailRows& out) const {
    (void)profiles, (void)lanes, (void)s, (void)n, (void)out;
    return false;
  }
  /// The range of s over which the profile is defined [m]; outside it `at`
  /// may throw std::out_of_range. Generators defined everywhere keep the defaults.
  virtual double first_s() const { return -std::numeric_limits<double>::infinity(); }
  virtual double last_s() const { return std::numeric_limits<double>::infinity(); }

  /// Sampled generators only (term_random): the profile is a sequence of samples
  /// k = 1..sample_count() at s = (k - 1) sample_spacing(), and listing_sample(k)
  /// returns sample k exactly as the generator computed it, with the rails'
  /// time rates [m/s] (not slopes) in the *_slope fields. `listing` numerics use
  /// it to reproduce the listing's index pattern (core/rail/profile_rail.hpp).
  /// Generators that are not sampled keep the defaults (0 samples).
  virtual long sample_count() const { return 0; }
  virtual double sample_spacing() const { return 0.0; }
  virtual RailPoint listing_sample(long k) const {
    (void)k;
    return {};
  }
};

}  // namespace railcar
