/* skog-track: test grids for skog-sim and its tests, made by the library:
 * a flat or sloping plane, one paraboloid stone, or a stony track of
 * random paraboloid stones (the report's stone shape, Fig. 29). Stones are
 * placed as library obstacles on a plane and the terrain is sampled at
 * every node (height and its exact gradient), so the grid is what the
 * library itself says the stony ground is.
 *
 *   skog-track flat   -o FILE [--length M] [--width M] [--cell M] [--mu MU]
 *   skog-track slope  -o FILE --angle DEG [--dir x|y] [...]
 *   skog-track stone  -o FILE --x X --y Y --height H --radius R [...]
 *   skog-track stones -o FILE [--seed N] [--count N] [--hmin M] [--hmax M] [...]
 *
 * Stones are sampled tile by tile (stone_index.h); --no-index samples one
 * terrain holding them all, the slow reference the tests compare with.
 *
 * Manual: docs/skog-sim.md ("Test tracks"). */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "outset.h"
#include "skog/skog.h"
#include "stone_index.h"
#include "tool_number.h"
#include "tool_util.h"


static const char usage[] =
    "usage: skog-track flat|slope|stone|stones -o FILE [OPTIONS]\n"
    "\n"
    "Writes a Skog grid file for skog-sim: x along the track, y across, z up.\n"
    "\n"
    "  flat               a level plane\n"
    "  slope              a plane rising at --angle DEG along --dir x (default) or y\n"
    "  stone              one paraboloid stone on a level plane: --x --y --height --radius\n"
    "  stones             a stony track: --count paraboloid stones, heights --hmin to\n"
    "                     --hmax (default 0.1 to 0.4 m), base radius 1.5 to 3 heights,\n"
    "                     at random places (--seed, default 1) on a level plane\n"
    "\n"
    "  -o FILE            the grid to write (replaced whole, never half written)\n"
    "  --length M         along x (default 25)     --width M    across y (default 5)\n"
    "  --cell M           node spacing (default 0.02)\n"
    "  --mu MU            friction at every node (default 0.8)\n"
    "  --no-index         stone, stones: every node checks every stone (the slow\n"
    "                     reference the indexed sampling is tested against)\n"
    "  --help             this text\n";

static void die(int code, const char *fmt, ...) {
  va_list ap;
  fputs("skog-track: ", stderr);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fputc('\n', stderr);
  exit(code);
}

static double number(const char *opt, const char *v, double lo, double hi) {
  double x;
  if (tool_option_number(v, &x) != 0) die(2, "%s: '%s' is not a number", opt, v);
  if (x < lo || x > hi) die(2, "%s: %s is out of range [%g, %g]", opt, v, lo, hi);
  return x;
}

/* A small deterministic generator (splitmix64): the same seed, the same track
 * on every machine. */
static double uniform(uint64_t *state) { return (double)(tool_splitmix64(state) >> 11) / 9007199254740992.0; }

