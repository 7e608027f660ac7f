/* Statistics of a least-squares fit (see stats.h), and the Student t
 * distribution they need: its CDF through the regularized incomplete beta
 * function I_x(a, b) (continued fraction, modified Lentz), its quantile by
 * bisection on the CDF. */
#include "inverse/stats.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/search1d.h"
#include "hfdea/status.h"
#include "inverse/dense.h"

enum { BETA_MAX_TERMS = 500, QUANTILE_BISECTIONS = 200 };
#define BETA_TINY 1e-300  /* Lentz's guard against a zero denominator */
#define QUANTILE_LOW 1e-12 /* the quantile's bracket starts here (p > 0.5: t > 0) */

/* The continued fraction of I_x(a, b) (converges for x < (a + 1)/(a + b + 2)). */
static double beta_fraction(double a, double b, double x) {
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (fabs(d) < BETA_TINY) d = BETA_TINY;
  d = 1.0 / d;
  double h = d;
  for (int k = 1; k <= BETA_MAX_TERMS; k++) {
    const double m2 = 2.0 * k;
    double num = k * (b - k) * x / ((a + m2 - 1.0) * (a + m2));
    for (int half = 0; half < 2; half++) {
      d = 1.0 + num * d;
      if (fabs(d) < BETA_TINY) d = BETA_TINY;
      c = 1.0 + num / c;
      if (fabs(c) < BETA_TINY) c = BETA_TINY;
      d = 1.0 / d;
      h *= d * c;
      num = -(a + k) * (a + b + k) * x / ((a + m2) * (a + m2 + 1.0));
    }
    if (fabs(d * c - 1.0) < DBL_EPSILON) break;
  }
  return h;
}

/* Regularized incomplete beta function I_x(a, b), 0 <= x <= 1. */
static double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      exp(lgamma(a + b) - lgamma(a) - lgamma(b) + a * log(x) + b * log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, 1.0 - x) / b;
}

double hfdea_student_t_cdf(double t, double dof) {
  if (isinf(dof)) return 0.5 * erfc(-t / sqrt(2.0));
  const double tail = 0.5 * incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0 ? 1.0 - tail : tail;
}

/* The CDF as a function of t for the bisection (ctx: the degrees of freedom). */
static int cdf_of(void *ctx, double t, double *y) {
  *y = hfdea_student_t_cdf(t, *(const double *)ctx);
  return HFDEA_OK;
}

double hfdea_student_t_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0)) return NAN;
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -hfdea_student_t_quantile(1.0 - p, dof);
  double lo = QUANTILE_LOW, hi = 1.0, t = NAN;
  while (hfdea_student_t_cdf(hi, dof) < p && hi < 1e300) lo = hi, hi *= 2.0;
  if (hfdea_bisect_geometric(cdf_of, &dof, lo, hi, p, DBL_EPSILON, QUANTILE_BISECTIONS, &t))
    return NAN;
  return t;
}

/* The near-singular directions of J D^-1 (s, v) into st. */
static void weak_directions(int n, const double *s, const double *v, hfdea_fit_stats *st) {
  st->n_weak = 0;
  for (int k = 0; k < n; k++) {
    const double ratio = s[0] > 0 ? s[k] / s[0] : 0.0;
    if (ratio >= HFDEA_IDENTIFIABLE_RATIO) continue;
    unsigned members = 0;
    for (int j = 0; j < n; j++)
      if (fabs(v[(size_t)k * n + j]) >= HFDEA_WEAK_COMPONENT) members |= 1u << j;
    st->weak_members[st->n_weak] = members;
    st->weak_ratio[st->n_weak] = ratio;
    st->n_weak++;
  }
}

/* Covariance, errors, intervals and correlations from the SVD of J D^-1. */
static void covariance(int n, const double *d, const double *s, const double *v,
                       const double *x, const hfdea_bound *bounds, hfdea_fit_stats *st) {
  const double scale = st->measured_sigma ? 1.0 : st->residual_variance;
  const int regular = s[n - 1] > 0;
  for (int j = 0; j < n; j++)
    for (int l = 0; l < n; l++) {
      double c = 0.0;
      for (int k = 0; k < n && regular; k++)
        c += v[(size_t)k * n + j] * v[(size_t)k * n + l] / (s[k] * s[k]);
      st->covariance[j * n + l] = regular ? scale * c / (d[j] * d[l]) : NAN;
    }
  for (int j = 0; j < n; j++) {
    const double se = sqrt(st->covariance[j * n + j]);
    st->std_error[j] = se;
    const double q = st->quantile;
    if (bounds[j].log && x[j] > 0) {
      st->ci_lo[j] = x[j] * exp(-q * se / x[j]);
      st->ci_hi[j] = x[j] * exp(q * se / x[j]);
    } else {
      st->ci_lo[j] = x[j] - q * se;
      st->ci_hi[j] = x[j] + q * se;
    }
  }
  for (int j = 0; j < n; j++)
    for (int l = 0; l < n; l++)
      st->correlation[j * n + l] =
          st->covariance[j * n + l] / (st->std_error[j] * st->std_error[l]);
}

int hfdea_fit_stats_compute(int m, int n, const double *jacobian, const double *r,
                            const double *x, const hfdea_bound *bounds, int measured_sigma,
                            hfdea_fit_stats *st) {
  enum { NMAX = HFDEA_INVERSE_MAX_PARAMETERS };
  memset(st, 0, sizeof *st);
  if (n < 1 || n > NMAX || m < 1) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "statistics of %d x %d", m, n);
  st->n = n, st->m = m, st->dof = m - n, st->measured_sigma = measured_sigma;
  for (int i = 0; i < m; i++) st->sum_squares += r[i] * r[i];
  st->residual_variance = st->dof > 0 ? st->sum_squares / st->dof : NAN;
  st->quantile = measured_sigma ? hfdea_student_t_quantile(0.5 + 0.5 * HFDEA_CI_LEVEL, INFINITY)
                 : st->dof > 0  ? hfdea_student_t_quantile(0.5 + 0.5 * HFDEA_CI_LEVEL, st->dof)
                                : NAN;
  double d[NMAX], s[NMAX], v[NMAX * NMAX];
  double *as = malloc(sizeof(double) * (size_t)m * (size_t)n);
  if (!as) HFDEA_ERROR(HFDEA_ERR_MEMORY, "statistics of %d residuals", m);
  for (int j = 0; j < n; j++) {
    double c = 0.0;
    for (int i = 0; i < m; i++) c += jacobian[(size_t)j * m + i] * jacobian[(size_t)j * m + i];
    d[j] = sqrt(c) > 0 ? sqrt(c) : 1.0;
    for (int i = 0; i < m; i++) as[(size_t)j * m + i] = jacobian[(size_t)j * m + i] / d[j];
  }
  const int rc = hfdea_dense_svd(m, n, as, s, v);
  free(as);
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "the Jacobian of the fit");
  memcpy(st->singular, s, sizeof(double) * n);
  st->condition_number = s[n - 1] > 0 ? s[0] / s[n - 1] : INFINITY;
  weak_directions(n, s, v, st);
  covariance(n, d, s, v, x, bounds, st);
  return HFDEA_OK;
}
