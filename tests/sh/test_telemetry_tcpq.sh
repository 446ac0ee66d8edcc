#!/bin/sh
# An LCM tcpq:// URL whose server does not answer: skog-sim says so in one
# line naming the URL and the reason, exit 1, where LCM's tcpq provider
# printed three lines of its own and skog-sim a fourth (tcpq_probe.c asks
# before LCM does). With LCM's own server (the Java TCPService of
# liblcm-java) listening, the same run publishes and exits 0 with nothing
# on standard error. Inside a private network namespace (unshare -n) with
# only loopback: nothing listens there but what the test starts.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
sim=$b/bin/skog-sim
cli_tool=skog-sim
. "$top/tests/sh/cli_lib.sh"
unshare -n true 2>/dev/null || fail "cannot make a private network namespace (unshare -n)"
jar=/usr/share/java/lcm.jar
[ -f "$jar" ] || fail "$jar is missing (make deps: liblcm-java)"
"$b/bin/skog-track" flat -o "$tmp/flat.grid" --length 14 --width 5 --cell 0.1
run="$sim --machine $top/machines/valmet840.machine --track $tmp/flat.grid --time 0.05 --quiet"

in_netns() { unshare -n sh -c "ip link set lo up && $*"; }
expect 1 in_netns "$run --lcm tcpq://127.0.0.1:7700"
grep -qx "skog-sim: --lcm: telemetry: tcpq://127.0.0.1:7700: cannot connect to the LCM tcpq server (127.0.0.1:7700: Connection refused)" \
  "$tmp/err" || fail "refused server: $(cat "$tmp/err")"
expect 1 in_netns "$run --lcm tcpq://"
grep -q "(127.0.0.1:7700: Connection refused)" "$tmp/err" || fail "LCM's default address: $(cat "$tmp/err")"
expect 1 in_netns "$run --lcm tcpq://no-such-host.invalid:7700"
grep -q "tcpq://no-such-host.invalid:7700: cannot connect" "$tmp/err" || fail "unknown host: $(cat "$tmp/err")"

# LCM's server: it prints a status line a second once it listens
in_netns "java -cp $jar lcm.lcm.TCPService 7700 >$tmp/server.out 2>&1 & j=\$!
  n=0; until grep -qs clients $tmp/server.out || [ \$n -ge 300 ]; do sleep 0.1; n=\$((n + 1)); done
  $run --lcm tcpq://127.0.0.1:7700 >$tmp/out 2>$tmp/err; echo \$? >$tmp/rc; kill \$j" || true
[ "$(cat "$tmp/rc")" = 0 ] || fail "with LCM's server: exit $(cat "$tmp/rc"): $(cat "$tmp/err")"
[ ! -s "$tmp/err" ] || fail "with LCM's server: $(cat "$tmp/err")"
echo "ok: a tcpq:// server that does not answer is one line; one that does is used"
