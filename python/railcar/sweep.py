"""railcar.sweep: `railcar sweep` from Python, on threads or a Dask cluster.

The grid is the command's (core/app/sweep_grid.hpp, through
railcar._railcar.sweep_grid): the same --vary, --vary-track, --seeds and
--load-case texts, the same messages and the same row order (grid point
outermost, then speed, the seed innermost). Each case is Model.run of its
point's overrides at its speed, so its row equals `railcar run` with those
options bit for bit, wherever it ran.

With client= (a dask.distributed.Client) each case is one task keyed by the
sweep and the case's index. A task whose worker is lost is run again by the
scheduler on another worker (distributed.scheduler.allowed-failures); the
rows are put together by index, and every index is checked to be there
exactly once, so a lost worker neither loses nor duplicates a case.
"""
import math
import os
import uuid
from concurrent.futures import ThreadPoolExecutor

from . import _railcar


def _number_text(v):
    """As the command line writes numbers (core/app/case_run.hpp number_text): %.17g, nan unsigned."""
    v = float(v)
    return "nan" if math.isnan(v) else "%.17g" % v


def _csv_text(s):
    s = str(s)
    if not any(c in s for c in ',"\n'):
        return s
    return '"' + s.replace('"', '""').replace("\n", " ") + '"'


def _value_text(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _speeds(speeds):
    """A list of speeds [m/s]: "FIRST:LAST:STEP" (each FIRST + i STEP, as the command), "A,B,C" or numbers."""
    if isinstance(speeds, str):
        if ":" in speeds:
            parts = speeds.split(":")
            if len(parts) != 3:
                raise _railcar.BadInput(
                    "speeds: expected FIRST:LAST:STEP (e.g. 4:12:0.25) or a list 4,6,8, got '%s'" % speeds)
            a, b, step = (float(p) for p in parts)
            if b < a:
                raise _railcar.BadInput("speeds: LAST (%s) is below FIRST (%s)" % (parts[1], parts[0]))
            n = math.floor((b - a) / step + 1e-9)  # the command's rounding guard (sweep_command.cpp)
            return [a + i * step for i in range(int(n) + 1)]
        return [float(p) for p in speeds.split(",")]
    try:
        return [float(v) for v in speeds]
    except TypeError:
        return [float(speeds)]


def _axis_texts(axes, what):
    """--vary / --vary-track texts from a list of "KEY=VALUES" or a dict {key: "A:B:S" | [values]}."""
    if axes is None:
        return []
    if isinstance(axes, str):
        return [axes]
    if isinstance(axes, dict):
        out = []
        for k, v in axes.items():
            values = v if isinstance(v, str) else ",".join(_value_text(x) for x in v)
            out.append("%s=%s" % (k, values))
        return out
    return [str(a) for a in axes]


def _load_case_texts(cases):
    """--load-case texts from a list of "NAME=PATH=VALUE" or a dict {name: {path: value}}."""
    if cases is None:
        return []
    if isinstance(cases, dict):
        return ["%s=%s=%s" % (name, path, _value_text(v)) for name, sets in cases.items() for path, v in sets.items()]
    return [str(c) for c in cases]


def _seeds_text(seeds):
    if seeds is None:
        return ""
    if isinstance(seeds, str):
        return seeds
    return ",".join(str(int(s)) for s in seeds)


def sweep_values(values):
    """The numbers of a grid axis text, "FIRST:LAST:STEP" or "A,B,C", as `railcar sweep --vary` reads them."""
    return [float(v) for v in _railcar.axis_values(values)]


def _run_case(case):
    """One case (a plain dict, so that Dask ships it): its row of sweep.csv, with its index."""
    index, file, sets, speed, values, options = case
    row = {"index": index, "speed_m_s": speed, "grid": values}
    try:
        r = _railcar.load(file, set=sets).run(speed=speed, **options)
        row.update(status=r["status"], columns=r["columns"], reason=r["reason"])
    except _railcar.BadInput as e:  # e.g. a rail that cannot be made at this speed: the case fails, the others go on
        row.update(status="failed", columns=None, reason=str(e).strip())
    return row


class SweepResult:
    """The rows of a sweep, in the command's row order.

    columns: sweep.csv's header; rows: one dict per case (index, speed_m_s,
    grid values, status, the case's scalars, reason); result["NAME"] a NumPy
    array of one numeric column; to_csv() the text `railcar sweep` writes.
    """

    def __init__(self, grid_columns, rows):
        self.grid_columns = list(grid_columns)
        self.rows = rows
        names = next((list(r["columns"]) for r in rows if r["columns"] is not None), [])
        self.scalar_columns = names
        for r in rows:  # a case that did not run: NaN, as the command's unrun case
            if r["columns"] is None:
                r["columns"] = {n: math.nan for n in names}
        self.columns = ["speed_m_s"] + self.grid_columns + ["status"] + names + ["reason"]

    def __len__(self):
        return len(self.rows)

    def __getitem__(self, name):
        import numpy as np
        if name == "speed_m_s":
            return np.array([r["speed_m_s"] for r in self.rows])
        if name in self.grid_columns:
            k = self.grid_columns.index(name)
            return [r["grid"][k] for r in self.rows]
        if name in ("status", "reason"):
            return [r[name] for r in self.rows]
        return np.array([r["columns"][name] for r in self.rows])

    def to_csv(self):
        lines = [",".join(["speed_m_s"] + [_csv_text(c) for c in self.grid_columns] + ["status"] +
                          self.scalar_columns + ["reason"])]
        for r in self.rows:
            cells = [_number_text(r["speed_m_s"])] + [_csv_text(v) for v in r["grid"]] + [r["status"]]
            cells += [_number_text(r["columns"][n]) for n in self.scalar_columns]
            cells.append(_csv_text(r["reason"]))
            lines.append(",".join(cells))
        return "\n".join(lines) + "\n"


def sweep(model, speeds, *, set=None, vary=None, vary_track=None, seeds=None, load_case=None, track=None,
          track_params=None, client=None, jobs=None, progress=None, **run_options):
    """Runs a car over speeds and a grid, as `railcar sweep` does.

    model: a railcar.Model or a car file path (then set= applies); speeds:
    "FIRST:LAST:STEP", "A,B,C" or numbers; vary / vary_track: "KEY=VALUES"
    texts or {key: "A:B:S" or [values]}; seeds: "FIRST:LAST[:STEP]", "A,B,C" or
    ints; load_case: "NAME=PATH=VALUE" texts or {name: {path: value}}. Other
    keywords (duration, dt, numerics, kernel, aar, settle_time, ramp_in, ...)
    are Model.run's. client: a dask.distributed.Client mapping the cases over
    its workers; else jobs threads (default: the machine's). progress(fraction)
    is called as cases finish. Returns a SweepResult.
    """
    if not isinstance(model, _railcar.Model):
        model = _railcar.load(os.fspath(model), set=set)
    elif set is not None:
        model = model.with_set(set)
    for k in ("every", "channels", "progress"):
        if k in run_options:
            raise TypeError("sweep: %s= is Model.run's alone (a sweep keeps no history)" % k)
    v = _speeds(speeds)
    if not v:
        raise _railcar.BadInput("speeds: no speed given")
    tp = [] if track_params is None else (
        ["%s=%s" % (k, _value_text(x)) for k, x in track_params.items()] if isinstance(track_params, dict)
        else list(track_params))
    grid = _railcar.sweep_grid(model, track or "", tp, _axis_texts(vary, "vary"), _axis_texts(vary_track, "vary_track"),
                               _seeds_text(seeds), _load_case_texts(load_case), float(len(v)))
    points = grid["points"] or [{"values": [], "sets": list(model.sets), "track_params": tp, "group": 0}]
    # Every point loads here first, as the command loads every point before a case runs:
    # bad input anywhere in the grid fails the sweep before anything is computed.
    for p in points:
        try:
            _railcar.load(model.file, set=p["sets"])
        except _railcar.BadInput as e:
            label = " ".join("%s=%s" % cv for cv in zip(grid["columns"], p["values"]))
            raise _railcar.BadInput(str(e).rstrip("\n") + (" (in the sweep's grid point %s)" % label if label else "")) from None
    seeds_n = max(1, grid["seeds"])
    file = os.path.abspath(model.file) if client is not None else model.file
    cases = []
    for g in range(len(points) // seeds_n):  # point (without its seed), then speed, the seed innermost
        for speed in v:
            for k in range(seeds_n):
                p = points[g * seeds_n + k]
                options = dict(run_options)
                if track:
                    options["track"] = track
                options["track_params"] = p["track_params"]
                cases.append((len(cases), file, p["sets"], speed, p["values"], options))
    rows = [None] * len(cases)

    def done(row):
        if rows[row["index"]] is not None:
            raise RuntimeError("sweep: case %d came back twice" % row["index"])
        rows[row["index"]] = row
        if progress is not None:
            progress(sum(r is not None for r in rows) / len(rows))

    if client is not None:
        from distributed import as_completed
        tag = uuid.uuid4().hex[:12]
        futures = [client.submit(_run_case, c, key="railcar-sweep-%s-%06d" % (tag, c[0]), pure=False) for c in cases]
        for f in as_completed(futures):
            done(f.result())
    else:
        with ThreadPoolExecutor(max_workers=jobs or os.cpu_count() or 1) as pool:  # the GIL is released in runs
            for row in pool.map(_run_case, cases):
                done(row)
    missing = [i for i, r in enumerate(rows) if r is None]
    if missing:
        raise RuntimeError("sweep: cases %s never came back" % missing)
    return SweepResult(grid["columns"], rows)
