/* The constrained pattern search of `optimize` (src/inverse/pattern.c) on
 * problems with known optima:
 *   - an interior minimum of a quadratic, found to the stated tolerance
 *     (1e-6 of each box) in x;
 *   - a minimum on a bound, reached exactly;
 *   - a constraint that is active at the optimum, from an infeasible start
 *     (the search walks to feasibility first, then never leaves it);
 *   - an oblique active constraint: the optimal value is reached;
 *   - a model that fails in part of the box: those points lose, no error
 *     (failing at the start is one);
 *   - the evaluation limit is a stated reason. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "hfdea/status.h"
#include "inverse/pattern.h"
#include "workdir.h"

typedef struct problem {
  int kind;
} problem;

static int eval(void *ctx, int np, const double *x, double *out, int *ok) {
  const problem *p = ctx;
  for (int k = 0; k < np; k++) {
    const double *xk = x + 2 * k;
    double *o = out + 2 * k;
    ok[k] = 1;
    switch (p->kind) {
      case 0: /* interior: (x - 0.3)^2 + 4 (y - 0.7)^2, no constraint (g = -1) */
        o[0] = (xk[0] - 0.3) * (xk[0] - 0.3) + 4 * (xk[1] - 0.7) * (xk[1] - 0.7);
        o[1] = -1;
        break;
      case 1: /* on a bound: f = x + y, box [2, 5] x [-1, 1] */
        o[0] = xk[0] + xk[1];
        o[1] = -1;
        break;
      case 2: /* min x + (y - 0.5)^2 subject to x >= 0.6: g = 0.6 - x */
        o[0] = xk[0] + (xk[1] - 0.5) * (xk[1] - 0.5);
        o[1] = 0.6 - xk[0];
        break;
      case 3: /* min -(x + y) subject to x + y <= 1 */
        o[0] = -(xk[0] + xk[1]);
        o[1] = xk[0] + xk[1] - 1.0;
        break;
      default: /* the quadratic, but the model fails where x > 0.5 */
        o[0] = (xk[0] - 0.3) * (xk[0] - 0.3) + 4 * (xk[1] - 0.7) * (xk[1] - 0.7);
        o[1] = -1;
        ok[k] = xk[0] <= 0.5;
        break;
    }
  }
  return HFDEA_OK;
}

static void run(int kind, const hfdea_bound *b, const double *x0, const hfdea_pattern_options *o,
                hfdea_pattern_result *res) {
  problem p = {kind};
  const hfdea_inverse_problem ip = {2, 2, b, eval, &p, NULL};
  CHECK(hfdea_pattern_search(&ip, x0, o, res) == HFDEA_OK);
  printf("kind %d: x = (%.9g, %.9g), f = %.9g, violation %g, %s after %d evaluations "
         "(%d accepted points)\n", kind, res->x[0], res->x[1], res->out[0], res->violation,
         hfdea_pattern_reason_name(res->reason), res->evaluations, res->n_path);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const hfdea_bound unit[2] = {{0, 1, 0}, {0, 1, 0}};
  const double tol = hfdea_pattern_defaults().tolerance;
  hfdea_pattern_result res;

  const double x0[2] = {0.9, 0.1};
  run(0, unit, x0, NULL, &res);
  CHECK(res.reason == HFDEA_PATTERN_CONVERGED);
  CHECK_CLOSE(res.x[0], 0.3, 2 * tol);
  CHECK_CLOSE(res.x[1], 0.7, 2 * tol);
  CHECK(res.path_out[0] > res.out[0] && res.n_path >= 2);
  hfdea_pattern_result_free(&res);

  const hfdea_bound box[2] = {{2, 5, 0}, {-1, 1, 0}};
  const double b0[2] = {4, 0.5};
  run(1, box, b0, NULL, &res);
  CHECK(res.x[0] == 2.0 && res.x[1] == -1.0);
  hfdea_pattern_result_free(&res);

  const double c0[2] = {0.1, 0.9}; /* infeasible: x < 0.6 */
  run(2, unit, c0, NULL, &res);
  CHECK(res.violation == 0.0);
  CHECK_CLOSE(res.x[0], 0.6, 2 * tol);
  CHECK_CLOSE(res.x[1], 0.5, 2 * tol);
  CHECK(hfdea_pattern_violation(2, res.path_out) > 0); /* the start was infeasible */
  int left = 0; /* once feasible, always feasible */
  for (int k = 1, seen = 0; k < res.n_path; k++) {
    const int feasible = hfdea_pattern_violation(2, res.path_out + 2 * k) == 0;
    left |= seen && !feasible;
    seen |= feasible;
  }
  CHECK(!left);
  hfdea_pattern_result_free(&res);

  const double d0[2] = {0, 0};
  run(3, unit, d0, NULL, &res);
  CHECK(res.violation == 0.0);
  CHECK_CLOSE(res.out[0], -1.0, 4 * tol);
  hfdea_pattern_result_free(&res);

  problem fails = {4}; /* starting at x = 0.9, where the model fails: an error */
  const hfdea_inverse_problem ifail = {2, 2, unit, eval, &fails, NULL};
  CHECK(hfdea_pattern_search(&ifail, x0, NULL, &res) == HFDEA_ERR_SOLVER);
  hfdea_error_clear();
  hfdea_pattern_result_free(&res);
  const double e0[2] = {0.45, 0.1};
  run(4, unit, e0, NULL, &res);
  CHECK_CLOSE(res.x[0], 0.3, 2 * tol);
  CHECK_CLOSE(res.x[1], 0.7, 2 * tol);
  hfdea_pattern_result_free(&res);

  hfdea_pattern_options few = hfdea_pattern_defaults();
  few.max_evaluations = 9;
  run(0, unit, x0, &few, &res);
  CHECK(res.reason == HFDEA_PATTERN_MAX_EVALUATIONS && res.evaluations <= 9);
  hfdea_pattern_result_free(&res);
  CHECK_DONE();
}
