#!/usr/bin/env bash
# scripts/studies.sh: the thesis studies of chapter 5 (issue #5) reproduced
# with the railcar command line. Regenerates docs/studies/ (PNG figures, small
# CSV tables, text outputs); docs/studies.md explains them.
#
#   ./scripts/studies.sh       (from anywhere; needs build/railcar and gnuplot)
#
# Environment: RAILCAR (default build/railcar), JOBS (sweep threads, default 2),
# STUDIES_WORK (scratch folder for the full histories and sweep outputs,
# default build/studies-work; nothing there is committed).
# Uses only the railcar command, gnuplot, awk and coreutils.
set -euo pipefail

cd "$(dirname "$0")/.."
ROOT=$PWD
RAILCAR=${RAILCAR:-build/railcar}
JOBS=${JOBS:-2}
WORK=${STUDIES_WORK:-build/studies-work}
OUT=docs/studies
SPEEDS=4:12:0.25
T0=$(date +%s)

command -v gnuplot >/dev/null || { echo "studies.sh: gnuplot not found" >&2; exit 2; }
[ -x "$RAILCAR" ] || { echo "studies.sh: $RAILCAR not built" >&2; exit 2; }
mkdir -p "$WORK" "$OUT"
rm -f "$OUT"/*.png "$OUT"/*.csv "$OUT"/*.txt

log() { printf '[studies %4ds] %s\n' $(( $(date +%s) - T0 )) "$*"; }

# csvcols FILE NAME... : the named columns of a CSV file with a header row
# (names without their " [unit]", docs/cli.md), in the order given (plain commas; sweep.csv's quoted reason comes last and is
# never asked for).
csvcols() {
  local f=$1; shift
  awk -F, -v want="$*" '
    NR == 1 { n = split(want, w, " ");
              for (i = 1; i <= NF; i++) { h = $i; sub(/ \[[^]]*\]$/, "", h); idx[h] = i }
              for (j = 1; j <= n; j++) if (!(w[j] in idx)) { print "csvcols: no column " w[j] > "/dev/stderr"; exit 1 }
              line = w[1]; for (j = 2; j <= n; j++) line = line "," w[j]; print line; next }
    { line = $(idx[w[1]]); for (j = 2; j <= n; j++) line = line "," $(idx[w[j]]); print line }' "$f"
}

# Run a railcar command that may end with status 3 (a run or a sweep case
# failed numerically; its outputs are still written): keep going, say so.
rc_ok() {
  local rc=0
  "$@" || rc=$?
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then echo "studies.sh: '$*' exited $rc" >&2; exit "$rc"; fi
  if [ "$rc" -eq 3 ]; then log "note: exit 3 (a run failed numerically): $*"; fi
  return 0
}

# The initial state of a DOF: the [initial_state] table of listing_car.toml,
# which every assembly used here inherits unchanged (MAIN's Y0); 0 otherwise.
y0_of() {
  awk -v dof="\"$1\"" '
    /^\[/ { in_is = ($0 ~ /^\[initial_state\]/) ; next }
    in_is && $1 == dof { v = $3 }
    END { print (v == "" ? 0 : v) }' assemblies/listing_car.toml
}

GP_HEAD='set terminal pngcairo noenhanced size 800,500 font ",11"; set datafile separator ","; set grid; set key box opaque'

###############################################################################
# 1. Section 5.1: the harmonic comparison run (Table 6), Table 7, Figs. 11-12
###############################################################################
HARM=assemblies/table4_car_no_stucki_harmonic.toml
for num in listing exact; do
  log "harmonic run (Table 6), $num numerics"
  rc_ok "$RAILCAR" run "$HARM" --numerics "$num" --settle-time 0 --ramp-in 0 --every 20 --quiet \
    --channels 'carbody.*' --channels 'bolster_*.vertical' --channels 'bolster_*.roll' \
    --channels 'force.wheel_front_right_lead' --channels 'rail.1.*' \
    --out "$WORK/harmonic-$num" > "$WORK/harmonic-$num.stdout"
  # A small time series for the figures: t, roll, vertical, midspan (vertical
  # + bending: the thesis' "total vertical displacement at the midspan"),
  # front bolster vertical and roll, FR1 contact force, rails under axle 1.
  csvcols "$WORK/harmonic-$num/history.csv" t carbody.roll carbody.vertical carbody.bending \
      bolster_lead.vertical bolster_lead.roll force.wheel_front_right_lead rail.1.right rail.1.left |
    awk -F, 'NR == 1 { print "t,carbody_roll_rad,carbody_vertical_m,carbody_midspan_m,bolster_lead_vertical_m,bolster_lead_roll_rad,force_wheel_front_right_lead_N,rail_1_right_m,rail_1_left_m"; next }
             { printf "%s,%s,%s,%.10g,%s,%s,%s,%s,%s\n", $1, $2, $3, $3 + $4, $5, $6, $7, $8, $9 }' \
    > "$WORK/harmonic-$num.csv"
done

# Table 7: the thesis' AAR and TERM columns beside our YMAX (car frame, and
# in the listing's sign), its time, and y0 + YMAX (the coordinate at the
# extreme, measured from the nominal position as Table 7's TERM column seems to be).
T7="$OUT/table7.csv"
{
  echo "coordinate,symbol,dof,sign_listing,aar,term_thesis,y0,listing_ymax,listing_ymax_listing_sign,listing_tmax_s,listing_y0_plus_ymax_listing_sign,exact_ymax,exact_ymax_listing_sign,exact_tmax_s,exact_y0_plus_ymax_listing_sign"
  while IFS='|' read -r coord sym dof sign aar term; do
    y0=$(y0_of "$dof")
    l=$(awk -F, -v n="$dof" '$2 == n { print $4 "," $5 }' "$WORK/harmonic-listing/ymax.csv")
    e=$(awk -F, -v n="$dof" '$2 == n { print $4 "," $5 }' "$WORK/harmonic-exact/ymax.csv")
    awk -v c="$coord" -v s="$sym" -v d="$dof" -v sg="$sign" -v a="$aar" -v t="$term" \
        -v y0="$y0" -v l="$l" -v e="$e" 'BEGIN {
      split(l, L, ","); split(e, E, ",");
      printf "%s,%s,%s,%d,%s,%s,%s,%.5g,%.5g,%.4f,%.5g,%.5g,%.5g,%.4f,%.5g\n",
        c, s, d, sg, a, t, y0, L[1], sg * L[1], L[2], sg * (y0 + L[1]), E[1], sg * E[1], E[2], sg * (y0 + E[1]) }'
  done <<'EOF'
Carbody Vertical Translation|Z_C|carbody.vertical|1|-0.0631|-0.0551
Carbody Lateral Translation|X_C|carbody.lateral|1|-0.0711|-0.0252
Carbody Roll Rotation|Theta_CR|carbody.roll|-1|-0.0298|0.0178
Front Bolster Vertical Translation|Z_B1|bolster_lead.vertical|1|-0.0601|-0.05371
Rear Bolster Vertical Translation|Z_B2|bolster_trailing.vertical|1|-0.0674|-0.05534
Front Bolster Roll Rotation|B_1|bolster_lead.roll|-1|-0.0175|-0.0170
Rear Bolster Roll Rotation|B_2|bolster_trailing.roll|-1|-0.0175|-0.0170
Front Wheelset Vertical Translation|Z_W1|wheelset_front_lead.vertical|1|-0.0057|-0.0042
Rear Wheelset Vertical Translation|Z_W2|wheelset_rear_lead.vertical|1|-0.0058|-0.0042
Front Wheelset Roll Rotation|A_1|wheelset_front_lead.roll|-1|0.0079|0.0097
Rear Wheelset Roll Rotation|A_2|wheelset_rear_lead.roll|-1|0.0082|-0.0098
EOF
} > "$T7"

# Extremes of the harmonic histories, both signs (sampled every 20 steps).
{
  echo "numerics,channel,min,t_min_s,max,t_max_s"
  for num in listing exact; do
    awk -F, -v num="$num" 'NR == 1 { for (i = 2; i <= NF; i++) name[i] = $i; nf = NF; next }
      { for (i = 2; i <= nf; i++) { if (NR == 2 || $i < mn[i]) { mn[i] = $i; tn[i] = $1 } if (NR == 2 || $i > mx[i]) { mx[i] = $i; tx[i] = $1 } } }
      END { for (i = 2; i <= nf; i++) printf "%s,%s,%.5g,%.3f,%.5g,%.3f\n", num, name[i], mn[i], tn[i], mx[i], tx[i] }' "$WORK/harmonic-$num.csv"
  done
} > "$OUT/harmonic_extremes.csv"

HL="$WORK/harmonic-listing.csv"; HE="$WORK/harmonic-exact.csv"
gnuplot <<EOF
$GP_HEAD
set xlabel "time t [s]"
set key outside top center horizontal
set output "$OUT/fig11a_rail_input.png"
set title "Fig. 11 analogue: harmonic rail input under the lead axle (Table 6: 0.0127 m, 23.7744 m, 6.7056 m/s)"
set ylabel "rail height z [mm] (z up)"
set xrange [0:6]
plot "$HL" using 1:(\$8*1000) every ::1 with lines lw 2 title "right rail (rail.1.right)", \
     "$HL" using 1:(\$9*1000) every ::1 with lines lw 2 dt 2 title "left rail (rail.1.left)"
set xrange [*:*]
set output "$OUT/fig11b_carbody_roll.png"
set title "Fig. 11 analogue: carbody roll, Table 4 car without Stucki dampers, harmonic input"
set ylabel "carbody roll [rad] (car frame: + lowers the right side)"
plot "$HL" using 1:2 every ::1 with lines lw 2 title "railcar, listing numerics", \
     "$HE" using 1:2 every ::1 with lines lw 1 dt 2 title "railcar, exact numerics"
set output "$OUT/fig11c_carbody_vertical.png"
set title "Fig. 11 analogue: carbody vertical, Table 4 car without Stucki dampers, harmonic input"
set ylabel "carbody vertical z [mm] (from nominal, z up)"
plot "$HL" using 1:(\$3*1000) every ::1 with lines lw 2 title "carbody.vertical, listing numerics", \
     "$HE" using 1:(\$3*1000) every ::1 with lines lw 1 dt 2 title "carbody.vertical, exact numerics", \
     "$HL" using 1:(\$4*1000) every ::1 with lines lw 1 title "midspan (vertical + bending), listing"
set output "$OUT/fig12a_bolster_vertical.png"
set title "Fig. 12 analogue: front (lead) bolster vertical, Table 4 car without Stucki dampers"
set ylabel "bolster_lead.vertical z [mm] (from nominal, z up)"
plot "$HL" using 1:(\$5*1000) every 5::1 with lines lw 2 title "railcar, listing numerics", \
     "$HE" using 1:(\$5*1000) every 5::1 with lines lw 1 dt 2 title "railcar, exact numerics"
set output "$OUT/fig12b_bolster_roll.png"
set title "Fig. 12 analogue: front (lead) bolster roll, Table 4 car without Stucki dampers"
set ylabel "bolster_lead.roll [rad] (car frame: + lowers the right side)"
plot "$HL" using 1:6 every 5::1 with lines lw 2 title "railcar, listing numerics", \
     "$HE" using 1:6 every 5::1 with lines lw 1 dt 2 title "railcar, exact numerics"
set output "$OUT/fig12c_contact_force.png"
set title "Fig. 12 analogue: front right lead wheel/rail contact force (wheel FR1)"
set ylabel "contact force [kN]"
plot "$HL" using 1:(\$7/1000) every 2::1 with lines lw 2 title "railcar, listing numerics", \
     "$HE" using 1:(\$7/1000) every 2::1 with lines lw 1 dt 2 title "railcar, exact numerics"
EOF

###############################################################################
# 2. Sections 5.2 and 5.3: speed sweeps on class-4 random track, 5 s
###############################################################################
CARS="table4_car table4_car_no_stucki listing_car listing_car_no_stucki table3_car"
SWEEPS="$OUT/sweeps.csv"
echo "car,numerics,speed_m_s,status,roll_ymax_rad,roll_tmax_s,roll_abs_max_deg,bounce_ymax_m,bounce_tmax_s,bounce_abs_from_nominal_m,wheel_max_over_w8,wheel_min_over_w8,wheel_lift_time_s,rel_bounce_max_m" > "$SWEEPS"
# rel_bounce FILE: the carbody's bounce over its wheelsets, rel = zc - mean of
# the four wheelset z (the suspension and centreplate deflection, without the
# track's vertical profile that the whole car follows), as its largest
# |rel - mean(rel)| over t > 0.5 s (after the start-up settling from Y0, which
# is not the rest position). From a case's history.csv (every 100 steps, 0.01 s).
rel_bounce() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { h = $i; sub(/ \[[^]]*\]$/, "", h); if (h == "carbody.vertical") c = i;
                                      if (h ~ /^wheelset_.*\.vertical$/) w[++n] = i } next }
    $1 > 0.5 { s = 0; for (k = 1; k <= n; k++) s += $(w[k]); r[++m] = $c - s / n; sum += r[m] }
    END { mean = sum / m; for (j = 1; j <= m; j++) { d = r[j] - mean; if (d < 0) d = -d; if (d > x) x = d }
          printf "%.6g\n", x }' "$1"
}
for car in $CARS; do
  for num in listing exact; do
    d="$WORK/sweep-$car-$num"
    log "sweep $car, $num numerics, $SPEEDS m/s"
    rc_ok "$RAILCAR" sweep "assemblies/$car.toml" --speeds "$SPEEDS" --duration 5 --dt 1e-4 \
      --numerics "$num" --settle-time 0 --ramp-in 0 --jobs "$JOBS" --case-outputs --quiet --out "$d" > "$d.stdout"
    # the relative bounce of each case, in speed order (cases are NNN-speed-V)
    for c in "$d"/cases/*/; do rel_bounce "$c/history.csv"; done > "$d.rel"
    rm -rf "$d/cases"
    # max |carbody.vertical| from the nominal position: z = z_rest + the bounce
    # about rest, so the larger of |z_rest + max| and |z_rest + min| (metrics.*
    # bounce_abs_max_m is about the rest position, docs/metrics.md).
    B="metrics.carbody.carbody.bounce_rest_m metrics.carbody.carbody.bounce_max_m metrics.carbody.carbody.bounce_min_m"
    csvcols "$d/sweep.csv" speed status carbody_roll_max_rad carbody_roll_time_s metrics.roll_abs_max_deg \
        carbody_bounce_max_m carbody_bounce_time_s $B \
        wheel_force_max_over_static wheel_force_min_over_static metrics.wheel_lift_time_s |
      awk -F, -v car="$car" -v num="$num" 'NR == FNR { rel[FNR + 1] = $1; next }
        FNR > 1 { hi = $8 + $9; lo = $8 + $10; hi = hi < 0 ? -hi : hi; lo = lo < 0 ? -lo : lo
                  printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%.17g,%s,%s,%s,%s\n", car, num, $1, $2, $3, $4, $5, $6, $7,
                         (hi > lo ? hi : lo), $11, $12, $13, rel[FNR] }' "$d.rel" - >> "$SWEEPS"
    # gnuplot input: speed, |roll YMAX| [deg], |bounce YMAX| [mm], max |z| [mm], relative bounce [mm]
    csvcols "$d/sweep.csv" speed carbody_roll_max_rad carbody_bounce_max_m $B |
      awk -F, 'NR == FNR { rel[FNR + 1] = $1; next }
               FNR > 1 { r = $2 < 0 ? -$2 : $2; b = $3 < 0 ? -$3 : $3;
                         hi = $4 + $5; lo = $4 + $6; hi = hi < 0 ? -hi : hi; lo = lo < 0 ? -lo : lo; z = hi > lo ? hi : lo
                         printf "%s,%.6g,%.6g,%.6g,%.6g\n", $1, r * 180 / 3.141592653589793, b * 1000, z * 1000, rel[FNR] * 1000 }' "$d.rel" - > "$d.dat"
  done
