/* Maxwell-branch terms of one quadrature point (visco_qp.h): the material
 * point's overstress and relaxation (material/viscoelastic.c) pushed through
 * the element's sparse B columns, so both models share one assembly.
 *
 * All of a point's branches are done at once.  Ψ_v = (G/2)(J^(-2/3) A : C - 3)
 * is linear in G A, so the branches' summed overstress, and its tangent, are
 * those of one branch with G = 1 and A = Σ G_k A_k; ∂²Ψ_v/∂F∂A_k is G_k times
 * a matrix that does not depend on A, and C̄⁻¹ does not depend on the branch.
 * One point evaluation and one Bᵀ product serve every branch. */
#include "fem/visco_qp.h"

#include "hfdea/status.h"

int hfdea_visco_qp(int n_branches, const double *G, const double *tau,
                   const double x[HFDEA_PT_NVAR], const double *A, const hfdea_bcol *B, int nloc,
                   double weight, double *r_u, double *g_A, double *K_uu, double *blocks) {
  if (nloc > VISCO_MAX_NLOC) return HFDEA_ERR_INTERNAL;
  double A_sum[HFDEA_SYM4_N] = {0};
  for (int k = 0; k < n_branches; k++)
    for (int m = 0; m < HFDEA_SYM4_N; m++) A_sum[m] += G[k] * A[k * HFDEA_SYM4_N + m];
  const double unit_modulus = 1.0; /* G is folded into A_sum */
  hfdea_maxwell_eval ev;
  int rc = hfdea_maxwell_point(unit_modulus, x, A_sum, K_uu != NULL, &ev);
  if (rc != HFDEA_OK) return rc;
  double cinv[HFDEA_SYM4_N], dcinv[HFDEA_SYM4_N][HFDEA_PT_NVAR];
  if (g_A) {
    rc = hfdea_cbar_inverse(x, cinv, K_uu ? dcinv : NULL);
    if (rc != HFDEA_OK) return rc;
    for (int k = 0; k < n_branches; k++)
      for (int m = 0; m < HFDEA_SYM4_N; m++)
        g_A[k * HFDEA_SYM4_N + m] = (A[k * HFDEA_SYM4_N + m] - cinv[m]) / tau[k];
  }
  hfdea_bcol_gradient(B, nloc, ev.dpsi, weight, r_u);
  if (!K_uu) return HFDEA_OK;
  if (!g_A) return HFDEA_ERR_INTERNAL; /* the blocks need ∂C̄⁻¹/∂F */
  hfdea_bcol_hessian(B, nloc, &ev.d2psi[0][0], weight, K_uu);
  /* the unit-modulus, unit-time blocks, scaled per branch below */
  double uA[VISCO_MAX_NLOC * HFDEA_SYM4_N], Au[HFDEA_SYM4_N * VISCO_MAX_NLOC];
  for (int i = 0; i < nloc; i++) {
    for (int m = 0; m < HFDEA_SYM4_N; m++) {
      double h = 0;
      for (int a = 0; a < B[i].n; a++) h += B[i].coef[a] * ev.d2psi_dA[B[i].var[a]][m];
      uA[i * HFDEA_SYM4_N + m] = weight * h;
      double d = 0;
      for (int a = 0; a < B[i].n; a++) d += dcinv[m][B[i].var[a]] * B[i].coef[a];
      Au[m * nloc + i] = -d;
    }
  }
  const int nblock = HFDEA_VISCO_BLOCK(nloc);
  for (int k = 0; k < n_branches; k++) {
    double *K_uA = blocks + k * nblock, *K_Au = K_uA + nloc * HFDEA_SYM4_N;
    double *K_AA = K_Au + HFDEA_SYM4_N * nloc;
    for (int c = 0; c < nloc * HFDEA_SYM4_N; c++) {
      K_uA[c] = G[k] * uA[c];
      K_Au[c] = Au[c] / tau[k];
    }
    for (int m = 0; m < HFDEA_SYM4_N; m++) K_AA[m] = 1.0 / tau[k];
  }
  return HFDEA_OK;
}
int hfdea_visco_qp_energy(double G, double tau, const double x[HFDEA_PT_NVAR],
                          const double A[HFDEA_SYM4_N], double weight, double e[2]) {
  hfdea_maxwell_eval ev;
  const int rc = hfdea_maxwell_point(G, x, A, 0, &ev);
  if (rc != HFDEA_OK) return rc;
  e[0] += weight * ev.psi;
  e[1] += weight * ev.psi / tau;
  return HFDEA_OK;
}
