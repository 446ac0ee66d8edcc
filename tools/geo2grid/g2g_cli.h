/* geo2grid's command line: the parts main.c ties together. */
#ifndef G2G_CLI_H
#define G2G_CLI_H

#include <stdio.h>

#include "g2g.h"
#include "g2g_read.h"

/* geo2grid info GRID; returns the exit status. */
int g2g_info(const char *path, FILE *out);


typedef struct {
  g2g_friction_code *list;
  size_t n;
} g2g_codes;

int g2g_codes_parse_option(g2g_codes *c, const char *arg, g2g_diag *d);
int g2g_codes_read_file(g2g_codes *c, const char *path, g2g_diag *d);
/* The same from text in memory (path names it in messages). */
int g2g_codes_parse_text(g2g_codes *c, const char *path, const char *data, size_t len,
                         g2g_diag *d);
void g2g_codes_free(g2g_codes *c);

/* A Skog grid file as a survey: its nodes, two triangles a cell, node
 * friction as point friction. */
int g2g_read_grid(const char *path, g2g_mesh *out, g2g_diag *d);

#endif
