#!/bin/sh
# skog-sweep run on each engine against the real thing: local workers, GNU
# parallel (with an --sshloginfile naming this machine), and a Slurm job
# array on a single-node cluster this test starts (tests/sh/slurm_lib.sh);
# the three give identical tables and bit-identical CSVs. A complete run is
# skipped; a changed input file reruns the runs that read it, no others; a
# failed run is reported with its log and is retried alone with --only; a
# soil factor reaches skog-sim's --soil. One 4-run sweep serves them all
# (the later parts reuse the local engine's complete runs), so that the
# test costs about 20 short runs; the chunked script that sbatch submits
# itself is run by test_skog_sweep_docs.sh.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
cli_tool=skog-sweep
. "$top/tests/sh/cli_lib.sh"
. "$top/tests/sh/sweep_lib.sh"
. "$top/tests/sh/slurm_lib.sh"
trap 'slurm_stop; rm -rf "$tmp"' EXIT
[ "$(id -u)" = 0 ] || fail "needs root: the test starts munged, slurmctld and slurmd"

sweep_setup 2 0.3
s=$tmp/s.sweep
res=$tmp/small.results
secs() { date +%s.%N; }
took() { awk -v a="$1" -v b="$(secs)" 'BEGIN { printf "%.1f s", b - a }'; }

# local
t0=$(secs)
expect 0 "$sw" run "$s" --engine local --jobs 2
echo "local: 4 runs, $(took "$t0")"
grep -q '^skog-sweep: 4 runs: 0 complete (skipped), 4 to run (local, 2 at once)$' "$tmp/out" || fail "local: $(cat "$tmp/out")"
grep -q '^skog-sweep: ran 4: 4 of 4 runs complete, 0 failed, 0 not run$' "$tmp/out" || fail "local: $(cat "$tmp/out")"
[ "$(grep -c '^skog-sweep: \[[1-4]/4\] [0-9a-f]* complete' "$tmp/err")" -eq 4 ] || fail "no progress line per run: $(cat "$tmp/err")"
expect 0 "$sw" collect "$s" --no-timing -o "$tmp/local.tsv"
[ "$(wc -l <"$tmp/local.tsv")" -eq 5 ] || fail "the table has not 4 runs"
[ "$(cut -f2 "$tmp/local.tsv" | sort | uniq -c | awk '{ print $1, $2 }' | tr '\n' ' ')" = "4 complete 1 state " ] ||
  fail "not every run complete in the table"
grep -q '	fl1_peak_fz_N	' "$tmp/local.tsv" && grep -q '	mean_pressure_kPa	' "$tmp/local.tsv" &&
  grep -q '	bogie_fl_range_deg' "$tmp/local.tsv" || fail "figures missing from the table: $(head -n 1 "$tmp/local.tsv")"
if grep -q real_time_factor "$tmp/local.tsv"; then fail "--no-timing kept the timing"; fi
expect 0 "$sw" collect "$s"
head -n 1 "$res/table.tsv" | grep -q '	wall_s	real_time_factor$' || fail "the timing is not last in the table"
# physics the table must show: payload raises the summed mean Fz, by its weight
awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $(c["tyre"]) ~ /t100/ { fz[$(c["payload"])] = $(c["sum_mean_fz_N"]) }
  END { d = fz[6000] - fz[0]; w = 6000 * 9.81; if (d < 0.9 * w || d > 1.1 * w) { print d, w; exit 1 } }' \
  "$tmp/local.tsv" || fail "6 t of payload does not add its weight (within 10 %) to the summed mean Fz"

# on a terminal (script(1) gives one) the progress is a bar redrawn in place
first=$(cut -f1 "$tmp/local.tsv" | sed -n 2p)
script -qec "$sw run $s --results $tmp/tty --only $first" /dev/null >"$tmp/tty.out" </dev/null ||
  { cat "$tmp/tty.out"; fail "local run on a terminal"; }
