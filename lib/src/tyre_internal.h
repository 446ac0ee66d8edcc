/* Private: the tyre object shared by tyre.c (create, step, accessors),
 * tyre_geometry.c (frame and element directions), tyre_search.c (the
 * deflection search), tyre_search_grid.c (the fast ray-ground search on
 * grids), tyre_force.c (radial forces), tyre_slip.c
 * (slip, relaxation, friction) and tyre_area.c (contact areas).
 * docs/model.md describes the model these files implement. */
#ifndef SK_TYRE_INTERNAL_H
#define SK_TYRE_INTERNAL_H

#include <stddef.h>

#include "skog/terrain.h"
#include "skog/tyre.h"
#include "tyre_params.h"

struct sk_soil_press;

/* The wheel in the step's frames (model.md §1). */
typedef struct {
  double c[3];     /* wheel centre */
  double a[3];     /* unit spin axis, to the left */
  double x[3];     /* x_w = normalize(a x e_z): forward, horizontal */
  double zp[3];    /* z_p = x_w x a: up in the wheel plane */
  double v[3];     /* centre velocity */
  double w[3];     /* rim angular velocity */
  double wc[3];    /* carrier angular velocity: w without its spin about a */
  double spin;     /* w . a */
} sk_wheel_frame;

/* One disc: its place and its constants (after the rescaling of §4). */
typedef struct {
  double y;         /* lateral offset y_j along a */
  double r;         /* radius r_j = r0 - crown drop */
  double area;      /* area one element in contact counts (§11): A_e, A_e/2 on shoulders */
} sk_disc;

/* An element whose ray meets the ground: a candidate of the search, and
 * after the ring solve an element in contact (the step's contact list). */
typedef struct sk_soil_law_s sk_soil_law;
typedef struct {
  int disc, index;  /* which element */
  double g;         /* the ground's bound g_i = r_j - t*_i > 0 (§3-4) */
  double d;         /* deflection d_i after the ring solve */
  double q[3];      /* contact point: where the ray meets the ground */
  double n[3];      /* unit ground normal there */
  double mu;        /* ground friction value there (not yet scaled by MU_SCALE) */
  double u[3];      /* element direction u_i */
  int obstacle;     /* the ray's first crossing is a convex obstacle (rigid) */
  int soil;         /* 1: a soil in series with the element, law below (§16) */
  double z;         /* the soil's sinkage Z = g - d along the ray; 0 on rigid ground */
  double p;         /* the ground's force p_i of (2), before damping */
  double F;         /* radial force, damping included, >= 0 */
  double N;         /* normal load F cos(gamma) */
  double f[3];      /* total force of the element on the wheel, world frame */
  struct sk_soil_law_s {
    double K;     /* Bekker modulus k_c/b + k_phi, Pa/m^n */
    double n;     /* Bekker exponent */
    double k_u;   /* unloading and reloading stiffness, Pa/m */
    double z_p;   /* plastic sinkage so far, m */
    double z_max; /* largest total sinkage so far, m */
    double p_max; /* pressure at z_max, Pa */
    double depth; /* D: the total sinkage cannot exceed it (the firm base), m */
    double area;  /* A_e, m^2 */
    /* the shear of §16 (tyre_slip.c), not the ring's concern */
    double cohesion; /* c, Pa */
    double tan_phi;  /* tan of the angle of internal friction */
    double shear_k;  /* Janosi-Hanamoto K, m */
  } law;
} sk_contact;

/* Per disc results of a step. */
typedef struct {
  int first, count;   /* its contacts: contact[first .. first+count-1], ordered by index */
  double load;        /* sum of N_i */
  double n[3];        /* unit contact normal of the disc (force-weighted) */
  double rolling_radius;
  double s, alpha;    /* slip ratio and slip angle used for the friction */
  int sliding;
} sk_disc_result;

/* The ring solve's work, counted (tyre_ring.c). */
typedef struct {
  long solves;            /* disc rings solved */
  long active_set_passes; /* passes of the active-set update */
  long newton_steps;      /* Newton steps over all passes */
  long elements;          /* elements solved, summed over the solves (a window's, or the ring's) */
} sk_ring_stats;

