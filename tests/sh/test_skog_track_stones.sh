#!/bin/sh
# skog-track stones samples tile by tile (tools/skog-track/stone_index.c):
# the grid must be byte for byte the one of the reference, --no-index,
# where every node checks every stone. Cases: dense stones overlapping
# every tile edge, tiles cut short at the far edges (lengths that are not
# whole tiles), a coarse and a fine cell, stones higher than the plane's
# tiles are wide, no stones, one stone (stone), and the default track.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
mk=$b/bin/skog-track
cli_tool=skog-track
. "$top/tests/sh/cli_lib.sh"

same() { # name, then the options after the kind
  name=$1
  shift
  "$mk" "$@" -o "$tmp/$name.grid"
  "$mk" "$@" --no-index -o "$tmp/$name-ref.grid"
  cmp -s "$tmp/$name.grid" "$tmp/$name-ref.grid" || fail "$name: the indexed grid differs from --no-index: $*"
  echo "ok: $name"
}

same default stones
same dense stones --count 3000 --seed 7 --length 6.3 --width 2.7
same coarse stones --count 500 --seed 3 --cell 0.3 --length 13.1 --width 4.9
same fine stones --count 200 --seed 11 --cell 0.005 --length 2.03 --width 1.01
same tall stones --count 50 --seed 2 --hmin 1 --hmax 2 --length 20 --width 9 --cell 0.05
same none stones --count 0 --length 3 --width 2
same one stone --x 1.3 --y 0.64 --height 0.3 --radius 0.7 --length 3 --width 2

# the indexed grid differs from a plane where stones are: the cases test something
"$mk" flat -o "$tmp/flat.grid" --length 6.3 --width 2.7
cmp -s "$tmp/flat.grid" "$tmp/dense.grid" && fail "3000 stones gave a flat grid"

# --no-index is an option of the stone kinds only
expect 2 "$mk" flat --no-index -o "$tmp/x.grid"
grep -q -- "--no-index: not an option of 'flat'" "$tmp/err" || fail "flat --no-index: $(cat "$tmp/err")"
echo "ok: skog-track's indexed stones equal the reference"
