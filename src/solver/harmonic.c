#include "solver/harmonic.h"

#include <klu.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/status.h"

_Static_assert(sizeof(SuiteSparse_long) == sizeof(hfdea_index),
               "KLU's long index must be SUNDIALS' 64-bit index");
_Static_assert(sizeof(double complex) == 2 * sizeof(double),
               "KLU's complex layout is interleaved (re, im) pairs");

struct hfdea_harmonic {
  SuiteSparse_long n, nnz;
  SuiteSparse_long *colptr, *rowval;
  double *J0, *J1;
  double complex *A; /* J0 + iω J1, interleaved for klu_zl_* */
  klu_l_common common;
  klu_l_symbolic *symbolic;
  klu_l_numeric *numeric;
  hfdea_harmonic_stats stats;
};

int hfdea_harmonic_create(hfdea_index n, const hfdea_index *colptr, const hfdea_index *rowval,
                          const double *J0, const double *J1, hfdea_harmonic **out) {
  *out = NULL;
  hfdea_harmonic *h = calloc(1, sizeof *h);
  if (!h) HFDEA_ERROR(HFDEA_ERR_MEMORY, "harmonic solver");
  const hfdea_index nnz = colptr[n];
  h->n = n;
  h->nnz = nnz;
  h->colptr = malloc(sizeof(SuiteSparse_long) * (size_t)(n + 1));
  h->rowval = malloc(sizeof(SuiteSparse_long) * (size_t)(nnz ? nnz : 1));
  h->J0 = malloc(sizeof(double) * (size_t)(nnz ? nnz : 1));
  h->J1 = malloc(sizeof(double) * (size_t)(nnz ? nnz : 1));
  h->A = malloc(sizeof(double complex) * (size_t)(nnz ? nnz : 1));
  if (!h->colptr || !h->rowval || !h->J0 || !h->J1 || !h->A) {
    hfdea_harmonic_free(&h);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "harmonic solver (%ld entries)", (long)nnz);
  }
  memcpy(h->colptr, colptr, sizeof(SuiteSparse_long) * (size_t)(n + 1));
  memcpy(h->rowval, rowval, sizeof(SuiteSparse_long) * (size_t)nnz);
  memcpy(h->J0, J0, sizeof(double) * (size_t)nnz);
  memcpy(h->J1, J1, sizeof(double) * (size_t)nnz);
  klu_l_defaults(&h->common);
  h->symbolic = klu_l_analyze(h->n, h->colptr, h->rowval, &h->common);
  if (!h->symbolic) {
    const int status = (int)h->common.status;
    hfdea_harmonic_free(&h);
    HFDEA_ERROR(status == KLU_OUT_OF_MEMORY ? HFDEA_ERR_MEMORY : HFDEA_ERR_INTERNAL,
                "KLU symbolic analysis failed (status %d)", status);
  }
  h->stats.analyses = 1;
  h->stats.n = (long)n;
  h->stats.nnz = (long)nnz;
  h->stats.blocks = (long)h->symbolic->nblocks;
  *out = h;
  return HFDEA_OK;
}

int hfdea_harmonic_factor(hfdea_harmonic *h, double omega) {
  const double t0 = hfdea_wall_clock();
  for (SuiteSparse_long k = 0; k < h->nnz; k++) h->A[k] = h->J0[k] + I * omega * h->J1[k];
  if (h->numeric) klu_zl_free_numeric(&h->numeric, &h->common);
  h->numeric = klu_zl_factor(h->colptr, h->rowval, (double *)h->A, h->symbolic, &h->common);
  h->stats.factor_seconds += hfdea_wall_clock() - t0;
  if (!h->numeric) {
    if (h->common.status == KLU_OUT_OF_MEMORY)
      HFDEA_ERROR(HFDEA_ERR_MEMORY, "KLU complex factorization at %g rad/s", omega);
    HFDEA_ERROR(HFDEA_ERR_SOLVER,
                "the linearized system is singular at ω = %.9g rad/s (an undamped resonance "
                "or an unconstrained motion; add damping or move the frequency)", omega);
  }
  h->stats.factorizations++;
  h->stats.factor_nnz = (long)(h->numeric->lnz + h->numeric->unz + h->numeric->nzoff);
  if (klu_zl_rcond(h->symbolic, h->numeric, &h->common)) h->stats.rcond = h->common.rcond;
  return HFDEA_OK;
}

int hfdea_harmonic_solve(hfdea_harmonic *h, double complex *b) {
  if (!h->numeric) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "harmonic solve before a factorization");
  const double t0 = hfdea_wall_clock();
  const int ok = (int)klu_zl_solve(h->symbolic, h->numeric, h->n, 1, (double *)b, &h->common);
  h->stats.solve_seconds += hfdea_wall_clock() - t0;
  if (!ok) HFDEA_ERROR(HFDEA_ERR_SOLVER, "KLU complex solve failed (status %d)",
                       (int)h->common.status);
  h->stats.solves++;
  return HFDEA_OK;
}

void hfdea_harmonic_get_stats(const hfdea_harmonic *h, hfdea_harmonic_stats *st) {
  *st = h->stats;
}

void hfdea_harmonic_free(hfdea_harmonic **ptr) {
  if (!ptr || !*ptr) return;
  hfdea_harmonic *h = *ptr;
  if (h->numeric) klu_zl_free_numeric(&h->numeric, &h->common);
  if (h->symbolic) klu_l_free_symbolic(&h->symbolic, &h->common);
  free(h->colptr);
  free(h->rowval);
  free(h->J0);
  free(h->J1);
  free(h->A);
  free(h);
  *ptr = NULL;
}
