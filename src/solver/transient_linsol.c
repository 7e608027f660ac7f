/* The linear solver of IDA's Newton iteration: the DAE's condensed system
 * (dae_matrix.c: the velocities and the internal variables eliminated)
 * factored by KLU, wrapped as a SUNDIALS direct solver on y; the Jacobian
 * function IDA calls to fill the condensed matrix; and the check of the
 * condensed solve against the full iteration matrix.  Here and not in the
 * DAE because only an integrator that solves Newton systems on y with
 * SUNDIALS needs this wrapping; the DAE hands out values on patterns. */
#include <ida/ida.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "solver/klu_linsol.h"
#include "solver/transient_impl.h"

/* IDA asks for a new iteration matrix when cj has moved out of its window
 * (a new step size: most of the main job's Jacobians), after a jump or a
 * restart, and when Newton failed to converge with the matrix it had.  Only
 * the last needs the model's Jacobian at the new state: IDA's modified
 * Newton iterates with a matrix from an older state as long as it
 * converges, and the static and internal Jacobians barely move while cj
 * doubles or quarters.  So a new cj at a new time recombines the pieces of
 * the last assembly at the new cj, exactly in cj (the mass, drag and
 * circuit terms and the internal variables' elimination); a call at the
 * same t and cj as the one before is Newton's retry after a failure with
 * that matrix, and assembles anew, as does the first call after a jump or
 * a restart (tr->dae->cond_kept cleared). */
int hfdea_tr_condensed_jacobian(double t, double cj, N_Vector yy, N_Vector ypv, N_Vector rr,
                                SUNMatrix Jm, void *user, N_Vector t1, N_Vector t2,
                                N_Vector t3) {
  (void)rr; (void)t1; (void)t2; (void)t3;
  hfdea_transient *tr = user;
  hfdea_dae *dae = tr->dae;
  const hfdea_csc_pattern *P = &dae->cond.pattern;
  /* SUNMatZero clears the index arrays too: restore them */
  memcpy(SUNSparseMatrix_IndexPointers(Jm), P->colptr, sizeof(hfdea_index) * (size_t)(P->n + 1));
  memcpy(SUNSparseMatrix_IndexValues(Jm), P->rowval, sizeof(hfdea_index) * (size_t)P->nnz);
  /* a Newton failure since the last matrix: IDA marks a recombined matrix
   * current and does not ask again within the step, but cuts the step and
   * asks anew; and a call at the same t and cj is a retry (IDACalcIC) */
  long ncf = 0;
  if (IDAGetNumNonlinSolvConvFails(tr->ida, &ncf) != IDA_SUCCESS) ncf = -1;
  const int retry = (t == tr->jac_t && cj == tr->jac_cj) || ncf != tr->jac_ncf;
  tr->jac_t = t;
  tr->jac_cj = cj;
  tr->jac_ncf = ncf;
  if (dae->cond_kept && !retry) {
    const double t0 = hfdea_wall_clock();
    const int rc = hfdea_dae_condensed_recombine(dae, cj, SUNSparseMatrix_Data(Jm));
    dae->jacobian_seconds += hfdea_wall_clock() - t0;
    tr->jac_recombined++;
    return rc;
  }
  return hfdea_dae_condensed_matrix(dae, t, cj, N_VGetArrayPointer(yy), N_VGetArrayPointer(ypv),
                                    SUNSparseMatrix_Data(Jm));
}

typedef struct cond_content {
  hfdea_transient *tr;          /* borrowed                                   */
  N_Vector zb, zx;              /* Nz: condensed right-hand side and solution */
  double *b_copy;               /* N: b, when IDA solves in place             */
  sunindextype last_flag;
} cond_content;

static SUNLinearSolver_Type cond_gettype(SUNLinearSolver S) {
  (void)S;
  return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID cond_getid(SUNLinearSolver S) {
  (void)S;
  return SUNLINEARSOLVER_CUSTOM;
}

static int cond_initialize(SUNLinearSolver S) {
  cond_content *c = S->content;
  return (int)(c->last_flag = SUNLinSolInitialize(c->tr->klu));
}

static int cond_setup(SUNLinearSolver S, SUNMatrix A) {
  cond_content *c = S->content;
  return (int)(c->last_flag = SUNLinSolSetup(c->tr->klu, A));
}

static int cond_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
  (void)tol;
  cond_content *c = S->content;
  const hfdea_transient *tr = c->tr;
  const double *bv = N_VGetArrayPointer(b);
  if (x == b) {
    memcpy(c->b_copy, bv, sizeof(double) * (size_t)tr->dae->N);
    bv = c->b_copy;
  }
  hfdea_dae_condense_rhs(tr->dae, bv, N_VGetArrayPointer(c->zb));
  const int flag = SUNLinSolSolve(tr->klu, A, c->zx, c->zb, 0.0);
  if (flag == SUNLS_SUCCESS)
    hfdea_dae_expand_solution(tr->dae, N_VGetArrayPointer(c->zx), bv, N_VGetArrayPointer(x));
  return (int)(c->last_flag = flag);
}

static sunindextype cond_lastflag(SUNLinearSolver S) {
  return ((cond_content *)S->content)->last_flag;
}

