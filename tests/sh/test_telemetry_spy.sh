#!/bin/sh
# The Java bindings in lcm-spy: under Xvfb, lcm-spy (run as lcm.spy.Spy:
# Debian's lcm-spy wrapper passes -Xincgc, which Java 17 refuses) loads
# $BUILD/lcmtypes/skog_types.jar and finds one type per lcmtypes/*.lcm,
# stays up while skog-telemetry-demo streams live, opens the message view
# of SKOG_TYRES when its row is double-clicked (java.awt.Robot), prints no
# exception, and ends when killed. The screenshot goes to
# $BUILD/telemetry/lcm-spy.png (and to docs/lcm-spy.png with
# SKOG_UPDATE_DOCS=1). In a private network namespace with a multicast
# route on loopback only.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
demo=$b/bin/skog-telemetry-demo
jar=$b/lcmtypes/skog_types.jar
shot=$b/telemetry/lcm-spy.png
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for c in java Xvfb import; do
  command -v $c > /dev/null || fail "$c is not installed (make deps: default-jdk-headless xvfb imagemagick)"
done
for j in /usr/share/java/lcm.jar /usr/share/java/jchart2d.jar "$jar"; do
  [ -f "$j" ] || fail "$j is missing (make deps: liblcm-java libjchart2d-java; make lcmtypes)"
done
unshare -n true 2> /dev/null || fail "cannot make a private network namespace (unshare -n): needs root or user namespaces"
mkdir -p "$(dirname "$shot")" "$tmp/java"
ntypes=$(ls "$top"/lcmtypes/*.lcm | wc -l)

# lcm-spy, and a double click on a row of its table after a delay.
cat > "$tmp/java/SpyClick.java" <<'JAVA'
import java.awt.Robot;
import java.awt.event.InputEvent;

public class SpyClick {
  public static void main(String[] args) throws Exception {
    new Thread(() -> {
      try {
        lcm.spy.Spy.main(new String[0]);
      } catch (Exception e) {
        e.printStackTrace();
      }
    }).start();
    Thread.sleep(Long.parseLong(args[0]));
    Robot r = new Robot();
    r.mouseMove(Integer.parseInt(args[1]), Integer.parseInt(args[2]));
    for (int i = 0; i < 2; i++) {
      r.mousePress(InputEvent.BUTTON1_DOWN_MASK);
      r.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
      Thread.sleep(60);
    }
  }
}
JAVA
javac -cp /usr/share/java/lcm.jar -d "$tmp/java" "$tmp/java/SpyClick.java" || fail "javac failed"

cat > "$tmp/inner.sh" <<INNER
set -u
ip link set lo up
ip route add 224.0.0.0/4 dev lo
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3> "$tmp/display" 2> "$tmp/xvfb.err" &
xvfb=\$!
n=0
until [ -s "$tmp/display" ]; do
  n=\$((n + 1)); [ \$n -le 100 ] || { echo "Xvfb did not start"; cat "$tmp/xvfb.err"; exit 1; }
  sleep 0.1
done
export DISPLAY=:\$(cat "$tmp/display")
# The table's rows are 16 px from y = 11: SKOG_TYRES, the 11th of the
# channels in order, is at y = 187.
CLASSPATH=$tmp/java:/usr/share/java/lcm.jar:/usr/share/java/jchart2d.jar:$jar \
  java SpyClick 3500 80 187 > "$tmp/spy.out" 2>&1 &
spy=\$!
n=0
# Up when it has listed its plug-ins, after the types and LCM.
until grep -q 'Found .* plugins' "$tmp/spy.out" 2> /dev/null; do
  n=\$((n + 1))
  [ \$n -le 300 ] && kill -0 \$spy 2> /dev/null || { echo "lcm-spy did not come up"; kill \$xvfb; exit 1; }
  sleep 0.1
done
sleep 0.5
"$demo" --lcm 'udpm://239.255.76.67:7667?ttl=0' --time 4 --realtime 1 --quiet &
pub=\$!
sleep 3.5
import -window root -crop 800x600+0+0 +repage "$tmp/shot.png"
wait \$pub
alive=0
kill -0 \$spy 2> /dev/null && alive=1
kill \$spy
wait \$spy
echo "spy_status \$?" > "$tmp/status"
echo "spy_alive \$alive" >> "$tmp/status"
kill \$xvfb
wait \$xvfb 2> /dev/null || true
INNER
unshare -n sh "$tmp/inner.sh" || { cat "$tmp/spy.out" 2> /dev/null; fail "the lcm-spy run in the namespace failed"; }
cat "$tmp/spy.out"
grep -q "^Found $ntypes LCM types" "$tmp/spy.out" || fail "lcm-spy did not find the $ntypes types of the jar"
grep -E -q 'ClassNotFound|NoClassDefFound|Exception|Error' "$tmp/spy.out" && fail "lcm-spy reported an error"
grep -q 'spy_alive 1' "$tmp/status" || fail "lcm-spy died before it was killed"
# Killed by SIGTERM: 143 from the shell.
grep -q 'spy_status 143' "$tmp/status" || fail "lcm-spy did not end on SIGTERM: $(cat "$tmp/status")"
# A picture, not a blank screen: the table's text and lines vary.
[ "$(head -c 4 "$tmp/shot.png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "the screenshot is not a PNG"
sd=$(convert "$tmp/shot.png" -colorspace Gray -format '%[fx:standard_deviation]' info:)
awk -v s="$sd" 'BEGIN { exit !(s > 0.05) }' || fail "the screenshot is blank (grey deviation $sd)"
cp "$tmp/shot.png" "$shot"
[ "${SKOG_UPDATE_DOCS:-0}" = 1 ] && cp "$shot" "$top/docs/lcm-spy.png"
echo "ok: lcm-spy found $ntypes types; screenshot $shot"
