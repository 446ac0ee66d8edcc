#!/bin/sh
# The progress bar of tools/shared/tool_progress.c (geo2grid's, now
# skog-fit's too). skog-fit:
# on a terminal (script(1) gives one) a line redrawn in place naming the
# fit, its rows and the evaluations done against the most there can be,
# lm_max_evaluations = (1 + 200)(1 + 2 keys), cleared before the report;
# none with --quiet, none when standard error is not a terminal.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
fit=$b/bin/skog-fit
cli_tool=skog-fit
. "$top/tests/sh/cli_lib.sh"
table=$top/tyres/measured/forestry_600_55_26.5_100kPa_flat.csv
rows=$(grep -c '^[0-9]' "$table")

script -qec "$fit --data $table -o $tmp/a.tir --no-png" /dev/null >"$tmp/tty.out" </dev/null ||
  fail "skog-fit on a terminal: $(cat "$tmp/tty.out")"
grep -q "skog-fit: spring fit over $rows rows, evaluation 1 of at most 1005 \[ " "$tmp/tty.out" ||
  fail "no progress bar on a terminal: $(cat -v "$tmp/tty.out" | head -n 3)"
# cleared (CR, erase line) before the report is printed
grep -q "$(printf '\r\033\\[K')skog-fit: springs from 1 table" "$tmp/tty.out" ||
  fail "the bar is not cleared before the report: $(cat -v "$tmp/tty.out" | head -n 3)"

script -qec "$fit --data $table -o $tmp/b.tir --no-png --quiet" /dev/null >"$tmp/quiet.out" </dev/null
! grep -q "evaluation" "$tmp/quiet.out" || fail "a progress bar with --quiet"

expect 0 "$fit" --data "$table" -o "$tmp/c.tir" --no-png
! grep -q "evaluation" "$tmp/err" || fail "a progress bar when stderr is not a terminal"
cmp -s "$tmp/a.tir" "$tmp/c.tir" || fail "the bar changed the fit"

# geo2grid: its stages, then a bar; none without a terminal
g2g=$b/bin/geo2grid
printf '0 0 0\n1 0 0\n0 1 1\n1 1 0\n' >"$tmp/s.xyz"
script -qec "$g2g --progress $tmp/s.xyz --cell 0.05 -o $tmp/s.grid" /dev/null >"$tmp/g2g.out" </dev/null ||
  fail "geo2grid on a terminal: $(cat "$tmp/g2g.out")"
grep -q "geo2grid: interpolating \[" "$tmp/g2g.out" || fail "no geo2grid bar: $(cat -v "$tmp/g2g.out" | head -c 300)"
"$g2g" --progress "$tmp/s.xyz" --cell 0.05 -o "$tmp/t.grid" 2>"$tmp/err"
[ ! -s "$tmp/err" ] || fail "a geo2grid bar when stderr is not a terminal: $(cat "$tmp/err")"
echo "ok: skog-fit's and geo2grid's progress bars, on a terminal only"
