/* The wall element (wall_element.h): static residual and symmetric matrix,
 * and the same with the wall's viscous rate terms for the transient, in
 * one pass over the Gauss points. */
#include "fem/wall_element.h"

#include <math.h>
#include <string.h>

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
  for (int k = 0; k < 9; k++) qp->NoR[k] = qp->N[k] / R;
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

/* The element matrix is the Hessian of the element's enthalpy, hence
 * symmetric: per Gauss point only its upper triangle is accumulated, and it
 * is mirrored once at the end.  B = ∂x/∂(local dof) is never formed: each
 * dof moves at most three point variables, with the coefficients
 *   u_r:  (F_rr, F_rz, F_θθ)  <-  (∂N/∂R, ∂N/∂Z, N/R)
 *   u_z:  (F_zr, F_zz)        <-  (∂N/∂R, ∂N/∂Z)
 *   φ:    (E0_R, E0_Z)        <-  (-∂N/∂R, -∂N/∂Z)
 * so H B (7 x 27) and Bᵀ (H B) are written out per field, in loops over the
 * nine nodes that the compiler vectorizes. */
enum { NQ2 = 27 };

/* HB[v][j] = Σ_b H[v][b] B[b][j] for the 27 displacement/potential dofs. */
static void h_times_b(const double H[HFDEA_PT_NVAR][HFDEA_PT_NVAR], const hfdea_wall_qp *q,
                      double HB[HFDEA_PT_NVAR][NQ2]) {
  for (int v = 0; v < HFDEA_PT_NVAR; v++) {
    const double *h = H[v];
    double *o = HB[v];
    for (int k = 0; k < 9; k++) {
      o[WALL_UR + k] = h[HFDEA_PT_FRR] * q->dNdR[k] + h[HFDEA_PT_FRZ] * q->dNdZ[k] +
                       h[HFDEA_PT_FTT] * q->NoR[k];
      o[WALL_UZ + k] = h[HFDEA_PT_FZR] * q->dNdR[k] + h[HFDEA_PT_FZZ] * q->dNdZ[k];
      o[WALL_PHI + k] = -(h[HFDEA_PT_ER] * q->dNdR[k] + h[HFDEA_PT_EZ] * q->dNdZ[k]);
    }
  }
}

/* Upper triangle (j >= i) of w Bᵀ (H B) into Ke, rows 0 .. 26. */
static void add_btb_upper(double w, const hfdea_wall_qp *q, const double HB[HFDEA_PT_NVAR][NQ2],
                          double *Ke) {
  for (int k = 0; k < 9; k++) {
    const double gr = w * q->dNdR[k], gz = w * q->dNdZ[k], gt = w * q->NoR[k];
    const int i_r = WALL_UR + k, i_z = WALL_UZ + k, i_p = WALL_PHI + k;
    double *row = Ke + (size_t)i_r * WALL_NLOC;
    for (int j = i_r; j < NQ2; j++)
      row[j] += gr * HB[HFDEA_PT_FRR][j] + gz * HB[HFDEA_PT_FRZ][j] + gt * HB[HFDEA_PT_FTT][j];
    row = Ke + (size_t)i_z * WALL_NLOC;
    for (int j = i_z; j < NQ2; j++)
      row[j] += gr * HB[HFDEA_PT_FZR][j] + gz * HB[HFDEA_PT_FZZ][j];
    row = Ke + (size_t)i_p * WALL_NLOC;
    for (int j = i_p; j < NQ2; j++)
      row[j] -= gr * HB[HFDEA_PT_ER][j] + gz * HB[HFDEA_PT_EZ][j];
  }
}

/* The static part at one Gauss point: residual and (Ke) the upper triangle
 * of the symmetric element matrix.  dp_extra (NULL: none) adds to ∂Ψ/∂x in
 * the residual only (the viscous stress of the rate element), p_extra to
 * the pressure rows. */
