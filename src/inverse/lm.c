/* Bounded Levenberg-Marquardt (see lm.h for the method).  One start is a
 * loop of iterations (a Jacobian, its SVD, then trial steps with growing
 * damping until one is accepted); the multistart driver keeps the best. */
#include "inverse/lm.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "inverse/dense.h"

#define LM_DEFAULT_FD_STEP 1e-7   /* relative step in z of the Jacobian's differences */
#define LM_DEFAULT_GTOL 1e-10     /* cosine between r and every column of J             */
#define LM_DEFAULT_XTOL 1e-10     /* |dz| relative to |z|                              */
#define LM_DEFAULT_FTOL 1e-14     /* relative reduction of the sum of squares           */
#define LM_TAU 1e-3               /* first damping: tau max(sigma^2) of J D^-1          */
#define LM_ACCEPT 1e-4            /* gain ratio above which a step is accepted          */
#define LM_ROUNDOFF (64.0 * DBL_EPSILON) /* |r| this small relative to the start: exact */
enum { LM_DEFAULT_ITERATIONS = 100, LM_MAX_REJECTIONS = 30 };

hfdea_lm_options hfdea_lm_defaults(void) {
  const hfdea_lm_options o = {LM_DEFAULT_ITERATIONS, 1, LM_DEFAULT_FD_STEP, LM_DEFAULT_GTOL,
                              LM_DEFAULT_XTOL, LM_DEFAULT_FTOL};
  return o;
}

const char *hfdea_lm_reason_name(hfdea_lm_reason r) {
  static const char *const names[] = {"gradient", "step", "residual", "reduction",
                                      "max_iterations", "no_progress"};
  return (int)r >= 0 && r <= HFDEA_LM_NO_PROGRESS ? names[r] : "?";
}

const char *hfdea_lm_reason_text(hfdea_lm_reason r) {
  static const char *const text[] = {
      ("the gradient vanished: every column of the Jacobian is orthogonal to the residuals "
       "(a local minimum)"),
      "the step became negligible against the parameters (converged)",
      "the residuals fell to round-off of their start (the model reproduces the data)",
      "the sum of squares stopped decreasing (relative reduction below ftol)",
      "the iteration limit was reached before convergence",
      "no step from here reduced the sum of squares"};
  return (int)r >= 0 && r <= HFDEA_LM_NO_PROGRESS ? text[r] : "?";
}

void hfdea_halton(int k, int n, double *t) {
  static const int primes[HFDEA_INVERSE_MAX_PARAMETERS] = {2, 3, 5, 7, 11, 13, 17, 19};
  for (int j = 0; j < n && j < HFDEA_INVERSE_MAX_PARAMETERS; j++) {
    double f = 1.0, x = 0.0;
    for (int i = k; i > 0; i /= primes[j]) {
      f /= primes[j];
      x += f * (i % primes[j]);
    }
    t[j] = x;
  }
}

/* ---- the work space of one fit ------------------------------------------------ */

typedef struct lm_work {
  const hfdea_inverse_problem *p;
  hfdea_lm_options o;
  int n, m;
  double *xb;   /* (n + 1) x n batch of values           */
  double *rb;   /* (n + 1) x m batch of outputs          */
  int *okb;     /* n + 1                                  */
  double *r;    /* m residuals at z                       */
  double *jac;  /* m x n column-major dr/dz               */
  double *a;    /* m x n: J D^-1, then its rotated columns */
  double *jd;   /* m: J dz                                */
  double s[HFDEA_INVERSE_MAX_PARAMETERS];  /* singular values of J D^-1 */
  double v[HFDEA_INVERSE_MAX_PARAMETERS * HFDEA_INVERSE_MAX_PARAMETERS]; /* its V */
  double d[HFDEA_INVERSE_MAX_PARAMETERS];  /* the column scaling D      */
  int evaluations;
  int n_path, cap_path;
  double *path_cost, *path_x;
} lm_work;

static double sum_squares(int m, const double *r) {
  double s = 0.0;
  for (int i = 0; i < m; i++) s += r[i] * r[i];
  return s;
}

