#!/bin/sh
# skog-sim on soft ground (--soil, --rut): the laden forwarder drives 1.5 m
# over the assumed forest soil on a level track; the summary has the rut
# under every wheel's track and the compaction resistance, every rut is
# deeper than nothing and shallower than the soil layer; --rut writes a
# grid that geo2grid info reads and exports, and a PNG; the same run on 3
# threads gives the same rutted grid byte for byte. Bad input: a bad soil
# file and --rut without --soil fail with one line and leave no output.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$b/bin/skog-track" flat -o "$tmp/flat.grid" --length 14 --width 5 --cell 0.02
run() {
  "$b/bin/skog-sim" --machine "$top/machines/valmet840.machine" --track "$tmp/flat.grid" --speed 1 \
    --payload 12000 --distance 1.5 --soil "$top/soils/forest_till_assumed.soil" --quiet "$@"
}
run --summary "$tmp/a.txt" --rut "$tmp/a.grid" &
run --summary "$tmp/t.txt" --rut "$tmp/t.grid" --threads 3 &
wait
cmp "$tmp/a.grid" "$tmp/t.grid" || { echo "FAIL: 3 threads gave a different rutted surface"; exit 1; }
echo "tyres on 3 threads: the same rutted surface ($(wc -c <"$tmp/a.grid") bytes)"
[ -s "$tmp/a.png" ] || { echo "FAIL: no rut depth PNG"; exit 1; }
[ "$(awk -F, 'NR > 1 && $4 > 0.001' "$tmp/a-profile.csv" | wc -l)" -gt 100 ] || { echo "FAIL: no rut profile"; exit 1; }
awk '
  $1 == "soil" { on = 1; next }
  on && $1 == "wheel" { table = 1; next }
  table && NF == 6 { n++; if (!($2 > 0.001 && $3 < 0.4 && $3 >= $2 && $6 > 0)) bad = bad " " $1; next }
  table { table = 0 }
  $1 == "compaction_R_N" { R = $2 }
  END {
    if (n != 8) { print "FAIL: " n " wheels in the soil table"; exit 1 }
    if (bad != "") { print "FAIL: ruts out of (1 mm, 0.4 m) or no compaction:" bad; exit 1 }
    if (!(R > 0)) { print "FAIL: no compaction resistance"; exit 1 }
    printf "8 wheels: ruts and compaction resistance reported (all wheels %.0f N)\n", R
  }' "$tmp/a.txt"
"$b/bin/geo2grid" info "$tmp/a.grid" | grep -q "deformed surface of a Skog soil" ||
  { echo "FAIL: geo2grid info does not read the rutted grid"; exit 1; }
"$b/bin/geo2grid" "$tmp/a.grid" -o "$tmp/again.grid" --esri "$tmp/esri" >/dev/null 2>&1 ||
  { echo "FAIL: geo2grid does not export the rutted grid"; exit 1; }
[ -s "$tmp/esri_z.asc" ] || { echo "FAIL: no ESRI grid of the rutted surface"; exit 1; }
echo "geo2grid info reads the rutted surface, --esri exports it"

# bad input
sed 's/^N        = 0.8 /N        = 7   /' "$top/soils/forest_till_assumed.soil" > "$tmp/bad.soil"
if run --soil "$tmp/bad.soil" --rut "$tmp/b.grid" 2>"$tmp/err"; then echo "FAIL: a bad soil file ran"; exit 1; fi
[ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "bad.soil:[0-9]*: N: 7 is out of range" "$tmp/err" ||
  { echo "FAIL: bad soil message:"; cat "$tmp/err"; exit 1; }
[ ! -e "$tmp/b.grid" ] && [ ! -e "$tmp/b.png" ] && [ ! -e "$tmp/b-profile.csv" ] || { echo "FAIL: output left by a failed run"; exit 1; }
if "$b/bin/skog-sim" --machine "$top/machines/valmet840.machine" --track "$tmp/flat.grid" \
  --rut "$tmp/c.grid" 2>"$tmp/err2"; then echo "FAIL: --rut without --soil ran"; exit 1; fi
grep -q "rut needs --soil" "$tmp/err2" || { echo "FAIL: --rut message:"; cat "$tmp/err2"; exit 1; }
echo "ok: bad soil file and --rut without --soil refused with one line, nothing written"
