#include "fem/wall_element.h"

#include <math.h>
#include <string.h>

#include "fem/bmatrix.h"

#include "hfdea/status.h"

int hfdea_wall_point_geometry(const double Rn[9], const double Zn[9], double xi, double eta,
                              hfdea_wall_qp *qp) {
  double dxi[9], deta[9];
  hfdea_shape_q2(xi, eta, qp->N, dxi, deta);
  hfdea_shape_q1(xi, eta, qp->Np);
  double R_xi = 0, R_eta = 0, Z_xi = 0, Z_eta = 0, R = 0;
  for (int k = 0; k < 9; k++) {
    R += qp->N[k] * Rn[k];
    R_xi += dxi[k] * Rn[k];
    R_eta += deta[k] * Rn[k];
    Z_xi += dxi[k] * Zn[k];
    Z_eta += deta[k] * Zn[k];
  }
  const double det = R_xi * Z_eta - R_eta * Z_xi;
  if (!(det > 0.0) || !(R > 0.0)) return HFDEA_ERR_INPUT;
  for (int k = 0; k < 9; k++) {
    qp->dNdR[k] = (Z_eta * dxi[k] - Z_xi * deta[k]) / det;
    qp->dNdZ[k] = (-R_eta * dxi[k] + R_xi * deta[k]) / det;
  }
  qp->R = R;
  qp->weight = det * R;
  return HFDEA_OK;
}

int hfdea_wall_geometry(const double Rn[9], const double Zn[9], hfdea_wall_qp qp[HFDEA_GAUSS_2D]) {
  for (int jz = 0; jz < HFDEA_GAUSS_1D; jz++)
    for (int jr = 0; jr < HFDEA_GAUSS_1D; jr++) {
      hfdea_wall_qp *q = &qp[jr + HFDEA_GAUSS_1D * jz];
      int rc = hfdea_wall_point_geometry(Rn, Zn, hfdea_gauss3_x[jr], hfdea_gauss3_x[jz], q);
      if (rc != HFDEA_OK) return rc;
      q->weight *= hfdea_gauss3_w[jr] * hfdea_gauss3_w[jz];
    }
  return HFDEA_OK;
}

void hfdea_wall_point_state(const hfdea_wall_qp *q, const double ue[WALL_NLOC],
                            double x[HFDEA_PT_NVAR], double *p) {
  double ur = 0, urR = 0, urZ = 0, uzR = 0, uzZ = 0, phR = 0, phZ = 0;
  for (int k = 0; k < 9; k++) {
    ur += q->N[k] * ue[WALL_UR + k];
    urR += q->dNdR[k] * ue[WALL_UR + k];
    urZ += q->dNdZ[k] * ue[WALL_UR + k];
    uzR += q->dNdR[k] * ue[WALL_UZ + k];
    uzZ += q->dNdZ[k] * ue[WALL_UZ + k];
    phR += q->dNdR[k] * ue[WALL_PHI + k];
    phZ += q->dNdZ[k] * ue[WALL_PHI + k];
  }
  x[HFDEA_PT_FRR] = 1.0 + urR;
  x[HFDEA_PT_FRZ] = urZ;
  x[HFDEA_PT_FZR] = uzR;
  x[HFDEA_PT_FZZ] = 1.0 + uzZ;
  x[HFDEA_PT_FTT] = 1.0 + ur / q->R;
  x[HFDEA_PT_ER] = -phR;
  x[HFDEA_PT_EZ] = -phZ;
  if (p) {
    double pv = 0;
    for (int k = 0; k < 4; k++) pv += q->Np[k] * ue[WALL_P + k];
    *p = pv;
  }
}

typedef hfdea_bcol bcol;

static void build_b(const hfdea_wall_qp *q, bcol B[27]) {
  for (int k = 0; k < 9; k++) {
    B[WALL_UR + k] = (bcol){3, {HFDEA_PT_FRR, HFDEA_PT_FRZ, HFDEA_PT_FTT},
                            {q->dNdR[k], q->dNdZ[k], q->N[k] / q->R}};
    B[WALL_UZ + k] = (bcol){2, {HFDEA_PT_FZR, HFDEA_PT_FZZ, 0}, {q->dNdR[k], q->dNdZ[k], 0}};
    B[WALL_PHI + k] = (bcol){2, {HFDEA_PT_ER, HFDEA_PT_EZ, 0}, {-q->dNdR[k], -q->dNdZ[k], 0}};
  }
}

int hfdea_wall_element(const hfdea_point_params *prm, const hfdea_wall_qp qp[HFDEA_GAUSS_2D],
                       double body_force, const double ue[WALL_NLOC], double re[WALL_NLOC],
                       double *Ke) {
  enum { NQ2 = 27 };
  memset(re, 0, sizeof(double) * WALL_NLOC);
  if (Ke) memset(Ke, 0, sizeof(double) * WALL_NLOC * WALL_NLOC);
  for (int g = 0; g < HFDEA_GAUSS_2D; g++) {
    const hfdea_wall_qp *q = &qp[g];
    double x[HFDEA_PT_NVAR], p;
    hfdea_wall_point_state(q, ue, x, &p);
    hfdea_point_eval ev;
    int rc = hfdea_point_enthalpy(prm, x, p, Ke != NULL, &ev);
    if (rc != HFDEA_OK) return rc;
    bcol B[NQ2];
    build_b(q, B);
    const double w = q->weight;
    for (int i = 0; i < NQ2; i++) {
      double s = 0;
      for (int a = 0; a < B[i].n; a++) s += B[i].coef[a] * ev.dpsi[B[i].var[a]];
      re[i] += w * s;
    }
    for (int k = 0; k < 9; k++) re[WALL_UZ + k] += w * body_force * q->N[k];
    for (int k = 0; k < 4; k++) re[WALL_P + k] += w * q->Np[k] * ev.dpsi_dp;
    if (!Ke) continue;
    /* HB = H B (7 x 27), dJB = dJᵀ B (27) */
    double HB[HFDEA_PT_NVAR][NQ2], dJB[NQ2];
    for (int j = 0; j < NQ2; j++) {
      dJB[j] = 0;
      for (int v = 0; v < HFDEA_PT_NVAR; v++) {
        double s = 0;
        for (int a = 0; a < B[j].n; a++) s += ev.d2psi[v][B[j].var[a]] * B[j].coef[a];
        HB[v][j] = s;
      }
      for (int a = 0; a < B[j].n; a++) dJB[j] += ev.d2psi_dxdp[B[j].var[a]] * B[j].coef[a];
    }
    for (int i = 0; i < NQ2; i++) {
      double *row = Ke + (size_t)i * WALL_NLOC;
      for (int j = 0; j < NQ2; j++) {
        double s = 0;
        for (int a = 0; a < B[i].n; a++) s += B[i].coef[a] * HB[B[i].var[a]][j];
        row[j] += w * s;
      }
      for (int k = 0; k < 4; k++) {
        const double c = w * dJB[i] * q->Np[k];
        row[WALL_P + k] += c;
        Ke[(size_t)(WALL_P + k) * WALL_NLOC + i] += c;
      }
    }
    for (int k = 0; k < 4; k++)
      for (int l = 0; l < 4; l++)
        Ke[(size_t)(WALL_P + k) * WALL_NLOC + WALL_P + l] += w * ev.d2psi_dp2 * q->Np[k] * q->Np[l];
  }
  return HFDEA_OK;
}
