/* Running gnuplot on a script, as every tool that draws a PNG does. */
#ifndef SKOG_TOOL_GNUPLOT_H
#define SKOG_TOOL_GNUPLOT_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Runs "gnuplot ARG" (a script's path, or --version) with its output and
 * its messages to /dev/null (the tool's own error is one line): 0 when it
 * exits 0, -1 when it cannot be started, else its exit status (128 when a
 * signal ended it). */
int tool_gnuplot(const char *arg);

/* Writes s as a gnuplot single-quoted string (a quote inside is doubled). */
void tool_gnuplot_quoted(FILE *f, const char *s);

#ifdef __cplusplus
}
#endif
#endif
