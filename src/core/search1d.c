/* Golden section and geometric bisection (search1d.h says the contracts).
 * Each keeps the evaluation order of the loops it replaced in the studies,
 * so their results are the same to the bit. */
#include "core/search1d.h"

#include <math.h>

#include "hfdea/status.h"

int hfdea_golden_max(hfdea_scalar_fn f, void *ctx, double lo, double hi, double tol,
                     int max_iter, double *x_best) {
  const double gr = 0.5 * (sqrt(5.0) - 1.0); /* 1 / golden ratio */
  double x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo), g1 = 0.0, g2 = 0.0;
  HFDEA_CALL(f(ctx, x1, &g1));
  HFDEA_CALL(f(ctx, x2, &g2));
  for (int it = 0; it < max_iter && hi - lo > tol; it++) {
    if (g1 > g2) {
      hi = x2;
      x2 = x1;
      g2 = g1;
      x1 = hi - gr * (hi - lo);
      HFDEA_CALL(f(ctx, x1, &g1));
    } else {
      lo = x1;
      x1 = x2;
      g1 = g2;
      x2 = lo + gr * (hi - lo);
      HFDEA_CALL(f(ctx, x2, &g2));
    }
  }
  *x_best = 0.5 * (lo + hi);
  return HFDEA_OK;
}

int hfdea_bisect_geometric(hfdea_scalar_fn f, void *ctx, double lo, double hi, double level,
                           double rel_tol, int max_iter, double *x) {
  double f_lo = 0.0;
  HFDEA_CALL(f(ctx, lo, &f_lo));
  const int lo_above = f_lo > level;
  for (int it = 0; it < max_iter && hi - lo > rel_tol * hi; it++) {
    const double mid = sqrt(lo * hi);
    double fm = 0.0;
    HFDEA_CALL(f(ctx, mid, &fm));
    if ((fm > level) == lo_above) lo = mid;
    else hi = mid;
  }
  *x = sqrt(lo * hi);
  return HFDEA_OK;
}