static int static_point(const hfdea_point_params *prm, const hfdea_wall_qp *q,
                        double body_force, const double x[HFDEA_PT_NVAR], double p,
                        const double *dp_extra, double p_extra, double re[WALL_NLOC],
                        double *Ke) {
  hfdea_point_eval ev;
  int rc = hfdea_point_enthalpy(prm, x, p, Ke != NULL, &ev);
  if (rc != HFDEA_OK) return rc;
  const double w = q->weight;
  double dp[HFDEA_PT_NVAR];
  for (int v = 0; v < HFDEA_PT_NVAR; v++) dp[v] = ev.dpsi[v] + (dp_extra ? dp_extra[v] : 0.0);
  for (int k = 0; k < 9; k++) {
    re[WALL_UR + k] += w * (dp[HFDEA_PT_FRR] * q->dNdR[k] + dp[HFDEA_PT_FRZ] * q->dNdZ[k] +
                            dp[HFDEA_PT_FTT] * q->NoR[k]);
    re[WALL_UZ + k] += w * (dp[HFDEA_PT_FZR] * q->dNdR[k] + dp[HFDEA_PT_FZZ] * q->dNdZ[k] +
                            body_force * q->N[k]);
    re[WALL_PHI + k] -= w * (dp[HFDEA_PT_ER] * q->dNdR[k] + dp[HFDEA_PT_EZ] * q->dNdZ[k]);
  }
  for (int k = 0; k < 4; k++) re[WALL_P + k] += w * q->Np[k] * (ev.dpsi_dp + p_extra);
  if (!Ke) return HFDEA_OK;
  double HB[HFDEA_PT_NVAR][NQ2];
  h_times_b(ev.d2psi, q, HB);
  add_btb_upper(w, q, HB, Ke);
  /* pressure columns: w (∂J/∂x · B)_i Np_k; the rows follow by symmetry */
  const double *dJ = ev.d2psi_dxdp;
  for (int k = 0; k < 9; k++) {
    const double jr = w * (dJ[HFDEA_PT_FRR] * q->dNdR[k] + dJ[HFDEA_PT_FRZ] * q->dNdZ[k] +
                           dJ[HFDEA_PT_FTT] * q->NoR[k]);
    const double jz = w * (dJ[HFDEA_PT_FZR] * q->dNdR[k] + dJ[HFDEA_PT_FZZ] * q->dNdZ[k]);
    /* ∂J/∂E0 = 0: the potential rows have no pressure coupling */
    for (int l = 0; l < 4; l++) {
      Ke[(size_t)(WALL_UR + k) * WALL_NLOC + WALL_P + l] += jr * q->Np[l];
      Ke[(size_t)(WALL_UZ + k) * WALL_NLOC + WALL_P + l] += jz * q->Np[l];
    }
  }
  const double wk = w * ev.d2psi_dp2;
  for (int k = 0; k < 4; k++)
    for (int l = k; l < 4; l++)
      Ke[(size_t)(WALL_P + k) * WALL_NLOC + WALL_P + l] += wk * q->Np[k] * q->Np[l];
  return HFDEA_OK;
}

/* Mirror the accumulated upper triangle into the lower one. */
static void mirror_upper(double *Ke) {
  for (int i = 1; i < WALL_NLOC; i++)
    for (int j = 0; j < i; j++) Ke[(size_t)i * WALL_NLOC + j] = Ke[(size_t)j * WALL_NLOC + i];
}

int hfdea_wall_element(const hfdea_point_params *prm, const hfdea_wall_qp qp[HFDEA_GAUSS_2D],
                       double body_force, const double ue[WALL_NLOC], double re[WALL_NLOC],
                       double *Ke) {
  memset(re, 0, sizeof(double) * WALL_NLOC);
  if (Ke) memset(Ke, 0, sizeof(double) * WALL_NLOC * WALL_NLOC);
  for (int g = 0; g < HFDEA_GAUSS_2D; g++) {
    double x[HFDEA_PT_NVAR], p;
    hfdea_wall_point_state(&qp[g], ue, x, &p);
    int rc = static_point(prm, &qp[g], body_force, x, p, NULL, 0.0, re, Ke);
    if (rc != HFDEA_OK) return rc;
  }
  if (Ke) mirror_upper(Ke);
  return HFDEA_OK;
}

int hfdea_wall_element_potential(const hfdea_point_params *prm,
                                 const hfdea_wall_qp qp[HFDEA_GAUSS_2D],
                                 const double ue[WALL_NLOC], double re_phi[9]) {
  memset(re_phi, 0, sizeof(double) * 9);
  for (int g = 0; g < HFDEA_GAUSS_2D; g++) {
    const hfdea_wall_qp *q = &qp[g];
    double x[HFDEA_PT_NVAR], dE[2];
    hfdea_wall_point_state(q, ue, x, NULL);
    int rc = hfdea_point_electric(prm, x, dE);
    if (rc != HFDEA_OK) return rc;
    /* static_point's potential rows, term for term */
    for (int k = 0; k < 9; k++) re_phi[k] -= q->weight * (dE[0] * q->dNdR[k] + dE[1] * q->dNdZ[k]);
  }
  return HFDEA_OK;
}

/* Ke (full, row-major) += w Bᵀ H B over the displacement dofs for a point
 * matrix H of which only the F block counts (not symmetric), through H B. */
static void add_btb_displacement(double w, const hfdea_wall_qp *q,
                                 const double H[HFDEA_PT_NVAR][HFDEA_PT_NVAR], double *Ke) {
  enum { NF = HFDEA_PT_FTT + 1, NU = 18 }; /* the five F variables come first */
  double HB[NF][NU];
  for (int v = 0; v < NF; v++)
    for (int k = 0; k < 9; k++) {
      HB[v][k] = w * (H[v][HFDEA_PT_FRR] * q->dNdR[k] + H[v][HFDEA_PT_FRZ] * q->dNdZ[k] +
                      H[v][HFDEA_PT_FTT] * q->NoR[k]);
      HB[v][9 + k] = w * (H[v][HFDEA_PT_FZR] * q->dNdR[k] + H[v][HFDEA_PT_FZZ] * q->dNdZ[k]);
    }
  for (int k = 0; k < 9; k++) {
    double *rr = Ke + (size_t)(WALL_UR + k) * WALL_NLOC, *rz = Ke + (size_t)(WALL_UZ + k) * WALL_NLOC;
    for (int j = 0; j < NU; j++) {
      const int col = j < 9 ? WALL_UR + j : WALL_UZ + (j - 9);
      rr[col] += q->dNdR[k] * HB[HFDEA_PT_FRR][j] + q->dNdZ[k] * HB[HFDEA_PT_FRZ][j] +
                 q->NoR[k] * HB[HFDEA_PT_FTT][j];
      rz[col] += q->dNdR[k] * HB[HFDEA_PT_FZR][j] + q->dNdZ[k] * HB[HFDEA_PT_FZZ][j];
    }
  }
}