static int cond_free(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  cond_content *c = S->content;
  if (c) {
    if (c->zb) N_VDestroy(c->zb);
    if (c->zx) N_VDestroy(c->zx);
    free(c->b_copy);
    if (c->tr->klu) SUNLinSolFree(c->tr->klu);
    c->tr->klu = NULL;
    free(c);
    S->content = NULL;
  }
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

int hfdea_tr_condensed_solver(hfdea_transient *tr, SUNLinearSolver *out) {
  *out = NULL;
  HFDEA_CALL(hfdea_klu_linsol_create(tr->ctx, &tr->klu));
  SUNLinearSolver S = SUNLinSolNewEmpty(tr->ctx);
  cond_content *c = calloc(1, sizeof *c);
  if (S && c) {
    c->tr = tr;
    c->zb = N_VNew_Serial(tr->dae->Nz, tr->ctx);
    c->zx = N_VNew_Serial(tr->dae->Nz, tr->ctx);
    c->b_copy = malloc(sizeof(double) * (size_t)tr->dae->N);
    S->content = c;
  }
  if (!S || !c || !c->zb || !c->zx || !c->b_copy) {
    if (S && c) cond_free(S);
    else {
      free(c);
      if (S) SUNLinSolFreeEmpty(S);
      SUNLinSolFree(tr->klu);
      tr->klu = NULL;
    }
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "condensed linear solver");
  }
  S->ops->gettype = cond_gettype;
  S->ops->getid = cond_getid;
  S->ops->initialize = cond_initialize;
  S->ops->setup = cond_setup;
  S->ops->solve = cond_solve;
  S->ops->lastflag = cond_lastflag;
  S->ops->free = cond_free;
  *out = S;
  return HFDEA_OK;
}

/* max |G x - b| of the CSC matrix G (values val) for the check below. */
static double residual_max(const hfdea_index *colptr, const hfdea_index *rowval, hfdea_index n,
                           const double *val, const double *x, const double *b, double *r) {
  for (hfdea_index i = 0; i < n; i++) r[i] = -b[i];
  for (hfdea_index j = 0; j < n; j++)
    for (hfdea_index k = colptr[j]; k < colptr[j + 1]; k++) r[rowval[k]] += val[k] * x[j];
  double m = 0.0;
  for (hfdea_index i = 0; i < n; i++) m = fmax(m, fabs(r[i]));
  return m;
}

int hfdea_transient_check_condensed(hfdea_transient *tr, double t, double cj, const double *y,
                                    const double *yp, double *rel_res) {
  hfdea_dae *dae = tr->dae;
  const hfdea_index N = dae->N;
  const hfdea_index *cp, *ri;
  hfdea_index nnz;
  HFDEA_CALL(hfdea_dae_pattern(dae, &cp, &ri, &nnz));
  N_Vector Y = N_VClone(tr->y), YP = N_VClone(tr->y), B = N_VClone(tr->y), X = N_VClone(tr->y);
  double *G = malloc(sizeof(double) * (size_t)nnz), *r = malloc(sizeof(double) * (size_t)N);
  int rc = Y && YP && B && X && G && r ? HFDEA_OK : HFDEA_ERR_MEMORY;
  if (rc == HFDEA_OK) {
    memcpy(N_VGetArrayPointer(Y), y, sizeof(double) * (size_t)N);
    memcpy(N_VGetArrayPointer(YP), yp, sizeof(double) * (size_t)N);
    double *b = N_VGetArrayPointer(B);
    unsigned seed = 12345u; /* a fixed right-hand side of order 1 */
    for (hfdea_index i = 0; i < N; i++) {
      seed = seed * 1103515245u + 12345u;
      b[i] = (double)(seed >> 8) / (double)(1u << 24) - 0.5;
    }
    dae->cond_kept = 0; /* the matrix at (t, y, ẏ) itself, not a recombined one */
    if (hfdea_dae_iteration_matrix(dae, t, cj, y, yp, G) != 0 ||
        hfdea_tr_condensed_jacobian(t, cj, Y, YP, B, tr->J, tr, NULL, NULL, NULL) != 0 ||
        SUNLinSolSetup(tr->LS, tr->J) != SUNLS_SUCCESS ||
        SUNLinSolSolve(tr->LS, tr->J, X, B, 0.0) != SUNLS_SUCCESS)
      rc = HFDEA_ERR_SOLVER;
  }
  if (rc == HFDEA_OK) {
    const double *b = N_VGetArrayPointer(B);
    double bmax = 0.0;
    for (hfdea_index i = 0; i < N; i++) bmax = fmax(bmax, fabs(b[i]));
    *rel_res = residual_max(cp, ri, N, G, N_VGetArrayPointer(X), b, r) / bmax;
  }
  free(G);
  free(r);
  if (Y) N_VDestroy(Y);
  if (YP) N_VDestroy(YP);
  if (B) N_VDestroy(B);
  if (X) N_VDestroy(X);
  if (rc == HFDEA_ERR_MEMORY) HFDEA_ERROR(rc, "condensed-solver check");
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "condensed-solver check: a matrix or the solve failed");
  return HFDEA_OK;
}
