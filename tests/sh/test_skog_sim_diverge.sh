#!/bin/sh
# A blown-up run is a failure (docs/skog-sim.md): skog-sim stops with exit
# 1 and one line naming when and what (the body and the bound), never a
# normal summary. The accepted values are stable at dt = 1 ms
# (test_skog_sim_limits.sh); two ways to blow a run up with them at a
# larger --dt: the largest radial damping (5e5 N s/m) at 2 ms, and the
# largest drive torque and speed gains at 8 ms. (Before the bounds were
# tightened, C_RADIAL = 1e7 reached 6 GJ and -106 m/s in 10 ms at 1 ms, and
# a drive of 1e7 N m with gains of 1000 24 GJ, both with status 0.)
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
sim=$b/bin/skog-sim
cli_tool=skog-sim
. "$top/tests/sh/cli_lib.sh"

"$b/bin/skog-track" flat -o "$tmp/flat.grid" --length 30 --width 6 --cell 0.1
m=$top/machines/valmet840.machine
diverges() {
  expect 1 "$sim" --track "$tmp/flat.grid" --time 5 --summary "$tmp/summary.txt" "$@"
  grep -Eq "^skog-sim: the simulation diverged at t = [0-9.]+ s: [a-z_0-9]+ (moves|turns|rose)" "$tmp/err" ||
    fail "not named: $(cat "$tmp/err")"
  [ ! -e "$tmp/summary.txt" ] || fail "a diverged run wrote its summary"
}
diverges --machine "$m" --tyre-set C_RADIAL=5e5 --dt 0.002
echo "C_RADIAL = 5e5 at 2 ms: $(cat "$tmp/err")"
mkdir "$tmp/machines"
sed 's/^max_wheel_torque .*/max_wheel_torque = 1e5/; s/^speed_kp .*/speed_kp = 50/; s/^speed_ki .*/speed_ki = 100/' \
  "$m" >"$tmp/machines/wild.machine"
grep -q '^speed_ki = 100$' "$tmp/machines/wild.machine" || fail "the machine file changed its keys"
ln -s "$top/tyres" "$tmp/tyres"
diverges --machine "$tmp/machines/wild.machine" --dt 0.008
echo "ok: diverged runs fail, naming when and what"
