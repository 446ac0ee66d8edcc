/* A log file written off the simulator's thread: messages go into a ring
 * buffer and a writer thread of its own hands them to LCM's eventlog API
 * (lcm_eventlog_write_event), so the simulator pays for a memcpy, not for
 * the kernel copying the log into the page cache. Nothing is ever dropped:
 * when the ring is full the publisher waits for room. The file is LCM's
 * log format, the same as lcm-logger's and LCM's file provider's, each
 * record stamped with the wall-clock time it was published. */
#ifndef SKOG_TELEMETRY_LOG_WRITER_H
#define SKOG_TELEMETRY_LOG_WRITER_H

#include <stddef.h>

typedef struct tel_writer tel_writer;

/* Creates (truncates) path. ring: bytes of buffer (0: 256 KiB; at least
 * 32 KiB). 0, or -1 with why filled. */
int tel_writer_open(const char *path, size_t ring, tel_writer **out, char *why, size_t nwhy);
/* Queues one message. 0, or -1 when an earlier write failed (the disk is
 * full): the log is incomplete from there on. */
int tel_writer_put(tel_writer *w, const char *channel, const void *data, size_t len);
/* Writes what is queued, closes the file and frees. 0, or -1 when a write
 * failed. NULL is a no-op. */
int tel_writer_close(tel_writer *w);

#endif
