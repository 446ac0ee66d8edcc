#!/bin/sh
# A released LCM type is never edited (docs/telemetry.md): the fingerprint
# of every type in lcmtypes/fingerprints.txt must be the one lcm-gen
# computes from lcmtypes/*.lcm now, and every type built must be listed
# there (a new type is released by adding its line).
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$b/bin/skog-log" types | awk 'NR > 1 { print $1, $2 }' | sort > "$tmp/built"
grep -v '^#' "$top/lcmtypes/fingerprints.txt" | grep . | sort > "$tmp/released"
[ -s "$tmp/built" ] || fail "skog-log types lists no type"

while read -r name fp; do
  now=$(awk -v n="$name" '$1 == n { print $2 }' "$tmp/built")
  [ -n "$now" ] || fail "released type $name is gone from lcmtypes/"
  [ "$now" = "$fp" ] || fail "released type $name was edited: fingerprint $fp is now $now (add a new type instead)"
done < "$tmp/released"
while read -r name fp; do
  grep -q "^$name " "$tmp/released" || fail "type $name ($fp) is not in lcmtypes/fingerprints.txt"
done < "$tmp/built"
# One .lcm file a type, each built.
n_lcm=$(ls "$top"/lcmtypes/*.lcm | wc -l)
[ "$(wc -l < "$tmp/built")" -eq "$n_lcm" ] || fail "$n_lcm .lcm files but $(wc -l < "$tmp/built") types built"
echo "ok: $(wc -l < "$tmp/released") released types, fingerprints unchanged"
