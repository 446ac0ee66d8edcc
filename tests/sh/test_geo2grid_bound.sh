#!/bin/sh
# geo2grid's surfaces stay with the data, through the tool: the commands
# of docs/geo2grid.md on the half-round mesh (tests/geo2grid/half_round.obj),
# the provenance of the bound and of the edge limit, and the new options'
# usage errors.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
cli_tool=geo2grid
. "$here/tests/sh/cli_lib.sh"
g2g=$BUILD/bin/geo2grid
obj=$here/tests/geo2grid/half_round.obj
cd "$tmp"

# The mesh as it is (linear on its facets, the default): heights 0 to 0.15 m.
"$g2g" --quiet --cell 0.02 "$obj" -o hr.grid
"$g2g" info hr.grid >info
grep -q '^height: *0.0000 \.\. 0.1500 m' info || fail "the mesh's grid leaves 0..0.15 m: $(grep height info)"
grep -q "linear on triangles (a mesh's own facets: the default)" info || fail "no mesh default in the provenance"

# The documented cubic run: bounded (the first release reached -55 m).
"$g2g" --quiet --cell 0.02 --interp cubic --crop 20,40,0,6 "$obj" -o hr-cubic.grid --png hr.png
"$g2g" info hr-cubic.grid >info
grep -q '^height: *0.0000 \.\. 0.1500 m' info || fail "the cubic grid leaves 0..0.15 m: $(grep height info)"
grep -q 'within 0.75 of each triangle.s height range beyond it; gradients limited at [1-9]' info ||
  fail "no bound in the provenance: $(grep interpolation info)"
[ -s hr.png ] || fail "no PNG"

# A survey: the edge limit in the provenance, --max-edge overriding it.
"$BUILD/geo2grid/g2g_synth" survey --len 10 --width 4.5 --stones 12 --seed 5 >sf.xyz
"$g2g" --quiet sf.xyz -o sf.grid
"$g2g" info sf.grid | grep -q 'with an edge over [0-9.]* m dropped (the default, 4 spacings; survey spacing' ||
  fail "no edge limit in the provenance"
"$g2g" --quiet --max-edge 0.3 sf.xyz -o sf.grid
"$g2g" info sf.grid | grep -q 'dropped (--max-edge' || fail "--max-edge not in the provenance"
"$g2g" info sf.grid | grep -q 'outside: [1-9][0-9]* nodes outside the surveyed area' ||
  fail "--max-edge 0.3: no node outside"
expect 2 "$g2g" --max-edge -1 sf.xyz -o x.grid
expect 2 "$g2g" --max-edge abc sf.xyz -o x.grid
expect 2 "$g2g" --overshoot -0.5 sf.xyz -o x.grid
expect 1 "$g2g" --max-edge 1e-6 sf.xyz -o x.grid
[ ! -e x.grid ] || fail "a failed run left x.grid"
echo ok
