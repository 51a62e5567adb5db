// harmonic: deterministic rail inputs (docs/track-inputs.md):
//  - twist_roll: staggered low joints every rail_length (39 ft), the right
//    rail's joints half a rail behind the left's, so the crosslevel rocks;
//  - pitch_bounce: the same joints on both rails in phase;
//  - section_5_1: the thesis' Section 5.1 input exactly as the reference port's
//    term::HarmonicTrack (docs/term-listing.md, "The two reference runs").
// Heights in metres, positive up; s in metres from the start of the profile.
#pragma once

#include "railcar/rail_profile.hpp"

namespace railcar::harmonic {

enum class Case { twist_roll, pitch_bounce, section_5_1 };

/// Shape of one rail with low joints at x_n = rail_length (n + 1/2), n = 0..cycles-1,
/// x measured from the rail's start:
///   cusped:     z = A (|cos(pi x / L)| - 1) on 0 <= x <= cycles L: 0 (level, zero
///               slope) at mid-rail, a downward cusp of depth A at each joint;
///   joint_dips: z = -A (1 + cos(2 pi d / l)) / 2 for |d| < l / 2, d = x - x_n,
///               l = dip_length, 0 elsewhere (C1 continuous dips).
/// Both start and end level with zero slope, so no step enters the run.
enum class Shape { cusped, joint_dips };

struct HarmonicOptions {
  Case input = Case::twist_roll;
  Shape shape = Shape::cusped;     // twist_roll, pitch_bounce
  double amplitude = 0.0127;       // [m] A: joint depth of each rail (= the peak crosslevel
                                   //   |z_R - z_L| in twist_roll); section_5_1: AMP
  double rail_length = 11.8872;    // [m] L, joint spacing (39 ft); twist_roll, pitch_bounce
  int cycles = 10;                 // joints per rail (>= 1); twist_roll, pitch_bounce
  double lead_in = 0.0;            // [m] level track before the first rail starts (all cases)
  double ramp_length = 0.0;        // [m] amplitude rises linearly from 0 to A over this
                                   //   distance after the lead-in; 0: no ramp
  double dip_length = 2.0;         // [m] l, joint_dips only, 0 < l <= L / 2
  double period = 23.7744;         // [m] section_5_1: PERIOD of |sin(2 pi s / PERIOD)|
  double stagger = -1.0;           // [m] section_5_1: right-rail lag; < 0 means PERIOD / 4
};

class HarmonicTrack : public RailProfile {
 public:
  /// Throws std::invalid_argument naming the offending option.
  explicit HarmonicTrack(const HarmonicOptions& o);
  RailPoint at(double s) const override;
  const HarmonicOptions& options() const { return o_; }

 private:
  void rail(double x, double& z, double& dz) const;  // one rail, x from its start
  HarmonicOptions o_;
};

}  // namespace railcar::harmonic
