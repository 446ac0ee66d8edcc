#!/bin/sh
# skog-log's command line (docs/skog-log.md) on a log that
# skog-telemetry-demo writes directly: the counts, rates and gaps of info;
# csv's header, rows and columns; stats; plot's PNG against time and
# distance; one-line errors with exit 1 (failure) or 2 (usage) and no
# output file left behind; and damaged logs: a truncated final record
# reported and the records before it kept, garbage before and inside the
# log skipped and reported, exit 0.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
sl=$b/bin/skog-log
demo=$b/bin/skog-telemetry-demo
cli_tool=skog-log
. "$top/tests/sh/cli_lib.sh"
# The count column of channel $2 in info output $1.
count() { awk -v c="$2" '$1 == c { print $4 }' "$1"; }
field() { awk -v c="$2" -v f="$3" '$1 == c { print $f }' "$1"; }

expect 0 "$sl" --help
grep -q 'skog-log csv LOG CHANNEL' "$tmp/out" || fail "--help shows no usage"
expect 0 "$sl" info --help
expect 2 "$sl"
expect 2 "$sl" frobnicate x.lcm
expect 2 "$sl" info
expect 2 "$sl" csv "$tmp/x.lcm"
expect 2 "$sl" plot "$tmp/x.lcm" SKOG_TYRES fz
grep -q -- '-o PNG' "$tmp/err" || fail "plot without -o: $(cat "$tmp/err")"
expect 2 "$sl" info --bogus x.lcm
expect 1 "$sl" info "$tmp/missing.lcm"
grep -q 'missing.lcm' "$tmp/err" || fail "missing file not named"

# 1 s at 1 ms, 8 tyres: 1000 tyre and state messages, elements at 20 Hz.
"$demo" --lcm "$tmp/run.lcm" --time 1 --quiet
expect 0 "$sl" info "$tmp/run.lcm"
cp "$tmp/out" "$tmp/info"
[ "$(count "$tmp/info" SKOG_TYRES)" = 1000 ] || { cat "$tmp/info"; fail "SKOG_TYRES count"; }
[ "$(count "$tmp/info" SKOG_STATE)" = 1000 ] || fail "SKOG_STATE count"
[ "$(count "$tmp/info" SKOG_RUN)" = 1 ] || fail "SKOG_RUN count"
for i in 0 1 2 3 4 5 6 7; do
  [ "$(count "$tmp/info" SKOG_ELEMENTS_$i)" = 20 ] || fail "SKOG_ELEMENTS_$i count"
done
[ "$(field "$tmp/info" SKOG_TYRES 2)" = skog.tyre_forces_t ] || fail "SKOG_TYRES type"
[ "$(field "$tmp/info" SKOG_TYRES 6)" = sim ] || fail "SKOG_TYRES clock is not the simulated time"
[ "$(field "$tmp/info" SKOG_TYRES 9)" = 1000.00 ] || fail "SKOG_TYRES rate $(field "$tmp/info" SKOG_TYRES 9)"
[ "$(field "$tmp/info" SKOG_ELEMENTS_3 9)" = 20.00 ] || fail "SKOG_ELEMENTS_3 rate"
[ "$(field "$tmp/info" SKOG_TYRES 10)" = 0 ] || fail "gaps in a complete log"
[ "$(field "$tmp/info" SKOG_TYRES 5)" = 0 ] || fail "bad records in a clean log"
grep -q problems "$tmp/info" && fail "problems reported in a clean log"
[ ! -s "$tmp/err" ] || fail "warnings on a clean log: $(cat "$tmp/err")"

# csv: a header and 1000 rows of 1 + 4 + 27 * 8 columns, steps 0..999 in order.
expect 0 "$sl" csv "$tmp/run.lcm" SKOG_TYRES -o "$tmp/tyres.csv"
[ "$(wc -l < "$tmp/tyres.csv")" -eq 1001 ] || fail "csv rows: $(wc -l < "$tmp/tyres.csv")"
head -n 1 "$tmp/tyres.csv" | grep -q '^log_timestamp,utime,step,distance,ntyres,force_x\[0\],' || fail "csv header"
head -n 1 "$tmp/tyres.csv" | tr ',' '\n' | grep -qx 'fz\[7\]' || fail "no fz[7] column"
awk -F, 'NF != 221 { exit 1 }' "$tmp/tyres.csv" || fail "csv column count"
awk -F, 'NR > 1 && $3 != NR - 2 { exit 1 }' "$tmp/tyres.csv" || fail "csv steps not 0..999 in order"
ls "$tmp" | grep -q '\.tmp' && fail "csv left a temporary file"
# Element messages carry the elements in contact, a different number each
# time: one table all the same, every message a row, no warning.
expect 0 "$sl" csv "$tmp/run.lcm" SKOG_ELEMENTS_4 -o "$tmp/el.csv"
[ "$(wc -l < "$tmp/el.csv")" -eq 21 ] || fail "element csv rows: $(wc -l < "$tmp/el.csv")"
[ ! -s "$tmp/err" ] || fail "element csv warned: $(cat "$tmp/err")"
[ "$(awk -F, 'NR > 1 { print $7 }' "$tmp/el.csv" | sort -u | wc -l)" -gt 1 ] \
  || fail "the contact element count never changes (the test needs it to)"
