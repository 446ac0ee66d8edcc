/* The dynamic rig (rig_dynamic.h).
 *
 * The tyre step is stateful: each call advances the slip and slip-angle
 * relaxation states by dt (model.md §9). An adaptive integrator evaluates
 * its right-hand side at trial states and times that it may reject, so
 * letting it call the stateful step would advance the states along
 * rejected trials and by the wrong intervals. The rig therefore splits the
 * tyre in two:
 *
 *  - the radial part (springs, interradial coupling, damper), a pure
 *    function of the hub's position and velocity, is evaluated at every
 *    right-hand-side call by a second tyre made from the same parameters
 *    with MU_SCALE = 0: friction-free, so its relaxation states never
 *    matter. CVODE integrates the stiff vertical dynamics against it with
 *    its own error control.
 *  - the friction part, which carries the states, is advanced only at
 *    sync points t_n = n h that CVODE reaches exactly (a stop time): there
 *    the real tyre steps once with dt = h from the accepted state, and the
 *    difference between its force and the radial part's at that state is
 *    held over the next interval (a zero-order hold).
 *
 * At every sync point the force recorded is the real tyre's, whole. The
 * error is that of the hold, first order in h: the friction force (and
 * the spin moment) lags the state by up to h. skog-rig dynamic
 * --check-coupling measures it by running again with h/2. */
#include "rig_dynamic.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "tool_error.h"

typedef struct {
  const rig_dyn_config *cfg;
  const skog_terrain *ground;
  skog_tyre *radial; /* MU_SCALE = 0: a pure function of the state */
  skog_tyre *tyre;   /* the real tyre, stepped at sync points only */
  double hold_f[3], hold_my; /* the friction part, held between syncs */
  long tyre_failures;
  skog_error tyre_err;
  char cvode_message[200];
} rig;

static void wheel_at(const rig *r, double t, const double *y, skog_wheel_state *w) {
  const rig_dyn_config *c = r->cfg;
  *w = (skog_wheel_state)SKOG_WHEEL_STATE_INIT;
  w->centre[0] = c->x_from + c->speed * t;
  w->centre[2] = y[0];
  w->velocity[0] = c->speed;
  w->velocity[2] = y[1];
  w->angular_velocity[1] = c->spin_free ? y[2] : c->omega_start; /* axis +y: forward roll */
}

static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void *user) {
  rig *r = user;
  const rig_dyn_config *c = r->cfg;
  const double *y = N_VGetArrayPointer(yv);
  double *dy = N_VGetArrayPointer(ydot);
  skog_wheel_state w;
  skog_tyre_output o = SKOG_TYRE_OUTPUT_INIT;
  wheel_at(r, t, y, &w);
  int rc = skog_tyre_step(r->radial, r->ground, &w, c->sync_dt, &o);
  if (rc != SKOG_OK) {
    r->tyre_failures++;
    return 1; /* recoverable: CVODE retries with a smaller step */
  }
  double fz = o.force[2] + r->hold_f[2];
  double preload = c->load - c->mass * c->gravity;
  double susp = preload - c->k_susp * (y[0] - c->z_ref) - c->c_susp * y[1];
  dy[0] = y[1];
  dy[1] = (fz - c->mass * c->gravity + susp) / c->mass;
  if (c->spin_free) dy[2] = (o.moment[1] + r->hold_my) / c->inertia;
  return 0;
}

static void cvode_handler(int code, const char *module, const char *function, char *msg,
                          void *user) {
  (void)code, (void)module;
  rig *r = user;
  snprintf(r->cvode_message, sizeof r->cvode_message, "%s: %s", function, msg);
}

/* At a sync point: the real tyre steps once from the accepted state, the
 * radial tyre gives its part there, and the difference becomes the hold. */
