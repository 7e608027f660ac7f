/* Debye terms of one quadrature point (debye_qp.h): the material point's
 * over-polarization energy and relaxation (material/dielectric.c) pushed
 * through the element's sparse B columns, so both models share one
 * assembly. */
#include "fem/debye_qp.h"

#include "hfdea/status.h"

int hfdea_debye_qp(double delta_eps, double tau, const double x[HFDEA_PT_NVAR],
                   const double P[HFDEA_DEBYE_NP], const hfdea_bcol *B, int nloc, double weight,
                   double *r, double g_P[HFDEA_DEBYE_NP], double *K_xx, double *K_xP,
                   double *K_Px) {
  if (nloc > DEBYE_MAX_NLOC) return HFDEA_ERR_INTERNAL;
  hfdea_debye_eval ev;
  const int rc = hfdea_debye_point(delta_eps, x, P, K_xx != NULL, &ev);
  if (rc != HFDEA_OK) return rc;
  for (int m = 0; m < HFDEA_DEBYE_NP; m++) g_P[m] = (P[m] - ev.target[m]) / tau;
  hfdea_bcol_gradient(B, nloc, ev.dpsi, weight, r);
  if (!K_xx) return HFDEA_OK;
  hfdea_bcol_hessian(B, nloc, &ev.d2psi[0][0], weight, K_xx);
  for (int i = 0; i < nloc; i++) {
    for (int m = 0; m < HFDEA_DEBYE_NP; m++) {
      double h = 0, d = 0;
      for (int a = 0; a < B[i].n; a++) {
        h += B[i].coef[a] * ev.d2psi_dxdP[B[i].var[a]][m];
        d += ev.dtarget[m][B[i].var[a]] * B[i].coef[a];
      }
      K_xP[i * HFDEA_DEBYE_NP + m] = weight * h;
      K_Px[m * nloc + i] = -d / tau;
    }
  }
  return HFDEA_OK;
}

int hfdea_debye_qp_energy(double delta_eps, double tau, const double x[HFDEA_PT_NVAR],
                          const double P[HFDEA_DEBYE_NP], double weight, double e[2]) {
  hfdea_debye_eval ev;
  const int rc = hfdea_debye_point(delta_eps, x, P, 0, &ev);
  if (rc != HFDEA_OK) return rc;
  e[0] += weight * ev.psi;
  e[1] += weight * 2.0 * ev.psi / tau;
  return HFDEA_OK;
}
