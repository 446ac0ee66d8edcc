/* gnuplot into a PNG that appears whole (rig_plot.h). */
#include "rig_plot.h"

#include <errno.h>
#include <string.h>

#include "outset.h"
#include "tool_error.h"
#include "tool_gnuplot.h"

int rig_plot_open(rig_plot *p, const char *png, int width, int height, skog_error *err) {
  memset(p, 0, sizeof *p);
  if (strlen(png) >= sizeof p->png) return tool_fail(err, SKOG_ERANGE, "%s: path too long", png);
  strcpy(p->png, png);
  if (outset_reserve(png, p->tmp_png, sizeof p->tmp_png) ||
      outset_scratch(png, p->script, sizeof p->script)) {
    rig_plot_abandon(p);
    return tool_fail(err, SKOG_EIO, "%s", outset_error());
  }
  p->f = fopen(p->script, "w");
  if (!p->f) {
    int e = errno;
    rig_plot_abandon(p);
    return tool_fail(err, SKOG_EIO, "%s: cannot write beside it: %s", png, strerror(e));
  }
  fprintf(p->f, "set terminal pngcairo size %d,%d font 'sans,11' noenhanced\nset output ", width,
          height);
  tool_gnuplot_quoted(p->f, p->tmp_png);
  fputc('\n', p->f);
  return SKOG_OK;
}

int rig_plot_render(rig_plot *p, skog_error *err) {
  int bad = ferror(p->f);
  bad |= fclose(p->f) != 0;
  p->f = NULL;
  if (bad) return tool_fail(err, SKOG_EIO, "%s: cannot write the plot script", p->png);
  int rc = tool_gnuplot(p->script);
  outset_drop(p->script);
  p->script[0] = '\0';
  if (rc == -1)
    return tool_fail(err, SKOG_EIO, "%s: cannot run gnuplot (install it, or pass --no-png)", p->png);
  if (rc != 0) return tool_fail(err, SKOG_EIO, "%s: gnuplot failed (exit %d)", p->png, rc);
  p->rendered = 1;
  return SKOG_OK;
}

int rig_plot_commit(rig_plot *p, skog_error *err) {
  if (!p->rendered) return tool_fail(err, SKOG_EINVAL, "%s: nothing drawn", p->png);
  /* the picture waits for outset_publish with the run's other outputs */
  p->tmp_png[0] = '\0';
  return SKOG_OK;
}

void rig_plot_abandon(rig_plot *p) {
  if (p->f) fclose(p->f), p->f = NULL;
  if (p->script[0]) outset_drop(p->script), p->script[0] = '\0';
  if (p->tmp_png[0]) outset_drop(p->tmp_png), p->tmp_png[0] = '\0';
}

void rig_png_beside(const char *csv, char *png, size_t cap) {
  size_t n = strlen(csv);
  if (n > 4 && strcmp(csv + n - 4, ".csv") == 0)
    snprintf(png, cap, "%.*s.png", (int)(n - 4), csv);
  else
    snprintf(png, cap, "%s.png", csv);
}
