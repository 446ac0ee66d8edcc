#!/bin/sh
# skog-rig static --soil and dynamic --soil (docs/skog-rig.md, "Soft
# ground"): the commands of the page's block run as shown, in a scratch
# folder with the tree's tyres/ and soils/, and their tables hold:
# - at rest the sinkage grows with the load, and at every load the 100 kPa
#   tyre sinks less and leaves a shallower rut than the 300 kPa one (on the
#   page's sandy loam, and here on two more soils); the load is carried (fz
#   within 0.1 N: the bisection's 1e-8 m of hub height);
# - rolling on c = 0 sand the drawbar pull grows with slip and at slip 0.9
#   is W tan(phi) less the rolling resistance (the towed wheel's pull,
#   -DP(0)) within 3 %: the shear still unmobilised near the leading edge
#   over the element's 1 cm shear length (measured 1.4 % short);
# - a soil file that does not read gives one line naming file, line and
#   key, exit 1, and no output; usage errors exit 2.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
rig=$b/bin/skog-rig
cli_tool=skog-rig
. "$top/tests/sh/cli_lib.sh"
ln -s "$top/tyres" "$tmp/tyres"
ln -s "$top/soils" "$tmp/soils"
PATH=$b/bin:$PATH
export PATH

awk '/^## Soft ground/ { s = 1 } s && /^```sh$/ { on = 1; next } on && /^```$/ { exit } on { print }' \
  "$top/docs/skog-rig.md" >"$tmp/soil.sh"
[ "$(grep -c '^skog-rig ' "$tmp/soil.sh")" -ge 3 ] || fail "no skog-rig --soil block in docs/skog-rig.md"
(cd "$tmp" && sh -e ./soil.sh >"$tmp/soil.out") || fail "docs/skog-rig.md's --soil commands failed"
for f in loam-100kPa.csv loam-100kPa.png loam-300kPa.csv sand-slip.csv sand-slip.png; do
  [ -s "$tmp/$f" ] || fail "the documented commands wrote no $f"
done
cat "$tmp/soil.out"

# static: a column by name, rows in order
col() { awk -F, -v c="$2" 'NR == 1 { for (k = 1; k <= NF; k++) if ($k == c) n = k; next }
  NR > 2 { print $n }' "$1"; }
table() { grep -v '^#' "$1"; }
check_pair() { # soft.csv stiff.csv soil
  table "$1" >"$tmp/a" && table "$2" >"$tmp/b"
  paste -d, "$tmp/a" "$tmp/b" | awk -F, -v soil="$3" 'NR <= 2 { next }
    { load = $1; s = $4; r = $5; fz = $3; s3 = $16; r3 = $17
      if (load != $13) { print "loads differ"; bad = 1 }
      if (fz - load > 0.1 || load - fz > 0.1) { print soil ": fz " fz " at load " load; bad = 1 }
      if (!(s < s3 && r < r3)) { print soil ": at " load " N the 100 kPa tyre sinks " s " (rut " r \
        "), the 300 kPa " s3 " (rut " r3 ")"; bad = 1 }
      if (n++ && !(s > prev)) { print soil ": sinkage does not grow at " load " N"; bad = 1 }
      prev = s }
    END { if (n < 3) { print soil ": " n " rows"; bad = 1 }
          printf "  %s: %d loads, 100 kPa sinks less than 300 kPa at each\n", soil, n; exit bad }' ||
    fail "static --soil on $3"
}
check_pair "$tmp/loam-100kPa.csv" "$tmp/loam-300kPa.csv" sandy_loam
for s in clayey_soil_thailand_38 forest_till_assumed; do
  for p in 100 300; do
    expect 0 "$rig" static --tyre "$top/tyres/forestry_600_55_26.5_${p}kPa.tir" --soil "$top/soils/$s.soil" \
      --loads 5000:20000:5000 --no-png -o "$tmp/$s-$p.csv"
  done
  check_pair "$tmp/$s-100.csv" "$tmp/$s-300.csv" $s
done

# dynamic: the pull against slip on c = 0 sand
limit=$(sed -n 's/^#: thrust_limit = \([0-9.e+-]*\) N$/\1/p' "$tmp/sand-slip.csv")
[ -n "$limit" ] || fail "sand-slip.csv has no thrust_limit"
grep -q '^COHESION *= *0 ' "$tmp/sand-c0.soil" || fail "the page's sand is not c = 0"
table "$tmp/sand-slip.csv" | awk -F, -v lim="$limit" 'NR <= 2 { next }
  { slip = $1; dp = $3; n++
    if (n == 1) { if (slip != 0) { print "the first slip is not 0"; bad = 1 }; rr = -dp }
    else if (!(dp > prev)) { print "drawbar pull does not grow at slip " slip; bad = 1 }
    prev = dp; last = slip }
  END { want = lim - rr; e = (prev - want) / want
        printf "  c = 0 sand: DP(%g) %.0f N, W tan(phi) %.0f N less rolling resistance %.0f N = %.0f N (%+.2f %%)\n",
          last, prev, lim, rr, want, 100 * e
        if (!(rr > 0)) { print "the towed wheel has no rolling resistance"; bad = 1 }
        if (last < 0.9 || e > 0.03 || e < -0.03) bad = 1
        exit bad }' || fail "dynamic --soil on c = 0 sand"

# errors: a bad soil file names its line and key; nothing is written
tyre=$top/tyres/forestry_600_55_26.5_100kPa.tir
sed 's/^KPHI .*/KPHI = abc/' "$top/soils/dry_sand_lll.soil" >"$tmp/bad.soil"
line=$(grep -n '^KPHI' "$tmp/bad.soil" | cut -d: -f1)
for cmd in static dynamic; do
  expect 1 "$rig" $cmd --tyre "$tyre" --soil "$tmp/bad.soil" -o "$tmp/none.csv"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$cmd: more than one line: $(cat "$tmp/err")"
  grep -q "bad.soil:$line: KPHI" "$tmp/err" || fail "$cmd: bad soil not named with line and key: $(cat "$tmp/err")"
  [ ! -e "$tmp/none.csv" ] && [ ! -e "$tmp/none.png" ] || fail "$cmd: a failed run wrote output"
done
expect 1 "$rig" static --tyre "$tyre" --soil "$tmp/nope.soil"
grep -q 'nope.soil: cannot open' "$tmp/err" || fail "missing soil not named: $(cat "$tmp/err")"
expect 2 "$rig" static --tyre "$tyre" --soil
expect 2 "$rig" static --tyre "$tyre" --soil "$top/soils/snow_us.soil" --ground cleat
expect 2 "$rig" dynamic --tyre "$tyre" --soil "$top/soils/snow_us.soil" --slips 1.5
expect 2 "$rig" dynamic --tyre "$tyre" --soil "$top/soils/snow_us.soil" --length 0.5
expect 0 "$rig" dynamic --soil x --help
grep -q 'usage: skog-rig dynamic --tyre FILE --soil FILE.soil' "$tmp/out" || fail "dynamic --soil --help"
ls "$tmp" | grep -q 'tmp' && fail "a temporary was left: $(ls "$tmp")"
echo "ok: skog-rig --soil"
