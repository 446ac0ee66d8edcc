#!/bin/sh
# lcm-logplayer replays a log that skog-telemetry-demo wrote directly into
# a live subscriber (skog-telemetry-listen, which decodes SKOG_TYRES with
# lcm-gen's C decoder): every message of every channel arrives, the steps
# come in order 0..999, and the mean vertical load the subscriber decodes
# is the one skog-log computes from the file. In a private network
# namespace with a multicast route on loopback only.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
sl=$b/bin/skog-log
demo=$b/bin/skog-telemetry-demo
listen=$b/bin/skog-telemetry-listen
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v lcm-logplayer > /dev/null || fail "lcm-logplayer is not installed (make deps: liblcm-bin)"
unshare -n true 2> /dev/null || fail "cannot make a private network namespace (unshare -n): needs root or user namespaces"

url='udpm://239.255.76.67:7667?ttl=0'
"$demo" --lcm "$tmp/run.lcm" --time 1 --quiet

cat > "$tmp/inner.sh" <<INNER
set -eu
ip link set lo up
ip route add 224.0.0.0/4 dev lo
"$listen" --lcm '$url' --idle 1.5 --timeout 30 > "$tmp/listen.out" &
sub=\$!
n=0
until grep -q listening "$tmp/listen.out"; do
  n=\$((n + 1)); [ \$n -le 100 ] || exit 1; sleep 0.05
done
# At a fifth of the speed it was written: the subscriber keeps up.
lcm-logplayer -s 0.2 -l '$url' "$tmp/run.lcm"
wait \$sub
INNER
unshare -n sh "$tmp/inner.sh" || fail "the replay in the namespace failed"
cat "$tmp/listen.out"
val() { awk -v k="$1" '$1 == k { print $2 }' "$tmp/listen.out"; }

[ "$(val SKOG_TYRES)" = 1000 ] || fail "SKOG_TYRES: $(val SKOG_TYRES) of 1000 replayed"
[ "$(val SKOG_STATE)" = 1000 ] || fail "SKOG_STATE: $(val SKOG_STATE) of 1000"
[ "$(val SKOG_RUN)" = 1 ] || fail "SKOG_RUN"
for i in 0 1 2 3 4 5 6 7; do [ "$(val SKOG_ELEMENTS_$i)" = 20 ] || fail "SKOG_ELEMENTS_$i"; done
[ "$(val tyres_decoded)" = 1000 ] || fail "decoded $(val tyres_decoded) tyre messages"
[ "$(val tyres_bad)" = 0 ] || fail "undecodable tyre messages"
[ "$(val first_step)" = 0 ] && [ "$(val last_step)" = 999 ] || fail "steps $(val first_step)..$(val last_step)"
[ "$(val steps_backwards)" = 0 ] || fail "steps out of order"

# The mean of fz over all tyres and messages, from the file: the mean of
# the eight column means (each over the same 1000 messages).
want=$("$sl" stats "$tmp/run.lcm" SKOG_TYRES | awk '$1 ~ /^fz\[/ { s += $4; n++ } END { printf "%.1f", s / n }')
got=$(val mean_fz)
# Both printed to 0.1 N: equal, or one rounding step apart.
awk -v a="$want" -v b="$got" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 0.1001 && a > 1000) }' \
  || fail "mean fz: subscriber $got N, skog-log $want N"
echo "ok: replayed and decoded, mean fz $got N"