done
# Summary: the speed of the largest roll and bounce of each sweep, and the
# means below 6, 6-9.5 and above 9.5 m/s.
{
  echo "car,numerics,roll_max_deg,at_speed_m_s,bounce_max_mm,at_speed_m_s,roll_mean_4_6_deg,roll_mean_6_9.5_deg,roll_mean_9.5_12_deg,bounce_mean_4_6_mm,bounce_mean_6_9.5_mm,bounce_mean_9.5_12_mm,rel_bounce_max_mm,at_speed_m_s,rel_bounce_mean_4_6_mm,rel_bounce_mean_6_9.5_mm,rel_bounce_mean_9.5_12_mm"
  for car in $CARS; do for num in listing exact; do
    awk -F, -v car="$car" -v num="$num" '
      { v = $1; r = $2; b = $3; q = $5
        if (r > rm) { rm = r; rv = v } if (b > bm) { bm = b; bv = v } if (q > qm) { qm = q; qv = v }
        k = (v < 6) ? 1 : (v <= 9.5 ? 2 : 3); sr[k] += r; sb[k] += b; sq[k] += q; n[k]++ }
      END { printf "%s,%s,%.3f,%s,%.2f,%s,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f,%.2f,%s,%.2f,%.2f,%.2f\n", car, num, rm, rv, bm, bv,
            sr[1]/n[1], sr[2]/n[2], sr[3]/n[3], sb[1]/n[1], sb[2]/n[2], sb[3]/n[3], qm, qv, sq[1]/n[1], sq[2]/n[2], sq[3]/n[3] }' "$WORK/sweep-$car-$num.dat"
  done; done
} > "$OUT/sweep_summary.csv"

