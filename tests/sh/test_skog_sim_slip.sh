#!/bin/sh
# Driving straight on flat ground at 1 m/s against a 30 kN drawbar pull:
#   - the drive force is what is demanded: sum(Fx) = 30 kN within 1 %
#     (the tyre has no rolling resistance on flat ground: the run without
#     the pull is checked for sum(Fx) near 0 first);
#   - each wheel's mean slip is what mu(s) of (14) gives for its own
#     Fx/Fz, within 3 % (mu0 = 0.8 of the grid x MU_SCALE, SLIP_A, SLIP_B
#     from the tyre file): the eight wheels turn at one speed but carry
#     different loads, so their slips differ;
#   - the mean slip over the wheels matches mu^-1(30 kN / weight), the
#     slip of an even share of the pull, within 8 %: the front wheel of each
#     bogie arm pulls more than the rear one (the pull at the pivot's height
#     shifts load on the arm), and mu(s) is concave, so the mean of the
#     uneven slips lies above the even share's (measured: +5 %).
# Means over 6-12 s (after the speed ramp), CSV rows every 0.1 s.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -e "$b/lib/libskog_ode.so" ] || { echo "FAIL: the ODE plug-in is not built: $b/lib/libskog_ode.so"; exit 1; }
tir=$top/tyres/forestry_600_55_26.5_100kPa.tir
key() { awk -v k="$1" '$1 == k && $2 == "=" { print $3 }' "$tir"; }
a=$(key SLIP_A)
bb=$(key SLIP_B)
scale=$(key MU_SCALE)
mu0=$(awk -v s="${scale:-1}" 'BEGIN { print 0.8 * s }')
"$b/bin/skog-track" flat -o "$tmp/flat.grid" --length 30 --width 6 --cell 0.1 --mu 0.8

for pull in 0 30000; do
  "$b/bin/skog-sim" --machine "$top/machines/valmet840.machine" --track "$tmp/flat.grid" --speed 1 \
    --time 12 --drawbar $pull --csv "$tmp/run$pull.csv" --csv-interval 0.1 --summary "$tmp/run$pull.txt" --quiet &
done
wait
weight=$(awk '$1 == "weight_N" { print $2 }' "$tmp/run0.txt")

# mu^-1 on the rising branch by bisection; means per wheel and overall
check='
function mu(s) { return mu0 * (1 - a * s - exp(-b * s)) }
function inv(m,   lo, hi, mid, i) { lo = 0; hi = log(b / a) / b; for (i = 0; i < 100; i++) { mid = (lo + hi) / 2; if (mu(mid) < m) lo = mid; else hi = mid }; return mid }
NR == 1 { for (i = 1; i <= NF; i++) { col[$i] = i; if ($i ~ /_fx_N$/) { w = $i; sub(/_fx_N$/, "", w); names[++nw] = w } }; next }
$1 >= 6 { n++; for (k = 1; k <= nw; k++) { fx[k] += $(col[names[k] "_fx_N"]); fz[k] += $(col[names[k] "_fz_N"]); sl[k] += $(col[names[k] "_slip"]) } }
END {
  bad = 0; tfx = 0; tsl = 0
  for (k = 1; k <= nw; k++) {
    tfx += fx[k] / n; tsl += sl[k] / n
    if (pull > 0) {
      s = sl[k] / n; p = inv(fx[k] / fz[k])
      printf "  %s: Fx/Fz %.4f, slip %.5f, mu^-1(Fx/Fz) %.5f (%+.2f %%)\n", names[k], fx[k] / fz[k], s, p, 100 * (s - p) / p
      if (!((s - p) / p <= 0.03 && (p - s) / p <= 0.03)) bad = 1
    }
  }
  printf "pull %5d N: sum Fx %.1f N", pull, tfx
  if (pull == 0) { print ""; if (!(tfx < 300 && tfx > -300)) { print "FAIL: sum Fx without a pull is not near 0"; exit 1 }; exit bad }
  e = (tfx - pull) / pull; printf " (%+.2f %% of the pull)\n", 100 * e
  if (!(e <= 0.01 && e >= -0.01)) { print "FAIL: the drive force is not the pull"; bad = 1 }
  ms = tsl / nw; p = inv(pull / weight)
  printf "mean slip %.5f, mu^-1(pull / weight = %.4f) = %.5f (%+.2f %%)\n", ms, pull / weight, p, 100 * (ms - p) / p
  if (!((ms - p) / p <= 0.08 && (p - ms) / p <= 0.08)) { print "FAIL: mean slip"; bad = 1 }
  if (bad) print "FAIL: slip does not match mu(s)"
  exit bad
}'
status=0
for pull in 0 30000; do
  awk -F, -v mu0="$mu0" -v a="$a" -v b="$bb" -v pull=$pull -v weight="$weight" "$check" "$tmp/run$pull.csv" || status=1
done
exit $status
