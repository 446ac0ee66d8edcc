#!/bin/sh
# skog-rig's command line (docs/skog-rig.md): --help for every command;
# one-line errors with exit 2 for usage and 1 for failures, naming the file
# and line of a bad table; CSV with its header and units rows and a PNG
# for each test; no output written or clobbered by a run that fails; and,
# through the commands themselves, that the CVODE rig dropped onto flat
# ground settles to the deflection `skog-rig static` gives for the load.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
rig=$b/bin/skog-rig
tyre=$top/tyres/forestry_600_55_26.5_100kPa.tir
cli_tool=skog-rig
. "$top/tests/sh/cli_lib.sh"
is_png() { [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "$1 is not a PNG"; }
# The header row and the units row of a CSV (its first two lines that are
# not comments).
rows() { grep -v '^#' "$1" | head -n 2 | tr '\n' '|'; }

expect 0 "$rig" --help
grep -q 'static|dynamic|area' "$tmp/out" || fail "--help shows no commands"
for cmd in static dynamic area; do
  expect 0 "$rig" $cmd --help
  grep -q "usage: skog-rig $cmd --tyre FILE" "$tmp/out" || fail "$cmd --help shows no usage"
done
expect 2 "$rig"
expect 2 "$rig" bend --tyre "$tyre"
expect 2 "$rig" static
grep -q -- '--tyre FILE is required' "$tmp/err" || fail "missing --tyre not named"
expect 2 "$rig" static --tyre "$tyre" --ground moon
expect 2 "$rig" static --tyre "$tyre" --loads 1,abc
grep -q "'abc' is not a number" "$tmp/err" || fail "bad list: $(cat "$tmp/err")"
expect 2 "$rig" static --tyre "$tyre" --loads 5:1:1
expect 2 "$rig" static --tyre "$tyre" --height 0 --ground cleat
expect 2 "$rig" static --tyre "$tyre" --noise 0.01
grep -q 'needs --deflections' "$tmp/err" || fail "--noise without --deflections: $(cat "$tmp/err")"
expect 2 "$rig" static --tyre "$tyre" --loads 1000 --deflections 0.01
expect 2 "$rig" dynamic --tyre "$tyre" --speed 0
expect 2 "$rig" dynamic --tyre "$tyre" --spin wobbly
expect 2 "$rig" dynamic --tyre "$tyre" --from 1 --to 0
expect 2 "$rig" area --tyre "$tyre" --ground cleat
expect 1 "$rig" static --tyre "$tmp/none.tir"
grep -q 'none.tir: cannot open' "$tmp/err" || fail "missing tyre not named: $(cat "$tmp/err")"

# static: equilibria at each load, CSV rows and PNG
expect 0 "$rig" static --tyre "$tyre" --ground cleat --loads 5000:40000:5000 -o "$tmp/cleat.csv"
grep -q 'KINSOL converged at' "$tmp/out" || fail "static prints no summary"
[ "$(rows "$tmp/cleat.csv")" = 'load,deflection,fz,fx,bisection,kinsol,iterations,step,elements,area_superellipse,area_elements|N,m,N,N,m,-,-,N,-,m2,m2|' ] ||
  fail "static CSV header: $(rows "$tmp/cleat.csv")"
grep -q '^#: test = cleat$' "$tmp/cleat.csv" || fail "static CSV does not say its test"
is_png "$tmp/cleat.png"
# each row: KINSOL's deflection is the bisection's where it converged (to
# 1e-9 m), the force is the load there (to 1e-6 of it); deflections grow
awk -F, '/^[0-9]/ { n++
  if ($6 == 1 && (($2 - $5) > 1e-9 || ($5 - $2) > 1e-9)) { print "KINSOL " $2 " bisection " $5; bad = 1 }
  if ($6 == 1 && (($3 - $1) > 1e-6 * $1 || ($1 - $3) > 1e-6 * $1)) { print "fz " $3 " at load " $1; bad = 1 }
  if (n > 1 && !($2 > prev)) { print "deflection does not grow at " $1; bad = 1 }
  prev = $2; k += $6 }
  END { if (n != 8 || k < 6) { print n " rows, " k " by KINSOL"; bad = 1 }; exit bad }' "$tmp/cleat.csv" ||
  fail "static rows"

# deflection mode, to standard output: a CSV and no PNG
expect 0 "$rig" static --tyre "$tyre" --deflections 0.01,0.02,0.03 -o - --png "$tmp/d.png"
[ "$(grep -c '^0\.0[123],' "$tmp/out")" -eq 3 ] || fail "-o - rows: $(cat "$tmp/out")"
is_png "$tmp/d.png"
expect 0 "$rig" static --tyre "$tyre" --deflections 0.01 -o - --quiet
[ ! -e "$tmp/-.png" ] && [ ! -e "$tmp/skog-rig-static.png" ] || fail "a PNG was drawn for -o -"

