/* A run's outputs, published together or not at all (outset.h). */
#include "outset.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* POSIX 2008 has them; declared here in case the headers hide them. */
int mkstemp(char *template_);
char *realpath(const char *path, char *resolved);

#define OUTSET_PATH 4096
#define OUTSET_TMP (OUTSET_PATH + 32)
#define OUTSET_MAX_INPUTS 64

enum { FREE, SCRATCH, RENAMED, THROUGH };

typedef struct {
  int kind;
  char tmp[OUTSET_TMP];     /* what the tool writes */
  char target[OUTSET_PATH]; /* where it goes: the path, a link resolved */
  char shown[OUTSET_PATH];  /* the path as given, for messages */
  /* who it is: the file, or (not there yet) its folder and name */
  int exists;
  dev_t dev;
  ino_t ino;
  dev_t dir_dev;
  ino_t dir_ino;
  const char *base; /* into target */
} entry;

static entry set[OUTSET_MAX];
static struct {
  dev_t dev;
  ino_t ino;
  char path[256];
} inputs[OUTSET_MAX_INPUTS];
static int ninputs;
static char message[OUTSET_PATH + 256];

static int fail(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(message, sizeof message, fmt, ap);
  va_end(ap);
  return -1;
}

const char *outset_error(void) { return message; }

static void remove_all(void) {
  for (int i = 0; i < OUTSET_MAX; i++)
    if (set[i].kind != FREE) unlink(set[i].tmp), set[i].kind = FREE;
}

/* While held, a signal is only noted: sigprocmask blocks it in the
 * calling thread alone, and a library's thread (OpenBLAS starts one from
 * its constructor, before main, in every tool that links GDAL) would take
 * it and end the process in the middle of the library's save, its
 * temporary left behind. The handler, in whatever thread it runs, notes
 * the signal first and then looks whether it is held; release looks at
 * the note after ending the hold, so that a signal is never lost between
 * the two. Lock-free atomics are async-signal-safe. */
static atomic_int held, pending;

/* unlink is async-signal-safe; the set is never resized, only marked. */
static void end_by(int sig) {
  for (int i = 0; i < OUTSET_MAX; i++)
    if (set[i].kind != FREE) unlink(set[i].tmp);
  signal(sig, SIG_DFL);
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, sig);
  pthread_sigmask(SIG_UNBLOCK, &s, NULL);
  raise(sig);
}

static void on_signal(int sig) {
  atomic_store(&pending, sig);
  if (!atomic_load(&held)) end_by(sig);
}

void outset_cleanup_on_signals(void) {
  const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
  for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(sigs[i], &sa, NULL);
  }
}

static void mask_signals(int how) {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT), sigaddset(&s, SIGTERM), sigaddset(&s, SIGHUP), sigaddset(&s, SIGPIPE);
  pthread_sigmask(how, &s, NULL);
}

void outset_hold_signals(void) {
  atomic_store(&held, 1);
  mask_signals(SIG_BLOCK);
}

void outset_release_signals(void) {
  atomic_store(&held, 0);
  int sig = atomic_load(&pending);
  if (sig) end_by(sig);
  mask_signals(SIG_UNBLOCK); /* one blocked here arrives now */
}

static entry *free_entry(void) {
  static int registered;
  if (!registered) atexit(remove_all), registered = 1;
  for (int i = 0; i < OUTSET_MAX; i++)
    if (set[i].kind == FREE) return &set[i];
  return NULL;
}

/* An empty file named DIR/.BASE.tmp-XXXXXX, with the mode a new file
 * would get (mkstemp makes it 0600). */
static int make_temp(const char *dir_of, const char *base, char *tmp, size_t cap) {
  const char *slash = strrchr(dir_of, '/');
  int dir = slash ? (int)(slash - dir_of) + 1 : 0;
  if ((size_t)snprintf(tmp, cap, "%.*s.%s.tmp-XXXXXX", dir, dir_of, base) >= cap)
    return errno = ENAMETOOLONG, -1;
  int fd = mkstemp(tmp);
  if (fd < 0) return -1;
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  return 0;
}

