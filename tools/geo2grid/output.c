/* Outputs under temporary names, put in place together at the end
 * (tools/shared/outset.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "g2g_write.h"
#include "outset.h"

const char *g2g_out_reserve(g2g_outputs *o, const char *path, g2g_diag *d) {
  char tmp[4200];
  if (outset_reserve(path, tmp, sizeof tmp)) {
    g2g_fail(d, "%s", outset_error());
    return NULL;
  }
  char *copy = malloc(strlen(tmp) + 1);
  g2g_pending_file *grown = copy ? realloc(o->files, (o->n + 1) * sizeof *grown) : NULL;
  if (!grown) {
    free(copy);
    outset_drop(tmp);
    g2g_fail(d, "%s: out of memory", path);
    return NULL;
  }
  o->files = grown;
  strcpy(copy, tmp);
  o->files[o->n].tmp = copy;
  o->n++;
  return copy;
}

FILE *g2g_out_open(g2g_outputs *o, const char *path, g2g_diag *d) {
  const char *tmp = g2g_out_reserve(o, path, d);
  if (!tmp) return NULL;
  FILE *f = fopen(tmp, "wb");
  if (!f) g2g_fail(d, "%s: cannot write: %s", path, strerror(errno));
  return f;
}

int g2g_out_close(FILE *f, const char *path, g2g_diag *d) {
  int bad = ferror(f);
  if (fclose(f) != 0) bad = 1;
  if (bad) return g2g_fail(d, "%s: write error (disk full?)", path);
  return 0;
}

static void release(g2g_outputs *o) {
  for (size_t k = 0; k < o->n; k++) free(o->files[k].tmp);
  free(o->files);
  o->files = NULL;
  o->n = 0;
}

int g2g_out_commit(g2g_outputs *o, g2g_diag *d) {
  release(o);
  return outset_publish() ? g2g_fail(d, "%s", outset_error()) : 0;
}

void g2g_out_abort(g2g_outputs *o) {
  for (size_t k = 0; k < o->n; k++) outset_drop(o->files[k].tmp);
  release(o);
}
