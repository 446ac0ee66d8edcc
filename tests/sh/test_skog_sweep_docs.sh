#!/bin/sh
# Every command docs/skog-sweep.md shows ('    $ ' lines), in order, from
# the top of the tree with the build's tools on PATH: the worked study on
# track 5 (local, then GNU parallel finding it complete), its table and
# plots, and the Slurm section against a single-node cluster this test
# starts. Prints what the page quotes (the table) and checks the plots.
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

# the study's results are the sweep file's, under build/: start afresh
rm -rf "$top/build/sweeps/tyre-payload" "$top/build/sweeps/tyre-payload-slurm"
mkdir -p "$top/build/sweeps"
chmod 711 "$tmp"
slurm_start "$tmp/slurm"

sed -n 's/^    \$ //p' "$top/docs/skog-sweep.md" >"$tmp/commands"
[ "$(wc -l <"$tmp/commands")" -ge 10 ] || fail "fewer than 10 commands found in docs/skog-sweep.md"
n=0
while IFS= read -r cmd; do
  n=$((n + 1))
  printf '$ %s\n' "$cmd"
  t0=$(date +%s.%N)
  (cd "$top" && PATH="$b/bin:$PATH" sh -c "$cmd") >"$tmp/out" 2>"$tmp/err" </dev/null ||
    { cat "$tmp/out" "$tmp/err"; fail "docs command $n failed: $cmd"; }
  cat "$tmp/out"
  awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "(%.1f s)\n", b - a }'
  case "$cmd" in
    sbatch\ *) # the job must end before the page's next command reads it
      wait_until 300 sh -c '[ -z "$(squeue -h 2>/dev/null)" ]' || fail "the sbatch job did not end in 300 s"
      awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "(the job ended %.1f s after sbatch)\n", b - a }' ;;
    *"--engine parallel"*)
      grep -q '9 complete (skipped), 0 to run' "$tmp/out" || fail "parallel did not find the study complete" ;;
  esac
done <"$tmp/commands"

r=$top/build/sweeps/tyre-payload
[ "$(grep -c '	complete	' "$r/table.tsv")" -eq 9 ] || fail "the study's table has not 9 complete runs"
for p in mean_pressure_kPa bogie_rl_range_deg; do
  f=$r/plots/$p-vs-payload.png
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$f: not a PNG"
done
# what the page says of the study: the mean pressure rises with inflation
# at every payload, and with payload on every tyre, least on the softest;
# both bogies swing less on softer tyres, and less the more the bunk carries
awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { t = $(c["tyre"]); sub(/.*_/, "", t); sub(/kPa.tir/, "", t); p = $(c["payload"])
    k = t " " p; pr[k] = $(c["mean_pressure_kPa"]); fl[k] = $(c["bogie_fl_range_deg"]); rl[k] = $(c["bogie_rl_range_deg"]) }
  END {
    split("0 6000 12000", P, " ")
    for (j = 1; j <= 3; j++) {
      if (!(pr["100 " P[j]] < pr["200 " P[j]] && pr["200 " P[j]] < pr["300 " P[j]])) { print "pressure at " P[j]; bad = 1 }
      if (!(rl["100 " P[j]] < rl["300 " P[j]] && fl["100 " P[j]] < fl["300 " P[j]])) { print "bogies at " P[j]; bad = 1 }
    }
    split("100 200 300", T, " ")
    for (j = 1; j <= 3; j++) {
      if (!(rl[T[j] " 0"] > rl[T[j] " 6000"] && rl[T[j] " 6000"] > rl[T[j] " 12000"])) { print "rear bogie at " T[j]; bad = 1 }
      if (!(fl[T[j] " 0"] > fl[T[j] " 12000"])) { print "front bogie at " T[j]; bad = 1 }
      if (!(pr[T[j] " 0"] < pr[T[j] " 6000"] && pr[T[j] " 6000"] < pr[T[j] " 12000"])) { print "pressure at " T[j]; bad = 1 }
    }
    if (!(pr["100 12000"] - pr["100 0"] < pr["200 12000"] - pr["200 0"] &&
          pr["200 12000"] - pr["200 0"] < pr["300 12000"] - pr["300 0"])) { print "pressure rise with payload"; bad = 1 }
    exit bad
  }' "$r/table.tsv" || fail "the study no longer shows what docs/skog-sweep.md says of it"
# the cluster's runs are the same runs as the local ones
(cd "$top" && "$b/bin/skog-sweep" collect sweeps/track5-tyre-payload.sweep --no-timing -o "$tmp/local.tsv" >/dev/null)
(cd "$top" && "$b/bin/skog-sweep" collect sweeps/track5-tyre-payload.sweep --results build/sweeps/tyre-payload-slurm \
  --no-timing -o "$tmp/slurm.tsv" >/dev/null)
cmp "$tmp/local.tsv" "$tmp/slurm.tsv" || fail "the cluster's table differs from the local one"
grep -q '^#SBATCH --time=00:10:00$' "$top/build/sweeps/tyre-payload-slurm/slurm/tyre-payload.sbatch" ||
  fail "--sbatch did not reach the script"
echo "docs: $n commands ok"
