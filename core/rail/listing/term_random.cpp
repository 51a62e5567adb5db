#include "term_random.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace term {

double ran(double& seed) {
  // SUBROUTINE RAN: PI = DACOS(-1.D0); XX = (PI+SEED)**5; SEED = XX - DINT(XX)
  const double PI = std::acos(-1.0);
  const double T = PI + seed;
  const double T2 = T * T;
  const double T4 = T2 * T2;
  const double XX = T4 * T;
  seed = XX - std::trunc(XX);
  return seed;
}

void gauss(double& seed, int npts, double* v) {
  // SUBROUTINE GAUSS: DATA AM/0./S/1./ ; V(J) = (A-6.)*S+AM
  const double AM = 0.0, S = 1.0;
  for (int j = 0; j < npts; ++j) {
    double A = 0.0;
    for (int i = 0; i < 12; ++i) A = A + ran(seed);
    v[j] = (A - 6.0) * S + AM;
  }
}

namespace {
// A literal written without a D exponent is REAL*4 in the listing.
constexpr double r4(float x) { return static_cast<double>(x); }
}  // namespace

ShapeFilter::ShapeFilter(double V, int ITRACK, double DT, double A, double AMP, double WLENG) {
  using std::exp;
  const double TWOPI = r4(2.0f * std::acos(-1.0f));
  const double BOMEGC = r4(0.8246f);
  const double BOMEGR = r4(0.02061f);
  double BOMEGS = 0, AV = 0;
  if (ITRACK == 4) {
    BOMEGS = r4(1.13f);
    AV = r4(2.39E-5f);
  } else if (ITRACK == 5) {
    BOMEGS = r4(0.821f);
    AV = r4(9.35E-6f);
  } else if (ITRACK == 6) {
    BOMEGS = r4(0.438f);
    AV = r4(1.5E-6f);
  } else {
    throw std::invalid_argument("ITRACK = " + std::to_string(ITRACK) + " NOT ALLOWED (track class 4, 5 or 6)");
  }
  C1 = std::sqrt(TWOPI * AV * V) / std::sqrt(DT * r4(2.f));
  C2 = std::sqrt(TWOPI * AV * V) / (A * std::sqrt(DT * r4(2.f)));
  OMEGC = V * BOMEGC;
  OMEGR = V * BOMEGR;
  OMEGS = V * BOMEGS;
  OMEGD = (WLENG != r4(0.f)) ? V * TWOPI / WLENG : r4(0.f);

  P11 = exp(-OMEGR * DT);
  P12 = (exp(-OMEGR * DT) - exp(-OMEGC * DT)) / (OMEGC - OMEGR);
  P22 = exp(-OMEGC * DT);
  P33 = exp(-OMEGS * DT);
  P34 = (exp(-OMEGS * DT) - exp(-OMEGR * DT)) / (OMEGR - OMEGS);
  P35 = -OMEGC * exp(-OMEGS * DT) / ((OMEGR - OMEGS) * (OMEGC - OMEGS))
        - OMEGC * exp(-OMEGR * DT) / ((OMEGS - OMEGR) * (OMEGC - OMEGR))
        - OMEGC * exp(-OMEGC * DT) / ((OMEGS - OMEGC) * (OMEGR - OMEGC));
  P44 = exp(-OMEGR * DT);
  P45 = (exp(-OMEGR * DT) - exp(-OMEGC * DT)) * OMEGC / (OMEGR - OMEGC);
  P55 = exp(-OMEGC * DT);

  // Q = E*B; E12 uses OMEGS where the exact integral would use OMEGC: kept (listing).
  const double one = r4(1.f);
  const double E12 = (one - exp(-OMEGS * DT)) / (OMEGS * (OMEGR - OMEGS))
                     + (one - exp(-OMEGR * DT)) / (OMEGR * (OMEGS - OMEGR));
  const double E22 = (one - exp(-OMEGC * DT)) / OMEGC;
  const double E11 = (one - exp(-OMEGR * DT)) / OMEGR;
  const double E34 = (one - exp(-OMEGS * DT)) / (OMEGS * (OMEGR - OMEGS))
                     + (one - exp(-OMEGR * DT)) / (OMEGR * (OMEGS - OMEGR));
  const double E35 = -OMEGC * (one - exp(-OMEGS * DT)) / (OMEGS * (OMEGR - OMEGS) * (OMEGC - OMEGS))
                     - OMEGC * (one - exp(-OMEGR * DT)) / (OMEGR * (OMEGS - OMEGR) * (OMEGC - OMEGR))
                     - (one - exp(-OMEGC * DT)) / ((OMEGS - OMEGC) * (OMEGR - OMEGC));
  const double E44 = E11;
  const double E45 = -OMEGC * (one - exp(-OMEGR * DT)) / (OMEGR * (OMEGC - OMEGR))
                     - (one - exp(-OMEGC * DT)) / (OMEGR - OMEGC);
  const double E55 = E22;
  Q11 = E12 * C1 * OMEGC;
  Q21 = E22 * C1 * OMEGC;
  Q32 = (E34 + E35) * C2 * OMEGC;
  Q42 = (E44 + E45) * C2 * OMEGC;
  Q52 = E55 * C2 * OMEGC;
  A_ = A;
  AMP_ = AMP;
  DT_ = DT;
}

