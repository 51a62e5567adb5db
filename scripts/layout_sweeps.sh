#!/usr/bin/env bash
# docs/layouts.md: max |carbody roll| against speed for each layout, from the
# current command line (`railcar run --speed`; a `railcar sweep` command is
# being written elsewhere), on two inputs:
#   random  - the file's own rail (the listing's class-4 random track), 5 s;
#   jointed - 39-ft staggered low joints (harmonic plugin, input = twist_roll,
#             joint depth 12.7 mm, 60 rails), 5 s: the rock-and-roll input.
# Each run starts as its file says ([solver] start). Prints Markdown tables.
#   scripts/layout_sweeps.sh [RAILCAR] [SPEEDS...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
railcar="${1:-$root/build/railcar}"
shift || true
speeds=("$@")
[ ${#speeds[@]} -gt 0 ] || speeds=(2 4 6 8 10 12 14 16 18 20 24)
layouts=(listing_car listing_car_corrected listing_car_pedestal listing_car_ccsb listing_car_hydraulic
         table4_car_table3_trucks)
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

max_roll() {  # file, speed, extra run options...
  local file="$1" speed="$2"
  shift 2
  if "$railcar" run "$file" --speed "$speed" --out "$tmp/out" "$@" > "$tmp/log" 2>&1; then
    awk -F, '$2 == "carbody.roll" { v = $4 < 0 ? -$4 : $4; printf "%.4f", v }' "$tmp/out/ymax.csv"
  else
    printf "fail"
  fi
}

for input in random jointed; do
  opts=()
  [ "$input" = jointed ] && opts=(--track harmonic --track-param input=twist_roll --track-param amplitude=0.0127
                                  --track-param cycles=60)
  echo
  echo "max |carbody roll| [rad], $input input"
  echo
  header="| layout |"
  rule="|---|"
  for v in "${speeds[@]}"; do header+=" $v m/s |"; rule+="---:|"; done
  echo "$header"
  echo "$rule"
  for l in "${layouts[@]}"; do
    line="| \`$l\` |"
    for v in "${speeds[@]}"; do line+=" $(max_roll "$root/assemblies/$l.toml" "$v" "${opts[@]}") |"; done
    echo "$line"
  done
done
