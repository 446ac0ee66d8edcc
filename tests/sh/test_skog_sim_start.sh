#!/bin/sh
# The machine starts at rest (tools/skog-sim/sim_start.c): at t = 0 the
# tyres carry the weight, and nothing bounces after.
# - Flat ground, without and with 12 t payload: at t = 0 the sum of the
#   tyres' Fz (tyre frames) and of their vertical forces equal the weight
#   within 1 %.
# - Track 5 (stones): the vertical forces equal the weight within 1 % at
#   t = 0, and parked they stay within 1 % for the first second (a dropped
#   machine swings by tens of per cent). The tyre-frame Fz do not (each is
#   normal to the ground under its tyre): the summary's start_vertical_N
#   splits the vertical sum into the Fz's vertical parts and friction's,
#   which close to 0.01 % of the weight.
# - Track 5 under the assumed forest soil, laden: the start settles (no
#   body faster than 1e-4 m/s for 200 steps) in fewer than 6000 steps,
#   and the vertical forces equal the weight within 1 % at t = 0. It never
#   settled before the soil's leading edge kept its side at rest
#   (tyre_slip.c): 60000 steps, the front left bogie still rocking at
#   1.2e-2 m/s; it takes about 2100 now, as the hard track's 2400.
# - Flat ground under Wong's sandy loam, laden: the start completes (the
#   ring's Newton steps on soil cycled between an element lifted off its
#   rebounded surface and one on the virgin curve, "did not converge" at
#   t = 0.09 s of relaxation) with the vertical forces the weight within 1 %.
# - The summary's per-wheel peak and mean Fz are skog-log stats' max and
#   mean of fz[i] over the run's log, to the summary's rounding: both are
#   over every step.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
sim() { "$b/bin/skog-sim" --machine "$top/machines/valmet840.machine" --quiet "$@"; }
"$b/bin/skog-track" flat -o "$tmp/flat.grid" --length 14 --width 5 --cell 0.05
track5=$b/tracks/track5.grid
[ -f "$track5" ] || fail "$track5 is not built"

# check CSV WEIGHT TOLERANCE_FZ TOLERANCE_VERTICAL [UNTIL_S]: the t = 0 row,
# and the vertical sum of every row up to UNTIL_S.
check() {
  awk -F, -v w="$2" -v tf="$3" -v tv="$4" -v until="${5:-0}" -v what="$6" '
    NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "sum_fz_N") c = i; if ($i == "sum_vertical_N") v = i }; next }
    NR == 2 {
      if ($1 != 0) { print "FAIL: the first row is at t = " $1; exit 1 }
      ef = ($c - w) / w; ev = ($v - w) / w
      printf "%s: weight %.1f N, at t = 0 sum Fz %.1f N (%+.3f %%), vertical %.1f N (%+.3f %%)\n", what, w, $c, 100 * ef, $v, 100 * ev
      if (tf > 0 && (ef > tf || ef < -tf)) { print "FAIL: sum Fz at t = 0 is off the weight"; exit 1 }
      if (ev > tv || ev < -tv) { print "FAIL: the vertical sum at t = 0 is off the weight"; exit 1 }
    }
    $1 <= until { e = ($v - w) / w; if (e < 0) e = -e; if (e > worst) worst = e }
    END {
      if (until > 0) {
        printf "%s: parked, worst vertical sum over 0-%g s %+.3f %% of the weight\n", what, until, 100 * worst
        if (worst > tv) { print "FAIL: the parked machine does not stay at rest"; exit 1 }
      }
    }' "$1"
}

for payload in 0 12000; do
  sim --track "$tmp/flat.grid" --speed 0 --time 0.2 --payload $payload --csv "$tmp/flat.csv" --summary "$tmp/flat.txt"
  w=$(awk '$1 == "weight_N" { print $2 }' "$tmp/flat.txt")
  grep -q '^start  *at rest' "$tmp/flat.txt" || fail "the summary does not say it started at rest"
  check "$tmp/flat.csv" "$w" 0.01 0.01 0 "flat, $payload kg"
done

