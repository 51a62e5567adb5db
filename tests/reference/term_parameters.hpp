// Physical parameters of the TERM car, named as in the listing's COMMON blocks
// (Appendix A, PROGRAM MAIN). Three sources are kept side by side, each with its
// own values: the numbers coded in MAIN ("listing"), Table 4 (100-ton car) and
// Table 3 (70-ton car). docs/term-listing.md tabulates where they differ.
#pragma once

#include <string>

#include "term_track.hpp"  // core/rail/listing: AxleSpacing

namespace term {

struct Parameters {
  std::string source;  // "listing", "table4" or "table3"

  // COMMON/WEIGHT/ masses [kg]
  double MW, MB, MC, MS;
  // COMMON/XLENT1/, /XLENT2/ lengths [m]
  double LW, LB, LCAR, LCEN, LS, DCEN, WCAR;
  double LCB, LCGB, LCGCAR;
  // COMMON/XMOMNT/ moments of inertia [kg m^2]
  double IW, IB, ICR, ICP, IS;
  // COMMON/PROPER/ carbody stiffness: EI [N m^2], GJR [N m^2/rad]; LRATIO = LCEN/LCAR
  double EI, GJR, LRATIO;
  // COMMON/CLEAR/ clearances [m]: sidebearer, suspension lateral/vertical (compressive, tensile)
  double CCB, CSLC, CSLT, CSVC, CSVT;
  // COMMON/SPRING/ [N/m]
  double KCB, KCENL, KCENV, KRAIL;
  // COMMON/SUSPEN/ [N/m]
  double KSUSL, KSUSV, KSUSCL, KSUSCV, KSUSFL, KSUSFV;
  // COMMON/DAMPER/ rail damping, Stucki region 1 and 2 coefficients [N s/m], intercept [N]
  double CRAIL, CSUSV1, CSUSV2, C0;
  // COMMON/COULOM/ breakaway friction forces [N]
  double FRICTL, FRICTV;
  // Literals of FUNCT: carbody bending damping (V(10), 125000.D0) and torsion
  // damping (V(12), 250000.D0 in the listing; 300 000 in eq. 3.5.4 / 3.7.6).
  double CBEND = 125000.0, CTORS = 250000.0;

  /// The geometry the track inputs (core/rail/listing/term_track.hpp) lag the axles by.
  operator AxleSpacing() const { return {LS, LCEN}; }
};

/// The values coded in PROGRAM MAIN (what TERM ran).
Parameters listing_parameters();
/// Table 4, "typical 100-ton railcar"; FUNCT literals from the thesis text.
Parameters table4_parameters();
/// Table 3, "typical 70-ton railcar"; FUNCT literals from the thesis text.
Parameters table3_parameters();
/// By name: "listing", "table4" or "table3"; throws std::invalid_argument otherwise.
Parameters parameters_by_name(const std::string& name);

/// Removes the Stucki stabilisers (CSUSV1 = CSUSV2 = C0 = 0): the Section 5.1 run.
void remove_stucki_dampers(Parameters& p);

/// Total weight carried by the eight wheel/rail contacts: carbody, 2 bolsters,
/// 4 sideframes, 4 wheelsets, times GRAV [N].
double total_weight(const Parameters& p);

}  // namespace term
