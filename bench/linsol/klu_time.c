/* KLU timed as the static solver runs it (klu_time.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <klu.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "klu_time.h"

int bench_load_scenario(const char *path, hfdea_scenario **out) {
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  const int rc = hfdea_scenario_load(path, NULL, 0, out, diag);
  if (rc != HFDEA_OK) hfdea_diagnostics_print(diag, stderr);
  hfdea_diagnostics_free(&diag);
  return rc;
}

void bench_keep_min(double *best, double t) {
  if (!(*best > 0.0) || t < *best) *best = t;
}

double bench_residual(const bench_csc *A, const double *x, const double *b) {
  double *r = calloc((size_t)A->n, sizeof(double)), m = 0.0, bm = 0.0;
  for (int j = 0; j < A->n; j++)
    for (int k = A->p[j]; k < A->p[j + 1]; k++) r[A->i[k]] += A->x[k] * x[j];
  for (int i = 0; i < A->n; i++) {
    m = fmax(m, fabs(r[i] - b[i]));
    bm = fmax(bm, fabs(b[i]));
  }
  free(r);
  return m / bm;
}

void bench_klu_run(const bench_csc *A, const double *b, const int *perm, int repeat,
                   bench_timing *t) {
  klu_common c;
  klu_defaults(&c);
  c.ordering = 0;
  double *x = malloc(sizeof(double) * (size_t)A->n);
  memset(t, 0, sizeof *t);
  for (int r = 0; r < repeat; r++) {
    double t0 = hfdea_wall_clock();
    klu_symbolic *S = perm ? klu_analyze_given(A->n, A->p, A->i, (int *)perm, (int *)perm, &c)
                           : klu_analyze(A->n, A->p, A->i, &c);
    bench_keep_min(&t->analyze, hfdea_wall_clock() - t0);
    t0 = hfdea_wall_clock();
    klu_numeric *N = klu_factor(A->p, A->i, A->x, S, &c);
    bench_keep_min(&t->factor, hfdea_wall_clock() - t0);
    t0 = hfdea_wall_clock();
    klu_refactor(A->p, A->i, A->x, S, N, &c);
    bench_keep_min(&t->refactor, hfdea_wall_clock() - t0);
    memcpy(x, b, sizeof(double) * (size_t)A->n);
    t0 = hfdea_wall_clock();
    klu_solve(S, N, A->n, 1, x, &c);
    bench_keep_min(&t->solve, hfdea_wall_clock() - t0);
    t->fill = (long)(N->lnz + N->unz + N->nzoff);
    klu_free_numeric(&N, &c);
    klu_free_symbolic(&S, &c);
  }
  t->residual = bench_residual(A, x, b);
  free(x);
}
