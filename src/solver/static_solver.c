/* The static solver (static_solver.h says what it does): KINSOL and KLU set
 * up once per model, the Newton on kept factors (Newton–Krylov for the
 * static study, modified Newton for polished starts), the exact retry that
 * decides where no equilibrium is found, and the polish. */
#include "solver/static_solver.h"

#include <kinsol/kinsol.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "solver/klu_linsol.h"
#include "solver/static_krylov.h"
#include "solver/sundials_call.h"

/* Convergence: max-norm of the (non-dimensional) residual, and the scaled
 * step below which Newton has stalled at round-off. */
#define STATIC_FNORM_TOL 1e-10
/* Exact Newton's last, quadratic step used to land far below
 * STATIC_FNORM_TOL, and a transient started from the static state (or
 * compared with it, to IDA's tightest tolerances) relies on that.  So after
 * the modified Newton has met the tolerance, one exact Newton step (fresh
 * Jacobian and factors) and, on those factors, further corrections while
 * they still reduce the residual, down to this. */
#define STATIC_FNORM_POLISH 1e-16
enum { STATIC_MAX_POLISH = 4 };
#define STATIC_STEP_TOL 1e-14
#define STATIC_STALL_ACCEPT 1e-8
#define STATIC_MAX_STEP 1e12
enum { STATIC_MAX_NEWTON = 60 };
/* Modified Newton: the Jacobian and its KLU factors are reused for up to this
 * many iterations, also from one KINSol call (continuation level) to the
 * next.  KINSOL's residual monitoring and its retry on a failed line search
 * with a stale Jacobian bring in a fresh one whenever convergence slows, and
 * the stopping test is the same residual tolerance: the solution is the same
 * to that tolerance, for a fraction of the factorizations. */
enum { STATIC_MAX_SETUP_CALLS = 10 };

/* Newton–Krylov on the kept factors (see kept_factors_solve): the Newton
 * step limit before KINSOL takes over, the growth of the residual over the
 * best so far that counts as divergence, and the Krylov space of a step. */
enum { KEPT_FACTORS_MAX_ITERATIONS = 20 };
#define KEPT_FACTORS_DIVERGENCE 10.0
enum { KRYLOV_MAX_DIM = 20 };
/* A step's GMRES stops where its linear residual is this fraction of the
 * tolerance over the residual (then the step's nonlinear residual meets the
 * tolerance, the linear part being the larger near the solution), and never
 * asks for more than this reduction: the directional differences' own error
 * (~√ε relative) leaves no more to gain in one step. */
#define KRYLOV_TOL_MARGIN 0.3
#define KRYLOV_MIN_RATIO 1e-6
/* A step whose full Krylov space still leaves this fraction of the residual
 * has factors too far from the current Jacobian to precondition it: it
 * refactors there (once per solve) and is redone. */
#define KRYLOV_REFRESH_RATIO 1e-1
/* The modified Newton's (modified_newton_solve) limit on its iterations
 * with stale factors: a contraction slower than reaching the tolerance in
 * this many iterations refactors, for a Jacobian and its refactorization
 * cost about ten iterations on every mesh measured (bench/README.md). */
enum { MODIFIED_NEWTON_STALE_ITERATIONS = 8 };
/* A solve that needed more Krylov iterations than this leaves fresh
 * factors (Jacobian at its solution) for the solves after it, which start
 * near there.  A Jacobian and its refactorization cost about twenty Krylov
 * iterations at 7e4 unknowns and ten at 5e3 (bench/README.md). */
enum { KEPT_FACTORS_STALE_ITERATIONS = 12 };

struct hfdea_static_solver {
  hfdea_model *model;
  SUNContext ctx;
  void *kin;
  N_Vector x, scale;
  SUNMatrix J;
  SUNLinearSolver LS;
  N_Vector r, dx;    /* work of the final corrections */
  hfdea_nk *nk;      /* Newton–Krylov workspace of kept_factors_solve */
  int have_factors;  /* a solve succeeded: KLU holds factors to start from */
  int polish_on;     /* finish each converged solve by polish() */
  hfdea_static_stats stats;
};