static const char *base_of(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

/* The folder that holds path: its device and inode. */
static int folder_of(const char *path, struct stat *st) {
  char dir[OUTSET_PATH];
  const char *slash = strrchr(path, '/');
  if (!slash) return stat(".", st);
  size_t n = slash == path ? 1 : (size_t)(slash - path);
  memcpy(dir, path, n);
  dir[n] = '\0';
  return stat(dir, st);
}

static const char *not_written(mode_t m) {
  if (S_ISDIR(m)) return "is a folder";
  if (S_ISBLK(m)) return "is a block device; not written";
  if (S_ISSOCK(m)) return "is a socket; not written";
  return "is not a regular file; not written";
}

int outset_input(const char *path) {
  struct stat st;
  if (!path || stat(path, &st) != 0 || S_ISCHR(st.st_mode)) return 0;
  for (int i = 0; i < OUTSET_MAX; i++)
    if ((set[i].kind == RENAMED || set[i].kind == THROUGH) && set[i].exists && set[i].dev == st.st_dev &&
        set[i].ino == st.st_ino)
      return fail("%s: is also an output; refused, as writing it would destroy the input", path);
  if (ninputs == OUTSET_MAX_INPUTS) return 0;
  inputs[ninputs].dev = st.st_dev;
  inputs[ninputs].ino = st.st_ino;
  snprintf(inputs[ninputs].path, sizeof inputs[ninputs].path, "%s", path);
  ninputs++;
  return 0;
}

/* Where path's output goes and who it is (e's kind, target, identity). */
static int locate(entry *e, const char *path) {
  struct stat st;
  e->kind = RENAMED;
  snprintf(e->target, sizeof e->target, "%s", path);
  if (lstat(path, &st) != 0) {
    if (errno != ENOENT) return fail("%s: cannot write: %s", path, strerror(errno));
    struct stat dir;
    if (folder_of(path, &dir) != 0) return fail("%s: cannot write: %s", path, strerror(errno));
    e->exists = 0;
    e->dir_dev = dir.st_dev, e->dir_ino = dir.st_ino;
    e->base = base_of(e->target);
    return 0;
  }
  if (S_ISLNK(st.st_mode)) {
    if (stat(path, &st) != 0) return fail("%s: a symbolic link to nothing; not followed", path);
    char resolved[PATH_MAX];
    /* a link to a regular file: its target is replaced, the link kept;
     * /proc's links (/dev/stdout to a file) are written through */
    if (S_ISREG(st.st_mode) && realpath(path, resolved) && strncmp(resolved, "/proc/", 6) != 0)
      snprintf(e->target, sizeof e->target, "%s", resolved);
    else if (S_ISREG(st.st_mode) || S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))
      e->kind = THROUGH;
    else
      return fail("%s: %s", path, not_written(st.st_mode));
  } else if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
    e->kind = THROUGH;
  } else if (!S_ISREG(st.st_mode)) {
    return fail("%s: %s", path, not_written(st.st_mode));
  }
  if (access(path, W_OK) != 0) return fail("%s: cannot write: %s", path, strerror(errno));
  e->exists = 1;
  e->dev = st.st_dev, e->ino = st.st_ino;
  e->base = base_of(e->target);
  return 0;
}

static int same(const entry *a, const entry *b) {
  if (a->exists != b->exists) return 0;
  if (a->exists) return a->dev == b->dev && a->ino == b->ino;
  return a->dir_dev == b->dir_dev && a->dir_ino == b->dir_ino && strcmp(a->base, b->base) == 0;
}

int outset_reserve(const char *path, char *tmp, size_t cap) {
  entry *e = free_entry();
  if (!e) return fail("%s: more than %d outputs", path, OUTSET_MAX);
  if (strlen(path) >= OUTSET_PATH) return fail("%s: path too long", path);
  memset(e, 0, sizeof *e);
  if (locate(e, path)) return e->kind = FREE, -1;
  struct stat st;
  int device = e->kind == THROUGH && stat(path, &st) == 0 && S_ISCHR(st.st_mode);
  /* a device may be named twice (-o /dev/null --png /dev/null), never a file */
  for (int i = 0; !device && e->exists && i < ninputs; i++)
    if (inputs[i].dev == e->dev && inputs[i].ino == e->ino) {
      e->kind = FREE;
      return fail("%s: is also an input (%s); refused, as writing it would destroy the input", path,
                  inputs[i].path);
    }
  for (int i = 0; !device && i < OUTSET_MAX; i++)
    if (&set[i] != e && (set[i].kind == RENAMED || set[i].kind == THROUGH) && same(&set[i], e)) {
      e->kind = FREE;
      return fail("%s: is also the output %s; refused, as one would overwrite the other", path,
                  set[i].shown);
    }
  snprintf(e->shown, sizeof e->shown, "%s", path);
  /* written through: the temporary is in TMPDIR, not beside a device */
  char in_tmpdir[OUTSET_PATH];
  const char *t = getenv("TMPDIR");
  snprintf(in_tmpdir, sizeof in_tmpdir, "%s/x", t && *t ? t : "/tmp");
  if (make_temp(e->kind == THROUGH ? in_tmpdir : e->target, e->base, e->tmp, sizeof e->tmp)) {
    int err = errno;
    e->kind = FREE;
    return fail("%s: cannot write beside it: %s", path, strerror(err));
  }
  if (strlen(e->tmp) >= cap) {
    unlink(e->tmp);
    e->kind = FREE;
    return fail("%s: path too long", path);
  }
  strcpy(tmp, e->tmp);
  return 0;
}

