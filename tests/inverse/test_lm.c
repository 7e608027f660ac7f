/* The bounded Levenberg-Marquardt fit and its statistics (src/inverse/) on
 * least-squares problems whose answers are known in closed form:
 *   - the SVD reconstructs a matrix and its V is orthogonal;
 *   - Student t quantiles against tabulated values;
 *   - a linear model: the fit is the normal equations' solution, the
 *     covariance s^2 (A^T A)^-1 computed here independently, the intervals
 *     x -/+ t_{0.975, m-n} se;
 *   - exact data of a nonlinear model (exponential decay, a log-scaled time
 *     constant; Rosenbrock's valley) from starts 40 % off: recovered to
 *     1e-9 relative;
 *   - a minimum outside the box: the fit ends on the bound;
 *   - one residual of two parameters (x1 + x2 = 3): the direction
 *     (1, -1)/sqrt(2) is flagged as not identifiable, naming both;
 *   - noise: over 400 seeds the 95 % intervals of a straight-line fit cover
 *     the truth at the expected rate (binomial band: 367..393 of 400), the
 *     estimates are unbiased, and a model failure at a trial point is a
 *     rejected step, not an error. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hfdea/status.h"
#include "inverse/dense.h"
#include "inverse/lm.h"
#include "inverse/stats.h"
#include "workdir.h"

enum { NOISE_SEEDS = 400, LINE_POINTS = 12 };

/* ---- a deterministic normal generator (no global state) -------------------- */
typedef struct rng {
  unsigned long long s;
} rng;

static double uniform(rng *g) {
  g->s = g->s * 6364136223846793005ULL + 1442695040888963407ULL;
  return ((g->s >> 11) + 0.5) / 9007199254740992.0;
}

static double normal(rng *g) {
  const double u = uniform(g), v = uniform(g);
  return sqrt(-2.0 * log(u)) * cos(2.0 * 3.14159265358979323846 * v);
}

/* ---- the problems ------------------------------------------------------------ */
typedef struct problem {
  int kind;        /* 0 line, 1 decay, 2 rosenbrock, 3 sum, 4 far minimum */
  int m;
  double t[64], y[64];
  int fail_first;  /* kind 1: the first trial point (the 4th evaluated) "fails" */
  int calls;       /* points evaluated */
} problem;

static int eval(void *ctx, int np, const double *x, double *out, int *ok) {
  problem *p = ctx;
  for (int k = 0; k < np; k++) {
    const double *xk = x + 2 * k;
    double *r = out + (size_t)k * p->m;
    ok[k] = 1;
    p->calls++;
    switch (p->kind) {
      case 0:
        for (int i = 0; i < p->m; i++) r[i] = xk[0] + xk[1] * p->t[i] - p->y[i];
        break;
      case 1:
        if (p->fail_first && p->calls == 4) ok[k] = 0;
        for (int i = 0; i < p->m; i++) r[i] = xk[0] * exp(-p->t[i] / xk[1]) - p->y[i];
        break;
      case 2:
        r[0] = 10.0 * (xk[1] - xk[0] * xk[0]);
        r[1] = 1.0 - xk[0];
        break;
      case 3: r[0] = xk[0] + xk[1] - 3.0; break;
      default:
        r[0] = xk[0] - 5.0; /* minimum at 5, box [0, 2] */
        r[1] = xk[1] - 1.0;
        break;
    }
  }
  return HFDEA_OK;
}

static void test_svd(void) {
  enum { M = 5, N = 3 };
  double a[M * N], a0[M * N], s[N], v[N * N];
  rng g = {7};
  for (int i = 0; i < M * N; i++) a[i] = a0[i] = normal(&g);
  CHECK(hfdea_dense_svd(M, N, a, s, v) == HFDEA_OK);
  CHECK(s[0] >= s[1] && s[1] >= s[2] && s[2] > 0);
  for (int i = 0; i < M; i++)
    for (int j = 0; j < N; j++) {
      double b = 0.0; /* (U S V^T)_ij = sum_k a_ik v_jk */
      for (int k = 0; k < N; k++) b += a[k * M + i] * v[k * N + j];
      CHECK_CLOSE(b, a0[j * M + i], 1e-13);
    }
  for (int j = 0; j < N; j++)
    for (int l = 0; l < N; l++) {
      double d = 0.0;
      for (int k = 0; k < N; k++) d += v[j * N + k] * v[l * N + k];
      CHECK_CLOSE(d, j == l ? 1.0 : 0.0, 1e-14);
    }
}

