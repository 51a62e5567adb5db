// Port of SUBROUTINE FUNCT (Appendix A). Every expression keeps the listing's
// parenthesisation and term order, so that IEEE double arithmetic rounds as a
// faithful FORTRAN transcription does. OCR repairs are marked "OCR:" and are
// listed with their reasons in docs/term-listing.md.
#include "term_funct.hpp"

#include <cmath>

namespace term {

Funct::Funct(const Parameters& p, TrackInput& track, double X0) : P(p), track_(track), X0_(X0) {
  initialise_coefficients();
}

void Funct::initialise_coefficients() {
  // FUNCT initialisation block: PI = DACOS(-1.D0); COEFF(1..11), STIFF, TWIST.
  const double PI = std::acos(-1.0);
  const double LRATIO = P.LRATIO;
  COEFF[1] = 1.0 / P.MC;
  COEFF[2] = .4765 * P.MC;  // bounce/bending coupling, eq. 3.3.13 (.9529/2)
  COEFF[3] = 1.0 / P.ICP;
  COEFF[4] = 1.0 / P.ICR;
  COEFF[5] = 1.0 / P.MB;
  COEFF[6] = 1.0 / P.IB;
  COEFF[7] = 1.0 / P.MS;
  COEFF[8] = 1.0 / P.IS;
  COEFF[9] = 1.0 / P.MW;
  COEFF[10] = 1.0 / P.IW;
  COEFF[11] = (12.0 * (LRATIO * LRATIO)) / P.ICR;  // (12.D0 * LRATIO**2) / ICR
  // STIFF = (.4120D0 * EI * PI**4) / (LRATIO**4 * LCAR**3); powers as FORTRAN expands them.
  const double PI2 = PI * PI, LR2 = LRATIO * LRATIO, LCAR2 = P.LCAR * P.LCAR;
  STIFF = (.4120 * P.EI * (PI2 * PI2)) / ((LR2 * LR2) * (LCAR2 * P.LCAR));
  TWIST = (P.GJR) / (LR2 * P.LCAR);  // (GJR) / (LRATIO**2 * LCAR)
}

void Funct::operator()(double X, const double* Y, double* V, int NCALL) {
  if (X == X0_) {
    // IF(X .EQ. X0): the eight rail inputs' pre-run, coefficients, memories.
    track_.update(X, true, rail);
    initialise_coefficients();
    mem = Memories{};
  }
  if (NCALL == 2 || NCALL == 4) {
    // Rail inputs advance on the second and fourth evaluations only.
    track_.update(X, false, rail);
  }
  evaluate(Y, V);
}

void Funct::evaluate(const double* Yp, double* Vp) {
  auto Y = [Yp](int i) { return Yp[i - 1]; };
  auto V = [Vp](int i) -> double& { return Vp[i - 1]; };

  const double MW = P.MW, MB = P.MB, MC = P.MC, MS = P.MS;
  const double LW = P.LW, LB = P.LB, LCEN = P.LCEN, LS = P.LS, DCEN = P.DCEN;
  const double LCB = P.LCB, LCGB = P.LCGB, LCGCAR = P.LCGCAR;
  const double CCB = P.CCB, CSLC = P.CSLC, CSLT = P.CSLT, CSVC = P.CSVC, CSVT = P.CSVT;
  const double KCB = P.KCB, KCENL = P.KCENL, KCENV = P.KCENV, KRAIL = P.KRAIL;
  const double KSUSL = P.KSUSL, KSUSV = P.KSUSV, KSUSCL = P.KSUSCL, KSUSCV = P.KSUSCV;
  const double KSUSFL = P.KSUSFL, KSUSFV = P.KSUSFV;
  const double CRAIL = P.CRAIL, CSUSV1 = P.CSUSV1, CSUSV2 = P.CSUSV2, C0 = P.C0;
  const double FRICTL = P.FRICTL, FRICTV = P.FRICTV;
  const RailInputs& R = rail;
  Memories& M = mem;
  Forces& F = forces;

  // V(1), V(3), ..., V(55): position derivatives are the velocities.
  for (int i = 1; i <= 55; i += 2) V(i) = Y(i + 1);

  // 400: combined roll and torsion at the front and rear of the carbody.
  const double ROLLF = Y(7) + (Y(11) / 2.0);
  const double ROLLR = Y(7) - (Y(11) / 2.0);

  // ---- Vertical centreplate forces (clearance springs: separation allowed).
  const double DCER1V = ((Y(13) + ((DCEN / 2.0) * Y(21))) - (Y(1) + ((LCEN / 2.0) * Y(5)) + ((DCEN / 2.0) * ROLLF)));
  const double DCEL1V = ((Y(13) - ((DCEN / 2.0) * Y(21))) - (Y(1) + ((LCEN / 2.0) * Y(5)) - ((DCEN / 2.0) * ROLLF)));
  const double DCER2V = ((Y(15) + ((DCEN / 2.0) * Y(23))) - (Y(1) - ((LCEN / 2.0) * Y(5)) + ((DCEN / 2.0) * ROLLR)));
  const double DCEL2V = ((Y(15) - ((DCEN / 2.0) * Y(23))) - (Y(1) - ((LCEN / 2.0) * Y(5)) - ((DCEN / 2.0) * ROLLR)));
  F.FCER1V = (DCER1V > 0.0) ? KCENV * DCER1V : 0.0;
  F.FCEL1V = (DCEL1V > 0.0) ? KCENV * DCEL1V : 0.0;
  F.FCER2V = (DCER2V > 0.0) ? KCENV * DCER2V : 0.0;
  F.FCEL2V = (DCEL2V > 0.0) ? KCENV * DCEL2V : 0.0;

  // ---- Lateral centreplate forces, only while the vertical partner is in contact.
  const double DCER1L = (Y(17) + (LCGB * Y(21))) - (Y(3) - (LCGCAR * ROLLF));
  const double DCEL1L = (Y(17) + (LCGB * Y(21))) - (Y(3) - (LCGCAR * ROLLF));
  const double DCER2L = (Y(19) + (LCGB * Y(23))) - (Y(3) - (LCGCAR * ROLLR));
  const double DCEL2L = (Y(19) + (LCGB * Y(23))) - (Y(3) - (LCGCAR * ROLLR));
  F.FCER1L = (F.FCER1V > 0.0) ? KCENL * DCER1L : 0.0;
  F.FCEL1L = (F.FCEL1V > 0.0) ? KCENL * DCEL1L : 0.0;
  F.FCER2L = (F.FCER2V > 0.0) ? KCENL * DCER2L : 0.0;
  F.FCEL2L = (F.FCEL2V > 0.0) ? KCENL * DCEL2L : 0.0;

  // ---- Sidebearers: K*delta once delta exceeds the clearance CCB.
  // OCR: the printed "/ 2" after the bolster term is the continuation digit of the next card.
  const double DCBR1 = ((Y(13) + ((LCB / 2.0) * Y(21))) - (Y(1) + ((LCEN / 2.0) * Y(5)) + ((LCB / 2.0) * ROLLF)));
  const double DCBL1 = ((Y(13) - ((LCB / 2.0) * Y(21))) - (Y(1) + ((LCEN / 2.0) * Y(5)) - ((LCB / 2.0) * ROLLF)));
  const double DCBR2 = ((Y(15) + ((LCB / 2.0) * Y(23))) - (Y(1) - ((LCEN / 2.0) * Y(5)) + ((LCB / 2.0) * ROLLR)));
  const double DCBL2 = ((Y(15) - ((LCB / 2.0) * Y(23))) - (Y(1) - ((LCEN / 2.0) * Y(5)) - ((LCB / 2.0) * ROLLR)));
  F.FCBR1 = (DCBR1 > CCB) ? KCB * DCBR1 : 0.0;
  F.FCBL1 = (DCBL1 > CCB) ? KCB * DCBL1 : 0.0;
  F.FCBR2 = (DCBR2 > CCB) ? KCB * DCBR2 : 0.0;
  F.FCBL2 = (DCBL2 > CCB) ? KCB * DCBL2 : 0.0;

  // ---- Lateral suspension groups: linear (F), clearance (CF), Coulomb (QF).
  const double DBSR1L = -Y(17), DBSL1L = -Y(17), DBSR2L = -Y(19), DBSL2L = -Y(19);
  const double VBSR1L = -Y(18), VBSL1L = -Y(18), VBSR2L = -Y(20), VBSL2L = -Y(20);
  const double FSR1L = KSUSL * DBSR1L, FSL1L = KSUSL * DBSL1L;
  const double FSR2L = KSUSL * DBSR2L, FSL2L = KSUSL * DBSL2L;
  auto clearance = [](double D, double tensile, double compressive, double K) {
    return (D > tensile || D < -compressive) ? K * D : 0.0;
  };
  const double CFSR1L = clearance(DBSR1L, CSLT, CSLC, KSUSCL);
  const double CFSL1L = clearance(DBSL1L, CSLT, CSLC, KSUSCL);
  const double CFSR2L = clearance(DBSR2L, CSLT, CSLC, KSUSCL);
  const double CFSL2L = clearance(DBSL2L, CSLT, CSLC, KSUSCL);

  // Slider friction (Heller et al., eqs. 3.6.1-3.6.5): FTEM with the old slip;
  // below breakaway the slip is kept, else it is reset to sign(v)*F/K - D.
  // The memory (XOLD) is overwritten at every call, trial stages included.
  auto slider = [](double D, double Vrel, double& XOLD, double K, double FRICT) {
    const double FTEM = K * (D + XOLD);
    const double SIN = (Vrel > 0.0) ? 1.0 : -1.0;
    double XNEW;
    if (std::abs(FTEM) < FRICT) {
      XNEW = XOLD;
    } else {
      XNEW = ((SIN * FRICT) / K) - D;
    }
    XOLD = XNEW;
    return K * (D + XNEW);
  };
  F.QFSR1L = slider(DBSR1L, VBSR1L, M.XR1OLD, KSUSFL, FRICTL);
  F.QFSL1L = slider(DBSL1L, VBSL1L, M.XL1OLD, KSUSFL, FRICTL);
  F.QFSR2L = slider(DBSR2L, VBSR2L, M.XR2OLD, KSUSFL, FRICTL);
  F.QFSL2L = slider(DBSL2L, VBSL2L, M.XL2OLD, KSUSFL, FRICTL);

  // ---- Vertical suspension groups: linear (F), Stucki (DF), clearance (CF), Coulomb (QF).
  const double DBSR1V = Y(25) - (Y(13) + ((LB / 2.0) * Y(21)));
  const double DBSL1V = Y(27) - (Y(13) - ((LB / 2.0) * Y(21)));
  const double DBSR2V = Y(29) - (Y(15) + ((LB / 2.0) * Y(23)));
  const double DBSL2V = Y(31) - (Y(15) - ((LB / 2.0) * Y(23)));
  const double VBSR1V = Y(26) - (Y(14) + ((LB / 2.0) * Y(22)));
  const double VBSL1V = Y(28) - (Y(14) - ((LB / 2.0) * Y(22)));
  const double VBSR2V = Y(30) - (Y(16) + ((LB / 2.0) * Y(24)));
  const double VBSL2V = Y(32) - (Y(16) - ((LB / 2.0) * Y(24)));
  const double FSR1V = KSUSV * DBSR1V, FSL1V = KSUSV * DBSL1V;
  const double FSR2V = KSUSV * DBSR2V, FSL2V = KSUSV * DBSL2V;
  // Stucki stabiliser: compression only (approach, VBS > 0); C1*v below .0254 m/s, C2*v + C0 above.
  auto stucki = [CSUSV1, CSUSV2, C0](double Vrel) {
    if (Vrel > 0.0) {
      if (Vrel < .0254) return CSUSV1 * Vrel;
      return CSUSV2 * Vrel + C0;
    }
    return 0.0;
  };
  const double DFSR1V = stucki(VBSR1V), DFSL1V = stucki(VBSL1V);
  const double DFSR2V = stucki(VBSR2V), DFSL2V = stucki(VBSL2V);
  // OCR: the CFSR1V test prints DBSR2V and CSV1; read DBSR1V, CSVT, -CSVC as the lateral tests.
  const double CFSR1V = clearance(DBSR1V, CSVT, CSVC, KSUSCV);
  const double CFSL1V = clearance(DBSL1V, CSVT, CSVC, KSUSCV);
  const double CFSR2V = clearance(DBSR2V, CSVT, CSVC, KSUSCV);
  const double CFSL2V = clearance(DBSL2V, CSVT, CSVC, KSUSCV);
  F.QFSR1V = slider(DBSR1V, VBSR1V, M.ZR1OLD, KSUSFV, FRICTV);
  F.QFSL1V = slider(DBSL1V, VBSL1V, M.ZL1OLD, KSUSFV, FRICTV);
  F.QFSR2V = slider(DBSR2V, VBSR2V, M.ZR2OLD, KSUSFV, FRICTV);
  F.QFSL2V = slider(DBSL2V, VBSL2V, M.ZL2OLD, KSUSFV, FRICTV);
  const double QFSR1V = F.QFSR1V, QFSL1V = F.QFSL1V, QFSR2V = F.QFSR2V, QFSL2V = F.QFSL2V;
  const double QFSR1L = F.QFSR1L, QFSL1L = F.QFSL1L, QFSR2L = F.QFSR2L, QFSL2L = F.QFSL2L;

  // ---- Wheel/rail contacts: K*d + C*d' while d > 0 (may be negative while d > 0).
  const double DWRFR1 = (R.ZRFR1 - (Y(41) + ((LW / 2.0) * Y(49))));
  const double DWRFL1 = (R.ZRFL1 - (Y(41) - ((LW / 2.0) * Y(49))));
  const double DWRRR1 = (R.ZRRR1 - (Y(43) + ((LW / 2.0) * Y(51))));
  const double DWRRL1 = (R.ZRRL1 - (Y(43) - ((LW / 2.0) * Y(51))));
  const double DWRFR2 = (R.ZRFR2 - (Y(45) + ((LW / 2.0) * Y(53))));
  const double DWRFL2 = (R.ZRFL2 - (Y(45) - ((LW / 2.0) * Y(53))));
  const double DWRRR2 = (R.ZRRR2 - (Y(47) + ((LW / 2.0) * Y(55))));
  const double DWRRL2 = (R.ZRRL2 - (Y(47) - ((LW / 2.0) * Y(55))));
  const double VWRFR1 = (R.ZRFR1D - (Y(42) + ((LW / 2.0) * Y(50))));
  const double VWRFL1 = (R.ZRFL1D - (Y(42) - ((LW / 2.0) * Y(50))));
  const double VWRRR1 = (R.ZRRR1D - (Y(44) + ((LW / 2.0) * Y(52))));
  const double VWRRL1 = (R.ZRRL1D - (Y(44) - ((LW / 2.0) * Y(52))));
  const double VWRFR2 = (R.ZRFR2D - (Y(46) + ((LW / 2.0) * Y(54))));
  const double VWRFL2 = (R.ZRFL2D - (Y(46) - ((LW / 2.0) * Y(54))));
  const double VWRRR2 = (R.ZRRR2D - (Y(48) + ((LW / 2.0) * Y(56))));
  const double VWRRL2 = (R.ZRRL2D - (Y(48) - ((LW / 2.0) * Y(56))));
  auto contact = [KRAIL, CRAIL](double D, double Vrel) { return (D > 0.0) ? KRAIL * D + CRAIL * Vrel : 0.0; };
  F.FWRFR1 = contact(DWRFR1, VWRFR1);
  F.FWRFL1 = contact(DWRFL1, VWRFL1);
  F.FWRRR1 = contact(DWRRR1, VWRRR1);
  F.FWRRL1 = contact(DWRRL1, VWRRL1);
  F.FWRFR2 = contact(DWRFR2, VWRFR2);
  F.FWRFL2 = contact(DWRFL2, VWRFL2);
  F.FWRRR2 = contact(DWRRR2, VWRRR2);
  F.FWRRL2 = contact(DWRRL2, VWRRL2);

  const double FCBR1 = F.FCBR1, FCBL1 = F.FCBL1, FCBR2 = F.FCBR2, FCBL2 = F.FCBL2;
  const double FCER1V = F.FCER1V, FCEL1V = F.FCEL1V, FCER2V = F.FCER2V, FCEL2V = F.FCEL2V;
  const double FCER1L = F.FCER1L, FCEL1L = F.FCEL1L, FCER2L = F.FCER2L, FCEL2L = F.FCEL2L;
  const double FWRFR1 = F.FWRFR1, FWRFL1 = F.FWRFL1, FWRRR1 = F.FWRRR1, FWRRL1 = F.FWRRL1;
  const double FWRFR2 = F.FWRFR2, FWRFL2 = F.FWRFL2, FWRRR2 = F.FWRRR2, FWRRL2 = F.FWRRL2;
  const double* COEFFp = COEFF;
  auto COEFF_ = [COEFFp](int i) { return COEFFp[i]; };
  const double STIFF_ = STIFF, TWIST_ = TWIST, CBEND = P.CBEND, CTORS = P.CTORS;

  // ---- The first-order system.
  // Carbody bounce (eq. 3.7.1), with the bending coupling through the previous call's QDDOT.
  V(2) = COEFF_(1) * ((-COEFF_(2) * M.QDDOT)
                      + (FCBR1 + FCBL1 + FCBR2 + FCBL2)
                      + (FCER1V + FCEL1V + FCER2V + FCEL2V)
                      - (MC * GRAV));
  // Carbody lateral (eq. 3.7.2).
  V(4) = COEFF_(1) * (FCER1L + FCEL1L + FCER2L + FCEL2L);
  // Carbody pitch (eq. 3.7.3).
  V(6) = COEFF_(3) * (LCEN / 2.0) * ((FCBR1 + FCBL1)
                                    - (FCBR2 + FCBL2) + (FCER1V + FCEL1V)
                                    - (FCER2V + FCEL2V));
  // Carbody roll (eq. 3.7.4): no gravitational stiffness in the listing.
  V(8) = COEFF_(4) *
         ((LCB / 2.0) * ((FCBR1 + FCBR2) - (FCBL1 + FCBL2))
          + (DCEN / 2.0) * ((FCER1V + FCER2V) - (FCEL1V + FCEL2V))
          + LCGCAR * (-FCER1L - FCEL1L - FCER2L - FCEL2L));
  // Carbody bending (eq. 3.7.5), coupled through the previous call's ZDDOT; damping literal 125000.D0.
  V(10) = (COEFF_(1) / .4118) * ((-COEFF_(2) * M.ZDDOT)
                                  - (STIFF_ * Y(9)) - (CBEND * Y(10)));
  // Carbody torsion (eq. 3.7.6). OCR: one "(" lost after COEFF(11) *; damping literal 250000.D0.
  V(12) = COEFF_(11) * ((-TWIST_ * Y(11)) - (CTORS * Y(12))
                        + (LCB / 2.0) * ((FCBR1 - FCBR2) + (-FCBL1 + FCBL2))
                        + (DCEN / 2.0) * ((FCER1V - FCER2V) + (-FCEL1V + FCEL2V))
                        + LCGCAR * (-FCER1L - FCEL1L + FCER2L + FCEL2L));
  // Bolster bounce (eqs. 3.7.7-8). OCR: "(-FCBR1 + FCBL1)" read "(-(FCBR1 + FCBL1)".
  V(14) = COEFF_(5) * (-(FCBR1 + FCBL1) - (FCER1V + FCEL1V)
                       + (FSR1V + FSL1V) + (CFSR1V + CFSL1V)
                       + (DFSR1V + DFSL1V) + (QFSR1V + QFSL1V)
                       - (MB * GRAV));
  V(16) = COEFF_(5) * (-(FCBR2 + FCBL2) - (FCER2V + FCEL2V)
                       + (FSR2V + FSL2V) + (CFSR2V + CFSL2V)
                       + (DFSR2V + DFSL2V) + (QFSR2V + QFSL2V)
                       - (MB * GRAV));
  // Bolster lateral (eqs. 3.7.9-10). OCR: "(-FCER1L + FCEL2L)" read "(-(FCER1L + FCEL1L)".
  V(18) = COEFF_(5) * (-(FCER1L + FCEL1L)
                       + (FSR1L + FSL1L) + (CFSR1L + CFSL1L)
                       + (QFSR1L + QFSL1L));
  V(20) = COEFF_(5) * (-(FCER2L + FCEL2L)
                       + (FSR2L + FSL2L) + (CFSR2L + CFSL2L)
                       + (QFSR2L + QFSL2L));
  // Bolster roll (eqs. 3.7.11-12).
  V(22) = COEFF_(6) * (LCB / 2.0) * (FCBL1 - FCBR1)
          + COEFF_(6) * (LB / 2.0) * ((FSR1V - FSL1V)
                                      + (CFSR1V - CFSL1V) + (DFSR1V - DFSL1V) + (QFSR1V - QFSL1V))
          + COEFF_(6) * (DCEN / 2.0) * (FCEL1V - FCER1V)
          + COEFF_(6) * LCGB * (-FCEL1L - FCER1L);
  V(24) = COEFF_(6) * (LCB / 2.0) * (FCBL2 - FCBR2)
          + COEFF_(6) * (LB / 2.0) * ((FSR2V - FSL2V)
                                      + (CFSR2V - CFSL2V) + (DFSR2V - DFSL2V) + (QFSR2V - QFSL2V))
          + COEFF_(6) * (DCEN / 2.0) * (FCEL2V - FCER2V)
          + COEFF_(6) * LCGB * (-FCEL2L - FCER2L);
  // Wheelset bounce: each carries half of both sideframes' suspension forces and
  // weights (the sideframe inertia is left out: sideframes are tied to the wheelsets).
  V(42) = COEFF_(9) * ((FWRFR1 + FWRFL1) - (MW * GRAV)
                       - ((FSR1V + CFSR1V + DFSR1V + QFSR1V + MS * GRAV) / 2.0)
                       - ((FSL1V + CFSL1V + DFSL1V + QFSL1V + MS * GRAV) / 2.0));
  V(44) = COEFF_(9) * ((FWRRR1 + FWRRL1) - (MW * GRAV)
                       - ((FSR1V + CFSR1V + DFSR1V + QFSR1V + MS * GRAV) / 2.0)
                       - ((FSL1V + CFSL1V + DFSL1V + QFSL1V + MS * GRAV) / 2.0));
  V(46) = COEFF_(9) * ((FWRFR2 + FWRFL2) - (MW * GRAV)
                       - ((FSR2V + CFSR2V + DFSR2V + QFSR2V + MS * GRAV) / 2.0)
                       - ((FSL2V + CFSL2V + DFSL2V + QFSL2V + MS * GRAV) / 2.0));
  V(48) = COEFF_(9) * ((FWRRR2 + FWRRL2) - (MW * GRAV)
                       - ((FSR2V + CFSR2V + DFSR2V + QFSR2V + MS * GRAV) / 2.0)
                       - ((FSL2V + CFSL2V + DFSL2V + QFSL2V + MS * GRAV) / 2.0));
  // Wheelset roll: rail forces at LW/2, sideframe loads at LB/2.
  V(50) = COEFF_(10) * (LW / 2.0) * (FWRFR1 - FWRFL1)
          + COEFF_(10) * (LB / 2.0)
                * (((FSL1V + CFSL1V + DFSL1V + QFSL1V + MS * GRAV) / 2.0)
                   - ((FSR1V + CFSR1V + DFSR1V + QFSR1V + MS * GRAV) / 2.0));
  V(52) = COEFF_(10) * (LW / 2.0) * (FWRRR1 - FWRRL1)
          + COEFF_(10) * (LB / 2.0)
                * (((FSL1V + CFSL1V + DFSL1V + QFSL1V + MS * GRAV) / 2.0)
                   - ((FSR1V + CFSR1V + DFSR1V + QFSR1V + MS * GRAV) / 2.0));
  V(54) = COEFF_(10) * (LW / 2.0) * (FWRFR2 - FWRFL2)
          + COEFF_(10) * (LB / 2.0)
                * (((FSL2V + CFSL2V + DFSL2V + QFSL2V + MS * GRAV) / 2.0)
                   - ((FSR2V + CFSR2V + DFSR2V + QFSR2V + MS * GRAV) / 2.0));
  V(56) = COEFF_(10) * (LW / 2.0) * (FWRRR2 - FWRRL2)
          + COEFF_(10) * (LB / 2.0)
                * (((FSL2V + CFSL2V + DFSL2V + QFSL2V + MS * GRAV) / 2.0)
                   - ((FSR2V + CFSR2V + DFSR2V + QFSR2V + MS * GRAV) / 2.0));
  // Sideframes tied kinematically to the wheelsets: vertical = mean of the two
  // wheelset points under the sideframe (at LB/2), pitch = their difference over LS.
  // OCR: V(32) lacks one ")" in print; read as V(26)..V(30).
  V(26) = ((V(42) + ((LB / 2.0) * V(50))) + (V(44) + ((LB / 2.0) * V(52)))) / 2.0;
  V(28) = ((V(42) - ((LB / 2.0) * V(50))) + (V(44) - ((LB / 2.0) * V(52)))) / 2.0;
  V(30) = ((V(46) + ((LB / 2.0) * V(54))) + (V(48) + ((LB / 2.0) * V(56)))) / 2.0;
  V(32) = ((V(46) - ((LB / 2.0) * V(54))) + (V(48) - ((LB / 2.0) * V(56)))) / 2.0;
  V(34) = ((V(42) + ((LB / 2.0) * V(50))) - (V(44) + ((LB / 2.0) * V(52)))) / LS;
  V(36) = ((V(42) - ((LB / 2.0) * V(50))) - (V(44) - ((LB / 2.0) * V(52)))) / LS;
  V(38) = ((V(46) + ((LB / 2.0) * V(54))) - (V(48) + ((LB / 2.0) * V(56)))) / LS;
  V(40) = ((V(46) - ((LB / 2.0) * V(54))) - (V(48) - ((LB / 2.0) * V(56)))) / LS;

  // REMEM1: the next call's coupling terms.
  M.ZDDOT = V(2);
  M.QDDOT = V(10);
}

}  // namespace term
