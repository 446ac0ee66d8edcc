#!/bin/sh
# The documented ranges are what stays stable at dt = 1 ms (measured on
# track 5 by bisection, docs/formats/machine.md and tyre.md): a value just
# outside is refused before the run, naming file, line and key (or the
# option), and the values at the bounds run. C_RADIAL = 1e7 and a drive of
# 1e7 N m with gains of 1000 were accepted and blew up.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
sim=$b/bin/skog-sim
cli_tool=skog-sim
. "$top/tests/sh/cli_lib.sh"

"$b/bin/skog-track" flat -o "$tmp/flat.grid" --length 30 --width 6 --cell 0.1
m=$top/machines/valmet840.machine
run() { "$sim" --track "$tmp/flat.grid" --time 1 --quiet "$@"; }
mkdir "$tmp/machines"
ln -s "$top/tyres" "$tmp/tyres"
machine() { # name, then sed expressions on the shipped machine
  name=$1
  shift
  sed "$@" "$m" >"$tmp/machines/$name.machine"
}
refused() { # file, key, the expected 'KEY: VALUE is out of range [LO, HI] UNIT'
  line=$(grep -n "^$2 =" "$tmp/machines/$1.machine" | cut -d: -f1)
  expect 1 run --machine "$tmp/machines/$1.machine"
  grep -qF "$1.machine:$line: [driveline]: $3" "$tmp/err" || fail "$1: $(cat "$tmp/err")"
}

# the drive: just outside each bound, then all three at their bounds
machine torque -e 's/^max_wheel_torque = [^ ]*/max_wheel_torque = 100001/'
refused torque max_wheel_torque "max_wheel_torque: 100001 is out of range [0.001, 100000] N m"
machine kp -e 's/^speed_kp = [^ ]*/speed_kp = 50.1/'
refused kp speed_kp "speed_kp: 50.1 is out of range [0, 50]"
machine ki -e 's/^speed_ki = [^ ]*/speed_ki = 100.1/'
refused ki speed_ki "speed_ki: 100.1 is out of range [0, 100] 1/s"
machine corner -e 's/^max_wheel_torque = [^ ]*/max_wheel_torque = 100000/' \
  -e 's/^speed_kp = [^ ]*/speed_kp = 50/' -e 's/^speed_ki = [^ ]*/speed_ki = 100/'
expect 0 run --machine "$tmp/machines/corner.machine"

# radial damping: the option, a tyre file, and the bound itself
expect 2 run --machine "$m" --tyre-set C_RADIAL=5.01e5 # a usage error: the option's value
grep -qF -- "--tyre-set: C_RADIAL: 501000 is out of range: must be [0, 500000] N s/m" "$tmp/err" ||
  fail "--tyre-set: $(cat "$tmp/err")"
sed 's/^C_RADIAL .*/C_RADIAL      = 5.01e5/' "$top/tyres/forestry_600_55_26.5_100kPa.tir" >"$tmp/tyres-c.tir"
line=$(grep -n '^C_RADIAL' "$tmp/tyres-c.tir" | cut -d: -f1)
machine damped -e "s|^tyre = .*|tyre = $tmp/tyres-c.tir|"
expect 1 run --machine "$tmp/machines/damped.machine"
grep -q "tyres-c.tir:$line: .*C_RADIAL" "$tmp/err" || fail "the tyre file: $(cat "$tmp/err")"
expect 0 run --machine "$m" --tyre-set C_RADIAL=5e5
echo "ok: values just outside the stable ranges refused with file, line and key; the bounds run"
