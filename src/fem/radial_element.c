#include "fem/radial_element.h"

#include <string.h>

#include "fem/bmatrix.h"

#include "hfdea/status.h"

void hfdea_radial_point_geometry(double R0, double R1, double xi, hfdea_radial_qp *q) {
  double dN[3];
  hfdea_shape_q2_1d(xi, q->N, dN);
  const double jac = 0.5 * (R1 - R0);
  for (int k = 0; k < 3; k++) q->dNdR[k] = dN[k] / jac;
  q->Np[0] = 0.5 * (1.0 - xi);
  q->Np[1] = 0.5 * (1.0 + xi);
  q->R = 0.5 * (R0 + R1) + jac * xi;
  q->weight = jac * q->R;
}

void hfdea_radial_geometry(double R0, double R1, hfdea_radial_qp qp[HFDEA_GAUSS_1D]) {
  for (int g = 0; g < HFDEA_GAUSS_1D; g++) {
    hfdea_radial_point_geometry(R0, R1, hfdea_gauss3_x[g], &qp[g]);
    qp[g].weight *= hfdea_gauss3_w[g];
  }
}

void hfdea_radial_point_state(const hfdea_radial_qp *q, double L0, const double ue[RAD_NLOC],
                              double x[HFDEA_PT_NVAR], double *p) {
  double ur = 0, urR = 0, phR = 0;
  for (int k = 0; k < 3; k++) {
    ur += q->N[k] * ue[RAD_UR + k];
    urR += q->dNdR[k] * ue[RAD_UR + k];
    phR += q->dNdR[k] * ue[RAD_PHI + k];
  }
  x[HFDEA_PT_FRR] = 1.0 + urR;
  x[HFDEA_PT_FRZ] = 0.0;
  x[HFDEA_PT_FZR] = 0.0;
  x[HFDEA_PT_FZZ] = 1.0 - ue[RAD_W] / L0;
  x[HFDEA_PT_FTT] = 1.0 + ur / q->R;
  x[HFDEA_PT_ER] = -phR;
  x[HFDEA_PT_EZ] = 0.0;
  if (p) *p = q->Np[0] * ue[RAD_P] + q->Np[1] * ue[RAD_P + 1];
}

typedef hfdea_bcol bcol;

int hfdea_radial_element(const hfdea_point_params *prm, const hfdea_radial_qp qp[HFDEA_GAUSS_1D],
                         double L0, const double ue[RAD_NLOC], double re[RAD_NLOC], double *Ke) {
  /* columns of B for the non-pressure dofs: u_r(3), φ(3), and w */
  static const int cols[7] = {RAD_UR, RAD_UR + 1, RAD_UR + 2, RAD_PHI, RAD_PHI + 1, RAD_PHI + 2,
                              RAD_W};
  memset(re, 0, sizeof(double) * RAD_NLOC);
  if (Ke) memset(Ke, 0, sizeof(double) * RAD_NLOC * RAD_NLOC);
  for (int g = 0; g < HFDEA_GAUSS_1D; g++) {
    const hfdea_radial_qp *q = &qp[g];
    double x[HFDEA_PT_NVAR], p;
    hfdea_radial_point_state(q, L0, ue, x, &p);
    hfdea_point_eval ev;
    int rc = hfdea_point_enthalpy(prm, x, p, Ke != NULL, &ev);
    if (rc != HFDEA_OK) return rc;
    bcol B[7];
    for (int k = 0; k < 3; k++) {
      B[k] = (bcol){2, {HFDEA_PT_FRR, HFDEA_PT_FTT, 0}, {q->dNdR[k], q->N[k] / q->R, 0}};
      B[3 + k] = (bcol){1, {HFDEA_PT_ER, 0, 0}, {-q->dNdR[k], 0, 0}};
    }
    B[6] = (bcol){1, {HFDEA_PT_FZZ, 0, 0}, {-1.0 / L0, 0, 0}};
    /* L0 ∫ ... R dR: the axial length multiplies every term */
    const double w = q->weight * L0;
    for (int i = 0; i < 7; i++) {
      double s = 0, sj = 0;
      for (int a = 0; a < B[i].n; a++) {
        s += B[i].coef[a] * ev.dpsi[B[i].var[a]];
        sj += B[i].coef[a] * ev.d2psi_dxdp[B[i].var[a]];
      }
      re[cols[i]] += w * s;
      if (!Ke) continue;
      for (int j = 0; j < 7; j++) {
        double h = 0;
        for (int a = 0; a < B[i].n; a++)
          for (int b = 0; b < B[j].n; b++)
            h += B[i].coef[a] * ev.d2psi[B[i].var[a]][B[j].var[b]] * B[j].coef[b];
        Ke[cols[i] * RAD_NLOC + cols[j]] += w * h;
      }
      for (int k = 0; k < 2; k++) {
        Ke[cols[i] * RAD_NLOC + RAD_P + k] += w * sj * q->Np[k];
        Ke[(RAD_P + k) * RAD_NLOC + cols[i]] += w * sj * q->Np[k];
      }
    }
    for (int k = 0; k < 2; k++) {
      re[RAD_P + k] += w * q->Np[k] * ev.dpsi_dp;
      if (Ke)
        for (int l = 0; l < 2; l++)
          Ke[(RAD_P + k) * RAD_NLOC + RAD_P + l] += w * ev.d2psi_dp2 * q->Np[k] * q->Np[l];
    }
  }
  return HFDEA_OK;
}
