/* Debye dielectric relaxation at an axisymmetric material point: one term's
 * over-polarization energy with its exact derivatives, and the polarization
 * it relaxes to.
 *
 * The enthalpy (per reference volume; docs/dielectric-relaxation.md).  Each
 * Debye term k adds a nominal polarization P_k (a reference-configuration
 * vector, like D0 = J F⁻¹ d; here (P_R, P_Z)) to the ideal dielectric of
 * permittivity ε∞:
 *   Ψ = W(F) + p (J - 1) - p²/2κ - (ε∞/2) f
 *       - Σ_k [ P_k · E0 - (1/(2 Δε_k J)) P_k · C P_k ],
 *   f = J C⁻¹ : (E0 ⊗ E0),
 * so D0 = -∂Ψ/∂E0 = ε∞ J C⁻¹ E0 + Σ P_k, and the stress ∂Ψ/∂F follows the
 * polarized state through J⁻¹ P·CP.  The force on P_k, -∂Ψ/∂P_k =
 * E0 - J⁻¹ C P_k/Δε_k, drives
 *   Ṗ_k = (Δε_k J C⁻¹/τ_k)(-∂Ψ/∂P_k) = (Δε_k J C⁻¹ E0 - P_k)/τ_k,
 * with the dissipation (Δε_k J/τ_k) X·C⁻¹X >= 0 (X the force): a small
 * field gives P̂_k = Δε_k Ê/(1 + iωτ_k), the Debye law.  Minimizing Ψ over
 * P_k (Ψ is convex in it) gives P_k = Δε_k J C⁻¹ E0 and the ideal dielectric
 * of the static permittivity ε_s = ε∞ + Σ Δε_k, so the models' static
 * equations carry ε_s and every term adds the non-negative
 *   Ψ_D = (1/(2 Δε J)) (P - Δε d) · C (P - Δε d),   d = J C⁻¹ E0,
 *       = P·CP/(2 Δε J) - P · E0 + (Δε/2) f,
 * which vanishes in the relaxed state (as a Maxwell branch's overstress
 * energy does): the static state is exactly the long-time limit.
 *
 * With F = [[a, b], [c, d]] (rows r, z; columns R, Z) acting on (P_R, P_Z):
 * P·CP = u² + v², u = a P_R + b P_Z, v = c P_R + d P_Z; J = t (ad - bc). */
#include <math.h>
#include <string.h>

#include "hfdea/status.h"
#include "material/material.h"
#include "material/point_algebra_impl.h"

enum { NV = HFDEA_PT_NVAR, A_ = HFDEA_PT_FRR, B_ = HFDEA_PT_FRZ, C_ = HFDEA_PT_FZR,
       D_ = HFDEA_PT_FZZ, T_ = HFDEA_PT_FTT, ER_ = HFDEA_PT_ER, EZ_ = HFDEA_PT_EZ,
       NP = HFDEA_DEBYE_NP, NX = NV + NP /* the point variables, then P */ };

typedef double vec9[NX];
typedef double mat9[NX][NX];

static void outer9(mat9 H, double s, const vec9 u, const vec9 v) {
  for (int i = 0; i < NX; i++)
    for (int j = 0; j < NX; j++) H[i][j] += s * (u[i] * v[j] + v[i] * u[j]);
}

/* S = |F P|² on the 9 variables (x, P): value, gradient, Hessian. */
static double pcp(const double x[NV], const double P[NP], vec9 dS, mat9 HS) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_];
  const double u = a * P[0] + b * P[1], v = c * P[0] + d * P[1];
  vec9 du = {0}, dv = {0};
  du[A_] = P[0]; du[B_] = P[1]; du[NV] = a; du[NV + 1] = b;
  dv[C_] = P[0]; dv[D_] = P[1]; dv[NV] = c; dv[NV + 1] = d;
  for (int i = 0; i < NX; i++) dS[i] = 2.0 * (u * du[i] + v * dv[i]);
  if (HS) {
    memset(HS, 0, sizeof(mat9));
    outer9(HS, 1.0, du, du); /* 2 du du + 2 dv dv */
    outer9(HS, 1.0, dv, dv);
    HS[A_][NV] += 2.0 * u; HS[NV][A_] += 2.0 * u;
    HS[B_][NV + 1] += 2.0 * u; HS[NV + 1][B_] += 2.0 * u;
    HS[C_][NV] += 2.0 * v; HS[NV][C_] += 2.0 * v;
    HS[D_][NV + 1] += 2.0 * v; HS[NV + 1][D_] += 2.0 * v;
  }
  return u * u + v * v;
}

