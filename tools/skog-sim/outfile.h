/* Outputs that appear whole or not at all: written to a temporary file
 * beside the target and renamed over it when complete. A temporary left by
 * an early exit (an error, ODE's abort handler) is removed at exit. */
#ifndef SKOG_SIM_OUTFILE_H
#define SKOG_SIM_OUTFILE_H

#include <stdio.h>

typedef struct {
  FILE *f;
  char path[4096];
  char tmp[4096 + 16];
} outfile;

/* 0 and o->f open for writing, or -1 with errno. */
int outfile_open(outfile *o, const char *path);
/* Closes and renames; 0, or -1 (the temporary removed) if writing failed. */
int outfile_commit(outfile *o);
/* Closes and removes the temporary. */
void outfile_abandon(outfile *o);
/* A fresh temporary path beside path (for a file another program writes),
 * registered for removal at exit until outfile_forget. */
int outfile_temp_name(const char *path, char *tmp, size_t cap);
void outfile_forget(const char *tmp);
/* Removes the pending temporaries also when SIGINT, SIGTERM, SIGHUP or
 * SIGPIPE ends the process. */
void outfile_cleanup_on_signals(void);

#endif
