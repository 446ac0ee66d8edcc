/* A run's outputs as one set: each is written to a temporary and nothing
 * is put in place until outset_publish, when all of them are complete.
 * The tools share it (skog-sim, skog-rig, skog-fit, skog-log, skog-track,
 * geo2grid), so that for every one of them:
 *
 *   - a failed run leaves every existing file as it was: the temporaries
 *     (mkstemp, so a name planted beside the target is never followed)
 *     are made at reserve time, which proves each target's folder can be
 *     written before anything is renamed;
 *   - an existing output that is not a regular file is never replaced: a
 *     character device or a FIFO (/dev/null, /dev/stdout, a pipe) is
 *     written through at publish; a directory, block device or socket is
 *     refused; a symbolic link is followed and its target replaced, the
 *     link kept (a link to nothing is refused);
 *   - an output that is an input, or another output, by device and inode
 *     (or by folder and name when it does not exist yet), is refused;
 *   - temporaries are removed at exit and when a signal ends the process.
 *
 * The set is process state (a tool's, never the library's). */
#ifndef SKOG_OUTSET_H
#define SKOG_OUTSET_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Most outputs in one run. */
#define OUTSET_MAX 32

/* Records an input, so that no output may be the same file. A path that
 * cannot be examined is left to its reader: 0 either way. */
int outset_input(const char *path);
/* Reserves an output: 0 and the name to write to in tmp (an empty file
 * made beside the target), or -1 and outset_error() says why. */
int outset_reserve(const char *path, char *tmp, size_t cap);
/* A scratch file beside path (a plot script, data for gnuplot): made like
 * a temporary, removed at exit, never published. 0, or -1. */
int outset_scratch(const char *path, char *tmp, size_t cap);
/* Removes one temporary (an output given up, or a scratch file). */
void outset_drop(const char *tmp);
/* Puts every reserved output in place: first those written through (the
 * likeliest to fail: a full device, a closed pipe), then the renames.
 * 0, or -1 and outset_error(); the temporaries are gone either way. */
int outset_publish(void);
/* Removes every temporary; nothing is published. */
void outset_discard(void);
/* Also removes the temporaries when SIGINT, SIGTERM, SIGHUP or SIGPIPE
 * ends the process (which then ends as the signal would have). */
void outset_cleanup_on_signals(void);
/* Defers those signals while a writer makes temporaries of its own that
 * the set cannot see (the library's skog_terrain_save writes beside the
 * name it is given, then renames): a signal then arrives after it. */
void outset_hold_signals(void);
void outset_release_signals(void);
/* The last failure, "PATH: reason". */
const char *outset_error(void);

/* An output written with stdio: a reserved temporary, opened. */
typedef struct {
  FILE *f;
  char path[4096];
  char tmp[4096 + 32];
} outfile;

/* 0 and o->f open for writing, or -1 and outset_error() says why. */
int outfile_open(outfile *o, const char *path);
/* Closes, checking that every byte got out: 0, or -1 with errno (the
 * temporary removed). The file waits for outset_publish. */
int outfile_close(outfile *o);
/* Closes and removes the temporary. */
void outfile_abandon(outfile *o);

#ifdef __cplusplus
}
#endif
#endif
