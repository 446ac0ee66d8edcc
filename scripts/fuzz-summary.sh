#!/bin/sh
# make fuzz's summary: each target's executions and executions per second
# (libFuzzer's -print_final_stats, from BUILD/fuzz/NAME.fuzz.log), and the
# time it would take to reach 10^7 executions at that rate; and the
# executions per CPU second (user + system, from BUILD/fuzz/NAME.cpu, which
# fuzz-run.sh writes), the rate on a machine of its own.
#
#   fuzz-summary.sh BUILD/fuzz/NAME...
set -u
printf '%-28s %12s %10s %14s %14s\n' target executions execs/s "1e7 execs in" "execs/CPU s"
for prog in "$@"; do
  log=$prog.fuzz.log
  n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" 2>/dev/null | tail -n 1)
  r=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" 2>/dev/null | tail -n 1)
  cpu=$(awk '{ print $1 + $2 }' "$prog.cpu" 2>/dev/null | tail -n 1)
  awk -v t="$(basename "$prog")" -v n="${n:-0}" -v r="${r:-0}" -v c="${cpu:-0}" 'BEGIN {
    s = r > 0 ? 1e7 / r : -1
    when = s < 0 ? "-" : s < 3600 ? sprintf("%.0f min", s / 60) : sprintf("%.1f h", s / 3600)
    per_cpu = c > 0 ? sprintf("%.0f", n / c) : "-"
    printf "%-28s %12d %10d %14s %14s\n", t, n, r, when, per_cpu
  }'
done