static int kin_residual(N_Vector x, N_Vector r, void *user) {
  hfdea_static_solver *s = user;
  const double t0 = hfdea_wall_clock();
  int rc = s->model->ops->residual(s->model, N_VGetArrayPointer(x), N_VGetArrayPointer(r));
  s->stats.residual_seconds += hfdea_wall_clock() - t0;
  s->stats.residual_evals++;
  if (rc > 0) return 1;  /* inverted element: KINSOL backtracks */
  return rc < 0 ? -1 : 0;
}

static int kin_jacobian(N_Vector x, N_Vector r, SUNMatrix J, void *user, N_Vector t1,
                        N_Vector t2) {
  (void)r; (void)t1; (void)t2;
  hfdea_static_solver *s = user;
  const double t0 = hfdea_wall_clock();
  int rc = s->model->ops->jacobian(s->model, N_VGetArrayPointer(x), SUNSparseMatrix_IndexPointers(J),
                                   SUNSparseMatrix_IndexValues(J), SUNSparseMatrix_Data(J));
  s->stats.jacobian_seconds += hfdea_wall_clock() - t0;
  s->stats.jacobian_evals++;
  if (rc > 0) return 1;
  return rc < 0 ? -1 : 0;
}

/* KINSOL's own messages are folded into hfdea's error trace instead of stderr. */
static void kin_error_handler(int code, const char *module, const char *function, char *msg,
                              void *user) {
  (void)code; (void)module; (void)function; (void)msg; (void)user;
}

/* A KINSOL setup call, checked and named (sundials_call.h). */
#define KIN_CALL(call) HFDEA_SUN_CALL(call, KIN_SUCCESS, KIN_MEM_FAIL)

/* The SUNDIALS objects of s for model m, each call checked by name. */
static int solver_setup(hfdea_static_solver *s, const hfdea_model *m) {
  HFDEA_SUN_CALL(SUNContext_Create(NULL, &s->ctx), 0, -1); /* -1: its allocation failed */
  HFDEA_SUN_NEW(s->x, N_VNew_Serial(m->n, s->ctx));
  HFDEA_SUN_NEW(s->scale, N_VNew_Serial(m->n, s->ctx));
  HFDEA_SUN_NEW(s->r, N_VNew_Serial(m->n, s->ctx));
  HFDEA_SUN_NEW(s->dx, N_VNew_Serial(m->n, s->ctx));
  HFDEA_SUN_NEW(s->J, SUNSparseMatrix(m->n, m->n, m->nnz, CSC_MAT, s->ctx));
  /* hfdea's KLU solver (AMD + BTF) keeps the ordering and the pivots across
   * KINSol calls: one analysis for all continuation levels. */
  HFDEA_CALL(hfdea_klu_linsol_create(s->ctx, &s->LS));
  HFDEA_CALL(hfdea_nk_create(s->x, KRYLOV_MAX_DIM, &s->nk));
  HFDEA_SUN_NEW(s->kin, KINCreate(s->ctx));
  KIN_CALL(KINInit(s->kin, kin_residual, s->x));
  KIN_CALL(KINSetUserData(s->kin, s));
  KIN_CALL(KINSetLinearSolver(s->kin, s->LS, s->J));
  KIN_CALL(KINSetJacFn(s->kin, kin_jacobian));
  KIN_CALL(KINSetMaxSetupCalls(s->kin, STATIC_MAX_SETUP_CALLS));
  KIN_CALL(KINSetFuncNormTol(s->kin, STATIC_FNORM_TOL));
  KIN_CALL(KINSetScaledStepTol(s->kin, STATIC_STEP_TOL));
  KIN_CALL(KINSetNumMaxIters(s->kin, STATIC_MAX_NEWTON));
  /* The line search, not a step cap, keeps Newton honest; KINSOL's default
   * cap (1000 x |u0|) is too small when starting from the reference state. */
  KIN_CALL(KINSetMaxNewtonStep(s->kin, STATIC_MAX_STEP));
  KIN_CALL(KINSetErrHandlerFn(s->kin, kin_error_handler, NULL));
  return HFDEA_OK;
}

