/* Generalized-Maxwell branch at an axisymmetric material point (docs/physics.md §4):
 * the overstress pseudo-energy Ψ_v(F; A) = (G/2)(A : C̄ - 3) with its exact
 * gradient, Hessian and mixed x-A derivatives, and the relaxed state C̄⁻¹ with
 * its exact derivative.
 *
 * As in enthalpy.c everything is built from polynomial invariants of
 * x = (F_rr, F_rz, F_zr, F_zz, F_θθ, E0_R, E0_Z) and the chain rule.  With
 * F = [[a, b], [c, d]] in the rz block, t = F_θθ, j2 = ad - bc, J = t j2:
 *   C_RR = a²+c², C_ZZ = b²+d², C_RZ = ab+cd, C_θθ = t²,
 *   S = A_RR C_RR + A_ZZ C_ZZ + 2 A_RZ C_RZ + A_θθ t²   (= A : C, quadratic in F),
 *   Ψ_v = (G/2) (J^(-2/3) S - 3),
 *   C̄⁻¹ = J^(2/3) C⁻¹:  rz block J^(2/3)/j2² [[C_ZZ, -C_RZ], [-C_RZ, C_RR]],
 *                        θθ J^(2/3)/t².
 */
#include <math.h>
#include <string.h>

#include "hfdea/status.h"
#include "material/material.h"
#include "material/point_algebra_impl.h"

enum { NV = HFDEA_PT_NVAR, NA = HFDEA_SYM4_N, A_ = HFDEA_PT_FRR, B_ = HFDEA_PT_FRZ,
       C_ = HFDEA_PT_FZR, D_ = HFDEA_PT_FZZ, T_ = HFDEA_PT_FTT };
enum { RR_ = HFDEA_SYM4_RR, ZZ_ = HFDEA_SYM4_ZZ, RZ_ = HFDEA_SYM4_RZ, TT_ = HFDEA_SYM4_TT };


/* j2 = ad - bc and J = t j2 with their gradients (and Hessians if HJ != NULL). */
static void jacobians(const double x[NV], double *j2, vec7 dj2, double *J, vec7 dJ, mat7 HJ) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_], t = x[T_];
  *j2 = a * d - b * c;
  *J = t * *j2;
  memset(dj2, 0, sizeof(vec7));
  dj2[A_] = d; dj2[B_] = -c; dj2[C_] = -b; dj2[D_] = a;
  for (int i = 0; i < NV; i++) dJ[i] = t * dj2[i];
  dJ[T_] = *j2;
  if (!HJ) return;
  memset(HJ, 0, sizeof(mat7));
  set_pair(HJ, A_, D_, t);
  set_pair(HJ, B_, C_, -t);
  for (int i = A_; i <= D_; i++) set_pair(HJ, i, T_, dj2[i]);
}

/* Gradients of the polynomial entries C_RR, C_ZZ, C_RZ of C. */
static void c_gradients(const double x[NV], vec7 dCrr, vec7 dCzz, vec7 dCrz) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_];
  memset(dCrr, 0, sizeof(vec7));
  memset(dCzz, 0, sizeof(vec7));
  memset(dCrz, 0, sizeof(vec7));
  dCrr[A_] = 2.0 * a; dCrr[C_] = 2.0 * c;
  dCzz[B_] = 2.0 * b; dCzz[D_] = 2.0 * d;
  dCrz[A_] = b; dCrz[B_] = a; dCrz[C_] = d; dCrz[D_] = c;
}