/* How elements are searched and rings solved: the fast path culls, uses
 * the grid search of tyre_search_grid.c and solves each disc's ring by a
 * window (tyre_ring.c); the reference path raycasts every element from its
 * disc centre with skog_terrain_raycast and solves the whole ring. Both
 * must give the same forces (test_tyre_fastpath.c). */
enum { SK_TYRE_PATH_FAST = 0, SK_TYRE_PATH_REFERENCE = 1 };

struct skog_tyre {
  struct skog_tyre_params p; /* the copy create was given */
  int nd, ne;                /* discs, elements per disc */
  double k1, k2, k, c_r;     /* per-element constants after the rescaling of §4 */
  double element_area;       /* A_e after rescaling */
  double s_sat, q_sat;       /* where the slip states stop winding up (tyre_slip.c) */
  double alpha_sat;          /* atan(q_sat): the slip angle there */
  int path;                  /* SK_TYRE_PATH_* */

  double *cphi, *sphi;       /* element i at phi_i = i 2 pi / N from straight down */
  sk_disc *disc;

  /* State carried from step to step, per disc (§9). */
  double *state_s, *state_q; /* slip ratio and tan(slip angle) states */
  /* The contact's leading edge on soil (§16, tyre_slip.c): the side the
   * tread last rolled in from (+1 forward along x_w, -1 back, 0 not yet
   * in contact) and the tread rolled since toward the other side. */
  double *state_lead, *state_back;

  /* Results of the last step (for the accessors and the next step). */
  sk_wheel_frame frame;      /* the last step's wheel */
  double *defl;              /* nd * ne: deflection, 0 when not in contact */
  int *contact_of;           /* nd * ne: index into contact[], or -1 */
  sk_contact *contact;       /* capacity nd * ne */
  int ncontact;
  sk_disc_result *dres;      /* nd */

  /* The ring (tyre_ring.c), per element (nd * ne), kept as the next
   * step's warm start. */
  double *gap;               /* g_i for the ring; -INFINITY (no ground) between steps */
  double *ring_d, *ring_p;   /* the ring's d_i (free elements too) and p_i */
  unsigned char *pinned;     /* held at the ground's bound */
  double *ring_work;         /* scratch of the solve and its window: 12 ne */
  unsigned char *ring_window_pinned; /* ne: the window's pinned flags */
  const sk_soil_law **ring_soil; /* 2 ne: the laws of one disc's elements, and of its window */
  sk_ring_stats ring_stats;  /* counts since create, for benches */
  /* A step on a soil not yet taken into it (soil_step.c): the soil (NULL:
   * none), the step's Bekker modulus, the distance it rolled, its deepest
   * sinkage and elements loading the soil, and the nodes it presses
   * (soil_internal.h). */
  struct {
    const void *soil;
    double K, rolled, deepest;
    int loaded;
    unsigned long resets; /* the soil's resets at the begin */
    struct sk_soil_press *load;
    size_t nload, load_cap;
  } soil_pending;
  int stepped;               /* a step has filled the results */
  int searched;              /* elements whose ray was searched in the last step */
};

/* --- tyre_geometry.c ----------------------------------------------------- */

/* The frame of §1 from a wheel state whose fields are finite. Returns 0 if
 * the axis is (numerically) zero. */
int sk_wheel_frame_init(sk_wheel_frame *f, const skog_wheel_state *w);

/* Direction u_i and disc centre c_j of element (j, i). */
void sk_element_dir(const skog_tyre *t, const sk_wheel_frame *f, int i, double u[3]);
void sk_disc_centre(const skog_tyre *t, const sk_wheel_frame *f, int j, double c[3]);

/* --- tyre_search.c ------------------------------------------------------ */

/* Where a disc's rays can meet the ground: its centre c_j, the half width
 * hl of the rectangle its rays project onto (centred under c_j, half
 * length r_j along x_w), and z_b, an upper bound of the ground over that
 * rectangle (sk_height_bound; +INFINITY on the reference path, which culls
 * nothing). */
typedef struct {
  double c[3];
  double hl;
  double zb;
} sk_disc_footprint;

/* Fills fp[0 .. nd-1]. */
void sk_tyre_footprints(const skog_tyre *t, const skog_terrain *terrain, const sk_wheel_frame *f,
                        sk_disc_footprint fp[]);


