#!/bin/sh
# The Valmet 840 in MuJoCo (skog-mjsim: MJCF written from the machine file,
# skog.tyre on the eight wheels, MuJoCo's heightfield of track 5 under the
# rest) beside skog-sim on ODE, both on the Skog tyre over track 5 at
# 1 m/s held straight, from skog-sim's state at t = 0 (its static
# equilibrium: skog-mjsim --start-from), both braked for 1 s first:
#  - the heightfield agrees with the Skog grid at its nodes (< 0.1 mm: the
#    rows lie the right way round);
#  - parked (braked, 3 s), the tyres' world-vertical sum Fz over the last
#    second equals the weight within 1 %;
#  - driven over the whole track, every bogie angle and the articulation's
#    roll agree with ODE's by distance within 0.5 deg RMS and 2 deg at
#    worst (compare_bogies.py); both real-time factors are printed.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
py=$(dirname "$b")/pyenv/bin/python
[ -x "$py" ] || py=$b/pyenv/bin/python
track=$b/tracks/track5.grid
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
[ -f "$track" ] || fail "$track not built"
cd "$top"

"$b/bin/skog-sim" --machine machines/valmet840.machine --track "$track" --speed 1 --settle 1 \
  --csv "$tmp/ode.csv" --summary "$tmp/ode.txt" --quiet || fail "skog-sim exited $?"
distance=$(awk '$1 == "distance_m" { print $2 }' "$tmp/ode.txt")
[ -n "$distance" ] || fail "no distance in skog-sim's summary"

mj() { "$b/bin/skog-mjsim" --machine machines/valmet840.machine --track "$track" \
  --start-from "$tmp/ode.csv" --plugin-dir "$b/lib/mujoco_plugin" --mjcf "$tmp/valmet840.xml" "$@"; }
mj --speed 0 --time 3 --settle 3 > "$tmp/parked.txt" || fail "skog-mjsim (parked) exited $?"
cat "$tmp/parked.txt"
awk '$1 == "hfield_vs_grid_max_m" { ok = ($2 + 0 < 1e-4) } END { exit !ok }' "$tmp/parked.txt" ||
  fail "the heightfield does not match the grid at its nodes"
awk '$1 == "weight_N" { w = $2 } $1 == "parked_sum_fz_N" { f = $2 }
  END { r = (f - w) / w; if (r < 0) r = -r; exit !(w > 0 && r <= 0.01) }' "$tmp/parked.txt" ||
  fail "parked sum Fz is not the weight within 1 %"

mj --speed 1 --settle 1 --distance "$distance" --csv "$tmp/mujoco.csv" > "$tmp/drive.txt" ||
  fail "skog-mjsim (driving) exited $?"
"$py" plugins/mujoco/forwarder/compare_bogies.py "$tmp/ode.csv" "$tmp/mujoco.csv" ||
  fail "the bogie angles differ between the engines"
grep -E '^(us_per_step|wall_s|steps)' "$tmp/ode.txt" | sed 's/^/ODE /'
grep -E '^(wall_s|steps)' "$tmp/drive.txt" | sed 's/^/MuJoCo /'
echo "real-time factor: ODE $(awk '$1 == "real_time_factor" { print $2 }' "$tmp/ode.txt")," \
  "MuJoCo $(awk '$1 == "real_time_factor" { print $2 }' "$tmp/drive.txt")"
