#!/bin/sh
# The roll behind docs/model.md's instruction counts (bench_tyre_roll):
# the same outputs twice (its checksum tells builds apart to the bit, so
# it must not tell two runs of one build apart), --dump prints a line a
# step, an unknown ground is a usage error, and the documented callgrind
# command runs and counts skog_tyre_step (when valgrind is installed).
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
roll=$b/bench/bench_tyre_roll
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

sum() { "$roll" "$@" | awk '{ print $NF }'; }
a=$(sum stony 300) && c=$(sum stony 300) || fail "bench_tyre_roll stony failed"
[ -n "$a" ] && [ "$a" = "$c" ] || fail "two runs differ: $a, $c"
[ "$(sum plane 300)" != "$a" ] || fail "the plane's outputs are the stony grid's"
n=$("$roll" flat 50 --dump | wc -l)
[ "$n" -eq 50 ] || fail "--dump printed $n lines for 50 steps"
st=0
"$roll" nowhere 2>"$tmp/err" >/dev/null || st=$?
[ "$st" -eq 2 ] && grep -q "unknown ground 'nowhere'" "$tmp/err" || fail "unknown ground: status $st, $(cat "$tmp/err")"

if command -v valgrind >/dev/null 2>&1; then
  # docs/model.md's command, as written there (run from the tree's top)
  cmd=$(grep '^valgrind --tool=callgrind --toggle-collect=skog_tyre_step ' "$top/docs/model.md" || true)
  [ "$cmd" = "valgrind --tool=callgrind --toggle-collect=skog_tyre_step build/bench/bench_tyre_roll stony" ] ||
    fail "no callgrind command in docs/model.md: $cmd"
  (cd "$tmp" && mkdir -p build/bench && ln -s "$roll" build/bench/bench_tyre_roll &&
    $cmd >/dev/null 2>&1) || fail "$cmd failed"
  total=$(cat "$tmp"/callgrind.out.* | awk '/^(summary|totals):/ { print $2; exit }')
  [ "${total:-0}" -gt 10000000 ] || fail "callgrind counted ${total:-nothing} instructions"
  echo "callgrind: $((total / 2000)) instructions a step on the stony grid"
else
  echo "valgrind not installed: the callgrind command not run"
fi
echo "ok: bench_tyre_roll"
