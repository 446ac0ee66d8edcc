/* libFuzzer target: geo2grid's geodimeter reader on arbitrary bytes. It must
 * return 0 or -1 with a message, never crash, leak or read past the
 * input; a success must leave a consistent survey (triangles index points
 * that exist). The reader is plain C and included whole, so the target
 * needs nothing but itself. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../../tools/geo2grid/g2g_util.c"
#include "../../tools/geo2grid/g2g_names.c"
#include "../../tools/geo2grid/read_geodimeter.c"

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
  g2g_geodimeter_opts o;
  memset(&o, 0, sizeof o);
  g2g_friction_code codes[2] = {{"STONE", 0.5}, {"GROUND", 0.7}};
  o.codes = codes;
  o.ncodes = 2;
  /* The first byte picks the units override, as --units would. */
  if (size > 0) {
    o.angle_unit = data[0] % 5;
    o.dist_unit = (data[0] / 5) % 3;
  }
  g2g_names names;
  g2g_names_init(&names);
  g2g_read_geodimeter("fuzz.job", buf, size, &o, &names, &m, &d);
  g2g_names_free(&names);
  for (size_t t = 0; t < m.ntri; t++)
    for (int c = 0; c < 3; c++)
      if (m.tri[t][c] >= m.npts) abort();
  if (d.error[0] && !memchr(d.error, '\0', sizeof d.error)) abort();
  g2g_mesh_free(&m);
  free(buf);
  return 0;
}
