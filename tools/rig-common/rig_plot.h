/* PNGs drawn by gnuplot that appear whole or not at all: the script and
 * the picture are written to temporaries beside the target (outset.h) and
 * the picture is published with the run's other outputs. The
 * data go into the script as gnuplot datablocks, so no other file is read. */
#ifndef RIG_PLOT_H
#define RIG_PLOT_H

#include <stdio.h>

#include "skog/error.h"
#include "tool_gnuplot.h" /* tool_gnuplot_quoted for the scripts */

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  char png[4096];
  char tmp_png[4096 + 32];
  char script[4096 + 32];
  FILE *f;      /* the script, open between open and render */
  int rendered; /* tmp_png holds the picture */
} rig_plot;

/* Starts a script that draws into png (width x height pixels). */
int rig_plot_open(rig_plot *p, const char *png, int width, int height, skog_error *err);
/* Runs gnuplot on the script; the picture waits in its temporary. */
int rig_plot_render(rig_plot *p, skog_error *err);
/* The picture is complete; outset_publish puts it in place. */
int rig_plot_commit(rig_plot *p, skog_error *err);
/* Removes every temporary. */
void rig_plot_abandon(rig_plot *p);

/* The PNG path beside a CSV path: "x.csv" -> "x.png", else path + ".png". */
void rig_png_beside(const char *csv, char *png, size_t cap);

#ifdef __cplusplus
}
#endif
#endif
