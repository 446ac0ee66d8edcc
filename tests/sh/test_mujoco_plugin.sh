#!/bin/sh
# The MuJoCo plug-in as a host sees it: it exports nothing (its constructor
# registers skog.tyre), links the shared libskog beside it and MuJoCo's
# libmujoco (no copy of either), and the example host loads its folder with
# mj_loadAllPluginLibraries, where a parked wheel (plugins/mujoco/wheel.xml)
# carries its weight within 1 %.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
so=$b/lib/mujoco_plugin/libskog_mujoco.so
host=$b/plugins/mujoco/example_host
[ -f "$so" ] || { echo "FAIL: $so not built"; exit 1; }
[ -x "$host" ] || { echo "FAIL: $host not built"; exit 1; }

syms=$(nm -D --defined-only "$so" | awk '$2 != "A" { print $3 }')
[ -z "$syms" ] || { echo "FAIL: libskog_mujoco.so exports:"; echo "$syms"; exit 1; }
copied=$(nm --defined-only "$so" | awk '{ print $3 }' |
  grep -E '^(skog_tyre_step|skog_terrain_sample|mj_step|mj_applyFT)$' || true)
[ -z "$copied" ] || { echo "FAIL: libskog_mujoco.so carries its own copy of: $copied"; exit 1; }
needed=$(readelf -d "$so" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
echo "$needed" | grep -q '^libskog\.so\.' || { echo "FAIL: libskog.so is not NEEDED: $needed"; exit 1; }
echo "$needed" | grep -q '^libmujoco\.so\.4' || { echo "FAIL: libmujoco is not NEEDED: $needed"; exit 1; }
skog_dep=$(ldd "$so" | awk '$1 ~ /^libskog\.so/ { print $3 }')
[ -n "$skog_dep" ] && [ "$(readlink -f "$skog_dep")" = "$(readlink -f "$b/lib/libskog.so.0")" ] ||
  { echo "FAIL: ldd resolves libskog to '$skog_dep', not $b/lib/libskog.so.0"; exit 1; }

cd "$top"
out=$("$host" "$b/lib/mujoco_plugin" plugins/mujoco/wheel.xml) ||
  { echo "FAIL: example host exited $?"; exit 1; }
echo "$out"
echo "$out" | grep -q '^loaded 1 plug-in(s) from libskog_mujoco.so' ||
  { echo "FAIL: mj_loadAllPluginLibraries did not report the plug-in"; exit 1; }
echo "$out" | awk '$1 == "Fz" {
  found = 1; rel = ($2 - $5) / $5; if (rel < 0) rel = -rel
  if (rel > 0.01) { printf "FAIL: Fz %s N against weight %s N (%.3f %%)\n", $2, $5, 100 * rel; exit 1 }
} END { if (!found) { print "FAIL: no Fz line"; exit 1 } }'
echo "ok: parked wheel within 1 % of its weight"