sim --track "$track5" --speed 0 --time 1 --payload 12000 --csv "$tmp/t5.csv" --summary "$tmp/t5.txt"
w=$(awk '$1 == "weight_N" { print $2 }' "$tmp/t5.txt")
check "$tmp/t5.csv" "$w" 0 0.01 1 "track 5, 12000 kg"
# Why the tyre-frame sum is not the weight on track 5: each Fz is normal
# to the ground under its tyre; its vertical part (Fz times the slope's
# cosine) and friction's (Fx, Fy along their axes of the tyre frame,
# model.md §1) add up to the vertical sum, which is the weight.
awk -v w="$w" '$1 == "start_sum_fz_N" { fz = $2 }
  $1 == "start_vertical_N" { v = $2; n = $4; f = $12; rest = $14 + 0; slope = $17 }
  END {
    printf "track 5, 12000 kg: sum Fz %.1f N (%+.2f %% of the weight) = vertical %.1f N: normal %.1f N (%+.2f %%) + friction %.1f N (%+.2f %%), %+.1f N left; steepest ground %s deg\n",
      fz, 100 * (fz - w) / w, v, n, 100 * (n - w) / w, f, 100 * f / w, rest, slope
    if (v == "" || n == "" || f == "") { print "FAIL: no start_vertical_N line"; exit 1 }
    if (rest > 0.0001 * w || rest < -0.0001 * w) { print "FAIL: the vertical sum is not its normal and friction parts"; exit 1 }
    if ((fz - w) / w > -0.01) { print "FAIL: the tyre-frame sum is within 1 % here: the test no longer shows the slopes"; exit 1 }
  }' "$tmp/t5.txt" || exit 1

sim --track "$track5" --soil "$top/soils/forest_till_assumed.soil" --speed 0 --time 0.01 \
  --payload 12000 --csv "$tmp/t5soil.csv" --summary "$tmp/t5soil.txt"
w=$(awk '$1 == "weight_N" { print $2 }' "$tmp/t5soil.txt")
steps=$(awk '$1 == "start" { print $4 }' "$tmp/t5soil.txt")
echo "track 5 on soil, 12000 kg: $(grep '^start  *at rest' "$tmp/t5soil.txt" | sed 's/^start  *//')"
[ "$steps" -lt 6000 ] || fail "on soil the start took $steps steps to settle"
check "$tmp/t5soil.csv" "$w" 0 0.01 0 "track 5 on soil, 12000 kg"

sim --track "$tmp/flat.grid" --soil "$top/soils/sandy_loam_lll_15.soil" --speed 0 --time 0.01 \
  --payload 12000 --csv "$tmp/loam.csv" --summary "$tmp/loam.txt" || fail "sandy loam: the start failed"
check "$tmp/loam.csv" "$w" 0 0.01 0 "flat under sandy loam, 12000 kg"

# The summary against skog-log stats of the same run.
sim --track "$track5" --speed 1 --follow-line --time 3 --payload 12000 --summary "$tmp/run.txt" --lcm "$tmp/run.lcm"
"$b/bin/skog-log" stats "$tmp/run.lcm" SKOG_TYRES >"$tmp/stats.txt"
awk 'FNR == NR { if ($1 ~ /^fz\[/) { i = substr($1, 4) + 0; mean[i] = $4; max[i] = $5 }; next }
  /^wheel / { on = 1; next }
  on && NF == 9 { k = n++; dp = $2 - max[k]; dm = $3 - mean[k]
    if (dp < -0.5 || dp > 0.5 || dm < -0.5 || dm > 0.5) {
      printf "FAIL: wheel %s: summary peak %s mean %s, skog-log max %s mean %s\n", $1, $2, $3, max[k], mean[k]; bad = 1 } }
  on && NF != 9 { on = 0 }
  END { if (n != 8) { print "FAIL: " n " wheels in the summary"; exit 1 }
        if (bad) exit 1
        print "summary peak and mean Fz = skog-log stats max and mean, all 8 wheels" }' "$tmp/stats.txt" "$tmp/run.txt"