expect 0 "$sl" csv "$tmp/run.lcm" SKOG_RUN
grep -q '"front_left_1"' "$tmp/out" || fail "SKOG_RUN tyre names"
expect 1 "$sl" csv "$tmp/run.lcm" NO_SUCH_CHANNEL -o "$tmp/none.csv"
grep -q 'no channel NO_SUCH_CHANNEL (channels: SKOG_RUN, SKOG_TYRES' "$tmp/err" || fail "$(cat "$tmp/err")"
[ ! -e "$tmp/none.csv" ] || fail "a failed csv left its output"

# stats: every column of the 1000 messages.
expect 0 "$sl" stats "$tmp/run.lcm" SKOG_TYRES
awk '$1 == "fz[0]" { n = $2 } END { exit n != 1000 }' "$tmp/out" || fail "stats fz[0]"
awk '$1 == "step" { exit !($3 == 0 && $4 == 499.5 && $5 == 999) }' "$tmp/out" || fail "stats of step"
expect 0 "$sl" stats "$tmp/run.lcm"
grep -q '^SKOG_ELEMENTS_7  skog.tyre_elements_t  20 messages' "$tmp/out" || fail "stats of every channel"

# plot: PNGs, and nothing left by a failure.
expect 0 "$sl" plot "$tmp/run.lcm" SKOG_TYRES fz 'deflection[0]' -o "$tmp/fz.png"
[ "$(head -c 4 "$tmp/fz.png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "plot is not a PNG"
expect 0 "$sl" plot "$tmp/run.lcm" SKOG_STATE bogie_pitch --against distance -o "$tmp/bogies.png"
[ -s "$tmp/bogies.png" ] || fail "plot against distance"
expect 1 "$sl" plot "$tmp/run.lcm" SKOG_TYRES no_such_field -o "$tmp/bad.png"
expect 1 "$sl" plot "$tmp/run.lcm" SKOG_RUN tyre_names -o "$tmp/bad.png"
expect 1 "$sl" plot "$tmp/run.lcm" SKOG_RUN dt --against distance -o "$tmp/bad.png"
expect 1 "$sl" plot "$tmp/run.lcm" SKOG_TYRES fz -o "$tmp/no/such/dir/x.png"
[ ! -e "$tmp/bad.png" ] || fail "a failed plot left its output"
ls "$tmp" | grep -q '\.tmp' && fail "plot left a temporary file"

# A truncated final record: reported, the records before it kept.
size=$(wc -c < "$tmp/run.lcm")
head -c $((size - 100)) "$tmp/run.lcm" > "$tmp/cut.lcm"
"$sl" info "$tmp/cut.lcm" > "$tmp/info_cut" 2> "$tmp/err" || fail "info on a truncated log failed"
grep -q 'truncated final record' "$tmp/err" || fail "no warning of the truncation"
grep -q 'truncated final record at offset' "$tmp/info_cut" || fail "info does not report the truncation"
total=$(awk '$1 ~ /^SKOG_/ && NF == 10 { s += $4 } END { print s }' "$tmp/info_cut")
[ "$total" -eq 2160 ] || fail "truncated log: $total records, expected 2161 - 1"
"$sl" csv "$tmp/cut.lcm" SKOG_TYRES > /dev/null 2>&1 || fail "csv on a truncated log failed"

# Garbage before the log and zeros over records in the middle: skipped,
# reported, the rest read.
{ printf 'garbagegarbag'; cat "$tmp/run.lcm"; } > "$tmp/junk.lcm"
"$sl" info "$tmp/junk.lcm" > "$tmp/info_junk" 2> "$tmp/err" || fail "info on a log after garbage failed"
grep -q 'skipped 13 bytes at offset 0' "$tmp/err" || fail "garbage not reported: $(cat "$tmp/err")"
[ "$(count "$tmp/info_junk" SKOG_TYRES)" = 1000 ] || fail "garbage before the log lost records"
# (No element messages here: a 5000-byte hole then spans record headers.)
"$demo" --lcm "$tmp/holed.lcm" --time 1 --element-rate -1 --quiet
dd if=/dev/zero of="$tmp/holed.lcm" bs=1 seek=200000 count=5000 conv=notrunc 2> /dev/null
"$sl" info "$tmp/holed.lcm" > "$tmp/info_holed" 2> "$tmp/err" || fail "info on a holed log failed"
grep -q 'bytes skipped' "$tmp/info_holed" || fail "hole not reported"
n=$(count "$tmp/info_holed" SKOG_TYRES)
[ "$n" -ge 995 ] && [ "$n" -lt 1000 ] || fail "a 5000-byte hole took SKOG_TYRES to $n"
[ "$(field "$tmp/info_holed" SKOG_TYRES 10)" -ge 1 ] || fail "the hole is not a gap"
echo "ok"
