#!/bin/sh
# A raw-observation job reduces to the same coordinates as its area file,
# to 1 mm (the area files are the instrument's reduction of the same
# observations rounded to the mm, made by tracks/make_tracks.py on its
# own): every reconstructed track, every point, by name.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
g2g=$BUILD/bin/geo2grid
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
for job in "$here"/tracks/track*.job; do
  are=${job%.job}.are
  "$g2g" points --quiet "$job" | grep -v '^#' | sort -k5 >"$t/job"
  "$g2g" points --quiet "$are" | grep -v '^#' | sort -k5 >"$t/are"
  n=$(wc -l <"$t/job")
  [ "$n" -gt 500 ] || { echo "FAIL: $job: only $n points"; exit 1; }
  [ "$(wc -l <"$t/are")" -eq "$n" ] || { echo "FAIL: $job and $are differ in points"; exit 1; }
  # columns: x y z # name
  paste "$t/job" "$t/are" | awk -v job="$(basename "$job")" '
    $5 != $10 { print "FAIL: " job ": point " $5 " against " $10; bad = 1; exit 1 }
    { d = sqrt(($1 - $6) ^ 2 + ($2 - $7) ^ 2 + ($3 - $8) ^ 2); if (d > m) { m = d; w = $5 } }
    END { if (bad) exit 1
          printf "%s: %d points, largest difference %.3f mm (point %s)\n", job, NR, 1000 * m, w
          if (m > 0.001) { print "FAIL: more than 1 mm"; exit 1 } }'
done
