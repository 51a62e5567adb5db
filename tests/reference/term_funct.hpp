// SUBROUTINE FUNCT of the TERM listing: the 56 first-order equations of motion.
// The COMMON blocks that FUNCT reads and writes are members here; names follow
// the listing so the port can be read beside Appendix A.
#pragma once

#include <array>

#include "term_constants.hpp"
#include "term_parameters.hpp"
#include "term_track.hpp"

namespace term {

/// COMMON/REMEM1/..REMEM3/: memories carried from one FUNCT call to the next.
struct Memories {
  double ZDDOT = 0, QDDOT = 0;  // V(2) and V(10) of the previous call (bounce/bending coupling)
  double XR1OLD = 0, XL1OLD = 0, XR2OLD = 0, XL2OLD = 0;  // lateral friction slips
  double ZR1OLD = 0, ZL1OLD = 0, ZR2OLD = 0, ZL2OLD = 0;  // vertical friction slips
};

/// Forces of the last call (COMMON/PRINT1/..PRINT4/ and the rest of FUNCT's
/// locals that are worth printing) [N]. Positive wheel/rail force = compression.
struct Forces {
  double FWRFR1 = 0, FWRFL1 = 0, FWRRR1 = 0, FWRRL1 = 0;  // wheel/rail, lead truck
  double FWRFR2 = 0, FWRFL2 = 0, FWRRR2 = 0, FWRRL2 = 0;  // wheel/rail, trailing truck
  double FCBR1 = 0, FCBL1 = 0, FCBR2 = 0, FCBL2 = 0;      // sidebearers
  double FCER1V = 0, FCEL1V = 0, FCER2V = 0, FCEL2V = 0;  // centreplate edges, vertical
  double FCER1L = 0, FCEL1L = 0, FCER2L = 0, FCEL2L = 0;  // centreplate, lateral
  double QFSR1L = 0, QFSL1L = 0, QFSR2L = 0, QFSL2L = 0;  // lateral friction
  double QFSR1V = 0, QFSL1V = 0, QFSR2V = 0, QFSL2V = 0;  // vertical friction

  std::array<double, 8> wheel_rail() const {
    return {FWRFR1, FWRFL1, FWRRR1, FWRRL1, FWRFR2, FWRFL2, FWRRR2, FWRRL2};
  }
  std::array<double, 4> sidebearer() const { return {FCBR1, FCBL1, FCBR2, FCBL2}; }
};

class Funct {
 public:
  /// X0 is COMMON/TIME/ X0 (0 in MAIN). The track is not owned.
  Funct(const Parameters& p, TrackInput& track, double X0 = 0.0);

  /// CALL FUNCT(X, Y, V, N, NCALL): V = dY/dt. Y and V are the listing's arrays,
  /// 0-based (Y[0] is Y(1)). NCALL is the RK stage 1..4. At X = X0 the
  /// initialisation block runs (rail pre-run, coefficients, memories zeroed).
  void operator()(double X, const double* Y, double* V, int NCALL);

  /// Evaluate with given memories and rail inputs, without touching the track
  /// (stage 1 or 3 semantics): for comparing another model's derivative on an
  /// arbitrary state. Memories are updated exactly as a FUNCT call does.
  void evaluate(const double* Y, double* V);

  Memories mem;
  RailInputs rail;
  Forces forces;

  const Parameters& parameters() const { return P; }

 private:
  void initialise_coefficients();

  Parameters P;
  TrackInput& track_;
  double X0_;
  // COMMON/COEFFS/
  double COEFF[12] = {};  // COEFF(1..11) at [1..11]
  double STIFF = 0, TWIST = 0;
};

}  // namespace term
