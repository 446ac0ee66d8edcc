#!/bin/sh
# No energy gain in an undamped drop. The parked machine falls 0.3 m onto
# flat ground and bounces for 3 s with the tyres' radial damping off
# (C_RADIAL = 0). Energy = kinetic + potential of all bodies (the CSV's
# energy_J, every step); while any tyre touches, some of it sits in the
# tyre springs, so only rows with every wheel in the air (sum Fz = 0) are
# compared with the start. ODE's integrator loses exactly m g^2 dt^2 / 2 per
# step in free flight (semi-implicit Euler); that known loss is added back
# so that it cannot hide a gain. Checks:
#   - frictionless tyre (MU_SCALE = 0: radial springs only, a conservative
#     force): the gain is the time step's error, not the model's: at most
#     5 % of m g h at dt = 1 ms, and at dt = 0.5 ms at most 0.6 of that
#     (first order: it vanishes as dt -> 0);
#   - with friction (default tangential damping): at most 2 % of m g h.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -e "$b/lib/libskog_ode.so" ] || { echo "FAIL: the ODE plug-in is not built: $b/lib/libskog_ode.so"; exit 1; }
"$b/bin/skog-track" flat -o "$tmp/flat.grid" --length 14 --width 5 --cell 0.05

# $1 name, $2 dt, the rest extra options; prints the gain as a fraction of m g h
gain() {
  name=$1 dt=$2
  shift 2
  "$b/bin/skog-sim" --machine "$top/machines/valmet840.machine" --track "$tmp/flat.grid" --speed 0 \
    --time 3 --drop 0.3 --dt "$dt" --tyre-set C_RADIAL=0 "$@" --csv "$tmp/$name.csv" --csv-interval "$dt" \
    --summary "$tmp/$name.txt" --quiet
  awk -F, -v dt="$dt" -v m="$(awk '$1 == "mass_kg" { print $2 }' "$tmp/$name.txt")" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    NR == 2 { e0 = $(c["energy_J"]) }
    $(c["sum_fz_N"]) == 0 {
      nf++; e = $(c["energy_J"]) + 0.5 * m * 9.81 * 9.81 * dt * dt * nf
      if (touched && e - e0 > g) g = e - e0
    }
    $(c["sum_fz_N"]) > 0 { touched = 1 }
    END { if (!touched) { print "nan"; exit 1 }; printf "%.6f\n", g / (m * 9.81 * 0.3) }' "$tmp/$name.csv"
}
g1=$(gain radial1 0.001 --tyre-set MU_SCALE=0)
g2=$(gain radial05 0.0005 --tyre-set MU_SCALE=0)
g3=$(gain friction 0.001)
awk -v g1="$g1" -v g2="$g2" -v g3="$g3" 'BEGIN {
  printf "frictionless, dt 1 ms:   gain %.3f %% of m g h (limit 5 %%)\n", 100 * g1
  printf "frictionless, dt 0.5 ms: gain %.3f %% of m g h (limit 0.6 x the 1 ms gain)\n", 100 * g2
  printf "with friction, dt 1 ms:  gain %.3f %% of m g h (limit 2 %%)\n", 100 * g3
  bad = 0
  if (!(g1 <= 0.05)) { print "FAIL: frictionless gain at 1 ms"; bad = 1 }
  if (!(g2 <= 0.6 * g1 || g2 <= 0.001)) { print "FAIL: the gain does not shrink with dt"; bad = 1 }
  if (!(g3 <= 0.02)) { print "FAIL: gain with friction"; bad = 1 }
  exit bad }'