# How much of a curve is the one track realisation: the Table 4 car with and
# without dampers and the Table 3 car (listing numerics) on the class-4 track
# from three other seeds of the listing's generator ([rail] seed;
# docs/term-listing.md; the RAN cycle was measured for the listing's seed only).
SEEDS="0.1234567 0.3456789 0.6543211"
SEED_CARS="table4_car table4_car_no_stucki table3_car"
for car in $SEED_CARS; do
  for seed in $SEEDS; do
    d="$WORK/seed-$car-$seed"
    log "sweep $car, listing numerics, seed $seed"
    rc_ok "$RAILCAR" sweep "assemblies/$car.toml" --speeds "$SPEEDS" --duration 5 --dt 1e-4 \
      --numerics listing --set rail.seed="$seed" --settle-time 0 --ramp-in 0 --jobs "$JOBS" --quiet --out "$d" > "$d.stdout"
  done
  # speed, |roll YMAX| [deg] for the listing seed and the three others, their mean, min, max
  for s in listing $SEEDS; do
    f="$WORK/seed-$car-$s/sweep.csv"; [ "$s" = listing ] && f="$WORK/sweep-$car-listing/sweep.csv"
    csvcols "$f" carbody_roll_max_rad | awk 'NR > 1 { r = $1 < 0 ? -$1 : $1; printf "%.6g\n", r * 180 / 3.141592653589793 }' > "$WORK/seedcol-$car-$s"
  done
  csvcols "$WORK/sweep-$car-listing/sweep.csv" speed | tail -n +2 |
    paste -d, - $(for s in listing $SEEDS; do echo "$WORK/seedcol-$car-$s"; done) |
    awk -F, '{ m = 0; lo = 1e9; hi = -1; for (i = 2; i <= 5; i++) { m += $i; if ($i < lo) lo = $i; if ($i > hi) hi = $i }
               printf "%s,%.4f,%.4f,%.4f\n", $0, m / 4, lo, hi }' > "$WORK/seeds-$car.dat"
