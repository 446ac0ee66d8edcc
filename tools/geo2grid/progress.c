/* A progress bar on standard error, only when it is a terminal (and the
 * input is large enough to wait for): "geo2grid: interpolating [####  ] 45%". */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "g2g_cli.h"

void g2g_progress_init(g2g_progress *p, int enabled) {
  memset(p, 0, sizeof *p);
  p->enabled = enabled && isatty(STDERR_FILENO);
  p->last = -1;
}

static void clear_line(g2g_progress *p) {
  if (p->shown) fputs("\r\033[K", stderr);
  p->shown = 0;
}

void g2g_progress_stage(void *user, const char *name) {
  g2g_progress *p = user;
  if (!p->enabled) return;
  clear_line(p);
  snprintf(p->stage, sizeof p->stage, "%s", name);
  fprintf(stderr, "geo2grid: %s ...", name);
  p->shown = 1;
  p->last = -1;
  fflush(stderr);
}

void g2g_progress_update(void *user, double fraction) {
  g2g_progress *p = user;
  if (!p->enabled) return;
  int pct = (int)(fraction * 100 + 0.5);
  if (pct == p->last) return;
  p->last = pct;
  char bar[31];
  int fill = pct * 30 / 100;
  for (int k = 0; k < 30; k++) bar[k] = k < fill ? '#' : ' ';
  bar[30] = '\0';
  fprintf(stderr, "\r\033[Kgeo2grid: %s [%s] %3d%%", p->stage, bar, pct);
  p->shown = 1;
  fflush(stderr);
}

void g2g_progress_done(g2g_progress *p) {
  if (p->enabled) clear_line(p);
}
