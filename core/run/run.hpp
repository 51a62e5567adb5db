// The time loop of a run (the listing's MAIN): y = y0, t_new = t + h while
// t_new <= duration (time by repeated addition), YMAX = max |y - y0| with its
// sign and time (ties to the later time), an observer every `every` steps.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/assembler/model.hpp"
#include "core/assembler/total_weight.hpp"  // total_weight, for the run's callers
#include "core/rail/rail_input.hpp"
#include "core/run/step_values.hpp"

namespace railcar {

class RunMetrics;  // core/run/run_metrics.hpp

using StepObserver = std::function<void(double t, const std::vector<double>& y, const Data& d)>;

struct RunSettings {
  double step = 1e-4, duration = 5.0;
  int every = 100;  // observer period [steps]
  /// Called after every step; empty = none.
  StepObserver on_step;
  /// on_step in two halves (on_values set: on_step is not called). on_values
  /// every step, with the step's values (core/run/step_values.hpp; the case
  /// runner of a run that reports its progress reports it there), returning whether on_state must see
  /// this step's y and Data as well (the ride records, every few steps). So a lane run copies a case's y and Data
  /// out of its batch only at those steps (core/run/lane_run.hpp).
  std::function<bool(double t, const StepValues& v)> on_values;
  StepObserver on_state;
  /// on_values' decision declared instead of made by a call (on_values
  /// empty): on_state sees step k's y and Data (k = 1, 2, ..., the steps
  /// done) where state_every > 0, k % state_every == 0 and t > state_after.
  /// So a step that needs no state costs its RunLoop two tests and no call:
  /// a lane run's W cases make no std::function call a step for it.
  long state_every = 0;
  double state_after = -std::numeric_limits<double>::infinity();
  /// Where set, the steps done and the last step's time, written after
  /// every step (before on_state): a caller's step count without a call.
  struct StepCount {
    long steps = 0;
    double t = 0.0;
  };
  StepCount* count = nullptr;
  /// The summary metrics, recorded after every step from its values, before
  /// on_values (null: none). A lane run records every lane's at once
  /// (LaneMetrics, core/run/run_metrics.hpp); the object outlives the run.
  RunMetrics* metrics = nullptr;
  /// Polled after every step; when it reads true the run stops with status
  /// `interrupted` (the command line sets it from SIGINT/SIGTERM).
  const std::atomic<bool>* stop = nullptr;
  /// A state that leaves these bounds ends the run with status `failed`
  /// (docs/robustness.md): |q - q0| over max_displacement [m or rad] (the
  /// kinematics are small-angle: beyond 1 m or 1 rad the model means nothing),
  /// |qd| over max_rate [m/s or rad/s] (faster than any train), or any NaN/inf.
  /// Both must be > 0 (run.cpp compares them with |y - y0| as bit patterns).
  double max_displacement = 1.0, max_rate = 100.0;
};

/// How a run ended. `failed`: the state became non-finite or ran away
/// (RunOutput::reason says when, which state, and the likely cause).
enum class RunStatus { completed, failed, interrupted };
const char* to_string(RunStatus s);

struct RunOutput {
  std::vector<double> ymax, tmax, y;  // over the 2 nq states; y at the end (failed: the failed step's state)
  // Extremes over every step of each wheel/rail contact force (the step's last
  // evaluation, as the listing printed them) [N], in the batch's order.
  std::vector<double> wheel_force_max, wheel_force_min;
  long steps = 0;
  double wall_seconds = 0;
  RunStatus status = RunStatus::completed;
  std::string reason;     // empty when completed
  double t_end = 0;       // time of the last completed step [s]
  int failed_state = -1;  // index into state_names() of the state that failed, or -1
};

/// Why a state left its bounds (RunOutput::reason): time, state and value,
/// and the likely cause from the model (step above the stable-step estimate of
/// core/analysis/step_stability.hpp, or a DOF that nothing restores).
std::string failure_reason(const Model& m, double t, double step, int state, double value, double initial,
                           double bound);

/// An input that explains a failure better than the model can (issue #12: a
/// NaN or 1e6 m rail was blamed on "a missing support"): a rail input in `d`
/// that is non-finite or beyond kMaxRailHeight, or a plugin connector law whose
/// last force is non-finite, named; "" if none.
std::string failed_input(const Model& m, const Data& d);

/// |rail height| above this is no track [m]: irregularities are mm to cm, a
/// dip or a crosslevel a few cm; 1 m is already far beyond any.
inline constexpr double kMaxRailHeight = 1.0;

/// Names of the 2 nq states: the DOF names, then "<dof>.rate".
std::vector<std::string> state_names(const Model& m);

/// Initial state: q0 from the model, zero velocities.
std::vector<double> initial_state(const Model& m);

/// `observer` is called every s.every steps (history output), s.on_step every
/// step; neither sees a failed step (status `failed`: they have every step up to it).
RunOutput run(const Model& m, RailInput& rail, const RunSettings& s, const StepObserver& observer = {});

/// The whole state a run carries from step to step: y = [q, qd] and the Data
/// with the slider memories, the listing lag (qdd_prev) and the plugin laws'
/// memories. A run continued from it (run_from) goes on where the last one
/// stopped, on a new rail input (a stepped speed sweep,
/// core/studies/stepped_sweep.hpp). Not copyable: the compiled kernel binds
/// to this Data's storage, so the one Data stays where it is.
struct RunState {
  std::vector<double> y;
  Data data;
  /// false: the next run starts fresh, as run() (the rail's pre-run, the lag
  /// and the plugin memories cleared, the integrated memories projected);
  /// true: it continues (only the new rail is sampled at its t = 0).
  bool started = false;
  /// y = initial_state(m), Data(m): where run() starts.
  explicit RunState(const Model& m);
  RunState(const RunState&) = delete;
  RunState& operator=(const RunState&) = delete;
};

/// run() from `state`, its time restarting at 0 on `rail`; `state` holds the
/// end state afterwards (on failure: the failed step's). The bounds and YMAX
/// are about initial_state(m), as for run(). run(m, rail, s, obs) is
/// run_from(m, rail, s, RunState(m), obs), bit for bit.
RunOutput run_from(const Model& m, RailInput& rail, const RunSettings& s, RunState& state,
                   const StepObserver& observer = {});

/// The bookkeeping of one run around its steps (run_from's loop, the
/// listing's MAIN): the time by repeated addition, the bounds, YMAX, the
/// wheel-force extremes, the observers and the stop flag. run_from drives it
/// with the scalar RK4 step; the lane run (core/run/lane_run.hpp) with the
/// lane step, one RunLoop per case, so a case's outputs are the same whichever drives it.
class RunLoop {
 public:
  /// A fresh `state` (not started) starts at t = 0 as run(); a started one continues (run_from).
  RunLoop(const Model& m, RailInput& rail, const RunSettings& s, RunState& state, const StepObserver& observer);
  /// Another step is due.
  bool more() const { return more_; }
  /// The time of the last completed step (the next step starts here), and the next step's end.
  double t() const { return t_; }
  double t_new() const { return t_new_; }
  /// The next step is the run's first (Rk4::step's first_call).
  bool first_step() const { return fresh_ && out.steps == 0; }
  /// After a step to y (the state's Data holding that step's forces and
  /// memories): the checks, YMAX, the observers; false once the run has ended
  /// (completed, failed or interrupted: `out` says which).
  bool after_step(const std::vector<double>& y);
  /// The run's output, y its last state.
  RunOutput finish(const std::vector<double>& y);