static int sync_point(rig *r, double t, const double *y, rig_dyn_sample *s, skog_error *err) {
  skog_wheel_state w;
  skog_tyre_output full = SKOG_TYRE_OUTPUT_INIT, rad = SKOG_TYRE_OUTPUT_INIT;
  wheel_at(r, t, y, &w);
  int rc = skog_tyre_step(r->tyre, r->ground, &w, r->cfg->sync_dt, &full);
  if (rc == SKOG_OK) rc = skog_tyre_step(r->radial, r->ground, &w, r->cfg->sync_dt, &rad);
  if (rc != SKOG_OK)
    return tool_fail(err, rc, "tyre step failed at t = %g s, x = %g m (%s)", t, w.centre[0],
                    skog_strerror(rc));
  for (int a = 0; a < 3; a++) r->hold_f[a] = full.force[a] - rad.force[a];
  r->hold_my = full.moment[1] - rad.moment[1];
  s->t = t;
  s->x = w.centre[0];
  s->z = y[0];
  s->vz = y[1];
  s->omega = w.angular_velocity[1];
  s->fz = full.force[2];
  s->fx = full.force[0];
  s->my = full.moment[1];
  s->fz_radial = rad.force[2];
  s->slip = full.slip_ratio;
  s->deflection = full.deflection;
  s->area_elements = full.area_elements;
  s->elements = full.elements_in_contact;
  return SKOG_OK;
}

static int check_config(const rig_dyn_config *c, skog_error *err) {
  if (!(c->speed > 0 && c->speed <= 20)) return tool_fail(err, SKOG_ERANGE, "speed must be in (0, 20] m/s");
  if (!(c->mass > 0) || !(c->load > 0)) return tool_fail(err, SKOG_ERANGE, "mass and load must be > 0");
  if (c->spin_free && !(c->inertia > 0)) return tool_fail(err, SKOG_ERANGE, "inertia must be > 0");
  if (!(c->k_susp >= 0 && c->c_susp >= 0)) return tool_fail(err, SKOG_ERANGE, "suspension spring and damper must be >= 0");
  if (!(c->x_to > c->x_from)) return tool_fail(err, SKOG_ERANGE, "the run must go forward (--to > --from)");
  if (!(c->sync_dt > 0 && c->sync_dt <= 0.01)) return tool_fail(err, SKOG_ERANGE, "sync step must be in (0, 0.01] s");
  if (!(c->rtol >= 1e-12 && c->rtol <= 1e-2)) return tool_fail(err, SKOG_ERANGE, "rtol must be in [1e-12, 1e-2]");
  double steps = (c->x_to - c->x_from) / c->speed / c->sync_dt;
  if (steps > 5e7) return tool_fail(err, SKOG_ERANGE, "run too long: %.3g sync steps (at most 5e7)", steps);
  return SKOG_OK;
}

