#!/bin/sh
# skog-log's reads are bounded (docs/skog-log.md): a log cut short by
# another program while skog-log reads it never kills it with SIGBUS (it
# is read, not mapped); a file or a stream (/dev/zero) larger than the cap
# is refused with one line instead of filling the memory.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
slog=$b/bin/skog-log
cli_tool=skog-log
. "$top/tests/sh/cli_lib.sh"

"$b/bin/skog-track" flat -o "$tmp/t.grid" --length 14 --width 5 --cell 0.1
"$b/bin/skog-sim" --machine "$top/machines/valmet840.machine" --track "$tmp/t.grid" --time 0.05 --quiet \
  --lcm "$tmp/run.lcm"
i=0
while [ $i -lt 200 ]; do cat "$tmp/run.lcm"; i=$((i + 1)); done >"$tmp/big.lcm"

# A writer cuts the log and writes it again, over and over, while skog-log
# reads it: a mapped reader died of SIGBUS in about a quarter of 100 runs.
cp "$tmp/big.lcm" "$tmp/work.lcm"
touch "$tmp/writing"
(while [ -e "$tmp/writing" ]; do
  truncate -s 1000000 "$tmp/work.lcm"
  cat "$tmp/big.lcm" >"$tmp/work.lcm" 2>/dev/null || true
done) &
writer=$!
signalled=0
i=0
while [ $i -lt 100 ]; do
  set +e
  "$slog" info "$tmp/work.lcm" >/dev/null 2>&1
  rc=$?
  set -e
  [ $rc -gt 128 ] && signalled=$((signalled + 1))
  i=$((i + 1))
done
rm -f "$tmp/writing"
wait $writer || true
[ $signalled -eq 0 ] || fail "skog-log died of a signal in $signalled of 100 reads of a log being cut"

# Larger than the cap: a sparse file (refused before reading) and a stream.
truncate -s 2G "$tmp/sparse.lcm"
expect 1 "$slog" info "$tmp/sparse.lcm"
grep -q "sparse.lcm: more than 1024 MiB, the most skog-log reads" "$tmp/err" || fail "$(cat "$tmp/err")"
expect 1 "$slog" info /dev/zero
grep -q "/dev/zero: more than 1024 MiB" "$tmp/err" || fail "$(cat "$tmp/err")"
echo "ok: skog-log reads are bounded"
