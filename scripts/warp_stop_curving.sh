#!/usr/bin/env bash
# Quasi-static curving with friction holding on the 1, 6 and 10 degree curves
# (R = 1746, 291.1, 174.6 m; 50 mm cant on 6 and 10 degrees) at 10, 15 and
# 20 m/s, the hoppers with and without the trucks' warp stops (issue 28,
# docs/curving.md "The warp stop on 6 and 10 degrees"). With the stop: the
# loaded car hopper_3d_warp_stop.toml, and the empty, empty worn and loaded
# worn cars given the stops by --set 'options.omit_types=["frame_brace"]'
# (the loaded worn one with the hollow-worn wheel as hopper_3d_empty_worn.toml
# sets it); and without the stop, the cars whose 6 and 10 degree rows
# docs/curving.md had not tabulated (loaded worn, empty worn, braced). Writes OUT/CAR-R/{curving,warp}.csv and the console's text
# (OUT/CAR-R.txt), then one markdown row per case (scripts/curving_table.py).
# TABLE=W (mm): every contact law's table_half_width W mm (`--set
# options.set."wheel_rail_profile.table_half_width"`; docs/curving.md "The
# contact table past the flange"); the default is the cars' own 12 mm.
# A few seconds per case, under two minutes in all. Needs build/railcar.
set -uo pipefail
cd "$(dirname "$0")/.."
RAILCAR=${RAILCAR:-build/railcar}
OUT=${OUT:-build/warp-stop-curving}
mkdir -p "$OUT"
STOP=(--set 'options.omit_types=["frame_brace"]')
# A path on the command line is relative to the working directory (the repository here).
WORN=(--set 'options.set."wheel_rail_profile.wheel_profile"=assemblies/profiles/hollow_worn_wheel.csv')
TABLE=${TABLE:-12}
WIDE=()
[ "$TABLE" != 12 ] && WIDE=(--set "options.set.\"wheel_rail_profile.table_half_width\"=$(python3 -c "print($TABLE/1000)")")
run() {  # label file R cant args...
  local label=$1 file=$2 r=$3 cant=$4
  shift 4
  "$RAILCAR" curving "assemblies/$file" --radius "$r" --cant "$cant" --speeds 10,15,20 --friction holding \
    ${WIDE[@]+"${WIDE[@]}"} "$@" --out "$OUT/$label-$r" --force >"$OUT/$label-$r.txt" 2>&1
  python3 scripts/curving_table.py "$label" "$r" "$OUT/$label-$r" "$OUT/$label-$r.txt"
}
for curve in "1746 0" "291.1 0.05" "174.6 0.05"; do
  set -- $curve
  run stop-loaded hopper_3d_warp_stop.toml "$1" "$2"
  run stop-loaded-worn hopper_3d_warp_stop.toml "$1" "$2" "${WORN[@]}"
  run stop-empty hopper_3d_empty.toml "$1" "$2" "${STOP[@]}"
  run stop-empty-worn hopper_3d_empty_worn.toml "$1" "$2" "${STOP[@]}"
  run stop-braced hopper_3d_braced.toml "$1" "$2" --set 'options.omit_types=[]'
  run none-loaded-worn hopper_3d.toml "$1" "$2" "${WORN[@]}"  # the shipped cars' rows are docs/curving.md's
  run none-empty-worn hopper_3d_empty_worn.toml "$1" "$2"
  run none-braced hopper_3d_braced.toml "$1" "$2"
done
