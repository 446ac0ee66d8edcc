/* Replacing a file whole (file_replace.h). */
#include "file_replace.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int sk_file_create_temp(const char *path, char **tmp_out) {
  size_t len = strlen(path) + 48;
  char *tmp = malloc(len);
  if (!tmp) return -ENOMEM;
  for (unsigned attempt = 0; attempt < 100; attempt++) {
    snprintf(tmp, len, "%s.tmp.%ld.%u", path, (long)getpid(), attempt);
    int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      *tmp_out = tmp;
      return fd;
    }
    if (errno != EEXIST) break;
  }
  int e = errno;
  free(tmp);
  return -e;
}

/* After the rename, flush the directory entry too (best effort: a failure
 * here cannot un-write a file that is already complete). */
static void sync_directory(const char *path) {
  const char *slash = strrchr(path, '/');
  char *dir = slash ? malloc((size_t)(slash - path) + 2) : NULL;
  if (slash && !dir) return;
  if (dir) {
    size_t n = slash == path ? 1 : (size_t)(slash - path);
    memcpy(dir, path, n);
    dir[n] = '\0';
  }
  int fd = open(dir ? dir : ".", O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    (void)fsync(fd);
    close(fd);
  }
  free(dir);
}

int sk_file_commit(int fd, const char *tmp, const char *path, int werr, const char **step) {
  int e = werr;
  *step = "write";
  if (!e && fsync(fd) != 0) e = errno, *step = "fsync";
  if (close(fd) != 0 && !e) e = errno, *step = "close";
  if (!e && rename(tmp, path) != 0) e = errno, *step = "rename";
  if (e) {
    unlink(tmp);
    return e;
  }
  sync_directory(path);
  return 0;
}

void sk_file_describe_errno(int e, char *buf, size_t n) {
  if (strerror_r(e, buf, n) != 0) snprintf(buf, n, "error %d", e);
}
