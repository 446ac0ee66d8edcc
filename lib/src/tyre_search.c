/* The deflection search (model.md §3): where each element's ray from its
 * disc centre first meets the ground, which gives the ring of tyre_ring.c
 * its constraints g_i.
 *
 * The fast path does not search every element. A disc's elements all lie
 * in the disc's plane, so their rays project onto a thin rectangle of the
 * ground (its length 2 r_j along the heading, its width what camber gives);
 * sk_height_bound gives an upper bound z_b of the ground over it. An element
 * whose segment from disc centre to tip stays above z_b cannot touch, and
 * the search of any other starts where its segment goes below z_b (above
 * it there can be no crossing). The reference path searches every element
 * from its disc centre with skog_terrain_raycast; both find the same first
 * crossings (test_tyre_fastpath.c). */
#include <math.h>
#include <string.h>

#include "terrain_impl.h"
#include "tyre_internal.h"
#include "vec3.h"

/* Is (x, y) off the ground's defined area? Grids only know where they end;
 * a callback terrain says so through its sample. */
static int off_grid(const skog_terrain *terrain, double x, double y) {
  if (terrain->kind == SK_TERRAIN_GRID) {
    const sk_grid *g = &terrain->grid;
    return x < g->x0 || y < g->y0 || x > g->x0 + (double)(g->nx - 1) * g->dx ||
           y > g->y0 + (double)(g->ny - 1) * g->dy;
  }
  if (terrain->kind == SK_TERRAIN_CALLBACK) {
    skog_terrain_point p;
    return skog_terrain_sample(terrain, x, y, &p) == SKOG_EOUTSIDE;
  }
  return 0;
}

/* Does any obstacle's box reach into the rectangle's bounding box? */
static int obstacle_near(const skog_terrain *terrain, const double lo[2], const double hi[2]) {
  for (size_t k = 0; k < terrain->obstacle_count; k++) {
    const sk_obstacle *ob = &terrain->obstacles[k];
    if (ob->hi[0] >= lo[0] && ob->lo[0] <= hi[0] && ob->hi[1] >= lo[1] && ob->lo[1] <= hi[1])
      return 1;
  }
  return 0;
}

/* How an element's ray is searched on the fast path. */
enum { SEARCH_RAYCAST = 0, SEARCH_GRID = 1, SEARCH_PLANE = 2 };

/* The first crossing of the element's segment from s0 to r (measured from
 * the disc centre). 1: hit at *s with the ground there; 0: none; < 0 a
 * callback's error. */
static int search(const skog_terrain *terrain, int how, const double cj[3], const double u[3],
                  double s0, double r, double *s, skog_terrain_point *hit) {
  double o[3] = {cj[0] + s0 * u[0], cj[1] + s0 * u[1], cj[2] + s0 * u[2]};
  double len = r - s0, dist = 0;
  if (how == SEARCH_PLANE) {
    /* The gap o_z + t u_z - plane(o + t u) is linear in t (raycast.c's
     * closed form). */
    const double a = terrain->plane.dzdx, b = terrain->plane.dzdy;
    double f0 = o[2] - (terrain->plane.z0 + a * o[0] + b * o[1]);
    double rate = u[2] - a * u[0] - b * u[1];
    if (f0 <= 0) {
      dist = 0;
    } else {
      if (!(rate < 0) || !(f0 <= len * -rate)) return 0;
      dist = f0 / -rate;
    }
    *s = s0 + dist;
    hit->z = o[2] + dist * u[2];
    hit->dzdx = a, hit->dzdy = b, hit->mu = terrain->plane.mu;
    return 1;
  }
  if (how == SEARCH_GRID) {
    int found = sk_grid_first_crossing(terrain, o, u, len, &dist, hit);
    if (found == 1) *s = s0 + dist;
    return found;
  }
  int rc = skog_terrain_raycast(terrain, o, u, len, &dist, hit);
  if (rc == SKOG_NOHIT) return 0;
  if (rc < 0) return rc;
  *s = s0 + dist;
  return 1;
}

