/* Electro-elastic enthalpy of an axisymmetric material point with its exact
 * gradient and Hessian in x = (F_rr, F_rz, F_zr, F_zz, F_θθ, E0_R, E0_Z).
 *
 * Every term is written as a scalar function of a few polynomial invariants of
 * x, whose gradients and Hessians are simple; the chain rule then gives the
 * full 7x7 Hessian.  With F = [[a, b], [c, d]] in the rz block and t = F_θθ:
 *   j2 = ad - bc,          J  = t j2,
 *   I1 = a²+b²+c²+d²+t²,   I2 = t² (a²+b²+c²+d²) + j2²  (= |cof F|²),
 *   k  = (d E_R - c E_Z, -b E_R + a E_Z)  (= j2 F⁻ᵀ E0),
 *   J C⁻¹ : (E0 ⊗ E0) = t |k|² / j2.
 * Ogden needs the principal stretches instead of Ī1, Ī2: its W is a function
 * of the (r, z) block's trace a²+b²+c²+d² and determinant j2² and of t², each
 * made isochoric by a power of J like Ī1 (ogden.c).
 */
#include <math.h>
#include <string.h>

#include "hfdea/status.h"
#include "material/material.h"
#include "material/point_algebra_impl.h"

enum { NV = HFDEA_PT_NVAR, A_ = HFDEA_PT_FRR, B_ = HFDEA_PT_FRZ, C_ = HFDEA_PT_FZR,
       D_ = HFDEA_PT_FZZ, T_ = HFDEA_PT_FTT, ER_ = HFDEA_PT_ER, EZ_ = HFDEA_PT_EZ };


/* f = J^alpha * I: gradient and Hessian from those of J and I; Ja = J^alpha
 * is passed in (one pow serves both isochoric invariants). */
static void power_product(double alpha, double Ja, double J, const vec7 dJ, const mat7 HJ,
                          double I, const vec7 dI, const mat7 HI, int want_hessian, double *f,
                          vec7 df, mat7 Hf) {
  const double Ja1 = alpha * Ja / J;               /* α J^(α-1)          */
  *f = Ja * I;
  for (int i = 0; i < NV; i++) df[i] = Ja1 * I * dJ[i] + Ja * dI[i];
  if (!want_hessian) return;
  const double Ja2 = alpha * (alpha - 1.0) * Ja / (J * J); /* α(α-1) J^(α-2) */
  memset(Hf, 0, sizeof(mat7));
  add_outer(Hf, Ja2 * I, dJ);
  add_sym_outer(Hf, Ja1, dI, dJ);
  add_scaled(Hf, Ja1 * I, HJ);
  add_scaled(Hf, Ja, HI);
}

/* What the isochoric parts share: F's (r, z) block [[a, b], [c, d]], F_θθ = t,
 * j2 = ad − bc and J = t j2 with their gradients and Hessians, J^(-2/3). */
typedef struct point_kin {
  const double *x;
  double j2, J, Jm23;
  vec7 dj2, dJ;
  mat7 Hj2, HJ;
} point_kin;

