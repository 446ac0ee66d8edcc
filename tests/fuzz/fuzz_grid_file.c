/* libFuzzer target: the grid file parser (skog_terrain_load_memory).
 *
 * Each input is parsed twice: as it is, and with its last four bytes
 * replaced by the CRC-32C of the rest, so that mutations reach the checks
 * behind the checksum instead of all dying at it. A grid that parses is
 * sampled at its corners, inside and outside, in both interpolations. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "checksum.h"
#include "skog/skog.h"

static void exercise(const uint8_t *data, size_t size) {
  skog_terrain *t = NULL;
  skog_error err;
  int rc = skog_terrain_load_memory(data, size, "fuzz.grid", &t, &err);
  if (rc != SKOG_OK) {
    if (t || err.code != rc || err.message[0] == '\0') abort(); /* failures say why */
    return;
  }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  if (skog_terrain_get_grid(t, &d) != SKOG_OK || d.nx < 2 || d.ny < 2) abort();
  if (strlen(skog_terrain_provenance(t)) > size) abort();
  double x1 = d.x0 + (double)(d.nx - 1) * d.dx, y1 = d.y0 + (double)(d.ny - 1) * d.dy;
  const double xs[] = {d.x0, x1, 0.5 * (d.x0 + x1), d.x0 - 1.0, x1 + d.dx};
  const double ys[] = {d.y0, y1, 0.5 * (d.y0 + y1), y1 + 1.0, d.y0 - d.dy};
  for (int mode = SKOG_INTERP_BICUBIC; mode <= SKOG_INTERP_BILINEAR; mode++) {
    skog_terrain_set_interpolation(t, mode);
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++)
      for (size_t j = 0; j < sizeof ys / sizeof ys[0]; j++) {
        skog_terrain_point p;
        rc = skog_terrain_sample(t, xs[i], ys[j], &p);
        if (rc != SKOG_OK && rc != SKOG_EOUTSIDE && rc != SKOG_EINVAL) abort();
        if (rc != SKOG_EINVAL &&
            !(isfinite(p.z) && isfinite(p.dzdx) && isfinite(p.dzdy) && isfinite(p.mu)))
          abort(); /* the library never returns NaN or infinity */
      }
  }
  skog_terrain_free(t);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  exercise(data, size);
  if (size < 8) return 0;
  uint8_t *fixed = malloc(size);
  if (!fixed) return 0;
  memcpy(fixed, data, size);
  sk_crc32c c;
  sk_crc32c_begin(&c);
  sk_crc32c_add(&c, fixed, size - 4);
  uint32_t crc = sk_crc32c_value(&c);
  for (int k = 0; k < 4; k++) fixed[size - 4 + k] = (uint8_t)(crc >> (8 * k));
  exercise(fixed, size);
  free(fixed);
  return 0;
}