grep -q "$(printf '\r')local \[#*\.*\] 1/1 " "$tmp/tty.out" || fail "no progress bar on a terminal: $(cat -v "$tmp/tty.out")"
[ -f "$tmp/tty/runs/$first/done" ] || fail "the run on a terminal is not complete"

# options of one engine refused on another
expect 2 "$sw" run "$s" --engine local --submit
expect 2 "$sw" run "$s" --engine slurm --sshloginfile "$tmp/hosts"
expect 2 "$sw" run "$s" --engine slurm --sbatch "$(printf -- '--time=5\necho injected')"

# a complete run is skipped
expect 0 "$sw" run "$s" --engine local
grep -q '^skog-sweep: 4 runs: 4 complete (skipped), 0 to run' "$tmp/out" || fail "re-run: $(cat "$tmp/out")"

# GNU parallel, on the hosts of an sshloginfile: ':' is this machine
printf '2/:\n' >"$tmp/hosts"
t0=$(secs)
expect 0 "$sw" run "$s" --engine parallel --sshloginfile "$tmp/hosts" --results "$tmp/par"
echo "parallel: 4 runs, $(took "$t0")"
grep -q 'ran 4: 4 of 4 runs complete' "$tmp/out" || fail "parallel: $(cat "$tmp/out" "$tmp/err")"
[ "$(awk 'NR > 1 && $2 == ":" && $7 == 0' "$tmp/par/parallel/joblog" | wc -l)" -eq 4 ] ||
  fail "parallel's job log has not 4 successful jobs on ':'"
expect 0 "$sw" collect "$s" --results "$tmp/par" --no-timing -o "$tmp/parallel.tsv"
cmp "$tmp/local.tsv" "$tmp/parallel.tsv" || fail "parallel's table differs from the local one"

# Slurm: a real single-node cluster, a job array of one task per run
chmod 711 "$tmp" # munged, as the munge user, must reach its folder
t0=$(secs)
slurm_start "$tmp/slurm"
echo "slurm: the cluster up in $(took "$t0")"
t0=$(secs)
expect 0 "$sw" run "$s" --engine slurm --submit --timeout 120 --poll 0.5 --results "$tmp/slu"
echo "slurm: 4 runs in 4 array tasks, $(took "$t0")"
grep -q '^skog-sweep: submitted job [0-9]*: 4 array tasks$' "$tmp/out" || fail "slurm: $(cat "$tmp/out")"
grep -q 'ran 4: 4 of 4 runs complete' "$tmp/out" || fail "slurm: $(cat "$tmp/out" "$tmp/err")"
grep -q '^#SBATCH --array=0-3$' "$tmp/slu/slurm/small.sbatch" || fail "not a 4-task array"
expect 0 "$sw" collect "$s" --results "$tmp/slu" --no-timing -o "$tmp/slurm.tsv"
cmp "$tmp/local.tsv" "$tmp/slurm.tsv" || fail "Slurm's table differs from the local one"
t0=$(secs)
slurm_stop
echo "slurm: the cluster stopped in $(took "$t0")"
# chunks of 3 runs per task, 1 task at once: the script alone
expect 0 "$sw" run "$s" --engine slurm --chunk 3 --jobs 1 --results "$tmp/slu3"
script=$(sed -n 's/.*submit it with: sbatch //p' "$tmp/out")
grep -q '^#SBATCH --array=0-1%1$' "$script" || fail "4 runs in chunks of 3 with --jobs 1: $(grep array "$script")"
for id in $(cut -f1 "$tmp/local.tsv" | tail -n +2); do
  for r in par slu; do
    cmp -s "$res/runs/$id/run.csv" "$tmp/$r/runs/$id/run.csv" || fail "$r: run $id's CSV differs"
  done
done

# a changed input reruns the runs that read it, and only those
printf '$ touched\n' >>"$tmp/t300.tir"
exits 1 "$sw" status "$s"
grep -q '^skog-sweep: 4 runs: 2 complete, 2 stale$' "$tmp/out" || fail "status after a change: $(tail -n 1 "$tmp/out")"
expect 0 "$sw" run "$s"
grep -q '^skog-sweep: 4 runs: 2 complete (skipped), 2 to run (2 with changed inputs)' "$tmp/out" ||
  fail "a changed tyre file: $(cat "$tmp/out")"

