#!/usr/bin/env bash
# Which documented quasi-static curving states sit past the profile law's
# contact table (issue 28, docs/curving.md "The contact table past the
# flange"): the 3-D hoppers on the 6 and 10 degree curves (R = 291.1, 174.6 m,
# 50 mm cant) at 10, 15, 20 m/s, with friction holding and unloaded (the table
# of docs/curving.md "With friction holding"), and every case of
# scripts/warp_stop_curving.sh (run here into OUT/warp). TABLE=W (mm) runs
# them all with table_half_width = W mm on every contact law (`--set
# options.set."wheel_rail_profile.table_half_width"`); the default is the
# cars' own 12 mm. Prints one markdown row per case and speed
# (scripts/table_reach.py). About two and a half minutes. Needs build/railcar.
set -uo pipefail
cd "$(dirname "$0")/.."
RAILCAR=${RAILCAR:-build/railcar}
OUT=${OUT:-build/table-reach}
TABLE=${TABLE:-12}
mkdir -p "$OUT"
WIDE=()
[ "$TABLE" != 12 ] && WIDE=(--set "options.set.\"wheel_rail_profile.table_half_width\"=$(python3 -c "print($TABLE/1000)")")
cases=()
for car in hopper_3d hopper_3d_empty; do
  for r in 291.1 174.6; do
    for f in holding unloaded; do
      "$RAILCAR" curving "assemblies/$car.toml" --radius "$r" --cant 0.05 --speeds 10,15,20 --friction "$f" \
        ${WIDE[@]+"${WIDE[@]}"} --out "$OUT/$car-$r-$f" --force >"$OUT/$car-$r-$f.txt" 2>&1
      cases+=("$car $r $f" "$OUT/$car-$r-$f")
    done
  done
done
TABLE="$TABLE" OUT="$OUT/warp" RAILCAR="$RAILCAR" scripts/warp_stop_curving.sh >"$OUT/warp.md"
for d in "$OUT"/warp/*-291.1 "$OUT"/warp/*-174.6; do cases+=("$(basename "$d")" "$d"); done
python3 scripts/table_reach.py "$TABLE" "${cases[@]}"
