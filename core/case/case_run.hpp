// One simulation case, as `run` does it and as each `sweep` case does it (the
// same code, so a sweep row equals a single run bit for bit): the run loop with
// the history written as it goes, the status (a thrown plugin error or a
// non-finite end state becomes `failed`), the summary scalars, the result
// document (core/case/case_result.hpp) and the output file ymax.csv (docs/cli.md).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/plotting/history_channels.hpp"
#include "core/output/progress.hpp"
#include "core/run/run.hpp"
#include "core/run/ride_quality.hpp"
#include "core/output/json_text.hpp"
#include "core/run/lateral_hunting.hpp"
#include "core/run/derailment_quotients.hpp"
#include "core/run/run_metrics.hpp"
#include "core/spec/assembly_spec.hpp"

namespace railcar {

/// Named scalars of a finished case, in output order.
using Scalars = std::vector<std::pair<std::string, double>>;

/// Ride quality at one carbody point (core/run/ride_quality.hpp), from its
/// accelerations sampled every sample_dt_s over t > the settle time.
struct PointRide {
  std::string body, point;
  double x_m = 0;  // car-frame position along the car
  RideIndices vertical, lateral;
  double sample_dt_s = 0;
};

/// The sample interval of the ride records: every k-th step, k the most steps
/// whose span is at most 1/400 s (ISO 2631-1's weightings reach 100 Hz:
/// sampling at >= 400 Hz keeps W_k's band well inside the Nyquist frequency).
int ride_sample_every(double step);

/// A body's lateral acceleration at its centre (its DOF of kind translation
/// along y) on a car with lateral wheel/rail laws (role axle_lateral): sampled
/// like the ride records, over t > the settle time (core/run/lateral_hunting.hpp).
struct BodyLateral {
  std::string body;
  LateralAccelerationMetrics acceleration;
  double sample_dt_s = 0;
};

struct CaseRun {
  RunOutput output;     // ymax/tmax empty if the run threw
  Scalars results;      // case_results()
  MetricsSummary metrics;  // core/run/run_metrics.hpp, of the steps done
  AarVerdict aar{};                     // the car: the largest carbody roll
  std::vector<AarVerdict> aar_carbodies;  // one per carbody (aar_verdicts_per_carbody)
  std::vector<PointRide> ride;            // one per carbody point (Model::points), in their order
  std::vector<BodyLateral> lateral;       // one per body with a lateral DOF; none on a car without lateral wheel/rail laws
  std::optional<DerailmentMetrics> derailment;  // the derailment quotients; none on a car without lateral wheel/rail laws
  /// All of the above as one document (core/case/case_result.hpp), made once
  /// when the case ends; summary.json, the Python result, the sweep row and
  /// the printed report are views of it.
  Json result;
};

struct CaseIo {
  std::ostream* history = nullptr;  // header and rows of the channels below; none if null
  const std::vector<HistoryChannel>* channels = nullptr;
  int every = 100;                  // history period [steps]
  Progress* progress = nullptr;
  // In-process callers (the Python module, python/): the history rows as
  // values, at the steps history.csv gets its lines (the same observer), and
  // the fraction done where `progress` gets it.
  StepObserver sample;
  std::function<void(double fraction)> report;
  const std::atomic<bool>* stop = nullptr;
  const MetricsOptions* metrics = nullptr;  // required: case_metrics_options()
};


/// The metrics' options of a case: the carbodies of `spec`, the static wheel
/// loads and rest position from the static-equilibrium solver
/// (core/case/static_reference.hpp; its fallback when there is no rest),
/// the AAR regime and the settling time. Deterministic, so a sweep computes it
/// once for all its cases.
MetricsOptions case_metrics_options(const AssemblySpec& spec, const Model& m, AarCase aar, double settle_time_s);

/// A case that did not run (its rail could not be made, or a sweep stopped
/// before it): its status and reason, NaN results and metrics.
CaseRun unrun_case(const Model& m, const MetricsOptions& o, RunStatus status, const std::string& reason);

CaseRun run_case(const AssemblySpec& spec, const Model& m, RailInput& rail, const CaseIo& io);

/// run_case() in two halves, around whoever runs the steps (run(), or a lane
/// run of several cases, core/run/lane_run.hpp): the run's settings and
/// observer (the metrics, the ride records, the history, the progress), then
/// the case from the run's output or from the exception it threw. run_case
/// is these with run(). Holds references to its arguments; not copyable.
struct RideRecorder;     // case_run.cpp
struct LateralRecorder;  // case_run.cpp
struct DerailmentRecorder;  // case_run.cpp

class CaseRunner {
 public:
  CaseRunner(const AssemblySpec& spec, const Model& m, const CaseIo& io);
  ~CaseRunner();
  CaseRunner(const CaseRunner&) = delete;
  CaseRunner& operator=(const CaseRunner&) = delete;
  const RunSettings& settings() const { return settings_; }
  const StepObserver& observer() const { return observer_; }
  /// Why on_state sees every step's state in a run without progress reports
  /// (settings().state_every == 1: a law's wheel-climb flag asked at every
  /// step, which a lane run serves by copying the case's y and Data out of its
  /// batch at every step); "" where it does not.
  std::string every_step_state() const;
  /// The case run by run() on `rail`: run_case().
  CaseRun run(RailInput& rail);
  CaseRun finish(RunOutput output);
  /// The run threw `e` (a plugin law or track profile mid-run): a failed case of the steps done.
  CaseRun finish(const std::exception& e);

 private:
  CaseRun finish(CaseRun c);
  const Model& m_;
  const CaseIo& io_;
  RunSettings settings_;
  StepObserver observer_;
  RunMetrics metrics_;
  std::unique_ptr<RideRecorder> ride_;
  std::unique_ptr<LateralRecorder> lateral_;
  std::unique_ptr<DerailmentRecorder> derailment_;
  RunSettings::StepCount count_;  // the steps done and the last one's t (RunSettings::count)
};

/// The summary scalars of docs/cli.md ("results"): the first carbody's roll and
/// bounce extremes with their times (the listing's YMAX, signed, from the
/// initial state), wheel/rail force extremes absolute and over that wheel's
/// own static load (metrics.wheels: from the equilibrium). NaN where the run gave none.
Scalars case_results(const Model& m, const RunOutput& out, const MetricsSummary& metrics);

/// The unit of case_results()' i-th scalar ("rad", "s", "m", "N", "1").
const char* result_unit(size_t i);

/// ymax.csv: index,name,unit,ymax,tmax [s] (the listing's YMAX: max |y - y0| with sign, and its time).
std::string ymax_csv(const Model& m, const RunOutput& out);

}  // namespace railcar
