/* Terrain speed: ns per sample (bicubic, bilinear) and per raycast
 * (straight down as a tyre element's, slanted as a tyre element's, long
 * near-level rays) on a stony grid, each beside a baseline measured in the
 * same run:
 *   sample   beside a plane terrain's sample (the call and dispatch floor);
 *   raycast  beside a naive march on skog_terrain_sample (5 mm steps, then
 *            bisection to 1e-12 m), which is also a cross-check: the two
 *            must agree wherever the march is fine enough to see the hit.
 * Figures are medians of REPEATS runs of many calls. Random points and rays
 * over the 12.5 MB grid mostly miss the cache (the five layers are separate
 * arrays); the rolling tyre's rays are the warm-cache case. Nothing is
 * asserted about time. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>

#include "skog/skog.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define REPEATS 5
#define SAMPLES 1000000
#define RAYS 50000
#define MARCH_STEP 0.005

static uint64_t rng_state = 2024;
static double uniform(double a, double b) {
  uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return a + (b - a) * (double)(z >> 11) * 0x1.0p-53;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  return v[n / 2];
}

static void print_machine(void) {
  struct utsname u;
  const char *arch = uname(&u) == 0 ? u.machine : "?";
  char model[256] = "?", line[512];
  FILE *f = fopen("/proc/cpuinfo", "r");
  if (f) {
    while (fgets(line, sizeof line, f)) {
      char *colon = strchr(line, ':');
      if (strncmp(line, "model name", 10) == 0 && colon) {
        snprintf(model, sizeof model, "%s", colon + 2);
        model[strcspn(model, "\n")] = 0;
        break;
      }
    }
    fclose(f);
  }
  printf("machine: %s, %s\n", arch, model);
}

/* 25 m x 5 m at 2 cm, 400 paraboloid stones 0.1-0.4 m high on a gently
 * rolling ground. */
static skog_terrain *stony_grid(size_t *nx_out, size_t *ny_out) {
  const size_t nx = 1251, ny = 251;
  const double h = 0.02;
  double *z = malloc(nx * ny * sizeof *z);
  for (size_t j = 0; j < ny; j++)
    for (size_t i = 0; i < nx; i++)
      z[j * nx + i] = 0.03 * sin(0.7 * (double)i * h) * cos(1.3 * (double)j * h);
  for (int s = 0; s < 400; s++) {
    double cx = uniform(0, 25), cy = uniform(0, 5), top = uniform(0.1, 0.4);
    double R = top * uniform(1.0, 2.0);
    for (long j = (long)((cy - R) / h); j <= (long)((cy + R) / h) + 1; j++)
      for (long i = (long)((cx - R) / h); i <= (long)((cx + R) / h) + 1; i++) {
        if (i < 0 || j < 0 || i >= (long)nx || j >= (long)ny) continue;
        double dx = (double)i * h - cx, dy = (double)j * h - cy, r2 = dx * dx + dy * dy;
        if (r2 >= R * R) continue;
        double *zz = &z[(size_t)j * nx + (size_t)i];
        *zz = fmax(*zz, top * (1 - r2 / (R * R)));
      }
  }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = nx, d.ny = ny, d.dx = h, d.dy = h, d.z = z;
  skog_terrain *t = NULL;
  skog_error err;
  if (skog_terrain_create_grid(&d, &t, &err) != SKOG_OK) {
    fprintf(stderr, "bench_terrain: %s\n", err.message);
    exit(1);
  }
  free(z);
  *nx_out = nx, *ny_out = ny;
  return t;
}

static double sink; /* keeps the optimiser from dropping the calls */

static double time_samples(const skog_terrain *t, const double *xy, int n) {
  double runs[REPEATS];
  for (int r = 0; r < REPEATS; r++) {
    double acc = 0, t0 = now();
    for (int k = 0; k < n; k++) {
      skog_terrain_point p;
      skog_terrain_sample(t, xy[2 * k], xy[2 * k + 1], &p);
      acc += p.z;
    }
    runs[r] = (now() - t0) / n * 1e9;
    sink += acc;
  }
  return median(runs, REPEATS);
}

