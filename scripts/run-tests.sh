#!/bin/sh
# Runs test programs and counts what they report.
#
#   run-tests.sh LABEL RESULTS_FILE PROGRAM...
#
# cmocka programs report "[  PASSED  ] N test(s)." and "[  FAILED  ] N
# test(s)"; a shell test (*.sh) is one test, passed when it exits 0. A
# program that dies without a count (a sanitizer abort, say) is one failure.
# Each program's output goes to its .log beside it; failures are shown.
# Each line ends with the program's wall-clock seconds, to find the slow ones.
# The totals are appended to RESULTS_FILE as "LABEL PASSED FAILED".
set -u
label=$1
results=$2
shift 2

total_pass=0
total_fail=0
for prog in "$@"; do
  log="$prog.log"
  start=$(date +%s.%N)
  case "$prog" in
    *.sh) sh "$prog" >"$log" 2>&1 ;;
    *) "$prog" >"$log" 2>&1 ;;
  esac
  rc=$?
  secs=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  case "$prog" in
    *.sh)
      if [ $rc -eq 0 ]; then pass=1; fail=0; else pass=0; fail=1; fi ;;
    *)
      pass=$(sed -n 's/.*\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -n 1)
      fail=$(sed -n 's/.*\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -n 1)
      pass=${pass:-0}
      fail=${fail:-0}
      if [ $rc -ne 0 ] && [ "$fail" -eq 0 ]; then fail=1; fi ;;
  esac
  name=$(basename "$prog")
  if [ "$fail" -eq 0 ]; then
    printf '  %-8s %-36s %4d passed %7s s\n' "$label" "$name" "$pass" "$secs"
  else
    printf '  %-8s %-36s %4d passed, %d FAILED (exit %d, %s s):\n' "$label" "$name" "$pass" "$fail" $rc "$secs"
    sed 's/^/      | /' "$log" | tail -n 60
  fi
  total_pass=$((total_pass + pass))
  total_fail=$((total_fail + fail))
done
echo "$label $total_pass $total_fail" >>"$results"
[ "$total_fail" -eq 0 ]