/* Finds every element's deflection (§3) and fills t->defl, t->contact_of,
 * t->contact (by disc; within a disc outward from straight down, element
 * 0, -1 (= N-1), 1, ... in the same order on both paths), t->ncontact and
 * the first/count of t->dres. Sets SKOG_TYRE_OUTSIDE in *flags when the tyre samples the
 * ground off the grid. Returns SKOG_OK or a negative code from a callback
 * terrain. */
int sk_tyre_search(skog_tyre *t, const skog_terrain *terrain, const sk_wheel_frame *f,
                   const sk_disc_footprint fp[], int *flags);

/* --- tyre_bottom.c ------------------------------------------------------ */

/* 1 when a disc centre is at or below the ground (the tyre has bottomed).
 * A centre above its footprint's bound is above the ground there. */
int sk_tyre_bottomed(const skog_tyre *t, const skog_terrain *terrain,
                     const sk_disc_footprint fp[]);

/* --- tyre_search_grid.c ------------------------------------------------------- */

/* The first crossing of origin + s dir (dir unit), 0 <= s <= max_s, with a
 * grid terrain's ground (no obstacles): 1 with *s_hit and the ground sample
 * there, 0 for none. The same surface and the same first crossing as
 * skog_terrain_raycast (to about 1e-12 m). */
int sk_grid_first_crossing(const skog_terrain *terrain, const double origin[3],
                           const double dir[3], double max_s, double *s_hit,
                           skog_terrain_point *hit);

/* An upper bound of the ground height (obstacles included) over the
 * rectangle centre + s h + l g, |s| <= hs, |l| <= hl (h, g horizontal unit
 * vectors, orthogonal). +INFINITY when none is known (callback terrain). */
double sk_height_bound(const skog_terrain *terrain, const double centre[2], const double h[2],
                       const double g[2], double hs, double hl);

/* --- tyre_ring.c --------------------------------------------------------- */

/* The soil law of sk_contact.law (model.md §16): sigma(Z) at the total
 * sinkage Z below the undisturbed surface is 0 for Z <= z_p, k_u (Z - z_p)
 * up to z_max (unloading and reloading), and Bekker's K Z^n beyond (virgin
 * loading); z_p = z_max - p_max / k_u. */
/* sigma(Z) in Pa, and its slope in *dsigma. */
double sk_soil_pressure(const sk_soil_law *s, double Z, double *dsigma);

/* One disc's ring problem of §4: minimise E(d) subject to the ground. */
typedef struct {
  int n;                          /* elements */
  double k1, k2, k;               /* per element, after the rescaling */
  const double *g;                /* n: the ground's bound g_i on d_i; -INFINITY: none */
  const sk_soil_law *const *soil; /* NULL, or n entries (NULL: rigid ground) */
  double tol;                     /* KKT tolerance, N per element */
  int max_passes, max_newton;     /* the solver's budget */
  /* 0: the whole ring. 1: an open chain, a window of a ring, whose two
   * ends continue into linear free tails: the neighbour missing beyond
   * each end is rho times that end (rho: the tails' decay per element). */
  int chain;
  double rho;
} sk_ring_problem;

/* Solves pb: d (n, in: warm start; out: the deflections), p (n, out: the
 * ground's force on each element, >= 0), pinned (n, in: warm start; out:
 * the elements held at their bound), work (scratch of 9 n). stats may be
 * NULL; its counts are added to. SKOG_OK, or SKOG_ENOCONV when the budget
 * runs out (d and p are then not to be used). */
int sk_ring_solve(const sk_ring_problem *pb, double *d, double *p, unsigned char *pinned,
                  double *work, sk_ring_stats *stats);

/* The solver's budget per disc and step; a ring needs a handful of each. */
#define SK_RING_MAX_PASSES 50
#define SK_RING_MAX_NEWTON 50
/* The tyre's windows: k2's share of the tails below this fraction of the
 * tolerance, so that a window's answer is the whole ring's to about
 * 1e-2 tol / k1 in d. */
#define SK_RING_WINDOW_TOL 1e-2

/* The root rho in [0, 1) of k rho^2 - (k1 + 2 k) rho + k = 0: how a
 * linear free stretch decays per element; 1 when it does not (k1 = 0). */
double sk_ring_decay(double k1, double k);