/* Evaluate np points given in z (np x n) into w->rb, w->okb. */
static int eval_z(lm_work *w, int np, const double *z) {
  for (int k = 0; k < np; k++)
    for (int j = 0; j < w->n; j++)
      w->xb[k * w->n + j] = hfdea_bound_from_z(&w->p->bounds[j], z[k * w->n + j]);
  for (int k = 0; k < np; k++) w->okb[k] = 0;
  w->evaluations += np;
  HFDEA_CALL(w->p->eval(w->p->ctx, np, w->xb, w->rb, w->okb));
  for (int k = 0; k < np; k++)
    for (int i = 0; i < w->m && w->okb[k]; i++)
      if (!isfinite(w->rb[(size_t)k * w->m + i])) w->okb[k] = 0;
  return HFDEA_OK;
}

/* The forward-difference Jacobian dr/dz at z (residuals r) into w->jac; the
 * columns whose forward point fails are retried with the backward step. */
static int jacobian(lm_work *w, const double *z, const double *r) {
  enum { NMAX = HFDEA_INVERSE_MAX_PARAMETERS };
  const int n = w->n, m = w->m;
  double zb[NMAX * NMAX], h[NMAX];
  int done[NMAX] = {0};
  for (int pass = 0; pass < 2; pass++) {
    int pending[NMAX], nt = 0; /* this pass's columns */
    for (int j = 0; j < n; j++) {
      if (done[j]) continue;
      h[j] = (pass == 0 ? 1.0 : -1.0) * w->o.fd_step * fmax(1.0, fabs(z[j]));
      memcpy(zb + nt * n, z, sizeof(double) * n);
      zb[nt * n + j] += h[j];
      pending[nt++] = j;
    }
    if (nt == 0) break;
    HFDEA_CALL(eval_z(w, nt, zb));
    for (int k = 0; k < nt; k++) {
      const int j = pending[k];
      if (!w->okb[k]) continue;
      done[j] = 1;
      for (int i = 0; i < m; i++)
        w->jac[(size_t)j * m + i] = (w->rb[(size_t)k * m + i] - r[i]) / h[j];
    }
  }
  for (int j = 0; j < n; j++)
    if (!done[j])
      HFDEA_ERROR(HFDEA_ERR_SOLVER, "the model fails on both sides of parameter %d at the "
                  "current point (a finite-difference step of %g in its search coordinate)",
                  j + 1, fabs(h[j]));
  return HFDEA_OK;
}

/* Column scaling D (largest column norm so far) and the SVD of J D^-1. */
static int factor(lm_work *w) {
  const int n = w->n, m = w->m;
  for (int j = 0; j < n; j++) {
    double c = 0.0;
    for (int i = 0; i < m; i++) c += w->jac[(size_t)j * m + i] * w->jac[(size_t)j * m + i];
    c = sqrt(c);
    if (c > w->d[j]) w->d[j] = c;
    const double dj = w->d[j] > 0 ? w->d[j] : 1.0;
    for (int i = 0; i < m; i++) w->a[(size_t)j * m + i] = w->jac[(size_t)j * m + i] / dj;
  }
  return hfdea_dense_svd(m, n, w->a, w->s, w->v);
}

/* The damped step dz for lambda, and J dz into w->jd. */
static void damped_step(lm_work *w, const double *r, double lambda, double *dz) {
  const int n = w->n, m = w->m;
  double c[HFDEA_INVERSE_MAX_PARAMETERS];
  for (int k = 0; k < n; k++) {
    double g = 0.0;
    for (int i = 0; i < m; i++) g += w->a[(size_t)k * m + i] * r[i];
    c[k] = w->s[k] > 0 ? g / (w->s[k] * w->s[k] + lambda) : 0.0;
  }
  for (int j = 0; j < n; j++) {
    double t = 0.0;
    for (int k = 0; k < n; k++) t -= w->v[(size_t)k * n + j] * c[k];
    dz[j] = t / (w->d[j] > 0 ? w->d[j] : 1.0);
  }
  for (int i = 0; i < m; i++) {
    double t = 0.0;
    for (int j = 0; j < n; j++) t += w->jac[(size_t)j * m + i] * dz[j];
    w->jd[i] = t;
  }
}