int hfdea_maxwell_point(double G, const double x[HFDEA_PT_NVAR], const double A[HFDEA_SYM4_N],
                        int want_hessian, hfdea_maxwell_eval *out) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_], t = x[T_];
  double j2, J;
  vec7 dj2, dJ;
  mat7 HJ;
  jacobians(x, &j2, dj2, &J, dJ, want_hessian ? HJ : NULL);
  if (!(t > 0.0) || !(j2 > 0.0)) return HFDEA_RECOVERABLE_INVERTED;

  const double Arr = A[RR_], Azz = A[ZZ_], Arz = A[RZ_], Att = A[TT_];
  const double Crr = a * a + c * c, Czz = b * b + d * d, Crz = a * b + c * d, Ctt = t * t;

  /* S = A : C, its gradient and (constant) Hessian in x. */
  const double S = Arr * Crr + Azz * Czz + 2.0 * Arz * Crz + Att * Ctt;
  vec7 dS = {0};
  dS[A_] = 2.0 * (Arr * a + Arz * b);
  dS[B_] = 2.0 * (Azz * b + Arz * a);
  dS[C_] = 2.0 * (Arr * c + Arz * d);
  dS[D_] = 2.0 * (Azz * d + Arz * c);
  dS[T_] = 2.0 * Att * t;

  /* f = J^α S, α = -2/3. */
  const double alpha = -2.0 / 3.0;
  const double Jm13 = inv_cbrt(J);
  const double Ja = Jm13 * Jm13; /* J^α */
  const double Ja1 = alpha * Ja / J;                       /* α J^(α-1)      */
  const double Ja2 = alpha * (alpha - 1.0) * Ja / (J * J); /* α(α-1) J^(α-2) */
  const double hG = 0.5 * G;

  out->J = J;
  out->psi = hG * (Ja * S - 3.0);
  for (int i = 0; i < NV; i++) out->dpsi[i] = hG * (Ja * dS[i] + Ja1 * S * dJ[i]);
  if (!want_hessian) return HFDEA_OK;

  /* Hessian of S (constant in x) */
  mat7 HS = {{0}};
  HS[A_][A_] = HS[C_][C_] = 2.0 * Arr;
  HS[B_][B_] = HS[D_][D_] = 2.0 * Azz;
  set_pair(HS, A_, B_, 2.0 * Arz);
  set_pair(HS, C_, D_, 2.0 * Arz);
  HS[T_][T_] = 2.0 * Att;

  mat7 *H = &out->d2psi;
  memset(*H, 0, sizeof(mat7));
  add_outer(*H, Ja2 * S, dJ);
  add_sym_outer(*H, Ja1, dS, dJ);
  add_scaled(*H, Ja1 * S, HJ);
  add_scaled(*H, Ja, HS);
  for (int i = 0; i < NV; i++)
    for (int j = 0; j < NV; j++) (*H)[i][j] *= hG;
  for (int i = 0; i < NV; i++)
    for (int j = i + 1; j < NV; j++) (*H)[i][j] = (*H)[j][i] = 0.5 * ((*H)[i][j] + (*H)[j][i]);

  /* Mixed: ∂S/∂A_m = SA[m], ∂²S/∂x∂A_m = dSA[m] (stored components). */
  const double SA[NA] = {Crr, Czz, 2.0 * Crz, Ctt};
  vec7 dSA[NA];
  c_gradients(x, dSA[RR_], dSA[ZZ_], dSA[RZ_]);
  for (int i = 0; i < NV; i++) dSA[RZ_][i] *= 2.0;
  memset(dSA[TT_], 0, sizeof(vec7));
  dSA[TT_][T_] = 2.0 * t;
  for (int i = 0; i < NV; i++)
    for (int m = 0; m < NA; m++) out->d2psi_dA[i][m] = hG * (Ja * dSA[m][i] + Ja1 * SA[m] * dJ[i]);
  return HFDEA_OK;
}

int hfdea_cbar_inverse(const double x[HFDEA_PT_NVAR], double cinv[HFDEA_SYM4_N],
                       double dcinv[HFDEA_SYM4_N][HFDEA_PT_NVAR]) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_], t = x[T_];
  double j2, J;
  vec7 dj2, dJ;
  jacobians(x, &j2, dj2, &J, dJ, NULL);
  if (!(t > 0.0) || !(j2 > 0.0)) return HFDEA_RECOVERABLE_INVERTED;

  const double Crr = a * a + c * c, Czz = b * b + d * d, Crz = a * b + c * d;
  const double J23 = J * inv_cbrt(J);     /* J^(2/3)                       */
  const double g = J23 / (j2 * j2);       /* t^(2/3) j2^(-4/3)             */
  const double gt = J23 / (t * t);        /* j2^(2/3) t^(-4/3) = C̄⁻¹_θθ   */
  cinv[RR_] = g * Czz;
  cinv[ZZ_] = g * Crr;
  cinv[RZ_] = -g * Crz;
  cinv[TT_] = gt;
  if (!dcinv) return HFDEA_OK;

  /* dg = g (2/3 dt/t - 4/3 dj2/j2),  d(gt) = gt (2/3 dj2/j2 - 4/3 dt/t) */
  vec7 dg, dgt, dCrr, dCzz, dCrz;
  c_gradients(x, dCrr, dCzz, dCrz);
  for (int i = 0; i < NV; i++) {
    dg[i] = -4.0 / 3.0 * g * dj2[i] / j2;
    dgt[i] = 2.0 / 3.0 * gt * dj2[i] / j2;
  }
  dg[T_] = 2.0 / 3.0 * g / t;
  dgt[T_] = -4.0 / 3.0 * gt / t;
  for (int i = 0; i < NV; i++) {
    dcinv[RR_][i] = dg[i] * Czz + g * dCzz[i];
    dcinv[ZZ_][i] = dg[i] * Crr + g * dCrr[i];
    dcinv[RZ_][i] = -(dg[i] * Crz + g * dCrz[i]);
    dcinv[TT_][i] = dgt[i];
  }
  return HFDEA_OK;
}

int hfdea_maxwell_relaxed(const double x[HFDEA_PT_NVAR], double A[HFDEA_SYM4_N]) {
  return hfdea_cbar_inverse(x, A, NULL);
}
