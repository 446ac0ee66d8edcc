/* The threaded log writer of log_writer.h.
 *
 * The ring holds entries back to back, each 8-byte aligned:
 *     uint32 size (of the whole entry; 0: the rest of the ring is unused,
 *     go on at its start), int64 timestamp, uint32 channel length,
 *     uint32 data length, channel, data.
 * head and tail count bytes ever put and taken, so head - tail is what is
 * queued. The publisher writes only at head and the writer reads only
 * between tail and the head it last saw, so neither holds the lock while
 * it copies or writes. */
#include "log_writer.h"

#include <errno.h>
#include <lcm/eventlog.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <time.h>

#define RING_DEFAULT (256u << 10)
#define RING_MIN (32u << 10)
#define ENTRY_HEAD 20
/* The ring small enough to stay in the cache (a 4 MiB ring cost the
 * simulator twice as much, in cache misses of its own data); the writer
 * woken when an eighth of it is queued, or after FLUSH_MS, so that at 1 kHz
 * it wakes every 15 steps or so, and the log is never more than a moment
 * behind. */
#define WAKE_BYTES (32u << 10)
#define FLUSH_MS 100
#define STDIO_BUFFER (64u << 10)

struct tel_writer {
  lcm_eventlog_t *log;
  char *stdio_buf;
  uint8_t *ring;
  size_t cap;
  size_t head, tail;    /* bytes ever put, taken */
  size_t woken_at;      /* head when the writer was last woken */
  size_t wake;          /* queued bytes that wake it */
  int closing, failed;
  pthread_mutex_t mu;
  pthread_cond_t data, room;
  pthread_t thread;
};

static size_t align8(size_t n) { return (n + 7) & ~(size_t)7; }

static int64_t wall_us(void) {
  struct timeval tv;
  gettimeofday(&tv, NULL);
  return (int64_t)tv.tv_sec * 1000000 + tv.tv_usec;
}

/* One entry at p to the log. */
static int write_entry(lcm_eventlog_t *log, const uint8_t *p) {
  int64_t ts;
  uint32_t cl, dl;
  memcpy(&ts, p + 4, 8);
  memcpy(&cl, p + 12, 4);
  memcpy(&dl, p + 16, 4);
  lcm_eventlog_event_t ev;
  memset(&ev, 0, sizeof ev);
  ev.timestamp = ts;
  ev.channellen = (int32_t)cl;
  ev.datalen = (int32_t)dl;
  ev.channel = (char *)p + ENTRY_HEAD;
  ev.data = (void *)(p + ENTRY_HEAD + cl);
  return lcm_eventlog_write_event(log, &ev);
}

static void *writer_main(void *arg) {
  tel_writer *w = arg;
  pthread_mutex_lock(&w->mu);
  for (;;) {
    while (w->head == w->tail && !w->closing) {
      struct timespec until;
      clock_gettime(CLOCK_REALTIME, &until);
      until.tv_nsec += FLUSH_MS * 1000000L;
      if (until.tv_nsec >= 1000000000L) until.tv_sec++, until.tv_nsec -= 1000000000L;
      pthread_cond_timedwait(&w->data, &w->mu, &until);
      if (w->head == w->tail && !w->closing && w->log) fflush(w->log->f); /* idle: catch up */
    }
    if (w->head == w->tail && w->closing) break;
    size_t head = w->head, tail = w->tail;
    pthread_mutex_unlock(&w->mu);
    int bad = 0;
    while (tail != head) {
      size_t at = tail % w->cap;
      uint32_t size;
      memcpy(&size, w->ring + at, 4);
      if (size == 0) { /* the wrap marker: the rest of the ring is unused */
        tail += w->cap - at;
        continue;
      }
      if (!bad && write_entry(w->log, w->ring + at) != 0) bad = 1;
      tail += size;
    }
    pthread_mutex_lock(&w->mu);
    w->tail = tail;
    if (bad) w->failed = 1;
    pthread_cond_broadcast(&w->room);
  }
  pthread_mutex_unlock(&w->mu);
  return NULL;
}