  /// after_step for the lane run (core/run/lane_run.hpp), which makes the
  /// state pass (the bounds and YMAX, on `out.ymax`'s behalf) for all its
  /// lanes at once on the batch's interleaved arrays: this step was within
  /// the bounds; `v` its values; fetch() puts the step's y and Data into the
  /// case's RunState and returns that y, called only for a consumer that reads
  /// them (on_step, on_state, the observer). `metrics_recorded`: the lane
  /// run has recorded this step into the settings' metrics already (LaneMetrics).
  /// `wheels_recorded`: the lane run keeps this case's wheel-force extremes
  /// itself (its lane-wide pass, the law of after_step's, into `out` when the
  /// case leaves the batch).
  bool after_lane_step(const StepValues& v, const std::function<const std::vector<double>&()>& fetch,
                       bool metrics_recorded, bool wheels_recorded);
  /// The wheels' force rows in ConnectorForces::all() (the wheel_load metric
  /// role, row 0 of each), whose extremes over the steps are `out`'s
  /// wheel_force_max and wheel_force_min.
  const std::vector<int>& wheel_rows() const { return wheel_; }
  /// The reference state of the bounds and YMAX (initial_state) and the bound on each |y - y0|.
  const std::vector<double>& y0() const { return y0_; }
  const std::vector<double>& bounds() const { return bound_; }

  RunOutput out;

 private:
  template <class Fetch>
  bool after_checked(const StepValues& v, const Fetch& fetch, bool metrics_recorded, bool wheels_recorded);

  const Model& m_;
  const RunSettings& s_;
  const StepObserver& observer_;
  Data& d_;
  std::chrono::steady_clock::time_point start_;
  int n_;
  bool fresh_, more_ = false;
  std::vector<double> y0_, bound_, ymax_abs_;
  std::vector<int> wheel_;  // the wheels' force rows in ConnectorForces::all()
  double t_ = 0.0, t_new_ = 0.0;
  long state_next_ = 0;  // the next step count that is a multiple of s_.state_every
};

}  // namespace railcar
