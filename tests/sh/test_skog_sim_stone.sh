#!/bin/sh
# A stone under one wheel tilts that bogie arm the right way, by about the
# angle that geometry predicts. The machine drives at 0.3 m/s over one
# paraboloid stone (0.15 m high, 0.45 m base radius) in the track of its
# front-left wheels. When the arm's front wheel (fl1) is on the stone, the
# left front bogie angle (front wheel up positive) must peak positive; when
# its rear wheel (fl2) is, negative. Geometry: the two wheel centres of the
# arm, L = 1.48 m apart, differ in height by
#   D = h - d_on + d_off   (h the stone, d the tyres' centre deflections),
# so the arm turns by asin(D/L) against the ground; the bogie angle is
# against the frame, whose own pitch change (CSV, nose down positive) is
# added. The peaks must match within 10 % + 0.1 deg; the right arm, on flat
# ground, stays within 0.6 deg.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -e "$b/lib/libskog_ode.so" ] || { echo "FAIL: the ODE plug-in is not built: $b/lib/libskog_ode.so"; exit 1; }
m=$top/machines/valmet840.machine
# the machine origin starts at (5.5, 3.0): fl1 at x 5.5 + 2.49, y 3.0 + 1.10
x1=$(awk '/^\[wheel fl1\]/ { w = 1 } w && $1 == "centre" { print $3; exit }' "$m")
x2=$(awk '/^\[wheel fl2\]/ { w = 1 } w && $1 == "centre" { print $3; exit }' "$m")
yl=$(awk '/^\[wheel fl1\]/ { w = 1 } w && $1 == "centre" { print $4; exit }' "$m")
"$b/bin/skog-track" stone -o "$tmp/stone.grid" --length 20 --width 6 --cell 0.02 \
  --x 10 --y "$(awk -v y="$yl" 'BEGIN { print 3.0 + y }')" --height 0.15 --radius 0.45
"$b/bin/skog-sim" --machine "$m" --track "$tmp/stone.grid" --start 5.5,3.0 --heading 0 --speed 0.3 \
  --distance 5 --csv "$tmp/run.csv" --csv-interval 0.02 --quiet

awk -F, -v h=0.15 -v L="$(awk -v a="$x1" -v b="$x2" 'BEGIN { print a - b }')" '
  function asin(x) { return atan2(x, sqrt(1 - x * x)) }
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { d = $(c["distance_m"]); a = $(c["bogie_fl_deg"]); r = $(c["bogie_fr_deg"]); p = $(c["pitch_deg"]) }
  d >= 0.5 && d <= 1.0 { p0 += p; n0++ }
  a > amax { amax = a; pmax = p; on1 = $(c["fl1_deflection_m"]); off1 = $(c["fl2_deflection_m"]) }
  a < amin { amin = a; pmin = p; on2 = $(c["fl2_deflection_m"]); off2 = $(c["fl1_deflection_m"]) }
  { if (r > rmax) rmax = r; if (-r > rmax) rmax = -r }
  END {
    p0 /= n0; k = 180 / 3.14159265358979
    up = asin((h - on1 + off1) / L) * k + (pmax - p0)
    down = -asin((h - on2 + off2) / L) * k + (pmin - p0)
    printf "fl1 on the stone: bogie_fl %+.3f deg, geometry %+.3f deg\n", amax, up
    printf "fl2 on the stone: bogie_fl %+.3f deg, geometry %+.3f deg\n", amin, down
    printf "right arm on flat ground: |bogie_fr| <= %.3f deg\n", rmax
    bad = 0
    if (!(amax > 0 && amax - up <= 0.1 * up + 0.1 && up - amax <= 0.1 * up + 0.1)) { print "FAIL: front wheel on the stone"; bad = 1 }
    if (!(amin < 0 && amin - down <= -0.1 * down + 0.1 && down - amin <= -0.1 * down + 0.1)) { print "FAIL: rear wheel on the stone"; bad = 1 }
    if (!(rmax <= 0.6)) { print "FAIL: the other arm moved"; bad = 1 }
    exit bad
  }' "$tmp/run.csv"
