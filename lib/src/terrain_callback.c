/* A terrain whose ground is the embedder's: sample (required), raycast and
 * destroy (optional) called with the embedder's user pointer. terrain.c
 * dispatches sample, raycast.c the raycast, skog_terrain_free destroy. */
#include <stddef.h>
#include <string.h>

#include "error_report.h"
#include "terrain_impl.h"

int skog_terrain_create_callback(const skog_terrain_ops *ops, void *user, skog_terrain **out,
                                 skog_error *err) {
  sk_clear_error(err);
  if (!out) return sk_fail(err, SKOG_EINVAL, "out is NULL");
  *out = NULL;
  if (!ops) return sk_fail(err, SKOG_EINVAL, "terrain ops is NULL");
  /* The first release of the struct ends after destroy: anything shorter
   * cannot be a skog_terrain_ops. */
  const size_t oldest = offsetof(skog_terrain_ops, destroy) + sizeof ops->destroy;
  if (ops->struct_size < oldest)
    return sk_fail(err, SKOG_EINVAL, "terrain ops struct_size %zu is too small (at least %zu)",
                   ops->struct_size, oldest);
  /* Read no more than the caller's struct holds; newer members stay NULL. */
  skog_terrain_ops copy;
  memset(&copy, 0, sizeof copy);
  memcpy(&copy, ops, ops->struct_size < sizeof copy ? ops->struct_size : sizeof copy);
  copy.struct_size = sizeof copy;
  if (!copy.sample) return sk_fail(err, SKOG_EINVAL, "terrain ops has no sample callback");

  skog_terrain *t = sk_terrain_alloc(SK_TERRAIN_CALLBACK);
  if (!t) return sk_fail(err, SKOG_ENOMEM, "out of memory");
  t->callback.ops = copy;
  t->callback.user = user;
  *out = t;
  return SKOG_OK;
}