int tel_writer_open(const char *path, size_t ring, tel_writer **out, char *why, size_t nwhy) {
  *out = NULL;
  tel_writer *w = calloc(1, sizeof *w);
  if (!w) {
    snprintf(why, nwhy, "out of memory");
    return -1;
  }
  w->cap = ring == 0 ? RING_DEFAULT : align8(ring < RING_MIN ? RING_MIN : ring);
  w->wake = w->cap / 8 < WAKE_BYTES ? w->cap / 8 : WAKE_BYTES;
  w->ring = malloc(w->cap);
  w->stdio_buf = malloc(STDIO_BUFFER);
  if (!w->ring || !w->stdio_buf) {
    snprintf(why, nwhy, "out of memory");
    free(w->ring);
    free(w->stdio_buf);
    free(w);
    return -1;
  }
  w->log = lcm_eventlog_create(path, "w");
  if (!w->log) {
    snprintf(why, nwhy, "cannot write %s: %s", path, strerror(errno));
    free(w->ring);
    free(w->stdio_buf);
    free(w);
    return -1;
  }
  setvbuf(w->log->f, w->stdio_buf, _IOFBF, STDIO_BUFFER);
  pthread_mutex_init(&w->mu, NULL);
  pthread_cond_init(&w->data, NULL);
  pthread_cond_init(&w->room, NULL);
  if (pthread_create(&w->thread, NULL, writer_main, w) != 0) {
    snprintf(why, nwhy, "cannot start the log writer thread");
    lcm_eventlog_destroy(w->log);
    pthread_mutex_destroy(&w->mu);
    pthread_cond_destroy(&w->data);
    pthread_cond_destroy(&w->room);
    free(w->ring);
    free(w->stdio_buf);
    free(w);
    return -1;
  }
  *out = w;
  return 0;
}

/* Free bytes at head before the end of the ring, and in all. */
static size_t to_end(const tel_writer *w) { return w->cap - w->head % w->cap; }
static size_t room(const tel_writer *w) { return w->cap - (w->head - w->tail); }

int tel_writer_put(tel_writer *w, const char *channel, const void *data, size_t len) {
  size_t cl = strlen(channel);
  size_t size = align8(ENTRY_HEAD + cl + len);
  int64_t ts = wall_us();
  pthread_mutex_lock(&w->mu);
  if (w->failed) {
    pthread_mutex_unlock(&w->mu);
    return -1;
  }
  if (size > w->cap / 2) {
    /* Too big for the ring: once it is empty (the writer idle, blocked on
     * the lock while this holds it), write it here. */
    while (w->head != w->tail) {
      pthread_cond_signal(&w->data); /* the writer empties the ring first */
      pthread_cond_wait(&w->room, &w->mu);
    }
    uint8_t *tmp = malloc(size);
    int rc = -1;
    if (tmp) {
      uint32_t s = (uint32_t)size, c = (uint32_t)cl, d = (uint32_t)len;
      memcpy(tmp, &s, 4), memcpy(tmp + 4, &ts, 8), memcpy(tmp + 12, &c, 4), memcpy(tmp + 16, &d, 4);
      memcpy(tmp + ENTRY_HEAD, channel, cl);
      memcpy(tmp + ENTRY_HEAD + cl, data, len);
      rc = write_entry(w->log, tmp);
      free(tmp);
    }
    if (rc != 0) w->failed = 1;
    pthread_mutex_unlock(&w->mu);
    return rc != 0 ? -1 : 0;
  }
  /* An entry never straddles the end: skip the tail of the ring if it
   * must (marked by a zero size when there is room for the mark). */
  for (;;) {
    size_t skip = to_end(w) < size ? to_end(w) : 0;
    if (room(w) >= skip + size) {
      if (skip) {
        if (skip >= 4) memset(w->ring + w->head % w->cap, 0, 4);
        w->head += skip;
      }
      break;
    }
    pthread_cond_signal(&w->data); /* full: make sure the writer is at it */
    pthread_cond_wait(&w->room, &w->mu);
  }
  uint8_t *p = w->ring + w->head % w->cap;
  pthread_mutex_unlock(&w->mu);
  /* [head, head + size) is the publisher's alone until head moves. */
  uint32_t s = (uint32_t)size, c = (uint32_t)cl, d = (uint32_t)len;
  memcpy(p, &s, 4), memcpy(p + 4, &ts, 8), memcpy(p + 12, &c, 4), memcpy(p + 16, &d, 4);
  memcpy(p + ENTRY_HEAD, channel, cl);
  memcpy(p + ENTRY_HEAD + cl, data, len);
  pthread_mutex_lock(&w->mu);
  w->head += size;
  if (w->head - w->woken_at >= w->wake) {
    w->woken_at = w->head;
    pthread_cond_signal(&w->data);
  }
  pthread_mutex_unlock(&w->mu);
  return 0;
}

int tel_writer_close(tel_writer *w) {
  if (!w) return 0;
  pthread_mutex_lock(&w->mu);
  w->closing = 1;
  pthread_cond_signal(&w->data);
  pthread_mutex_unlock(&w->mu);
  pthread_join(w->thread, NULL);
  int failed = w->failed;
  if (fflush(w->log->f) != 0 || ferror(w->log->f)) failed = 1;
  lcm_eventlog_destroy(w->log); /* fclose: the stdio buffer is ours, freed after */
  pthread_mutex_destroy(&w->mu);
  pthread_cond_destroy(&w->data);
  pthread_cond_destroy(&w->room);
  free(w->ring);
  free(w->stdio_buf);
  free(w);
  return failed ? -1 : 0;
}
