/* Numbers (tool_number.h). */
#include "tool_number.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include "tir_text.h"

int tool_option_number(const char *s, double *out) {
  char *end;
  errno = 0;
  double x = strtod(s, &end);
  if (end == s || *end != '\0') return -1;
  if (!isfinite(x) || (errno == ERANGE && fabs(x) > 1)) return -2;
  *out = x;
  return 0;
}

/* The grammar and the locale-safe strtod are the tyre file's
 * (lib/src/text/tir_text.h), so that every file the project reads spells
 * a number the same way. */
int tool_number_syntax(const char *s, size_t n) { return sk_tir_number_syntax(s, n); }

int tool_parse_number(const char *s, size_t n, double *out) {
  if (n == 0 || n > 64 || !sk_tir_number_syntax(s, n)) return -1;
  double v = sk_tir_parse_number(s, n);
  if (!isfinite(v)) return -2; /* an overflow; an underflow is a number */
  *out = v;
  return 0;
}
