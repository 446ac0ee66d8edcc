/* skog-terrain-demo: builds a stony test strip with libskog, samples and
 * raycasts it as a tyre would, and prints a short summary.
 *
 *   skog-terrain-demo [--seed N] [--save FILE.grid]
 *
 * The strip is 25 m x 5 m at 2 cm (1251 x 251 nodes): a gently rolling
 * ground with paraboloid stones (the report's Fig. 29 shape) 0.1-0.4 m high,
 * placed from the seed, so the same seed gives the same strip. With --save
 * the grid is written in the Skog grid format, read back, and checked to
 * sample bit-identically. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "skog/skog.h"
#include "tool_util.h"


#define LENGTH 25.0
#define WIDTH 5.0
#define CELL 0.02
#define STONES 90
#define WHEEL_RADIUS 0.70 /* m, an unloaded forestry tyre */
#define ELEMENTS 72       /* rays around one disc */

static uint64_t rng_state;
static double uniform(double a, double b) {
  return a + (b - a) * (double)(tool_splitmix64(&rng_state) >> 11) * 0x1.0p-53;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int fail(const char *what, const skog_error *err) {
  fprintf(stderr, "skog-terrain-demo: %s: %s\n", what, err->message);
  return 1;
}

/* The rolling ground under the stones. */
static double ground(double x, double y) {
  return 0.05 * sin(2 * TOOL_PI * x / 9.0) + 0.02 * cos(2 * TOOL_PI * (x + 2 * y) / 3.7);
}

/* Heights of the strip: the ground, then each stone z = h (1 - r^2/R^2)
 * standing on the ground at its centre, where it is higher. */
static double *strip_heights(size_t nx, size_t ny, double *stone_top, double first[4]) {
  double *z = malloc(nx * ny * sizeof *z);
  if (!z) return NULL;
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      double x = (double)i * CELL, y = (double)j * CELL;
      z[j * nx + i] = ground(x, y);
    }
  *stone_top = 0;
  for (int s = 0; s < STONES; s++) {
    double cx = uniform(0.3, LENGTH - 0.3), cy = uniform(0.3, WIDTH - 0.3);
    double h = uniform(0.1, 0.4), R = h * uniform(1.2, 2.0);
    size_t c0 = (size_t)fmax(0, (cx - R) / CELL);
    size_t c1 = (size_t)fmin((double)nx - 1, (cx + R) / CELL + 1);
    size_t r0 = (size_t)fmax(0, (cy - R) / CELL);
    size_t r1 = (size_t)fmin((double)ny - 1, (cy + R) / CELL + 1);
    double base = ground(cx, cy);
    for (size_t j = r0; j <= r1; j++)
      for (size_t i = c0; i <= c1; i++) {
        double dx = (double)i * CELL - cx, dy = (double)j * CELL - cy, r2 = dx * dx + dy * dy;
        if (r2 >= R * R) continue;
        double top = base + h * (1 - r2 / (R * R));
        if (top > z[j * nx + i]) z[j * nx + i] = top;
      }
    if (h > *stone_top) *stone_top = h;
    if (s == 0) first[0] = cx, first[1] = cy, first[2] = h, first[3] = R;
  }
  return z;
}

/* One disc of a tyre at (x, y), its centre WHEEL_RADIUS - 5 cm above the
 * ground under it: ELEMENTS rays in the x-z plane. Returns the number of
 * rays that meet the ground within the radius and the largest deflection. */
static int disc_contact(const skog_terrain *t, double x, double y, double *deflection) {
  skog_terrain_point under;
  skog_terrain_sample(t, x, y, &under);
  double c[3] = {x, y, under.z + WHEEL_RADIUS - 0.05};
  int n = 0;
  *deflection = 0;
  for (int i = 0; i < ELEMENTS; i++) {
    double th = 2 * TOOL_PI * i / ELEMENTS, u[3] = {cos(th), 0, sin(th)}, dist;
    if (skog_terrain_raycast(t, c, u, WHEEL_RADIUS, &dist, NULL) == SKOG_OK) {
      n++;
      *deflection = fmax(*deflection, WHEEL_RADIUS - dist);
    }
  }
  return n;
}

