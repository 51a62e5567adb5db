// Model.run: one case exactly as `railcar run` runs it (core/case/case_options.hpp
// load_case, core/case/case_run.hpp run_case: the same calls, so the same
// doubles), the history as NumPy arrays instead of history.csv.
#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "core/case/case_options.hpp"
#include "core/case/case_run.hpp"
#include "python/src/model.hpp"

namespace railcar::python {

/// The run's options as the command line would take them, each checked as
/// the command line checks it (the same bounds and words; BadInput naming the
/// keyword). `kw` holds speed, duration, dt, track, track_params, numerics,
/// set, kernel, aar, settle_time, ramp_in, allow_unstable_step, allow_long.
CaseOptions case_options(const PyModel& m, const pybind11::dict& kw);

/// A finished case as Python values: status, reason, steps, t_end,
/// wall_seconds, kernel, conditions, results, metrics, columns (the case's
/// sweep.csv scalars), aar, aar_carbodies and ride (summary.json's), ymax
/// (name, ymax, tmax). Needs the GIL.
pybind11::dict case_dict(const LoadedCase& lc, const CaseRun& c);

}  // namespace railcar::python
