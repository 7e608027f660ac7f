#include "solver/klu_linsol.h"

#include <klu.h>
#include <limits.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "core/clock.h"
#include "hfdea/status.h"

/* KLU ordering of klu_common.ordering: 0 = AMD on A + Aᵀ (the FEM matrices
 * are structurally symmetric). */
#define KLU_ORDERING_AMD 0

/* A refactorization on the old pivot sequence is kept while
 * min|U_ii| / max|U_ii| (klu_rcond) stays above this; below it the pivots
 * are chosen anew by a full factorization.  ε^(2/3) ≈ 3.7e-11, the bound
 * SUNDIALS' own KLU module uses for the same decision. */
#define REFACTOR_RCOND_MIN 3.7e-11

/* KLU runs on 32-bit indices (klu_*, not klu_l_*): its factors interleave
 * indices with values, so the triangular solves, which stream the factors
 * from memory, read 12 bytes per entry instead of 16, and the analysis and
 * factorization touch less memory (measured at 34 266 unknowns: solve -12 %,
 * factorization -18 %).  SUNDIALS' indices are 64-bit, so the fixed pattern
 * is kept as a 32-bit copy; matrices beyond INT_MAX entries are refused. */
typedef struct klu_content {
  klu_common common;
  klu_symbolic *symbolic;
  klu_numeric *numeric;
  sunindextype last_flag;
  int *Ap, *Ai;       /* 32-bit copy of the analyzed pattern (n + 1, nnz) */
  sunindextype n, nnz;
  hfdea_klu_stats stats;
} klu_content;

