#!/bin/sh
# skog-track stones bench: the default 25 m x 5 m track at 2 cm (1251 x 251
# nodes) with 10^3, 10^4 and 10^5 stones, sampled tile by tile (the
# default) beside --no-index (every node checks every stone), each row the
# two times and their ratio, and whether the grids are byte-identical. The
# reference runs at 10^5 only with SKOG_TRACK_BENCH_REF_1E5=1 (minutes).
# Asserts nothing about time.
#
#   sh tests/bench/bench_skog_track.sh BUILD_DIR
set -eu
build=$1
mk=$build/bin/skog-track
work=$build/bench/skog-track.work
mkdir -p "$work"

seconds() { # the command's wall-clock seconds
  s=$(date +%s.%N)
  "$@" >/dev/null
  e=$(date +%s.%N)
  echo "$e - $s" | bc -l
}

printf '%-8s %12s %14s %8s   %s\n' stones "indexed (s)" "--no-index (s)" ratio "grids"
for n in 1000 10000 100000; do
  ti=$(seconds "$mk" stones --count "$n" -o "$work/i$n.grid")
  if [ "$n" -lt 100000 ] || [ "${SKOG_TRACK_BENCH_REF_1E5:-0}" = 1 ]; then
    tr=$(seconds "$mk" stones --count "$n" --no-index -o "$work/r$n.grid")
    same=differ
    cmp -s "$work/i$n.grid" "$work/r$n.grid" && same=byte-identical
    printf '%-8s %12.2f %14.2f %7.1fx   %s\n' "$n" "$ti" "$tr" "$(echo "$tr / $ti" | bc -l)" "$same"
  else
    printf '%-8s %12.2f %14s %8s   %s\n' "$n" "$ti" skipped - "(SKOG_TRACK_BENCH_REF_1E5=1 runs it)"
  fi
done
rm -rf "$work"