done
{ h="speed_m_s"
  for car in $SEED_CARS; do h="$h,${car}_seed_listing,${car}_seed_${SEEDS// /,${car}_seed_},${car}_mean,${car}_min,${car}_max"; done
  echo "$h"
  paste -d, "$WORK/seeds-table4_car.dat" <(cut -d, -f2- "$WORK/seeds-table4_car_no_stucki.dat") <(cut -d, -f2- "$WORK/seeds-table3_car.dat")
} > "$OUT/roll_seeds.csv"

S() { echo "$WORK/sweep-$1-$2.dat"; }
gnuplot <<EOF
$GP_HEAD
set xlabel "speed V [m/s]"
set xrange [4:12]
set offsets 0, 0, graph 0.4, 0
set key top left
set output "$OUT/fig13_roll_table4_car.png"
set title "Fig. 13 analogue: max carbody roll, Table 4 100-ton car, class-4 random track, 5 s"
set ylabel "max |carbody roll| from Y0 (YMAX) [deg]"
plot "$(S table4_car listing)" using 1:2 with linespoints lw 2 pt 7 title "with Stucki dampers, listing numerics", \
     "$(S table4_car exact)" using 1:2 with linespoints lw 1 dt 2 pt 6 title "with Stucki dampers, exact numerics", \
     "$(S table4_car_no_stucki listing)" using 1:2 with linespoints lw 2 pt 5 title "without dampers, listing numerics", \
     "$(S table4_car_no_stucki exact)" using 1:2 with linespoints lw 1 dt 2 pt 4 title "without dampers, exact numerics"
