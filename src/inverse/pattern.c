/* Bounded, constrained coordinate pattern search (see pattern.h). */
#include "inverse/pattern.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"

#define PATTERN_DEFAULT_STEP 0.25      /* a quarter of each box                 */
#define PATTERN_DEFAULT_TOLERANCE 1e-6 /* of each box                           */
enum { PATTERN_DEFAULT_EVALUATIONS = 2000 };

hfdea_pattern_options hfdea_pattern_defaults(void) {
  const hfdea_pattern_options o = {PATTERN_DEFAULT_STEP, PATTERN_DEFAULT_TOLERANCE,
                                   PATTERN_DEFAULT_EVALUATIONS};
  return o;
}

const char *hfdea_pattern_reason_name(hfdea_pattern_reason r) {
  return r == HFDEA_PATTERN_CONVERGED ? "converged" : "max_evaluations";
}

double hfdea_pattern_violation(int m, const double *out) {
  double v = 0.0;
  for (int k = 1; k < m; k++) v += out[k] > 0 ? out[k] : 0.0;
  return v;
}

/* 1 if outputs a (evaluated: ok_a) beat b. */
static int better(int m, const double *a, int ok_a, const double *b) {
  if (!ok_a) return 0;
  const double va = hfdea_pattern_violation(m, a), vb = hfdea_pattern_violation(m, b);
  if (va > 0 || vb > 0) return va < vb;
  return a[0] < b[0];
}

typedef struct pattern_work {
  const hfdea_inverse_problem *p;
  hfdea_pattern_options o;
  double *xb, *outb;
  int *okb;
  int cap_path;
} pattern_work;

static int path_add(pattern_work *w, hfdea_pattern_result *res, const double *x,
                    const double *out) {
  const int n = w->p->n, m = w->p->m;
  if (res->n_path == w->cap_path) {
    const int cap = w->cap_path ? 2 * w->cap_path : 32;
    double *px = realloc(res->path_x, sizeof(double) * cap * n);
    if (px) res->path_x = px;
    double *po = px ? realloc(res->path_out, sizeof(double) * cap * m) : NULL;
    if (po) res->path_out = po;
    int *pe = po ? realloc(res->path_evaluations, sizeof(int) * cap) : NULL;
    if (!pe) HFDEA_ERROR(HFDEA_ERR_MEMORY, "search path of %d points", cap);
    res->path_evaluations = pe;
    w->cap_path = cap;
  }
  memcpy(res->path_x + (size_t)res->n_path * n, x, sizeof(double) * n);
  memcpy(res->path_out + (size_t)res->n_path * m, out, sizeof(double) * m);
  res->path_evaluations[res->n_path] = res->evaluations;
  res->n_path++;
  if (w->p->progress) w->p->progress(w->p->ctx, res->n_path - 1, out[0], x, res->evaluations);
  return HFDEA_OK;
}

/* Evaluate np points (values in w->xb) into w->outb, w->okb. */
static int evaluate(pattern_work *w, hfdea_pattern_result *res, int np) {
  for (int k = 0; k < np; k++) w->okb[k] = 0;
  res->evaluations += np;
  HFDEA_CALL(w->p->eval(w->p->ctx, np, w->xb, w->outb, w->okb));
  for (int k = 0; k < np; k++)
    for (int i = 0; i < w->p->m && w->okb[k]; i++)
      if (isnan(w->outb[(size_t)k * w->p->m + i])) w->okb[k] = 0;
  return HFDEA_OK;
}

/* One poll around unit point t at delta; moves t and res->x/out when a
 * poll point beats it.  *moved out. */
