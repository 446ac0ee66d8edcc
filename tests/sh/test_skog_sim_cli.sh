#!/bin/sh
# skog-sim's command line contract (docs/skog-sim.md): --help, one-line
# errors with a non-zero exit for bad options, machine files and tracks,
# whole outputs (CSV, summary, plots, an LCM log with a message per step),
# and no output file left behind (or clobbered) by a run that fails.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
sim=$b/bin/skog-sim
mk=$b/bin/skog-track
cli_tool=skog-sim
. "$top/tests/sh/cli_lib.sh"

expect 0 "$sim" --help
grep -q -- '--machine FILE --track GRID' "$tmp/out" || fail "--help shows no usage"

m=$top/machines/valmet840.machine
"$mk" flat -o "$tmp/flat.grid" --length 14 --width 5 --cell 0.1

expect 2 "$sim" --track "$tmp/flat.grid"
grep -q -- '--machine' "$tmp/err" || fail "missing --machine not named"
expect 2 "$sim" --machine "$m"
expect 2 "$sim" --machine "$m" --track "$tmp/flat.grid" --speed 0.1
grep -q '0.2 to 1.5' "$tmp/err" || fail "speed range not stated: $(cat "$tmp/err")"
expect 2 "$sim" --machine "$m" --track "$tmp/flat.grid" --speed 2
expect 2 "$sim" --machine "$m" --track "$tmp/flat.grid" --speed fast
expect 2 "$sim" --machine "$m" --track "$tmp/flat.grid" --time 1 --distance 1
expect 2 "$sim" --machine "$m" --track "$tmp/flat.grid" --contact rigid
expect 2 "$sim" --machine "$m" --track "$tmp/flat.grid" --dt 0.5
expect 2 "$sim" --machine "$m" --track "$tmp/flat.grid" --bogus 1
expect 1 "$sim" --machine "$m" --track "$tmp/flat.grid" --time 0.1 --lcm "bogus://x"
grep -q -- '--lcm' "$tmp/err" || fail "a bad --lcm URL is not named: $(cat "$tmp/err")"

# errors in inputs: one line naming the file (and line and key for the machine)
sed 's/^mass = 1500 .*/mass = -3/' "$m" >"$tmp/bad.machine"
expect 1 "$sim" --machine "$tmp/bad.machine" --track "$tmp/flat.grid"
line=$(grep -n '^mass = -3' "$tmp/bad.machine" | cut -d: -f1)
grep -q "bad.machine:$line: \[part front_frame\]: mass: " "$tmp/err" ||
  fail "machine error does not name file:line: [part front_frame]: mass: $(cat "$tmp/err")"
expect 1 "$sim" --machine "$m" --track "$tmp/none.grid"
grep -q 'none.grid' "$tmp/err" || fail "missing track not named: $(cat "$tmp/err")"
expect 1 "$sim" --machine "$m" --track "$tmp/flat.grid" --payload 50000
grep -q 'rated payload' "$tmp/err" || fail "payload limit: $(cat "$tmp/err")"
printf '0 0\n2 5\n1 5\n' >"$tmp/steer.txt"
expect 1 "$sim" --machine "$m" --track "$tmp/flat.grid" --steer "$tmp/steer.txt"
grep -q 'steer.txt:3: distance_m' "$tmp/err" || fail "steering profile error: $(cat "$tmp/err")"
expect 1 "$sim" --machine "$m" --track "$tmp/flat.grid" --plugin "$tmp/nothing.so"
grep -q 'plug-in' "$tmp/err" || fail "missing plug-in: $(cat "$tmp/err")"

# a failed run leaves no output and keeps an old one whole
echo keep >"$tmp/old.csv"
expect 1 "$sim" --machine "$m" --track "$tmp/none.grid" --csv "$tmp/new.csv" --summary "$tmp/new.txt"
[ ! -e "$tmp/new.csv" ] && [ ! -e "$tmp/new.txt" ] || fail "a failed run left an output"
expect 1 "$sim" --machine "$m" --track "$tmp/flat.grid" --plugin "$tmp/nothing.so" --csv "$tmp/old.csv"
[ "$(cat "$tmp/old.csv")" = keep ] || fail "a failed run clobbered an existing output"
[ -z "$(ls "$tmp" | grep tmp)" ] || fail "temporary files left: $(ls "$tmp")"

# a short run writes whole outputs: the CSV header and rows, the summary
expect 0 "$sim" --machine "$m" --track "$tmp/flat.grid" --speed 0 --time 0.2 --csv "$tmp/run.csv" \
  --summary "$tmp/run.txt" --quiet
head -n 1 "$tmp/run.csv" | grep -q '^time_s,distance_m,' || fail "CSV header"
[ "$(wc -l <"$tmp/run.csv")" -eq 22 ] || fail "CSV rows: $(wc -l <"$tmp/run.csv"), expected a header, t = 0 and 20"
grep -q '^weight_N ' "$tmp/run.txt" || fail "summary"
[ ! -s "$tmp/out" ] || fail "--quiet printed something"

# LCM telemetry to a log file: every step on SKOG_TYRES and SKOG_STATE
expect 0 "$sim" --machine "$m" --track "$tmp/flat.grid" --speed 0 --time 0.2 --lcm "$tmp/run.lcm" --quiet
[ -s "$tmp/run.lcm" ] || fail "--lcm wrote no log"
if [ -x "$b/bin/skog-log" ]; then
  "$b/bin/skog-log" info "$tmp/run.lcm" >"$tmp/info"
  for ch in SKOG_TYRES SKOG_STATE; do
    awk -v c=$ch '$1 == c && $4 == 200 { ok = 1 } END { exit !ok }' "$tmp/info" ||
      { cat "$tmp/info"; fail "$ch: not 200 messages for 200 steps"; }
  done
fi
expect 1 "$sim" --machine "$m" --track "$tmp/none.grid" --lcm "$tmp/failed.lcm"
[ ! -e "$tmp/failed.lcm" ] || fail "a failed run left a log"

# the plots: two PNGs, and nothing else left beside them
expect 0 "$sim" --machine "$m" --track "$tmp/flat.grid" --speed 0.5 --time 1.6 --plot "$tmp/p" --quiet
for which in front rear; do
  head -c 8 "$tmp/p-$which-bogies.png" | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a' ||
    fail "$which bogie plot is not a PNG"
done
[ -z "$(ls "$tmp" | grep tmp)" ] || fail "temporary files left by --plot: $(ls "$tmp")"
# --time shorter than --settle: the summary says no drive was measured
expect 0 "$sim" --machine "$m" --track "$tmp/flat.grid" --time 0.2 --settle 1 --summary "$tmp/settle.txt" --quiet
grep -q '^drive  *none: the run ended at 0.200 s, before --settle 1.000 s' "$tmp/settle.txt" ||
  fail "a run shorter than --settle does not say so: $(cat "$tmp/settle.txt")"
# unclear messages of the first build: a tiny heading is a number; a huge
# start is named in a few digits, not 300
expect 0 "$sim" --machine "$m" --track "$tmp/flat.grid" --time 0.01 --heading 1e-320 --quiet
expect 1 "$sim" --machine "$m" --track "$tmp/flat.grid" --time 0.01 --start 1e308,1
grep -q "at x 1e+308 y" "$tmp/err" && [ "$(wc -c <"$tmp/err")" -lt 200 ] || fail "huge --start: $(cat "$tmp/err")"
echo "ok: skog-sim command line"
