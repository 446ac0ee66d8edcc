#!/bin/sh
# The library examples of the docs compile and do what the docs say, built
# against this tree (tests/sh/test_install.sh builds them again from an
# installed copy):
# - README.md's C block reads track 5 and samples inside it;
# - docs/examples/tyre_host.c on flat ground: a free-rolling wheel carries
#   its weight with no slip; on track 5 near it;
# - the spin sign the docs state: the same host with the spin held at the
#   opposite sign brakes with slip below -1 (tyre.h, docs/embedding.md);
# - docs/examples/soil_threads.c: two tyres on one soil begun on two threads
#   give what one after the other gives, to the bit (docs/soil.md), with
#   loads near the wheels' and a rut inside the soil's depth.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$top/build}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$top"
track=$build/tracks/track5.grid
tyre=tyres/forestry_600_55_26.5_100kPa.tir
[ -f "$track" ] || fail "$track is not built"
compile() { cc -std=c11 -Wall -Wextra -Werror -Ilib/include "$1" -o "$2" "$build/lib/libskog.a" -lccd -lm; }

# README.md: the only ```c block, whole.
sed -n '/^```c$/,/^```$/p' README.md | sed '1d;$d' >"$scratch/readme.c"
grep -q 'int main' "$scratch/readme.c" || fail "README.md's C block is not a program"
compile "$scratch/readme.c" "$scratch/readme"
out=$("$scratch/readme" "$track") || fail "README example failed: $out"
echo "README example: $out"
case "$out" in "z 4"*) ;; *) fail "README example printed '$out'" ;; esac

# The plain-C host.
compile docs/examples/tyre_host.c "$scratch/tyre_host"
flat=$("$scratch/tyre_host")
echo "tyre_host, flat: $flat"
echo "$flat" | awk '{ if ($5 < 0.999 * $8 || $5 > 1.001 * $8) { print "FAIL: Fz " $5 " weight " $8; exit 1 }
  if ($16 < -0.001 || $16 > 0.001) { print "FAIL: slip " $16; exit 1 } }'
stony=$("$scratch/tyre_host" "$tyre" "$track")
echo "tyre_host, track 5: $stony"
echo "$stony" | awk '{ if ($5 < 0.95 * $8 || $5 > 1.05 * $8) { print "FAIL: Fz " $5 " weight " $8; exit 1 }
  if ($16 < -0.02 || $16 > 0.02) { print "FAIL: slip " $16; exit 1 }
  if ($18 != 0) { print "FAIL: " $18 " steps outside the grid"; exit 1 } }'

# The wrong sign, held: the host's two lines changed, checked to have changed.
sed -e 's|double spin = speed / r0;|double spin = -speed / r0;|' \
    -e 's|^    spin += dt|    if (0) spin += dt|' docs/examples/tyre_host.c >"$scratch/wrong.c"
[ "$(diff docs/examples/tyre_host.c "$scratch/wrong.c" | grep -c '^>')" -eq 2 ] ||
  fail "tyre_host.c no longer has the lines this test changes"
compile "$scratch/wrong.c" "$scratch/wrong"
wrong=$("$scratch/wrong")
echo "tyre_host, spin held at the wrong sign: $wrong"
echo "$wrong" | awk '{ if ($16 > -1 || $12 > -0.3 * $5) { print "FAIL: slip " $16 ", Fx " $12; exit 1 } }'
# Two tyres on one soil, begun on two threads and committed in order,
# against the same two stepped one after the other: the same to the bit.
cc -std=c11 -Wall -Wextra -Werror -Ilib/include docs/examples/soil_threads.c -o "$scratch/soil_threads" \
  "$build/lib/libskog.a" -lccd -lm -lpthread
soil=$("$scratch/soil_threads" "$tyre" soils/forest_till_assumed.soil "$track") ||
  fail "soil_threads: $soil"
echo "soil_threads: $soil"
echo "$soil" | awk '{ if ($5 < 0.85 * $11 || $5 > 1.15 * $11 || $8 < 0.85 * $11 || $8 > 1.15 * $11) {
    print "FAIL: mean loads " $5 " and " $8 " against " $11; exit 1 }
  if (!($16 > 0.001 && $16 < 0.4)) { print "FAIL: rut depth " $16; exit 1 } }'
echo "ok: README, docs/examples/tyre_host.c and soil_threads.c"
