#!/bin/sh
# Live LCM: lcm-logger records the udpm:// stream of a short
# skog-telemetry-demo run (8 tyres, 1 s at 1 ms, paced at real time), and
# skog-log reads that log with the same channels, types and counts as the
# log the same run writes directly (file://), no gaps or bad records, and
# the very same decoded tyre data (every column but the log timestamp).
#
# Multicast stays inside a private network namespace (unshare -n) whose
# only interface is loopback with a route for 224.0.0.0/4: nothing is ever
# sent on the machine's real interfaces.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
sl=$b/bin/skog-log
demo=$b/bin/skog-telemetry-demo
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v lcm-logger > /dev/null || fail "lcm-logger is not installed (make deps: liblcm-bin)"
unshare -n true 2> /dev/null || fail "cannot make a private network namespace (unshare -n): needs root or user namespaces"

url='udpm://239.255.76.67:7667?ttl=0'
# lcm-logger runs under real-time scheduling where this user may ask for it
# (root, or CAP_SYS_NICE). On a loaded machine the kernel keeps every
# datagram (no receive-buffer errors in /proc/net/snmp), but the logger
# drops messages once more than LCM's default 30 wait for its one
# subscription: the demo, paced at real time, sends a stalled stretch in a
# burst, and a logger at normal priority that is not running then loses
# part of it (1 run in 3 at load 10; 8 of 8 kept with this).
rt=
chrt -f 10 true 2> /dev/null && rt='chrt -f 10'
"$demo" --lcm "$tmp/direct.lcm" --time 1 --quiet

cat > "$tmp/inner.sh" <<INNER
set -eu
ip link set lo up
ip route add 224.0.0.0/4 dev lo
$rt lcm-logger -q -f --flush-interval=50 "$tmp/live.lcm" &
logger=\$!
# Ready when a probe it was sent shows up in its log.
n=0
until "$sl" info "$tmp/live.lcm" 2> /dev/null | grep -q '^PROBE_SKOG_RUN '; do
  n=\$((n + 1))
  [ \$n -le 100 ] || { kill \$logger; echo "lcm-logger never recorded the probe"; exit 1; }
  "$demo" --lcm '$url' --prefix PROBE_ --time 0.001 --element-rate -1 --quiet
  sleep 0.1
done
"$demo" --lcm '$url' --time 1 --realtime 1 > "$tmp/demo.out"
# lcm-logger holds what it received in memory until it flushes or exits
# (its file ends in a truncated record meanwhile): give the last datagrams
# time to arrive, then stop it, which writes everything.
sleep 0.5
kill -INT \$logger
wait \$logger || true
INNER
unshare -n sh "$tmp/inner.sh" || fail "the live run in the namespace failed"
cat "$tmp/demo.out"

"$sl" info "$tmp/direct.lcm" > "$tmp/direct.info"
"$sl" info "$tmp/live.lcm" > "$tmp/live.info"
# channel, type, fingerprint, count, bad, gaps of every SKOG_ channel.
rows() { awk '$1 ~ /^SKOG_/ && NF == 10 { print $1, $2, $3, $4, $5, $10 }' "$1" | sort; }
rows "$tmp/direct.info" > "$tmp/direct.rows"
rows "$tmp/live.info" > "$tmp/live.rows"
[ "$(wc -l < "$tmp/direct.rows")" -eq 11 ] || { cat "$tmp/direct.info"; fail "direct log: not 11 channels"; }
diff "$tmp/direct.rows" "$tmp/live.rows" || { cat "$tmp/live.info"; fail "the live log differs from the direct one"; }
awk '$5 != 0 || $6 != 0 { exit 1 }' "$tmp/live.rows" || fail "bad records or gaps in the live log"

# The same numbers: the demo is deterministic, the transport must not touch them.
for ch in SKOG_TYRES SKOG_STATE SKOG_ELEMENTS_5; do
  "$sl" csv "$tmp/direct.lcm" $ch | cut -d, -f2- > "$tmp/direct.csv"
  "$sl" csv "$tmp/live.lcm" $ch | cut -d, -f2- > "$tmp/live.csv"
  cmp -s "$tmp/direct.csv" "$tmp/live.csv" || fail "$ch decodes differently from the live log"
done
echo "ok: $(awk '{ s += $4 } END { print s }' "$tmp/live.rows") messages recorded live, identical to the direct log"