/* Max over the columns of |J_j . r| / (|J_j| |r|). */
static double gradient_cosine(const lm_work *w, const double *r) {
  const double rn = sqrt(sum_squares(w->m, r));
  double worst = 0.0;
  for (int j = 0; j < w->n; j++) {
    const double *col = w->jac + (size_t)j * w->m;
    double g = 0.0, cn = 0.0;
    for (int i = 0; i < w->m; i++) g += col[i] * r[i], cn += col[i] * col[i];
    if (cn > 0 && rn > 0) worst = fmax(worst, fabs(g) / (sqrt(cn) * rn));
  }
  return worst;
}

static int path_add(lm_work *w, const double *z, double cost) {
  if (w->n_path == w->cap_path) {
    const int cap = w->cap_path ? 2 * w->cap_path : 32;
    double *pc = realloc(w->path_cost, sizeof(double) * cap);
    if (pc) w->path_cost = pc;
    double *px = pc ? realloc(w->path_x, sizeof(double) * cap * w->n) : NULL;
    if (!pc || !px) HFDEA_ERROR(HFDEA_ERR_MEMORY, "fit path of %d points", cap);
    w->path_x = px;
    w->cap_path = cap;
  }
  w->path_cost[w->n_path] = cost;
  for (int j = 0; j < w->n; j++)
    w->path_x[(size_t)w->n_path * w->n + j] = hfdea_bound_from_z(&w->p->bounds[j], z[j]);
  w->n_path++;
  if (w->p->progress)
    w->p->progress(w->p->ctx, w->n_path - 1, cost, w->path_x + (size_t)(w->n_path - 1) * w->n,
                   w->evaluations);
  return HFDEA_OK;
}

/* Trial steps from z with growing damping until one is accepted.
 *   accepted out  1: z, r and *cost moved; 0: no progress
 *   stop     out  1 with *reason when a step or reduction criterion holds */
static int trials(lm_work *w, double *z, double *cost, double *lambda, double *nu,
                  int *accepted, int *stop, hfdea_lm_reason *reason) {
  const int n = w->n, m = w->m;
  double dz[HFDEA_INVERSE_MAX_PARAMETERS], zt[HFDEA_INVERSE_MAX_PARAMETERS];
  *accepted = *stop = 0;
  for (int k = 0; k < LM_MAX_REJECTIONS; k++) {
    damped_step(w, w->r, *lambda, dz);
    double zn = 0.0, dn = 0.0;
    for (int j = 0; j < n; j++) zn += z[j] * z[j], dn += dz[j] * dz[j];
    if (sqrt(dn) <= w->o.xtol * (sqrt(zn) + w->o.xtol)) {
      *stop = 1, *reason = HFDEA_LM_STEP;
      return HFDEA_OK;
    }
    for (int j = 0; j < n; j++) zt[j] = z[j] + dz[j];
    HFDEA_CALL(eval_z(w, 1, zt));
    double predicted = 0.0;
    for (int i = 0; i < m; i++) /* |r|^2 - |r + J dz|^2 */
      predicted -= w->jd[i] * (2.0 * w->r[i] + w->jd[i]);
    const double trial = w->okb[0] ? sum_squares(m, w->rb) : INFINITY;
    const double rho = predicted > 0 ? (*cost - trial) / predicted : -1.0;
    if (w->okb[0] && rho > LM_ACCEPT) {
      const double reduction = *cost - trial;
      memcpy(z, zt, sizeof(double) * n);
      memcpy(w->r, w->rb, sizeof(double) * m);
      const double old = *cost;
      *cost = trial;
      *lambda *= fmax(1.0 / 3.0, 1.0 - pow(2.0 * rho - 1.0, 3));
      *nu = 2.0;
      *accepted = 1;
      HFDEA_CALL(path_add(w, z, *cost));
      if (reduction <= w->o.ftol * old) *stop = 1, *reason = HFDEA_LM_REDUCTION;
      return HFDEA_OK;
    }
    *lambda *= *nu;
    *nu *= 2.0;
  }
  return HFDEA_OK;
}

