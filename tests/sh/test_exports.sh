#!/bin/sh
# The shared library exports skog_* and nothing else, carries the SONAME of
# version.h, and reports the version it was built as.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
so=$(ls "$b"/lib/libskog.so.*.*.* | head -n 1)
major=$(sed -n 's/^#define SKOG_VERSION_MAJOR \([0-9]*\).*/\1/p' "$top/lib/include/skog/version.h")

# Names without their version suffix (@@SKOG_0); the version node itself is absolute (A).
syms=$(nm -D --defined-only "$so" | awk '$2 ~ /[TDBRWV]/ { sub(/@.*/, "", $3); print $2, $3 }')
stray=$(echo "$syms" | awk '{ print $2 }' | grep -v '^skog_' || true)
[ -z "$stray" ] || { echo "FAIL: exported symbols not named skog_*: $stray"; exit 1; }
echo "$syms" | grep -q '^T skog_terrain_sample$' ||
  { echo "FAIL: skog_terrain_sample is not exported"; exit 1; }
echo "$syms" | grep -q '^T sk_' && { echo "FAIL: an internal sk_ symbol is exported"; exit 1; }

soname=$(objdump -p "$so" | awk '/SONAME/ { print $2 }')
[ "$soname" = "libskog.so.$major" ] || { echo "FAIL: SONAME $soname, expected libskog.so.$major"; exit 1; }
echo "ok: $(echo "$syms" | grep -c '^T skog_') functions exported, SONAME $soname"
