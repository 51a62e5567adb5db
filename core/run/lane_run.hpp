// Runs of W cases of one layout at once (docs/model.md, "The lane kernel"):
// each case's RunLoop (core/run/run.hpp) around one lane of a lane batch
// stepped by LaneRk4 (core/integrator/lane_rk4.hpp). The per-step work is
// lane-wide where it can be: the bounds and YMAX for every lane in one pass
// over the interleaved state, the wheel-force extremes of every lane in one
// pass, the summary metrics of every lane in one pass
// (RunSettings::metrics: one LaneMetrics, core/run/run_metrics.hpp, for the
// batch), and the rest of a case's step read from the batch's arrays
// (RunSettings::on_values, StepValues); a case's own
// y and Data are filled from the batch only at the steps where something
// reads them (the observer, on_state, on_step, a failure, its end), and then
// hold what the scalar run's would, so its outputs are the scalar run's bit
// for bit. A case that fails (a bound, a NaN, a thrown plugin law or rail
// input) or finishes leaves the batch; the others go on.
#pragma once

#include <exception>
#include <memory>
#include <vector>

#include "core/kernel/compiled_kernel.hpp"
#include "core/run/run.hpp"

namespace railcar {

/// One case of a lane run: what run() takes. The referenced objects outlive the run.
struct LaneCase {
  const Model* model = nullptr;
  RailInput* rail = nullptr;
  RunSettings settings;
  StepObserver observer;
};

/// A case's end: run()'s output, or the exception run() would have thrown
/// (then `output` is empty, as run_case expects).
struct LaneCaseEnd {
  RunOutput output;
  std::exception_ptr error;
};

/// run() of each case (at most kernel->lanes, of the kernel's layout:
/// lane_mismatch), in one batch.
std::vector<LaneCaseEnd> run_lanes(const std::shared_ptr<const LaneKernel>& kernel, const std::vector<LaneCase>& cases);

}  // namespace railcar
