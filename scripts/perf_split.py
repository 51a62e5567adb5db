#!/usr/bin/env python3
"""The split of a perf profile into the parts of docs/performance.md
("Where a lane sweep's time goes"): reads `perf report --no-children --sort
dso,sym -g none --percent-limit 0` on stdin, prints each part's share of the
samples [%]. A symbol goes to the first part whose pattern it matches."""
import re
import sys

PARTS = [
    ("kernel", r"generated_lane_derivative|generated_derivative|generated_lane_commit|generated_commit|"
               r"railcar::derivative\b|LaneBatch::derivative|LaneBatch::commit"),
    ("lane layout copies (scatter, y)", r"LaneBatch::scatter|run_lanes|LaneBatch::gather\b"),
    ("integrator (RK4 stages, step)", r"LaneRk4|half_stage|full_stage|combine|Rk4::step|start_run"),
    ("run loop (bounds, YMAX, after_step)", r"check_step|check_lanes|state_pass|wheel_pass|after_step|after_checked|after_lane_step|update_ymax|RunLoop|run_from"),
    ("rail sampling", r"FraPsdWindow::sample|FraPsdRails::sample|FraPsdWindow::rows|FraPsdWindow::row_entry|rates_of_slopes|rates4|rates8|"
                       r"ProfileRail|put_lanes|RampInRail|gather_rails|sample_rail"),
    ("track tables", r"kiss|fft|FraPsdTrack|chirp|sincos|__sin|__cos|fra_psd|dft|__divdc3"),
    ("metrics (summary, ride, recorders)", r"RunMetrics|LaneMetrics|record_run|record_lanes|hypot|RideRecorder|LateralRecorder|Derailment|CaseRunner|"
                                           r"AccelerationProbe|ride_|iso2631|welch|_Function_handler"),
    ("history, output", r"exact_number|to_chars|csv|Json|json|ostream|write|printf"),
    ("planning, set-up, static equilibrium", r"Eigen|static_reference|assemble|load_|toml|loader|SweepPlan|"
                                             r"pack_kernel|kernel_constants|stable_step|step_stability|Model|"
                                             r"equilibrium|prepare|Repeat"),
    ("operating system, loader", r"\[k\]|_dl_|ld-linux"),
    ("allocation, copies", r"malloc|free|memmove|memcpy|memset|operator new|operator delete|_int_"),
]

share = {name: 0.0 for name, _ in PARTS}
share["other"] = 0.0
for line in sys.stdin:
    m = re.match(r"\s*([\d.]+)%\s+(\S+)\s+\[(.)\]\s+(.*)", line)
    if not m:
        continue
    what = f"{m.group(2)} [{m.group(3)}] {m.group(4)}"
    part = next((name for name, rx in PARTS if re.search(rx, what)), "other")
    share[part] += float(m.group(1))
for name, value in share.items():
    print(f"{name:40s} {value:5.1f}")
