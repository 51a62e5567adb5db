#include "term_run.hpp"

#include <chrono>
#include <limits>

namespace term {

State listing_Y0() {
  State y{};  // MAIN: every Y0 not listed below is 0.D0
  y[0] = -.061;   // Y0(1)  carbody vertical
  y[8] = -.01;    // Y0(9)  carbody bending
  y[12] = -.060;  // Y0(13) lead bolster vertical
  y[14] = -.060;  // Y0(15) trailing bolster vertical
  for (int i : {25, 27, 29, 31}) y[i - 1] = -.011;  // Y0(25..31) sideframes vertical
  for (int i : {41, 43, 45, 47}) y[i - 1] = -.008;  // Y0(41..47) wheelsets vertical
  return y;
}

const std::array<std::string, NSTATE>& state_names() {
  static const std::array<std::string, NSTATE> names = {
      "ZC",    "ZCDOT",  "XC",    "XCDOT",  "THETP", "THETPD", "THETR", "THETRD", "DELTA", "DELTAD",
      "PHI",   "PHID",   "ZB1",   "ZB1D",   "ZB2",   "ZB2D",   "XB1",   "XB1D",   "XB2",   "XB2D",
      "BETA1", "BETA1D", "BETA2", "BETA2D", "ZSR1",  "ZSR1D",  "ZSL1",  "ZSL1D",  "ZSR2",  "ZSR2D",
      "ZSL2",  "ZSL2D",  "SIGR1", "SIGR1D", "SIGL1", "SIGL1D", "SIGR2", "SIGR2D", "SIGL2", "SIGL2D",
      "ZAF1",  "ZAF1D",  "ZAR1",  "ZAR1D",  "ZAF2",  "ZAF2D",  "ZAR2",  "ZAR2D",  "ALFF1", "ALFF1D",
      "ALFR1", "ALFR1D", "ALFF2", "ALFF2D", "ALFR2", "ALFR2D"};
  return names;
}

void rk4sys(Funct& funct, double& X, State& Y, double XT, double& H) {
  State V1, V2, V3, V4, YTEMP;
  constexpr int N = NSTATE;
  while (!(X >= XT)) {            // 10 IF(X .GE. XT) RETURN
    if (X + H > XT) H = XT - X;   //    IF(X + H .GT. XT) H = XT - X
    funct(X, Y.data(), V1.data(), 1);
    for (int I = 0; I < N; ++I) YTEMP[I] = Y[I] + (H * V1[I]) / 2.0;
    const double XTEMP = X + (H / 2.0);
    funct(XTEMP, YTEMP.data(), V2.data(), 2);
    for (int I = 0; I < N; ++I) YTEMP[I] = Y[I] + (H * V2[I]) / 2.0;
    funct(XTEMP, YTEMP.data(), V3.data(), 3);
    for (int I = 0; I < N; ++I) YTEMP[I] = Y[I] + (H * V3[I]);
    X = X + H;
    funct(X, YTEMP.data(), V4.data(), 4);
    // OCR: one ")" too many in print; standard RK4 (eq. 4.3.1).
    for (int I = 0; I < N; ++I) Y[I] = Y[I] + H * (V1[I] + 2.0 * (V2[I] + V3[I]) + V4[I]) / 6.0;
  }
}

RunResult run(const Parameters& p, TrackInput& track, const RunOptions& o, const State& Y0,
              const std::function<void(const StepView&)>& on_output,
              const std::function<void(const StepView&)>& on_step) {
  const auto start = std::chrono::steady_clock::now();
  RunResult r;
  r.wheel_force_max.fill(-std::numeric_limits<double>::infinity());
  r.wheel_force_min.fill(std::numeric_limits<double>::infinity());
  r.sidebearer_force_max.fill(-std::numeric_limits<double>::infinity());

  const double X0 = 0.0;
  Funct funct(p, track, X0);
  double H = o.H;
  const double XT = o.XT;
  const int NFACT = o.NFACT;
  long NUMOUT = NFACT;
  double XNEW = X0;
  double XTNEW = XNEW + H;
  State Y = Y0;
  long NCOUNT = 0;

  while (XTNEW <= XT) {  // 10 IF(XTNEW .LE. XT) THEN
    rk4sys(funct, XNEW, Y, XTNEW, H);

    if (NCOUNT == 0) {
      r.TMAX.fill(0.0);
      r.YMAX.fill(0.0);
    }
    for (int I = 0; I < NSTATE; ++I) {
      if (std::abs(Y[I] - Y0[I]) >= std::abs(r.YMAX[I])) {
        r.TMAX[I] = XTNEW;
        r.YMAX[I] = Y[I] - Y0[I];
      }
    }
    NCOUNT = NCOUNT + 1;

    const auto wr = funct.forces.wheel_rail();
    for (int k = 0; k < 8; ++k) {
      r.wheel_force_max[k] = std::max(r.wheel_force_max[k], wr[k]);
      r.wheel_force_min[k] = std::min(r.wheel_force_min[k], wr[k]);
    }
    const auto sb = funct.forces.sidebearer();
    for (int k = 0; k < 4; ++k) r.sidebearer_force_max[k] = std::max(r.sidebearer_force_max[k], sb[k]);

    const StepView view{NCOUNT, XTNEW, Y, funct.rail, funct.forces};
    if (on_step) on_step(view);
    if (NCOUNT == NUMOUT) {
      if (on_output) on_output(view);
      NUMOUT = NUMOUT + NFACT;
    }
    XNEW = XTNEW;
    XTNEW = XNEW + H;
  }
  r.Y = Y;
  r.steps = NCOUNT;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace term
