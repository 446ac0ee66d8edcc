/* A bounded reader of LCM log files (the format of lcm-logger, of LCM's
 * file provider and of lcm_eventlog_write_event): records of
 *
 *     int32 magic 0xEDA1DA01, int64 event number, int64 timestamp (us),
 *     int32 channel length, int32 data length, channel, data
 *
 * big-endian, back to back. The reader works on the file in memory (mapped)
 * and never trusts a length: a record whose lengths do not fit is skipped
 * by resynchronising on the next plausible record header, a record cut off
 * by the end of the file is reported as a truncated final record, and
 * every record returned lies wholly inside the buffer. Nothing is
 * allocated per record. */
#ifndef SKOG_LOG_SL_LOG_H
#define SKOG_LOG_SL_LOG_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#define SL_LOG_MAGIC 0xEDA1DA01u
#define SL_LOG_HEADER 28
/* LCM's own limit is 63 bytes; allow more, refuse the absurd. */
#define SL_LOG_MAX_CHANNEL 255

typedef struct {
  size_t offset;           /* of the record's magic, from the start of the file */
  int64_t eventnum;
  int64_t timestamp;       /* us since 1970 when the record was written or received */
  const char *channel;     /* not NUL-terminated */
  size_t channel_len;      /* 1 .. SL_LOG_MAX_CHANNEL, printable ASCII */
  const uint8_t *data;
  size_t data_len;
} sl_record;

enum {
  SL_ISSUE_NONE = 0,
  SL_ISSUE_SKIPPED,   /* bytes that were not a valid record, skipped up to the next one */
  SL_ISSUE_TRUNCATED  /* the last record runs past the end of the file */
};

typedef struct {
  int kind;            /* SL_ISSUE_* */
  size_t offset;       /* where the skipped bytes or the truncated record start */
  size_t bytes;        /* bytes skipped (SL_ISSUE_SKIPPED) or present (SL_ISSUE_TRUNCATED) */
  size_t declared;     /* SL_ISSUE_TRUNCATED: bytes the header declared (0: header cut) */
  char why[96];        /* what was wrong with the first bad header */
} sl_issue;

typedef struct {
  const uint8_t *buf;
  size_t len, pos;
} sl_log;

void sl_log_init(sl_log *log, const void *buf, size_t len);

/* What sl_log_next found. */
enum { SL_END = 0, SL_RECORD = 1, SL_ISSUE = 2 };

/* The next thing in the log: SL_RECORD with *rec filled, SL_ISSUE with
 * *issue filled (a stretch of bytes that was skipped, or the truncated
 * final record), or SL_END. A log is read by calling it until SL_END. */
int sl_log_next(sl_log *log, sl_record *rec, sl_issue *issue);

/* The next record, past any issue (for a second pass over a log whose
 * issues the first reported): 1 with *rec filled, 0 at the end. */
int sl_log_next_record(sl_log *log, sl_record *rec);

/* The most of a log read: a larger file, or a stream (a pipe, /dev/zero)
 * that goes on past it, is refused (EFBIG) rather than held in memory. */
#define SL_MAX_FILE ((size_t)1 << 30)

/* The whole file in memory, read (never mapped: a file cut short by
 * another program while mapped would kill the reader with SIGBUS). 0, or
 * -1 with errno set. *shrunk is the length the file had when opened if it
 * was cut while being read (*len is what was there), else 0. */
int sl_read_file(const char *path, const uint8_t **buf, size_t *len, size_t *shrunk);
void sl_free_file(const uint8_t *buf);

/* Big-endian readers; the caller has checked the bounds. */
static inline uint32_t sl_be32(const uint8_t *p) {
  return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | (uint32_t)p[3];
}
static inline uint64_t sl_be64(const uint8_t *p) {
  return (uint64_t)sl_be32(p) << 32 | sl_be32(p + 4);
}

/* The record is on channel (NUL-terminated) and its message starts with
 * fingerprint. */
static inline int sl_record_on(const sl_record *r, const char *channel, int64_t fingerprint) {
  size_t n = 0;
  while (channel[n]) n++;
  return n == r->channel_len && memcmp(r->channel, channel, n) == 0 && r->data_len >= 8 &&
         (int64_t)sl_be64(r->data) == fingerprint;
}

#endif
