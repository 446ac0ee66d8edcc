#!/bin/sh
# Static equilibrium on flat ground: after settling, the tyres' vertical
# forces add up to the machine's weight within 0.5 %, without and with a
# 12 t payload. The machine is parked (brakes on) and settles for 8 s; the
# check is on the mean of sum(Fz) over the last second (the CSV at 10 ms),
# so that a residual ringing of the bogies cannot pass or fail it by phase.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -e "$b/lib/libskog_ode.so" ] || { echo "FAIL: the ODE plug-in is not built: $b/lib/libskog_ode.so"; exit 1; }
"$b/bin/skog-track" flat -o "$tmp/flat.grid" --length 14 --width 5 --cell 0.05

for payload in 0 12000; do
  "$b/bin/skog-sim" --machine "$top/machines/valmet840.machine" --track "$tmp/flat.grid" --speed 0 \
    --time 8 --payload $payload --csv "$tmp/run.csv" --summary "$tmp/run.txt" --quiet
  weight=$(awk '$1 == "weight_N" { print $2 }' "$tmp/run.txt")
  awk -F, -v w="$weight" -v p=$payload '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == "sum_fz_N") c = i; next }
    $1 >= 7 { s += $c; n++ }
    END {
      m = s / n; e = (m - w) / w
      printf "payload %5d kg: weight %.1f N, mean sum Fz over 7-8 s %.1f N, error %+.4f %%\n", p, w, m, 100 * e
      if (e < 0) e = -e
      if (!(e <= 0.005)) { print "FAIL: sum Fz differs from the weight by more than 0.5 %"; exit 1 }
    }' "$tmp/run.csv"
done
