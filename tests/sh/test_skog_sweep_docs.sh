#!/bin/sh
# Every command docs/skog-sweep.md shows ('    $ ' lines), in order, from
# the top of the tree with the build's tools on PATH: the worked study on
# track 5 (local, then GNU parallel finding it complete), its table and
# plot, the same study on soft ground, and the Slurm section against a
# single-node cluster this test starts. Prints what the page quotes (the
# tables, each command's wall time and the load average before it), checks
# the plots and the trends the page states, and that the page's sweep file
# is sweeps/track5-tyre-payload.sweep.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
cli_tool=skog-sweep
. "$top/tests/sh/cli_lib.sh"
. "$top/tests/sh/sweep_lib.sh"
. "$top/tests/sh/slurm_lib.sh"
trap 'slurm_stop; rm -rf "$tmp"' EXIT
[ "$(id -u)" = 0 ] || fail "needs root: the test starts munged, slurmctld and slurmd"
[ -f "$top/build/tracks/track5.grid" ] || fail "build/tracks/track5.grid: not built (make all)"
doc=$top/docs/skog-sweep.md

# the page's sweep file is the study's, line for line (comments aside)
strip() { sed 's/#.*//; s/[[:space:]]*$//; s/^[[:space:]]*//' | grep -v '^$'; }
awk '/^    skog-sweep 1$/ { on = 1 } on && /^[^ ]/ { exit } on' "$doc" | strip >"$tmp/page.sweep"
strip <"$top/sweeps/track5-tyre-payload.sweep" >"$tmp/file.sweep"
cmp -s "$tmp/page.sweep" "$tmp/file.sweep" ||
  { diff "$tmp/page.sweep" "$tmp/file.sweep"; fail "the page's sweep file is not sweeps/track5-tyre-payload.sweep"; }

# the page's [runs] example, in place of the factors, is a plan of 2 runs
awk '/^    \[runs\]$/ { on = 1 } on && /^[^ ]/ { exit } on { sub(/^    /, ""); print }' "$doc" >"$tmp/runs"
[ "$(wc -l <"$tmp/runs")" -ge 3 ] || fail "no [runs] example found in docs/skog-sweep.md"
# (in the scratch folder: its paths, relative to sweeps/, made absolute)
sed '/^\[factors\]/,$d' "$top/sweeps/track5-tyre-payload.sweep" | cat - "$tmp/runs" |
  sed "s|\.\./|$top/|g" >"$tmp/runs.sweep"
expect 0 "$b/bin/skog-sweep" plan "$tmp/runs.sweep"
[ "$(wc -l <"$tmp/out")" -eq 3 ] || fail "the page's [runs] example: $(cat "$tmp/out")"

# the study's results are the sweep files', under build/: start afresh
rm -rf "$top/build/sweeps/tyre-payload" "$top/build/sweeps/tyre-payload-slurm" \
  "$top/build/sweeps/soft-tyre-payload" "$top/build/sweeps/level.grid"
mkdir -p "$top/build/sweeps"
chmod 711 "$tmp"
slurm_start "$tmp/slurm"

sed -n 's/^    \$ //p' "$doc" >"$tmp/commands"
[ "$(wc -l <"$tmp/commands")" -ge 13 ] || fail "fewer than 13 commands found in docs/skog-sweep.md"
n=0
while IFS= read -r cmd; do
  n=$((n + 1))
  printf '$ %s\n' "$cmd"
  load=$(cut -d' ' -f1 /proc/loadavg)
  t0=$(date +%s.%N)
  (cd "$top" && PATH="$b/bin:$PATH" sh -c "$cmd") >"$tmp/out" 2>"$tmp/err" </dev/null ||
    { cat "$tmp/out" "$tmp/err"; fail "docs command $n failed: $cmd"; }
  cat "$tmp/out"
  awk -v a="$t0" -v b="$(date +%s.%N)" -v l="$load" 'BEGIN { printf "(%.1f s; load average %s before it)\n", b - a, l }'
  case "$cmd" in
    sbatch\ *) # the job must end before the page's next command reads it
      wait_until 300 sh -c '[ -z "$(squeue -h 2>/dev/null)" ]' || fail "the sbatch job did not end in 300 s"
      awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "(the job ended %.1f s after sbatch)\n", b - a }' ;;
    *"--engine parallel"*)
      grep -q '6 complete (skipped), 0 to run' "$tmp/out" || fail "parallel did not find the study complete" ;;
  esac
