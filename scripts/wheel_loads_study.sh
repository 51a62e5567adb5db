#!/usr/bin/env bash
# The profile law's normal forces from the wheels' own loads (issue 25,
# docs/lateral.md "The wheels' own loads"): the empty worn hopper with
# normal_load = "wheel_loads" (hopper_3d_empty_worn_wheel_loads.toml) against
# its quasi-static twin (hopper_3d_empty_worn.toml): the nonlinear critical
# speed for a 3 mm step of the lead wheelset (8 s runs, with the sliding
# linear scan), runs on FRA class-4 alignment (does it still climb where the twin
# did?) and quasi-static curving on a canted 6-degree curve. A few minutes of
# CPU in all. Needs build/railcar; OUT sets the folder.
set -euo pipefail
cd "$(dirname "$0")/.."
RAILCAR=${RAILCAR:-build/railcar}
OUT=${OUT:-build/wheel-loads}
mkdir -p "$OUT"
CARS=(hopper_3d_empty_worn hopper_3d_empty_worn_wheel_loads)
for car in "${CARS[@]}"; do
  echo "== $car: nonlinear, 3 mm"
  "$RAILCAR" stability "assemblies/$car.toml" --speeds 10:80:10 --nonlinear 3e-3 --dof wheelset_front_lead.lateral \
    --out "$OUT/$car-nonlinear" | grep -i "critical speed\|ran away\|limit cycle" || true
done
for car in "${CARS[@]}"; do
  for v in 20 24 28; do
    echo "== $car: FRA class-4 alignment, $v m/s, 10 s"
    "$RAILCAR" run "assemblies/$car.toml" --speed "$v" --duration 10 --unset rail.type --set rail.generator=fra_psd \
      --set rail.track_class=4 --set rail.alignment=true --out "$OUT/fra4-$car-$v" 2>&1 | tail -3 || true
  done
done
# What the wheelset does before it leaves (the wheel loads and the flange).
for car in "${CARS[@]}"; do
  "$RAILCAR" run "assemblies/$car.toml" --speed 24 --duration 10 --unset rail.type --set rail.generator=fra_psd \
    --set rail.track_class=4 --set rail.alignment=true --channels 'wheel.contact_front_lead.*' \
    --channels 'wheelset.contact_front_lead.*' --channels 'wheelset_front_lead.*' --out "$OUT/fra4-$car-24-channels" \
    >/dev/null 2>&1 || true
done
for car in "${CARS[@]}"; do
  echo "== $car: curving, R = 291.1 m, cant 0.05"
  "$RAILCAR" curving "assemblies/$car.toml" --radius 291.1 --cant 0.05 --speeds 10,15,20 --friction holding \
    --out "$OUT/curving-$car" || true
done
