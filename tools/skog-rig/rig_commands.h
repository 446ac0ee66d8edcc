/* skog-rig's three tests; each takes its own argv (argv[0] = its name)
 * and returns the exit status. */
#ifndef RIG_COMMANDS_H
#define RIG_COMMANDS_H

int rig_cmd_static(int argc, char **argv);
int rig_cmd_dynamic(int argc, char **argv);
int rig_cmd_area(int argc, char **argv);

#endif
