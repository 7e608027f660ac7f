/* The multigrid prototype's sparse kernels (mg.h): CSR products, residuals,
 * the transpose and the product C = A B in two passes.  The Galerkin
 * operators have a pattern fixed by the mesh, so the product's symbolic
 * pass (Gustavson's, one marker per column, rows then sorted) runs once
 * and the numeric pass, a dense accumulator over the row's known pattern,
 * runs per Jacobian. */
#include <stdlib.h>
#include <string.h>

#include "mg.h"

void mg_csr_free(mg_csr *a) {
  free(a->p);
  free(a->j);
  free(a->x);
  memset(a, 0, sizeof *a);
}

void mg_csr_apply(const mg_csr *a, const double *x, double *y) {
  for (int i = 0; i < a->n; i++) {
    double s = 0.0;
    for (int k = a->p[i]; k < a->p[i + 1]; k++) s += a->x[k] * x[a->j[k]];
    y[i] = s;
  }
}

void mg_csr_residual(const mg_csr *a, const double *x, const double *b, double *r) {
  for (int i = 0; i < a->n; i++) {
    double s = b[i];
    for (int k = a->p[i]; k < a->p[i + 1]; k++) s -= a->x[k] * x[a->j[k]];
    r[i] = s;
  }
}

static int cmp_int(const void *a, const void *b) {
  const int x = *(const int *)a, y = *(const int *)b;
  return (x > y) - (x < y);
}

int mg_spgemm_symbolic(const mg_csr *a, const mg_csr *b, mg_csr *c) {
  memset(c, 0, sizeof *c);
  c->n = a->n;
  c->m = b->m;
  int *mark = malloc(sizeof(int) * (size_t)(b->m > 0 ? b->m : 1));
  c->p = malloc(sizeof(int) * (size_t)(a->n + 1));
  if (!mark || !c->p) goto fail;
  for (int q = 0; q < b->m; q++) mark[q] = -1;
  /* first pass: the count of each row */
  long nnz = 0;
  c->p[0] = 0;
  for (int i = 0; i < a->n; i++) {
    for (int k = a->p[i]; k < a->p[i + 1]; k++) {
      const int r = a->j[k];
      for (int l = b->p[r]; l < b->p[r + 1]; l++)
        if (mark[b->j[l]] != i) {
          mark[b->j[l]] = i;
          nnz++;
        }
    }
    c->p[i + 1] = (int)nnz;
  }
  c->j = malloc(sizeof(int) * (size_t)(nnz > 0 ? nnz : 1));
  c->x = calloc((size_t)(nnz > 0 ? nnz : 1), sizeof(double));
  if (!c->j || !c->x) goto fail;
  for (int q = 0; q < b->m; q++) mark[q] = -1;
  for (int i = 0; i < a->n; i++) {
    int t = c->p[i];
    for (int k = a->p[i]; k < a->p[i + 1]; k++) {
      const int r = a->j[k];
      for (int l = b->p[r]; l < b->p[r + 1]; l++)
        if (mark[b->j[l]] != i) {
          mark[b->j[l]] = i;
          c->j[t++] = b->j[l];
        }
    }
    qsort(c->j + c->p[i], (size_t)(c->p[i + 1] - c->p[i]), sizeof(int), cmp_int);
  }
  free(mark);
  return 0;
fail:
  free(mark);
  mg_csr_free(c);
  return -1;
}

/* The accumulator is indexed by column; it is zero between rows, since
 * each row reads back and clears exactly the entries its pattern holds. */
int mg_spgemm_numeric(const mg_csr *a, const mg_csr *b, mg_csr *c) {
  double *acc = calloc((size_t)(b->m > 0 ? b->m : 1), sizeof(double));
  if (!acc) return -1;
  for (int i = 0; i < a->n; i++) {
    for (int k = a->p[i]; k < a->p[i + 1]; k++) {
      const int r = a->j[k];
      const double v = a->x[k];
      for (int l = b->p[r]; l < b->p[r + 1]; l++) acc[b->j[l]] += v * b->x[l];
    }
    for (int t = c->p[i]; t < c->p[i + 1]; t++) {
      c->x[t] = acc[c->j[t]];
      acc[c->j[t]] = 0.0;
    }
  }
  free(acc);
  return 0;
}

int mg_csr_transpose(const mg_csr *a, mg_csr *t) {
  memset(t, 0, sizeof *t);
  t->n = a->m;
  t->m = a->n;
  const int nnz = a->p[a->n];
  t->p = calloc((size_t)a->m + 1, sizeof(int));
  t->j = malloc(sizeof(int) * (size_t)(nnz > 0 ? nnz : 1));
  t->x = malloc(sizeof(double) * (size_t)(nnz > 0 ? nnz : 1));
  if (!t->p || !t->j || !t->x) {
    mg_csr_free(t);
    return -1;
  }
  for (int k = 0; k < nnz; k++) t->p[a->j[k] + 1]++;
  for (int q = 0; q < a->m; q++) t->p[q + 1] += t->p[q];
  int *next = malloc(sizeof(int) * (size_t)(a->m > 0 ? a->m : 1));
  if (!next) {
    mg_csr_free(t);
    return -1;
  }
  memcpy(next, t->p, sizeof(int) * (size_t)a->m);
  for (int i = 0; i < a->n; i++) /* rows in order: each column's entries come sorted */
    for (int k = a->p[i]; k < a->p[i + 1]; k++) {
      const int d = next[a->j[k]]++;
      t->j[d] = i;
      t->x[d] = a->x ? a->x[k] : 0.0;
    }
  free(next);
  return 0;
}