int hfdea_static_solver_create(hfdea_model *m, hfdea_static_solver **out) {
  *out = NULL;
  hfdea_static_solver *s = calloc(1, sizeof *s);
  if (!s) HFDEA_ERROR(HFDEA_ERR_MEMORY, "static solver");
  s->model = m;
  const int rc = solver_setup(s, m);
  if (rc != HFDEA_OK) {
    hfdea_static_solver_free(&s);
    return HFDEA_RECORD(rc, "setting up KINSOL/KLU for %lld unknowns", (long long)m->n);
  }
  double *sc = N_VGetArrayPointer(s->scale);
  for (hfdea_index i = 0; i < m->n; i++) sc[i] = 1.0 / m->unknown_scale[i];
  s->polish_on = 1;
  *out = s;
  return HFDEA_OK;
}

static const char *kin_flag_text(int flag) {
  switch (flag) {
    case KIN_LINESEARCH_NONCONV: return "the line search could not reduce the residual";
    case KIN_MAXITER_REACHED: return "the Newton iteration limit was reached";
    case KIN_MXNEWT_5X_EXCEEDED: return "five steps in a row were too large";
    case KIN_LINESEARCH_BCFAIL: return "the line search failed its beta condition";
    case KIN_LINSOLV_NO_RECOVERY: return "the Jacobian was singular";
    case KIN_LSETUP_FAIL: return "the KLU factorization failed (singular Jacobian)";
    case KIN_LSOLVE_FAIL: return "the KLU solve failed";
    case KIN_SYSFUNC_FAIL: return "the residual failed";
    case KIN_FIRST_SYSFUNC_ERR: return "the residual of the initial guess failed (inverted element)";
    case KIN_REPTD_SYSFUNC_ERR: return "repeated inverted elements";
    default: return "KINSOL failed";
  }
}

/* One KINSol call from x; 1 if converged.  *flag, *iters, *fnorm: KINSOL's. */
static int kinsol_from(hfdea_static_solver *s, const double *x, int *flag, long *iters,
                       double *fnorm) {
  memcpy(N_VGetArrayPointer(s->x), x, sizeof(double) * (size_t)s->model->n);
  const double t0 = hfdea_wall_clock();
  *flag = KINSol(s->kin, s->x, KIN_LINESEARCH, s->scale, s->scale);
  s->stats.solve_seconds += hfdea_wall_clock() - t0;
  *iters = 0;
  KINGetNumNonlinSolvIters(s->kin, iters);
  s->stats.newton_iterations += *iters;
  s->stats.newton_iterations_total += *iters;
  *fnorm = 0.0;
  KINGetFuncNorm(s->kin, fnorm);
  s->stats.final_residual = *fnorm;
  /* A stalled Newton (step below tolerance, or a line search that cannot
   * improve on a residual already at round-off) has converged if the residual
   * meets the tolerance; KINSOL tests its initial guess 100x tighter. */
  return *flag == KIN_SUCCESS || *flag == KIN_INITIAL_GUESS_OK || *fnorm <= STATIC_FNORM_TOL ||
         (*flag == KIN_STEP_LT_STPTOL && *fnorm < STATIC_STALL_ACCEPT);
}

/* Scaled max-norm of the residual at s->x into s->r; < 0 if it failed. */
static double scaled_residual(hfdea_static_solver *s) {
  if (kin_residual(s->x, s->r, s) != 0) return -1.0;
  N_VProd(s->r, s->scale, s->dx);
  return N_VMaxNorm(s->dx);
}

