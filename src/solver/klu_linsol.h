/* A SUNDIALS direct linear solver on KLU that keeps its symbolic analysis
 * and numeric factorization for its whole life.
 *
 * SUNLinSol_KLU starts over (klu_l_analyze + klu_l_factor) at every
 * SUNLinSolInitialize, and KINSOL initializes its linear solver at every
 * KINSol call, IDA after every IDAReInit.  hfdea's matrices keep one sparsity
 * pattern for the lifetime of a solver (fixed at model setup), so the
 * ordering (AMD + BTF) is computed once, the first factorization once, and
 * every later setup is a klu_refactor on the same pivot sequence; a full
 * factorization (new pivots) is redone only when the refactorization loses
 * too much accuracy (reciprocal pivot growth below a threshold) or fails.
 *
 * Usable with KINSOL and IDA through KINSetLinearSolver / IDASetLinearSolver
 * with a CSC SUNSparseMatrix whose pattern never changes. */
#ifndef HFDEA_KLU_LINSOL_H
#define HFDEA_KLU_LINSOL_H

#include <sundials/sundials_linearsolver.h>

/* Counts and wall times of the KLU work (cumulative). */
typedef struct hfdea_klu_stats {
  long analyses;            /* klu_analyze calls (1 for a fixed pattern)          */
  long factorizations;      /* klu_factor calls   (first one + re-pivoting)          */
  long refactorizations;    /* klu_refactor calls                                   */
  long solves;              /* klu_solve calls                                      */
  double analyze_seconds, factor_seconds, refactor_seconds, solve_seconds;
  long n, nnz;              /* order and nonzeros of the matrix                      */
  long nnz_factors;         /* nnz(L) + nnz(U) + off-diagonal blocks, last factor    */
} hfdea_klu_stats;

/* Create the solver.
 *   ctx  in   SUNDIALS context (borrowed, must outlive the solver)
 *   out  out  new solver (SUNLinSolFree) */
int hfdea_klu_linsol_create(SUNContext ctx, SUNLinearSolver *out);

/* Statistics so far (all zero for a solver that is not hfdea's). */
void hfdea_klu_linsol_stats(SUNLinearSolver S, hfdea_klu_stats *st);

#endif