/* One start from z (in/out).  *failed: its start could not be evaluated. */
static int one_start(lm_work *w, double *z, double *cost, hfdea_lm_reason *reason,
                     int *iterations, int *failed) {
  const int m = w->m;
  w->n_path = 0;
  memset(w->d, 0, sizeof w->d);
  HFDEA_CALL(eval_z(w, 1, z));
  *failed = !w->okb[0];
  *iterations = 0;
  if (*failed) return HFDEA_OK;
  memcpy(w->r, w->rb, sizeof(double) * m);
  *cost = sum_squares(m, w->r);
  const double start = sqrt(*cost);
  HFDEA_CALL(path_add(w, z, *cost));
  double lambda = -1.0, nu = 2.0;
  *reason = HFDEA_LM_MAX_ITERATIONS;
  for (int it = 0; it < w->o.max_iterations; it++) {
    if (sqrt(*cost) <= LM_ROUNDOFF * start) {
      *reason = HFDEA_LM_RESIDUAL;
      return HFDEA_OK;
    }
    HFDEA_CALL(jacobian(w, z, w->r));
    HFDEA_CALL(factor(w));
    *iterations = it + 1;
    if (gradient_cosine(w, w->r) <= w->o.gtol) {
      *reason = HFDEA_LM_GRADIENT;
      return HFDEA_OK;
    }
    if (lambda < 0) lambda = LM_TAU * w->s[0] * w->s[0];
    int accepted, stop;
    HFDEA_CALL(trials(w, z, cost, &lambda, &nu, &accepted, &stop, reason));
    if (stop) return HFDEA_OK;
    if (!accepted) {
      *reason = HFDEA_LM_NO_PROGRESS;
      return HFDEA_OK;
    }
  }
  return HFDEA_OK;
}

/* dr/dx at x (the SI Jacobian of the statistics): forward differences in x,
 * each step toward the inside of the box. */
static int final_jacobian(lm_work *w, const double *x, const double *r, double *jx) {
  const int n = w->n, m = w->m;
  double h[HFDEA_INVERSE_MAX_PARAMETERS];
  for (int j = 0; j < n; j++) {
    const hfdea_bound *b = &w->p->bounds[j];
    h[j] = w->o.fd_step * (x[j] != 0 ? fabs(x[j]) : b->max - b->min);
    if (x[j] + h[j] > b->max) h[j] = -h[j];
    memcpy(w->xb + (size_t)j * n, x, sizeof(double) * n);
    w->xb[(size_t)j * n + j] += h[j];
    w->okb[j] = 0;
  }
  w->evaluations += n;
  HFDEA_CALL(w->p->eval(w->p->ctx, n, w->xb, w->rb, w->okb));
  for (int j = 0; j < n; j++) {
    if (!w->okb[j])
      HFDEA_ERROR(HFDEA_ERR_SOLVER, "the model fails at the fitted point with parameter %d "
                  "moved by %g (its finite-difference step)", j + 1, h[j]);
    for (int i = 0; i < m; i++)
      jx[(size_t)j * m + i] = (w->rb[(size_t)j * m + i] - r[i]) / h[j];
  }
  return HFDEA_OK;
}

static int work_alloc(lm_work *w, const hfdea_inverse_problem *p, const hfdea_lm_options *o) {
  memset(w, 0, sizeof *w);
  w->p = p;
  w->o = *o;
  w->n = p->n;
  w->m = p->m;
  const size_t n = (size_t)p->n, m = (size_t)p->m;
  w->xb = malloc(sizeof(double) * (n + 1) * n);
  w->rb = malloc(sizeof(double) * (n + 1) * m);
  w->okb = malloc(sizeof(int) * (n + 1));
  w->r = malloc(sizeof(double) * m);
  w->jac = calloc(n * m, sizeof(double));
  w->a = malloc(sizeof(double) * n * m);
  w->jd = malloc(sizeof(double) * m);
  if (!w->xb || !w->rb || !w->okb || !w->r || !w->jac || !w->a || !w->jd)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "fit of %zu residuals in %zu parameters", m, n);
  return HFDEA_OK;
}

static void work_free(lm_work *w) {
  free(w->xb), free(w->rb), free(w->okb), free(w->r);
  free(w->jac), free(w->a), free(w->jd), free(w->path_cost), free(w->path_x);
}