static void test_quantiles(void) {
  CHECK_REL(hfdea_student_t_quantile(0.975, 1), 12.706204736174704, 1e-11, 0);
  CHECK_REL(hfdea_student_t_quantile(0.975, 2), 4.302652729749464, 1e-11, 0);
  CHECK_REL(hfdea_student_t_quantile(0.975, 10), 2.2281388519862735, 1e-11, 0);
  CHECK_REL(hfdea_student_t_quantile(0.975, INFINITY), 1.959963984540054, 1e-12, 0);
  CHECK_REL(hfdea_student_t_quantile(0.025, 5), -2.570581835636314, 1e-11, 0);
  CHECK_CLOSE(hfdea_student_t_cdf(0.0, 3), 0.5, 1e-15);
}

static void line_data(problem *p, rng *g, double a, double b, double sigma) {
  p->kind = 0;
  p->m = LINE_POINTS;
  for (int i = 0; i < p->m; i++) {
    p->t[i] = i * 0.5;
    p->y[i] = a + b * p->t[i] + (g ? sigma * normal(g) : 0.0);
  }
}

/* The linear model: normal equations and covariance by hand. */
static void test_linear(void) {
  problem p;
  rng g = {42};
  line_data(&p, &g, 1.5, -0.7, 0.05);
  const hfdea_bound b[2] = {{-100, 100, 0}, {-100, 100, 0}};
  const hfdea_inverse_problem ip = {2, p.m, b, eval, &p, NULL};
  const double x0[2] = {0.3, 0.2};
  hfdea_lm_result res;
  CHECK(hfdea_lm_solve(&ip, x0, NULL, &res) == HFDEA_OK);
  double st = 0, stt = 0, sy = 0, sty = 0;
  for (int i = 0; i < p.m; i++)
    st += p.t[i], stt += p.t[i] * p.t[i], sy += p.y[i], sty += p.t[i] * p.y[i];
  const double det = p.m * stt - st * st;
  const double a = (stt * sy - st * sty) / det, bb = (p.m * sty - st * sy) / det;
  CHECK_REL(res.x[0], a, 1e-9, 1);
  CHECK_REL(res.x[1], bb, 1e-9, 1);
  printf("linear: %s after %d iterations, %d evaluations\n", hfdea_lm_reason_name(res.reason),
         res.iterations, res.evaluations);
  hfdea_fit_stats s;
  CHECK(hfdea_fit_stats_compute(p.m, 2, res.jacobian, res.r, res.x, b, 0, &s) == HFDEA_OK);
  double ss = 0;
  for (int i = 0; i < p.m; i++) {
    const double e = a + bb * p.t[i] - p.y[i];
    ss += e * e;
  }
  const double s2 = ss / (p.m - 2), q = hfdea_student_t_quantile(0.975, p.m - 2);
  CHECK(s.dof == p.m - 2);
  CHECK_REL(s.residual_variance, s2, 1e-8, 0);
  CHECK_REL(s.std_error[0], sqrt(s2 * stt / det), 1e-6, 0);
  CHECK_REL(s.std_error[1], sqrt(s2 * p.m / det), 1e-6, 0);
  CHECK_REL(s.correlation[1], -st / sqrt(stt * p.m), 1e-6, 0);
  CHECK_REL(s.ci_hi[1] - s.ci_lo[1], 2 * q * sqrt(s2 * p.m / det), 1e-6, 0);
  CHECK(s.n_weak == 0 && isfinite(s.condition_number) && s.condition_number > 1);
  hfdea_lm_result_free(&res);
}

/* Exact data from starts 40 % off, and a model failure on the way. */
static void test_exact(void) {
  problem p = {.kind = 1, .m = 20};
  const double a = 2.0, tau = 0.8;
  for (int i = 0; i < p.m; i++) p.t[i] = 0.1 * i, p.y[i] = a * exp(-p.t[i] / tau);
  const hfdea_bound b[2] = {{0.1, 10, 0}, {1e-3, 100, 1}};
  const double x0[2] = {1.2, 1.12};
  for (int fail = 0; fail < 2; fail++) {
    p.fail_first = fail;
    p.calls = 0;
    const hfdea_inverse_problem ip = {2, p.m, b, eval, &p, NULL};
    hfdea_lm_result res;
    CHECK(hfdea_lm_solve(&ip, x0, NULL, &res) == HFDEA_OK);
    printf("decay (first trial fails: %d): a %.15g tau %.15g, %s, %d iterations\n", fail,
           res.x[0], res.x[1], hfdea_lm_reason_name(res.reason), res.iterations);
    CHECK_REL(res.x[0], a, 1e-9, 0);
    CHECK_REL(res.x[1], tau, 1e-9, 0);
    CHECK(res.reason != HFDEA_LM_MAX_ITERATIONS && res.reason != HFDEA_LM_NO_PROGRESS);
    CHECK(res.n_path >= 2 && res.path_cost[res.n_path - 1] < res.path_cost[0]);
    hfdea_lm_result_free(&res);
  }
  problem r = {.kind = 2, .m = 2};
  const hfdea_bound rb[2] = {{-5, 5, 0}, {-5, 5, 0}};
  const hfdea_inverse_problem ir = {2, 2, rb, eval, &r, NULL};
  const double r0[2] = {-1.2, 1.0};
  hfdea_lm_result res;
  CHECK(hfdea_lm_solve(&ir, r0, NULL, &res) == HFDEA_OK);
  printf("rosenbrock: %.15g %.15g, %s\n", res.x[0], res.x[1], hfdea_lm_reason_name(res.reason));
  CHECK_REL(res.x[0], 1.0, 1e-9, 0);
  CHECK_REL(res.x[1], 1.0, 1e-9, 0);
  hfdea_lm_result_free(&res);
}

