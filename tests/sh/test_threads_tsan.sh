#!/bin/sh
# The library under ThreadSanitizer: tyres stepped on threads share no
# memory that either writes. The library and test_soil_begin_commit (two
# tyres' steps begun on two threads over one soil, 1500 steps) are built
# with -fsanitize=thread, and any race fails the run. (It found libm's
# lgamma writing the global signgam from every tyre step.)
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
out=$b/tsan
mkdir -p "$out"
cc=${CC:-cc}
"$cc" -std=c11 -D_POSIX_C_SOURCE=200809L -O1 -g -fsanitize=thread -I"$top/lib/include" \
  -I"$top/lib/src" "$top"/lib/src/*.c "$top"/lib/src/text/*.c \
  "$top/tests/unit/test_soil_begin_commit.c" -o "$out/test_soil_begin_commit" \
  -lcmocka -lccd -lm -lpthread
# Without address randomisation where setarch can turn it off: some
# kernels randomise more bits than ThreadSanitizer's memory layout allows.
norand=
setarch "$(uname -m)" -R true 2>/dev/null && norand="setarch $(uname -m) -R"
SKOG_SOURCE_DIR=$top TSAN_OPTIONS=halt_on_error=1:exitcode=66 $norand "$out/test_soil_begin_commit" \
  >"$out/test_soil_begin_commit.log" 2>&1 || {
  grep -A12 'WARNING: ThreadSanitizer' "$out/test_soil_begin_commit.log" | head -30
  tail -5 "$out/test_soil_begin_commit.log"
  echo "FAIL: the threaded soil test under ThreadSanitizer"
  exit 1
}
echo "ok: test_soil_begin_commit under ThreadSanitizer: no race ($(grep -c '^\[       OK' "$out/test_soil_begin_commit.log") tests)"