RailSample ShapeFilter::call(double& SEED) {
  double RN[2];
  gauss(SEED, 2, RN);
  return call_with(RN);
}

RailSample ShapeFilter::call_with(const double* RN) {
  NCALL_ = NCALL_ + 1;
  X1 = P11 * X1 + P12 * X2 + Q11 * RN[0];
  X2 = P22 * X2 + Q21 * RN[0];
  X3 = P33 * X3 + P34 * X4 + P35 * X5 + Q32 * RN[1];
  X4 = P44 * X4 + P45 * X5 + Q42 * RN[1];
  X5 = P55 * X5 + Q52 * RN[1];
  const double X1D = -OMEGR * X1 + X2;
  const double X3D = -OMEGS * X3 + X4;
  const double X1DD = (OMEGR * OMEGR) * X1 - (OMEGR + OMEGC) * X2 + C1 * OMEGC * RN[0];
  const double X3DD = (OMEGS * OMEGS) * X3 - (OMEGS + OMEGR) * X4 - OMEGC * X5 + C2 * OMEGC * RN[1];
  // FLOAT(NCALL-1) is REAL*4.
  double YDISCR = 0.0, YDSD = 0.0, YDSDD = 0.0;
  // Without the sine (AMP = 0, as FUNCT calls it) the three terms are zeros
  // of some sign, and x + (+-0) is x bit for bit for every x != 0: the sine
  // and cosine (a fifth of a call) are skipped unless a sum could be +-0.
  const bool no_sine = AMP_ == 0.0 && std::isfinite(OMEGD * OMEGD) && std::isfinite(DT_) && A_ != 0.0 && std::isfinite(A_) && X3 != 0.0 &&
                       X3D != 0.0 && X3DD != 0.0;
  if (!no_sine) {
    const double phase = OMEGD * DT_ * static_cast<double>(static_cast<float>(NCALL_ - 1));
    YDISCR = AMP_ * std::sin(phase) / A_;
    YDSD = AMP_ * OMEGD * std::cos(phase) / A_;
    YDSDD = -(OMEGD * OMEGD) * YDISCR;
  }
  RailSample s;
  s.YL = X1 - A_ * (X3 + YDISCR);
  s.YLD = X1D - A_ * (X3D + YDSD);
  s.YLDD = X1DD - A_ * (X3DD + YDSDD);
  s.YR = X1 + A_ * (X3 + YDISCR);
  s.YRD = X1D + A_ * (X3D + YDSD);
  s.YRDD = X1DD + A_ * (X3DD + YDSDD);
  return s;
}

RailSample RailShapeFilter::call(double V, int ITRACK, double DT, double A, double AMP, double WLENG,
                                 double& SEED) {
  // The first call checks ITRACK before it draws: the listing STOPs, SEED untouched.
  if (!filter_ && ITRACK != 4 && ITRACK != 5 && ITRACK != 6)
    throw std::invalid_argument("ITRACK = " + std::to_string(ITRACK) + " NOT ALLOWED (track class 4, 5 or 6)");
  double RN[2];
  gauss(SEED, 2, RN);
  return call_with(V, ITRACK, DT, A, AMP, WLENG, RN);
}

RailSample RailShapeFilter::call_with(double V, int ITRACK, double DT, double A, double AMP, double WLENG,
                                      const double* RN) {
  if (!filter_) {
    // The initialisation block, entered on the first call only (the listing STOPs on another ITRACK).
    if (ITRACK != 4 && ITRACK != 5 && ITRACK != 6)
      throw std::invalid_argument("ITRACK = " + std::to_string(ITRACK) + " NOT ALLOWED (track class 4, 5 or 6)");
    filter_.emplace(V, ITRACK, DT, A, AMP, WLENG);
    P11 = filter_->P11, P12 = filter_->P12, P22 = filter_->P22, Q11 = filter_->Q11, Q21 = filter_->Q21;
  }
  ++calls_;
  return filter_->call_with(RN);
}

double RailShapeFilter::vertical_variance() const {
  // X1, X2 obey x <- P x + q u with u ~ N(0,1) white and P upper triangular
  // (P21 = 0): the stationary covariance S = P S P^T + q q^T solves, in closed form,
  const double s22 = (Q21 * Q21) / (1.0 - P22 * P22);
  const double s12 = (P12 * P22 * s22 + Q11 * Q21) / (1.0 - P11 * P22);
  const double s11 = (2.0 * P11 * P12 * s12 + P12 * P12 * s22 + Q11 * Q11) / (1.0 - P11 * P11);
  return s11;
}

}  // namespace term
