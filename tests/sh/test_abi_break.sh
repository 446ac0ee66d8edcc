#!/bin/sh
# make checkabi must pass on the tree as it is, and must fail when an
# exported struct's layout changes. The change is made on a scratch copy of
# the sources, never on the real baseline.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

cd "$top"
make --no-print-directory -s BUILD="$scratch/clean" checkabi >/dev/null ||
  { echo "FAIL: checkabi reports a change on the unmodified tree"; exit 1; }

# A copy whose skog_grid_desc has a field inserted before nx, ny.
cp -r Makefile lib scripts skog.pc.in abi "$scratch/"
sed -i 's/^  size_t nx, ny;$/  double inserted;\n&/' "$scratch/lib/include/skog/terrain.h"
grep -q 'double inserted;' "$scratch/lib/include/skog/terrain.h" ||
  { echo "FAIL: could not alter the scratch header"; exit 1; }
# The INIT macro lists every field, so it gains one too.
sed -i 's/{sizeof(skog_grid_desc), /&0, /' "$scratch/lib/include/skog/terrain.h"

cd "$scratch"
if make --no-print-directory -s BUILD="$scratch/changed" checkabi >"$scratch/out" 2>&1; then
  echo "FAIL: checkabi passed although skog_grid_desc changed layout"
  cat "$scratch/out"
  exit 1
fi
grep -q 'skog_grid_desc' "$scratch/out" ||
  { echo "FAIL: checkabi failed but did not name skog_grid_desc:"; cat "$scratch/out"; exit 1; }
echo "ok: checkabi catches the layout change of skog_grid_desc"
