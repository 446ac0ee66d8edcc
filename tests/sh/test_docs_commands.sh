#!/bin/sh
# The commands the manuals show run as shown, taken from the pages
# themselves (so a page that changes is what is tested):
# - docs/skog-sim.md's example (the `$ skog-sim ...` lines): the laden
#   Valmet 840 over track 5 reaches the far edge (about 17 m, not off the
#   side), writes the CSV, the summary and both plots;
# - docs/telemetry.md's skog-log block, on a log of a skog-sim run.
# They run in a scratch folder that has the tree's machines/, tyres/ and
# build/tracks/, with the built tools first on PATH.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
[ -f "$b/tracks/track5.grid" ] || fail "track 5 is not built"
mkdir -p "$tmp/build"
ln -s "$top/machines" "$tmp/machines"
ln -s "$top/tyres" "$tmp/tyres"
ln -s "$b/tracks" "$tmp/build/tracks"
PATH=$b/bin:$PATH
export PATH

# skog-sim.md: the example, its continuation lines joined.
awk '/^    \$ skog-sim / { on = 1; sub(/^    \$ /, "") } on { sub(/^ +/, ""); line = line $0 " ";
     if ($0 !~ /\\$/) { print line; exit } }' "$top/docs/skog-sim.md" | sed 's/\\ / /g' >"$tmp/sim.sh"
grep -q -- '--machine' "$tmp/sim.sh" || fail "no skog-sim example found in docs/skog-sim.md"
echo "docs/skog-sim.md: $(cat "$tmp/sim.sh")"
(cd "$tmp" && sh ./sim.sh >/dev/null) || fail "docs/skog-sim.md's example failed"
for f in run.csv run.txt run-front-bogies.png run-rear-bogies.png; do
  [ -s "$tmp/$f" ] || fail "the example wrote no $f"
done
awk '$1 == "stopped_by" { $1 = ""; why = $0 } $1 == "distance_m" { d = $2 }
  END { printf "  stopped by%s after %.2f m\n", why, d
        if (why !~ /edge/ || d < 16.5) { print "FAIL: it should reach the far edge, about 17 m"; exit 1 } }' "$tmp/run.txt"

# telemetry.md: the skog-log block under "### skog-log", on a short run's log.
(cd "$tmp" && skog-sim --machine machines/valmet840.machine --track build/tracks/track5.grid \
  --follow-line --time 2 --lcm run.lcm --quiet)
awk '/^### skog-log/ { s = 1 } s && /^```sh$/ { on = 1; next } on && /^```$/ { exit } on { print }' \
  "$top/docs/telemetry.md" >"$tmp/log.sh"
[ "$(grep -c '^skog-log ' "$tmp/log.sh")" -ge 4 ] || fail "no skog-log block found in docs/telemetry.md"
(cd "$tmp" && sh -e ./log.sh >/dev/null) || fail "docs/telemetry.md's skog-log commands failed"
for f in tyres.csv fz.png; do [ -s "$tmp/$f" ] || fail "telemetry.md's commands wrote no $f"; done
echo "ok: docs/skog-sim.md's example and docs/telemetry.md's skog-log commands"
