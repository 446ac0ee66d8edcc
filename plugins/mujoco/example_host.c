/* A MuJoCo host with the Skog tyre: loads the plug-in, the model (a wheel
 * on a slide, plugins/mujoco/wheel.xml), settles it for 2 s and prints the
 * tyre's Fz beside the weight it carries.
 *
 *   example_host PLUGIN_DIR MODEL.xml */
#include <stdio.h>

#include <mujoco/mujoco.h>

#include "skog_mujoco.h"

static void on_load(const char *file, int first, int count) {
  printf("loaded %d plug-in(s) from %s (first slot %d)\n", count, file, first);
}

int main(int argc, char **argv) {
  if (argc != 3) return fprintf(stderr, "usage: example_host PLUGIN_DIR MODEL.xml\n"), 2;
  mj_loadAllPluginLibraries(argv[1], on_load); /* before the model is compiled */

  char error[1000] = "";
  mjModel *m = mj_loadXML(argv[2], NULL, error, sizeof error);
  if (!m) return fprintf(stderr, "example_host: %s\n", error), 1;
  mjData *d = mj_makeData(m); /* runs the plug-in's init: reads tyre and terrain */
  if (!d) return fprintf(stderr, "example_host: mj_makeData failed\n"), 1;

  int wheel = mj_name2id(m, mjOBJ_BODY, "wheel");
  int instance = m->body_plugin[wheel];
  while (d->time < 2.0) mj_step(m, d);

  const mjtNum *out = skog_mujoco_output(m, d, instance);
  double weight = m->body_subtreemass[wheel] * -m->opt.gravity[2];
  printf("Fz %.2f N  weight %.2f N  deflection %.5f m  centre %.5f m\n", out[SKOG_MJ_FORCE + 2],
         weight, out[SKOG_MJ_DEFLECTION], d->xpos[3 * wheel + 2]);
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
