#include "solver/klu_linsol.h"

#include <klu.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "core/clock.h"
#include "hfdea/status.h"

/* KLU ordering of klu_l_common.ordering: 0 = AMD on A + Aᵀ (the FEM matrices
 * are structurally symmetric). */
#define KLU_ORDERING_AMD 0

/* A refactorization on the old pivot sequence is kept while
 * min|U_ii| / max|U_ii| (klu_l_rcond) stays above this; below it the pivots
 * are chosen anew by a full factorization.  ε^(2/3) ≈ 3.7e-11, the bound
 * SUNDIALS' own KLU module uses for the same decision. */
#define REFACTOR_RCOND_MIN 3.7e-11

/* The index arrays of a SUNSparseMatrix go to klu_l_* as they are. */
_Static_assert(sizeof(SuiteSparse_long) == sizeof(sunindextype),
               "KLU's long and SUNDIALS' index type must have one size");

typedef struct klu_content {
  klu_l_common common;
  klu_l_symbolic *symbolic;
  klu_l_numeric *numeric;
  sunindextype last_flag;
  SuiteSparse_long *pattern;    /* n + 1 column pointers, then the row indices, */
  SuiteSparse_long pattern_n;   /* of the analyzed matrix                        */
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
static int full_factor(klu_content *c, SuiteSparse_long *Ap, SuiteSparse_long *Ai, double *Ax) {
  if (c->numeric) klu_l_free_numeric(&c->numeric, &c->common);
  const double t0 = hfdea_wall_clock();
  c->numeric = klu_l_factor(Ap, Ai, Ax, c->symbolic, &c->common);
  c->stats.factor_seconds += hfdea_wall_clock() - t0;
  c->stats.factorizations++;
  if (!c->numeric) return SUNLS_LUFACT_FAIL; /* singular: the caller may recover */
  c->stats.nnz_factors = (long)(c->numeric->lnz + c->numeric->unz + c->numeric->nzoff);
  return SUNLS_SUCCESS;
}

static int same_pattern(const klu_content *c, SuiteSparse_long n, const SuiteSparse_long *Ap,
                        const SuiteSparse_long *Ai) {
  if (n != c->pattern_n || Ap[n] != c->pattern[n]) return 0;
  return memcmp(Ap, c->pattern, sizeof *Ap * (size_t)(n + 1)) == 0 &&
         memcmp(Ai, c->pattern + n + 1, sizeof *Ai * (size_t)Ap[n]) == 0;
}

static int keep_pattern(klu_content *c, SuiteSparse_long n, const SuiteSparse_long *Ap,
                        const SuiteSparse_long *Ai) {
  free(c->pattern);
  c->pattern = malloc(sizeof *Ap * (size_t)(n + 1 + Ap[n]));
  if (!c->pattern) return SUNLS_MEM_FAIL;
  memcpy(c->pattern, Ap, sizeof *Ap * (size_t)(n + 1));
  memcpy(c->pattern + n + 1, Ai, sizeof *Ai * (size_t)Ap[n]);
  c->pattern_n = n;
  return SUNLS_SUCCESS;
}

static int ls_setup(SUNLinearSolver S, SUNMatrix A) {
  klu_content *c = S->content;
  if (SUNMatGetID(A) != SUNMATRIX_SPARSE || SUNSparseMatrix_SparseType(A) != CSC_MAT)
    return (int)(c->last_flag = SUNLS_ILL_INPUT);
  /* sunindextype is int64_t and SuiteSparse_long is long on Debian's 64-bit
   * builds: the same representation, so the index arrays are passed as is. */
  SuiteSparse_long *Ap = (SuiteSparse_long *)SUNSparseMatrix_IndexPointers(A);
  SuiteSparse_long *Ai = (SuiteSparse_long *)SUNSparseMatrix_IndexValues(A);
  double *Ax = SUNSparseMatrix_Data(A);
  const SuiteSparse_long n = (SuiteSparse_long)SUNSparseMatrix_NP(A);
  /* The pattern is meant to be fixed; a changed one (checked at O(nnz),
   * far below a refactorization) is analyzed anew instead of miscomputed. */
  if (c->symbolic && !same_pattern(c, n, Ap, Ai)) {
    if (c->numeric) klu_l_free_numeric(&c->numeric, &c->common);
    klu_l_free_symbolic(&c->symbolic, &c->common);
  }
  if (!c->symbolic) {
    if (keep_pattern(c, n, Ap, Ai) != SUNLS_SUCCESS) return (int)(c->last_flag = SUNLS_MEM_FAIL);
    const double t0 = hfdea_wall_clock();
    c->symbolic = klu_l_analyze(n, Ap, Ai, &c->common);
    c->stats.analyze_seconds += hfdea_wall_clock() - t0;
    c->stats.analyses++;
    if (!c->symbolic) return (int)(c->last_flag = SUNLS_PACKAGE_FAIL_UNREC);
    c->stats.n = (long)n;
    c->stats.nnz = (long)Ap[n];
  }
  if (!c->numeric) return (int)(c->last_flag = full_factor(c, Ap, Ai, Ax));
  const double t0 = hfdea_wall_clock();
  const int ok = klu_l_refactor(Ap, Ai, Ax, c->symbolic, c->numeric, &c->common);
  c->stats.refactor_seconds += hfdea_wall_clock() - t0;
  c->stats.refactorizations++;
  /* A zero pivot on the old sequence or a collapsed diagonal of U: choose
   * the pivots again rather than hand Newton a poor factorization. */
  if (!ok || !klu_l_rcond(c->symbolic, c->numeric, &c->common) ||
      c->common.rcond < REFACTOR_RCOND_MIN)
    return (int)(c->last_flag = full_factor(c, Ap, Ai, Ax));
  return (int)(c->last_flag = SUNLS_SUCCESS);
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
  (void)A; (void)tol;
  klu_content *c = S->content;
  if (!c->numeric) return (int)(c->last_flag = SUNLS_MEM_NULL);
  double *xv = N_VGetArrayPointer(x);
  if (x != b) N_VScale(1.0, b, x);
  const double t0 = hfdea_wall_clock();
  const int ok = klu_l_solve(c->symbolic, c->numeric, c->stats.n, 1, xv, &c->common);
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
    if (c->numeric) klu_l_free_numeric(&c->numeric, &c->common);
    if (c->symbolic) klu_l_free_symbolic(&c->symbolic, &c->common);
    free(c->pattern);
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
  if (!klu_l_defaults(&c->common)) {
    free(c);
    SUNLinSolFreeEmpty(S);
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "klu_l_defaults failed");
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
