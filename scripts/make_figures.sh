#!/usr/bin/env bash
# scripts/make_figures.sh: the seed studies of docs/studies.md (issue #17: the
# thesis' rock-and-roll studies over 20 track seeds, with bands) and their
# figures, with railcar commands only (`railcar sweep`, `railcar plot`).
# Without --quick it then runs scripts/studies.sh, which regenerates the other
# figures of docs/studies/ (chapter 5, one track realisation each), so that
# this one script regenerates every figure in docs/.
#
#   scripts/make_figures.sh            the seed studies into docs/studies/seeds/, then scripts/studies.sh
#                                      (the seed studies: 19 min on the shared 2-core machine at load 15,
#                                      an estimated 4-6 min on two idle cores; docs/studies.md, section 0)
#   scripts/make_figures.sh --seeds-only   the seed studies alone (not scripts/studies.sh)
#   scripts/make_figures.sh --quick    the same commands, 2 speeds x 2 seeds x 0.3 s, into $FIGURES_WORK/figures
#                                      (the test `make_figures_quick`: seconds, and nothing in docs/ changes)
#
# Environment: RAILCAR (default build/railcar), JOBS (sweep threads, default 2),
# FIGURES_WORK (sweep outputs, default build/figures-work; not committed),
# FIGURES_REUSE=1 (keep a sweep whose sweep.csv is already there: figures only).
set -euo pipefail

cd "$(dirname "$0")/.."
RAILCAR=${RAILCAR:-build/railcar}
JOBS=${JOBS:-2}
WORK=${FIGURES_WORK:-build/figures-work}
QUICK=0 STUDIES=1
case "${1:-}" in
  --quick) QUICK=1 STUDIES=0 ;;
  --seeds-only) STUDIES=0 ;;
  "") ;;
  *) echo "usage: scripts/make_figures.sh [--quick | --seeds-only]" >&2; exit 2 ;;
esac
[ -x "$RAILCAR" ] || { echo "make_figures.sh: $RAILCAR not built" >&2; exit 2; }

if [ "$QUICK" = 1 ]; then
  SPEEDS=7,8; SEEDS=1:2; DURATION=0.3; SETTLE=0.1; JSPEEDS=7,8; JDURATION=0.3
  FIG="$WORK/figures"
else
  # 7.5-9 m/s is where the thesis puts the roll resonance: every 0.5 m/s there.
  SPEEDS=5,6,7,7.5,8,8.5,9,10,11; SEEDS=1:20; DURATION=5; SETTLE=0.5; JSPEEDS=4:12:0.5; JDURATION=10
  FIG=docs/studies/seeds
fi
mkdir -p "$WORK" "$FIG"
T0=$(date +%s)
log() { printf '[figures %4ds] %s\n' $(( $(date +%s) - T0 )) "$*"; }

# A sweep may end with status 3 (a case failed numerically; its row says so
# and the others are written): keep going, say so.
sweep() {
  local out=$1; shift
  if [ "${FIGURES_REUSE:-0}" = 1 ] && [ -s "$WORK/$out/sweep.csv" ]; then log "reusing $WORK/$out"; return; fi
  log "sweep $out"
  local rc=0
  "$RAILCAR" sweep "$@" --jobs "$JOBS" --quiet --out "$WORK/$out" > "$WORK/$out.stdout" || rc=$?
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then echo "make_figures.sh: sweep $out exited $rc" >&2; exit "$rc"; fi
  if [ "$rc" -eq 3 ]; then log "note: sweep $out: some case failed (exit 3; see $WORK/$out/sweep.csv)"; fi
}
plot() {  # plot NAME DIR... [--label ...]: one figure, $FIG/NAME.png
  local name=$1; shift
  rm -f "$FIG/$name.png"
  "$RAILCAR" plot "$@" --out "$FIG" --force --name "$name"
  [ -s "$FIG/$name.png" ] || { echo "make_figures.sh: $FIG/$name.png not written" >&2; exit 1; }
}