done <"$tmp/commands"

hard=$top/build/sweeps/tyre-payload
soft=$top/build/sweeps/soft-tyre-payload
for r in "$hard" "$soft"; do
  [ "$(grep -c '	complete	' "$r/table.tsv")" -eq 6 ] || fail "$r/table.tsv: not 6 complete runs"
done
for f in "$hard/plots/mean_pressure_kPa-vs-tyre.png" "$soft/plots/rut_depth_max_m-vs-tyre.png"; do
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$f: not a PNG"
done
# what the page says of the study. Hard ground: the mean pressure rises
# with inflation at both payloads, and with payload on every tyre, least
# on the softest; both bogies swing more on stiffer tyres and less laden.
# Soft ground: the deepest rut and the compaction resistance rise with
# inflation and with payload; the mean pressure is below the hard
# ground's for every run.
awk -F'\t' 'FNR == 1 { g++; for (i = 1; i <= NF; i++) c[$i] = i; next }
  { t = $(c["tyre"]); sub(/.*_/, "", t); sub(/kPa.tir/, "", t); k = g " " t " " $(c["payload"])
    pr[k] = $(c["mean_pressure_kPa"])
    if (g == 1) { fl[k] = $(c["bogie_fl_range_deg"]); rl[k] = $(c["bogie_rl_range_deg"]) }
    else { rut[k] = $(c["rut_depth_max_m"]); cr[k] = $(c["compaction_R_N"]) } }
  function up(a, x, y, z) { return a[x] < a[y] && a[y] < a[z] }
  END {
    split("0 12000", P, " "); split("100 200 300", T, " ")
    for (j = 1; j <= 2; j++) {
      p = P[j]
      if (!up(pr, "1 100 " p, "1 200 " p, "1 300 " p)) { print "hard: pressure against inflation at " p; bad = 1 }
      if (!(fl["1 100 " p] < fl["1 300 " p] && rl["1 100 " p] < rl["1 300 " p])) { print "hard: bogies at " p; bad = 1 }
      if (!up(rut, "2 100 " p, "2 200 " p, "2 300 " p)) { print "soft: rut against inflation at " p; bad = 1 }
      if (!up(cr, "2 100 " p, "2 200 " p, "2 300 " p)) { print "soft: compaction against inflation at " p; bad = 1 }
    }
    for (j = 1; j <= 3; j++) {
      t = T[j]
      if (!(pr["1 " t " 0"] < pr["1 " t " 12000"])) { print "hard: pressure against payload at " t; bad = 1 }
      if (!(fl["1 " t " 0"] > fl["1 " t " 12000"] && rl["1 " t " 0"] > rl["1 " t " 12000"])) { print "hard: bogies laden at " t; bad = 1 }
      if (!(rut["2 " t " 0"] < rut["2 " t " 12000"] && cr["2 " t " 0"] < cr["2 " t " 12000"])) { print "soft: payload at " t; bad = 1 }
      for (j2 = 1; j2 <= 2; j2++)
        if (!(pr["2 " t " " P[j2]] < pr["1 " t " " P[j2]])) { print "soft above hard pressure at " t " " P[j2]; bad = 1 }
    }
    if (!(pr["1 100 12000"] - pr["1 100 0"] < pr["1 200 12000"] - pr["1 200 0"] &&
          pr["1 200 12000"] - pr["1 200 0"] < pr["1 300 12000"] - pr["1 300 0"])) { print "hard: pressure rise with payload"; bad = 1 }
    exit bad
  }' "$hard/table.tsv" "$soft/table.tsv" || fail "the study no longer shows what docs/skog-sweep.md says of it"
# the cluster's runs are the same runs as the local ones
(cd "$top" && "$b/bin/skog-sweep" collect sweeps/track5-tyre-payload.sweep --no-timing -o "$tmp/local.tsv" >/dev/null)
(cd "$top" && "$b/bin/skog-sweep" collect sweeps/track5-tyre-payload.sweep --results build/sweeps/tyre-payload-slurm \
  --no-timing -o "$tmp/slurm.tsv" >/dev/null)
cmp "$tmp/local.tsv" "$tmp/slurm.tsv" || fail "the cluster's table differs from the local one"
grep -q '^#SBATCH --time=00:10:00$' "$top/build/sweeps/tyre-payload-slurm/slurm/tyre-payload.sbatch" ||
  fail "--sbatch did not reach the script"
echo "docs: $n commands ok"
