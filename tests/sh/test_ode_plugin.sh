#!/bin/sh
# The ODE plug-in as a host sees it: it exports its entry and nothing else,
# links the shared libskog and libode (no static copy of either), loads and
# runs from the example host, where a wheel settles with Fz equal to its
# weight within 1 %, and a wrong host ABI is refused with a clear message.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
so=$b/lib/libskog_ode.so
host=$b/plugins/ode/example_host
[ -f "$so" ] || { echo "FAIL: $so not built"; exit 1; }
[ -x "$host" ] || { echo "FAIL: $host not built"; exit 1; }

# Exports: the entry only (the version node SKOG_ODE_1 is an absolute, A).
syms=$(nm -D --defined-only "$so" | awk '$2 != "A" { sub(/@.*/, "", $3); print $3 }')
[ "$syms" = "skog_ode_plugin_entry" ] ||
  { echo "FAIL: libskog_ode.so exports more than its entry:"; echo "$syms"; exit 1; }

# No second copy: the plug-in defines none of libskog's or ODE's functions.
copied=$(nm --defined-only "$so" | awk '{ print $3 }' |
  grep -E '^(skog_tyre_step|skog_tyre_create|skog_terrain_sample|dWorldStep|dBodyAddForce)$' || true)
[ -z "$copied" ] || { echo "FAIL: libskog_ode.so carries its own copy of: $copied"; exit 1; }
needed=$(readelf -d "$so" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
echo "$needed" | grep -q '^libskog\.so\.' || { echo "FAIL: libskog.so is not NEEDED: $needed"; exit 1; }
echo "$needed" | grep -q '^libode\.so' || { echo "FAIL: libode.so is not NEEDED: $needed"; exit 1; }
# ... and the loader finds the libskog beside it through the rpath.
skog_dep=$(ldd "$so" | awk '$1 ~ /^libskog\.so/ { print $3 }')
[ -n "$skog_dep" ] && [ "$(readlink -f "$skog_dep")" = "$(readlink -f "$b/lib/libskog.so.0")" ] ||
  { echo "FAIL: ldd resolves libskog to '$skog_dep', not $b/lib/libskog.so.0"; ldd "$so"; exit 1; }
if ldd "$so" | grep -q 'not found'; then echo "FAIL: unresolved dependencies"; ldd "$so"; exit 1; fi

# The example host: 1700 kg settle for 2 s on flat ground.
out=$("$host" "$so") || { echo "FAIL: example host exited $?"; exit 1; }
echo "example host: $out"
echo "$out" | awk '$1 == "Fz" {
  found = 1; fz = $2; w = $5
  if (w <= 0) { print "FAIL: no weight in the output"; exit 1 }
  rel = (fz - w) / w; if (rel < 0) rel = -rel
  # 1 %: the tyre carries the weight once the drop has rung out (the damper
  # then carries nothing); ODE contact on the wheel would take load away.
  if (rel > 0.01) { printf "FAIL: Fz %.2f N is %.3f %% off the weight %.2f N\n", fz, 100 * rel, w; exit 1 }
  printf "ok: Fz %.2f N, weight %.2f N, off by %.4f %%\n", fz, w, 100 * rel }
  END { if (!found) { print "FAIL: no Fz line"; exit 1 } }'

# A wrong ABI: NULL from the entry, a clear message, non-zero exit, no output.
if err=$("$host" "$so" 999 2>&1 >/dev/null); then
  echo "FAIL: the host ran with ABI 999"; exit 1
fi
echo "$err" | grep -q 'does not serve plug-in ABI 999' ||
  { echo "FAIL: unclear message for ABI 999: $err"; exit 1; }
echo "ok: ABI 999 refused: $err"

# A plug-in that is not there: the loader's own reason.
if err=$("$host" "$b/lib/no-such-plugin.so" 2>&1 >/dev/null); then
  echo "FAIL: the host ran without a plug-in"; exit 1
fi
echo "$err" | grep -q 'no-such-plugin' || { echo "FAIL: unclear message: $err"; exit 1; }
echo "ok: a missing plug-in is reported: $err"
