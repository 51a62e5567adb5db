// PROGRAM MAIN's time loop and SUBROUTINE RK4SYS of the TERM listing.
#pragma once

#include <array>
#include <functional>
#include <string>

#include "term_constants.hpp"
#include "term_funct.hpp"
#include "term_parameters.hpp"
#include "term_track.hpp"

namespace term {

using State = std::array<double, NSTATE>;

/// MAIN's initial conditions Y0(1..56) (the listing car's hand-computed rest position).
State listing_Y0();

/// Names of the 56 states: the listing's per-state output-file names (ZC, ZCDOT, ..., ALFR2D).
const std::array<std::string, NSTATE>& state_names();

/// The listing's four interactive inputs, in its order.
struct RunOptions {
  double VEL = 7.0;   // vehicle speed [m/s]
  double H = 1e-4;    // integration step [s]
  double XT = 5.0;    // run duration [s]
  int NFACT = 100;    // output every NFACT steps
};

/// What the output block of MAIN sees after a step: time XTNEW, the state, and the
/// rail inputs and forces of the step's fourth FUNCT call (what the FORCE file printed).
struct StepView {
  long step;  // NCOUNT after the step (1 for the first)
  double t;
  const State& Y;
  const RailInputs& rail;
  const Forces& forces;
};

struct RunResult {
  State YMAX{}, TMAX{};  // max |Y - Y0| with its sign, and its time (ties go to the later time)
  State Y{};             // final state
  long steps = 0;
  // Extremes over all steps of the eight wheel/rail forces (stage-4 values) [N].
  std::array<double, 8> wheel_force_max{}, wheel_force_min{};
  std::array<double, 4> sidebearer_force_max{};
  double wall_seconds = 0;
};

/// SUBROUTINE RK4SYS(X, Y, N, XT, H): advances X to XT in steps of H (H may be
/// shortened to land on XT, as in the listing, and is passed by reference).
void rk4sys(Funct& funct, double& X, State& Y, double XT, double& H);

/// PROGRAM MAIN after the interactive inputs: Y = Y0, XTNEW = XNEW + H while
/// XTNEW <= XT (time by repeated addition), YMAX/TMAX bookkeeping, and the output
/// block every NFACT steps (on_output). on_step, if given, sees every step.
RunResult run(const Parameters& p, TrackInput& track, const RunOptions& o, const State& Y0,
              const std::function<void(const StepView&)>& on_output = {},
              const std::function<void(const StepView&)>& on_step = {});

}  // namespace term
