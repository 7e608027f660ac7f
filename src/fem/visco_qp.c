/* Maxwell-branch terms of one quadrature point (visco_qp.h): the material
 * point's overstress and relaxation (material/viscoelastic.c) pushed through
 * the element's sparse B columns, so both models share one assembly. */
#include "fem/visco_qp.h"

#include "hfdea/status.h"

int hfdea_visco_qp(double G, double tau, const double x[HFDEA_PT_NVAR],
                   const double A[HFDEA_SYM4_N], const hfdea_bcol *B, int nloc, double weight,
                   double *r_u, double g_A[HFDEA_SYM4_N], double *K_uu, double *K_uA,
                   double *K_Au) {
  if (nloc > VISCO_MAX_NLOC) return HFDEA_ERR_INTERNAL;
  hfdea_maxwell_eval ev;
  double cinv[HFDEA_SYM4_N], dcinv[HFDEA_SYM4_N][HFDEA_PT_NVAR];
  int rc = hfdea_maxwell_point(G, x, A, K_uu != NULL, &ev);
  if (rc != HFDEA_OK) return rc;
  rc = hfdea_cbar_inverse(x, cinv, K_uu ? dcinv : NULL);
  if (rc != HFDEA_OK) return rc;
  for (int m = 0; m < HFDEA_SYM4_N; m++) g_A[m] = (A[m] - cinv[m]) / tau;
  hfdea_bcol_gradient(B, nloc, ev.dpsi, weight, r_u);
  if (!K_uu) return HFDEA_OK;
  hfdea_bcol_hessian(B, nloc, &ev.d2psi[0][0], weight, K_uu);
  for (int i = 0; i < nloc; i++) {
    for (int m = 0; m < HFDEA_SYM4_N; m++) {
      double h = 0;
      for (int a = 0; a < B[i].n; a++) h += B[i].coef[a] * ev.d2psi_dA[B[i].var[a]][m];
      K_uA[i * HFDEA_SYM4_N + m] = weight * h;
      double d = 0;
      for (int a = 0; a < B[i].n; a++) d += dcinv[m][B[i].var[a]] * B[i].coef[a];
      K_Au[m * nloc + i] = -d / tau;
    }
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