# a failure writes nothing and clobbers nothing: a bad measured table, a
# load beyond the tyre
echo keep >"$tmp/keep.csv"
printf '#: test = flat\ndeflection,fz\n0.01,100\n' >"$tmp/bad.csv"
expect 1 "$rig" static --tyre "$tyre" --measured "$tmp/bad.csv" -o "$tmp/keep.csv"
grep -q "bad.csv:3: missing units row" "$tmp/err" || fail "bad table not named with its line: $(cat "$tmp/err")"
expect 1 "$rig" static --tyre "$tyre" --loads 1e7 -o "$tmp/keep.csv"
grep -q 'more than the tyre carries' "$tmp/err" || fail "overload: $(cat "$tmp/err")"
[ "$(cat "$tmp/keep.csv")" = keep ] || fail "a failed run clobbered its output"
[ ! -e "$tmp/keep.png" ] || fail "a failed run wrote a PNG"
ls "$tmp" | grep -q 'tmp' && fail "a temporary was left: $(ls "$tmp")"

# area, with the reconstructed planimeter table drawn beside it
m=$top/tyres/measured/forestry_600_55_26.5_100kPa_area.csv
expect 0 "$rig" area --tyre "$tyre" --measured "$m" -o "$tmp/area.csv"
[ "$(rows "$tmp/area.csv")" = 'load,deflection,area_superellipse,area_elements,elements,mean_pressure,length,width,kinsol|N,m,m2,m2,-,Pa,m,m,-|' ] ||
  fail "area CSV header: $(rows "$tmp/area.csv")"
is_png "$tmp/area.png"
# super-ellipse and element areas grow with load; mean pressure = load /
# A_e where KINSOL found the load (on a step of the curve the tyre's Fz is
# the step's upper side, not the load)
awk -F, '/^[0-9]/ { n++; if (n > 1 && !($3 > a && $4 >= e)) bad = 1; a = $3; e = $4
  p = $1 / $4; if ($9 == 1 && ((p - $6) > 1e-6 * p || ($6 - p) > 1e-6 * p)) bad = 1 }
  END { exit bad || n != 12 }' "$tmp/area.csv" || fail "area rows"
# the measured table is an input: an output that would replace it is
# refused, and the table is left as it was
cp "$m" "$tmp/measured.csv"
expect 1 "$rig" area --tyre "$tyre" --measured "$tmp/measured.csv" -o "$tmp/measured.csv"
grep -q 'measured.csv: is also an input.*would destroy the input' "$tmp/err" || fail "area over its measured table: $(cat "$tmp/err")"
cmp -s "$m" "$tmp/measured.csv" || fail "area replaced its measured table"

# dynamic over the cleat: the force history
expect 0 "$rig" dynamic --tyre "$tyre" --from -0.5 --to 0.5 -o "$tmp/dyn.csv"
[ "$(rows "$tmp/dyn.csv")" = 't,x,z,vz,omega,deflection,fz,fx,my,fz_radial,slip,tyre_deflection,elements,area_elements|s,m,m,m/s,rad/s,m,N,N,N*m,N,-,m,-,m2|' ] ||
  fail "dynamic CSV header: $(rows "$tmp/dyn.csv")"
is_png "$tmp/dyn.png"
awk -F, '/^[0-9]/ { if ($8 < -500) back = 1; if ($8 > 500) fwd = 1 } END { exit !(back && fwd) }' "$tmp/dyn.csv" ||
  fail "over the cleat Fx should push back, then forward"

# dropped onto flat ground, the rig settles where skog-rig static puts the load
for load in 25000 30000; do
  expect 0 "$rig" static --tyre "$tyre" --loads $load -o - --quiet
  ds=$(awk -F, '/^[0-9]/ { print $2 }' "$tmp/out")
  expect 0 "$rig" dynamic --tyre "$tyre" --ground flat --start touch --load $load --from 0 --to 3 \
    -o "$tmp/settle.csv" --no-png --quiet
  dd=$(tail -n 1 "$tmp/settle.csv" | cut -d, -f6)
  # 1e-5 m: 1e-7 m is left of the drop after 3 s; 30 kN sits on a step
  # of the curve, where the hub chatters across it
  awk -v a="$ds" -v b="$dd" 'BEGIN { d = a - b; exit !(d < 1e-5 && d > -1e-5) }' ||
    fail "at $load N the rig settled at $dd m, skog-rig static says $ds m"
  echo "load $load N: static $ds m, dynamic after 3 s $dd m"
done
# a deflection the tyre cannot take (the hub at the ground: the first
# build wrote 1.9e-9 N at 0.7 m as data) is refused, for static and area
for cmd in static area; do
  expect 1 "$rig" $cmd --tyre "$tyre" --deflections 0.1,0.7 -o "$tmp/deep.csv" --no-png
  grep -q "deflection 0.7 m is more than the tyre can take" "$tmp/err" || fail "$cmd 0.7 m: $(cat "$tmp/err")"
  [ ! -e "$tmp/deep.csv" ] || fail "$cmd wrote a table with a bottomed row"
done
# a load whose dead-weight mass is out of range blames --load, not --mass
expect 2 "$rig" dynamic --tyre "$tyre" --load 1e6
grep -q "^skog-rig: --load: 1e+06 N makes a dead-weight mass" "$tmp/err" || fail "--load 1e6: $(cat "$tmp/err")"
echo "test_skog_rig_cli: ok"
