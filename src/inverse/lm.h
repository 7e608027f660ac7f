/* Bounded Levenberg-Marquardt least squares: min over x in the box of
 * sum_i r_i(x)^2, for the calibration study (src/study/calibrate*.c).
 *
 * Method.  The search runs in the unbounded coordinates z of bounds.h.  At
 * each iteration the Jacobian dr/dz is taken by forward differences: the n
 * perturbed points are one batch of the problem's evaluator, so a caller
 * can run them in parallel (a failed point is retried with the backward
 * step).  Its columns are scaled by D (their largest norm so far,
 * MINPACK's choice), which makes the damping unit-free, and the step
 *     min |r + J dz|^2 + lambda |D dz|^2
 * comes from the SVD of J D^-1 (inverse/dense.h) for any lambda, so a
 * rejected step costs one evaluation and no factorization.  lambda follows
 * Nielsen's rule (gain ratio rho: lambda *= max(1/3, 1 - (2 rho - 1)^3) on
 * success, doubled factors on failure).  A trial point where the model
 * fails counts as a rejected step.
 *
 * It stops with a stated reason (hfdea_lm_reason): the scaled gradient
 * (every column of J at most gtol from orthogonal to r), the step (|dz| <=
 * xtol (|z| + xtol)), the residual at round-off of the start, a relative
 * reduction of the sum of squares below ftol in an accepted step, the
 * iteration limit, or no acceptable step (30 rejections in a row).
 *
 * Multistart: the scenario's own values first, then quasi-random points of
 * the box (Halton, in the unit coordinates); the lowest sum of squares
 * wins.  At the result a last Jacobian is taken, converted to dr/dx (SI),
 * for the statistics (stats.h).  Private to the library. */
#ifndef HFDEA_INVERSE_LM_H
#define HFDEA_INVERSE_LM_H

#include "inverse/bounds.h"

typedef enum hfdea_lm_reason {
  HFDEA_LM_GRADIENT = 0,   /* first-order optimality                       */
  HFDEA_LM_STEP,           /* the step became negligible                   */
  HFDEA_LM_RESIDUAL,       /* sum of squares at round-off (exact data)      */
  HFDEA_LM_REDUCTION,      /* the sum of squares stopped decreasing        */
  HFDEA_LM_MAX_ITERATIONS, /* the limit was reached                         */
  HFDEA_LM_NO_PROGRESS     /* no acceptable step from here                  */
} hfdea_lm_reason;

/* Short name ("gradient") and a sentence saying what the reason means. */
const char *hfdea_lm_reason_name(hfdea_lm_reason r);
const char *hfdea_lm_reason_text(hfdea_lm_reason r);

typedef struct hfdea_lm_options {
  int max_iterations; /* Jacobians per start (>= 1)                          */
  int starts;         /* 1: the given start only; more: multistart           */
  double fd_step;     /* forward-difference step in z, relative to max(1, |z|) */
  double gtol, xtol, ftol; /* stopping tolerances (above)                     */
} hfdea_lm_options;

/* The defaults: 100 iterations, 1 start, fd_step 1e-7, gtol 1e-10, xtol
 * 1e-10, ftol 1e-14. */
hfdea_lm_options hfdea_lm_defaults(void);

/* How one start ended. */
typedef struct hfdea_lm_start {
  double x0[HFDEA_INVERSE_MAX_PARAMETERS]; /* where it started (SI)  */
  double x[HFDEA_INVERSE_MAX_PARAMETERS];  /* where it ended         */
  double cost;                             /* sum of squares there    */
  hfdea_lm_reason reason;
  int iterations;
  int failed;                              /* 1: its start could not be evaluated */
} hfdea_lm_start;

/* The fit (owned arrays: hfdea_lm_result_free). */
typedef struct hfdea_lm_result {
  int n, m;
  double x[HFDEA_INVERSE_MAX_PARAMETERS]; /* the best point (SI)              */
  double cost;                            /* its sum of squares                */
  double *r;                              /* m residuals there                 */
  double *jacobian;                       /* m x n column-major dr/dx there (SI) */
  hfdea_lm_reason reason;                 /* of the best start                 */
  int iterations;                         /* of the best start                 */
  int evaluations;                        /* model evaluations, all starts     */
  int n_path;                             /* accepted points of the best start,
                                             the start included               */
  double *path_cost;                      /* n_path sums of squares            */
  double *path_x;                         /* n_path x n values                 */
  int n_starts;
  hfdea_lm_start *starts;
} hfdea_lm_result;

/* Fit.
 *   p    in   the problem (m residuals of n parameters)
 *   x0   in   n starting values, strictly inside their boxes
 *   opt  in   options (NULL: hfdea_lm_defaults())
 *   res  out  the fit (hfdea_lm_result_free, also on error)
 * Returns HFDEA_OK; HFDEA_ERR_SOLVER when the model fails at every start
 * or the final Jacobian cannot be evaluated; the evaluator's error;
 * HFDEA_ERR_MEMORY.  A fit that stops on the iteration limit is HFDEA_OK
 * with that reason. */
int hfdea_lm_solve(const hfdea_inverse_problem *p, const double *x0,
                   const hfdea_lm_options *opt, hfdea_lm_result *res);

void hfdea_lm_result_free(hfdea_lm_result *res);

/* The k-th point (k >= 1) of the Halton sequence in base primes 2, 3, 5,
 * ... for n dimensions into t (each in (0, 1)): the multistart points. */
void hfdea_halton(int k, int n, double *t);

#endif /* HFDEA_INVERSE_LM_H */
