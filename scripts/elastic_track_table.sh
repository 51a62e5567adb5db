#!/usr/bin/env bash
# The elastic wheel law's "Measured" rows (docs/lateral.md, "The elastic wheel
# law" and "The track in series"): hopper_3d_elastic with the track in series
# (its shipped KRAIL and CRAIL) and without it (track keys 0: the car before
# 2026-12-25, elastictrack), on FRA class-4 track with alignment (20 m/s, 3 s)
# and on a 6 and a 10 degree curve (R 291.1 and 174.6 m, cant 0.05 m, a 60 m
# spiral after 30 m of tangent; 15 m/s, 12 s). Prints per run: the status, the
# wall time, the carbody roll peak to peak, the wheel loads' range over static,
# the longest wheel lift and the wheelsets' y against the track at the end (the
# DOF less the curve's offset x^2 / (2 R) at the axle's x in the frame that
# follows the car). About a minute of CPU per curve run. Needs build/railcar;
# OUT sets the folder, ROWS a subset (fra4 c6 c10).
set -euo pipefail
cd "$(dirname "$0")/.."
RAILCAR=${RAILCAR:-build/railcar}
OUT=${OUT:-build/elastic-track}
ROWS=${ROWS:-"fra4 c6 c10"}
mkdir -p "$OUT"
for r in 291.1 174.6; do
  cat > "$OUT/curve_$r.toml" <<TOML
[track.curve]
rail_spacing = 1.5
[[track.curve.segment]]
kind = "tangent"
length = 30.0
[[track.curve.segment]]
kind = "spiral"
length = 60.0
radius = $r
cant = 0.05
[[track.curve.segment]]
kind = "curve"
length = 400.0
radius = $r
cant = 0.05
TOML
done
RIGID=(--set 'options.set."wheel_rail_elastic.track_stiffness"=0' --set 'options.set."wheel_rail_elastic.track_damping"=0')
summary() {  # folder, radius (0: tangent)
  python3 - "$1" "$2" <<'PY'
import csv, json, sys
d = json.load(open(sys.argv[1] + "/summary.json")); R = float(sys.argv[2]); m = d["metrics"]
lift = max((v for k, v in m.items() if k.endswith(".lift_time_s")), default=0.0)
fmax = max((v for k, v in m.items() if k.endswith(".force_max_N")), default=0.0)
print(f"  {d['status']} {d['reason']}; wall {d['wall_seconds']:.2f} s; carbody roll p-p {m['roll_p2p_deg']:.3f} deg; "
      f"wheel load {m['wheel_load_ratio_min']:.3f}-{m['wheel_load_ratio_max']:.3f} x static (peak {fmax/1e3:.1f} kN); "
      f"longest lift {lift:.4f} s")
if R > 0:
    rows = list(csv.reader(open(sys.argv[1] + "/history.csv")))
    x = {"front_lead": 6.835, "rear_lead": 5.055, "front_trailing": -5.055, "rear_trailing": -6.835}
    y = [float(v) - x[h.split(".")[0].replace("wheelset_", "")] ** 2 / (2 * R) for h, v in zip(rows[0][1:], rows[-1][1:])]
    print(f"  y against the track at t = {float(rows[-1][0]):.2f} s: " + ", ".join(f"{1e3 * v:+.2f}" for v in y) + " mm")
PY
}
for row in $ROWS; do
  for variant in track rigid; do
    extra=(); [ "$variant" = rigid ] && extra=("${RIGID[@]}")
    case $row in
      fra4)
        echo "== FRA class 4 with alignment, 20 m/s, 3 s, $variant"
        "$RAILCAR" run assemblies/hopper_3d_elastic.toml --unset rail.type --set rail.generator=fra_psd \
          --set rail.track_class=4 --set rail.alignment=true --duration 3 --quiet "${extra[@]}" \
          --out "$OUT/fra4-$variant" >/dev/null 2>&1 || true
        summary "$OUT/fra4-$variant" 0 ;;
      c6|c10)
        R=291.1; [ "$row" = c10 ] && R=174.6
        echo "== curve R $R m, 15 m/s, 12 s, $variant"
        "$RAILCAR" run assemblies/hopper_3d_elastic.toml --geometry "$OUT/curve_$R.toml" --speed 15 --duration 12 \
          --aar none --every 1000 --channels 'wheelset_*.lateral' --quiet "${extra[@]}" \
          --out "$OUT/$row-$variant" >/dev/null 2>&1 || true
        summary "$OUT/$row-$variant" "$R" ;;
    esac
  done
done