set output "$OUT/fig13_roll_listing_car.png"
set title "Fig. 13 analogue: max carbody roll, the listing car (PROGRAM MAIN), class-4 random track, 5 s"
plot "$(S listing_car listing)" using 1:2 with linespoints lw 2 pt 7 title "with Stucki dampers, listing numerics", \
     "$(S listing_car exact)" using 1:2 with linespoints lw 1 dt 2 pt 6 title "with Stucki dampers, exact numerics", \
     "$(S listing_car_no_stucki listing)" using 1:2 with linespoints lw 2 pt 5 title "without dampers, listing numerics", \
     "$(S listing_car_no_stucki exact)" using 1:2 with linespoints lw 1 dt 2 pt 4 title "without dampers, exact numerics"
set output "$OUT/fig14_bounce_table4_car.png"
set title "Fig. 14 analogue: max carbody bounce, Table 4 100-ton car, class-4 random track, 5 s"
set ylabel "max |carbody vertical - Y0| (YMAX) [mm]"
plot "$(S table4_car listing)" using 1:3 with linespoints lw 2 pt 7 title "with Stucki dampers, listing numerics", \
     "$(S table4_car exact)" using 1:3 with linespoints lw 1 dt 2 pt 6 title "with Stucki dampers, exact numerics", \
     "$(S table4_car_no_stucki listing)" using 1:3 with linespoints lw 2 pt 5 title "without dampers, listing numerics", \
     "$(S table4_car_no_stucki exact)" using 1:3 with linespoints lw 1 dt 2 pt 4 title "without dampers, exact numerics"
set output "$OUT/fig14_bounce_listing_car.png"
set title "Fig. 14 analogue: max carbody bounce, the listing car (PROGRAM MAIN), class-4 random track, 5 s"
plot "$(S listing_car listing)" using 1:3 with linespoints lw 2 pt 7 title "with Stucki dampers, listing numerics", \
     "$(S listing_car exact)" using 1:3 with linespoints lw 1 dt 2 pt 6 title "with Stucki dampers, exact numerics", \
     "$(S listing_car_no_stucki listing)" using 1:3 with linespoints lw 2 pt 5 title "without dampers, listing numerics", \
     "$(S listing_car_no_stucki exact)" using 1:3 with linespoints lw 1 dt 2 pt 4 title "without dampers, exact numerics"
set output "$OUT/fig17_roll_70t_vs_100t.png"
set title "Fig. 17 analogue: max carbody roll, 70-ton (Table 3) and 100-ton (Table 4) cars with Stucki dampers"
set ylabel "max |carbody roll| from Y0 (YMAX) [deg]"
plot "$(S table4_car listing)" using 1:2 with linespoints lw 2 pt 7 title "100-ton (Table 4), listing numerics", \
     "$(S table4_car exact)" using 1:2 with linespoints lw 1 dt 2 pt 6 title "100-ton (Table 4), exact numerics", \
     "$(S table3_car listing)" using 1:2 with linespoints lw 2 pt 5 title "70-ton (Table 3), listing numerics", \
     "$(S table3_car exact)" using 1:2 with linespoints lw 1 dt 2 pt 4 title "70-ton (Table 3), exact numerics"
set output "$OUT/fig18_bounce_70t_vs_100t.png"
set title "Fig. 18 analogue: max carbody bounce from Y0, 70-ton and 100-ton cars with Stucki dampers"
set ylabel "max |carbody vertical - Y0| (YMAX) [mm]"
plot "$(S table4_car listing)" using 1:3 with linespoints lw 2 pt 7 title "100-ton (Table 4), listing numerics", \
     "$(S table4_car exact)" using 1:3 with linespoints lw 1 dt 2 pt 6 title "100-ton (Table 4), exact numerics", \
     "$(S table3_car listing)" using 1:3 with linespoints lw 2 pt 5 title "70-ton (Table 3), listing numerics", \
     "$(S table3_car exact)" using 1:3 with linespoints lw 1 dt 2 pt 4 title "70-ton (Table 3), exact numerics"
set output "$OUT/fig18b_abs_vertical_70t_vs_100t.png"
set title "Fig. 18 (absolute): max |carbody vertical| from the nominal position, 70-ton and 100-ton cars"
set ylabel "max |carbody vertical| incl. static sag [mm]"
plot "$(S table4_car listing)" using 1:4 with linespoints lw 2 pt 7 title "100-ton (Table 4), listing numerics", \
     "$(S table4_car exact)" using 1:4 with linespoints lw 1 dt 2 pt 6 title "100-ton (Table 4), exact numerics", \
     "$(S table3_car listing)" using 1:4 with linespoints lw 2 pt 5 title "70-ton (Table 3), listing numerics", \
     "$(S table3_car exact)" using 1:4 with linespoints lw 1 dt 2 pt 4 title "70-ton (Table 3), exact numerics"
