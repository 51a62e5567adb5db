#!/usr/bin/env bash
# The corrected-physics table of docs/model.md: run (a) (listing car, class-4
# random track, 7 m/s, 5 s) with the faithful model, the faithful model started
# at rest, each corrected option alone (started at rest) and all of them
# (assemblies/listing_car_corrected.toml), printing max |carbody roll| and the
# peak wheel/rail force over its static value as a Markdown table.
#   scripts/corrected_physics_table.sh [RAILCAR]   (default build/railcar)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
railcar="${1:-$root/build/railcar}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
base="$root/assemblies/listing_car.toml"

variant() {  # name, extra TOML (a start at rest unless it says otherwise)
  printf 'extends = "%s"\n%s\n' "$base" "$2" > "$tmp/$1.toml"
}
variant faithful_rest '[solver]
start = "rest"'
variant continuous '[solver]
start = "rest"
[options.set]
"clearance_spring.law" = "continuous"
"sidebearer.law" = "continuous"'
variant torsion '[solver]
start = "rest"
[options.set]
"flexible_carbody.torsion_load_factor" = 1.0'
variant gravity_stiffness '[solver]
start = "rest"
[options.set]
"flexible_carbody.gravity_stiffness" = true'
variant weight_on_bending '[solver]
start = "rest"
[options.set]
"flexible_carbody.weight_on_bending" = true'
variant integrated_friction '[solver]
start = "rest"
[options.set]
"slider_friction.memory" = "integrated"'

row() {  # label, file
  local out roll wheel
  out="$("$railcar" run "$2" --out "$tmp/out")"
  roll="$(awk -F, '$2 == "carbody.roll" { v = $4 < 0 ? -$4 : $4; printf "%.5f | %.3f", v, v * 57.29577951308232 }' "$tmp/out/ymax.csv")"
  wheel="$(sed -n 's/.*peak wheel\/rail force *\([0-9.]*\) x static (\([0-9.]*\) kN.*/\1 (\2 kN)/p' <<<"$out")"
  echo "| $1 | $roll | $wheel |"
}

echo "| variant (run (a)) | max \|carbody roll\| [rad] | [deg] | peak wheel/rail force / static |"
echo "|---|---:|---:|---:|"
row "faithful, from the listing's Y0 (TERM)" "$base"
row "faithful, from rest" "$tmp/faithful_rest.toml"
row "continuous clearance laws (rest)" "$tmp/continuous.toml"
row "torsion load factor 1 (rest)" "$tmp/torsion.toml"
row "gravity stiffness in roll and pitch (rest)" "$tmp/gravity_stiffness.toml"
row "weight on the bending mode (rest)" "$tmp/weight_on_bending.toml"
row "integrated friction memory (rest)" "$tmp/integrated_friction.toml"
row "all five: listing_car_corrected.toml (rest)" "$root/assemblies/listing_car_corrected.toml"
