#!/bin/sh
# A grid file whose header claims far more than it holds (a sparse file:
# 4 KB on disc, 2^28 nodes by its header and its length) is refused by its
# checksum through a small buffer, before the memory for the whole file is
# taken: under a 1 GB address-space limit the loader says "bad checksum",
# where the first build said "out of memory" (it took 10.5 GB first).
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${BUILD:-$top/build}
cli_tool=geo2grid
. "$top/tests/sh/cli_lib.sh"

"$b/bin/skog-track" flat -o "$tmp/small.grid" --length 2 --width 2 --cell 0.5
# the header with nx = ny = 16384 (bytes 16..31, little-endian), then holes
python3 - "$tmp/small.grid" "$tmp/sparse.grid" <<'PY'
import struct, sys
src = open(sys.argv[1], 'rb').read()
plen = struct.unpack_from('<Q', src, 72)[0]
head = bytearray(src[:88 + plen + (-plen) % 8])
struct.pack_into('<QQ', head, 16, 16384, 16384)
with open(sys.argv[2], 'wb') as f:
    f.write(head)
    f.truncate(len(head) + 4 * 16384 * 16384 * 8 + 4)
PY
[ "$(du -k "$tmp/sparse.grid" | cut -f1)" -lt 1024 ] || fail "the test file is not sparse here"
for cmd in "$b/bin/geo2grid info" "$b/bin/skog-sim --machine $top/machines/valmet840.machine --track"; do
  cli_tool=${cmd%% *}
  cli_tool=${cli_tool##*/}
  set +e
  (ulimit -v 1000000; $cmd "$tmp/sparse.grid") >"$tmp/out" 2>"$tmp/err"
  rc=$?
  set -e
  [ $rc -eq 1 ] || fail "$cli_tool: exit $rc: $(cat "$tmp/err")"
  grep -q "sparse.grid: bad checksum" "$tmp/err" || fail "$cli_tool: $(cat "$tmp/err")"
done
# A valid grid above the size checked ahead (64 MiB), as it is and with
# its zero runs made holes (cp --sparse=always): both load.
"$b/bin/skog-track" flat -o "$tmp/big.grid" --length 30 --width 30 --cell 0.02
[ "$(wc -c <"$tmp/big.grid")" -gt 67108864 ] || fail "the big grid is not above 64 MiB"
cp --sparse=always "$tmp/big.grid" "$tmp/holes.grid"
for g in big holes; do
  cli_tool=geo2grid
  expect 0 "$b/bin/geo2grid" info "$tmp/$g.grid"
  grep -q "1501 x 1501 nodes" "$tmp/out" || fail "$g.grid: $(cat "$tmp/out")"
done
echo "ok: a sparse grid file is refused by its checksum, in a small buffer"
