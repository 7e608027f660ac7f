/* What a least-squares fit says about its parameters: standard errors, 95 %
 * intervals, correlations, the condition number and the directions the data
 * do not determine (identifiability).
 *
 * Linearized (asymptotic) statistics at the fit, from the Jacobian
 * J = dr/dx in SI and the residuals r:
 *   covariance   C = s^2 (J^T J)^-1, s^2 = |r|^2 / (m - n) the residual
 *                variance ("residual" basis); or C = (J^T J)^-1 when every
 *                residual is already divided by a measured standard
 *                uncertainty ("measured" basis: the sigma_ columns)
 *   std_error    sqrt(C_jj)
 *   ci95         x_j -/+ q se_j, q the 0.975 quantile of Student's t with
 *                m - n degrees of freedom (residual basis) or of the normal
 *                distribution (measured basis); for a log parameter the
 *                interval is symmetric in ln x: x exp(-/+ q se_j / x_j)
 *   correlation  C_jk / (se_j se_k)
 * (J^T J)^-1 comes from the SVD of J D^-1 with D the column norms, so the
 * condition number -- s_max / s_min of J D^-1 -- does not depend on the
 * units of the parameters.  A direction v of J D^-1 whose singular value is
 * below HFDEA_IDENTIFIABLE_RATIO of the largest is near-singular: the data
 * change along it HFDEA_IDENTIFIABLE_RATIO times less than along the best
 * determined one (with fewer data than parameters, some are exactly zero);
 * its parameters are those with |v_j| >= HFDEA_WEAK_COMPONENT.  When a
 * direction is singular the covariance does not exist (std errors NaN).
 * Private to the library. */
#ifndef HFDEA_INVERSE_STATS_H
#define HFDEA_INVERSE_STATS_H

#include "inverse/bounds.h"

#define HFDEA_IDENTIFIABLE_RATIO 1e-3 /* s_k / s_max below this: near-singular     */
#define HFDEA_WEAK_COMPONENT 0.2      /* a parameter's share of such a direction  */
#define HFDEA_CI_LEVEL 0.95

typedef struct hfdea_fit_stats {
  int n, m, dof;               /* parameters, residuals, m - n                 */
  int measured_sigma;          /* 1: the measured basis (above)                 */
  double sum_squares;          /* |r|^2                                         */
  double residual_variance;    /* s^2 (NaN when dof <= 0)                       */
  double quantile;             /* q of the intervals (NaN: none)                */
  double condition_number;     /* of J D^-1; inf when singular                   */
  double std_error[HFDEA_INVERSE_MAX_PARAMETERS];
  double ci_lo[HFDEA_INVERSE_MAX_PARAMETERS], ci_hi[HFDEA_INVERSE_MAX_PARAMETERS];
  double covariance[HFDEA_INVERSE_MAX_PARAMETERS * HFDEA_INVERSE_MAX_PARAMETERS];
  double correlation[HFDEA_INVERSE_MAX_PARAMETERS * HFDEA_INVERSE_MAX_PARAMETERS];
  double singular[HFDEA_INVERSE_MAX_PARAMETERS]; /* of J D^-1, descending        */
  int n_weak;                  /* near-singular directions                      */
  /* per weak direction k < n_weak: bit j set when parameter j takes part */
  unsigned weak_members[HFDEA_INVERSE_MAX_PARAMETERS];
  double weak_ratio[HFDEA_INVERSE_MAX_PARAMETERS]; /* its s_k / s_max            */
} hfdea_fit_stats;

/* The statistics of a fit.
 *   m, n            in  residuals, parameters
 *   jacobian        in  m x n column-major dr/dx (SI)
 *   r               in  m residuals
 *   x               in  n fitted values
 *   bounds          in  n boxes (their `log` chooses the interval's form)
 *   measured_sigma  in  1: every residual is divided by its measured sigma
 *   st              out the statistics
 * Returns HFDEA_OK, HFDEA_ERR_MEMORY or HFDEA_ERR_SOLVER (a Jacobian with
 * NaN or infinities). */
int hfdea_fit_stats_compute(int m, int n, const double *jacobian, const double *r,
                            const double *x, const hfdea_bound *bounds, int measured_sigma,
                            hfdea_fit_stats *st);

/* The p-quantile of Student's t distribution with dof > 0 degrees of
 * freedom (dof = INFINITY: the normal distribution), 0 < p < 1; exact to
 * about 1e-12 relative (bisection on the regularized incomplete beta
 * function, itself by its continued fraction). */
double hfdea_student_t_quantile(double p, double dof);

/* The CDF of Student's t at t (same dof rules). */
double hfdea_student_t_cdf(double t, double dof);

#endif /* HFDEA_INVERSE_STATS_H */