/* W(Ī1, Ī2): every model but Ogden.  Sets *W, dW and (want_hessian) H. */
static int isochoric_invariants(const hfdea_hyperelastic *h, const point_kin *k,
                                int want_hessian, double *W, vec7 dW, mat7 H) {
  const double *x = k->x;
  const double t = x[T_], j2 = k->j2;
  vec7 dI1 = {0}, dI2 = {0};
  mat7 HI1 = {{0}}, HI2 = {{0}};
  const double s4 = x[A_] * x[A_] + x[B_] * x[B_] + x[C_] * x[C_] + x[D_] * x[D_];
  const double I1 = s4 + t * t;
  const double I2 = t * t * s4 + j2 * j2;
  for (int i = A_; i <= T_; i++) dI1[i] = 2.0 * x[i];
  for (int i = A_; i <= D_; i++) dI2[i] = 2.0 * t * t * x[i] + 2.0 * j2 * k->dj2[i];
  dI2[T_] = 2.0 * t * s4;
  if (want_hessian) {
    for (int i = A_; i <= T_; i++) HI1[i][i] = 2.0;
    for (int i = A_; i <= D_; i++) {
      HI2[i][i] += 2.0 * t * t;
      HI2[i][T_] = HI2[T_][i] = 4.0 * t * x[i];
    }
    HI2[T_][T_] = 2.0 * s4;
    add_outer(HI2, 2.0, k->dj2);
    add_scaled(HI2, 2.0 * j2, k->Hj2);
  }

  /* --- isochoric invariants Ī1 = J^(-2/3) I1, Ī2 = J^(-4/3) I2 --- */
  double I1b, I2b;
  vec7 dI1b, dI2b;
  mat7 HI1b, HI2b;
  power_product(-2.0 / 3.0, k->Jm23, k->J, k->dJ, k->HJ, I1, dI1, HI1, want_hessian, &I1b,
                dI1b, HI1b);
  power_product(-4.0 / 3.0, k->Jm23 * k->Jm23, k->J, k->dJ, k->HJ, I2, dI2, HI2, want_hessian,
                &I2b, dI2b, HI2b);

  hfdea_wiso w;
  int rc = hfdea_wiso_eval(h, I1b, I2b, &w);
  if (rc != HFDEA_OK) return rc;
  *W = w.W;
  for (int i = 0; i < NV; i++) dW[i] = w.W1 * dI1b[i] + w.W2 * dI2b[i];
  if (!want_hessian) return HFDEA_OK;
  memset(H, 0, sizeof(mat7));
  add_outer(H, w.W11, dI1b);
  add_sym_outer(H, w.W12, dI1b, dI2b);
  add_outer(H, w.W22, dI2b);
  add_scaled(H, w.W1, HI1b);
  add_scaled(H, w.W2, HI2b);
  return HFDEA_OK;
}

/* Ogden: W(T̄, D̄, c̄) with T̄ = J^(-2/3) |F_rz|², D̄ = J^(-4/3) j2², c̄ = J^(-2/3) t²
 * (ogden.c).  Sets *W, dW and (want_hessian) H. */
static int isochoric_ogden(const hfdea_hyperelastic *h, const point_kin *k, int want_hessian,
                           double *W, vec7 dW, mat7 H) {
  const double *x = k->x;
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_], t = x[T_], j2 = k->j2;
  static const double alpha[HFDEA_OG_N] = {-2.0 / 3.0, -4.0 / 3.0, -2.0 / 3.0};
  double P[HFDEA_OG_N] = {a * a + b * b + c * c + d * d, j2 * j2, t * t};
  vec7 dP[HFDEA_OG_N] = {{0}, {0}, {0}};
  mat7 HP[HFDEA_OG_N] = {{{0}}, {{0}}, {{0}}};
  for (int i = A_; i <= D_; i++) {
    dP[HFDEA_OG_T][i] = 2.0 * x[i];
    dP[HFDEA_OG_D][i] = 2.0 * j2 * k->dj2[i];
  }
  dP[HFDEA_OG_C][T_] = 2.0 * t;
  if (want_hessian) {
    for (int i = A_; i <= D_; i++) HP[HFDEA_OG_T][i][i] = 2.0;
    add_outer(HP[HFDEA_OG_D], 2.0, k->dj2);
    add_scaled(HP[HFDEA_OG_D], 2.0 * j2, k->Hj2);
    HP[HFDEA_OG_C][T_][T_] = 2.0;
  }
  double v[HFDEA_OG_N];
  vec7 dv[HFDEA_OG_N];
  mat7 Hv[HFDEA_OG_N];
  for (int n = 0; n < HFDEA_OG_N; n++) {
    const double Ja = n == HFDEA_OG_D ? k->Jm23 * k->Jm23 : k->Jm23;
    power_product(alpha[n], Ja, k->J, k->dJ, k->HJ, P[n], dP[n], HP[n], want_hessian, &v[n],
                  dv[n], Hv[n]);
  }
  /* δ̄ = J^(-4/3) (((C_rr − C_zz)/2)² + C_rz²), exact where the block is isotropic */
  const double half_diff = 0.5 * ((a * a + c * c) - (b * b + d * d)), crz = a * b + c * d;
  const double delta = k->Jm23 * k->Jm23 * (half_diff * half_diff + crz * crz);
  hfdea_ogden_w o;
  int rc = hfdea_ogden_eval(h, v[HFDEA_OG_T], delta, v[HFDEA_OG_C], want_hessian, &o);
  if (rc != HFDEA_OK) return rc;
  *W = o.W;
  for (int i = 0; i < NV; i++) {
    dW[i] = 0.0;
    for (int n = 0; n < HFDEA_OG_N; n++) dW[i] += o.dW[n] * dv[n][i];
  }
  if (!want_hessian) return HFDEA_OK;
  memset(H, 0, sizeof(mat7));
  for (int n = 0; n < HFDEA_OG_N; n++) {
    add_outer(H, o.d2W[n][n], dv[n]);
    for (int q = n + 1; q < HFDEA_OG_N; q++) add_sym_outer(H, o.d2W[n][q], dv[n], dv[q]);
    add_scaled(H, o.dW[n], Hv[n]);
  }
  return HFDEA_OK;
}