static SUNLinearSolver_Type ls_gettype(SUNLinearSolver S) {
  (void)S;
  return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID ls_getid(SUNLinearSolver S) {
  (void)S;
  return SUNLINEARSOLVER_CUSTOM;
}

/* The ordering and the factors stay valid across KINSol calls and IDAReInit:
 * the pattern is fixed, so there is nothing to initialize again. */
static int ls_initialize(SUNLinearSolver S) {
  klu_content *c = S->content;
  c->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

/* Full factorization with new pivots (after the analysis or a bad refactor). */
static int full_factor(klu_content *c, double *Ax) {
  if (c->numeric) klu_free_numeric(&c->numeric, &c->common);
  const double t0 = hfdea_wall_clock();
  c->numeric = klu_factor(c->Ap, c->Ai, Ax, c->symbolic, &c->common);
  c->stats.factor_seconds += hfdea_wall_clock() - t0;
  c->stats.factorizations++;
  if (!c->numeric) return SUNLS_LUFACT_FAIL; /* singular: the caller may recover */
  c->stats.nnz_factors = (long)(c->numeric->lnz + c->numeric->unz + c->numeric->nzoff);
  return SUNLS_SUCCESS;
}

static int same_pattern(const klu_content *c, sunindextype n, const sunindextype *Ap,
                        const sunindextype *Ai) {
  if (n != c->n || Ap[n] != c->nnz) return 0;
  for (sunindextype j = 0; j <= n; j++)
    if (Ap[j] != c->Ap[j]) return 0;
  for (sunindextype k = 0; k < Ap[n]; k++)
    if (Ai[k] != c->Ai[k]) return 0;
  return 1;
}

static int keep_pattern(klu_content *c, sunindextype n, const sunindextype *Ap,
                        const sunindextype *Ai) {
  if (n >= INT_MAX || Ap[n] > INT_MAX) return SUNLS_ILL_INPUT;
  free(c->Ap);
  free(c->Ai);
  c->Ap = malloc(sizeof *c->Ap * (size_t)(n + 1));
  c->Ai = malloc(sizeof *c->Ai * (size_t)(Ap[n] > 0 ? Ap[n] : 1));
  if (!c->Ap || !c->Ai) return SUNLS_MEM_FAIL;
  for (sunindextype j = 0; j <= n; j++) c->Ap[j] = (int)Ap[j];
  for (sunindextype k = 0; k < Ap[n]; k++) c->Ai[k] = (int)Ai[k];
  c->n = n;
  c->nnz = Ap[n];
  return SUNLS_SUCCESS;
}

static int ls_setup(SUNLinearSolver S, SUNMatrix A) {
  klu_content *c = S->content;
  if (SUNMatGetID(A) != SUNMATRIX_SPARSE || SUNSparseMatrix_SparseType(A) != CSC_MAT)
    return (int)(c->last_flag = SUNLS_ILL_INPUT);
  const sunindextype *Ap = SUNSparseMatrix_IndexPointers(A);
  const sunindextype *Ai = SUNSparseMatrix_IndexValues(A);
  double *Ax = SUNSparseMatrix_Data(A);
  const sunindextype n = SUNSparseMatrix_NP(A);
  /* The pattern is meant to be fixed; a changed one (checked at O(nnz),
   * far below a refactorization) is analyzed anew instead of miscomputed. */
  if (c->symbolic && !same_pattern(c, n, Ap, Ai)) {
    if (c->numeric) klu_free_numeric(&c->numeric, &c->common);
    klu_free_symbolic(&c->symbolic, &c->common);
  }
  if (!c->symbolic) {
    const int kept = keep_pattern(c, n, Ap, Ai);
    if (kept != SUNLS_SUCCESS) return (int)(c->last_flag = kept);
    const double t0 = hfdea_wall_clock();
    c->symbolic = klu_analyze((int)n, c->Ap, c->Ai, &c->common);
    c->stats.analyze_seconds += hfdea_wall_clock() - t0;
    c->stats.analyses++;
    if (!c->symbolic) return (int)(c->last_flag = SUNLS_PACKAGE_FAIL_UNREC);
    c->stats.n = (long)n;
    c->stats.nnz = (long)Ap[n];
  }
  if (!c->numeric) return (int)(c->last_flag = full_factor(c, Ax));
  const double t0 = hfdea_wall_clock();
  const int ok = klu_refactor(c->Ap, c->Ai, Ax, c->symbolic, c->numeric, &c->common);
  c->stats.refactor_seconds += hfdea_wall_clock() - t0;
  c->stats.refactorizations++;
  /* A zero pivot on the old sequence or a collapsed diagonal of U: choose
   * the pivots again rather than hand Newton a poor factorization. */
  if (!ok || !klu_rcond(c->symbolic, c->numeric, &c->common) ||
      c->common.rcond < REFACTOR_RCOND_MIN)
    return (int)(c->last_flag = full_factor(c, Ax));
  return (int)(c->last_flag = SUNLS_SUCCESS);
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
  (void)A; (void)tol;
  klu_content *c = S->content;
  if (!c->numeric) return (int)(c->last_flag = SUNLS_MEM_NULL);
  double *xv = N_VGetArrayPointer(x);
  if (x != b) N_VScale(1.0, b, x);
  const double t0 = hfdea_wall_clock();
  const int ok = klu_solve(c->symbolic, c->numeric, (int)c->n, 1, xv, &c->common);
  c->stats.solve_seconds += hfdea_wall_clock() - t0;
  c->stats.solves++;
  return (int)(c->last_flag = ok ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC);
}

static sunindextype ls_lastflag(SUNLinearSolver S) {
  return ((klu_content *)S->content)->last_flag;
}

/* Also the mark of hfdea's solver among SUNLinearSolvers (stats query). */
static int ls_free(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  klu_content *c = S->content;
  if (c) {
    if (c->numeric) klu_free_numeric(&c->numeric, &c->common);
    if (c->symbolic) klu_free_symbolic(&c->symbolic, &c->common);
    free(c->Ap);
    free(c->Ai);
    free(c);
    S->content = NULL;
  }
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

int hfdea_klu_linsol_create(SUNContext ctx, SUNLinearSolver *out) {
  *out = NULL;
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) HFDEA_ERROR(HFDEA_ERR_MEMORY, "KLU linear solver");
  klu_content *c = calloc(1, sizeof *c);
  if (!c) {
    SUNLinSolFreeEmpty(S);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "KLU linear solver content");
  }
  if (!klu_defaults(&c->common)) {
    free(c);
    SUNLinSolFreeEmpty(S);
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "klu_defaults failed");
  }
  c->common.ordering = KLU_ORDERING_AMD;
  S->content = c;
  S->ops->gettype = ls_gettype;
  S->ops->getid = ls_getid;
  S->ops->initialize = ls_initialize;
  S->ops->setup = ls_setup;
  S->ops->solve = ls_solve;
  S->ops->lastflag = ls_lastflag;
  S->ops->free = ls_free;
  *out = S;
  return HFDEA_OK;
}

void hfdea_klu_linsol_stats(SUNLinearSolver S, hfdea_klu_stats *st) {
  memset(st, 0, sizeof *st);
  if (S && S->ops && S->ops->free == ls_free && S->content)
    *st = ((klu_content *)S->content)->stats;
}
