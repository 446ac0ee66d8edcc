#!/bin/sh
# skog-fit's command line and its measured tables (docs/skog-fit.md,
# docs/formats/tables.md): bad tables (non-monotone, empty, missing units
# header, not numbers, a misspelt attribute, a unit of the wrong kind, no
# test) each get one line naming the file and the line; tables at two
# pressures are refused; a failed fit writes nothing; the shipped
# reconstructed tables fit and the result is a tyre file that loads.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
fit=$b/bin/skog-fit
rig=$b/bin/skog-rig
m=$top/tyres/measured
cli_tool=skog-fit
. "$top/tests/sh/cli_lib.sh"
# $1: table text, $2: the message skog-fit must give (after "skog-fit: ")
bad_table() {
  printf "$1" >"$tmp/t.csv"
  expect 1 "$fit" --data "$tmp/t.csv" -o "$tmp/out.tir"
  [ "$(cat "$tmp/err")" = "skog-fit: $tmp/$2" ] || fail "got '$(cat "$tmp/err")', expected 'skog-fit: $tmp/$2'"
  [ ! -e "$tmp/out.tir" ] || fail "a failed fit wrote its output"
}

expect 0 "$fit" --help
grep -q 'usage: skog-fit --data TABLE... -o OUT.tir' "$tmp/out" || fail "--help shows no usage"
expect 2 "$fit"
expect 2 "$fit" --data "$m/forestry_600_55_26.5_100kPa_flat.csv"
grep -q -- '-o OUT.tir is required' "$tmp/err" || fail "missing -o not named"
expect 2 "$fit" --data -o "$tmp/x.tir"
expect 2 "$fit" --data "$m/forestry_600_55_26.5_100kPa_flat.csv" -o "$tmp/x.tir" --fit K9
expect 1 "$fit" --data "$m/forestry_600_55_26.5_100kPa_flat.csv" -o "$tmp/x.tir" --fit SUPERELLIPSE_N
grep -q 'SUPERELLIPSE_N: no contact-area table' "$tmp/err" || fail "--fit without data: $(cat "$tmp/err")"
expect 1 "$fit" --data "$tmp/none.csv" -o "$tmp/x.tir"
grep -q 'none.csv: cannot open' "$tmp/err" || fail "missing table not named"

# the bad tables of the format, each named with its line
bad_table '' 't.csv:1: empty table: no header row'
bad_table '#: test = flat\n# nothing else\n' 't.csv:2: empty table: no header row'
bad_table '#: test = flat\ndeflection,fz\nm,N\n' 't.csv:3: no data rows after the units row (line 3)'
bad_table '#: test = flat\ndeflection,fz\n0.01,100\n0.02,400\n' \
  "t.csv:3: missing units row: found the number '0.01' where the unit of 'deflection' belongs (the line after the header names a unit for each column)"
bad_table '#: test = flat\ndeflection,fz\nmm,kN\n10,1\n20,3\n15,2\n' \
  't.csv:6: deflection: 15 mm is not greater than 20 mm on line 5: the first column must increase'
bad_table '#: test = flat\ndeflection,fz\nmm,kN\n10,1\n20,three\n' "t.csv:5: fz: 'three' is not a number"
bad_table '#: test = flat\ndeflection,fz\nmm,mm\n10,1\n' "t.csv:3: fz: unit 'mm' is not a force (for example 'N')"
bad_table '#: test = flat\ndeflection,load\nmm,kN\n10,1\n' "t.csv:2: no column 'fz' (the header has: deflection, load)"
bad_table '#: test = flat\n#: heigth = 50 mm\ndeflection,fz\nmm,kN\n10,1\n' \
  't.csv:2: heigth: unknown attribute (known: test, height, offset, mu, pressure, source, tyre, noise, seed, note)'