/* Solves a ring (pb->chain = 0, as sk_ring_solve) by a window round its
 * constrained elements: the window widened until k2's share of the free
 * tails beyond it is below tol_window per element, the tails then filled
 * in closed form; the whole ring when the window would be most of it.
 * The result meets the conditions of sk_ring_solve on the whole ring to
 * pb->tol, and differs from sk_ring_solve's by about tol_window / k1 in d.
 * work: scratch of 12 n; wpinned: n; wsoil: n. */
int sk_ring_solve_window(const sk_ring_problem *pb, double tol_window, double *d, double *p,
                         unsigned char *pinned, double *work, unsigned char *wpinned,
                         const sk_soil_law **wsoil, sk_ring_stats *stats);

/* INTERRADIAL_MODEL = 1: solves every disc's ring over the search's
 * candidates (their g and soil laws), keeps in the contact list only the
 * elements the ground pushes (with their d, p and z), sets defl to the
 * ring's deflections (free elements too) and contact_of. The fast path
 * solves by windows (sk_ring_solve_window), the reference path the whole
 * ring. SKOG_OK or SKOG_ENOCONV. */
int sk_ring_contacts(skog_tyre *t);

/* --- tyre_force.c ------------------------------------------------------- */

/* INTERRADIAL_MODEL = 0: p of every candidate by the first build's
 * literal (3)-(4); all candidates stay in contact. */
void sk_literal_forces(skog_tyre *t);
/* The radial damper on p, the normal loads N_i (16) and each contact's
 * force vector on the wheel. */
void sk_contact_forces(skog_tyre *t, const sk_wheel_frame *f);

/* --- tyre_slip.c -------------------------------------------------------- */

/* mu(s)/mu0 of (14), odd in s. */
double sk_mu_longitudinal(double a, double b, double s);
/* |F_y| / (mu0 N) of (29): 1 - exp(-K |alpha|). */
double sk_mu_lateral(double K, double alpha);
/* Weber's friction cake (30) per unit mu0 N: the force coefficients along
 * t_x and t_y for slip s and slip angle alpha. Returns R / (mu0 N). */
double sk_friction_cake(double a, double b, double K, double s, double alpha, double *cx,
                        double *cy);
/* The peak of mu(s)/mu0 of (14) and where it is. */
double sk_mu_longitudinal_peak(double a, double b, double *s_peak);

/* Advances the slip states of one disc by dt (§9, implicit) and returns
 * the slip and slip angle the friction uses. V: circumferential speed,
 * v, vy: the disc centre's velocity along t_x and t_y. */
void sk_slip_advance(const skog_tyre *t, double *state_s, double *state_q, double V, double v,
                     double vy, double dt, double *s_out, double *alpha_out);

/* Rolling radius, slip and friction of every disc in contact; adds the
 * friction to each contact's force. Advances the slip states. */
void sk_ring_friction(skog_tyre *t, const sk_wheel_frame *f, double dt);

/* --- tyre_area.c -------------------------------------------------------- */

/* Area of the super-ellipse |x/a|^n + |y/b|^n <= 1: 4ab G(1+1/n)^2 / G(1+2/n). */
double sk_superellipse_area(double a, double b, double n);
/* The flat-ground footprint of (37)-(39) at centre deflection delta. */
double sk_tyre_area_superellipse(const skog_tyre *t, double delta);
/* The element-count area of (40)-(42). */
double sk_tyre_area_elements(const skog_tyre *t);

/* --- tyre.c --------------------------------------------------------------- */

/* Chooses the search path (SK_TYRE_PATH_*); for tests and benches. */
void sk_tyre_set_path(skog_tyre *t, int path);

/* What a ground with state (the soil of §16) does around a step: laws
 * after the search, before the ring (fill each candidate's soil and law
 * from the state at its q); commit after the forces of a step that
 * succeeded (take the step's sinkage into the state). A non-zero return
 * fails the step with that code. */
typedef struct {
  void *user;
  int (*laws)(void *user, skog_tyre *t, const sk_wheel_frame *f);
  int (*commit)(void *user, skog_tyre *t, const sk_wheel_frame *f, double dt);
} sk_tyre_hook;

/* skog_tyre_step with a hook (NULL: none, exactly skog_tyre_step). */
int sk_tyre_step_hooked(skog_tyre *tyre, const skog_terrain *terrain, const sk_tyre_hook *hook,
                        const skog_wheel_state *wheel, double dt, skog_tyre_output *out);

#endif