set output "$OUT/fig13_roll_seeds_table4_car.png"
set title "Fig. 13, four track realisations: max carbody roll, Table 4 car, listing numerics, 5 s"
set ylabel "max |carbody roll| from Y0 (YMAX) [deg]"
set key top left
plot "$WORK/seeds-table4_car.dat" using 1:7:8 with filledcurves fs transparent solid 0.25 lc rgb "#8000c0" title "with dampers: range over 4 seeds", \
     "$WORK/seeds-table4_car.dat" using 1:6 with linespoints lw 2 pt 7 lc rgb "#8000c0" title "with dampers: mean of 4 seeds", \
     "$WORK/seeds-table4_car_no_stucki.dat" using 1:7:8 with filledcurves fs transparent solid 0.25 lc rgb "#20a0e0" title "without dampers: range over 4 seeds", \
     "$WORK/seeds-table4_car_no_stucki.dat" using 1:6 with linespoints lw 2 pt 5 lc rgb "#20a0e0" title "without dampers: mean of 4 seeds"
set output "$OUT/fig17_roll_seeds_70t_vs_100t.png"
set title "Fig. 17, four track realisations: max carbody roll, 70-ton and 100-ton cars with dampers, listing"
set ylabel "max |carbody roll| from Y0 (YMAX) [deg]"
plot "$WORK/seeds-table4_car.dat" using 1:7:8 with filledcurves fs transparent solid 0.25 lc rgb "#c00000" title "100-ton (Table 4): range over 4 seeds", \
     "$WORK/seeds-table4_car.dat" using 1:6 with linespoints lw 2 pt 7 lc rgb "#c00000" title "100-ton (Table 4): mean of 4 seeds", \
     "$WORK/seeds-table3_car.dat" using 1:7:8 with filledcurves fs transparent solid 0.25 lc rgb "#0050c0" title "70-ton (Table 3): range over 4 seeds", \
     "$WORK/seeds-table3_car.dat" using 1:6 with linespoints lw 2 pt 5 lc rgb "#0050c0" title "70-ton (Table 3): mean of 4 seeds"
set output "$OUT/fig14_rel_bounce_table4_car.png"
set title "Fig. 14, over the wheelsets (r = z carbody - mean z wheelsets): Table 4 car"
set ylabel "max |r - mean r| over t > 0.5 s [mm]"
plot "$(S table4_car listing)" using 1:5 with linespoints lw 2 pt 7 title "with Stucki dampers, listing numerics", \
     "$(S table4_car exact)" using 1:5 with linespoints lw 1 dt 2 pt 6 title "with Stucki dampers, exact numerics", \
     "$(S table4_car_no_stucki listing)" using 1:5 with linespoints lw 2 pt 5 title "without dampers, listing numerics", \
     "$(S table4_car_no_stucki exact)" using 1:5 with linespoints lw 1 dt 2 pt 4 title "without dampers, exact numerics"
set output "$OUT/fig14_rel_bounce_listing_car.png"
set title "Fig. 14, over the wheelsets (r = z carbody - mean z wheelsets): listing car"
plot "$(S listing_car listing)" using 1:5 with linespoints lw 2 pt 7 title "with Stucki dampers, listing numerics", \
     "$(S listing_car exact)" using 1:5 with linespoints lw 1 dt 2 pt 6 title "with Stucki dampers, exact numerics", \
     "$(S listing_car_no_stucki listing)" using 1:5 with linespoints lw 2 pt 5 title "without dampers, listing numerics", \
     "$(S listing_car_no_stucki exact)" using 1:5 with linespoints lw 1 dt 2 pt 4 title "without dampers, exact numerics"
set output "$OUT/fig18_rel_bounce_70t_vs_100t.png"
set title "Fig. 18, over the wheelsets (r = z carbody - mean z wheelsets): 70 and 100 ton"
plot "$(S table4_car listing)" using 1:5 with linespoints lw 2 pt 7 title "100-ton (Table 4), listing numerics", \
     "$(S table4_car exact)" using 1:5 with linespoints lw 1 dt 2 pt 6 title "100-ton (Table 4), exact numerics", \
     "$(S table3_car listing)" using 1:5 with linespoints lw 2 pt 5 title "70-ton (Table 3), listing numerics", \
     "$(S table3_car exact)" using 1:5 with linespoints lw 1 dt 2 pt 4 title "70-ton (Table 3), exact numerics"
EOF