void hfdea_lm_result_free(hfdea_lm_result *res) {
  free(res->r), free(res->jacobian), free(res->path_cost), free(res->path_x), free(res->starts);
  memset(res, 0, sizeof *res);
}

/* Start k's values: x0 for k = 0, else Halton point k in the box. */
static void start_point(const hfdea_inverse_problem *p, const double *x0, int k, double *x) {
  if (k == 0) {
    memcpy(x, x0, sizeof(double) * p->n);
    return;
  }
  double t[HFDEA_INVERSE_MAX_PARAMETERS];
  hfdea_halton(k, p->n, t);
  for (int j = 0; j < p->n; j++) x[j] = hfdea_bound_from_unit(&p->bounds[j], t[j]);
}

/* Keep start k's end in res when it is the best so far (path moved over). */
static void keep_best(lm_work *w, hfdea_lm_result *res, const hfdea_lm_start *st) {
  if (st->failed || (res->n_path > 0 && !(st->cost < res->cost))) return;
  memcpy(res->x, st->x, sizeof res->x);
  res->cost = st->cost;
  res->reason = st->reason;
  res->iterations = st->iterations;
  memcpy(res->r, w->r, sizeof(double) * w->m);
  free(res->path_cost), free(res->path_x);
  res->path_cost = w->path_cost, res->path_x = w->path_x, res->n_path = w->n_path;
  w->path_cost = w->path_x = NULL;
  w->n_path = w->cap_path = 0;
}

static int solve_in(lm_work *w, const double *x0, hfdea_lm_result *res) {
  const hfdea_inverse_problem *p = w->p;
  res->starts = calloc((size_t)w->o.starts, sizeof *res->starts);
  res->r = malloc(sizeof(double) * p->m);
  res->jacobian = malloc(sizeof(double) * p->m * p->n);
  if (!res->starts || !res->r || !res->jacobian) HFDEA_ERROR(HFDEA_ERR_MEMORY, "fit results");
  for (int k = 0; k < w->o.starts; k++) {
    hfdea_lm_start *st = &res->starts[k];
    double z[HFDEA_INVERSE_MAX_PARAMETERS];
    start_point(p, x0, k, st->x0);
    for (int j = 0; j < p->n; j++) z[j] = hfdea_bound_to_z(&p->bounds[j], st->x0[j]);
    HFDEA_CALL(one_start(w, z, &st->cost, &st->reason, &st->iterations, &st->failed));
    for (int j = 0; j < p->n; j++) st->x[j] = hfdea_bound_from_z(&p->bounds[j], z[j]);
    res->n_starts = k + 1;
    keep_best(w, res, st);
  }
  if (res->n_path == 0)
    HFDEA_ERROR(HFDEA_ERR_SOLVER, "the model fails at %s", w->o.starts == 1
                ? "the starting values" : "every starting point");
  return final_jacobian(w, res->x, res->r, res->jacobian);
}

int hfdea_lm_solve(const hfdea_inverse_problem *p, const double *x0,
                   const hfdea_lm_options *opt, hfdea_lm_result *res) {
  memset(res, 0, sizeof *res);
  const hfdea_lm_options o = opt ? *opt : hfdea_lm_defaults();
  if (p->n < 1 || p->n > HFDEA_INVERSE_MAX_PARAMETERS || p->m < 1 || o.starts < 1 ||
      o.max_iterations < 1 || !(o.fd_step > 0))
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "fit of %d residuals in %d parameters (%d starts)", p->m,
                p->n, o.starts);
  for (int j = 0; j < p->n; j++) {
    const hfdea_bound *b = &p->bounds[j];
    if (!(b->min < b->max) || (b->log && !(b->min > 0)) || !(x0[j] > b->min && x0[j] < b->max))
      HFDEA_ERROR(HFDEA_ERR_INTERNAL, "parameter %d: start %g outside (%g, %g)", j + 1, x0[j],
                  b->min, b->max);
  }
  res->n = p->n;
  res->m = p->m;
  lm_work w;
  int rc = work_alloc(&w, p, &o);
  if (rc == HFDEA_OK) rc = solve_in(&w, x0, res);
  res->evaluations = w.evaluations;
  work_free(&w);
  return rc;
}
