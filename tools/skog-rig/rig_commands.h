/* skog-rig's three tests; each takes its own argv (argv[0] = its name)
 * and returns the exit status. */
#ifndef RIG_COMMANDS_H
#define RIG_COMMANDS_H

int rig_cmd_static(int argc, char **argv);
int rig_cmd_dynamic(int argc, char **argv);
int rig_cmd_area(int argc, char **argv);

/* With --soil among the options, static and dynamic hand over to these
 * (cmd_soil.c): the tyre on soft ground. */
int rig_has_soil(int argc, char **argv);
int rig_cmd_static_soil(int argc, char **argv);
int rig_cmd_dynamic_soil(int argc, char **argv);

#endif