###############################################################################
# 3. Fig. 19: wheel/rail contact forces at 7 m/s, peaks over static
###############################################################################
PEAKS="$OUT/fig19_peaks.csv"
echo "car,numerics,settle_time_s,static_N,static_source,peak_ratio,peak_wheel,peak_N,min_ratio,wheel_lift_time_s" > "$PEAKS"
for car in table4_car table3_car listing_car; do
  for num in listing exact; do
    log "contact forces at 7 m/s: $car, $num numerics"
    rc_ok "$RAILCAR" run "assemblies/$car.toml" --speed 7 --duration 5 --dt 1e-4 --numerics "$num" \
      --settle-time 0 --ramp-in 0 --every 10 --channels 'force.wheel*' --quiet --out "$WORK/f19-$car-$num" > "$WORK/f19-$car-$num.stdout"
    for st in 0 0.05 1; do
      d="$WORK/f19-$car-$num-settle$st"
      rc_ok "$RAILCAR" sweep "assemblies/$car.toml" --speeds 7 --duration 5 --dt 1e-4 --numerics "$num" \
        --settle-time "$st" --ramp-in 0 --jobs 1 --quiet --out "$d" > "$d.stdout"
      src=$(grep -o '"static_load_source": *"[^"]*"' "$WORK/f19-$car-$num/summary.json" | sed 's/.*: *"//; s/"$//; s/,/;/g; s/ (.*//')
      awk -F, -v car="$car" -v num="$num" -v st="$st" -v src="$src" '
        NR == 1 { for (i = 1; i <= NF; i++) { h = $i; sub(/ \[[^]]*\]$/, "", h); idx[h] = i } next }
        { best = -1; for (k in idx) if (k ~ /^metrics\.wheel\..*\.ratio_max$/ && $(idx[k]) + 0 > best) { best = $(idx[k]) + 0; w = k }
          sub(/^metrics\.wheel\./, "", w); sub(/\.ratio_max$/, "", w)
          printf "%s,%s,%s,%.1f,%s,%.4f,%s,%.0f,%.4f,%.4f\n", car, num, st, $(idx["metrics.wheel." w ".static_load_N"]), src,
                 $(idx["metrics.wheel_load_ratio_max"]), w, $(idx["metrics.wheel." w ".force_max_N"]),
                 $(idx["metrics.wheel_load_ratio_min"]), $(idx["metrics.wheel_lift_time_s"]) }' "$d/sweep.csv" >> "$PEAKS"
    done
    # FR1 force and the envelope over the eight wheels, every 10 steps
    awk -F, 'NR == 1 { for (i = 2; i <= NF; i++) if ($i == "force.wheel_front_right_lead [N]") c = i; print "t,fr1_N,max_N,min_N"; next }
             { mx = $2; mn = $2; for (i = 3; i <= NF; i++) { if ($i > mx) mx = $i; if ($i < mn) mn = $i }
               print $1 "," $c "," mx "," mn }' "$WORK/f19-$car-$num/history.csv" > "$WORK/f19-$car-$num.dat"
  done
done
# How prevalent the variations are: over t > 0.5 s, the RMS of F/F_static - 1
# over all eight wheels and samples, and the share of samples (every 10 steps)
# in which some wheel exceeds 1.25 and 1.7 times static.
{ echo "car,numerics,static_N,rms_dev_ratio,share_any_above_1.25,share_any_above_1.7,max_ratio_t_gt_0.5"
  for car in table4_car table3_car listing_car; do for num in listing exact; do
    st=$(awk -F, -v c="$car" -v n="$num" '$1 == c && $2 == n && $3 == 0 { print $4 }' "$PEAKS")
    awk -F, -v car="$car" -v num="$num" -v st="$st" 'NR == 1 || $1 <= 0.5 { next }
      { m++; any125 = 0; any17 = 0
        for (i = 2; i <= NF; i++) { r = $i / st; d = r - 1; ss += d * d; k++; if (r > 1.25) any125 = 1; if (r > 1.7) any17 = 1; if (r > mx) mx = r }
        a125 += any125; a17 += any17 }
      END { printf "%s,%s,%.1f,%.4f,%.4f,%.4f,%.4f\n", car, num, st, sqrt(ss / k), a125 / m, a17 / m, mx }' "$WORK/f19-$car-$num/history.csv"
  done; done
} > "$OUT/fig19_stats.csv"
ST4=$(awk -F, '$1 == "table4_car" && $2 == "listing" && $3 == 0 { print $4 }' "$PEAKS")
ST3=$(awk -F, '$1 == "table3_car" && $2 == "listing" && $3 == 0 { print $4 }' "$PEAKS")
F() { echo "$WORK/f19-$1-$2.dat"; }
gnuplot <<EOF
$GP_HEAD
set xlabel "time t [s]"
set ylabel "wheel/rail contact force [kN]"
set key top right
set xrange [0:5]
set yrange [0:*]
set output "$OUT/fig19_contact_force_fr1.png"
set title "Fig. 19 analogue: front right lead wheel (FR1) contact force at 7 m/s, class-4 track, with dampers"
plot "$(F table4_car listing)" using 1:(\$2/1000) with lines lw 1 lc rgb "#c00000" title "100-ton (Table 4), listing numerics", \
     "$(F table3_car listing)" using 1:(\$2/1000) with lines lw 1 lc rgb "#0050c0" title "70-ton (Table 3), listing numerics", \
     $ST4/1000 with lines lw 2 dt 2 lc rgb "#c00000" title sprintf("100-ton static W/8 = %.1f kN", $ST4/1000), \
     $ST3/1000 with lines lw 2 dt 2 lc rgb "#0050c0" title sprintf("70-ton static W/8 = %.1f kN", $ST3/1000)
set output "$OUT/fig19_contact_force_fr1_exact.png"
set title "Fig. 19 analogue, exact numerics: FR1 contact force at 7 m/s, class-4 track, with dampers"
plot "$(F table4_car exact)" using 1:(\$2/1000) with lines lw 1 lc rgb "#c00000" title "100-ton (Table 4), exact numerics", \
     "$(F table3_car exact)" using 1:(\$2/1000) with lines lw 1 lc rgb "#0050c0" title "70-ton (Table 3), exact numerics", \
     $ST4/1000 with lines lw 2 dt 2 lc rgb "#c00000" title "100-ton static W/8", \
     $ST3/1000 with lines lw 2 dt 2 lc rgb "#0050c0" title "70-ton static W/8"