bad_table 'deflection,fz\nmm,kN\n10,1\n' "t.csv:1: no '#: test = ...' attribute (flat, step, cleat or area)"
bad_table '#: test = hill\ndeflection,fz\nmm,kN\n10,1\n' "t.csv:1: test: 'hill' is not flat, step, cleat or area"
bad_table '#: test = cleat\n#: height = 5 m\ndeflection,fz\nmm,kN\n10,1\n' \
  't.csv:2: height: 5 m is out of range: must be in (0, 1] m'
bad_table '#: test = area\ndeflection,area\nmm,cm2\n10,0\n' 't.csv:4: area: must be > 0'
bad_table '#: test = flat\ndeflection,fz\nmm,kN\n10,0\n20,0\n' 't.csv:3: fz: every value is zero: nothing to fit to'
# a dynamic run is not a table to fit to
"$rig" dynamic --tyre "$top/tyres/forestry_600_55_26.5_100kPa.tir" --from 0 --to 0.02 -o "$tmp/dyn.csv" --no-png --quiet
expect 1 "$fit" --data "$tmp/dyn.csv" -o "$tmp/out.tir"
grep -q 'dyn.csv:[0-9]*: test: a dynamic run is not a table' "$tmp/err" || fail "dynamic table: $(cat "$tmp/err")"

# one tyre at one pressure
expect 1 "$fit" --data "$m/forestry_600_55_26.5_100kPa_flat.csv" "$m/forestry_600_55_26.5_200kPa_cleat.csv" -o "$tmp/out.tir"
grep -q '200kPa_cleat.csv:7: pressure: 200 kPa differs from 100 kPa' "$tmp/err" || fail "pressures: $(cat "$tmp/err")"
[ ! -e "$tmp/out.tir" ] || fail "a refused fit wrote its output"

# the shipped, reconstructed tables fit; the file loads in skog-rig
for p in 100 200 300; do
  expect 0 "$fit" --data "$m/forestry_600_55_26.5_${p}kPa_flat.csv" "$m/forestry_600_55_26.5_${p}kPa_cleat.csv" \
    "$m/forestry_600_55_26.5_${p}kPa_area.csv" --tyre "$top/tyres/forestry_600_55_26.5_${p}kPa.tir" -o "$tmp/fit$p.tir"
  grep -q 'springs from 2 tables.*converged' "$tmp/out" || fail "$p kPa spring fit: $(cat "$tmp/out")"
  grep -q 'contact area from 1 table.*converged' "$tmp/out" || fail "$p kPa area fit"
  grep -q "^INFLATION_PRESSURE *= ${p}000 " "$tmp/fit$p.tir" || fail "$p kPa: pressure not carried"
  [ "$(head -c 4 "$tmp/fit$p-fit.png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "no PNG"
  head -n 1 "$tmp/fit$p-fit.csv" | grep -q '^file,line,quantity,deflection,measured,fitted,residual$' || fail "residual CSV header"
  "$rig" static --tyre "$tmp/fit$p.tir" --loads 30000 -o - --quiet >/dev/null || fail "$p kPa: the fitted tyre does not load"
  sed -n 's/^  s = \([^ ]*\).*/  '"$p"' kPa: s = \1/p' "$tmp/out"
done
# forces of 1e300 kN: a "converged" fit of rank 0 was written with status 0
awk -F, '/^[0-9]/ { printf "%s,%se300\n", $1, $2; next } { print }' \
  "$m/forestry_600_55_26.5_100kPa_flat.csv" >"$tmp/huge.csv"
grep -q '^10,1.53e300$' "$tmp/huge.csv" || fail "the huge table was not made"
expect 1 "$fit" --data "$tmp/huge.csv" -o "$tmp/huge.tir" --no-png --quiet
grep -q "spring fit is rank-deficient (rank 0 of 2 keys" "$tmp/err" || fail "huge forces: $(cat "$tmp/err")"
[ ! -e "$tmp/huge.tir" ] || fail "a rank-deficient fit was written"
echo "test_skog_fit_tables: ok"
