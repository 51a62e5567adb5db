#!/usr/bin/env bash
# Issue #27's speed claim (docs/periodic.md, "Cost: continuation against a
# sweep"): a POINTS-point periodic continuation in speed against a
# POINTS-speed time-domain stepped sweep (run up, the state carried) whose
# settle gives the same accuracy. The continuation is run once per K in
# STABILITY (--stability-every K: the monodromy and the checked stability at
# every K-th point). The sweep is run with settle times SETTLES and a
# one-second window; each is scored by the largest difference of roll p-p
# from the periodic responses at the same speeds (the stable points on the
# sweep's grid). Same accuracy: within ACCURACY_DEG (default 2.3e-4 deg, the
# continuation's own uncertainty: its tolerance, 2e-3 of the scales, is 2 urad
# of roll at each end of the peak to peak). The ratio printed is the
# continuation's cost over that of the cheapest sweep that accurate, in RK4
# steps (machine-independent) and in wall time (this machine, as loaded).
# Each continuation is run with each sequential-shooting method in SHOOTINGS
# (default "newton newton-picard": railcar periodic --shooting) and each
# --lanes in LANES (default "1 auto": the batches of period integrations one
# at a time, and in the lane kernel's lanes). Every run is timed by
# /usr/bin/time: its CPU time (user + system, core-seconds) beside the wall
# time. The ratio is then given three ways: in RK4 steps (the lanes do not
# change them), in CPU time, and in scalar-step equivalents (a run's CPU time
# over the CPU time per RK4 step of the same method's --lanes 1 run, in this
# bench run).
#   nice -n 10 bench/periodic_speed_bench.sh
#   CAR=assemblies/listing_car_corrected.toml DEPTH=0.003 SPEEDS=14.5:16.5 POINTS=60 STABILITY="10 1" \
#     SHOOTINGS="newton newton-picard" LANES="1 auto" bench/periodic_speed_bench.sh
# PREDICTOR=N passes --predictor-periods N to every continuation (default 0:
# Newton from the secant predictor; give such a run its own OUT).
# BLOCKS (default "1") runs each Newton continuation with each --block W in it
# (W > 1: block shooting, W speeds of the grid at once; docs/periodic.md
# "Block shooting"; Newton-Picard runs take 1 only); a block run is scored
# against its sequential run (W = 1) as well as against the sweeps, and each
# run's roll p-p against the cheapest accurate sweep is printed.
# SHARED (default "0") runs each Newton continuation with each of 0 (as
# before) and 1 (--shared-rail-samples: step counts per period rounded up to a
# multiple of 128 and the rails of lanes at one step count sampled once,
# docs/periodic.md "Shared rail samples"); a shared run is keyed and named
# with an "s" after its block ("-b4s", "-b1s") and scored against the same
# block's unshared run (the discretisation's effect and the path's) as well
# as against the sweeps; its scalar-step equivalents are over its own
# --lanes 1 run's CPU per step where there is one.
# Needs build/railcar and python3. OUT (default build/periodic-speed-bench) keeps the runs.
set -euo pipefail
cd "$(dirname "$0")/.."
RAILCAR=${RAILCAR:-build/railcar}
OUT=${OUT:-build/periodic-speed-bench}
CAR=${CAR:-assemblies/listing_car_corrected.toml}
DEPTH=${DEPTH:-0.003}
SPEEDS=${SPEEDS:-14.5:16.5}
POINTS=${POINTS:-60}
SETTLES=${SETTLES:-"0.5 1 2 5 10 20"}
STABILITY=${STABILITY:-"10 1"}
SHOOTINGS=${SHOOTINGS:-"newton newton-picard"}
ACCURACY_DEG=${ACCURACY_DEG:-2.3e-4}
LANES=${LANES:-"1 auto"}
PREDICTOR=${PREDICTOR:-0}
BLOCKS=${BLOCKS:-1}
SHARED=${SHARED:-0}
mkdir -p "$OUT"
# "wall W" and "cpu U S" (user and system seconds) of a command, appended to FILE.
timed() {
  local file=$1
  shift
  /usr/bin/time -o "$file.time" -f "wall %e
cpu %U %S" "$@" || true
  cat "$file.time" >> "$file"
}
track=(--track harmonic --track-param input=twist_roll --track-param amplitude="$DEPTH")
a=${SPEEDS%:*}
b=${SPEEDS#*:}
step=$(python3 -c "print(repr(($b - $a) / ($POINTS - 1)))")
for m in $SHOOTINGS; do
  for k in $STABILITY; do
    for l in $LANES; do
      for w in $BLOCKS; do
        for sh in $SHARED; do
          if { [ "$w" != 1 ] || [ "$sh" != 0 ]; } && [ "$m" != newton ]; then continue; fi
          run="periodic-$m-k$k-l$l"
          extra=()
          if [ "$w" != 1 ] || [ "$sh" != 0 ]; then run="$run-b$w"; fi
          if [ "$sh" != 0 ]; then run="${run}s"; extra=(--shared-rail-samples); fi
          if [ ! -e "$OUT/$run/periodic.csv" ]; then
            timed "$OUT/$run.txt" "$RAILCAR" periodic "$CAR" "${track[@]}" --speeds "$SPEEDS" --points "$POINTS" \
              --stability-every "$k" --shooting "$m" --lanes "$l" --predictor-periods "$PREDICTOR" --block "$w" \
              "${extra[@]}" --force --out "$OUT/$run" > "$OUT/$run.txt"
          fi
        done
      done
    done
  done
done
for s in $SETTLES; do
  if [ ! -e "$OUT/sweep-$s/stepped-sweep.csv" ]; then
    timed "$OUT/sweep-$s.txt" "$RAILCAR" stepped-sweep "$CAR" "${track[@]}" --speeds "$a:$b:$step" --direction up \
      --settle "$s" --measure 1 --quiet --force --out "$OUT/sweep-$s" > "$OUT/sweep-$s.txt"
  fi
done
OUT="$OUT" SETTLES="$SETTLES" STABILITY="$STABILITY" SHOOTINGS="$SHOOTINGS" LANES="$LANES" ACCURACY_DEG="$ACCURACY_DEG" BLOCKS="$BLOCKS" SHARED="$SHARED" \
  STEP_S=0.0001 python3 - <<'EOF2'
import csv, math, os, re
out, acc = os.environ["OUT"], float(os.environ["ACCURACY_DEG"])
def times(path):
    text = open(path).read()
    w = float(re.search(r"^wall (\S+)", text, re.M).group(1))
    u, s = re.search(r"^cpu (\S+) (\S+)", text, re.M).groups()
    return w, float(u) + float(s)
runs = {}
lanes = os.environ["LANES"].split()
blocks = os.environ["BLOCKS"].split()
shared = os.environ["SHARED"].split()
keys = [(m, k, l) for m in os.environ["SHOOTINGS"].split() for k in os.environ["STABILITY"].split() for l in lanes]
# Block runs (W > 1) are keyed (method, K, lanes, "bW"), shared-sample runs (method, K, lanes, "bWs");
# the sequential unshared ones as before.
keys += [(m, k, l, f"b{w}" + ("s" if sh != "0" else "")) for m in os.environ["SHOOTINGS"].split() if m == "newton"
         for k in os.environ["STABILITY"].split() for l in lanes for w in blocks for sh in shared
         if w != "1" or sh != "0"]
if "1" not in blocks or "0" not in shared:
    keys = [key for key in keys if len(key) == 4]
for key in keys:
    m_, k, l = key[:3]
    name = f"--shooting {m_} --stability-every {k} --lanes {l}" + (
        f" --block {key[3][1:].rstrip('s')}" + (" --shared-rail-samples" if key[3].endswith("s") else "")
        if len(key) == 4 else "")
    path = f"{out}/periodic-{m_}-k{k}-l{l}" + (f"-{key[3]}" if len(key) == 4 else "")
    if not os.path.exists(f"{path}.txt"):
        print(f"periodic {name}: not run")
        continue
    txt = open(f"{path}.txt").read()
    m = re.search(r"(\d+) points, (\d+) period integrations \((\d+) RK4 steps\)", txt)
    if not m:
        print(f"periodic {name}: no result (see {path}.txt)")
        continue
    per = {round(float(r["speed [m/s]"]), 6): float(r["roll_p2p [deg]"])
           for r in csv.DictReader(open(f"{path}/periodic.csv")) if r["stable"] == "1"}
    stop = re.search(r"continuation: (.*?); \d+ points", txt).group(1)
    ln = re.search(r"lanes: (\d+) of the \d+ RK4 steps in lanes, by (\d+) lane-batch steps of up to (\d+)", txt)
    wall, cpu = times(f"{path}.txt")
    runs[key] = dict(points=int(m.group(1)), integrations=int(m.group(2)), steps=int(m.group(3)), wall=wall, cpu=cpu,
                     per=per, csv=open(f"{path}/periodic.csv", "rb").read(),
                     lane=(int(ln.group(1)), int(ln.group(2)), int(ln.group(3))) if ln else None)
    r = runs[key]
    lane_text = f", {r['lane'][0]} in {r['lane'][2]} lanes by {r['lane'][1]} batch steps" if r["lane"] else ", no lanes"
    bl = re.search(r"block shooting: (\d+) blocks of up to (\d+) speeds gave (\d+) of the points", txt)
    if bl:
        lane_text += f", {bl.group(3)} points by {bl.group(1)} blocks of up to {bl.group(2)}"
    print(f"periodic {name}: {r['points']} points, {r['integrations']} period integrations, {r['steps']} RK4 steps"
          f"{lane_text}, {cpu:.1f} s CPU, {wall:.1f} s wall ({stop})")
if not runs:
    raise SystemExit("no continuation finished")
# The lanes change no output: periodic.csv the same bytes as the first --lanes run's of the same method and K.
for key, r in runs.items():
    m_, k, l = key[:3]
    base = runs.get((m_, k, lanes[0]))
    name = f"--shooting {m_} --stability-every {k} --lanes {l}" + (
        f" --block {key[3][1:].rstrip('s')}" + (" --shared-rail-samples" if key[3].endswith("s") else "")
        if len(key) == 4 else "")
    if len(key) == 4:
        # A block run against its sequential run (the same method, K and lanes): another path, the same tolerance;
        # a shared-sample run also against the same block unshared (another discretisation, and path).
        tag = key[3]
        against = [((m_, k, l), "--block 1")]
        if tag.endswith("s"):
            w_ = tag[1:-1]
            against.append(((m_, k, l) if w_ == "1" else (m_, k, l, f"b{w_}"), f"--block {w_} unshared"))
            if w_ != "1":
                against.append(((m_, k, l, "b1s"), "--block 1 --shared-rail-samples"))
        for other, what in against:
            seq = runs.get(other)
            if not seq or seq is r:
                continue
            common = [v for v in r["per"] if v in seq["per"]]
            if common:
                d = max(abs(r["per"][v] - seq["per"][v]) for v in common)
                print(f"  {name} against {what}: roll p-p "
                      f"within {d:.2e} deg at {len(common)} speeds; RK4 steps {r['steps'] / seq['steps']:.3f} times, "
                      f"CPU {r['cpu'] / seq['cpu']:.3f} times")
        lane1 = runs.get((m_, k, lanes[0], tag))
        if lane1 and l != lanes[0]:
            print(f"  {name} against --lanes {lanes[0]}: periodic.csv "
                  f"{'the same bytes' if lane1['csv'] == r['csv'] else 'different bytes (shared samples: rounding)'}")
        continue
    if base and l != lanes[0]:
        same = base["csv"] == r["csv"] and base["steps"] == r["steps"] and base["integrations"] == r["integrations"]
        print(f"  --shooting {m_} --stability-every {k}: --lanes {l} against --lanes {lanes[0]}: periodic.csv "
              f"{'the same bytes' if base['csv'] == r['csv'] else 'DIFFERENT'}, RK4 steps and integrations "
              f"{'the same' if same else 'DIFFERENT'}; CPU {r['cpu'] / base['cpu']:.3f} times, wall {r['wall'] / base['wall']:.3f} times")
# The sweep is scored against the first method's most often judged run (its first --lanes).
ref_k = sorted(runs, key=lambda key: (len(key) == 4, keys.index(key) // (len(os.environ["STABILITY"].split()) * len(lanes)),
                                      int(key[1]), lanes.index(key[2])))[0]
per = runs[ref_k]["per"]
for k, r in runs.items():
    common = [v for v in r["per"] if v in per]
    if common and len(k) == 3 and k[:2] != ref_k[:2] and k[2] == ref_k[2]:
        print(f"  --shooting {k[0]} --stability-every {k[1]} against {ref_k[0]}, {ref_k[1]}: roll p-p within "
              f"{max(abs(r['per'][v] - per[v]) for v in common):.2e} deg at {len(common)} speeds")
best = None
for s in os.environ["SETTLES"].split():
    rows = list(csv.DictReader(open(f"{out}/sweep-{s}/stepped-sweep.csv")))
    # RK4 steps of the sweep: its settle and window times (whole periods) over the step.
    steps = sum((float(r["settle [s]"]) + float(r["measure [s]"])) / float(os.environ["STEP_S"]) for r in rows)
    diffs = []
    for r in rows:
        v = float(r["speed [m/s]"])
        ref = [x for u, x in per.items() if abs(u - v) <= 5e-4]
        if ref:
            diffs.append(abs(float(r["roll_p2p [deg]"]) - ref[0]))
    worst = max(diffs) if diffs else math.nan
    w, c = times(f"{out}/sweep-{s}.txt")
    print(f"sweep settle {s} s: {len(rows)} speeds, {steps:.0f} RK4 steps, {c:.1f} s CPU, {w:.1f} s wall, "
          f"roll p-p within {worst:.2e} deg of the periodic at {len(diffs)} speeds")
    if worst <= acc and best is None:
        best = dict(settle=s, steps=steps, wall=w, cpu=c, speeds=len(rows))
if best:
    sweep = {round(float(r["speed [m/s]"]), 6): float(r["roll_p2p [deg]"])
             for r in csv.DictReader(open(f"{out}/sweep-{best['settle']}/stepped-sweep.csv"))}
    for k, r in runs.items():
        # Scalar-step equivalents: this run's CPU over the CPU per RK4 step of the same method and K one at a time
        # (for a block run: its own --lanes 1 run if there is one, else the sequential --lanes 1 run's).
        base = runs.get(k[:2] + ("1",) + k[3:]) or runs.get((k[0], k[1], "1"))
        equiv = r["cpu"] * base["steps"] / base["cpu"] if base else math.nan
        diffs = [abs(x - u) for v, x in r["per"].items() for s_, u in sweep.items() if abs(s_ - v) <= 5e-4]
        block = (f" --block {k[3][1:].rstrip('s')}" + (" --shared-rail-samples" if k[3].endswith("s") else "")) if len(k) == 4 else ""
        print(f"  --shooting {k[0]} --stability-every {k[1]} --lanes {k[2]}{block}: roll p-p within "
              f"{max(diffs) if diffs else math.nan:.2e} deg of the {best['settle']} s sweep at {len(diffs)} speeds")
        print(f"cheapest sweep within {acc:g} deg: settle {best['settle']} s; continuation (--shooting {k[0]} "
              f"--stability-every {k[1]} --lanes {k[2]}{block}) / sweep = {r['steps'] / best['steps']:.2f} in RK4 steps, "
              f"{r['cpu'] / best['cpu']:.2f} in CPU time, {equiv / best['steps']:.2f} in scalar-step equivalents "
              f"({equiv / 1e6:.1f} M), {r['wall'] / best['wall']:.2f} in wall time ({r['points']} points, {best['speeds']} speeds)")
else:
    print(f"no sweep within {acc:g} deg")
EOF2
