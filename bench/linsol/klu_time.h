/* KLU timed as the static solver runs it (analysis, first factorization, a
 * refactorization on the kept pivots, one solve), for the benches that
 * weigh other solvers against it (bench_linsol, bench_mg), and the
 * scenario both start from. */
#ifndef HFDEA_BENCH_KLU_TIME_H
#define HFDEA_BENCH_KLU_TIME_H

#include "hfdea/scenario.h"

/* A matrix in 32-bit CSC (KLU's and UMFPACK's di interfaces). */
typedef struct bench_csc {
  int n, *p, *i;
  double *x;
} bench_csc;

/* Seconds of each phase (the fastest of the repeats), KLU's fill
 * nnz(L+U) and the solve's residual max|A x - b| / max|b|. */
typedef struct bench_timing {
  double analyze, factor, refactor, solve, residual;
  long fill;
} bench_timing;

/* *best = t if t is faster (or *best is unset, <= 0). */
void bench_keep_min(double *best, double t);

/* max |A x - b| / max |b|. */
double bench_residual(const bench_csc *A, const double *x, const double *b);

/* KLU on A with its AMD ordering (perm NULL) or the given one.
 *   A, b    in   the matrix and a right-hand side
 *   perm    in   NULL or n: the fill-reducing order
 *   repeat  in   calls of each phase (>= 1)
 *   t       out  the times, fill and residual */
void bench_klu_run(const bench_csc *A, const double *b, const int *perm, int repeat,
                   bench_timing *t);

/* Load the bench's scenario file; on an error print the diagnostics.
 *   path  in   the YAML file
 *   out   out  the scenario (hfdea_scenario_free)
 * Returns HFDEA_OK or the loader's error. */
int bench_load_scenario(const char *path, hfdea_scenario **out);

#endif
