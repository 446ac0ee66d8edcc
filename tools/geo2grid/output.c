/* Outputs under temporary names, renamed into place together at the end. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "g2g_write.h"

/* mkstemp is POSIX; declared here in case the headers hide it. */
int mkstemp(char *template_);

const char *g2g_out_reserve(g2g_outputs *o, const char *path, g2g_diag *d) {
  size_t len = strlen(path);
  const char *slash = strrchr(path, '/');
  size_t dir = slash ? (size_t)(slash - path) + 1 : 0;
  char *tmp = malloc(len + 32);
  char *copy = malloc(len + 1);
  g2g_pending_file *grown = realloc(o->files, (o->n + 1) * sizeof *grown);
  if (grown) o->files = grown;
  if (!tmp || !copy || !grown) {
    free(tmp);
    free(copy);
    g2g_fail(d, "%s: out of memory", path);
    return NULL;
  }
  /* DIR/.NAME.tmp-XXXXXX: hidden, and on the same file system as NAME. */
  memcpy(tmp, path, dir);
  snprintf(tmp + dir, len + 32 - dir, ".%s.tmp-XXXXXX", path + dir);
  int fd = mkstemp(tmp);
  if (fd < 0) {
    g2g_fail(d, "%s: cannot create a file beside it: %s", path, strerror(errno));
    free(tmp);
    free(copy);
    return NULL;
  }
  /* mkstemp makes it private; an output gets the usual 0666 less umask. */
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  memcpy(copy, path, len + 1);
  o->files[o->n].tmp = tmp;
  o->files[o->n].path = copy;
  o->n++;
  return tmp;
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
  for (size_t k = 0; k < o->n; k++) {
    free(o->files[k].tmp);
    free(o->files[k].path);
  }
  free(o->files);
  o->files = NULL;
  o->n = 0;
}

int g2g_out_commit(g2g_outputs *o, g2g_diag *d) {
  int rc = 0;
  for (size_t k = 0; k < o->n; k++) {
    if (rc == 0 && rename(o->files[k].tmp, o->files[k].path) != 0)
      rc = g2g_fail(d, "%s: cannot rename into place: %s", o->files[k].path, strerror(errno));
    if (rc) unlink(o->files[k].tmp);
  }
  release(o);
  return rc;
}

void g2g_out_abort(g2g_outputs *o) {
  for (size_t k = 0; k < o->n; k++) unlink(o->files[k].tmp);
  release(o);
}
