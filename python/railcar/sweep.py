"""railcar.sweep: `railcar sweep` from Python, on threads or a Dask cluster.

The plan is the command's (core/app/sweep_runner.hpp, through
railcar._railcar.SweepPlan): the same speeds, --vary, --vary-track, --seeds
and --load-case texts, the same messages, every grid point loaded before a
case runs, and the same case order (grid point outermost, then speed, the
seed innermost). A case runs alone through the command's code and comes back
as its row's bytes (the doubles' own bytes), and sweep.csv, sweep-stats.csv
and summary.json are written from the rows by the command's code, so they
are the command's, whoever ran the cases.

With client= (a dask.distributed.Client) each case is one task keyed by the
sweep and the case's index; each worker process makes the plan once. A task
whose worker is lost is run again by the scheduler on another worker
(distributed.scheduler.allowed-failures); the rows are put together by index,
and each index is checked to come back exactly once, so a lost worker neither
loses nor duplicates a case.
"""
import os
import uuid
from concurrent.futures import ThreadPoolExecutor

from . import _railcar


def _value_text(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _speeds_text(speeds):
    """--speeds: "FIRST:LAST:STEP", "A,B,C", or numbers."""
    if isinstance(speeds, str):
        return speeds
    try:
        return ",".join(_value_text(float(v)) for v in speeds)
    except TypeError:
        return _value_text(float(speeds))


def _axis_texts(axes):
    """--vary / --vary-track texts from a list of "KEY=VALUES" or a dict {key: "A:B:S" | [values]}."""
    if axes is None:
        return []
    if isinstance(axes, str):
        return [axes]
    if isinstance(axes, dict):
        return ["%s=%s" % (k, v if isinstance(v, str) else ",".join(_value_text(x) for x in v))
                for k, v in axes.items()]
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


_plans = {}  # a worker process's plans, by sweep: made once, then every case of it


def _plan(spec):
    plan = _plans.get(spec["token"])
    if plan is None:
        model = _railcar.load(spec["file"], set=spec["sets"])
        plan = _railcar.SweepPlan(model, spec["speeds"], spec["vary"], spec["vary_track"], spec["seeds"],
                                  spec["load_cases"], spec["run_options"])
        _plans[spec["token"]] = plan
    return plan


def _run_case(spec, index):
    """Case `index` of the sweep `spec` (plain values, so that Dask ships them): (index, row bytes)."""
    return index, _plan(spec).run(index)


class SweepResult:
    """The rows of a sweep, in the command's case order.

    columns: sweep.csv's header; rows: one dict per case (index, speed_m_s,
    grid, status, columns {name: value}, reason); result["NAME"]: a column
    (NumPy array for numbers); to_csv(), stats_csv(), summary_json(): the
    texts `railcar sweep` writes into sweep.csv, sweep-stats.csv (with seeds)
    and summary.json.
    """

    def __init__(self, plan, row_bytes, jobs):
        self._plan, self._bytes, self._jobs = plan, row_bytes, jobs
        self.columns = plan.csv_columns
        self.grid_columns = plan.grid_columns
        self.value_columns = plan.value_columns
        self.rows = []
        for i, b in enumerate(row_bytes):
            r = plan.row(b)
            speed, grid = plan.case(i)
            self.rows.append({"index": r["index"], "speed_m_s": r["speed_m_s"], "grid": grid, "status": r["status"],
                              "columns": dict(zip(self.value_columns, r["values"])), "reason": r["reason"]})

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
        if name not in self.value_columns:
            raise KeyError(name)
        return np.array([r["columns"][name] for r in self.rows])

    def to_csv(self):
        return self._plan.sweep_csv(self._bytes)

    def stats_csv(self):
        if not self._plan.seeds:
            raise ValueError("sweep-stats.csv is the statistics over seeds: this sweep has none")
        return self._plan.sweep_stats_csv(self._bytes)

    def summary_json(self):
        return self._plan.summary_json(self._bytes, self._jobs)


def sweep(model, speeds, *, set=None, vary=None, vary_track=None, seeds=None, load_case=None, client=None, jobs=None,
          progress=None, **run_options):
    """Runs a car over speeds and a grid, as `railcar sweep` does.

    model: a railcar.Model or a car file path (then set= applies); speeds:
    "FIRST:LAST:STEP", "A,B,C" or numbers; vary / vary_track: "KEY=VALUES"
    texts or {key: "A:B:S" or [values]}; seeds: "FIRST:LAST[:STEP]", "A,B,C" or
    ints; load_case: "NAME=PATH=VALUE" texts or {name: {path: value}}. Other
    keywords (duration, dt, numerics, track, track_params, kernel, aar,
    settle_time, ramp_in, ...) are Model.run's. client: a
    dask.distributed.Client mapping the cases over its workers; else jobs
    threads (default: the machine's). progress(fraction) is called as cases
    finish. Returns a SweepResult.
    """
    if not isinstance(model, _railcar.Model):
        model = _railcar.load(os.fspath(model), set=set)
    elif set is not None:
        model = model.with_set(set)
    spec = {"token": uuid.uuid4().hex, "file": os.path.abspath(model.file), "sets": list(model.sets),
            "speeds": _speeds_text(speeds), "vary": _axis_texts(vary), "vary_track": _axis_texts(vary_track),
            "seeds": _seeds_text(seeds), "load_cases": _load_case_texts(load_case), "run_options": dict(run_options)}
    # Here, as the command does before any case runs: bad input anywhere in the grid fails the sweep.
    plan = _railcar.SweepPlan(model, spec["speeds"], spec["vary"], spec["vary_track"], spec["seeds"],
                              spec["load_cases"], spec["run_options"])
    n = len(plan)
    rows = [None] * n

    def done(index, row):
        if rows[index] is not None:
            raise RuntimeError("sweep: case %d came back twice" % index)
        rows[index] = row
        if progress is not None:
            progress(sum(r is not None for r in rows) / n)

    if client is not None:
        from distributed import as_completed
        jobs = sum(client.nthreads().values())
        # In the command's run order (the cases on one track together), so that a
        # worker's track generator can reuse the track it made.
        futures = [client.submit(_run_case, spec, i, key="railcar-sweep-%s-%06d" % (spec["token"][:12], i), pure=False)
                   for i in plan.run_order]
        for f in as_completed(futures):
            done(*f.result())
    else:
        jobs = jobs or os.cpu_count() or 1
        with ThreadPoolExecutor(max_workers=jobs) as pool:  # the GIL is released in the runs
            for index, row in pool.map(lambda i: (i, plan.run(i)), plan.run_order):
                done(index, row)
    missing = [i for i, r in enumerate(rows) if r is None]
    if missing:
        raise RuntimeError("sweep: cases %s never came back" % missing)
    return SweepResult(plan, rows, jobs)
