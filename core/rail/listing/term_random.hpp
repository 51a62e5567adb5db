// The listing's random-number routines and the rail shape filter of R. H. Fries
// (SUBROUTINES RAN, GAUSS and RAILF1/RAILR1/RAILF2/RAILR2 of Appendix A).
#pragma once

#include <optional>

namespace term {

/// SUBROUTINE RAN: SEED <- frac((pi + SEED)^5); returns the new SEED.
/// The power is formed by square and multiply (T2 = T*T, T4 = T2*T2, XX = T4*T)
/// as FORTRAN expands **5; any other order gives another sequence within a few calls.
double ran(double& seed);

/// SUBROUTINE GAUSS(SEED, NPTS, V): each value is the sum of 12 RAN values,
/// added in order, minus 6 (mean 0, standard deviation 1).
void gauss(double& seed, int npts, double* v);

/// Outputs of one RAIL call (argument names of the listing).
struct RailSample {
  double YL = 0, YR = 0;      // left/right rail vertical displacement [m]
  double YLD = 0, YRD = 0;    // their time derivatives [m/s]
  double YLDD = 0, YRDD = 0;  // their second derivatives [m/s^2]
};

/// SUBROUTINE RAILF1, transcribed once (same expressions, same REAL*4
/// literals, same order; see docs/term-listing.md): the reference port, the
/// built-in listing rail and the term_random plugin (which links this library)
/// all run this one class, so that their outputs agree bit for bit.
class ShapeFilter {
 public:
  /// Fixes V [m/s], ITRACK (4, 5, 6), DT [s], A [m], AMP [m], WLENG [m] and
  /// computes P and Q (the listing's initialisation block). Throws
  /// std::invalid_argument for another ITRACK (the listing STOPs).
  ShapeFilter(double V, int ITRACK, double DT, double A, double AMP, double WLENG);
  /// One call: advances the state with two Gaussian numbers drawn from SEED.
  RailSample call(double& SEED);
  /// The same call with its two Gaussian numbers RN given (call draws them
  /// with gauss(SEED, 2, RN), then does exactly this): for numbers drawn before.
  RailSample call_with(const double* RN);
  double P11 = 0, P12 = 0, P22 = 0, Q11 = 0, Q21 = 0;  // vertical-profile filter (X1, X2)

 private:
  int NCALL_ = 0;
  double OMEGC = 0, OMEGR = 0, OMEGS = 0, OMEGD = 0, C1 = 0, C2 = 0;
  double P33 = 0, P34 = 0, P35 = 0, P44 = 0, P45 = 0, P55 = 0;
  double Q32 = 0, Q42 = 0, Q52 = 0;
  double X1 = 0, X2 = 0, X3 = 0, X4 = 0, X5 = 0;
  double A_ = 0, AMP_ = 0, DT_ = 0;
};

/// One copy of SUBROUTINE RAILF1 (the four copies are identical routines, each
/// with its own SAVEd state and its own SEED). Vertical profile X1 (states X1, X2)
/// and crosslevel angle X3 (states X3..X5) of White et al. (1978), eqs. 2-4 and 2-5,
/// as a discrete shape filter X(T+DT) = P X(T) + Q U(T), plus a discrete
/// crosslevel sine of amplitude AMP and wavelength WLENG: the listing's calling
/// convention over ShapeFilter above. The FORTRAN cross-check
/// (tests/reference/fortran) holds it to the listing.
class RailShapeFilter {
 public:
  /// The first call (NCALL = -1 in the listing) fixes V, ITRACK, DT, A, AMP and
  /// WLENG; later calls must pass the same values (the listing ignores them).
  /// Throws std::invalid_argument for ITRACK other than 4, 5, 6 (the listing STOPs).
  RailSample call(double V, int ITRACK, double DT, double A, double AMP, double WLENG, double& SEED);
  /// The same call with its two Gaussian numbers RN given (ShapeFilter::call_with).
  RailSample call_with(double V, int ITRACK, double DT, double A, double AMP, double WLENG, const double* RN);

  int calls() const { return calls_; }

  /// Steady-state variance of X1 (vertical profile) of this discrete filter,
  /// computed from its own P and Q (Lyapunov recursion); valid after the first call.
  double vertical_variance() const;

  // Filter coefficients, exposed for tests.
  double P11 = 0, P12 = 0, P22 = 0, Q11 = 0, Q21 = 0;

 private:
  std::optional<ShapeFilter> filter_;
  int calls_ = 0;
};

}  // namespace term
