/* Saving and loading a grid of 10^6 nodes (1000 x 1000), each beside its
 * I/O floor: save against a plain write + fsync of the same bytes, load
 * against a plain fread of the same bytes into a buffer used before (from
 * the page cache, as the load reads it right after). The ratio is what the
 * format costs on top: the checksum, the value checks, without a stored
 * cross derivative its re-derivation, and first-touch page faults on the
 * new terrain's memory and the read buffer, which the floor does not pay.
 * Best of several runs; asserts nothing about time. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "skog/skog.h"

#define NX 1000
#define NY 1000
#define RUNS 7

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static skog_terrain *make_grid(int with_cross) {
  size_t n = (size_t)NX * NY;
  double *layer[5];
  for (int l = 0; l < 5; l++) layer[l] = malloc(n * sizeof(double));
  for (size_t j = 0; j < NY; j++)
    for (size_t i = 0; i < NX; i++) {
      size_t k = j * NX + i;
      double x = 0.02 * (double)i, y = 0.02 * (double)j;
      layer[0][k] = 0.3 * sin(x) * cos(0.7 * y);
      layer[1][k] = 0.3 * cos(x) * cos(0.7 * y);
      layer[2][k] = -0.21 * sin(x) * sin(0.7 * y);
      layer[3][k] = 0.6 + 0.1 * sin(0.1 * x);
      layer[4][k] = -0.21 * cos(x) * sin(0.7 * y);
    }
  skog_grid_desc d = SKOG_GRID_DESC_INIT;
  d.nx = NX, d.ny = NY, d.dx = 0.02, d.dy = 0.02;
  d.z = layer[0], d.dzdx = layer[1], d.dzdy = layer[2], d.mu = layer[3];
  d.d2zdxdy = with_cross ? layer[4] : NULL;
  skog_terrain *t = NULL;
  skog_error err;
  if (skog_terrain_create_grid(&d, &t, &err) != SKOG_OK) {
    fprintf(stderr, "bench_grid_file: %s\n", err.message);
    exit(1);
  }
  skog_terrain_set_provenance(t, "bench: 1000 x 1000 synthetic hills", NULL);
  for (int l = 0; l < 5; l++) free(layer[l]);
  return t;
}

static double min_of(const double *v, int n) {
  double m = v[0];
  for (int k = 1; k < n; k++)
    if (v[k] < m) m = v[k];
  return m;
}

static void fail_if(int cond, const char *what, const skog_error *err) {
  if (cond) {
    fprintf(stderr, "bench_grid_file: %s: %s\n", what, err ? err->message : "failed");
    exit(1);
  }
}

static void bench(const char *dir, int with_cross) {
  skog_terrain *t = make_grid(with_cross);
  char path[512], plain[512];
  snprintf(path, sizeof path, "%s/bench.grid", dir);
  snprintf(plain, sizeof plain, "%s/plain.bin", dir);
  skog_error err;
  double save[RUNS], write_floor[RUNS], load[RUNS], read_floor[RUNS];

  for (int r = 0; r < RUNS; r++) {
    double t0 = now();
    fail_if(skog_terrain_save(t, path, &err) != SKOG_OK, "save", &err);
    save[r] = now() - t0;
  }
  struct stat st;
  fail_if(stat(path, &st) != 0, "stat", NULL);
  size_t bytes = (size_t)st.st_size;
  char *buf = malloc(bytes);
  memset(buf, 0x5A, bytes);

  for (int r = 0; r < RUNS; r++) {
    double t0 = now();
    FILE *f = fopen(plain, "wb");
    fail_if(!f || fwrite(buf, 1, bytes, f) != bytes || fflush(f) != 0 || fsync(fileno(f)) != 0 ||
                fclose(f) != 0,
            "plain write", NULL);
    write_floor[r] = now() - t0;
  }
  for (int r = 0; r < RUNS; r++) {
    double t0 = now();
    skog_terrain *back = NULL;
    fail_if(skog_terrain_load(path, &back, &err) != SKOG_OK, "load", &err);
    load[r] = now() - t0;
    skog_terrain_free(back);
  }
  for (int r = 0; r < RUNS; r++) {
    double t0 = now();
    FILE *f = fopen(path, "rb");
    fail_if(!f || fread(buf, 1, bytes, f) != bytes, "plain read", NULL);
    fclose(f);
    read_floor[r] = now() - t0;
  }
  double s = min_of(save, RUNS), sw = min_of(write_floor, RUNS);
  double l = min_of(load, RUNS), lr = min_of(read_floor, RUNS);
  printf("%d x %d nodes, %s cross derivative, %.1f MB file:\n", NX, NY,
         with_cross ? "stored" : "derived", (double)bytes / 1e6);
  printf("  save %8.2f ms   write+fsync floor %8.2f ms   ratio %5.2f\n", 1e3 * s, 1e3 * sw,
         s / sw);
  printf("  load %8.2f ms   fread floor       %8.2f ms   ratio %5.2f\n", 1e3 * l, 1e3 * lr,
         l / lr);
  free(buf);
  unlink(path);
  unlink(plain);
  skog_terrain_free(t);
}

int main(void) {
  const char *base = getenv("TMPDIR");
  char dir[512];
  snprintf(dir, sizeof dir, "%s/skog-bench-XXXXXX", base && *base ? base : "/tmp");
  if (!mkdtemp(dir)) {
    perror("bench_grid_file: mkdtemp");
    return 1;
  }
  bench(dir, 0);
  bench(dir, 1);
  rmdir(dir);
  return 0;
}