/* f = J C⁻¹ : (E0 ⊗ E0) = t q / j2 with q = |k|², k = j2 F⁻ᵀ E0, and its
 * gradient and (want_hessian) Hessian: the field invariant of the ideal
 * dielectric's enthalpy -(ε/2) f, shared with the Debye terms (dielectric.c). */
void hfdea_field_invariant(const double x[HFDEA_PT_NVAR], int want_hessian, double *f,
                           vec7 df, mat7 Hf) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_], t = x[T_];
  const double er = x[ER_], ez = x[EZ_];
  const double j2 = a * d - b * c;
  vec7 dj2 = {0}, dk1 = {0}, dk2 = {0}, dq = {0}, dt = {0};
  dj2[A_] = d; dj2[B_] = -c; dj2[C_] = -b; dj2[D_] = a;
  const double k1 = d * er - c * ez, k2 = -b * er + a * ez;
  dk1[C_] = -ez; dk1[D_] = er; dk1[ER_] = d; dk1[EZ_] = -c;
  dk2[A_] = ez; dk2[B_] = -er; dk2[ER_] = -b; dk2[EZ_] = a;
  const double q = k1 * k1 + k2 * k2;
  for (int i = 0; i < NV; i++) dq[i] = 2.0 * (k1 * dk1[i] + k2 * dk2[i]);
  dt[T_] = 1.0;
  *f = t * q / j2;
  const double f_t = q / j2, f_q = t / j2, f_j = -t * q / (j2 * j2);
  for (int i = 0; i < NV; i++) df[i] = f_t * dt[i] + f_q * dq[i] + f_j * dj2[i];
  if (!want_hessian) return;
  /* Hf = f_q Hq + f_j Hj2 + mixed second derivatives of f(t, q, j2) */
  mat7 Hq = {{0}}, Hj2 = {{0}};
  memset(Hf, 0, sizeof(mat7));
  set_pair(Hj2, A_, D_, 1.0);
  set_pair(Hj2, B_, C_, -1.0);
  add_outer(Hq, 2.0, dk1);
  add_outer(Hq, 2.0, dk2);
  set_pair(Hq, D_, ER_, Hq[D_][ER_] + 2.0 * k1);
  set_pair(Hq, C_, EZ_, Hq[C_][EZ_] - 2.0 * k1);
  set_pair(Hq, B_, ER_, Hq[B_][ER_] - 2.0 * k2);
  set_pair(Hq, A_, EZ_, Hq[A_][EZ_] + 2.0 * k2);
  add_scaled(Hf, f_q, Hq);
  add_scaled(Hf, f_j, Hj2);
  const double f_tq = 1.0 / j2, f_tj = -q / (j2 * j2), f_qj = -t / (j2 * j2);
  const double f_jj = 2.0 * t * q / (j2 * j2 * j2);
  add_sym_outer(Hf, f_tq, dt, dq);
  add_sym_outer(Hf, f_tj, dt, dj2);
  add_sym_outer(Hf, f_qj, dq, dj2);
  add_outer(Hf, f_jj, dj2);
}