int outset_scratch(const char *path, char *tmp, size_t cap) {
  entry *e = free_entry();
  if (!e) return fail("%s: more than %d outputs", path, OUTSET_MAX);
  memset(e, 0, sizeof *e);
  if (make_temp(path, base_of(path), e->tmp, sizeof e->tmp)) {
    return fail("%s: cannot write beside it: %s", path, strerror(errno));
  }
  if (strlen(e->tmp) >= cap) {
    unlink(e->tmp);
    return fail("%s: path too long", path);
  }
  e->kind = SCRATCH;
  strcpy(tmp, e->tmp);
  return 0;
}

void outset_drop(const char *tmp) {
  for (int i = 0; i < OUTSET_MAX; i++)
    if (set[i].kind != FREE && strcmp(set[i].tmp, tmp) == 0) unlink(set[i].tmp), set[i].kind = FREE;
}

void outset_discard(void) { remove_all(); }

/* Copies the temporary into what e names (a device, a FIFO, a file behind
 * /proc), which is opened only now: a FIFO's open waits for its reader. */
static int write_through(const entry *e) {
  struct stat st;
  int regular = stat(e->target, &st) == 0 && S_ISREG(st.st_mode);
  int in = open(e->tmp, O_RDONLY);
  int out = in < 0 ? -1 : open(e->target, O_WRONLY | O_NOCTTY | (regular ? O_TRUNC : 0));
  int err = errno, rc = 0;
  char buf[65536];
  while (in >= 0 && out >= 0 && rc == 0) {
    ssize_t n = read(in, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n < 0) rc = -1, err = errno;
      break;
    }
    for (ssize_t off = 0; off < n;) {
      ssize_t w = write(out, buf + off, (size_t)(n - off));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        rc = -1, err = w < 0 ? errno : EIO;
        break;
      }
      off += w;
    }
  }
  if (in < 0 || out < 0) rc = -1;
  if (out >= 0 && close(out) != 0 && rc == 0) rc = -1, err = errno;
  if (in >= 0) close(in);
  if (rc) fail("%s: cannot write: %s", e->shown, strerror(err));
  return rc;
}

int outset_publish(void) {
  int rc = 0;
  for (int i = 0; rc == 0 && i < OUTSET_MAX; i++)
    if (set[i].kind == THROUGH) {
      rc = write_through(&set[i]);
      unlink(set[i].tmp), set[i].kind = FREE;
    }
  for (int i = 0; rc == 0 && i < OUTSET_MAX; i++)
    if (set[i].kind == RENAMED) {
      /* what became a device or a link since the reserve is not replaced */
      struct stat st;
      if (lstat(set[i].target, &st) == 0 && !S_ISREG(st.st_mode))
        rc = fail("%s: %s", set[i].shown, "is no longer a regular file; not replaced");
      else if (rename(set[i].tmp, set[i].target) != 0)
        rc = fail("%s: cannot rename into place: %s", set[i].shown, strerror(errno));
      else
        set[i].kind = FREE;
    }
  remove_all();
  return rc;
}

int outfile_open(outfile *o, const char *path) {
  memset(o, 0, sizeof *o);
  if (strlen(path) >= sizeof o->path) return fail("%s: path too long", path);
  strcpy(o->path, path);
  if (outset_reserve(path, o->tmp, sizeof o->tmp)) return -1;
  o->f = fopen(o->tmp, "w");
  if (!o->f) {
    int e = errno;
    outset_drop(o->tmp);
    return fail("%s: cannot write: %s", path, strerror(e));
  }
  return 0;
}

int outfile_close(outfile *o) {
  int bad = ferror(o->f);
  int e = bad ? EIO : 0;
  if (fclose(o->f) != 0) bad = 1, e = errno;
  o->f = NULL;
  if (!bad) return 0;
  outset_drop(o->tmp);
  return errno = e ? e : EIO, -1;
}

void outfile_abandon(outfile *o) {
  if (o->f) fclose(o->f);
  o->f = NULL;
  if (o->tmp[0]) outset_drop(o->tmp), o->tmp[0] = '\0';
}
