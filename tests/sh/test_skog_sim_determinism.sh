#!/bin/sh
# The same input gives a bit-identical CSV; dt = 1 ms and 2 ms are both
# stable. A laden machine drives 4 s over a stony track (paraboloid stones
# 0.1-0.3 m made by skog-track): twice at dt = 1 ms (the CSVs must be the
# same bytes), once at dt = 2 ms. Stable means: the run ends normally (no
# divergence), the mean of sum(Fz) over the drive is the weight within 3 %
# (the stones' ups and downs average out; a ringing or sinking model does
# not), no tyre load exceeds 8 times the static share, and the 2 ms run
# travels the same distance as the 1 ms run within 2 %.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -e "$b/lib/libskog_ode.so" ] || { echo "FAIL: the ODE plug-in is not built: $b/lib/libskog_ode.so"; exit 1; }
"$b/bin/skog-track" stones -o "$tmp/stones.grid" --length 16 --width 5 --cell 0.02 --count 30 \
  --hmin 0.1 --hmax 0.3 --seed 7
run() {
  dt=$1 name=$2
  shift 2
  "$b/bin/skog-sim" --machine "$top/machines/valmet840.machine" --track "$tmp/stones.grid" --speed 1 \
    --payload 12000 --time 5 --dt "$dt" --csv "$tmp/$name.csv" --csv-interval 0.01 \
    --summary "$tmp/$name.txt" --quiet "$@"
}
run 0.001 a &
run 0.001 b &
wait
run 0.001 t --threads 3
run 0.002 c
cmp "$tmp/a.csv" "$tmp/b.csv" || { echo "FAIL: the same input gave different CSVs"; exit 1; }
echo "same input: identical CSVs ($(wc -c <"$tmp/a.csv") bytes)"
cmp "$tmp/a.csv" "$tmp/t.csv" || { echo "FAIL: the tyres on 3 threads gave a different CSV"; exit 1; }
echo "tyres on 3 threads: the same CSV as on one"
status=0
for r in a c; do
  w=$(awk '$1 == "weight_N" { print $2 }' "$tmp/$r.txt")
  awk -F, -v w="$w" -v r=$r '
    NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "sum_fz_N") c = i; if ($i ~ /_fz_N$/ && $i != "sum_fz_N") f[++nf] = i }; next }
    $1 >= 1 { s += $c; n++; for (k = 1; k <= nf; k++) if ($f[k] > peak) peak = $f[k] }
    END {
      m = s / n; e = (m - w) / w
      printf "dt %s: mean sum Fz %.0f N (weight %.0f N, %+.2f %%), peak tyre load %.1f x static, distance %s m\n",
        r == "a" ? "1 ms" : "2 ms", m, w, 100 * e, peak / (w / nf), last
      if (!(e <= 0.03 && e >= -0.03)) { print "FAIL: sum Fz"; exit 1 }
      if (!(peak <= 8 * w / nf)) { print "FAIL: a tyre load beyond 8 x static"; exit 1 }
    }
    { last = $2 }' "$tmp/$r.csv" || status=1
done
awk -v a="$(awk '$1 == "distance_m" { print $2 }' "$tmp/a.txt")" -v c="$(awk '$1 == "distance_m" { print $2 }' "$tmp/c.txt")" 'BEGIN {
  e = (c - a) / a; printf "distance: %.3f m at 1 ms, %.3f m at 2 ms (%+.2f %%)\n", a, c, 100 * e
  if (!(e <= 0.02 && e >= -0.02)) { print "FAIL: the 2 ms run went elsewhere"; exit 1 } }' || status=1
exit $status
