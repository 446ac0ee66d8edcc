#!/bin/sh
# make install into a DESTDIR gives the whole layout (docs/embedding.md):
# libskog and its headers, the ODE plug-in and skog_ode.h, the telemetry
# module with the generated LCM bindings (C, Java, Python), every tool, the
# tyre, machine and track files, and skog.pc, skog-ode.pc, skog-telemetry.pc
# with ${prefix}-relative paths. The tree is then moved elsewhere and used
# from there with `pkg-config --define-prefix` alone, outside the source
# tree: the plain-C tyre host, the ODE host loading the installed plug-in,
# the heightfield example and a program publishing telemetry are built and
# run, and the installed skog-sim drives the installed machine on an
# installed track.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$top/build}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cd "$top"
make --no-print-directory -s BUILD="$build" PREFIX=/opt/skog DESTDIR="$scratch/stage" install >/dev/null
major=$(sed -n 's/^#define SKOG_VERSION_MAJOR \([0-9]*\).*/\1/p' lib/include/skog/version.h)
stage=$scratch/stage/opt/skog
for f in include/skog/skog.h include/skog/terrain.h include/skog/tyre.h include/skog/skog_ode.h \
         include/skog/skog_ode_heightfield.h include/skog/skog_telemetry.h \
         include/skog/lcmtypes/skog_tyre_forces_t.h include/skog/lcmtypes/skog_lcmtypes.h \
         lib/libskog.a lib/libskog.so lib/libskog.so.$major lib/libskog_ode.so \
         lib/libskog_telemetry.a lib/libskog_lcmtypes.a \
         lib/pkgconfig/skog.pc lib/pkgconfig/skog-ode.pc lib/pkgconfig/skog-telemetry.pc \
         bin/geo2grid bin/skog-sim bin/skog-rig bin/skog-fit bin/skog-log bin/skog-track bin/skog-sweep \
         share/java/skog_types.jar share/skog/python/skog/tyre_forces_t.py \
         share/skog/machines/valmet840.machine share/skog/tyres/forestry_600_55_26.5_100kPa.tir \
         share/skog/tracks/track5.grid share/skog/examples/tyre_host.c \
         share/skog/examples/example_host.c share/skog/examples/ode_heightfield.c \
         share/skog/examples/telemetry_publish.c share/skog/examples/soil_threads.c; do
  [ -e "$stage/$f" ] || fail "$f not installed"
