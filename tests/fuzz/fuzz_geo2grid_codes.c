/* libFuzzer target: geo2grid's point-code table (--friction-table FILE
 * and --friction CODE=MU,...) on arbitrary bytes: 0 or -1 with a message,
 * never a crash or a leak; every code it keeps is a short string with a
 * friction >= 0. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../../tools/geo2grid/g2g_util.c"
#include "../../tools/geo2grid/friction_table.c"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *buf = malloc(size + 1);
  if (!buf) return 0;
  if (size) memcpy(buf, data, size);
  buf[size] = '\0';
  g2g_codes c = {0};
  g2g_diag d;
  memset(&d, 0, sizeof d);
  d.quiet = 1;
  g2g_codes_parse_text(&c, "fuzz.txt", buf, size, &d);
  g2g_diag d2;
  memset(&d2, 0, sizeof d2);
  g2g_codes_parse_option(&c, buf, &d2); /* the same bytes as an option */
  for (size_t k = 0; k < c.n; k++)
    if (!memchr(c.list[k].code, '\0', sizeof c.list[k].code) || !(c.list[k].mu >= 0)) abort();
  g2g_codes_free(&c);
  free(buf);
  return 0;
}