/* (∂J̇ or ∂J)/∂x · B for the displacement dofs of local node k. */
static void jb(const double d[HFDEA_PT_NVAR], const hfdea_wall_qp *q, int k, double *r,
               double *z) {
  *r = d[HFDEA_PT_FRR] * q->dNdR[k] + d[HFDEA_PT_FRZ] * q->dNdZ[k] + d[HFDEA_PT_FTT] * q->NoR[k];
  *z = d[HFDEA_PT_FZR] * q->dNdR[k] + d[HFDEA_PT_FZZ] * q->dNdZ[k];
}

int hfdea_wall_element_rate(const hfdea_point_params *prm, const hfdea_wall_qp qp[HFDEA_GAUSS_2D],
                            double body_force, const hfdea_wall_damping *damp,
                            const double ue[WALL_NLOC], const double ue_dot[WALL_NLOC],
                            double cj, double re[WALL_NLOC], double *Ke) {
  memset(re, 0, sizeof(double) * WALL_NLOC);
  if (Ke) memset(Ke, 0, sizeof(double) * WALL_NLOC * WALL_NLOC);
  /* the viscous terms are not symmetric: accumulated apart, added after the mirror */
  double Kv[WALL_NLOC * WALL_NLOC];
  if (Ke) memset(Kv, 0, sizeof Kv);
  for (int g = 0; g < HFDEA_GAUSS_2D; g++) {
    const hfdea_wall_qp *q = &qp[g];
    double x[HFDEA_PT_NVAR], rate[HFDEA_PT_NVAR], p;
    hfdea_wall_point_state(q, ue, x, &p);
    hfdea_wall_point_state(q, ue_dot, rate, NULL);
    rate[HFDEA_PT_FRR] -= 1.0; /* Ḟ has no identity part */
    rate[HFDEA_PT_FZZ] -= 1.0;
    rate[HFDEA_PT_FTT] -= 1.0;
    /* Kelvin-Voigt stress in the momentum rows, bulk viscosity κ τ_b J̇ in
     * the pressure rows (p = κ (J - 1 + τ_b J̇)) */
    double P[HFDEA_PT_NVAR], dPdx[HFDEA_PT_NVAR][HFDEA_PT_NVAR];
    double dPdxd[HFDEA_PT_NVAR][HFDEA_PT_NVAR];
    hfdea_point_kelvin_voigt(damp->tau_v, x, rate, P, Ke ? dPdx : NULL, dPdxd);
    double Jdot, dJ[HFDEA_PT_NVAR], dJdot[HFDEA_PT_NVAR];
    hfdea_point_jdot(x, rate, &Jdot, dJ, dJdot);
    int rc = static_point(prm, q, body_force, x, p, P, damp->tau_b * Jdot, re, Ke);
    if (rc != HFDEA_OK) return rc;
    if (!Ke) continue;
    double H[HFDEA_PT_NVAR][HFDEA_PT_NVAR];
    for (int a = 0; a < HFDEA_PT_NVAR; a++)
      for (int b = 0; b < HFDEA_PT_NVAR; b++) H[a][b] = dPdx[a][b] + cj * dPdxd[a][b];
    add_btb_displacement(q->weight, q, H, Kv);
    /* the pressure rows: ∂(τ_b J̇)/∂x + cj ∂(τ_b J̇)/∂ẋ, ∂J̇/∂ẋ = ∂J/∂x */
    double dj[HFDEA_PT_NVAR];
    for (int v = 0; v < HFDEA_PT_NVAR; v++) dj[v] = q->weight * damp->tau_b * (dJdot[v] + cj * dJ[v]);
    for (int k = 0; k < 9; k++) {
      double jr, jz;
      jb(dj, q, k, &jr, &jz);
      for (int l = 0; l < 4; l++) {
        Kv[(size_t)(WALL_P + l) * WALL_NLOC + WALL_UR + k] += q->Np[l] * jr;
        Kv[(size_t)(WALL_P + l) * WALL_NLOC + WALL_UZ + k] += q->Np[l] * jz;
      }
    }
  }
  if (!Ke) return HFDEA_OK;
  mirror_upper(Ke);
  for (int i = 0; i < WALL_NLOC * WALL_NLOC; i++) Ke[i] += Kv[i];
  return HFDEA_OK;
}