done
[ -L "$stage/lib/libskog.so.$major" ] || fail "libskog.so.$major is not a link"
for s in soils/*.soil; do
  [ -e "$s" ] || continue
  [ -e "$stage/share/skog/$s" ] || fail "$s not installed"
done
if grep -n '^[a-z]*dir=/' "$stage"/lib/pkgconfig/*.pc; then fail "a .pc path is not \${prefix}-relative"; fi

# Relocate: the tree moves; nothing of the source tree or the build is used.
root=$scratch/elsewhere/skog
mkdir -p "$scratch/elsewhere"
mv "$stage" "$root"
export PKG_CONFIG_PATH="$root/lib/pkgconfig"
pc() { pkg-config --define-prefix "$@"; }
[ "$(pc --variable=prefix skog)" = "$root" ] || fail "--define-prefix gives $(pc --variable=prefix skog)"
mkdir "$scratch/work"
cd "$scratch/work"
export LD_LIBRARY_PATH="$root/lib"
ex=$root/share/skog/examples

# 1. A plain-C host stepping the tyre over an installed track.
# shellcheck disable=SC2046
cc -std=c11 -Wall -Wextra -Werror "$ex/tyre_host.c" -o tyre_host $(pc --cflags --libs skog)
out=$(./tyre_host "$root/share/skog/tyres/forestry_600_55_26.5_100kPa.tir" "$root/share/skog/tracks/track5.grid")
echo "tyre host: $out"
echo "$out" | awk '{ fz = $5; w = $8; s = $16;
  if (fz < 0.95 * w || fz > 1.05 * w) { print "FAIL: mean Fz " fz " against weight " w; exit 1 }
  if (s < -0.02 || s > 0.02) { print "FAIL: mean slip " s " of a free-rolling wheel"; exit 1 } }'

# 1b. Two tyres on an installed soil, begun on two threads (docs/soil.md).
# shellcheck disable=SC2046
cc -std=c11 -Wall -Wextra -Werror "$ex/soil_threads.c" -o soil_threads $(pc --cflags --libs skog) -lpthread -lm
out=$(./soil_threads "$root/share/skog/tyres/forestry_600_55_26.5_100kPa.tir" \
  "$root/share/skog/soils/forest_till_assumed.soil" "$root/share/skog/tracks/track5.grid") ||
  fail "soil_threads: $out"
echo "soil threads: $out"

# 2. The ODE host, loading the installed plug-in by the path skog-ode.pc gives.
# shellcheck disable=SC2046
cc -std=c11 -Wall -Wextra -Werror -D_POSIX_C_SOURCE=200809L "$ex/example_host.c" -o ode_host \
  $(pc --cflags --libs skog-ode) -lm
plugin=$(pc --variable=plugin skog-ode)
[ "$plugin" = "$root/lib/libskog_ode.so" ] || fail "skog-ode.pc's plugin is $plugin"
out=$(./ode_host "$plugin")
echo "ODE host: $out"
echo "$out" | awk '{ if ($2 < 0.99 * $5 || $2 > 1.01 * $5) { print "FAIL: Fz " $2 " weight " $5; exit 1 } }'

# 3. The heightfield example: the grid as ODE ground where Skog's is.
# shellcheck disable=SC2046
cc -std=c11 -Wall -Wextra -Werror -D_POSIX_C_SOURCE=200809L "$ex/ode_heightfield.c" -o ode_heightfield \
  $(pc --cflags --libs skog-ode) -lm
out=$(./ode_heightfield "$root/share/skog/tracks/track5.grid")
echo "heightfield: $out"
echo "$out" | awk '/^rays/ { if ($10 + 0 > 0.005) { print "FAIL: ODE and Skog heights differ by " $10 " m"; exit 1 } }
  /^chassis/ { if ($3 < -0.005 || $3 > 0.005) { print "FAIL: the box rests " $3 " m off the ground"; exit 1 } }'

# 4. Telemetry: a program publishing a log, read back by the installed skog-log.
# shellcheck disable=SC2046
cc -std=c11 -Wall -Wextra -Werror "$ex/telemetry_publish.c" -o telemetry_publish \
  $(pc --cflags --libs skog-telemetry)
./telemetry_publish run.lcm
"$root/bin/skog-log" info run.lcm >info.txt
awk '$1 == "SKOG_TYRES" && $2 == "skog.tyre_forces_t" && $4 == 100 { found = 1 } END { exit !found }' \
  info.txt || { cat info.txt; fail "skog-log info does not show 100 messages on SKOG_TYRES"; }
PYTHONPATH=$(pc --variable=pythondir skog-telemetry) python3 -c 'import skog; skog.tyre_forces_t' ||
  fail "the installed Python types do not import"
[ -s "$(pc --variable=jar skog-telemetry)" ] || fail "skog-telemetry.pc's jar is missing"

# 5. The installed skog-sim finds the plug-in beside it and drives the installed machine.
"$root/bin/skog-sim" --machine "$root/share/skog/machines/valmet840.machine" \
  --track "$root/share/skog/tracks/track5.grid" --time 0.2 --settle 0.1 --quiet --summary sim.txt
grep -q '^stopped' sim.txt || { cat sim.txt; fail "installed skog-sim wrote no summary"; }

# 6. The installed skog-sweep finds its package beside itself.
"$root/bin/skog-sweep" --help >/dev/null || fail "installed skog-sweep does not run"
echo "ok: installed, relocated and used through pkg-config --define-prefix"