int hfdea_point_enthalpy(const hfdea_point_params *prm, const double x[HFDEA_PT_NVAR], double p,
                         int want_hessian, hfdea_point_eval *out) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_], t = x[T_];
  point_kin k = {.x = x, .j2 = a * d - b * c};
  const double j2 = k.j2;
  const double J = k.J = t * j2;
  if (!(t > 0.0) || !(j2 > 0.0)) return HFDEA_RECOVERABLE_INVERTED;

  /* --- J and j2: gradients, Hessians (k's are zero-initialized) --- */
  double *dj2 = k.dj2, *dJ = k.dJ, (*Hj2)[NV] = k.Hj2, (*HJ)[NV] = k.HJ;
  dj2[A_] = d; dj2[B_] = -c; dj2[C_] = -b; dj2[D_] = a;
  set_pair(Hj2, A_, D_, 1.0);
  set_pair(Hj2, B_, C_, -1.0);

  for (int i = 0; i < NV; i++) dJ[i] = t * dj2[i];
  dJ[T_] = j2;
  /* the residual needs gradients only: Hessians of the invariants are built
   * for the Jacobian alone */
  if (want_hessian) {
    for (int i = 0; i < NV; i++)
      for (int j = 0; j < NV; j++) HJ[i][j] = t * Hj2[i][j];
    for (int i = A_; i <= D_; i++) set_pair(HJ, i, T_, dj2[i]);
  }
  const double Jm13 = inv_cbrt(J);
  k.Jm23 = Jm13 * Jm13; /* J^(-4/3) is its square */

  /* --- isochoric part, into psi, dpsi and d2psi --- */
  double Wiso;
  vec7 dWiso;
  mat7 *H = &out->d2psi;
  int rc = prm->hyper.model == HFDEA_HYPER_OGDEN
               ? isochoric_ogden(&prm->hyper, &k, want_hessian, &Wiso, dWiso, *H)
               : isochoric_invariants(&prm->hyper, &k, want_hessian, &Wiso, dWiso, *H);
  if (rc != HFDEA_OK) return rc;

  /* --- electric part: Ψe = -(ε/2) f, f = J C⁻¹ : (E0 ⊗ E0) --- */
  double f;
  vec7 df;
  mat7 Hf;
  hfdea_field_invariant(x, want_hessian, &f, df, Hf);
  const double half_eps = 0.5 * prm->permittivity;
  const double kappa = prm->bulk_modulus;

  out->J = J;
  out->psi = Wiso + p * (J - 1.0) - p * p / (2.0 * kappa) - half_eps * f;
  for (int i = 0; i < NV; i++) {
    out->dpsi[i] = dWiso[i] + p * dJ[i] - half_eps * df[i];
    out->d2psi_dxdp[i] = dJ[i];
  }
  out->dpsi_dp = J - 1.0 - p / kappa;
  out->d2psi_dp2 = -1.0 / kappa;
  if (!want_hessian) return HFDEA_OK;

  /* volumetric (the isochoric Hessian is in H already) */
  add_scaled(*H, p, HJ);
  add_scaled(*H, -half_eps, Hf);
  /* Round-off in the outer products leaves the two triangles a few ulps apart;
   * make the Hessian exactly symmetric, as the global Jacobian should be. */
  for (int i = 0; i < NV; i++)
    for (int j = i + 1; j < NV; j++) (*H)[i][j] = (*H)[j][i] = 0.5 * ((*H)[i][j] + (*H)[j][i]);
  return HFDEA_OK;
}

