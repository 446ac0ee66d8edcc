#!/bin/sh
# skog-fit recovers the parameters of a tyre from tables the model itself
# made (docs/skog-fit.md): skog-rig measures a "true" tyre, far from the
# start values (K1 +30 %, K2 -20 %, K_INTERRADIAL +50 %, CONTACT_HALF_WIDTH
# 0.27 m, SUPERELLIPSE_N 3.6), on flat ground, a cleat and for the contact
# area; skog-fit starts from the shipped tyre.
#  - without noise every key comes back to 1 % (in fact to about 1e-8);
#  - with 1 % seeded Gaussian noise on the forces and areas, over three
#    seeds, each key within its band (K1 3 %, K2 20 %, K_INTERRADIAL 4 %,
#    CONTACT_HALF_WIDTH 1 %, SUPERELLIPSE_N 8 %: twice the worst error of 40
#    seeds) and within 4.5 of its own reported standard errors (over 40
#    seeds their RMS z-score is 0.8 to 1.1: the uncertainties are honest).
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
rig=$b/bin/skog-rig
fit=$b/bin/skog-fit
start=$top/tyres/forestry_600_55_26.5_100kPa.tir
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

sed -e 's/^K1  .*/K1 = 24440/' -e 's/^K2  .*/K2 = 87200/' -e 's/^K_INTERRADIAL .*/K_INTERRADIAL = 21150/' \
    -e 's/^SUPERELLIPSE_N .*/SUPERELLIPSE_N = 3.6/' -e 's/^CONTACT_HALF_WIDTH .*/CONTACT_HALF_WIDTH = 0.27/' \
    "$start" >"$tmp/truth.tir"
truth() { # KEY: the true value
  case $1 in K1) echo 24440 ;; K2) echo 87200 ;; K_INTERRADIAL) echo 21150 ;;
    CONTACT_HALF_WIDTH) echo 0.27 ;; SUPERELLIPSE_N) echo 3.6 ;; esac
}

# $1: noise (0: none), $2: seed. Makes the three tables and fits them.
measure_and_fit() {
  noise=""
  [ "$1" = 0 ] || noise="--noise $1"
  "$rig" static --tyre "$tmp/truth.tir" --deflections 0.005:0.08:0.005 $noise --seed "$2" -o "$tmp/flat.csv" --no-png --quiet
  "$rig" static --tyre "$tmp/truth.tir" --ground cleat --deflections 0.005:0.09:0.005 $noise \
    --seed $(($2 + 100)) -o "$tmp/cleat.csv" --no-png --quiet
  "$rig" area --tyre "$tmp/truth.tir" --deflections 0.005:0.08:0.005 $noise --seed $(($2 + 200)) \
    -o "$tmp/area.csv" --no-png --quiet
  # skog-rig names its model area area_superellipse; a planimeter table says area
  sed -i 's/^deflection,load,area_superellipse,/deflection,load,area,/' "$tmp/area.csv"
  "$fit" --data "$tmp/flat.csv" "$tmp/cleat.csv" "$tmp/area.csv" --tyre "$start" -o "$tmp/fit.tir" \
    >"$tmp/report" 2>"$tmp/err" || { cat "$tmp/err"; fail "skog-fit failed (noise $1, seed $2)"; }
  grep -q 'NOT converged' "$tmp/report" && fail "a fit did not converge: $(cat "$tmp/report")"
  [ -s "$tmp/fit.tir" ] && [ -s "$tmp/fit-fit.csv" ] && [ -s "$tmp/fit-fit.png" ] || fail "outputs missing"
  return 0
}

# $1 KEY, $2 band (relative), $3 z limit (0: none). From the fitted file
# and the report's standard error.
check_key() {
  got=$(awk -v k="$1" '$1 == k && $2 == "=" { print $3 }' "$tmp/fit.tir")
  se=$(awk -v k="$1" '$1 == k && NF >= 4 { print $4; exit }' "$tmp/report")
  want=$(truth "$1")
  [ -n "$got" ] && [ -n "$se" ] || fail "$1 missing from the outputs"
  awk -v g="$got" -v w="$want" -v s="$se" -v band="$2" -v zmax="$3" -v k="$1" 'BEGIN {
    rel = (g - w) / w; z = s > 0 ? (g - w) / s : 0
    printf "  %-20s fitted %-14.8g true %-8g error %+.2e, %+.2f std errors\n", k, g, w, rel, z
    if (rel > band || rel < -band) exit 1
    if (zmax > 0 && (z > zmax || z < -zmax)) exit 1 }' || fail "$1 outside its band"
}

echo "noise-free:"
measure_and_fit 0 1
# the pressure the tables state is carried into the file
grep -q '^INFLATION_PRESSURE *= 100000 ' "$tmp/fit.tir" || fail "INFLATION_PRESSURE not carried over"
for k in K1 K2 K_INTERRADIAL CONTACT_HALF_WIDTH SUPERELLIPSE_N; do check_key $k 0.01 0; done
# the fitted file is a tyre skog-rig reads, and it reproduces the table
"$rig" static --tyre "$tmp/fit.tir" --deflections 0.05 -o - --quiet | grep -q '^0.05,' || fail "fitted tyre unusable"

for seed in 1 2 3; do
  echo "1 % noise, seed $seed:"
  measure_and_fit 0.01 $seed
  check_key K1 0.03 4.5
  check_key K2 0.20 4.5
  check_key K_INTERRADIAL 0.04 4.5
  check_key CONTACT_HALF_WIDTH 0.01 0
  check_key SUPERELLIPSE_N 0.08 4.5
  # s, the RMS relative residual, is the noise level: 1 % (the points
  # below 5 % of the largest force count less, so somewhat under)
  s=$(awk '/^  s = / { print $3; exit }' "$tmp/report")
  awk -v s="$s" 'BEGIN { exit !(s > 0.004 && s < 0.015) }' || fail "spring fit s = $s, not about the 1 % noise"
done
echo "test_skog_fit_recover: ok"
