/* The bounded LCM log reader of sl_log.h. */
#include "sl_log.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum { HDR_OK, HDR_PAST_END, HDR_SHORT, HDR_BAD };

void sl_log_init(sl_log *log, const void *buf, size_t len) {
  log->buf = buf;
  log->len = buf ? len : 0;
  log->pos = 0;
}

/* What is at offset p: a whole record (OK), a plausible header whose
 * record runs past the end (PAST_END), the start of a header cut by the
 * end (SHORT), or not a record (BAD, with why). */
static int check_header(const sl_log *log, size_t p, size_t *record_len, size_t *declared,
                        char *why, size_t nwhy) {
  size_t left = log->len - p;
  const uint8_t *h = log->buf + p;
  if (left < SL_LOG_HEADER) {
    /* A cut header still shows the magic (or as much of it as is left). */
    static const uint8_t magic[4] = {0xED, 0xA1, 0xDA, 0x01};
    size_t k = left < 4 ? left : 4;
    if (memcmp(h, magic, k) == 0) return HDR_SHORT;
    snprintf(why, nwhy, "%zu stray bytes", left);
    return HDR_BAD;
  }
  if (sl_be32(h) != SL_LOG_MAGIC) {
    snprintf(why, nwhy, "no record magic (0x%08x)", (unsigned)sl_be32(h));
    return HDR_BAD;
  }
  uint32_t cl = sl_be32(h + 20), dl = sl_be32(h + 24);
  if (cl == 0 || cl > SL_LOG_MAX_CHANNEL) {
    snprintf(why, nwhy, "channel length %u (1 to %d)", (unsigned)cl, SL_LOG_MAX_CHANNEL);
    return HDR_BAD;
  }
  if (dl > INT32_MAX) {
    snprintf(why, nwhy, "data length %d", (int)(int32_t)dl);
    return HDR_BAD;
  }
  /* Channel bytes that are there must be printable, even in a cut record. */
  size_t have = left - SL_LOG_HEADER < cl ? left - SL_LOG_HEADER : cl;
  for (size_t i = 0; i < have; i++)
    if (h[SL_LOG_HEADER + i] < 0x20 || h[SL_LOG_HEADER + i] > 0x7e) {
      snprintf(why, nwhy, "channel name byte 0x%02x", h[SL_LOG_HEADER + i]);
      return HDR_BAD;
    }
  size_t total = (size_t)SL_LOG_HEADER + cl + dl; /* at most 28 + 255 + 2^31: no overflow */
  *declared = total;
  if (total > left) {
    snprintf(why, nwhy, "record of %zu bytes, %zu left in the file", total, left);
    return HDR_PAST_END;
  }
  *record_len = total;
  return HDR_OK;
}

/* The next offset after p where a record (whole or running past the end)
 * could start, or len. */
static size_t resync(const sl_log *log, size_t p) {
  char why[96];
  for (size_t q = p + 1; q < log->len; q++) {
    const uint8_t *hit = memchr(log->buf + q, 0xED, log->len - q);
    if (!hit) break;
    q = (size_t)(hit - log->buf);
    size_t rl, decl;
    int k = check_header(log, q, &rl, &decl, why, sizeof why);
    if (k == HDR_OK || k == HDR_PAST_END || k == HDR_SHORT) return q;
  }
  return log->len;
}

int sl_log_next(sl_log *log, sl_record *rec, sl_issue *issue) {
  memset(issue, 0, sizeof *issue);
  if (log->pos >= log->len) return SL_END;
  size_t p = log->pos, rl = 0, decl = 0;
  char why[96];
  int k = check_header(log, p, &rl, &decl, why, sizeof why);
  if (k == HDR_OK) {
    const uint8_t *h = log->buf + p;
    size_t cl = sl_be32(h + 20);
    rec->offset = p;
    rec->eventnum = (int64_t)sl_be64(h + 4);
    rec->timestamp = (int64_t)sl_be64(h + 12);
    rec->channel = (const char *)h + SL_LOG_HEADER;
    rec->channel_len = cl;
    rec->data = h + SL_LOG_HEADER + cl;
    rec->data_len = rl - SL_LOG_HEADER - cl;
    log->pos = p + rl;
    return SL_RECORD;
  }
  size_t q = resync(log, p);
  issue->offset = p;
  snprintf(issue->why, sizeof issue->why, "%s", k == HDR_SHORT ? "header cut by the end" : why);
  if (q >= log->len && (k == HDR_PAST_END || k == HDR_SHORT)) {
    /* Nothing valid follows: the writer stopped in the middle of this one. */
    issue->kind = SL_ISSUE_TRUNCATED;
    issue->bytes = log->len - p;
    issue->declared = k == HDR_PAST_END ? decl : 0;
  } else {
    issue->kind = SL_ISSUE_SKIPPED;
    issue->bytes = q - p;
  }
  log->pos = q;
  return SL_ISSUE;
}

int sl_log_next_record(sl_log *log, sl_record *rec) {
  sl_issue is;
  int k;
  while ((k = sl_log_next(log, rec, &is)) == SL_ISSUE) continue;
  return k == SL_RECORD;
}

/* Reads fd to its end, at most cap bytes (EFBIG past them), into a buffer
 * of size bytes (a regular file's length), grown by doubling when the
 * input goes on (a stream, or a file still being written). */
static int read_all(int fd, size_t size, size_t cap, uint8_t **out, size_t *len) {
  size_t have = size ? size : 1 << 16, n = 0;
  uint8_t *b = malloc(have);
  if (!b) return errno = ENOMEM, -1;
  for (;;) {
    if (n == have) {
      /* full: one byte more says whether the input goes on */
      uint8_t more;
      ssize_t r = read(fd, &more, 1);
      if (r < 0 && errno == EINTR) continue;
      if (r == 0) break;
      size_t grown = r < 0 || have >= cap ? 0 : have > cap / 2 ? cap : have * 2;
      uint8_t *nb = grown ? realloc(b, grown) : NULL;
      if (!nb) {
        int e = r < 0 ? errno : have >= cap ? EFBIG : ENOMEM;
        free(b);
        return errno = e, -1;
      }
      b = nb, have = grown;
      b[n++] = more;
      continue;
    }
    ssize_t r = read(fd, b + n, have - n);
    if (r < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      free(b);
      return errno = e, -1;
    }
    if (r == 0) break;
    n += (size_t)r;
  }
  *out = b;
  *len = n;
  return 0;
}

int sl_read_file(const char *path, const uint8_t **buf, size_t *len, size_t *shrunk) {
  *buf = NULL;
  *len = 0;
  *shrunk = 0;
  int fd = open(path, O_RDONLY);
  if (fd < 0) return -1;
  struct stat st;
  size_t size = 0;
  if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    if ((uint64_t)st.st_size > SL_MAX_FILE) {
      close(fd);
      return errno = EFBIG, -1;
    }
    size = (size_t)st.st_size;
  }
  uint8_t *b = NULL;
  size_t n = 0;
  int rc = read_all(fd, size, SL_MAX_FILE, &b, &n);
  int e = errno;
  close(fd);
  if (rc) return errno = e, -1;
  if (size && n < size) *shrunk = size;
  *buf = b;
  *len = n;
  return 0;
}

void sl_free_file(const uint8_t *buf) { free((void *)buf); }
