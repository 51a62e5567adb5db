#!/usr/bin/env bash
# The worn hoppers' linear critical speed with the friction elements by their
# describing functions at a relative amplitude X (`railcar stability
# --amplitude X`, issue 25, docs/lateral.md "Stability at an amplitude"),
# beside the sliding (the default, about rest) and locked limits: the empty and
# loaded cars with constant and with control-spring wedges, at X = 1, 3 and
# 6 mm (or rad on the rotational rows). Prints each scan's critical-speed line.
# Needs build/railcar; run it under nice on a shared machine.
set -euo pipefail
cd "$(dirname "$0")/.."
RAILCAR=${RAILCAR:-build/railcar}
SPEEDS=${SPEEDS:-10:100:10}  # the grid of docs/lateral.md's table
W='options.set."wheel_rail_profile.wheel_profile"=assemblies/profiles/hollow_worn_wheel.csv'
scan() {  # name, then the file and its options
  local name=$1
  shift
  for x in 1e-3 3e-3 6e-3; do
    printf '%s X=%s: ' "$name" "$x"
    "$RAILCAR" stability "$@" --speeds "$SPEEDS" --amplitude "$x" | grep -A1 "^linear critical speed" || echo "(failed)"
  done
}
scan "empty worn, constant wedges" assemblies/hopper_3d_empty_worn.toml
scan "loaded worn, constant wedges" assemblies/hopper_3d.toml --set "$W"
scan "empty worn, control-spring wedges" assemblies/hopper_3d_empty_worn_control_wedge.toml
scan "loaded worn, control-spring wedges" assemblies/hopper_3d_worn_control_wedge.toml
