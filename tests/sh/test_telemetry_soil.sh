#!/bin/sh
# The soil telemetry (docs/telemetry.md, "skog-log on soft ground"): the
# page's commands run as shown, in a scratch folder with the tree's
# machines/, tyres/, soils/ and build/tracks/; the log has one SKOG_SOIL
# message a step (as many as SKOG_TYRES) of 8 tyres; skog-log's CSV has
# every tyre's columns, each rut depth and sinkage in [0, DEPTH] of the
# soil file, the rut no deeper than the sinkage under the tyre plus the
# rut already there (a millimetre: the rut is read at the contact point,
# the sinkage is the deepest under the tyre), and the deepest rut at least
# every tyre's rut, the nodes touched never fewer; the plot is a PNG.
# (--drop: the machine falls onto the soil, so the first rows are empty.)
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
[ -f "$b/tracks/track5.grid" ] || fail "track 5 is not built"
mkdir -p "$tmp/build"
for d in machines tyres soils; do ln -s "$top/$d" "$tmp/$d"; done
ln -s "$b/tracks" "$tmp/build/tracks"
PATH=$b/bin:$PATH
export PATH

awk '/^### skog-log on soft ground/ { s = 1 } s && /^```sh$/ { on = 1; next } on && /^```$/ { exit } on { print }' \
  "$top/docs/telemetry.md" >"$tmp/soil.sh"
[ "$(grep -c '^skog-log ' "$tmp/soil.sh")" -ge 3 ] && grep -q -- '--soil' "$tmp/soil.sh" ||
  fail "no soft-ground block in docs/telemetry.md"
(cd "$tmp" && sh -e ./soil.sh >"$tmp/out") || fail "docs/telemetry.md's soft-ground commands failed"
for f in soil.lcm soil.csv rut.png; do [ -s "$tmp/$f" ] || fail "the commands wrote no $f"; done
[ "$(head -c 4 "$tmp/rut.png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "rut.png is not a PNG"
skog-log info "$tmp/soil.lcm" >"$tmp/info"
n_soil=$(awk '$1 == "SKOG_SOIL" && $2 == "skog.soil_state_t" { print $4 }' "$tmp/info")
n_tyres=$(awk '$1 == "SKOG_TYRES" { print $4 }' "$tmp/info")
[ -n "$n_soil" ] && [ "$n_soil" -gt 0 ] && [ "$n_soil" = "$n_tyres" ] ||
  fail "SKOG_SOIL has ${n_soil:-no} messages, SKOG_TYRES $n_tyres"
depth=$(awk '$1 == "DEPTH" { print $3 }' "$top/soils/forest_till_assumed.soil")
awk -F, -v D="$depth" '
  NR == 1 { for (k = 1; k <= NF; k++) col[$k] = k; next }
  { n++
    if ($col["ntyres"] != 8) { print "ntyres " $col["ntyres"]; bad = 1; exit }
    for (i = 0; i < 8; i++) {
      r = $col["rut_depth[" i "]"]; s = $col["sinkage[" i "]"]
      if (r < 0 || r > D || s < 0 || s > D) { print "tyre " i ": rut " r ", sinkage " s; bad = 1 }
      if (r > s + 0.001 && s > 0) { print "tyre " i ": rut " r " deeper than sinkage " s; bad = 1 }
      if (r > $col["rut_depth_max"] + 1e-12) { print "tyre " i ": rut " r " below rut_depth_max"; bad = 1 }
      if (r > 0) ruts++ }
    if ($col["nodes_touched"] < touched) { print "nodes_touched falls"; bad = 1 }
    touched = $col["nodes_touched"]
    if (bad) exit }
  END { if (!bad && (ruts == 0 || !(touched > 0))) { print "no rut under any tyre"; bad = 1 }
        printf "  %d SKOG_SOIL rows of 8 tyres, ruts within the %s m layer\n", n, D; exit bad }' \
  "$tmp/soil.csv" || fail "SKOG_SOIL values"
echo "ok: docs/telemetry.md's soft-ground commands, SKOG_SOIL read by skog-log"