int hfdea_point_electric(const hfdea_point_params *prm, const double x[HFDEA_PT_NVAR],
                         double dE[2]) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_], t = x[T_];
  const double er = x[ER_], ez = x[EZ_];
  const double j2 = a * d - b * c;
  if (!(t > 0.0) || !(j2 > 0.0)) return HFDEA_RECOVERABLE_INVERTED;
  /* hfdea_point_enthalpy's dq, f_q and dpsi for i = ER_, EZ_, where dt, dj2,
   * dJ and dWiso vanish: the vanishing terms add zeros, which changes no bit */
  const double k1 = d * er - c * ez, k2 = -b * er + a * ez;
  const double dq_r = 2.0 * (k1 * d + k2 * -b), dq_z = 2.0 * (k1 * -c + k2 * a);
  const double f_q = t / j2, half_eps = 0.5 * prm->permittivity;
  dE[0] = 0.0 - half_eps * (f_q * dq_r);
  dE[1] = 0.0 - half_eps * (f_q * dq_z);
  return HFDEA_OK;
}

void hfdea_point_jdot(const double x[HFDEA_PT_NVAR], const double xdot[HFDEA_PT_NVAR],
                      double *Jdot, double dJ[HFDEA_PT_NVAR], double dJdot[HFDEA_PT_NVAR]) {
  const double a = x[A_], b = x[B_], c = x[C_], d = x[D_], t = x[T_];
  const double ad = xdot[A_], bd = xdot[B_], cd = xdot[C_], dd = xdot[D_], td = xdot[T_];
  for (int i = 0; i < NV; i++) dJ[i] = dJdot[i] = 0.0;
  dJ[A_] = t * d;
  dJ[B_] = -t * c;
  dJ[C_] = -t * b;
  dJ[D_] = t * a;
  dJ[T_] = a * d - b * c;
  *Jdot = dJ[A_] * ad + dJ[B_] * bd + dJ[C_] * cd + dJ[D_] * dd + dJ[T_] * td;
  dJdot[A_] = t * dd + d * td;
  dJdot[B_] = -t * cd - c * td;
  dJdot[C_] = -t * bd - b * td;
  dJdot[D_] = t * ad + a * td;
  dJdot[T_] = d * ad + a * dd - c * bd - b * cd;
}

/* Row and column in the 3x3 (r, z, θ) basis of each F entry of x. */
static const int kv_row[5] = {0, 0, 1, 1, 2}, kv_col[5] = {0, 1, 0, 1, 2};

void hfdea_point_kelvin_voigt(double eta, const double x[HFDEA_PT_NVAR],
                              const double xdot[HFDEA_PT_NVAR], double P[HFDEA_PT_NVAR],
                              double dPdx[HFDEA_PT_NVAR][HFDEA_PT_NVAR],
                              double dPdxdot[HFDEA_PT_NVAR][HFDEA_PT_NVAR]) {
  double F[3][3] = {{0}}, Fd[3][3] = {{0}}, Cd[3][3], FFt[3][3], FFdt[3][3];
  for (int c = 0; c < 5; c++) {
    F[kv_row[c]][kv_col[c]] = x[c];
    Fd[kv_row[c]][kv_col[c]] = xdot[c];
  }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double cd = 0, fft = 0, ffdt = 0;
      for (int k = 0; k < 3; k++) {
        cd += Fd[k][i] * F[k][j] + F[k][i] * Fd[k][j];
        fft += F[i][k] * F[j][k];
        ffdt += F[i][k] * Fd[j][k];
      }
      Cd[i][j] = cd;
      FFt[i][j] = fft;
      FFdt[i][j] = ffdt;
    }
  for (int c = 0; c < HFDEA_PT_NVAR; c++) P[c] = 0.0;
  for (int c = 0; c < 5; c++) {
    const int i = kv_row[c], J = kv_col[c];
    double s = 0;
    for (int K = 0; K < 3; K++) s += F[i][K] * Cd[K][J];
    P[c] = eta * s;
  }
  if (!dPdx) return;
  for (int a = 0; a < HFDEA_PT_NVAR; a++)
    for (int b = 0; b < HFDEA_PT_NVAR; b++) dPdx[a][b] = dPdxdot[a][b] = 0.0;
  for (int c1 = 0; c1 < 5; c1++) {
    const int i = kv_row[c1], J = kv_col[c1];
    for (int c2 = 0; c2 < 5; c2++) {
      const int k = kv_row[c2], l = kv_col[c2];
      const double dlJ = l == J ? 1.0 : 0.0, dik = i == k ? 1.0 : 0.0;
      dPdxdot[c1][c2] = eta * (F[i][l] * F[k][J] + FFt[i][k] * dlJ);
      dPdx[c1][c2] = eta * (dik * Cd[l][J] + FFdt[i][k] * dlJ + F[i][l] * Fd[k][J]);
    }
  }
}

