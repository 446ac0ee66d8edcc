/* Numbers and strings as skog-log writes them: the shortest decimal that
 * reads back as the same value, so a CSV loses nothing and stays short. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sl_cmd.h"

#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
/* The fuzz targets (the build defines this, as OSS-Fuzz does): the
 * shortest round trip takes up to three printf and strtod calls a number,
 * 70 % of fuzz_skog_log_stats' time and half of csv's, where a target
 * needs a bounded string, not the shortest decimal: the bits in hex,
 * "0x" and 16 digits. The real path is tested by test_skog_log_reader.c
 * and by every CSV the shell tests compare. */
static void format_bits(char *buf, size_t n, uint64_t bits) {
  static const char hex[] = "0123456789abcdef";
  char s[19] = "0x";
  for (int k = 0; k < 16; k++) s[2 + k] = hex[(bits >> (60 - 4 * k)) & 15];
  s[18] = '\0';
  if (n == 0) return;
  size_t len = n - 1 < sizeof s - 1 ? n - 1 : sizeof s - 1;
  memcpy(buf, s, len);
  buf[len] = '\0';
}

void sl_format_double(char *buf, size_t n, double v) {
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  format_bits(buf, n, bits);
}

void sl_format_float(char *buf, size_t n, float v) {
  uint32_t bits;
  memcpy(&bits, &v, sizeof bits);
  format_bits(buf, n, bits);
}
#else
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
#endif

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
