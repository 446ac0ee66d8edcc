#!/bin/sh
# The library under ThreadSanitizer: tyres stepped on threads share no
# memory that either writes. The library is built with -fsanitize=thread,
# with two tests that step tyres on threads: test_tyre_threads (eight
# tyres on two threads over one stony grid with obstacles) and
# test_soil_begin_commit (two tyres' steps begun on two threads over one
# soil). Any race fails the run. (It found libm's lgamma writing the
# global signgam from every tyre step.)
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
out=$b/tsan
mkdir -p "$out/obj"
cc=${CC:-cc}
flags="-std=c11 -D_POSIX_C_SOURCE=200809L -O1 -g -fsanitize=thread -I$top/lib/include -I$top/lib/src"
for src in "$top"/lib/src/*.c "$top"/lib/src/text/*.c; do
  # shellcheck disable=SC2086
  "$cc" $flags -c "$src" -o "$out/obj/$(basename "$src" .c).o"
done
# Without address randomisation where setarch can turn it off: some
# kernels randomise more bits than ThreadSanitizer's memory layout allows.
norand=
setarch "$(uname -m)" -R true 2>/dev/null && norand="setarch $(uname -m) -R"
for t in test_tyre_threads test_soil_begin_commit; do
  # shellcheck disable=SC2086
  "$cc" $flags "$top/tests/unit/$t.c" "$out"/obj/*.o -o "$out/$t" -lcmocka -lccd -lm -lpthread
  # shellcheck disable=SC2086
  SKOG_SOURCE_DIR=$top TSAN_OPTIONS=halt_on_error=1:exitcode=66 $norand "$out/$t" >"$out/$t.log" 2>&1 || {
    grep -A12 'WARNING: ThreadSanitizer' "$out/$t.log" | head -30
    tail -5 "$out/$t.log"
    echo "FAIL: $t under ThreadSanitizer"
    exit 1
  }
  echo "ok: $t under ThreadSanitizer: no race ($(grep -c '^\[       OK' "$out/$t.log") tests)"
done