typedef struct {
  double o[3], d[3], L;
} ray;

/* The baseline: fixed 5 mm steps on the sampled surface, then bisection. */
static int naive_raycast(const skog_terrain *t, const ray *r, double *dist) {
  double n = sqrt(r->d[0] * r->d[0] + r->d[1] * r->d[1] + r->d[2] * r->d[2]);
  double u[3] = {r->d[0] / n, r->d[1] / n, r->d[2] / n};
  skog_terrain_point p;
#define GAP(s) (skog_terrain_sample(t, r->o[0] + (s)*u[0], r->o[1] + (s)*u[1], &p), \
                r->o[2] + (s)*u[2] - p.z)
  if (GAP(0.0) <= 0) {
    *dist = 0;
    return 1;
  }
  int steps = (int)ceil(r->L / MARCH_STEP);
  double a = 0;
  for (int k = 1; k <= steps; k++) {
    double b = k == steps ? r->L : k * MARCH_STEP;
    if (GAP(b) <= 0) {
      while (b - a > 1e-12) {
        double m = 0.5 * (a + b);
        if (GAP(m) > 0)
          a = m;
        else
          b = m;
      }
      *dist = b;
      return 1;
    }
    a = b;
  }
#undef GAP
  return 0;
}

typedef struct {
  double ns, ns_naive, worst_diff;
  int hits, disagree, raycast_late; /* raycast_late: the march found an earlier crossing */
} ray_figures;

static ray_figures time_rays(const skog_terrain *t, const ray *rays, int n) {
  ray_figures f = {0, 0, 0, 0, 0, 0};
  double runs[REPEATS], naive[REPEATS];
  for (int r = 0; r < REPEATS; r++) {
    double acc = 0, t0 = now();
    for (int k = 0; k < n; k++) {
      double dist;
      if (skog_terrain_raycast(t, rays[k].o, rays[k].d, rays[k].L, &dist, NULL) == SKOG_OK)
        acc += dist;
    }
    runs[r] = (now() - t0) / n * 1e9;
    t0 = now();
    for (int k = 0; k < n; k++) {
      double dist;
      if (naive_raycast(t, &rays[k], &dist)) acc -= dist;
    }
    naive[r] = (now() - t0) / n * 1e9;
    sink += acc;
  }
  f.ns = median(runs, REPEATS);
  f.ns_naive = median(naive, REPEATS);
  for (int k = 0; k < n; k++) { /* the cross-check */
    double a = 0, b = 0;
    int ha = skog_terrain_raycast(t, rays[k].o, rays[k].d, rays[k].L, &a, NULL) == SKOG_OK;
    int hb = naive_raycast(t, &rays[k], &b);
    f.hits += ha;
    if (ha != hb || (ha && fabs(a - b) > 1e-9)) {
      f.disagree++;
      /* Only a march hit before the raycast's (or where it saw none) would
       * be the raycast's fault; the other way round the march stepped over. */
      if (hb && (!ha || b < a - 1e-9)) f.raycast_late++;
    }
    else if (ha)
      f.worst_diff = fmax(f.worst_diff, fabs(a - b));
  }
  return f;
}

static void print_rays(const char *what, ray_figures f, int n) {
  printf("  %-34s %7.0f ns   naive march %7.0f ns  (x%.1f)  hits %d/%d, "
         "agree within %.0e m, %d differ (%d raycast late)\n",
         what, f.ns, f.ns_naive, f.ns_naive / f.ns, f.hits, n, f.worst_diff, f.disagree,
         f.raycast_late);
}

