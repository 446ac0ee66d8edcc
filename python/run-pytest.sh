#!/bin/sh
# Runs pytest and counts its tests into the results file as run-tests.sh
# does for the other stages ("python PASSED FAILED"), from pytest's JUnit
# XML: a test that failed or errored is a failure, a skipped one neither.
# A run that reports nothing (pytest could not start, collected nothing)
# is one failure.
#
#   run-pytest.sh PYTHON RESULTS_FILE PATH...
set -u
py=$1
results=$2
shift 2
dir=$(dirname "$results")
mkdir -p "$dir"
xml="$dir/pytest.xml"
log="$dir/pytest.log"
rm -f "$xml"
"$py" -m pytest -p no:cacheprovider -q -rfE --junitxml="$xml" "$@" >"$log" 2>&1
rc=$?
counts=$("$py" - "$xml" <<'PY'
import sys
import xml.etree.ElementTree as ET
try:
    root = ET.parse(sys.argv[1]).getroot()
except Exception:
    print("0 0 0"); sys.exit()
suites = [root] if root.tag == "testsuite" else root.findall("testsuite")
t = sum(int(s.get("tests", 0)) for s in suites)
f = sum(int(s.get("failures", 0)) + int(s.get("errors", 0)) for s in suites)
k = sum(int(s.get("skipped", 0)) for s in suites)
print(t - f - k, f, k)
PY
)
set -- $counts
pass=$1 fail=$2 skip=$3
if [ "$rc" -ne 0 ] && [ "$fail" -eq 0 ]; then fail=1; fi
if [ "$pass" -eq 0 ] && [ "$fail" -eq 0 ]; then fail=1; fi
if [ "$fail" -eq 0 ]; then
  printf '  %-8s %-36s %4d passed%s\n' python pytest "$pass" \
    "$([ "$skip" -gt 0 ] && printf ', %d skipped' "$skip")"
else
  printf '  %-8s %-36s %4d passed, %d FAILED (exit %d):\n' python pytest "$pass" "$fail" "$rc"
  sed 's/^/      | /' "$log" | tail -n 60
fi
echo "python $pass $fail" >>"$results"
[ "$fail" -eq 0 ]
