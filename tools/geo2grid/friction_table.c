/* Point codes to friction: --friction CODE=MU,... and --friction-table
 * FILE with one "CODE MU" (or CODE=MU, CODE,MU) a line, '#' comments. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "g2g_cli.h"

static int add(g2g_codes *c, const char *code, size_t cn, const char *mu, size_t mn,
               const char *where, g2g_diag *d) {
  char q[64];
  double v;
  if (cn == 0 || cn >= sizeof c->list[0].code)
    return g2g_fail(d, "%s: code %s: a point code has 1 to 31 characters", where,
                    g2g_quote(q, sizeof q, code, cn));
  if (g2g_parse_number(mu, mn, &v) || v < 0)
    return g2g_fail(d, "%s: mu: %s is not a friction value (a number >= 0)", where,
                    g2g_quote(q, sizeof q, mu, mn));
  if (g2g_check_mu(d, where, 0, v)) return -1;
  for (size_t k = 0; k < c->n; k++)
    if (strlen(c->list[k].code) == cn && memcmp(c->list[k].code, code, cn) == 0) {
      c->list[k].mu = v; /* the later one wins, like a later option */
      return 0;
    }
  g2g_friction_code *grown = realloc(c->list, (c->n + 1) * sizeof *grown);
  if (!grown) return g2g_fail(d, "%s: out of memory", where);
  c->list = grown;
  memcpy(c->list[c->n].code, code, cn);
  c->list[c->n].code[cn] = '\0';
  c->list[c->n].mu = v;
  c->n++;
  return 0;
}

int g2g_codes_parse_option(g2g_codes *c, const char *arg, g2g_diag *d) {
  const char *s = arg;
  while (*s) {
    const char *end = strchr(s, ',');
    size_t n = end ? (size_t)(end - s) : strlen(s);
    const char *eq = memchr(s, '=', n);
    if (!eq) return g2g_fail(d, "--friction: %.*s: expected CODE=MU", (int)(n > 40 ? 40 : n), s);
    if (add(c, s, (size_t)(eq - s), eq + 1, n - (size_t)(eq + 1 - s), "--friction", d)) return -1;
    s += n;
    if (*s == ',') s++;
  }
  return 0;
}

int g2g_codes_parse_text(g2g_codes *c, const char *path, const char *data, size_t len,
                         g2g_diag *d) {
  const char *pos = data, *end = data + len, *s;
  size_t n, line = 0;
  int rc = 0;
  while (rc == 0 && (s = g2g_next_line(&pos, end, &n)) != NULL) {
    line++;
    const char *hash = memchr(s, '#', n);
    if (hash) n = (size_t)(hash - s);
    while (n && (*s == ' ' || *s == '\t')) s++, n--;
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t')) n--;
    if (!n) continue;
    size_t a = 0;
    while (a < n && s[a] != ' ' && s[a] != '\t' && s[a] != '=' && s[a] != ',') a++;
    size_t b = a;
    while (b < n && (s[b] == ' ' || s[b] == '\t' || s[b] == '=' || s[b] == ',')) b++;
    char where[600];
    snprintf(where, sizeof where, "%s:%zu", path, line);
    if (b == n) {
      rc = g2g_fail(d, "%s: expected CODE MU", where);
      break;
    }
    rc = add(c, s, a, s + b, n - b, where, d);
  }
  return rc;
}

int g2g_codes_read_file(g2g_codes *c, const char *path, g2g_diag *d) {
  char *data;
  size_t len;
  if (g2g_read_file(path, &data, &len, d)) return -1;
  int rc = g2g_codes_parse_text(c, path, data, len, d);
  free(data);
  return rc;
}

void g2g_codes_free(g2g_codes *c) {
  free(c->list);
  c->list = NULL;
  c->n = 0;
}
