/* Registration of skog.tyre and MuJoCo's callbacks (mjpPlugin): the
 * library's constructor registers the plug-in when mj_loadPluginLibrary
 * or mj_loadAllPluginLibraries opens it. */
#include <math.h>
#include <string.h>

#include <mujoco/mjplugin.h>
#include <mujoco/mujoco.h>

#include "mj_wheel.h"
#include "skog_mujoco.h"

static const char *const attributes[] = {"tyre", "terrain", "mu", "axis"};

static int nstate(const mjModel *m, int instance) {
  (void)m, (void)instance;
  return SKOG_MJ_NSTATE;
}

static int init(const mjModel *m, mjData *d, int instance) {
  char msg[512];
  mj_wheel *w = NULL;
  if (mj_wheel_create(m, d, instance, &w, msg, sizeof msg) != 0) {
    mju_warning("%s", msg); /* mj_makeData then fails: this says why */
    return -1;
  }
  d->plugin_data[instance] = (uintptr_t)w;
  memset(skog_mujoco_output(m, d, instance), 0, SKOG_MJ_NSTATE * sizeof(mjtNum));
  return 0;
}

static void destroy(mjData *d, int instance) {
  mj_wheel_free((mj_wheel *)d->plugin_data[instance]);
  d->plugin_data[instance] = 0;
}

static void reset(const mjModel *m, mjtNum *plugin_state, void *plugin_data, int instance) {
  (void)m, (void)instance;
  mj_wheel *w = plugin_data;
  memset(plugin_state, 0, SKOG_MJ_NSTATE * sizeof(mjtNum));
  if (!w) return;
  skog_tyre_reset(w->tyre);
  w->last_time = NAN;
}

static void compute(const mjModel *m, mjData *d, int instance, int capability_bit) {
  if (!(capability_bit & mjPLUGIN_PASSIVE)) return;
  mj_wheel *w = (mj_wheel *)d->plugin_data[instance];
  if (w) mj_wheel_compute(m, d, instance, w, skog_mujoco_output(m, d, instance));
}

mjPLUGIN_LIB_INIT(skog_tyre) {
  mjpPlugin plugin;
  mjp_defaultPlugin(&plugin);
  plugin.name = SKOG_MJ_PLUGIN_NAME;
  plugin.capabilityflags = mjPLUGIN_PASSIVE;
  plugin.nattribute = sizeof attributes / sizeof attributes[0];
  plugin.attributes = attributes;
  plugin.nstate = nstate;
  plugin.init = init;
  plugin.destroy = destroy;
  plugin.reset = reset;
  plugin.compute = compute;
  mjp_registerPlugin(&plugin);
}