# Every run starts at rest on the track as it is under the axles (the listing
# car's file starts from the listing's Y0 otherwise), the track ramped in over
# the default 10 m, the metrics after --settle-time.
COMMON=(--duration "$DURATION" --settle-time "$SETTLE" --set solver.start=rest)
RANDOM_TRACK=(--speeds "$SPEEDS" --track fra_psd --seeds "$SEEDS")  # FRA class 4 (fra_psd's default)
NO_DAMPERS='options.omit_types=["stucki_damper"]'
# The empty car: carbody mass 20 t (listing MC 92 915 kg loaded), its inertias
# scaled with it (ICP = MC LCAR^2 / 12, ICR = MC WCAR^2 / 12 as in the file);
# the centre of gravity is left where the loaded car has it.
EMPTY=(--load-case empty=parameters.MC=20000 --load-case empty=parameters.ICP=362604.1666666667
       --load-case empty=parameters.ICR=20416.666666666668)

# 1. Random track, 20 seeds: Stucki dampers on and off, faithful and corrected physics.
sweep random-faithful-damped     assemblies/listing_car.toml           "${RANDOM_TRACK[@]}" "${COMMON[@]}"
sweep random-faithful-undamped   assemblies/listing_car_no_stucki.toml "${RANDOM_TRACK[@]}" "${COMMON[@]}"
sweep random-corrected-damped    assemblies/listing_car_corrected.toml "${RANDOM_TRACK[@]}" "${COMMON[@]}"
sweep random-corrected-undamped  assemblies/listing_car_corrected.toml "${RANDOM_TRACK[@]}" "${COMMON[@]}" --set "$NO_DAMPERS"
# 2. Load: the empty car on the same seeds (the loaded car is sweep 1).
sweep random-faithful-empty      assemblies/listing_car.toml           "${RANDOM_TRACK[@]}" "${COMMON[@]}" "${EMPTY[@]}"
# 3. Jointed track (39 ft rails, staggered joints, 12.7 mm deep): deterministic,
#    so one run per speed is the whole distribution; finer in speed instead.
JOINTED=(--speeds "$JSPEEDS" --duration "$JDURATION" --settle-time "$SETTLE" --set solver.start=rest
         --track harmonic --track-param input=twist_roll --track-param cycles=20)
sweep jointed-faithful-damped    assemblies/listing_car.toml           "${JOINTED[@]}"
sweep jointed-faithful-undamped  assemblies/listing_car_no_stucki.toml "${JOINTED[@]}"
sweep jointed-corrected-damped   assemblies/listing_car_corrected.toml "${JOINTED[@]}"
sweep jointed-corrected-undamped assemblies/listing_car_corrected.toml "${JOINTED[@]}" --set "$NO_DAMPERS"

log "figures into $FIG"
W=$WORK
plot random_dampers_faithful "$W/random-faithful-damped" "$W/random-faithful-undamped" \
  --label "faithful, Stucki dampers" --label "faithful, no dampers"
plot random_dampers_corrected "$W/random-corrected-damped" "$W/random-corrected-undamped" \
  --label "corrected, Stucki dampers" --label "corrected, no dampers"
plot random_faithful_vs_corrected "$W/random-faithful-damped" "$W/random-corrected-damped" \
  --label "faithful (listing)" --label "corrected" --channels 'metrics.roll_*_deg' --channels 'metrics.wheel_load_ratio_*'
plot random_load "$W/random-faithful-damped" "$W/random-faithful-empty" --label "loaded (MC 92.9 t)" --label "empty"
plot jointed_dampers "$W/jointed-faithful-damped" "$W/jointed-faithful-undamped" "$W/jointed-corrected-damped" \
  "$W/jointed-corrected-undamped" --label "faithful, dampers" --label "faithful, no dampers" \
  --label "corrected, dampers" --label "corrected, no dampers"
log "done"
if [ "$STUDIES" = 1 ]; then
  ./scripts/studies.sh
fi
