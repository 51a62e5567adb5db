#!/usr/bin/env bash
# Where the corrected car's motion on jointed track is not period one
# (docs/periodic.md, "Where the motion is not period one"): the gap read at
# rest, 12.7 mm cusped twist_roll joints, at each speed of the grids below
# `railcar periodic --classify` (no shooting: SETTLE periods from rest, then 24
# section points, d_k = max |x_{n+k} - x_n| / scale over the last 16, k = 1..8,
# and a largest-Lyapunov estimate from two starts 1e-2 of the scales apart
# over 64 periods where no k repeats). Writes OUT/<grid>/motion.csv, each
# console as OUT/<grid>.txt and the table OUT/motion.md.
#
# Long (about 350 period integrations a speed: 10-30 s a speed on a loaded machine):
#   nice -n 10 scripts/motion_classes.sh
#   GRIDS="12:13:3" nice -n 10 scripts/motion_classes.sh     # one grid (FIRST:LAST:POINTS)
set -euo pipefail
cd "$(dirname "$0")/.."
RAILCAR=${RAILCAR:-build/railcar}
OUT=${OUT:-build/motion-classes}
CAR=${CAR:-assemblies/listing_car_corrected.toml}
DEPTH=${DEPTH:-0.0127}
SETTLE=${SETTLE:-200}
GRIDS=${GRIDS:-"9.3125:9.5:4 10:15:11"}
mkdir -p "$OUT"
for grid in $GRIDS; do
  IFS=: read -r a b n <<<"$grid"
  name="grid-$a-$b-$n"
  "$RAILCAR" periodic "$CAR" --set 'options.set."sidebearer.gap_at"="rest"' \
    --track harmonic --track-param input=twist_roll --track-param shape=cusped --track-param amplitude="$DEPTH" \
    --speeds "$a:$b" --points "$n" --classify --settle-periods "$SETTLE" --out "$OUT/$name" --force \
    | tee "$OUT/$name.txt"
done
python3 - "$OUT" $GRIDS <<'PY'
import csv, sys, os
out, grids = sys.argv[1], sys.argv[2:]
rows = []
for g in grids:
    a, b, n = g.split(":")
    with open(os.path.join(out, "grid-%s-%s-%s" % (a, b, n), "motion.csv"), newline="") as f:
        rows += list(csv.DictReader(f))
rows.sort(key=lambda r: float(r["speed [m/s]"]))
with open(os.path.join(out, "motion.md"), "w") as f:
    f.write("| V [m/s] | motion | d_1 | d_2 | d_3 | d_4 | d_8 | min d_k | Lyapunov [1/period] (bound) | spread | largest non-repeating |\n")
    f.write("|---:|---|---:|---:|---:|---:|---:|---:|---|---:|---|\n")
    for r in rows:
        d = [float(r["d_%d [1]" % k]) for k in range(1, 9)]
        lyap = "%.3g (%.3g)" % (float(r["lyapunov [1/period]"]), float(r["lyapunov_bound [1/period]"])) if r["lyapunov [1/period]"] else "-"
        car = "%s %.3g" % (r["carrier"], float(r["carrier_change [1]"])) if r["carrier"] else "-"
        f.write("| %s | %s | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g (k = %d) | %s | %.3g | %s |\n" % (
            r["speed [m/s]"], r["kind"], d[0], d[1], d[2], d[3], d[7], min(d), d.index(min(d)) + 1, lyap,
            float(r["spread [1]"]), car))
print(open(os.path.join(out, "motion.md")).read())
PY