/* A minimum outside the box; a sum that only determines x1 + x2. */
static void test_bound_and_identifiability(void) {
  problem p = {.kind = 4, .m = 2};
  const hfdea_bound b[2] = {{0, 2, 0}, {0, 2, 0}};
  const hfdea_inverse_problem ip = {2, 2, b, eval, &p, NULL};
  const double x0[2] = {0.5, 0.5};
  hfdea_lm_result res;
  CHECK(hfdea_lm_solve(&ip, x0, NULL, &res) == HFDEA_OK);
  printf("bounded: %.15g %.15g (%s)\n", res.x[0], res.x[1], hfdea_lm_reason_name(res.reason));
  CHECK(res.x[0] > 2 - 1e-6 && res.x[0] <= 2);
  CHECK_CLOSE(res.x[1], 1.0, 1e-9);
  hfdea_lm_result_free(&res);

  problem q = {.kind = 3, .m = 1};
  const hfdea_bound qb[2] = {{0, 10, 0}, {0, 10, 0}};
  const hfdea_inverse_problem iq = {2, 1, qb, eval, &q, NULL};
  const double q0[2] = {1.0, 1.0};
  CHECK(hfdea_lm_solve(&iq, q0, NULL, &res) == HFDEA_OK);
  CHECK_CLOSE(res.x[0] + res.x[1], 3.0, 1e-9);
  hfdea_fit_stats s;
  CHECK(hfdea_fit_stats_compute(1, 2, res.jacobian, res.r, res.x, qb, 0, &s) == HFDEA_OK);
  printf("sum: x1 + x2 = %.15g, condition %g, %d weak direction(s), members 0x%x\n",
         res.x[0] + res.x[1], s.condition_number, s.n_weak, s.n_weak ? s.weak_members[0] : 0);
  CHECK(s.n_weak == 1 && s.weak_members[0] == 3u && !isfinite(s.condition_number));
  CHECK(isnan(s.std_error[0]) && isnan(s.std_error[1]));
  hfdea_lm_result_free(&res);
}

/* Coverage of the 95 % intervals over many noisy data sets. */
static void test_coverage(void) {
  const double a = 1.5, bb = -0.7, sigma = 0.05;
  const hfdea_bound b[2] = {{-100, 100, 0}, {-100, 100, 0}};
  int covered[2] = {0, 0};
  double mean_error = 0.0, se = 0.0;
  for (int seed = 1; seed <= NOISE_SEEDS; seed++) {
    problem p;
    rng g = {(unsigned long long)seed * 2654435761ULL};
    line_data(&p, &g, a, bb, sigma);
    const hfdea_inverse_problem ip = {2, p.m, b, eval, &p, NULL};
    const double x0[2] = {0.9, -0.4};
    hfdea_lm_result res;
    hfdea_fit_stats s;
    CHECK(hfdea_lm_solve(&ip, x0, NULL, &res) == HFDEA_OK);
    CHECK(hfdea_fit_stats_compute(p.m, 2, res.jacobian, res.r, res.x, b, 0, &s) == HFDEA_OK);
    covered[0] += s.ci_lo[0] <= a && a <= s.ci_hi[0];
    covered[1] += s.ci_lo[1] <= bb && bb <= s.ci_hi[1];
    mean_error += (res.x[1] - bb) / NOISE_SEEDS;
    se = s.std_error[1]; /* the same design every seed: about the same error */
    hfdea_lm_result_free(&res);
  }
  /* binomial(400, 0.95): mean 380, sd 4.36; 3 sd either side */
  printf("coverage of the 95 %% intervals over %d seeds: intercept %d, slope %d; mean slope "
         "error %.3g (std error of one fit %.3g)\n", NOISE_SEEDS, covered[0], covered[1],
         mean_error, se);
  for (int j = 0; j < 2; j++) CHECK(covered[j] >= 367 && covered[j] <= 393);
  /* unbiased: the mean of 400 estimates within 4 of its standard deviations */
  CHECK(fabs(mean_error) <= 4.0 * se / sqrt(NOISE_SEEDS));
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  test_svd();
  test_quantiles();
  test_linear();
  test_exact();
  test_bound_and_identifiability();
  test_coverage();
  CHECK_DONE();
}
