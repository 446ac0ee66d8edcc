#!/bin/sh
# Every geo2grid reader refuses each file of tests/geo2grid/malformed with
# exit status 1 and exactly the one line listed in its EXPECTED file
# ("geo2grid: FILE:LINE: label/field: what is wrong"), and writes no output.
set -u
here=$(cd "$(dirname "$0")/../.." && pwd)
g2g=$BUILD/bin/geo2grid
dir=$here/tests/geo2grid/malformed
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$dir" || exit 1
fail=0
count=0
while IFS='|' read -r file opt want; do
  case "$file" in '#'*|'') continue ;; esac
  count=$((count + 1))
  if [ -n "$opt" ]; then
    # an option's file: give it with a valid survey
    printf '0 0 0\n1 0 0\n0 1 1\n' >"$out/ok.xyz"
    "$g2g" "$opt" "$file" "$out/ok.xyz" -o "$out/x.grid" 2>"$out/err"
  else
    "$g2g" "$file" -o "$out/x.grid" 2>"$out/err"
  fi
  rc=$?
  got=$(cat "$out/err")
  lines=$(wc -l <"$out/err")
  if [ $rc -ne 1 ] || [ "$lines" -ne 1 ] || [ "$got" != "geo2grid: $want" ]; then
    echo "FAIL $file: exit $rc, $lines line(s)"
    echo "  want: geo2grid: $want"
    echo "  got:  $got"
    fail=1
  fi
  if [ -e "$out/x.grid" ] || ls -a "$out" | grep -q '\.tmp-'; then
    echo "FAIL $file: an output file was left behind"
    fail=1
  fi
done <EXPECTED
echo "$count malformed files checked"
[ "$count" -ge 50 ] || { echo "FAIL: the corpus is smaller than expected"; fail=1; }
exit $fail
