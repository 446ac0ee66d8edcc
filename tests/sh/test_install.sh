#!/bin/sh
# make install into a DESTDIR gives headers, the shared library with its
# links, the static library and skog.pc; a program built with pkg-config
# against the installed copy runs and reports the header's version.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$top"
make --no-print-directory -s BUILD="$scratch/build" PREFIX=/opt/skog DESTDIR="$scratch/root" install >/dev/null
root=$scratch/root/opt/skog
major=$(sed -n 's/^#define SKOG_VERSION_MAJOR \([0-9]*\).*/\1/p' lib/include/skog/version.h)
for f in include/skog/skog.h include/skog/terrain.h include/skog/tyre.h lib/libskog.a \
         lib/libskog.so lib/libskog.so.$major lib/pkgconfig/skog.pc; do
  [ -e "$root/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
[ -L "$root/lib/libskog.so.$major" ] || { echo "FAIL: libskog.so.$major is not a link"; exit 1; }

cat >"$scratch/use.c" <<'EOC'
#include <skog/skog.h>
#include <stdio.h>
int main(void) {
  skog_terrain *t;
  skog_error err;
  skog_terrain_point p;
  if (skog_terrain_create_plane(1.5, 0, 0, 0.8, &t, &err) != SKOG_OK) return 1;
  skog_terrain_sample(t, 3, 4, &p);
  skog_terrain_free(t);
  printf("%u %s %.1f\n", skog_version_number(), skog_version_string(), p.z);
  return skog_version_number() == SKOG_VERSION_NUMBER ? 0 : 1;
}
EOC
export PKG_CONFIG_SYSROOT_DIR="$scratch/root" PKG_CONFIG_PATH="$root/lib/pkgconfig"
# shellcheck disable=SC2046
cc -Wall -Werror "$scratch/use.c" -o "$scratch/use" $(pkg-config --cflags --libs skog)
out=$(LD_LIBRARY_PATH="$root/lib" "$scratch/use")
case "$out" in
  *" 1.5") echo "ok: installed library used through pkg-config: $out" ;;
  *) echo "FAIL: unexpected output '$out'"; exit 1 ;;
esac
