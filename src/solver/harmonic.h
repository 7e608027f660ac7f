/* Complex sparse solves of a linearized DAE at one frequency:
 *   (J0 + iω J1) Y = B
 * with SuiteSparse KLU's complex routines.  The sparsity pattern never
 * changes with ω, so the symbolic analysis (ordering, block triangular form)
 * is done once, at creation, and every frequency only refactors numerically
 * with pivoting.  The previous pivots are not reused (klu_zl_refactor): the
 * matrix changes from stiffness- to inertia-dominated across a sweep, and
 * the pivots of a low frequency (where the kinematic rows' iω diagonal is
 * small) fill the factors 8x more than a fresh factorization at a higher one
 * — measured on fiber I, 2 x 20 mesh: refactoring made the sweep 10x slower. */
#ifndef HFDEA_HARMONIC_H
#define HFDEA_HARMONIC_H

#include <complex.h>

#include "model/model.h"

typedef struct hfdea_harmonic hfdea_harmonic;

typedef struct hfdea_harmonic_stats {
  long analyses;          /* symbolic analyses (klu_l_analyze): 1 for a sweep  */
  long factorizations;    /* numeric factorizations (klu_zl_factor)            */
  long solves;            /* right-hand sides solved                           */
  long n, nnz;            /* matrix size and entries                           */
  long factor_nnz;        /* entries of L + U + off-diagonal blocks (last)     */
  long blocks;            /* diagonal blocks of KLU's block triangular form    */
  double rcond;           /* KLU's cheap reciprocal condition estimate (last)  */
  double factor_seconds, solve_seconds;
} hfdea_harmonic_stats;

/* Create the solver and run the symbolic analysis of the pattern.
 *   n, colptr, rowval in   CSC pattern (copied)
 *   J0, J1            in   nnz real values each (copied): ∂F/∂y, ∂F/∂ẏ
 *   out               out  solver (hfdea_harmonic_free) */
int hfdea_harmonic_create(hfdea_index n, const hfdea_index *colptr, const hfdea_index *rowval,
                          const double *J0, const double *J1, hfdea_harmonic **out);

/* Factor J0 + iω J1 at ω (rad/s), reusing the symbolic analysis.
 * HFDEA_ERR_SOLVER when the matrix is singular (e.g. ω exactly at an
 * undamped resonance). */
int hfdea_harmonic_factor(hfdea_harmonic *h, double omega);

/* Solve (J0 + iω J1) Y = B with the last factorization, in place.
 *   b  in/out  n complex values: B on entry, Y on return */
int hfdea_harmonic_solve(hfdea_harmonic *h, double complex *b);

void hfdea_harmonic_get_stats(const hfdea_harmonic *h, hfdea_harmonic_stats *st);

/* Free `*h` (may be NULL) and set it to NULL. */
void hfdea_harmonic_free(hfdea_harmonic **h);

#endif