int main(int argc, char **argv) {
  unsigned long seed = 1;
  const char *save = NULL;
  for (int a = 1; a < argc; a++) {
    if (strcmp(argv[a], "--seed") == 0 && a + 1 < argc) {
      seed = strtoul(argv[++a], NULL, 10);
    } else if (strcmp(argv[a], "--save") == 0 && a + 1 < argc) {
      save = argv[++a];
    } else if (strcmp(argv[a], "--help") == 0 || strcmp(argv[a], "-h") == 0) {
      printf("usage: skog-terrain-demo [--seed N] [--save FILE.grid]\n"
             "Builds a 25 m x 5 m stony strip at 2 cm, samples and raycasts it.\n");
      return 0;
    } else {
      fprintf(stderr, "skog-terrain-demo: unknown argument '%s' (try --help)\n", argv[a]);
      return 2;
    }
  }
  rng_state = seed;
  printf("skog-terrain-demo, libskog %s, seed %lu\n", skog_version_string(), seed);

  const size_t nx = (size_t)lround(LENGTH / CELL) + 1, ny = (size_t)lround(WIDTH / CELL) + 1;
  double stone_top, st[4] = {0, 0, 0, 0};
  double t0 = now();
  double *z = strip_heights(nx, ny, &stone_top, st);
  if (!z) {
    fprintf(stderr, "skog-terrain-demo: out of memory\n");
    return 1;
  }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.dx = CELL, d.dy = CELL, d.z = z, d.mu_default = 0.8;
  skog_terrain *t = NULL;
  skog_error err;
  if (skog_terrain_create_grid(&d, &t, &err) != SKOG_OK) return fail("creating the grid", &err);
  free(z);
  double t_build = now() - t0;
  skog_terrain_set_provenance(t, "skog-terrain-demo: synthetic stony strip", NULL);

  skog_grid_desc g = SKOG_GRID_DESC_INIT;
  skog_terrain_get_grid(t, &g);
  double lo = g.z[0], hi = g.z[0];
  for (size_t k = 1; k < nx * ny; k++) lo = fmin(lo, g.z[k]), hi = fmax(hi, g.z[k]);
  printf("grid: %zu x %zu nodes, %.2f m x %.2f m at %.0f mm, %d stones up to %.2f m high; "
         "built in %.0f ms\n", nx, ny, (double)(nx - 1) * CELL, (double)(ny - 1) * CELL,
         CELL * 1e3, STONES, stone_top, t_build * 1e3);
  printf("heights at the nodes: %.3f .. %.3f m\n", lo, hi);

  printf("samples (bicubic; bilinear z beside), the first stone (h %.2f m, R %.2f m) at "
         "(%.2f, %.2f):\n", st[2], st[3], st[0], st[1]);
  const double pts[][2] = {{st[0], st[1]},           {st[0] + 0.5 * st[3], st[1]},
                           {st[0] + 0.95 * st[3], st[1]}, {6.31, 2.47},
                           {12.5, 2.5},              {26.0, 2.0}};
  for (size_t k = 0; k < sizeof pts / sizeof pts[0]; k++) {
    skog_terrain_point p, q;
    int rc = skog_terrain_sample(t, pts[k][0], pts[k][1], &p);
    skog_terrain_set_interpolation(t, SKOG_INTERP_BILINEAR);
    skog_terrain_sample(t, pts[k][0], pts[k][1], &q);
    skog_terrain_set_interpolation(t, SKOG_INTERP_BICUBIC);
    printf("  (%6.2f, %4.2f)  z %7.4f m  slope (%7.4f, %7.4f)  mu %.2f   bilinear z %7.4f%s\n",
           pts[k][0], pts[k][1], p.z, p.dzdx, p.dzdy, p.mu, q.z,
           rc == SKOG_EOUTSIDE ? "  (outside: edge held)" : "");
  }

  /* A disc rolling down the middle of the strip, every 2.5 m. */
  printf("a tyre disc (r %.2f m, %d elements, centre %.2f m above the ground under it):\n",
         WHEEL_RADIUS, ELEMENTS, WHEEL_RADIUS - 0.05);
  for (double x = 1.0; x < LENGTH; x += 2.5) {
    double defl;
    int n = disc_contact(t, x, 2.5, &defl);
    printf("  x %5.2f m: %2d elements in contact, largest deflection %5.1f mm\n", x, n, defl * 1e3);
  }
  /* A long, nearly level ray down the strip: where it first meets a stone. */
  double o[3] = {-1.0, 2.5, 0.25}, dir[3] = {1, 0, -0.002}, dist;
  skog_terrain_point hit;
  if (skog_terrain_raycast(t, o, dir, 30.0, &dist, &hit) == SKOG_OK)
    printf("a level ray from x = -1 m at 0.25 m: meets the ground at x = %.3f m, z %.4f m, "
           "slope %.2f\n", o[0] + dist, hit.z, hit.dzdx);
  else
    printf("a level ray from x = -1 m at 0.25 m: passes over the whole strip\n");

  /* Timing: samples and element rays all over the strip. */
  const int N = 200000;
  double acc = 0;
  t0 = now();
  for (int k = 0; k < N; k++) {
    skog_terrain_point p;
    skog_terrain_sample(t, uniform(0, LENGTH), uniform(0, WIDTH), &p);
    acc += p.z;
  }
  double t_sample = (now() - t0) / N;
  t0 = now();
  int hits = 0;
  for (int k = 0; k < N; k++) {
    double c[3] = {uniform(0, LENGTH), uniform(0, WIDTH), 0.7};
    double a = uniform(-TOOL_PI / 3, TOOL_PI / 3), u[3] = {sin(a), 0, -cos(a)};
    if (skog_terrain_raycast(t, c, u, 1.0, &dist, NULL) == SKOG_OK) hits++, acc += dist;
  }
  double t_ray = (now() - t0) / N;
  printf("timing: %.0f ns per sample, %.0f ns per element ray (%d of %d hit; checksum %.6g)\n",
         t_sample * 1e9, t_ray * 1e9, hits, N, acc);

  if (save) {
    if (skog_terrain_save(t, save, &err) != SKOG_OK) return fail("saving the grid", &err);
    skog_terrain *back = NULL;
    if (skog_terrain_load(save, &back, &err) != SKOG_OK) return fail("reading it back", &err);
    int same = 1;
    for (int k = 0; k < 10000 && same; k++) {
      double x = uniform(0, LENGTH), y = uniform(0, WIDTH);
      skog_terrain_point p, q;
      skog_terrain_sample(t, x, y, &p);
      skog_terrain_sample(back, x, y, &q);
      same = memcmp(&p, &q, sizeof p) == 0;
    }
    printf("saved to %s; read back: %s\n", save,
           same ? "10000 samples bit-identical" : "SAMPLES DIFFER");
    skog_terrain_free(back);
    if (!same) {
      skog_terrain_free(t);
      return 1;
    }
  }
  skog_terrain_free(t);
  return 0;
}