static int poll(pattern_work *w, hfdea_pattern_result *res, double *t, double delta,
                int *moved) {
  const int n = w->p->n, m = w->p->m;
  int np = 0;
  double tp[2 * HFDEA_INVERSE_MAX_PARAMETERS][HFDEA_INVERSE_MAX_PARAMETERS];
  for (int j = 0; j < n; j++)
    for (int sign = -1; sign <= 1; sign += 2) {
      double tj = t[j] + sign * delta;
      tj = tj < 0 ? 0 : tj > 1 ? 1 : tj;
      if (tj == t[j]) continue;
      memcpy(tp[np], t, sizeof(double) * n);
      tp[np][j] = tj;
      for (int i = 0; i < n; i++)
        w->xb[(size_t)np * n + i] = hfdea_bound_from_unit(&w->p->bounds[i], tp[np][i]);
      np++;
    }
  *moved = 0;
  if (np == 0) return HFDEA_OK;
  HFDEA_CALL(evaluate(w, res, np));
  int best = -1;
  for (int k = 0; k < np; k++) {
    const double *cur = best < 0 ? res->out : w->outb + (size_t)best * m;
    if (better(m, w->outb + (size_t)k * m, w->okb[k], cur)) best = k;
  }
  if (best < 0) return HFDEA_OK;
  *moved = 1;
  memcpy(t, tp[best], sizeof(double) * n);
  memcpy(res->x, w->xb + (size_t)best * n, sizeof(double) * n);
  memcpy(res->out, w->outb + (size_t)best * m, sizeof(double) * m);
  return path_add(w, res, res->x, res->out);
}

static int search(pattern_work *w, const double *x0, hfdea_pattern_result *res) {
  const int n = w->p->n, m = w->p->m;
  double t[HFDEA_INVERSE_MAX_PARAMETERS];
  memcpy(w->xb, x0, sizeof(double) * n);
  HFDEA_CALL(evaluate(w, res, 1));
  if (!w->okb[0]) HFDEA_ERROR(HFDEA_ERR_SOLVER, "the model fails at the starting values");
  memcpy(res->x, x0, sizeof(double) * n);
  memcpy(res->out, w->outb, sizeof(double) * m);
  HFDEA_CALL(path_add(w, res, res->x, res->out));
  for (int j = 0; j < n; j++) t[j] = hfdea_bound_to_unit(&w->p->bounds[j], x0[j]);
  double delta = w->o.initial_step;
  res->reason = HFDEA_PATTERN_MAX_EVALUATIONS;
  while (res->evaluations + 2 * n <= w->o.max_evaluations) {
    if (delta < w->o.tolerance) {
      res->reason = HFDEA_PATTERN_CONVERGED;
      break;
    }
    int moved;
    HFDEA_CALL(poll(w, res, t, delta, &moved));
    res->iterations++;
    delta = moved ? fmin(2.0 * delta, w->o.initial_step) : 0.5 * delta;
  }
  res->step = delta;
  res->violation = hfdea_pattern_violation(m, res->out);
  return HFDEA_OK;
}

int hfdea_pattern_search(const hfdea_inverse_problem *p, const double *x0,
                         const hfdea_pattern_options *opt, hfdea_pattern_result *res) {
  memset(res, 0, sizeof *res);
  const hfdea_pattern_options o = opt ? *opt : hfdea_pattern_defaults();
  if (p->n < 1 || p->n > HFDEA_INVERSE_MAX_PARAMETERS || p->m < 1 ||
      !(o.initial_step > 0 && o.initial_step <= 1) || !(o.tolerance > 0))
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "search of %d outputs in %d parameters", p->m, p->n);
  for (int j = 0; j < p->n; j++)
    if (!(x0[j] >= p->bounds[j].min && x0[j] <= p->bounds[j].max))
      HFDEA_ERROR(HFDEA_ERR_INTERNAL, "parameter %d: start %g outside [%g, %g]", j + 1, x0[j],
                  p->bounds[j].min, p->bounds[j].max);
  res->n = p->n;
  res->m = p->m;
  const size_t np = 2 * (size_t)p->n;
  pattern_work w = {p, o, malloc(sizeof(double) * np * p->n),
                    malloc(sizeof(double) * np * p->m), malloc(sizeof(int) * np), 0};
  res->out = malloc(sizeof(double) * p->m);
  int rc = w.xb && w.outb && w.okb && res->out
               ? search(&w, x0, res)
               : hfdea_error_push(HFDEA_ERR_MEMORY, __FILE__, __LINE__, __func__, "search");
  free(w.xb), free(w.outb), free(w.okb);
  return rc;
}

void hfdea_pattern_result_free(hfdea_pattern_result *res) {
  free(res->out), free(res->path_x), free(res->path_out), free(res->path_evaluations);
  memset(res, 0, sizeof *res);
}
