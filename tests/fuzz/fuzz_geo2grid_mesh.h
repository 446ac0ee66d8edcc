/* The body shared by the libFuzzer targets of geo2grid's mesh readers
 * (adams, crg, obj, xyz). A target includes the reader's source, defines
 *
 *   static int read_input(const char *data, size_t len, g2g_mesh *m, g2g_diag *d);
 *
 * and then includes this file. The reader must return 0 or -1 with a
 * message, never crash, leak or read past the input; a success must leave
 * a consistent survey (triangles index points that exist). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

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
  read_input(buf, size, &m, &d);
  for (size_t t = 0; t < m.ntri; t++)
    for (int c = 0; c < 3; c++)
      if (m.tri[t][c] >= m.npts) abort();
  if (d.error[0] && !memchr(d.error, '\0', sizeof d.error)) abort();
  g2g_mesh_free(&m);
  free(buf);
  return 0;
}