int main(void) {
  print_machine();
  size_t nx, ny;
  skog_terrain *t = stony_grid(&nx, &ny);
  skog_terrain *plane = NULL;
  skog_terrain_create_plane(0.1, 0.01, -0.02, 0.8, &plane, NULL);
  printf("grid: %zu x %zu nodes (25 m x 5 m at 2 cm), 400 paraboloid stones 0.1-0.4 m; "
         "medians of %d runs\n", nx, ny, REPEATS);

  double *xy = malloc(2 * SAMPLES * sizeof *xy);
  for (int k = 0; k < SAMPLES; k++) xy[2 * k] = uniform(0, 25), xy[2 * k + 1] = uniform(0, 5);
  double ns_plane = time_samples(plane, xy, SAMPLES);
  skog_terrain_set_interpolation(t, SKOG_INTERP_BICUBIC);
  double ns_cubic = time_samples(t, xy, SAMPLES);
  skog_terrain_set_interpolation(t, SKOG_INTERP_BILINEAR);
  double ns_linear = time_samples(t, xy, SAMPLES);
  printf("sample (%d calls):\n", SAMPLES);
  printf("  bicubic  %6.1f ns   plane terrain %5.1f ns\n", ns_cubic, ns_plane);
  printf("  bilinear %6.1f ns   plane terrain %5.1f ns\n", ns_linear, ns_plane);

  /* Tyre element rays: from a wheel centre 0.5-0.8 m above the ground,
   * 1 m long; straight down, and spread +-60 degrees about down. */
  ray *down = malloc(RAYS * sizeof *down), *slant = malloc(RAYS * sizeof *slant);
  ray *level = malloc(RAYS * sizeof *level), *ring = malloc(RAYS * sizeof *ring);
  for (int k = 0; k < RAYS; k++) {
    double x = uniform(0.5, 24.5), y = uniform(0.5, 4.5), c = uniform(0.5, 0.8);
    down[k] = (ray){{x, y, c}, {0, 0, -1}, 1.0};
    double a = uniform(-M_PI / 3, M_PI / 3), az = uniform(0, 2 * M_PI);
    slant[k] = (ray){{x, y, c}, {sin(a) * cos(az), sin(a) * sin(az), -cos(a)}, 1.0};
    double e = uniform(-0.05, 0.0);
    level[k] = (ray){{x, y, uniform(0.05, 0.4)}, {cos(az) * cos(e), sin(az) * cos(e), sin(e)}, 3.0};
  }
  /* As a tyre asks: 72 rays around a disc centre (0.6 m up, 0.75 m long),
   * the centre rolling 1 cm between rings, so the cells stay in cache. */
  for (int k = 0; k < RAYS; k++) {
    int ringno = k / 72;
    double x = 0.5 + fmod(0.01 * ringno, 24.0), y = 2.5, th = 2 * M_PI * (k % 72) / 72.0;
    ring[k] = (ray){{x, y, 0.6}, {cos(th), 0, sin(th)}, 0.75};
  }
  for (int mode = 0; mode < 2; mode++) {
    skog_terrain_set_interpolation(t, mode ? SKOG_INTERP_BILINEAR : SKOG_INTERP_BICUBIC);
    printf("raycast (%d rays, %s):\n", RAYS, mode ? "bilinear" : "bicubic");
    print_rays("straight down, 1 m", time_rays(t, down, RAYS), RAYS);
    print_rays("slanted +-60 deg about down, 1 m", time_rays(t, slant, RAYS), RAYS);
    print_rays("a rolling tyre's rings, 0.75 m", time_rays(t, ring, RAYS), RAYS);
    print_rays("near level, 3 m", time_rays(t, level, RAYS / 10), RAYS / 10);
  }
  printf("(differ: the hits are more than 1e-9 m apart or one misses; where the raycast is\n"
         " not late, the 5 mm march stepped over a graze or a thin edge that it found)\n");
  printf("checksum %g\n", sink);
  free(xy), free(down), free(slant), free(level), free(ring);
  skog_terrain_free(plane);
  skog_terrain_free(t);
  return 0;
}
