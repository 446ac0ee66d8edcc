#!/bin/sh
# docs/hosts.md runs as written: every "    $ COMMAND" line is run from the
# top of the tree (the page's paths are the default build/), must exit 0,
# and must print the lines the page shows under it, numbers aside (the
# figures follow the tyre, which changes; each is checked by its own test).
# Every ```python block that begins with "import" is a complete example and
# is run with the build's Python.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
doc=$top/docs/hosts.md
py=$top/build/pyenv/bin/python
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$top"

# The commands and their shown outputs, one file each.
awk -v dir="$tmp" '
  /^    \$ / { n++; cmd = substr($0, 7); print cmd > (dir "/cmd" n); printf "" > (dir "/want" n); inout = 1; next }
  inout && /^    / { print substr($0, 5) > (dir "/want" n); next }
  { inout = 0 }
  END { print n + 0 > (dir "/count") }' "$doc"
n=$(cat "$tmp/count")
[ "$n" -ge 5 ] || fail "only $n commands found in $doc"
shape() { sed -E 's/[-+]?[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?/#/g' "$1"; }
i=1
while [ "$i" -le "$n" ]; do
  cmd=$(cat "$tmp/cmd$i")
  sh -c "$cmd" > "$tmp/got$i" 2>&1 || { cat "$tmp/got$i"; fail "'$cmd' exited non-zero"; }
  if ! [ "$(shape "$tmp/want$i")" = "$(shape "$tmp/got$i")" ]; then
    echo "--- the page shows:"; cat "$tmp/want$i"; echo "--- the command printed:"; cat "$tmp/got$i"
    fail "'$cmd' does not print what the page shows"
  fi
  echo "ok: $cmd"
  i=$((i + 1))
done

awk -v dir="$tmp" '
  /^```python$/ { k++; inblock = 1; first = 1; next }
  inblock && /^```$/ { inblock = 0; next }
  inblock { if (first && $0 !~ /^import /) skip[k] = 1; first = 0; if (!skip[k]) print > (dir "/example" k ".py") }' "$doc"
ran=0
for ex in "$tmp"/example*.py; do
  [ -f "$ex" ] || continue
  "$py" "$ex" > "$tmp/ex.out" 2>&1 || { cat "$tmp/ex.out"; fail "the Python example $(basename "$ex") failed"; }
  ran=$((ran + 1))
done
[ "$ran" -ge 1 ] || fail "no complete Python example in $doc"
echo "ok: $ran Python example(s)"
