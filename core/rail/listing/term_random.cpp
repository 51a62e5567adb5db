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

RailSample RailShapeFilter::call(double V, int ITRACK, double DT, double A, double AMP, double WLENG,
                                 double& SEED) {
  if (!filter_) {
    // The initialisation block, entered on the first call only (the listing STOPs on another ITRACK).
    if (ITRACK != 4 && ITRACK != 5 && ITRACK != 6)
      throw std::invalid_argument("ITRACK = " + std::to_string(ITRACK) + " NOT ALLOWED (track class 4, 5 or 6)");
    filter_.emplace(V, ITRACK, DT, A, AMP, WLENG);
    P11 = filter_->P11, P12 = filter_->P12, P22 = filter_->P22, Q11 = filter_->Q11, Q21 = filter_->Q21;
  }
  ++calls_;
  const railcar::term_random::RailSample r = filter_->call(SEED);
  return {r.YL, r.YR, r.YLD, r.YRD, r.YLDD, r.YRDD};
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
