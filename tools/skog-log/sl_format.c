/* Numbers and strings as skog-log writes them: the shortest decimal that
 * reads back as the same value, so a CSV loses nothing and stays short. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sl_cmd.h"

void sl_format_double(char *buf, size_t n, double v) {
  if (!isfinite(v)) {
    snprintf(buf, n, "%s", isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
    return;
  }
  for (int p = 15; p <= 17; p++) {
    snprintf(buf, n, "%.*g", p, v);
    if (strtod(buf, NULL) == v) return;
  }
}

void sl_format_float(char *buf, size_t n, float v) {
  if (!isfinite(v)) {
    sl_format_double(buf, n, v);
    return;
  }
  for (int p = 6; p <= 9; p++) {
    snprintf(buf, n, "%.*g", p, (double)v);
    if (strtof(buf, NULL) == v) return;
  }
}

void sl_print_value(FILE *f, const sl_value *v) {
  char b[40];
  switch (v->prim) {
  case SL_FLOAT:
    sl_format_float(b, sizeof b, (float)v->d);
    fputs(b, f);
    break;
  case SL_DOUBLE:
    sl_format_double(b, sizeof b, v->d);
    fputs(b, f);
    break;
  case SL_STRING:
    fputc('"', f);
    for (size_t i = 0; i < v->len; i++) {
      unsigned char c = (unsigned char)v->s[i];
      if (c == '"') fputs("\"\"", f);
      else if (c < 0x20 || c == 0x7f) fputc(' ', f); /* keep one record a line */
      else fputc(c, f);
    }
    fputc('"', f);
    break;
  default:
    fprintf(f, "%lld", (long long)v->i);
    break;
  }
}
