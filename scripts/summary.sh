#!/bin/sh
# Adds up the per-stage totals that run-tests.sh wrote and prints the one
# closing line: "total: N passed, N failed". Exits non-zero on any failure.
set -u
results=$1
[ -f "$results" ] || { echo "total: 0 passed, 1 failed"; exit 1; }
awk '{ p += $2; f += $3 } END { printf "total: %d passed, %d failed\n", p, f; exit (f > 0 || p == 0) }' "$results"