/* Corrections x -= J⁻¹ r(x) on the factors KLU holds, while they reduce the
 * residual, down to STATIC_FNORM_POLISH; a correction that does not help is
 * undone.  *fnorm in/out: the scaled residual at s->x. */
static void polish(hfdea_static_solver *s, double *fnorm) {
  if (*fnorm <= STATIC_FNORM_POLISH) return;
  /* the exact step: Jacobian at the solution, refactorization */
  if (kin_jacobian(s->x, s->r, s->J, s, NULL, NULL) != 0 ||
      SUNLinSolSetup(s->LS, s->J) != SUNLS_SUCCESS)
    return;
  for (int k = 0; k < STATIC_MAX_POLISH && *fnorm > STATIC_FNORM_POLISH; k++) {
    if (scaled_residual(s) < 0.0) return;
    if (SUNLinSolSolve(s->LS, s->J, s->dx, s->r, 0.0) != SUNLS_SUCCESS) return;
    N_VLinearSum(1.0, s->x, -1.0, s->dx, s->x);
    const double f = scaled_residual(s);
    if (!(f >= 0.0) || !(f < *fnorm)) {
      N_VLinearSum(1.0, s->x, 1.0, s->dx, s->x); /* no better: undo */
      return;
    }
    *fnorm = f;
    s->stats.polish_steps++;
  }
}

/* The Newton–Krylov step's residual and preconditioner (static_krylov.h). */
static int nk_residual(void *user, N_Vector x, N_Vector r) { return kin_residual(x, r, user); }

static int nk_precondition(void *user, N_Vector v, N_Vector z) {
  hfdea_static_solver *s = user;
  return SUNLinSolSolve(s->LS, s->J, z, v, 0.0) == SUNLS_SUCCESS ? 0 : -1;
}

/* Fresh factors: the Jacobian at s->x, refactored; 1 if done. */
static int refresh_factors(hfdea_static_solver *s) {
  return kin_jacobian(s->x, s->r, s->J, s, NULL, NULL) == 0 &&
         SUNLinSolSetup(s->LS, s->J) == SUNLS_SUCCESS;
}

/* Modified Newton on the factors KLU holds, for the solves that are
 * polished (a transient's or a small-signal study's start): x -= J⁻¹ r(x)
 * with the Jacobian of an earlier state.  Those studies keep this path, not
 * kept_factors_solve's Newton–Krylov, because their start state's last bits
 * come from it: the transient's classification of a collapse (the stability
 * test where IDA stalls, tests/robustness/test_failures.c) changed with a
 * 1e-14 change of that state (bench/README.md, issue 16, fourth round).
 * From a predicted start its linear contraction needs 2-5 iterations to
 * the tolerance, each a residual and a triangular solve, where a fresh
 * Jacobian costs a refactorization (about ten such iterations).  Anderson mixing of the steps was tried: depths 2, 4
 * and 6 gave the counts of none (fiber I's staircase), the stale Jacobian's
 * error being broadband.  No line search: from a predicted start it is not
 * needed, and any trouble (an inverted element, a growing residual, the
 * iteration limit) returns 0 with s->x undefined, and the caller starts over
 * with KINSOL.  1 if the residual met the tolerance; *fnorm, *iters: the
 * final residual and the iterations. */
