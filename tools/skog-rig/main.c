/* skog-rig: the report's tyre tests (static, dynamic, contact area) on the
 * Skog tyre. docs/skog-rig.md is the manual. */
#include <stdio.h>
#include <string.h>

#include "rig_cli.h"
#include "rig_commands.h"
#include "skog/skog.h"

static const char usage[] =
    "usage: skog-rig static|dynamic|area --tyre FILE [OPTIONS]\n"
    "       skog-rig COMMAND --help\n"
    "       skog-rig --version\n"
    "\n"
    "Tyre test rigs for the Skog five-disc tyre (docs/skog-rig.md):\n"
    "  static   force-deflection of a non-rolling tyre on flat ground, a step or a\n"
    "           triangular cleat; equilibrium deflection at each load by KINSOL\n"
    "  dynamic  a wheel on a rig rolling at constant speed over an obstacle, by\n"
    "           CVODE; force histories\n"
    "  area     contact area against load: super-ellipse and element count\n"
    "With --soil FILE.soil, static and dynamic test the tyre on soft ground: sinkage\n"
    "against load, and drawbar pull and sinkage against slip (COMMAND --soil x --help).\n"
    "\n"
    "Each writes a CSV (a table of docs/formats/tables.md) and a PNG beside it.\n"
    "Exit status: 0 done, 1 a failure (one line on standard error), 2 a usage error.\n";

int main(int argc, char **argv) {
  if (argc < 2) return rig_error(RIG_EXIT_USAGE, "a command is needed: static, dynamic or area (see --help)");
  const char *cmd = argv[1];
  if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0)
    return fputs(usage, stdout), RIG_EXIT_OK;
  if (strcmp(cmd, "--version") == 0)
    return printf("skog-rig (Skog %s)\n", skog_version_string()), RIG_EXIT_OK;
  if (strcmp(cmd, "static") == 0) return rig_cmd_static(argc - 1, argv + 1);
  if (strcmp(cmd, "dynamic") == 0) return rig_cmd_dynamic(argc - 1, argv + 1);
  if (strcmp(cmd, "area") == 0) return rig_cmd_area(argc - 1, argv + 1);
  return rig_error(RIG_EXIT_USAGE, "unknown command '%.40s': static, dynamic or area (see --help)", cmd);
}