# a failed run: reported with its log, the others complete; retried alone.
# Its payload-0 runs are the small sweep's, complete in the same results.
sed 's/^payload = .*/payload = 0 50000/' "$s" >"$tmp/f.sweep"
exits 1 "$sw" run "$tmp/f.sweep" --results "$res"
grep -q '^skog-sweep: 4 runs: 2 complete (skipped), 2 to run' "$tmp/out" || fail "failing sweep: $(cat "$tmp/out")"
grep -q 'ran 2: 2 of 4 runs complete, 2 failed, 0 not run' "$tmp/out" || fail "failing sweep: $(cat "$tmp/out")"
grep -q "^skog-sweep: run [0-9a-f]* failed (exit 1): $res/runs/[0-9a-f]*/log.txt: skog-sim: .*rated payload" "$tmp/err" ||
  fail "a failed run is not reported with its log and reason: $(cat "$tmp/err")"
bad=$(sed -n 's/^skog-sweep: run \([0-9a-f]*\) failed.*/\1/p' "$tmp/err" | head -n 1)
exits 1 "$sw" status "$tmp/f.sweep" --results "$res"
grep -q "^$bad  *failed" "$tmp/out" || fail "status does not show $bad failed"
exits 1 "$sw" run "$tmp/f.sweep" --results "$res" --only "$(echo "$bad" | cut -c1-6)"
grep -q '^skog-sweep: 1 runs: 0 complete (skipped), 1 to run' "$tmp/out" || fail "--only: $(cat "$tmp/out")"
[ "$(grep -c '^skog-sweep: run .* failed' "$tmp/err")" -eq 1 ] || fail "--only ran more than the one run: $(cat "$tmp/err")"
expect 1 "$sw" run "$tmp/f.sweep" --results "$res" --only 0000000
grep -q "0000000: no run of the sweep has this id" "$tmp/err" || fail "--only with a wrong id"

# the soil key: passed to skog-sim --soil, its figures in the table; or,
# with a skog-sim that has no --soil, refused naming the sweep's line
sed 's/^name = small$/name = soil/; s/^payload = .*/payload = 0/; s/^tyre = .*/tyre = t100.tir/' "$s" >"$tmp/soil.sweep"
printf 'soil = %s %s\n' "$top/soils/dry_sand_lll.soil" "$top/soils/clayey_soil_thailand_38.soil" >>"$tmp/soil.sweep"
if "$b/bin/skog-sim" --help | grep -q -- '--soil'; then
  expect 0 "$sw" run "$tmp/soil.sweep"
  grep -q 'ran 2: 2 of 2 runs complete' "$tmp/out" || fail "soil sweep: $(cat "$tmp/out")"
  expect 0 "$sw" collect "$tmp/soil.sweep" --no-timing -o "$tmp/soil.tsv"
  awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; if (!c["rut_depth_max_m"] || !c["fl1_rut_mean_m"] || !c["soil"]) exit 1; next }
    !($(c["rut_depth_max_m"]) > 0 && $(c["fl1_rut_mean_m"]) > 0 && $(c["soil"]) ~ /\.soil$/) { exit 1 }' "$tmp/soil.tsv" ||
    { head -n 2 "$tmp/soil.tsv"; fail "no soil, or no rut depth, in the soil sweep's table"; }
  for f in "$tmp"/soil.results/runs/*/summary.txt; do
    grep -q '^soil  *.*\.soil$' "$f" || fail "$f: the run was not on soil"
  done
else
  expect 1 "$sw" run "$tmp/soil.sweep"
  grep -q "soil.sweep:[0-9]*: soil: .*skog-sim has no --soil option" "$tmp/err" || fail "soil: $(cat "$tmp/err")"
fi
echo "engines: ok"
