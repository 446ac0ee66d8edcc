#!/bin/sh
# docs/soil.md's pictures: the command of its "Plots" block runs as shown
# (from the tree's top, into a scratch folder in place of build/) and
# draws both PNGs; the tables they are drawn from hold what the pictures
# show: the model's rigid wheel at rest sinks as the quadrature of
# Bekker's sigma over its arc says, within 1 % at every load on every soil
# (it measured within 0.3 %), and less than Bekker's towed z0; the 100 kPa
# tyre sinks less and leaves a shallower rut than the 300 kPa one at every
# load. SKOG_UPDATE_DOCS=1 copies the PNGs into docs/.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
PATH=$b/bin:$PATH
export PATH

cmd=$(awk '/^## Plots/ { s = 1 } s && /^```sh$/ { on = 1; next } on && /^```$/ { exit } on { print }' "$top/docs/soil.md")
echo "$cmd" | grep -q '^sh scripts/soil-plots.sh build/soil-plots$' || fail "no plot command in docs/soil.md: $cmd"
(cd "$top" && sh scripts/soil-plots.sh "$tmp/plots" >/dev/null) || fail "scripts/soil-plots.sh failed"
for p in soil-rigid-wheel soil-pressure; do
  [ "$(head -c 4 "$tmp/plots/$p.png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "no $p.png"
done
for s in sandy_loam_lll_15 clayey_soil_thailand_38 forest_till_assumed; do
  grep -v '^#' "$tmp/plots/$s-rigid.csv" | awk -F, -v s=$s 'NR > 2 { n++
      e = $4 / $11 - 1; if (e < 0) e = -e; if (e > worst) worst = e
      if (e > 0.01 || !($4 < $12)) { print s ": at " $1 " N the rigid wheel sinks " $4 ", quadrature " $11 ", Bekker " $12; bad = 1 } }
    END { printf "  %s: rigid wheel within %.2f %% of the quadrature at %d loads\n", s, 100 * worst, n; exit bad || n < 5 }' ||
    fail "rigid wheel on $s"
  grep -v '^#' "$tmp/plots/$s-100kPa.csv" >"$tmp/a"
  grep -v '^#' "$tmp/plots/$s-300kPa.csv" >"$tmp/b"
  paste -d, "$tmp/a" "$tmp/b" | awk -F, -v s=$s 'NR > 2 { n++
      if (!($4 < $16 && $5 < $17)) { print s ": at " $1 " N 100 kPa sinks " $4 " (rut " $5 "), 300 kPa " $16 " (rut " $17 ")"; bad = 1 } }
    END { exit bad || n < 5 }' || fail "pressure on $s"
done
if [ "${SKOG_UPDATE_DOCS:-0}" = 1 ]; then
  cp "$tmp/plots/soil-rigid-wheel.png" "$tmp/plots/soil-pressure.png" "$top/docs/"
  echo "  copied both PNGs into docs/"
fi
echo "ok: docs/soil.md's plots drawn; rigid wheel against the quadrature, 100 kPa below 300 kPa"
