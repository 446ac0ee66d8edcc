#!/bin/sh
# A local sweep stopped halfway (SIGTERM): the runs it finished stay
# complete, the ones in flight are killed with it and leave nothing
# behind; the re-run does exactly the missing runs, and its table equals
# that of the same sweep run without a stop.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
cli_tool=skog-sweep
. "$top/tests/sh/cli_lib.sh"
. "$top/tests/sh/sweep_lib.sh"

sweep_setup 3 1
s=$tmp/s.sweep
res=$tmp/small.results

"$sw" run "$s" --jobs 2 >"$tmp/first.out" 2>"$tmp/first.err" &
pid=$!
wait_until 120 sh -c "[ \$(ls $res/runs/*/done 2>/dev/null | wc -l) -ge 2 ]" || fail "no 2 runs complete in 120 s"
kill -TERM $pid
set +e
wait $pid
rc=$?
set -e
[ $rc -eq 143 ] || { cat "$tmp/first.out" "$tmp/first.err"; fail "a stopped sweep exits $rc, not 128 + 15"; }
grep -q 'stopped by signal 15; run the sweep again to finish it' "$tmp/first.err" || fail "no word of the stop: $(cat "$tmp/first.err")"
k=$(complete_count "$res")
[ "$k" -ge 2 ] && [ "$k" -lt 6 ] || fail "$k of 6 complete after the stop: not halfway"
echo "stopped after $k of 6 runs"
if ps -eo args | grep "$res" | grep -v grep | grep -q skog-sim; then fail "a skog-sim of the stopped sweep still runs"; fi
[ -z "$(find "$res/runs" -name '*.tmp*')" ] || fail "temporary files left: $(find "$res/runs" -name '*.tmp*')"
exits 1 "$sw" status "$s"
awk 'NR > 1 && $1 ~ /^[0-9a-f]+$/ && $2 != "complete" { print $1 }' "$tmp/out" | sort >"$tmp/missing"
[ "$(wc -l <"$tmp/missing")" -eq $((6 - k)) ] || fail "status does not list the $((6 - k)) missing runs"

# the re-run: exactly the missing runs
expect 0 "$sw" run "$s" --jobs 2
grep -q "^skog-sweep: 6 runs: $k complete (skipped), $((6 - k)) to run" "$tmp/out" || fail "re-run: $(cat "$tmp/out")"
sed -n 's/^skog-sweep: \[[0-9]*\/[0-9]*\] \([0-9a-f]*\) complete.*/\1/p' "$tmp/err" | sort >"$tmp/rerun"
cmp -s "$tmp/missing" "$tmp/rerun" || { diff "$tmp/missing" "$tmp/rerun"; fail "the re-run did other runs than the missing ones"; }
expect 0 "$sw" collect "$s" --no-timing -o "$tmp/resumed.tsv"

# the same sweep without a stop
expect 0 "$sw" run "$s" --jobs 2 --results "$tmp/whole"
expect 0 "$sw" collect "$s" --results "$tmp/whole" --no-timing -o "$tmp/whole.tsv"
[ "$(grep -c '	complete	' "$tmp/whole.tsv")" -eq 6 ] || fail "the whole sweep is not 6 complete runs"
cmp "$tmp/resumed.tsv" "$tmp/whole.tsv" || { diff "$tmp/resumed.tsv" "$tmp/whole.tsv" | head; fail "the resumed table differs"; }
echo "resume: ok"
