/* One-dimensional searches on a function that may fail (each evaluation is
 * a solve): the golden-section search for a maximum and the bisection for a
 * level crossing.  In core, apart from the studies that use them (the
 * resonance and bandwidth of a frequency response, the loss peak), because
 * they are numerics of their own, written and verified once. */
#ifndef HFDEA_CORE_SEARCH1D_H
#define HFDEA_CORE_SEARCH1D_H

/* y = f(x); returns HFDEA_OK or the evaluation's error (then passed on). */
typedef int (*hfdea_scalar_fn)(void *ctx, double x, double *y);

/* Golden-section search for the maximum of a unimodal f on [lo, hi]: stops
 * when the bracket is at most `tol` wide (or after max_iter steps).
 *   x_best  out  the bracket's midpoint
 * Returns HFDEA_OK or f's error. */
int hfdea_golden_max(hfdea_scalar_fn f, void *ctx, double lo, double hi, double tol,
                     int max_iter, double *x_best);

/* Bisection at the geometric midpoint, on 0 < lo < hi, for f(x) = level with
 * f(lo) - level and f(hi) - level of opposite signs: stops when hi - lo is at
 * most rel_tol hi (or after max_iter steps).
 *   x  out  the geometric midpoint of the last bracket
 * Returns HFDEA_OK or f's error. */
int hfdea_bisect_geometric(hfdea_scalar_fn f, void *ctx, double lo, double hi, double level,
                           double rel_tol, int max_iter, double *x);

#endif
