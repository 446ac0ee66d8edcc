/* Static equilibrium with KINSOL (rig_kinsol.h). One unknown, the
 * deflection scaled by 1 cm; one equation, (fz - load) / load. Newton with
 * a line search and a fresh difference-quotient Jacobian every iteration
 * (a 1 x 1 dense system), the deflection kept positive by a constraint. */
#include "rig_kinsol.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "tool_error.h"

#define DELTA_SCALE 0.01 /* m: the unknown is delta / 1 cm, of order one */

typedef struct {
  rig_press *press;
  double load;
  long evaluations;
  int failed;
  skog_error err;
  char kinsol_message[160];
} problem;

static int residual(N_Vector u, N_Vector f, void *user) {
  problem *pb = user;
  double delta = NV_Ith_S(u, 0) * DELTA_SCALE, fz;
  pb->evaluations++;
  if (rig_press_force(pb->press, delta, &fz, NULL, &pb->err) != SKOG_OK) {
    pb->failed = 1;
    return -1; /* unrecoverable: KINSOL stops */
  }
  NV_Ith_S(f, 0) = (fz - pb->load) / pb->load;
  return 0;
}

/* KINSOL reports to stderr unless told otherwise: keep its last word. */
static void quiet_handler(int code, const char *module, const char *function, char *msg,
                          void *user) {
  (void)code, (void)module;
  problem *pb = user;
  snprintf(pb->kinsol_message, sizeof pb->kinsol_message, "%s: %s", function, msg);
}

static int kinsol_solve(problem *pb, double guess, double *delta, rig_equilibrium_info *info,
                        skog_error *err) {
  SUNContext ctx = NULL;
  if (SUNContext_Create(NULL, &ctx) != 0) return tool_fail(err, SKOG_ENOMEM, "KINSOL: no context");
  N_Vector u = N_VNew_Serial(1, ctx), scale = N_VNew_Serial(1, ctx), cons = N_VNew_Serial(1, ctx);
  SUNMatrix J = SUNDenseMatrix(1, 1, ctx);
  SUNLinearSolver LS = u && J ? SUNLinSol_Dense(u, J, ctx) : NULL;
  void *mem = KINCreate(ctx);
  int rc = SKOG_OK;
  if (!u || !scale || !cons || !J || !LS || !mem) {
    rc = tool_fail(err, SKOG_ENOMEM, "KINSOL: out of memory");
    goto out;
  }
  NV_Ith_S(u, 0) = guess / DELTA_SCALE;
  NV_Ith_S(scale, 0) = 1.0;
  NV_Ith_S(cons, 0) = 2.0; /* > 0 */
  int flag = KINInit(mem, residual, u);
  if (flag == KIN_SUCCESS) flag = KINSetUserData(mem, pb);
  if (flag == KIN_SUCCESS) flag = KINSetErrHandlerFn(mem, quiet_handler, pb);
  if (flag == KIN_SUCCESS) flag = KINSetLinearSolver(mem, LS, J);
  if (flag == KIN_SUCCESS) flag = KINSetConstraints(mem, cons);
  if (flag == KIN_SUCCESS) flag = KINSetFuncNormTol(mem, RIG_KINSOL_FTOL);
  if (flag == KIN_SUCCESS) flag = KINSetScaledStepTol(mem, 1e-14);
  if (flag == KIN_SUCCESS) flag = KINSetNumMaxIters(mem, 60);
  if (flag == KIN_SUCCESS) flag = KINSetMaxSetupCalls(mem, 1); /* exact Newton */
  if (flag != KIN_SUCCESS) {
    rc = tool_fail(err, SKOG_EINVAL, "KINSOL set-up failed (flag %d)", flag);
    goto out;
  }
  flag = KINSol(mem, u, KIN_LINESEARCH, scale, scale);
  if (pb->failed) {
    *err = pb->err;
    rc = pb->err.code;
    goto out;
  }
  double fnorm = 0;
  long nni = 0;
  KINGetFuncNorm(mem, &fnorm);
  KINGetNumNonlinSolvIters(mem, &nni);
  info->flag = flag;
  info->iterations = nni;
  info->residual = fnorm;
  /* Converged: a success flag and the residual at the tolerance (a flag of
   * KIN_STEP_LT_STPTOL alone is Newton stalled at a step of the curve). */
  info->kinsol = flag >= 0 && fnorm <= 10 * RIG_KINSOL_FTOL;
  *delta = NV_Ith_S(u, 0) * DELTA_SCALE;
out:
  KINFree(&mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(J);
  N_VDestroy(u);
  N_VDestroy(scale);
  N_VDestroy(cons);
  SUNContext_Free(&ctx);
  return rc;
}

int rig_equilibrium(rig_press *p, double load, double *delta, rig_equilibrium_info *info,
                    skog_error *err) {
  memset(info, 0, sizeof *info);
  double lo, hi, flo = 0, fhi = 0;
  int rc = rig_press_bracket(p, load, 0.005, &lo, &hi, err);
  if (rc == SKOG_OK && lo > 0) rc = rig_press_force(p, lo, &flo, NULL, err);
  if (rc == SKOG_OK) rc = rig_press_force(p, hi, &fhi, NULL, err);
  if (rc != SKOG_OK) return rc;
  double guess = fhi > flo ? lo + (hi - lo) * (load - flo) / (fhi - flo) : hi;
  if (!(guess > 0)) guess = 0.5 * hi;

  problem pb;
  memset(&pb, 0, sizeof pb);
  pb.press = p;
  pb.load = load;
  double d = guess;
  rc = kinsol_solve(&pb, guess, &d, info, err);
  info->evaluations = pb.evaluations;
  if (rc != SKOG_OK) return rc;
  if (info->kinsol) {
    *delta = d;
    return SKOG_OK;
  }
  /* No root: the load is in a step of the curve. The equilibrium is the
   * step's deflection, which bisection finds. */
  return rig_press_bisect(p, load, 1e-10, delta, &info->gap, err);
}
