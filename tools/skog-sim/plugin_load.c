/* Finding and loading the ODE plug-in (libskog_ode.so) with dlopen, and
 * asking it for the function table of the ABI this host was built for. */
#include <dlfcn.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sim_internal.h"
#include "tool_error.h"


/* <folder of this executable>/../lib/libskog_ode.so, where make puts it. */
static int beside_binary(char *buf, size_t cap) {
  char exe[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return 0;
  exe[n] = '\0';
  char *slash = strrchr(exe, '/');
  if (!slash) return 0;
  *slash = '\0';
  return snprintf(buf, cap, "%s/../lib/libskog_ode.so", exe) < (int)cap;
}

int sim_plugin_load(sim_plugin *p, const char *path, skog_error *err) {
  memset(p, 0, sizeof *p);
  char found[PATH_MAX + 32];
  const char *env = getenv("SKOG_ODE_PLUGIN");
  if (!path && env && *env) path = env;
  if (!path && beside_binary(found, sizeof found) && access(found, R_OK) == 0) path = found;
  const char *tried = path ? path : "libskog_ode.so";
  p->handle = dlopen(tried, RTLD_NOW | RTLD_LOCAL);
  if (!p->handle) {
    const char *why = dlerror();
    return tool_fail(err, SKOG_EIO,
                   "cannot load the ODE plug-in %s: %s (give --plugin PATH or SKOG_ODE_PLUGIN)",
                   tried, why ? why : "unknown error");
  }
  skog_ode_plugin_entry_fn entry;
  *(void **)&entry = dlsym(p->handle, SKOG_ODE_ENTRY_SYMBOL); /* POSIX's way to a function pointer */
  if (!entry) {
    sim_plugin_unload(p);
    return tool_fail(err, SKOG_EUNSUPPORTED, "%s: no symbol %s: not a Skog ODE plug-in", tried,
                   SKOG_ODE_ENTRY_SYMBOL);
  }
  p->api = entry(SKOG_ODE_ABI_VERSION);
  if (!p->api || p->api->struct_size < offsetof(skog_ode_plugin, destroy) + sizeof p->api->destroy) {
    sim_plugin_unload(p);
    char abi[16];
    snprintf(abi, sizeof abi, "%d", SKOG_ODE_ABI_VERSION);
    return tool_fail(err, SKOG_EUNSUPPORTED, "%s does not serve plug-in ABI %s", tried, abi);
  }
  return SKOG_OK;
}

void sim_plugin_unload(sim_plugin *p) {
  if (p->inst && p->api) p->api->destroy(p->inst);
  if (p->handle) dlclose(p->handle);
  memset(p, 0, sizeof *p);
}
