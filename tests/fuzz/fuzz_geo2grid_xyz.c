/* libFuzzer target: geo2grid's xyz reader on arbitrary bytes. It must
 * return 0 or -1 with a message, never crash, leak or read past the
 * input; a success must leave a consistent survey (triangles index points
 * that exist). The reader is plain C and included whole, so the target
 * needs nothing but itself. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../../tools/geo2grid/g2g_util.c"
#include "../../tools/geo2grid/read_xyz.c"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *buf = malloc(size + 1);
  if (!buf) return 0;
  if (size) memcpy(buf, data, size);
  buf[size] = '\0';
  g2g_mesh m;
  g2g_mesh_init(&m);
  g2g_diag d;
  memset(&d, 0, sizeof d);
  d.quiet = 1;
  g2g_read_xyz("fuzz.xyz", buf, size, &m, &d);
  for (size_t t = 0; t < m.ntri; t++)
    for (int c = 0; c < 3; c++)
      if (m.tri[t][c] >= m.npts) abort();
  if (d.error[0] && !memchr(d.error, '\0', sizeof d.error)) abort();
  g2g_mesh_free(&m);
  free(buf);
  return 0;
}
