// term_random: the listing's random track (SUBROUTINE RAILF1 of Appendix A, the
// shape filter of R. H. Fries after White et al. 1978, eqs. 2-4 and 2-5) as a
// rail profile of distance (docs/track-inputs.md).
//
// One filter is run once, at sample interval DT for speed V; its k-th output
// (k = 1, 2, ..., the listing's NCALL) is the rail at s = (k - 1) ds, ds = V DT.
// The listing's four copies (RAILF1, RAILR1, RAILF2, RAILR2) share the seed, so
// they are this one sequence seen with four index offsets: after the first FUNCT
// call F1 holds sample NUM1, R1 NUM2, F2 NUM3, R2 1, and every RK stage 2 and 4
// advances each by one (tests/plugins/term_random_test.cpp checks this against
// the reference port bit for bit).
#pragma once

#include <vector>

#include "railcar/rail_profile.hpp"

namespace railcar::term_random {

/// Outputs of one RAIL call, listing names: displacements [m], their time
/// derivatives [m/s] and second derivatives [m/s^2].
struct RailSample {
  double YL = 0, YR = 0, YLD = 0, YRD = 0, YLDD = 0, YRDD = 0;
};

/// SUBROUTINE RAILF1, transcribed from the listing like term::RailShapeFilter
/// (same expressions, same REAL*4 literals, same order; see docs/term-listing.md),
/// so that its outputs equal the reference port's bit for bit.
class ShapeFilter {
 public:
  /// Fixes V [m/s], ITRACK (4, 5, 6), DT [s], A [m], AMP [m], WLENG [m] and
  /// computes P and Q (the listing's initialisation block).
  ShapeFilter(double V, int ITRACK, double DT, double A, double AMP, double WLENG);
  /// One call: advances the state with two Gaussian numbers drawn from SEED.
  RailSample call(double& SEED);
  double P11 = 0, P12 = 0, P22 = 0, Q11 = 0, Q21 = 0;  // vertical-profile filter (X1, X2)

 private:
  int NCALL_ = 0;
  double OMEGC = 0, OMEGR = 0, OMEGS = 0, OMEGD = 0, C1 = 0, C2 = 0;
  double P33 = 0, P34 = 0, P35 = 0, P44 = 0, P45 = 0, P55 = 0;
  double Q32 = 0, Q42 = 0, Q52 = 0;
  double X1 = 0, X2 = 0, X3 = 0, X4 = 0, X5 = 0;
  double A_ = 0, AMP_ = 0, DT_ = 0;
};

struct TermRandomOptions {
  int track_class = 4;             // ITRACK: 4, 5 or 6
  double seed = .08786786;         // SEED, in (1e-9, .999999999) (listing: SEEDF1 = .08786786D0)
  double semi_gauge = .77;         // A [m] (FUNCT passes .77D0)
  double sine_amplitude = 0.0;     // AMP [m], discrete crosslevel sine (FUNCT passes 0.D0)
  double sine_wavelength = 11.89;  // WLENG [m]; 0: no sine (FUNCT passes 11.89D0)
  double speed = 7.0;              // V [m/s], > 0 (the run's speed VEL)
  double sample_interval = 5e-5;   // DT [s], > 0 (the listing's H / 2)
  double length = 100.0;           // [m] profile length to precompute, > 0
};

class TermRandomTrack : public RailProfile {
 public:
  /// Validates the options (std::invalid_argument naming the option) and runs the
  /// filter floor(length / ds) + 2 times, so that last_s() >= length.
  explicit TermRandomTrack(const TermRandomOptions& o);

  /// Cubic Hermite interpolation between samples, using the listing's own
  /// derivatives YLD / V, YRD / V as the node slopes (they are the exact
  /// derivatives of the filter's continuous zero-order-hold trajectory).
  /// Throws std::out_of_range outside [0, last_s()].
  RailPoint at(double s) const override;
  double first_s() const override { return 0.0; }
  double last_s() const override { return static_cast<double>(n_ - 1) * ds_; }

  /// The listing's k-th RAIL output (k = NCALL, 1-based), exactly (YL, YR, YLD,
  /// YRD; the second derivatives are not kept and are returned as 0).
  /// Throws std::out_of_range for k outside [1, samples()].
  RailSample sample(long k) const;
  long samples() const { return static_cast<long>(n_); }
  double sample_spacing() const override { return ds_; }  // ds = V DT [m]
  /// RailProfile's sampled interface: samples() and sample(k) with YLD, YRD
  /// in the *_slope fields (they are time rates [m/s]).
  long sample_count() const override { return samples(); }
  RailPoint listing_sample(long k) const override {
    const RailSample r = sample(k);
    return {r.YL, r.YLD, r.YR, r.YRD};
  }
  const ShapeFilter& filter() const { return filter_; }
  const TermRandomOptions& options() const { return o_; }

 private:
  TermRandomOptions o_;
  double ds_ = 0;
  std::size_t n_ = 0;
  ShapeFilter filter_;
  std::vector<double> yl_, yr_, yld_, yrd_;  // per sample, k - 1 = index
};

}  // namespace railcar::term_random
