/* Bounded, constrained pattern search: the method of `study: optimize`
 * (src/study/optimize*.c).
 *
 * Problem: minimize f(x) over the box, subject to g_k(x) <= 0.  The
 * evaluator (bounds.h) returns [f, g_1, ..., g_K] per point.
 *
 * Why derivative-free (a generalized pattern search, coordinate poll):
 *   - the design quantities are only piecewise smooth: a pull-in voltage is
 *     located by a bracket of the continuation, a blocked force needs a
 *     converged level, and a point past pull-in has no value at all; a
 *     finite-difference gradient across such points is noise, a poll just
 *     loses one candidate;
 *   - the bounds are exact: the poll works in the unit coordinates of the
 *     box (bounds.h) and clips to it, so an optimum on a bound (the usual
 *     case in design: the thinnest wall allowed) is reached exactly, where a
 *     transformed gradient method only approaches it;
 *   - the 2n poll points of an iteration are independent evaluations: one
 *     batch for the parallel points engine.
 * Constraints: a feasible point beats any infeasible one; two infeasible
 * points compare by their total violation sum max(0, g_k); two feasible
 * ones by f.  So an infeasible start first walks to feasibility, and the
 * search never accepts a point that breaks a constraint once it has a
 * feasible one (the extreme barrier).  A point where the model fails is
 * worse than every evaluated one.
 *
 * Iteration: poll x -/+ delta e_j (unit coordinates, clipped); move to the
 * best poll point if it beats x (and double delta, at most the initial
 * step), else halve delta.  It stops when delta < tolerance (the optimum is
 * then known to that fraction of each box: the poll around it at that size
 * found nothing better), or at the evaluation limit.  Like every coordinate
 * search it can stop short where an active constraint runs obliquely to the
 * coordinates; the result says which constraints are active.  Private to
 * the library. */
#ifndef HFDEA_INVERSE_PATTERN_H
#define HFDEA_INVERSE_PATTERN_H

#include "inverse/bounds.h"

typedef struct hfdea_pattern_options {
  double initial_step;  /* delta at the start, in unit coordinates (0, 1]     */
  double tolerance;     /* stop when delta < this                             */
  int max_evaluations;
} hfdea_pattern_options;

/* 0.25, 1e-6, 2000. */
hfdea_pattern_options hfdea_pattern_defaults(void);

typedef enum hfdea_pattern_reason {
  HFDEA_PATTERN_CONVERGED = 0, /* delta < tolerance                    */
  HFDEA_PATTERN_MAX_EVALUATIONS
} hfdea_pattern_reason;

const char *hfdea_pattern_reason_name(hfdea_pattern_reason r);

/* The search (owned arrays: hfdea_pattern_result_free). */
typedef struct hfdea_pattern_result {
  int n, m;
  double x[HFDEA_INVERSE_MAX_PARAMETERS]; /* the best point (SI)                   */
  double *out;                            /* its m outputs [f, g...]                */
  double violation;                       /* its sum max(0, g_k); 0: feasible       */
  hfdea_pattern_reason reason;
  double step;                            /* delta at the end (unit coordinates)    */
  int iterations, evaluations;
  int n_path;                             /* accepted points, the start included    */
  double *path_x;                         /* n_path x n                             */
  double *path_out;                       /* n_path x m                             */
  int *path_evaluations;                  /* evaluations done when each was accepted */
} hfdea_pattern_result;

/* Search.
 *   p    in   the problem (m = 1 + constraints outputs of n parameters)
 *   x0   in   the start, inside the boxes (a bound is allowed)
 *   opt  in   options (NULL: defaults)
 *   res  out  the result (hfdea_pattern_result_free, also on error)
 * Returns HFDEA_OK, HFDEA_ERR_SOLVER when the model fails at the start, the
 * evaluator's error, or HFDEA_ERR_MEMORY. */
int hfdea_pattern_search(const hfdea_inverse_problem *p, const double *x0,
                         const hfdea_pattern_options *opt, hfdea_pattern_result *res);

void hfdea_pattern_result_free(hfdea_pattern_result *res);

/* Total violation sum max(0, g_k) of outputs [f, g_1..g_{m-1}]. */
double hfdea_pattern_violation(int m, const double *out);

#endif /* HFDEA_INVERSE_PATTERN_H */