int rig_dynamic_run(const skog_tyre_params *params, const skog_terrain *ground,
                    const rig_dyn_config *cfg, rig_dyn_sample **samples, size_t *count,
                    rig_dyn_stats *stats, skog_error *err) {
  *samples = NULL;
  *count = 0;
  memset(stats, 0, sizeof *stats);
  int rc = check_config(cfg, err);
  if (rc != SKOG_OK) return rc;

  rig r;
  memset(&r, 0, sizeof r);
  r.cfg = cfg;
  r.ground = ground;
  skog_tyre_params *radial_params = NULL;
  SUNContext ctx = NULL;
  N_Vector y = NULL, atol = NULL;
  SUNMatrix A = NULL;
  SUNLinearSolver LS = NULL;
  void *mem = NULL;
  rig_dyn_sample *out = NULL;

  rc = skog_tyre_params_copy(params, &radial_params, err);
  if (rc == SKOG_OK) rc = skog_tyre_params_set(radial_params, "MU_SCALE", 0, err);
  if (rc == SKOG_OK) rc = skog_tyre_create(radial_params, &r.radial, err);
  if (rc == SKOG_OK) rc = skog_tyre_create(params, &r.tyre, err);
  if (rc != SKOG_OK) goto done;

  const int n = cfg->spin_free ? 3 : 2;
  const double T = (cfg->x_to - cfg->x_from) / cfg->speed;
  const long nsync = (long)ceil(T / cfg->sync_dt - 1e-9);
  const double h = T / (double)nsync; /* so that the last sync is the end */
  long every = cfg->out_dt > h ? lround(cfg->out_dt / h) : 1;
  if (every < 1) every = 1;
  size_t cap = (size_t)(nsync / every) + 2;
  out = malloc(cap * sizeof *out);
  if (!out) {
    rc = tool_fail(err, SKOG_ENOMEM, "out of memory for %zu samples", cap);
    goto done;
  }

  if (SUNContext_Create(NULL, &ctx) != 0) {
    rc = tool_fail(err, SKOG_ENOMEM, "CVODE: no context");
    goto done;
  }
  y = N_VNew_Serial(n, ctx);
  atol = N_VNew_Serial(n, ctx);
  A = SUNDenseMatrix(n, n, ctx);
  LS = y && A ? SUNLinSol_Dense(y, A, ctx) : NULL;
  mem = CVodeCreate(CV_BDF, ctx);
  if (!y || !atol || !A || !LS || !mem) {
    rc = tool_fail(err, SKOG_ENOMEM, "CVODE: out of memory");
    goto done;
  }
  double *yd = N_VGetArrayPointer(y), *ad = N_VGetArrayPointer(atol);
  yd[0] = cfg->z_start, yd[1] = cfg->vz_start;
  ad[0] = 1e-8, ad[1] = 1e-6; /* m, m/s: well under what a rig resolves */
  if (n == 3) yd[2] = cfg->omega_start, ad[2] = 1e-6; /* rad/s */

  /* The hold at t = 0, from the initial state. */
  size_t ns = 0;
  rc = sync_point(&r, 0, yd, &out[ns++], err);
  if (rc != SKOG_OK) goto done;
  stats->syncs = 1;

  int flag = CVodeInit(mem, rhs, 0, y);
  if (flag == CV_SUCCESS) flag = CVodeSetUserData(mem, &r);
  if (flag == CV_SUCCESS) flag = CVodeSetErrHandlerFn(mem, cvode_handler, &r);
  if (flag == CV_SUCCESS) flag = CVodeSVtolerances(mem, cfg->rtol, atol);
  if (flag == CV_SUCCESS) flag = CVodeSetLinearSolver(mem, LS, A);
  if (flag == CV_SUCCESS) flag = CVodeSetMaxNumSteps(mem, 100000); /* per sync interval */
  if (flag == CV_SUCCESS) flag = CVodeSetMaxStep(mem, h);
  if (flag != CV_SUCCESS) {
    rc = tool_fail(err, SKOG_EINVAL, "CVODE set-up failed (flag %d)", flag);
    goto done;
  }

  int shown = -1;
  for (long k = 1; k <= nsync; k++) {
    double tn = k == nsync ? T : (double)k * h, t = 0;
    CVodeSetStopTime(mem, tn);
    flag = CVode(mem, tn, y, &t, CV_NORMAL);
    if (flag < 0) {
      rc = tool_fail(err, SKOG_ERANGE, "CVODE failed at t = %.6g s (flag %d%s%s)", t, flag,
                    r.cvode_message[0] ? ": " : "", r.cvode_message);
      goto done;
    }
    rig_dyn_sample s;
    rc = sync_point(&r, tn, yd, &s, err);
    if (rc != SKOG_OK) goto done;
    stats->syncs++;
    if (k % every == 0 || k == nsync) out[ns++] = s;
    if (cfg->progress) {
      int pct = (int)(100 * k / nsync);
      if (pct != shown && pct % 2 == 0) fprintf(stderr, "\rskog-rig dynamic: %3d %%", pct), shown = pct;
    }
  }
  if (cfg->progress) fprintf(stderr, "\r%30s\r", "");
  CVodeGetNumSteps(mem, &stats->steps);
  CVodeGetNumRhsEvals(mem, &stats->rhs);
  CVodeGetNumLinRhsEvals(mem, &stats->jac_rhs);
  CVodeGetNumErrTestFails(mem, &stats->err_fails);
  CVodeGetNumNonlinSolvConvFails(mem, &stats->conv_fails);
  CVodeGetLastStep(mem, &stats->last_h);
  *samples = out;
  *count = ns;
  out = NULL;
done:
  free(out);
  CVodeFree(&mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(A);
  N_VDestroy(y);
  N_VDestroy(atol);
  if (ctx) SUNContext_Free(&ctx);
  skog_tyre_free(r.radial);
  skog_tyre_free(r.tyre);
  skog_tyre_params_free(radial_params);
  return rc;
}
