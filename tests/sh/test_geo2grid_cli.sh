#!/bin/sh
# geo2grid's command line: --help, exit statuses, one-line errors, info,
# the track frame, the C1 scheme beating linear through the tool, and that
# a failed run leaves no output (not even a temporary file).
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
g2g=$BUILD/bin/geo2grid
synth=$BUILD/geo2grid/g2g_synth
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
check() { # message, then a condition that must hold
  msg=$1
  shift
  if ! "$@"; then echo "FAIL: $msg"; exit 1; fi
}

"$g2g" --help >"$t/help"
check "--help names the usage" grep -q '^usage: geo2grid \[OPTIONS\] INPUT... -o OUTPUT.grid' "$t/help"
check "--help names info" grep -q 'geo2grid info GRID' "$t/help"
"$g2g" --version | grep -q '^geo2grid [0-9]'

# Usage errors: exit 2 and one line.
set +e
"$g2g" 2>"$t/err"; rc=$?
set -e
check "no arguments: exit 2 ($rc)" [ $rc -eq 2 ]
check "no arguments: one line" [ "$(wc -l <"$t/err")" -eq 1 ]
set +e
"$g2g" --bogus x.xyz -o "$t/x.grid" 2>"$t/err"; rc=$?
set -e
check "unknown option: exit 2" [ $rc -eq 2 ]
check "unknown option: named" grep -q "unknown option --bogus" "$t/err"
set +e
printf '0 0 0\n1 0 0\n0 1 1\n' >"$t/ok.xyz"
"$g2g" --mu 1e308 "$t/ok.xyz" -o "$t/x.grid" 2>"$t/err"; rc=$?
set -e
check "--mu beyond the grid's limit: exit 2 ($rc)" [ $rc -eq 2 ]
check "--mu beyond the grid's limit: named at the option ($(cat "$t/err"))" \
  grep -qx "geo2grid: --mu: 1e308 is outside 0..100 (the grid's limit)" "$t/err"
set +e
"$g2g" "$t/missing.xyz" -o "$t/x.grid" 2>"$t/err"; rc=$?
set -e
check "missing input: exit 1" [ $rc -eq 1 ]
check "missing input: message" grep -q "missing.xyz: cannot open" "$t/err"

# A survey of the stone field, linear and cubic; both grids against the
# analytic surface: the C1 scheme must be the more accurate in height and
# slope (RMS over the 1251 x 251 nodes).
"$synth" survey >"$t/s.xyz"
"$g2g" --quiet --interp linear "$t/s.xyz" -o "$t/lin.grid"
"$g2g" --quiet "$t/s.xyz" -o "$t/ct.grid"
lin=$("$synth" error "$t/lin.grid")
ct=$("$synth" error "$t/ct.grid")
echo "linear: $lin"
echo "cubic:  $ct"
field() { echo "$1" | awk -v k="$2" '{for (i = 1; i < NF; i++) if ($i == k) print $(i + 1)}'; }
check "C1 height error below linear's" \
  [ "$(echo "$(field "$ct" height_rms_mm) < $(field "$lin" height_rms_mm)" | bc)" -eq 1 ]
check "C1 slope error below linear's" \
  [ "$(echo "$(field "$ct" slope_rms) < $(field "$lin" slope_rms)" | bc)" -eq 1 ]

# info: size, extent, spacing, height range and provenance.
"$g2g" info "$t/ct.grid" >"$t/info"
check "info: size" grep -q '^size: *1251 x 251 nodes' "$t/info"
check "info: spacing" grep -q '^spacing: *dx 0.02 m, dy 0.02 m' "$t/info"
check "info: extent" grep -q '^extent: *x 0.0000 .. 25.0000' "$t/info"
check "info: height" grep -q '^height: ' "$t/info"
check "info: provenance names the input" grep -q "inputs: $t/s.xyz (xyz, " "$t/info"
check "info: provenance names the frame" grep -q 'frame: survey: x = easting (Geodimeter 38), y = northing (37)' "$t/info"
check "info: provenance names the interpolation" grep -q 'interpolation: Clough-Tocher' "$t/info"
set +e
"$g2g" info "$t/s.xyz" >/dev/null 2>"$t/err"; rc=$?
set -e
check "info on a non-grid: exit 1" [ $rc -eq 1 ]

# Nodes outside the survey: filled and counted, or refused, and then no
# file at all is left behind.
"$g2g" --quiet --crop -1,26,-1,6 "$t/s.xyz" -o "$t/wide.grid"
"$g2g" info "$t/wide.grid" >"$t/info"
# 1351 x 351 nodes, of which 1251 x 251 are inside the survey's rectangle
check "outside nodes counted" grep -q "outside: $((1351 * 351 - 1251 * 251)) nodes outside the surveyed area, filled" "$t/info"
set +e
"$g2g" --quiet --outside refuse --crop -1,26,-1,6 "$t/s.xyz" -o "$t/refused.grid" --png "$t/refused.png" 2>"$t/err"
rc=$?
set -e
check "--outside refuse: exit 1" [ $rc -eq 1 ]
check "--outside refuse: says how many" grep -q "$((1351 * 351 - 1251 * 251)) of $((1351 * 351)) grid nodes lie outside" "$t/err"
check "--outside refuse: no output" [ ! -e "$t/refused.grid" ] && [ ! -e "$t/refused.png" ]
check "no temporary files left" [ -z "$(ls -a "$t" | grep '\.tmp-' || true)" ]
# An existing output survives a failed run untouched.
cp "$t/ct.grid" "$t/keep.grid"
set +e
"$g2g" --quiet --outside refuse --crop -1,26,-1,6 "$t/s.xyz" -o "$t/keep.grid" 2>/dev/null
set -e
check "a failed run leaves the old file" cmp -s "$t/ct.grid" "$t/keep.grid"

# The track frame from two surveyed points' names (track 5).
"$g2g" --quiet --friction-table "$here/tracks/codes.txt" $(cat "$here/tracks/track5.options") \
  "$here/tracks/track5.job" -o "$t/t5.grid" --png "$t/t5.png"
"$g2g" info "$t/t5.grid" >"$t/info"
check "track frame: extent" grep -q '^extent: *x 0.0000 .. 25.0000 (25.0000 m), y -2.2500 .. 2.2500' "$t/info"
check "track frame: provenance" grep -q 'frame: track: origin at easting 1024.40' "$t/info"
check "track frame: friction from codes" grep -q '^friction: *0.5 .. 0.7' "$t/info"
check "png signature" [ "$(head -c 8 "$t/t5.png" | od -An -c | tr -d ' ')" = '211PNG\r\n032\n' ]
# The same frame from an angle and an origin.
"$g2g" --quiet --axis 30 --origin 1000,5000 "$here/tracks/track1.job" -o "$t/angle.grid"
"$g2g" info "$t/angle.grid" | grep -q 'x axis 30.000000 deg counter-clockwise from easting'
set +e
"$g2g" --axis A0,NOPE "$here/tracks/track5.job" -o "$t/x.grid" 2>"$t/err"; rc=$?
set -e
check "--axis with an unknown point: exit 1" [ $rc -eq 1 ]
check "--axis with an unknown point: named" grep -q "no surveyed point is named 'NOPE'" "$t/err"

# Smoothing is recorded; the default friction without codes.
"$g2g" --quiet --smooth 0.2,2 "$t/s.xyz" -o "$t/sm.grid"
"$g2g" info "$t/sm.grid" | grep -q 'smoothing: epsilon 0.2, 2 passes'
echo "ok"
