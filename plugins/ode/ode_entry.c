/* The one exported symbol: the versioned table of the plug-in's functions. */
#include "ode_instance.h"

/* ODE's dReal must be double: the plug-in hands doubles to libskog and
 * back without conversion (the runtime check of the loaded libode is in
 * create). */
#ifndef dDOUBLE
#error "the Skog ODE plug-in needs ODE built with double precision (dDOUBLE)"
#endif
_Static_assert(sizeof(dReal) == sizeof(double), "ODE's dReal is not double");

static const skog_ode_plugin sk_ode_table = {
    sizeof(skog_ode_plugin),
    SKOG_ODE_ABI_VERSION,
    "skog_ode " SKOG_VERSION_STRING,
    sk_ode_create,
    sk_ode_attach,
    sk_ode_step,
    sk_ode_output,
    sk_ode_collide,
    sk_ode_destroy,
    sk_ode_last_error,
    sk_ode_wheel_count,
    sk_ode_set_threads,
    sk_ode_set_soil,
    sk_ode_soil_info,
};

/* Every version up to ours is served: the table only grows at the end, so
 * an older host reads a prefix it knows. */
const skog_ode_plugin *skog_ode_plugin_entry(unsigned host_abi_version) {
  if (host_abi_version < 1 || host_abi_version > SKOG_ODE_ABI_VERSION) return NULL;
  return &sk_ode_table;
}