set output "$OUT/fig19_peak_envelope.png"
set title "Fig. 19: largest of the eight wheel forces over static W/8, 7 m/s (listing numerics)"
set ylabel "max over wheels of F / (W/8) [-]"
set yrange [0:*]
plot "$(F table4_car listing)" using 1:(\$3/$ST4) with lines lw 1 lc rgb "#c00000" title "100-ton (Table 4)", \
     "$(F table3_car listing)" using 1:(\$3/$ST3) with lines lw 1 lc rgb "#0050c0" title "70-ton (Table 3)", \
     1.7 with lines lw 2 dt 2 lc rgb "#c00000" title "1.7 (thesis, 100-ton)", \
     1.25 with lines lw 2 dt 2 lc rgb "#0050c0" title "1.25 (thesis, 70-ton)"
set output "$OUT/fig19_startup.png"
set title "Start-up transient: FR1 contact force over the first 0.3 s at 7 m/s (from the listing's Y0)"
set xrange [0:0.3]
set ylabel "contact force [kN]"
set key top right
plot "$(F table4_car listing)" using 1:(\$2/1000) with lines lw 2 lc rgb "#c00000" title "100-ton (Table 4), listing", \
     "$(F table3_car listing)" using 1:(\$2/1000) with lines lw 2 lc rgb "#0050c0" title "70-ton (Table 3), listing", \
     "$(F listing_car listing)" using 1:(\$2/1000) with lines lw 2 lc rgb "#208020" title "listing car, listing"
EOF

###############################################################################
# 4. Linear modes: the lower-centre roll frequency and V = f x 11.89 m
###############################################################################
# Table 4 and Table 3 cars have no rest under the listing's K*delta law
# (docs/validation.md) and 'railcar modes' takes no --set: a scratch overlay
# raises only the vertical wedge breakaway FRICTV to the listing car's
# 55 000 N so that a rest exists; locked-wedge modes do not depend on FRICTV.
overlay() {  # overlay CAR FRICTV_args -> a file extending assemblies/CAR.toml
  local car=$1 params=$2 f="$WORK/modes-$1.toml"
  {
    echo "extends = \"$ROOT/assemblies/$car.toml\""
    for t in lead trailing; do
      sign=""; [ "$t" = trailing ] && sign="-"
      echo "[[truck]]"; echo "name = \"$t\""; echo "file = \"$ROOT/assemblies/trucks/three_piece_truck.toml\""
      echo "position = [\"$sign\$HALF_LCEN\", 0.0, 0.0]"; echo "parameters = { $params }"
    done
  } > "$f"
  echo "$f"
}
T4P='MW = 1430.0, FRICTV = 55000.0, FRICTL = 22000.0, CRAIL = 17500.0'
T3P='MB = 527.0, IB = 243.0, MS = 350.0, IS = 113.0, MW = 1120.0, IW = 610.0, HALF_LS = 0.865, KSUSV = 3.56e6, KSUSL = 1.63e6, FRICTV = 55000.0, FRICTL = 9000.0, CRAIL = 17500.0'
MODES="$OUT/modes.txt"
: > "$MODES"
for spec in "listing_car|assemblies/listing_car.toml" "listing_car_no_stucki|assemblies/listing_car_no_stucki.toml" "table4_car|$(overlay table4_car "$T4P")" "table3_car|$(overlay table3_car "$T3P")"; do
  car=${spec%%|*}; file=${spec#*|}
  for fr in locked sliding; do
    log "modes $car, friction $fr"
    { echo "### $car, wedges $fr: railcar modes ${file#$ROOT/} --friction $fr"
      rc=0; "$RAILCAR" modes "$file" --friction "$fr" > "$WORK/modes-$car-$fr.txt" 2>&1 || rc=$?
      grep -E "static equilibrium|roll|bounce|pitch|bending" "$WORK/modes-$car-$fr.txt" | grep -v "wheelset\|bolster" | sed "s|$ROOT/||g"
      echo "(exit $rc)"; echo; } >> "$MODES"
  done
done
{ echo "car,friction,lower_centre_roll_hz,critical_speed_m_s (f x 11.89 m)"
  for car in listing_car listing_car_no_stucki table4_car table3_car; do for fr in locked sliding; do
    awk -v car="$car" -v fr="$fr" '/lower-centre roll/ { printf "%s,%s,%s,%.2f\n", car, fr, $2, $2 * 11.89; exit }' "$WORK/modes-$car-$fr.txt"
  done; done
} > "$OUT/roll_critical_speed.csv"

T1=$(date +%s)
{ echo "scripts/studies.sh finished $(date -u '+%Y-%m-%d %H:%M:%S UTC') in $((T1 - T0)) s"
  echo "railcar: $RAILCAR, tree $(git describe --always --dirty 2>/dev/null || echo unknown), jobs $JOBS"
} > "$OUT/run-info.txt"
cat "$OUT/run-info.txt"
du -sh "$OUT"
