/* One-sided Jacobi SVD (see dense.h).  Each sweep rotates every pair of
 * columns (p, q) so that they become orthogonal; the sweeps stop when every
 * pair is orthogonal to round-off relative to the columns' norms.  The
 * rotation is Rutishauser's stable form (tan of the half angle from the
 * smaller root). */
#include "inverse/dense.h"

#include <math.h>
#include <string.h>

#include "hfdea/status.h"

enum { SVD_MAX_SWEEPS = 80 };
#define SVD_ORTHOGONAL 1e-15 /* |a_p . a_q| <= this |a_p| |a_q|: orthogonal */

static double dot(int m, const double *x, const double *y) {
  double sum = 0.0;
  for (int i = 0; i < m; i++) sum += x[i] * y[i];
  return sum;
}

/* Rotate columns x, y (length m) by (c, s): x' = c x - s y, y' = s x + c y. */
static void rotate(int m, double *x, double *y, double c, double s) {
  for (int i = 0; i < m; i++) {
    const double xi = x[i], yi = y[i];
    x[i] = c * xi - s * yi;
    y[i] = s * xi + c * yi;
  }
}

/* One sweep over all pairs; returns the number of rotations applied. */
static int sweep(int m, int n, double *a, double *v) {
  int rotations = 0;
  for (int p = 0; p < n - 1; p++)
    for (int q = p + 1; q < n; q++) {
      double *ap = a + (size_t)p * m, *aq = a + (size_t)q * m;
      const double alpha = dot(m, ap, ap), beta = dot(m, aq, aq), gamma = dot(m, ap, aq);
      if (gamma == 0.0 || fabs(gamma) <= SVD_ORTHOGONAL * sqrt(alpha * beta)) continue;
      const double zeta = (beta - alpha) / (2.0 * gamma);
      const double t = (zeta >= 0 ? 1.0 : -1.0) / (fabs(zeta) + sqrt(1.0 + zeta * zeta));
      const double c = 1.0 / sqrt(1.0 + t * t), s = c * t;
      rotate(m, ap, aq, c, s);
      rotate(n, v + (size_t)p * n, v + (size_t)q * n, c, s);
      rotations++;
    }
  return rotations;
}

/* Sort the columns of a and v by descending norm s. */
static void sort_descending(int m, int n, double *a, double *s, double *v) {
  for (int i = 0; i < n - 1; i++) {
    int k = i;
    for (int j = i + 1; j < n; j++)
      if (s[j] > s[k]) k = j;
    if (k == i) continue;
    const double t = s[i];
    s[i] = s[k];
    s[k] = t;
    for (int r = 0; r < m; r++) {
      const double u = a[(size_t)i * m + r];
      a[(size_t)i * m + r] = a[(size_t)k * m + r];
      a[(size_t)k * m + r] = u;
    }
    for (int r = 0; r < n; r++) {
      const double u = v[(size_t)i * n + r];
      v[(size_t)i * n + r] = v[(size_t)k * n + r];
      v[(size_t)k * n + r] = u;
    }
  }
}

int hfdea_dense_svd(int m, int n, double *a, double *s, double *v) {
  if (m < 1 || n < 1) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "svd of a %d x %d matrix", m, n);
  for (size_t i = 0; i < (size_t)m * (size_t)n; i++)
    if (!isfinite(a[i])) HFDEA_ERROR(HFDEA_ERR_SOLVER, "svd: the matrix holds %g", a[i]);
  memset(v, 0, sizeof(double) * (size_t)n * (size_t)n);
  for (int j = 0; j < n; j++) v[(size_t)j * n + j] = 1.0;
  int converged = 0;
  for (int k = 0; k < SVD_MAX_SWEEPS && !converged; k++) converged = sweep(m, n, a, v) == 0;
  if (!converged)
    HFDEA_ERROR(HFDEA_ERR_SOLVER, "svd: %d Jacobi sweeps did not converge", SVD_MAX_SWEEPS);
  for (int j = 0; j < n; j++) s[j] = sqrt(dot(m, a + (size_t)j * m, a + (size_t)j * m));
  sort_descending(m, n, a, s, v);
  return HFDEA_OK;
}
