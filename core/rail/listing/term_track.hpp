// Rail inputs of the TERM port: what FUNCT reads from COMMON/TRUK1D/.. /TRUK2V/.
// The listing computes them with four copies of the RAIL shape filter, one per
// wheelset, called at the first FUNCT call (the transport-lag pre-run) and on
// RK stages 2 and 4. Other inputs (harmonic, flat) are offered through the same
// interface so that the port's numerics are unchanged.
#pragma once

#include <array>
#include <memory>

#include "term_random.hpp"

namespace term {

/// The car geometry the listing's track inputs need (MAIN's transport lags):
/// LS, the axle spacing in a truck, and LCEN, the truck centre spacing [m].
/// term::Parameters (tests/reference) converts to it.
struct AxleSpacing {
  double LS = 0, LCEN = 0;
};

/// Rail displacements [m] and velocities [m/s] at the eight wheels, listing names.
/// Wheelsets: F1 lead truck front, R1 lead truck rear, F2 trailing truck front,
/// R2 trailing truck rear; R/L right/left rail.
struct RailInputs {
  double ZRFR1 = 0, ZRFL1 = 0, ZRRR1 = 0, ZRRL1 = 0;
  double ZRFR2 = 0, ZRFL2 = 0, ZRRR2 = 0, ZRRL2 = 0;
  double ZRFR1D = 0, ZRFL1D = 0, ZRRR1D = 0, ZRRL1D = 0;
  double ZRFR2D = 0, ZRFL2D = 0, ZRRR2D = 0, ZRRL2D = 0;
};

class TrackInput {
 public:
  virtual ~TrackInput() = default;
  /// Called by FUNCT at its first call (X = X0) and on stages NCALL = 2 and 4;
  /// X is the stage time [s]. Stage 3 reuses stage 2's values and the next
  /// stage 1 reuses stage 4's, as in the listing.
  virtual void update(double X, bool first_call, RailInputs& r) = 0;
};

/// The listing's random track: RAILF1, RAILR1, RAILF2, RAILR2 with the same seed,
/// advanced by DT = H/2 per call. At the first call RAILF1 runs NUM1 = INT(TLAG1/DT)
/// times (TLAG1 = (LS+LCEN)/VEL), RAILR1 NUM2 = INT(LCEN/VEL/DT), RAILF2
/// NUM3 = INT(LS/VEL/DT) and RAILR2 once: one track, seen by each wheelset with
/// its transport lag.
struct RandomTrackOptions {
  int track_class = 4;            // ITRACK: 4, 5 or 6
  double seed = .08786786;        // SEEDF1 = SEEDR1 = SEEDF2 = SEEDR2
  double semi_gauge = .77;        // A: FUNCT passes .77D0
  double sine_amplitude = 0.0;    // AMP: FUNCT passes 0.D0
  double sine_wavelength = 11.89; // WLENG: FUNCT passes 11.89D0
};

class ListingRandomTrack : public TrackInput {
 public:
  ListingRandomTrack(const AxleSpacing& p, double VEL, double H, RandomTrackOptions o = {});
  void update(double X, bool first_call, RailInputs& r) override;
  int NUM1() const { return NUM1_; }
  int NUM2() const { return NUM2_; }
  int NUM3() const { return NUM3_; }

 private:
  void call(RailShapeFilter& f, double& seed, double& zl, double& zr, double& zld, double& zrd);
  double VEL_, DT_;
  RandomTrackOptions o_;
  int NUM1_, NUM2_, NUM3_;
  double SEEDF1, SEEDR1, SEEDF2, SEEDR2;
  RailShapeFilter RAILF1, RAILR1, RAILF2, RAILR2;
};

/// The Section 5.1 comparison input (Table 6): a rectified sine
///   z(s) = -AMP * |sin(2 pi s / PERIOD)|   for s >= 0,   z = 0 before,
/// on the left rail; the right rail is the same profile shifted by a half cycle
/// of the rectified wave (PERIOD/4, i.e. half a 39-ft rail for PERIOD = 78 ft),
/// so the rails dip alternately and excite roll. s is the distance travelled by
/// the wheelset past the start of the profile: s = VEL*t - x, with x = 0, LS,
/// LCEN, LCEN+LS for F1, R1, F2, R2. At t = 0 every wheel stands on level rail
/// (the left rail starts at a zero of the profile, the right one a quarter period
/// later), so the run starts without a step. `stagger` overrides PERIOD/4.
struct HarmonicTrackOptions {
  double amplitude = 0.0127;  // [m]
  double period = 23.7744;    // [m]
  double stagger = -1.0;      // right-rail lag [m]; < 0 means PERIOD/4
};

class HarmonicTrack : public TrackInput {
 public:
  HarmonicTrack(const AxleSpacing& p, double VEL, HarmonicTrackOptions o);
  void update(double X, bool first_call, RailInputs& r) override;
  /// Profile and its slope at distance s (left rail).
  void profile(double s, double& z, double& dzds) const;

 private:
  double VEL_, x_[4];
  HarmonicTrackOptions o_;
};

/// Level track: all rail inputs zero.
class FlatTrack : public TrackInput {
 public:
  void update(double, bool, RailInputs& r) override { r = RailInputs{}; }
};

/// Swaps the left and right rails of another input (for the mirror-symmetry check).
class MirroredTrack : public TrackInput {
 public:
  explicit MirroredTrack(std::unique_ptr<TrackInput> inner) : inner_(std::move(inner)) {}
  void update(double X, bool first_call, RailInputs& r) override;

 private:
  std::unique_ptr<TrackInput> inner_;
};

}  // namespace term