static int modified_newton_solve(hfdea_static_solver *s, const double *x_start,
                                 double *fnorm, long *iters) {
  const hfdea_index n = s->model->n;
  memcpy(N_VGetArrayPointer(s->x), x_start, sizeof(double) * (size_t)n);
  double best = INFINITY, prev = INFINITY;
  int refreshed = 0;
  for (*iters = 0; *iters <= KEPT_FACTORS_MAX_ITERATIONS; (*iters)++) {
    const double fn = scaled_residual(s); /* r in s->r */
    if (!(fn >= 0.0)) return 0;
    const int diverging = fn > KEPT_FACTORS_DIVERGENCE * best;
    if (diverging && refreshed) return 0;
    *fnorm = fn;
    if (fn <= STATIC_FNORM_TOL) return 1;
    best = fmin(best, fn);
    if (*iters == KEPT_FACTORS_MAX_ITERATIONS) return 0;
    /* a growing residual, or a contraction too slow to reach the tolerance
     * in a fresh Jacobian's worth of iterations (factors of another state
     * or another control, a poor start): refactor here, once, and go on */
    const double rho = fn / prev;
    const int slow = *iters >= 2 && (!(rho < 1.0) || log(STATIC_FNORM_TOL / fn) / log(rho) >
                                                         MODIFIED_NEWTON_STALE_ITERATIONS);
    if (!refreshed && (diverging || slow)) {
      refreshed = 1;
      if (!refresh_factors(s) || scaled_residual(s) < 0.0) return 0;
      s->stats.kept_factor_refreshes++;
    }
    prev = fn;
    if (SUNLinSolSolve(s->LS, s->J, s->dx, s->r, 0.0) != SUNLS_SUCCESS) return 0;
    N_VLinearSum(1.0, s->x, -1.0, s->dx, s->x);
  }
  return 0;
}

/* Newton on the factors KLU holds, each step by GMRES preconditioned by
 * them (static_krylov.h): from a predicted start one or two steps of a few
 * Krylov iterations each reach the tolerance, where the modified Newton's
 * linear contraction took 3-6 iterations and a fresh Jacobian per level or
 * two (bench/README.md).  No line search: from a predicted start it is not
 * needed, and any trouble (an inverted element, a growing residual, the
 * iteration limit) returns 0 with s->x undefined, and the caller starts over
 * with KINSOL.  1 if the residual met the tolerance; *fnorm, *iters: the
 * final residual and the Newton steps. */
static int kept_factors_solve(hfdea_static_solver *s, const double *x_start, double *fnorm,
                              long *iters) {
  const hfdea_nk_ops ops = {.user = s, .residual = nk_residual, .precondition = nk_precondition};
  memcpy(N_VGetArrayPointer(s->x), x_start, sizeof(double) * (size_t)s->model->n);
  double best = INFINITY;
  int refreshed = 0;
  for (*iters = 0; *iters <= KEPT_FACTORS_MAX_ITERATIONS; (*iters)++) {
    const double fn = scaled_residual(s); /* r in s->r */
    if (!(fn >= 0.0) || fn > KEPT_FACTORS_DIVERGENCE * best) return 0;
    *fnorm = fn;
    if (fn <= STATIC_FNORM_TOL) return 1;
    best = fmin(best, fn);
    if (*iters == KEPT_FACTORS_MAX_ITERATIONS) return 0;
    const double target = fmax(KRYLOV_MIN_RATIO, KRYLOV_TOL_MARGIN * STATIC_FNORM_TOL / fn);
    for (;;) {
      int its;
      double ratio;
      const int rc = hfdea_nk_step(s->nk, &ops, s->x, s->r, s->scale, target, s->dx, &its, &ratio);
      s->stats.krylov_iterations += its;
      if (rc != 0) return 0;
      if (ratio <= KRYLOV_REFRESH_RATIO || refreshed) break;
      /* factors of another state or another control: refactor here, once */
      refreshed = 1;
      if (!refresh_factors(s)) return 0;
      s->stats.kept_factor_refreshes++;
    }
    N_VLinearSum(1.0, s->x, 1.0, s->dx, s->x);
  }
  return 0;
}

