/* Outputs written to a temporary and renamed into place (outfile.h). */
#include "outfile.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define OUTFILE_MAX_PENDING 16

/* Temporaries not yet renamed: a tool's process state, removed by atexit
 * so that no half-written output survives an exit on an error. */
static char pending[OUTFILE_MAX_PENDING][4096 + 16];

static void remove_pending(void) {
  for (int i = 0; i < OUTFILE_MAX_PENDING; i++)
    if (pending[i][0]) unlink(pending[i]), pending[i][0] = '\0';
}

static int remember(const char *tmp) {
  static int registered;
  if (!registered) atexit(remove_pending), registered = 1;
  for (int i = 0; i < OUTFILE_MAX_PENDING; i++)
    if (!pending[i][0]) {
      snprintf(pending[i], sizeof pending[i], "%s", tmp);
      return 0;
    }
  return -1;
}

/* A signal that ends the process removes the temporaries too (unlink is
 * async-signal-safe), then ends it as the signal would have. */
static void on_signal(int sig) {
  for (int i = 0; i < OUTFILE_MAX_PENDING; i++)
    if (pending[i][0]) unlink(pending[i]);
  signal(sig, SIG_DFL);
  raise(sig);
}

void outfile_cleanup_on_signals(void) {
  const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(sigs[i], &sa, NULL);
  }
}

void outfile_forget(const char *tmp) {
  for (int i = 0; i < OUTFILE_MAX_PENDING; i++)
    if (pending[i][0] && strcmp(pending[i], tmp) == 0) pending[i][0] = '\0';
}

int outfile_temp_name(const char *path, char *tmp, size_t cap) {
  if ((size_t)snprintf(tmp, cap, "%s.tmpXXXXXX", path) >= cap) return errno = ENAMETOOLONG, -1;
  int fd = mkstemp(tmp);
  if (fd < 0) return -1;
  /* mkstemp makes it 0600; an output gets the mode a new file would */
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  if (remember(tmp)) {
    unlink(tmp);
    return errno = EMFILE, -1;
  }
  return 0;
}

int outfile_open(outfile *o, const char *path) {
  memset(o, 0, sizeof *o);
  if (strlen(path) >= sizeof o->path) return errno = ENAMETOOLONG, -1;
  strcpy(o->path, path);
  if (outfile_temp_name(path, o->tmp, sizeof o->tmp)) return -1;
  o->f = fopen(o->tmp, "w");
  if (!o->f) {
    int e = errno;
    unlink(o->tmp);
    outfile_forget(o->tmp);
    return errno = e, -1;
  }
  return 0;
}

int outfile_commit(outfile *o) {
  int bad = ferror(o->f);
  bad |= fclose(o->f) != 0;
  o->f = NULL;
  if (!bad && rename(o->tmp, o->path) == 0) {
    outfile_forget(o->tmp);
    return 0;
  }
  int e = errno;
  unlink(o->tmp);
  outfile_forget(o->tmp);
  return errno = e ? e : EIO, -1;
}

void outfile_abandon(outfile *o) {
  if (o->f) fclose(o->f);
  o->f = NULL;
  if (o->tmp[0]) unlink(o->tmp), outfile_forget(o->tmp);
}