/* The rectangle the disc's rays project onto: along h = x_w (horizontal)
 * over [-r, r]; across, camber tilts z_p and spreads them by r |z_p,xy|. */
void sk_tyre_footprints(const skog_tyre *t, const skog_terrain *terrain, const sk_wheel_frame *f,
                        sk_disc_footprint fp[]) {
  const double h[2] = {f->x[0], f->x[1]};
  const double g[2] = {-f->x[1], f->x[0]};
  const double zp_xy = hypot(f->zp[0], f->zp[1]);
  for (int j = 0; j < t->nd; j++) {
    const double r = t->disc[j].r;
    sk_disc_centre(t, f, j, fp[j].c);
    fp[j].hl = r * zp_xy;
    fp[j].zb = t->path == SK_TYRE_PATH_REFERENCE
                   ? INFINITY
                   : sk_height_bound(terrain, fp[j].c, h, g, r, fp[j].hl);
  }
}

int sk_tyre_search(skog_tyre *t, const skog_terrain *terrain, const sk_wheel_frame *f,
                   const sk_disc_footprint fp[], int *flags) {
  const int nd = t->nd, ne = t->ne;
  const int reference = t->path == SK_TYRE_PATH_REFERENCE;
  const int off_grid_no_contact = t->p.outside_mode >= 0.5;
  /* Only the last step's contacts are set in defl and contact_of (reset
   * and a failed step clear them all). */
  for (int k = 0; k < t->ncontact; k++) {
    int e = t->contact[k].disc * ne + t->contact[k].index;
    t->defl[e] = 0;
    t->contact_of[e] = -1;
  }
  t->ncontact = 0;
  t->searched = 0;

  const double h[2] = {f->x[0], f->x[1]};
  const double g[2] = {-f->x[1], f->x[0]};
  const int is_grid = terrain->kind == SK_TERRAIN_GRID;
  for (int j = 0; j < nd; j++) {
    const double r = t->disc[j].r;
    const double *cj = fp[j].c, hl = fp[j].hl, zb = fp[j].zb;
    /* The disc's footprint: its rays project inside this box. */
    const double ex = r * fabs(h[0]) + hl * fabs(g[0]), ey = r * fabs(h[1]) + hl * fabs(g[1]);
    const double lo[2] = {cj[0] - ex, cj[1] - ey}, hi[2] = {cj[0] + ex, cj[1] + ey};
    int how = SEARCH_RAYCAST;
    /* The tyre's own searches know no obstacles: near one, the library's
     * raycast does the search. */
    if (!reference && !obstacle_near(terrain, lo, hi))
      how = is_grid ? SEARCH_GRID : terrain->kind == SK_TERRAIN_PLANE ? SEARCH_PLANE : how;
    /* Only a footprint that reaches off the grid needs each tip checked,
     * and each hit: a footprint inside it (with a hair for rounding) holds
     * them all. */
    const double hair = 1e-9 * (1 + fabs(cj[0]) + fabs(cj[1]));
    const int inside = is_grid && !off_grid(terrain, lo[0] - hair, lo[1] - hair) &&
                       !off_grid(terrain, hi[0] + hair, hi[1] + hair);
    const int check_tips = is_grid && !(*flags & SKOG_TYRE_OUTSIDE) && !inside;
    sk_disc_result *dr = &t->dres[j];
    dr->first = t->ncontact;
    dr->count = 0;
    /* The tyre samples the ground under its lower half: off the grid
     * there is off the grid for the tyre. */
    if (check_tips)
      for (int i = 0; i < ne && !(*flags & SKOG_TYRE_OUTSIDE); i++) {
        const double sp = t->sphi[i], cp = t->cphi[i];
        if (-cp * f->zp[2] < 0 &&
            off_grid(terrain, cj[0] + r * (-sp * f->x[0] - cp * f->zp[0]),
                     cj[1] + r * (-sp * f->x[1] - cp * f->zp[1])))
          *flags |= SKOG_TYRE_OUTSIDE;
      }
    /* Which elements can reach below z_b: the lowest point of element i is
     * c_j,z - r cos(phi_i) z_p,z, so with the hub above z_b only those
     * with cos(phi_i) >= (c_j,z - z_b) / (r z_p,z) can, a range |i| <= m
     * around straight down (one element more, against rounding; each is
     * still tested exactly below). */
    int m = ne / 2;
    if (!reference && cj[2] > zb && f->zp[2] >= 0) {
      /* z_p,z = 0: every element is level with the hub, above z_b. */
      double need = f->zp[2] > 0 ? (cj[2] - zb) / (r * f->zp[2]) : 2;
      if (need > 1) continue;
      m = (int)(acos(need) / (2 * 3.14159265358979323846 / ne)) + 1;
      if (m > ne / 2) m = ne / 2;
    }
    for (int step = -m; step <= m; step++) {
      int i = step < 0 ? step + ne : step;
      if (step == m && 2 * m == ne) break; /* the element opposite, once */
      /* u = -sin(phi) x_w - cos(phi) z_p (§2); x_w is horizontal. */
      const double sp = t->sphi[i], cp = t->cphi[i];
      const double uz = -cp * f->zp[2];
      const double ux = -sp * f->x[0] - cp * f->zp[0], uy = -sp * f->x[1] - cp * f->zp[1];
      double s0 = 0;
      if (!reference) {
        /* The segment's lowest point is its tip when it points down, its
         * start otherwise; above z_b it cannot meet the ground. */
        double lowest = uz < 0 ? cj[2] + r * uz : cj[2];
        if (lowest > zb) continue;
        if (cj[2] > zb) s0 = (cj[2] - zb) / -uz; /* uz < 0 here */
        if (s0 > r) s0 = r;
      }
      const double u[3] = {ux, uy, uz};
      double s = 0;
      skog_terrain_point hit;
      t->searched++;
      int found = search(terrain, how, cj, u, s0, r, &s, &hit);
      if (found < 0) return found;
      if (found == 0) continue;
      double d = r - s;
      if (!(d > 0)) continue;
      double q[3] = {cj[0] + s * ux, cj[1] + s * uy, cj[2] + s * uz};
      if (!is_grid ? terrain->kind == SK_TERRAIN_CALLBACK && off_grid(terrain, q[0], q[1])
                   : !inside && off_grid(terrain, q[0], q[1])) {
        *flags |= SKOG_TYRE_OUTSIDE;
        if (off_grid_no_contact) continue;
      }
      sk_contact *c = &t->contact[t->ncontact];
      c->disc = j;
      c->index = i;
      c->g = c->d = d;
      c->q[0] = q[0], c->q[1] = q[1], c->q[2] = q[2];
      c->u[0] = ux, c->u[1] = uy, c->u[2] = uz;
      c->n[0] = -hit.dzdx, c->n[1] = -hit.dzdy, c->n[2] = 1;
      normalize3(c->n);
      c->mu = hit.mu;
      /* Obstacles sit on the grid: a hit above the grid's own ground there
       * is an obstacle's (only the library's raycast sees them). */
      c->obstacle = 0;
      if (how == SEARCH_RAYCAST && terrain->obstacle_count > 0) {
        skog_terrain_point below;
        int src = sk_ground_sample(terrain, q[0], q[1], &below);
        if ((src == SKOG_OK || src == SKOG_EOUTSIDE) && q[2] > below.z + 1e-9) c->obstacle = 1;
      }
      c->soil = 0;
      c->z = c->p = 0;
      c->F = c->N = 0;
      c->f[0] = c->f[1] = c->f[2] = 0;
      t->defl[j * ne + i] = d;
      t->contact_of[j * ne + i] = t->ncontact++;
      dr->count++;
    }
    /* A callback terrain: the disc's lowest free tip tells whether the
     * tyre is over the ground's defined area. */
    if (terrain->kind == SK_TERRAIN_CALLBACK && !(*flags & SKOG_TYRE_OUTSIDE)) {
      double lowest[3];
      for (int k = 0; k < 3; k++) lowest[k] = cj[k] - r * f->zp[k];
      if (off_grid(terrain, lowest[0], lowest[1])) *flags |= SKOG_TYRE_OUTSIDE;
    }
  }
  return SKOG_OK;
}