int main(int argc, char **argv) {
  if (argc < 2) die(2, "a kind is required: flat, slope, stone or stones (see --help)");
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
    fputs(usage, stdout);
    return 0;
  }
  const char *kind = argv[1];
  int k_flat = !strcmp(kind, "flat"), k_slope = !strcmp(kind, "slope"), k_stone = !strcmp(kind, "stone"),
      k_stones = !strcmp(kind, "stones");
  if (!(k_flat || k_slope || k_stone || k_stones))
    die(2, "'%s': unknown kind: flat, slope, stone or stones (see --help)", kind);
  const char *out = NULL;
  double length = 25, width = 5, cell = 0.02, mu = 0.8, angle = NAN, sx = NAN, sy = NAN, sh = NAN,
         sr = NAN, hmin = 0.1, hmax = 0.4;
  int dir_y = 0, count = 40, no_index = 0;
  uint64_t seed = 1;
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i];
    if (strcmp(a, "--help") == 0) {
      fputs(usage, stdout);
      return 0;
    }
    if (!strcmp(a, "--no-index") && (k_stone || k_stones)) {
      no_index = 1;
      continue;
    }
    if (i + 1 >= argc) die(2, "%s: needs a value (see --help)", a);
    const char *v = argv[++i];
    if (!strcmp(a, "-o")) out = v;
    else if (!strcmp(a, "--length")) length = number(a, v, 0.1, 1e4);
    else if (!strcmp(a, "--width")) width = number(a, v, 0.1, 1e4);
    else if (!strcmp(a, "--cell")) cell = number(a, v, 1e-3, 10);
    else if (!strcmp(a, "--mu")) mu = number(a, v, 0, 10);
    else if (!strcmp(a, "--angle") && k_slope) angle = number(a, v, -60, 60);
    else if (!strcmp(a, "--dir") && k_slope) {
      if (strcmp(v, "x") && strcmp(v, "y")) die(2, "--dir: '%s': must be x or y", v);
      dir_y = !strcmp(v, "y");
    } else if (!strcmp(a, "--x") && k_stone) sx = number(a, v, -1e4, 1e4);
    else if (!strcmp(a, "--y") && k_stone) sy = number(a, v, -1e4, 1e4);
    else if (!strcmp(a, "--height") && k_stone) sh = number(a, v, 1e-3, 10);
    else if (!strcmp(a, "--radius") && k_stone) sr = number(a, v, 1e-3, 10);
    else if (!strcmp(a, "--seed") && k_stones) seed = (uint64_t)number(a, v, 0, 4294967295.0);
    else if (!strcmp(a, "--count") && k_stones) count = (int)number(a, v, 0, 100000);
    else if (!strcmp(a, "--hmin") && k_stones) hmin = number(a, v, 1e-3, 10);
    else if (!strcmp(a, "--hmax") && k_stones) hmax = number(a, v, 1e-3, 10);
    else die(2, "%s: not an option of '%s' (see --help)", a, kind);
  }
  if (!out) die(2, "-o FILE is required");
  if (k_slope && isnan(angle)) die(2, "slope: --angle DEG is required");
  if (k_stone && (isnan(sx) || isnan(sy) || isnan(sh) || isnan(sr)))
    die(2, "stone: --x, --y, --height and --radius are required");
  if (hmin > hmax) die(2, "--hmin %g exceeds --hmax %g", hmin, hmax);
  double nxd = floor(length / cell + 0.5) + 1, nyd = floor(width / cell + 0.5) + 1;
  if (nxd * nyd > 5e7) die(2, "%g x %g nodes: more than 5e7; use a larger --cell", nxd, nyd);
  size_t nx = (size_t)nxd, ny = (size_t)nyd, n = nx * ny;

  double *z = calloc(n, sizeof *z), *gx = calloc(n, sizeof *gx), *gy = calloc(n, sizeof *gy);
  if (!z || !gx || !gy) die(1, "out of memory for %zu nodes", n);
  double slope = k_slope ? tan(angle * TOOL_PI / 180) : 0;
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      double x = (double)i * cell, y = (double)j * cell;
      z[j * nx + i] = slope * (dir_y ? y : x);
      gx[j * nx + i] = dir_y ? 0 : slope;
      gy[j * nx + i] = dir_y ? slope : 0;
    }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.dx = d.dy = cell, d.z = z, d.dzdx = gx, d.dzdy = gy, d.mu_default = mu;
  skog_error err = {0, ""};
  skog_terrain *t = NULL;
  if (skog_terrain_create_grid(&d, &t, &err)) die(1, "%s", err.message);
  char prov[256];
  snprintf(prov, sizeof prov, "skog-track %s: %g m x %g m at %g m, mu %g", kind, length, width, cell, mu);
  if (k_stone || k_stones) {
    /* stones as library obstacles, then the terrain sampled at every node */
    uint64_t st = seed;
    size_t nstones = k_stone ? 1 : (size_t)count;
    skog_obstacle *stones = malloc((nstones ? nstones : 1) * sizeof *stones);
    if (!stones) die(1, "out of memory for %zu stones", nstones);
    for (size_t s = 0; s < nstones; s++) {
      skog_obstacle ob = SKOG_OBSTACLE_INIT;
      ob.kind = SKOG_OBSTACLE_PARABOLOID;
      double h, r, x, y;
      if (k_stone) {
        h = sh, r = sr, x = sx, y = sy;
      } else {
        h = hmin + (hmax - hmin) * uniform(&st);
        r = h * (1.5 + 1.5 * uniform(&st));
        x = r + (length - 2 * r) * uniform(&st);
        y = r + (width - 2 * r) * uniform(&st);
      }
      ob.centre[0] = x, ob.centre[1] = y, ob.centre[2] = 0;
      ob.size[0] = ob.size[1] = r, ob.size[2] = h;
      stones[s] = ob;
    }
    if (no_index) { /* the reference: every sample checks every stone */
      for (size_t s = 0; s < nstones; s++)
        if (skog_terrain_add_obstacle(t, &stones[s], &err)) die(1, "stone %zu: %s", s, err.message);
      for (size_t j = 0; j < ny; j++)
        for (size_t i = 0; i < nx; i++) {
          skog_terrain_point p;
          skog_terrain_sample(t, (double)i * cell, (double)j * cell, &p);
          z[j * nx + i] = p.z, gx[j * nx + i] = p.dzdx, gy[j * nx + i] = p.dzdy;
        }
    } else {
      stone_nodes nodes = {nx, ny, cell, z, gx, gy};
      if (stones_sample_indexed(t, stones, nstones, &nodes, &err)) die(1, "%s", err.message);
    }
    free(stones);
    skog_terrain_free(t);
    t = NULL;
    if (skog_terrain_create_grid(&d, &t, &err)) die(1, "%s", err.message);
    size_t used = strlen(prov);
    if (k_stone)
      snprintf(prov + used, sizeof prov - used, "; paraboloid stone at x %g y %g, height %g, radius %g", sx, sy,
               sh, sr);
    else
      snprintf(prov + used, sizeof prov - used, "; %d paraboloid stones, heights %g-%g m, seed %llu", count, hmin,
               hmax, (unsigned long long)seed);
  }
  skog_terrain_set_provenance(t, prov, NULL);
  /* the library writes the file into a reserved temporary (outset.h) */
  char tmp[4200];
  outset_cleanup_on_signals();
  if (outset_reserve(out, tmp, sizeof tmp)) die(1, "%s", outset_error());
  outset_hold_signals(); /* the library's own temporary is not in the set */
  if (skog_terrain_save(t, tmp, &err)) die(1, "%s", err.message);
  outset_release_signals();
  if (outset_publish()) die(1, "%s", outset_error());
  skog_terrain_free(t);
  free(z), free(gx), free(gy);
  return 0;
}
