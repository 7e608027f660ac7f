/* GMRES steps of a Newton–Krylov method on kept factors (static_krylov.h
 * says why).  Modified Gram–Schmidt Arnoldi with Givens rotations (Saad &
 * Schultz's GMRES), right preconditioning with the preconditioned vectors
 * kept (Saad's flexible variant's storage), and directional differences of
 * the residual for the products; no restarts: a step that fills its space
 * returns its best iterate and the caller decides (refresh the factors). */
#include "solver/static_krylov.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "hfdea/status.h"

struct hfdea_nk {
  int max_dim;
  N_Vector *v;   /* max_dim + 1: orthonormal basis (scaled space)        */
  N_Vector *z;   /* max_dim: P⁻¹ of the basis vectors (unscaled)         */
  N_Vector xp;   /* x + σ z                                              */
  N_Vector rp;   /* r(x + σ z), then the work of the basis vector         */
  double *h;     /* (max_dim + 1) x max_dim Hessenberg matrix, by columns */
  double *cs, *sn, *g, *y;
};

/* Column j, row i of the Hessenberg matrix. */
#define H(k, i, j) ((k)->h[(size_t)(j) * (size_t)((k)->max_dim + 1) + (size_t)(i)])

int hfdea_nk_create(N_Vector tmpl, int max_dim, hfdea_nk **out) {
  *out = NULL;
  if (max_dim < 1) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "Krylov dimension %d < 1", max_dim);
  hfdea_nk *k = calloc(1, sizeof *k);
  if (!k) HFDEA_ERROR(HFDEA_ERR_MEMORY, "Newton-Krylov workspace");
  k->max_dim = max_dim;
  const size_t m = (size_t)max_dim;
  k->v = N_VCloneVectorArray(max_dim + 1, tmpl);
  k->z = N_VCloneVectorArray(max_dim, tmpl);
  k->xp = N_VClone(tmpl);
  k->rp = N_VClone(tmpl);
  k->h = calloc((m + 1) * m, sizeof *k->h);
  k->cs = calloc(m, sizeof *k->cs);
  k->sn = calloc(m, sizeof *k->sn);
  k->g = calloc(m + 1, sizeof *k->g);
  k->y = calloc(m, sizeof *k->y);
  if (!k->v || !k->z || !k->xp || !k->rp || !k->h || !k->cs || !k->sn || !k->g || !k->y) {
    hfdea_nk_free(&k);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "Newton-Krylov workspace of %d vectors", 2 * max_dim + 3);
  }
  *out = k;
  return HFDEA_OK;
}

void hfdea_nk_free(hfdea_nk **pk) {
  if (!pk || !*pk) return;
  hfdea_nk *k = *pk;
  if (k->v) N_VDestroyVectorArray(k->v, k->max_dim + 1);
  if (k->z) N_VDestroyVectorArray(k->z, k->max_dim);
  if (k->xp) N_VDestroy(k->xp);
  if (k->rp) N_VDestroy(k->rp);
  free(k->h);
  free(k->cs);
  free(k->sn);
  free(k->g);
  free(k->y);
  free(k);
  *pk = NULL;
}

/* w = scale ⊙ J(x) z by a forward difference of the residual, the
 * increment σ moving no unknown by more than √ε (1 + max |scale ⊙ x|):
 * the truncation and round-off errors balance there.  rx = r(x). */
static int jacobian_times(hfdea_nk *k, const hfdea_nk_ops *ops, N_Vector x, N_Vector rx,
                          N_Vector scale, N_Vector z, N_Vector w) {
  N_VProd(z, scale, w);
  const double zmax = N_VMaxNorm(w);
  N_VProd(x, scale, w);
  const double sigma = sqrt(DBL_EPSILON) * (1.0 + N_VMaxNorm(w)) / zmax;
  N_VLinearSum(1.0, x, sigma, z, k->xp);
  const int rc = ops->residual(ops->user, k->xp, k->rp);
  if (rc != 0) return rc;
  N_VLinearSum(1.0 / sigma, k->rp, -1.0 / sigma, rx, w);
  N_VProd(w, scale, w);
  return 0;
}

/* Arnoldi vector j+1 from column j by modified Gram–Schmidt; the column's
 * Givens rotations; returns |g[j+1]|, the linear residual's norm. */
static double arnoldi_column(hfdea_nk *k, int j) {
  N_Vector w = k->v[j + 1];
  for (int i = 0; i <= j; i++) {
    H(k, i, j) = N_VDotProd(w, k->v[i]);
    N_VLinearSum(1.0, w, -H(k, i, j), k->v[i], w);
  }
  const double hn = sqrt(N_VDotProd(w, w));
  H(k, j + 1, j) = hn;
  if (hn > 0.0) N_VScale(1.0 / hn, w, w);
  for (int i = 0; i < j; i++) { /* the earlier rotations on the new column */
    const double a = H(k, i, j), b = H(k, i + 1, j);
    H(k, i, j) = k->cs[i] * a + k->sn[i] * b;
    H(k, i + 1, j) = -k->sn[i] * a + k->cs[i] * b;
  }
  const double a = H(k, j, j), b = H(k, j + 1, j), rho = hypot(a, b);
  k->cs[j] = rho > 0.0 ? a / rho : 1.0;
  k->sn[j] = rho > 0.0 ? b / rho : 0.0;
  H(k, j, j) = rho;
  H(k, j + 1, j) = 0.0;
  k->g[j + 1] = -k->sn[j] * k->g[j];
  k->g[j] = k->cs[j] * k->g[j];
  return fabs(k->g[j + 1]);
}

int hfdea_nk_step(hfdea_nk *k, const hfdea_nk_ops *ops, N_Vector x, N_Vector r, N_Vector scale,
                  double ratio_target, N_Vector d, int *its, double *ratio) {
  *its = 0;
  *ratio = 1.0;
  N_VConst(0.0, d);
  /* v0 = -scale ⊙ r / β */
  N_VProd(r, scale, k->v[0]);
  const double beta = sqrt(N_VDotProd(k->v[0], k->v[0]));
  if (!(beta > 0.0)) return 0;
  N_VScale(-1.0 / beta, k->v[0], k->v[0]);
  k->g[0] = beta;
  int m = 0;
  while (m < k->max_dim) {
    /* z_m = P⁻¹ (v_m / scale); the product into v[m+1] */
    N_VDiv(k->v[m], scale, k->rp);
    int rc = ops->precondition(ops->user, k->rp, k->z[m]);
    if (rc == 0) rc = jacobian_times(k, ops, x, r, scale, k->z[m], k->v[m + 1]);
    if (rc != 0) return rc;
    const double res = arnoldi_column(k, m);
    m++;
    *ratio = res / beta;
    /* met, or a singular column (nothing more to gain in this space) */
    if (*ratio <= ratio_target || !(H(k, m - 1, m - 1) > 0.0)) break;
  }
  *its = m;
  /* y from the rotated triangle, d = Σ y_i z_i */
  for (int i = m - 1; i >= 0; i--) {
    double s = k->g[i];
    for (int j = i + 1; j < m; j++) s -= H(k, i, j) * k->y[j];
    k->y[i] = H(k, i, i) != 0.0 ? s / H(k, i, i) : 0.0;
  }
  for (int i = 0; i < m; i++) N_VLinearSum(1.0, d, k->y[i], k->z[i], d);
  return 0;
}
