/* A progress bar on standard error, only when it is a terminal: one line,
 * redrawn in place, "TOOL: STAGE [#####     ] 45%" (or "TOOL: STAGE ..."
 * until a fraction is known), cleared when done. geo2grid's stages and
 * skog-fit's evaluations use it. */
#ifndef SKOG_TOOL_PROGRESS_H
#define SKOG_TOOL_PROGRESS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int enabled, shown, last;
  char tool[32], stage[96];
} tool_progress;

/* enabled: the tool wants a bar (it is shown only on a terminal). */
void tool_progress_init(tool_progress *p, const char *tool, int enabled);
/* A new stage (user is the tool_progress; the signature of a callback). */
void tool_progress_stage(void *user, const char *name);
/* The stage's fraction done, 0 to 1; redrawn when the percentage moves. */
void tool_progress_update(void *user, double fraction);
void tool_progress_done(tool_progress *p);

#ifdef __cplusplus
}
#endif
#endif
