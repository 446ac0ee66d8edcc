/* The progress bar on a terminal (tool_progress.h); was geo2grid's. */
#include "tool_progress.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

void tool_progress_init(tool_progress *p, const char *tool, int enabled) {
  memset(p, 0, sizeof *p);
  p->enabled = enabled && isatty(STDERR_FILENO);
  p->last = -1;
  snprintf(p->tool, sizeof p->tool, "%s", tool);
}

static void clear_line(tool_progress *p) {
  if (p->shown) fputs("\r\033[K", stderr);
  p->shown = 0;
}

void tool_progress_stage(void *user, const char *name) {
  tool_progress *p = user;
  if (!p->enabled) return;
  clear_line(p);
  snprintf(p->stage, sizeof p->stage, "%s", name);
  fprintf(stderr, "%s: %s ...", p->tool, name);
  p->shown = 1;
  p->last = -1;
  fflush(stderr);
}

void tool_progress_update(void *user, double fraction) {
  tool_progress *p = user;
  if (!p->enabled) return;
  int pct = (int)(fraction * 100 + 0.5);
  if (pct == p->last) return;
  p->last = pct;
  char bar[31];
  int fill = pct * 30 / 100;
  for (int k = 0; k < 30; k++) bar[k] = k < fill ? '#' : ' ';
  bar[30] = '\0';
  fprintf(stderr, "\r\033[K%s: %s [%s] %3d%%", p->tool, p->stage, bar, pct);
  p->shown = 1;
  fflush(stderr);
}

void tool_progress_done(tool_progress *p) {
  if (p->enabled) clear_line(p);
}