/* At reference radius R of the long tube (stretch lambda_z, bore A now a,
 * bore potential phi_in over ln(b/a) = lba): the Cauchy radial stress with
 * pressure 0 (*srr) and the integrand of dσ_rr/dR = (σ_θθ - σ_rr)/r · dr/dR
 * (*f).  A point that cannot be evaluated gives 0 for both. */
static void tube_point(const hfdea_point_params *prm, double lambda_z, double A, double a,
                       double phi_in, double lba, double R, double *srr, double *f) {
  const double r = sqrt(a * a + (R * R - A * A) / lambda_z), drdR = R / (lambda_z * r);
  const double x[HFDEA_PT_NVAR] = {[HFDEA_PT_FRR] = drdR,
                                   [HFDEA_PT_FZZ] = lambda_z,
                                   [HFDEA_PT_FTT] = r / R,
                                   [HFDEA_PT_ER] = phi_in * drdR / (r * lba)};
  hfdea_point_eval ev;
  *srr = *f = 0.0;
  if (hfdea_point_enthalpy(prm, x, 0.0, 0, &ev) != HFDEA_OK) return;
  /* σ = P Fᵀ / J */
  *srr = ev.dpsi[HFDEA_PT_FRR] * x[HFDEA_PT_FRR] / ev.J;
  const double stt = ev.dpsi[HFDEA_PT_FTT] * x[HFDEA_PT_FTT] / ev.J;
  *f = (stt - *srr) / r * drdR;
}

/* Simpson panels of the radial integration between two given radii. */
enum { TUBE_SUBSTEPS = 8 };

void hfdea_tube_pressures(const hfdea_point_params *prm, double lambda_z, double A, double a,
                          double B, double phi_in, int n, const double *R, double *p) {
  const double b = sqrt(a * a + (B * B - A * A) / lambda_z), lba = log(b / a);
  double sigma = 0.0, R_prev = A; /* σ_rr(A) = 0: the open bore */
  double srr, f_prev;
  tube_point(prm, lambda_z, A, a, phi_in, lba, A, &srr, &f_prev);
  for (int i = 0; i < n; i++) {
    const double h = (R[i] - R_prev) / TUBE_SUBSTEPS;
    if (h > 0.0)
      for (int k = 0; k < TUBE_SUBSTEPS; k++) {
        const double R0 = R_prev + k * h;
        double f_mid, f_end, s_mid;
        tube_point(prm, lambda_z, A, a, phi_in, lba, R0 + 0.5 * h, &s_mid, &f_mid);
        tube_point(prm, lambda_z, A, a, phi_in, lba, R0 + h, &srr, &f_end);
        sigma += h / 6.0 * (f_prev + 4.0 * f_mid + f_end);
        f_prev = f_end;
      }
    R_prev = R[i];
    p[i] = sigma - srr; /* σ_rr(p) = σ_rr(0) + p; srr is the point's at R[i] */
  }
}