int hfdea_static_solver_solve(hfdea_static_solver *s, double *x) {
  int flag;
  long iters;
  double fnorm;
  s->stats.newton_iterations = 0;
  int converged = 0;
  flag = KIN_SUCCESS;
  if (!s->have_factors) {
    /* the first solve: factors of the Jacobian at the start */
    const double t0 = hfdea_wall_clock();
    memcpy(N_VGetArrayPointer(s->x), x, sizeof(double) * (size_t)s->model->n);
    if (kin_jacobian(s->x, s->r, s->J, s, NULL, NULL) == 0 &&
        SUNLinSolSetup(s->LS, s->J) == SUNLS_SUCCESS)
      s->have_factors = 1;
    s->stats.solve_seconds += hfdea_wall_clock() - t0;
  }
  if (s->have_factors) {
    const double t0 = hfdea_wall_clock();
    const long krylov0 = s->stats.krylov_iterations;
    converged = s->polish_on ? modified_newton_solve(s, x, &fnorm, &iters)
                             : kept_factors_solve(s, x, &fnorm, &iters);
    s->stats.solve_seconds += hfdea_wall_clock() - t0;
    s->stats.newton_iterations += iters;
    s->stats.newton_iterations_total += iters;
    s->stats.kept_factor_iterations += iters;
    s->stats.final_residual = fnorm;
    if (converged && s->stats.krylov_iterations - krylov0 > KEPT_FACTORS_STALE_ITERATIONS &&
        !s->polish_on) {
      const double t1 = hfdea_wall_clock();
      refresh_factors(s);
      s->stats.solve_seconds += hfdea_wall_clock() - t1;
    }
  }
  if (!converged) converged = kinsol_from(s, x, &flag, &iters, &fnorm);
  if (!converged && s->have_factors) {
    /* Where the modified Newton fails (near a limit point a stale Jacobian
     * can step into an inverted element), exact Newton from the same guess
     * decides: whether an equilibrium is found, and so the pull-in voltage,
     * is exact Newton's answer. */
    int ok = KINSetMaxSetupCalls(s->kin, 1) == KIN_SUCCESS &&
             KINSetNoInitSetup(s->kin, SUNFALSE) == KIN_SUCCESS;
    if (ok) converged = kinsol_from(s, x, &flag, &iters, &fnorm);
    KINSetMaxSetupCalls(s->kin, STATIC_MAX_SETUP_CALLS);
    KINSetNoInitSetup(s->kin, SUNTRUE);
    s->stats.exact_retries++;
  }
  if (converged && s->polish_on) {
    const double t0 = hfdea_wall_clock();
    polish(s, &fnorm);
    s->stats.solve_seconds += hfdea_wall_clock() - t0; /* part of the solve */
    s->stats.final_residual = fnorm;
  }
  if (!converged)
    HFDEA_ERROR(HFDEA_ERR_SOLVER, "static equilibrium not found: %s (KINSOL flag %d, %ld iterations, residual %.3g)",
                kin_flag_text(flag), flag, iters, fnorm);
  memcpy(x, N_VGetArrayPointer(s->x), sizeof(double) * (size_t)s->model->n);
  /* from now on KINSOL may start on the factors KLU holds */
  KINSetNoInitSetup(s->kin, SUNTRUE);
  return HFDEA_OK;
}

void hfdea_static_solver_set_polish(hfdea_static_solver *s, int on) { s->polish_on = on != 0; }

void hfdea_static_solver_stats(const hfdea_static_solver *s, hfdea_static_stats *st) {
  *st = s->stats;
  hfdea_klu_linsol_stats(s->LS, &st->klu);
}

void hfdea_static_solver_free(hfdea_static_solver **ps) {
  if (!ps || !*ps) return;
  hfdea_static_solver *s = *ps;
  if (s->kin) KINFree(&s->kin);
  if (s->LS) SUNLinSolFree(s->LS);
  if (s->J) SUNMatDestroy(s->J);
  if (s->x) N_VDestroy(s->x);
  if (s->scale) N_VDestroy(s->scale);
  if (s->r) N_VDestroy(s->r);
  if (s->dx) N_VDestroy(s->dx);
  hfdea_nk_free(&s->nk);
  if (s->ctx) SUNContext_Free(&s->ctx);
  free(s);
  *ps = NULL;
}