/* g = 1/J on the 9 variables. */
static double inv_j(const double x[NV], vec9 dg, mat9 Hg) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_], t = x[T_];
  const double j2 = a * d - b * c, J = t * j2;
  vec9 dJ = {0};
  dJ[A_] = t * d; dJ[B_] = -t * c; dJ[C_] = -t * b; dJ[D_] = t * a; dJ[T_] = j2;
  for (int i = 0; i < NX; i++) dg[i] = -dJ[i] / (J * J);
  if (Hg) {
    memset(Hg, 0, sizeof(mat9));
    outer9(Hg, 1.0 / (J * J * J), dJ, dJ); /* 2 J⁻³ dJ dJ */
    const double s = -1.0 / (J * J);       /* - J⁻² HJ */
    Hg[A_][D_] += s * t; Hg[D_][A_] += s * t;
    Hg[B_][C_] -= s * t; Hg[C_][B_] -= s * t;
    Hg[A_][T_] += s * d; Hg[T_][A_] += s * d;
    Hg[B_][T_] -= s * c; Hg[T_][B_] -= s * c;
    Hg[C_][T_] -= s * b; Hg[T_][C_] -= s * b;
    Hg[D_][T_] += s * a; Hg[T_][D_] += s * a;
  }
  return 1.0 / J;
}

int hfdea_debye_point(double delta_eps, const double x[HFDEA_PT_NVAR],
                      const double P[HFDEA_DEBYE_NP], int want_hessian, hfdea_debye_eval *out) {
  if (!(x[T_] > 0.0) || !(x[A_] * x[D_] - x[B_] * x[C_] > 0.0)) return HFDEA_RECOVERABLE_INVERTED;
  vec9 dS, dg;
  mat9 HS, Hg;
  const double S = pcp(x, P, dS, want_hessian ? HS : NULL);
  const double g = inv_j(x, dg, want_hessian ? Hg : NULL);
  double f;
  vec7 df;
  mat7 Hf;
  hfdea_field_invariant(x, 1, &f, df, Hf); /* its Hessian is the target's gradient */
  const double k1 = 0.5 / delta_eps, k3 = 0.5 * delta_eps;
  /* Ψ_D = k1 S g - P·E0 + k3 f */
  vec9 dpsi;
  for (int i = 0; i < NX; i++) dpsi[i] = k1 * (g * dS[i] + S * dg[i]);
  dpsi[ER_] -= P[0];
  dpsi[EZ_] -= P[1];
  dpsi[NV] -= x[ER_];
  dpsi[NV + 1] -= x[EZ_];
  for (int i = 0; i < NV; i++) dpsi[i] += k3 * df[i];
  out->psi = k1 * S * g - P[0] * x[ER_] - P[1] * x[EZ_] + k3 * f;
  for (int i = 0; i < NV; i++) out->dpsi[i] = dpsi[i];
  for (int m = 0; m < NP; m++) out->dpsi_dP[m] = dpsi[NV + m];
  /* the relaxed polarization Δε d, d = J C⁻¹ E0 = ½ ∂f/∂E0, and ∂/∂x */
  for (int m = 0; m < NP; m++) {
    out->target[m] = delta_eps * 0.5 * df[ER_ + m];
    for (int i = 0; i < NV; i++) out->dtarget[m][i] = delta_eps * 0.5 * Hf[ER_ + m][i];
  }
  if (!want_hessian) return HFDEA_OK;
  mat9 H;
  for (int i = 0; i < NX; i++)
    for (int j = 0; j < NX; j++)
      H[i][j] = k1 * (g * HS[i][j] + S * Hg[i][j] + dS[i] * dg[j] + dg[i] * dS[j]);
  H[ER_][NV] -= 1.0; H[NV][ER_] -= 1.0;
  H[EZ_][NV + 1] -= 1.0; H[NV + 1][EZ_] -= 1.0;
  for (int i = 0; i < NV; i++)
    for (int j = 0; j < NV; j++) out->d2psi[i][j] = H[i][j] + k3 * Hf[i][j];
  /* exactly symmetric, as the global Jacobian should be */
  for (int i = 0; i < NV; i++)
    for (int j = i + 1; j < NV; j++)
      out->d2psi[i][j] = out->d2psi[j][i] = 0.5 * (out->d2psi[i][j] + out->d2psi[j][i]);
  for (int i = 0; i < NV; i++)
    for (int m = 0; m < NP; m++) out->d2psi_dxdP[i][m] = H[i][NV + m];
  return HFDEA_OK;
}

int hfdea_debye_relaxed(double delta_eps, const double x[HFDEA_PT_NVAR],
                        double P[HFDEA_DEBYE_NP]) {
  if (!(x[T_] > 0.0) || !(x[A_] * x[D_] - x[B_] * x[C_] > 0.0)) return HFDEA_RECOVERABLE_INVERTED;
  double f;
  vec7 df;
  hfdea_field_invariant(x, 0, &f, df, NULL);
  for (int m = 0; m < NP; m++) P[m] = delta_eps * 0.5 * df[ER_ + m];
  return HFDEA_OK;
}

double hfdea_static_relative_permittivity(const hfdea_material *m) {
  double eps = m->relative_permittivity;
  for (int k = 0; k < m->n_debye; k++) eps += m->debye[k].delta_permittivity;
  return eps;
}
