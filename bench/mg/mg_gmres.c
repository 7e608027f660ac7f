/* Restarted GMRES right-preconditioned by the multigrid V-cycle (mg.h).
 * Modified Gram–Schmidt and Givens rotations, as in SUNDIALS' SPGMR; the
 * preconditioned directions z_k = M⁻¹ v_k are kept (one vector more per
 * iteration) so the update x += Z y costs no extra V-cycle.  Convergence
 * is decided on the true residual b - A x, recomputed when the rotations'
 * estimate says the tolerance is met and at every restart. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mg.h"

static double dot(int n, const double *a, const double *b) {
  double s = 0.0;
  for (int i = 0; i < n; i++) s += a[i] * b[i];
  return s;
}

/* One cycle of at most `restart` iterations on r (overwritten) from x. */
static int gmres_cycle(mg_hierarchy *h, double *x, double *r, double beta, double target,
                       int restart, int budget, double *V, double *Z, double *H, double *g,
                       double *cs, double *sn, double bn, double *history) {
  const mg_csr *A = mg_fine_operator(h);
  const int n = A->n, m1 = restart + 1;
  for (int i = 0; i < n; i++) V[i] = r[i] / beta;
  memset(g, 0, sizeof(double) * (size_t)m1);
  g[0] = beta;
  int k = 0;
  while (k < restart && k < budget) {
    double *v = V + (size_t)k * (size_t)n, *z = Z + (size_t)k * (size_t)n;
    double *w = V + (size_t)(k + 1) * (size_t)n;
    mg_vcycle(h, v, z);
    mg_csr_apply(A, z, w);
    for (int i = 0; i <= k; i++) { /* modified Gram–Schmidt */
      const double hik = dot(n, w, V + (size_t)i * (size_t)n);
      H[i + (size_t)m1 * k] = hik;
      for (int q = 0; q < n; q++) w[q] -= hik * V[(size_t)i * (size_t)n + q];
    }
    const double hn = sqrt(dot(n, w, w));
    for (int q = 0; q < n && hn > 0.0; q++) w[q] /= hn;
    for (int i = 0; i < k; i++) { /* the earlier rotations */
      const double a = H[i + (size_t)m1 * k], b = H[i + 1 + (size_t)m1 * k];
      H[i + (size_t)m1 * k] = cs[i] * a + sn[i] * b;
      H[i + 1 + (size_t)m1 * k] = -sn[i] * a + cs[i] * b;
    }
    const double a = H[k + (size_t)m1 * k], den = hypot(a, hn);
    cs[k] = den > 0.0 ? a / den : 1.0;
    sn[k] = den > 0.0 ? hn / den : 0.0;
    H[k + (size_t)m1 * k] = den;
    g[k + 1] = -sn[k] * g[k];
    g[k] = cs[k] * g[k];
    k++;
    if (history) history[k - 1] = fabs(g[k]) / bn;
    if (fabs(g[k]) <= target || hn == 0.0) break;
  }
  for (int i = k - 1; i >= 0; i--) { /* back substitution: y in g */
    double s = g[i];
    for (int q = i + 1; q < k; q++) s -= H[i + (size_t)m1 * q] * g[q];
    g[i] = s / H[i + (size_t)m1 * i];
  }
  for (int i = 0; i < k; i++)
    for (int q = 0; q < n; q++) x[q] += g[i] * Z[(size_t)i * (size_t)n + q];
  return k;
}

int mg_gmres(mg_hierarchy *h, const double *b, double *x, int restart, double rtol, int max_it,
             int *its, double *relres, double *history) {
  const mg_csr *A = mg_fine_operator(h);
  const int n = A->n, m1 = restart + 1;
  double *V = malloc(sizeof(double) * (size_t)n * (size_t)m1);
  double *Z = malloc(sizeof(double) * (size_t)n * (size_t)restart);
  double *r = malloc(sizeof(double) * (size_t)n);
  double *H = malloc(sizeof(double) * (size_t)m1 * (size_t)restart);
  double *g = malloc(sizeof(double) * (size_t)m1), *cs = malloc(sizeof(double) * (size_t)m1);
  double *sn = malloc(sizeof(double) * (size_t)m1);
  int rc = -1;
  *its = 0;
  *relres = 1.0;
  if (!V || !Z || !r || !H || !g || !cs || !sn) goto done;
  memset(x, 0, sizeof(double) * (size_t)n);
  const double bn = sqrt(dot(n, b, b));
  rc = 0;
  if (bn == 0.0) {
    *relres = 0.0;
    goto done;
  }
  memcpy(r, b, sizeof(double) * (size_t)n);
  double beta = bn;
  while (beta > rtol * bn && *its < max_it) {
    *its += gmres_cycle(h, x, r, beta, rtol * bn, restart, max_it - *its, V, Z, H, g, cs, sn, bn,
                        history ? history + *its : NULL);
    mg_csr_residual(A, x, b, r);
    beta = sqrt(dot(n, r, r));
  }
  *relres = beta / bn;
  rc = beta <= rtol * bn ? 0 : 1;
done:
  free(V);
  free(Z);
  free(r);
  free(H);
  free(g);
  free(cs);
  free(sn);
  return rc;
}
