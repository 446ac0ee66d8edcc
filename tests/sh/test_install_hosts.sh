#!/bin/sh
# make install into a DESTDIR, the hosts' part: the MuJoCo plug-in lands in
# LIBDIR/mujoco_plugin and finds the installed libskog through its rpath,
# its header beside skog.h, and the FMU in share/skog/fmu, still valid.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$top"
make --no-print-directory -s BUILD="$b" PREFIX=/opt/skog DESTDIR="$scratch/root" install >/dev/null
root=$scratch/root/opt/skog
for f in lib/mujoco_plugin/libskog_mujoco.so include/skog/skog_mujoco.h share/skog/fmu/skog_tyre.fmu; do
  [ -e "$root/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
dep=$(ldd "$root/lib/mujoco_plugin/libskog_mujoco.so" | awk '$1 ~ /^libskog\.so/ { print $3 }')
[ "$(readlink -f "$dep")" = "$(readlink -f "$root/lib/libskog.so.0")" ] ||
  { echo "FAIL: the installed plug-in finds libskog at '$dep', not in $root/lib"; exit 1; }
"$b/pyenv/bin/fmpy" validate "$root/share/skog/fmu/skog_tyre.fmu" | grep -q "No problems found" ||
  { echo "FAIL: the installed FMU does not validate"; exit 1; }
echo "ok: plug-in, header and FMU installed"
