#!/bin/sh
# Parked and braked on a 15 deg slope, facing up it (along) and standing
# across it: the machine creeps less than 1 cm in 60 s. The machine starts
# on the slope, levelled to it, brakes on; it is left 5 s to settle; the
# creep is the distance (3D) the front frame's centre of gravity moves
# between t = 5 s and t = 65 s (CSV rows every second). Friction 0.8; the
# slope needs 0.27 of it. The two runs go side by side (two cores).
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -e "$b/lib/libskog_ode.so" ] || { echo "FAIL: the ODE plug-in is not built: $b/lib/libskog_ode.so"; exit 1; }
# along: the slope rises along x, the machine faces +x; across: it rises along y
"$b/bin/skog-track" slope -o "$tmp/along.grid" --angle 15 --dir x --length 14 --width 6 --cell 0.1
"$b/bin/skog-track" slope -o "$tmp/across.grid" --angle 15 --dir y --length 14 --width 8 --cell 0.1

for way in along across; do
  "$b/bin/skog-sim" --machine "$top/machines/valmet840.machine" --track "$tmp/$way.grid" --heading 0 \
    --speed 0 --time 65 --csv "$tmp/$way.csv" --csv-interval 1 --quiet 2>"$tmp/$way.err" &
done
wait
status=0
for way in along across; do
  [ -s "$tmp/$way.csv" ] || { cat "$tmp/$way.err"; echo "FAIL: $way: no CSV"; exit 1; }
  awk -F, -v way=$way '
    NR == 1 { next }
    $1 + 0 == 5 { x0 = $4; y0 = $5; z0 = $6; seen = 1 }
    { x = $4; y = $5; z = $6; t = $1 }
    END {
      if (!seen || t + 0 != 65) { print "FAIL: " way ": the CSV lacks t = 5 s or t = 65 s"; exit 1 }
      d = sqrt((x - x0) ^ 2 + (y - y0) ^ 2 + (z - z0) ^ 2)
      printf "%-6s creep from 5 s to 65 s: %.2f mm\n", way, 1000 * d
      if (!(d < 0.01)) { print "FAIL: " way ": creep of 1 cm or more"; exit 1 }
    }' "$tmp/$way.csv" || status=1
done
exit $status
