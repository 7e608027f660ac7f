/* Constitutive models at a point: isochoric strain energies W(Ī1, Ī2), the
 * electro-elastic enthalpy of an axisymmetric material point with its exact
 * gradient and Hessian, and principal-stretch forms for the long-tube model.
 *
 * The functions are unit-agnostic: moduli, permittivity and field only need
 * consistent units (the FEM passes them non-dimensionalized).
 */
#ifndef HFDEA_MATERIAL_H
#define HFDEA_MATERIAL_H

#include "hfdea/scenario.h"

/* Strain energy W(Ī1, Ī2) and its partial derivatives. */
typedef struct hfdea_wiso {
  double W;                 /* energy density                         */
  double W1, W2;            /* dW/dĪ1, dW/dĪ2                         */
  double W11, W12, W22;     /* second partials                        */
} hfdea_wiso;

/* Initial shear modulus mu0 = 2 (dW/dĪ1 + dW/dĪ2) at Ī1 = Ī2 = 3. */
double hfdea_material_mu0(const hfdea_hyperelastic *h);

/* Copy of `h` with every modulus divided by `stress_scale` (Jm unchanged).
 *   h             in   constants in any stress unit
 *   stress_scale  in   > 0
 *   out           out  scaled constants */
void hfdea_hyperelastic_scale(const hfdea_hyperelastic *h, double stress_scale,
                              hfdea_hyperelastic *out);

/* Evaluate W and its derivatives (the models written in Ī1, Ī2: every model
 * but ogden, which needs the principal stretches: hfdea_ogden_eval).
 *   h      in   model and constants
 *   I1b    in   Ī1 (>= 3 for a real deformation)
 *   I2b    in   Ī2
 *   out    out  energy and partials
 * Returns HFDEA_OK, HFDEA_RECOVERABLE_INVERTED (> 0) when Gent's or
 * Arruda-Boyce's locking stretch is reached (the caller should cut the
 * step), or HFDEA_ERR_INTERNAL for ogden. */
int hfdea_wiso_eval(const hfdea_hyperelastic *h, double I1b, double I2b, hfdea_wiso *out);

/* Principal-stretch "tensions" m_i = λ_i ∂W/∂λ_i of the incompressible
 * material (λr λθ λz = 1, so Ī = I), as used by the long-tube solution:
 *   lambda  in   principal stretches (λr, λz, λθ)
 *   m       out  m_i, same order
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED (Gent or Arruda-Boyce
 * locking). */
int hfdea_principal_tensions(const hfdea_hyperelastic *h, const double lambda[3], double m[3]);

/* ---- Arruda-Boyce (arruda_boyce.c) --------------------------------------- */

/* Inverse Langevin function β = L⁻¹(y), L(β) = coth β − 1/β, to round-off.
 *   y      in   |y| < 1
 *   beta   out  β (odd in y)
 *   dbeta  out  dβ/dy = 1/L'(β) (may be NULL)
 * Returns HFDEA_OK, or HFDEA_RECOVERABLE_INVERTED when |y| >= 1 (locked). */
int hfdea_inverse_langevin(double y, double *beta, double *dbeta);

/* The chain ratio R(y) = L⁻¹(y)/y (R(0) = 3) and its derivative, 0 <= y < 1:
 * W1 = (mu/2) R(y)/R(y0) with y = √(Ī1/3)/λ_lock, y0 = 1/λ_lock.
 *   R, dR  out  R(y), R'(y)
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED when y >= 1. */
int hfdea_arruda_boyce_ratio(double y, double *R, double *dR);

/* Arruda-Boyce W(Ī1) with W'(3) = mu/2 exactly, and its derivatives.
 *   mu               in   initial shear modulus (any stress unit)
 *   locking_stretch  in   λ_lock = √N > 1
 *   I1b              in   Ī1 (>= 3)
 *   W, W1, W11       out  W, dW/dĪ1, d²W/dĪ1² (W(3) = 0)
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED when the chains lock
 * (√(Ī1/3) >= λ_lock); the outputs are then left unchanged. */
int hfdea_arruda_boyce_eval(double mu, double locking_stretch, double I1b, double *W,
                            double *W1, double *W11);

/* ---- Ogden (ogden.c) -------------------------------------------------------
 * The isochoric energy of an axisymmetric point as W(T, D, c): T and D the
 * trace and determinant of the (r, z) block of C̄, c = C̄_θθ.  The caller also
 * passes δ = T²/4 − D (= ((C̄rr − C̄zz)/2)² + C̄rz², accurate where it is tiny). */
enum { HFDEA_OG_T = 0, HFDEA_OG_D, HFDEA_OG_C, HFDEA_OG_N /* 3 */ };

typedef struct hfdea_ogden_w {
  double W;                              /* energy density              */
  double dW[HFDEA_OG_N];                 /* ∂W/∂(T, D, c)               */
  double d2W[HFDEA_OG_N][HFDEA_OG_N];    /* second partials (symmetric) */
} hfdea_ogden_w;

/* g(m, δ) = (m + √δ)^a + (m − √δ)^a, smooth through δ = 0.
 *   a        in   the exponent (α/2)
 *   m, delta in   mean and squared half-difference of two eigenvalues, 0 <= δ < m²
 *   g        out  the value
 *   dg       out  (∂g/∂m, ∂g/∂δ)
 *   d2g      out  (∂²g/∂m², ∂²g/∂m∂δ, ∂²g/∂δ²) */
void hfdea_ogden_pair(double a, double m, double delta, double *g, double dg[2],
                      double d2g[3]);

/* Ogden W(T, D, c) of `h` (model ogden, n_terms >= 1).
 *   T, delta, c   in   as above (D = T²/4 − δ)
 *   want_hessian  in   0: leave d2W zero
 *   out           out  the evaluation
 * Returns HFDEA_OK, or HFDEA_RECOVERABLE_INVERTED when c <= 0 or D <= 0. */
int hfdea_ogden_eval(const hfdea_hyperelastic *h, double T, double delta, double c,
                     int want_hessian, hfdea_ogden_w *out);

/* Ogden tensions m_i = λi ∂W/∂λi = Σ (2 μp/αp) λi^αp of an incompressible
 * state (as hfdea_principal_tensions). */
void hfdea_ogden_tensions(const hfdea_hyperelastic *h, const double lambda[3], double m[3]);

/* ---- electro-elastic enthalpy of an axisymmetric material point ----------
 *
 * Variables x = (F_rr, F_rz, F_zr, F_zz, F_θθ, E0_R, E0_Z): the deformation
 * gradient in the (r, z, θ) basis (rows current, columns reference) and the
 * reference electric field E0 = -Grad φ.  With pressure p,
 *   Ψ(x, p) = W_iso(C̄) + p (J - 1) - p²/(2κ) - (ε/2) J C⁻¹ : (E0 ⊗ E0).
 * ∂Ψ/∂F is the first Piola-Kirchhoff stress (Maxwell stress included) and
 * -∂Ψ/∂E0 the reference electric displacement D0.
 */
enum {
  HFDEA_PT_FRR = 0, HFDEA_PT_FRZ, HFDEA_PT_FZR, HFDEA_PT_FZZ, HFDEA_PT_FTT,
  HFDEA_PT_ER, HFDEA_PT_EZ,
  HFDEA_PT_NVAR /* 7 */
};

typedef struct hfdea_point_params {
  hfdea_hyperelastic hyper;  /* W_iso                               */
  double bulk_modulus;       /* κ                                   */
  double permittivity;       /* ε = ε0 εr                           */
} hfdea_point_params;

typedef struct hfdea_point_eval {
  double psi;                                  /* Ψ                              */
  double J;                                    /* det F                          */
  double dpsi[HFDEA_PT_NVAR];                  /* ∂Ψ/∂x                          */
  double d2psi[HFDEA_PT_NVAR][HFDEA_PT_NVAR];  /* ∂²Ψ/∂x² (symmetric)            */
  double dpsi_dp;                              /* ∂Ψ/∂p = J - 1 - p/κ            */
  double d2psi_dxdp[HFDEA_PT_NVAR];            /* ∂²Ψ/∂x∂p = ∂J/∂x              */
  double d2psi_dp2;                            /* -1/κ                           */
} hfdea_point_eval;

/* Evaluate Ψ, its gradient and Hessian at one point.
 *   prm     in   material (consistent units)
 *   x       in   the 7 variables
 *   p       in   pressure
 *   want_hessian in  0: skip d2psi (residual only)
 *   out     out  the evaluation
 * Returns HFDEA_OK, HFDEA_RECOVERABLE_INVERTED when J <= 0 (or F_θθ <= 0, or
 * Gent locking): the caller should report it to the integrator. */
int hfdea_point_enthalpy(const hfdea_point_params *prm, const double x[HFDEA_PT_NVAR], double p,
                         int want_hessian, hfdea_point_eval *out);

/* The electric part of the gradient alone, ∂Ψ/∂E0_R and ∂Ψ/∂E0_Z (minus
 * the nominal electric displacement): what the charge of a state needs.
 * The same operations as hfdea_point_enthalpy's, so the same bits as its
 * dpsi[HFDEA_PT_ER], dpsi[HFDEA_PT_EZ] (the isochoric and volumetric parts
 * do not depend on E0), at a fraction of its cost.
 *   prm   in   material (its permittivity)
 *   x     in   the 7 variables
 *   dE    out  ∂Ψ/∂E0_R, ∂Ψ/∂E0_Z
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED (J <= 0 or F_θθ <= 0). */
int hfdea_point_electric(const hfdea_point_params *prm, const double x[HFDEA_PT_NVAR],
                         double dE[2]);

/* Pressures of the incompressible long tube stretched by lambda_z, bore
 * radius A now a, outer B, bore potential phi_in (logarithmic in r): at
 * each of the n reference radii R (ascending, A <= R <= B) the p for which
 * the point's radial stress is the tube's, σ_rr = ∫_A^R (σ_θθ - σ_rr)/r dr
 * from σ_rr(A) = 0 (p cancels in the difference).  Under an axial force
 * alone this is zero radial stress.  A start for Newton: points that cannot
 * be evaluated give a plausible value, not an error.  Consistent units
 * (the models' scaled ones).
 *   p  out  n pressures */
void hfdea_tube_pressures(const hfdea_point_params *prm, double lambda_z, double A, double a,
                          double B, double phi_in, int n, const double *R, double *p);

/* ==== viscoelasticity: generalized-Maxwell branch at a point (docs/physics.md §4) ====
 *
 * A branch has shear modulus G, relaxation time τ and a symmetric internal
 * variable A, a reference-configuration tensor like C⁻¹, stored as 4 components
 * in the order (A_RR, A_ZZ, A_RZ, A_θθ) (A_RZ once).  With C̄ = J^(-2/3) C the
 * overstress derives from the pseudo-energy at fixed A
 *   Ψ_v(F; A) = (G/2) (A : C̄ - 3),
 *   A : C̄ = J^(-2/3) (A_RR C_RR + A_ZZ C_ZZ + 2 A_RZ C_RZ + A_θθ C_θθ),
 * so P_v = ∂Ψ_v/∂F and the Cauchy overstress is
 *   T_v = P_v Fᵀ / J = J⁻¹ G (F̄ A F̄ᵀ - (1/3)(A : C̄) I),
 * which vanishes in the relaxed state A = C̄⁻¹.  The evolution
 *   dA/dt = (C̄⁻¹ - A)/τ
 * is linear in A; its Jacobian is -I/τ in A and (∂C̄⁻¹/∂x)/τ in x.
 */
enum {
  HFDEA_SYM4_RR = 0, HFDEA_SYM4_ZZ, HFDEA_SYM4_RZ, HFDEA_SYM4_TT,
  HFDEA_SYM4_N /* 4 */
};

typedef struct hfdea_maxwell_eval {
  double psi;                                   /* Ψ_v                           */
  double J;                                     /* det F                         */
  double dpsi[HFDEA_PT_NVAR];                   /* ∂Ψ_v/∂x (E0 entries are 0)    */
  double d2psi[HFDEA_PT_NVAR][HFDEA_PT_NVAR];   /* ∂²Ψ_v/∂x² (symmetric)         */
  double d2psi_dA[HFDEA_PT_NVAR][HFDEA_SYM4_N]; /* ∂²Ψ_v/∂x_i∂A_m, m a stored
                                                   component (A_RZ counted once) */
} hfdea_maxwell_eval;

/* Pseudo-energy of one Maxwell branch at fixed A, with its derivatives.
 *   G       in   branch shear modulus (consistent units)
 *   x       in   the 7 point variables (only F is used)
 *   A       in   internal variable (A_RR, A_ZZ, A_RZ, A_θθ)
 *   want_hessian in  0: skip d2psi and d2psi_dA (residual only)
 *   out     out  the evaluation (E0 rows and columns are zero)
 * Returns HFDEA_OK, or HFDEA_RECOVERABLE_INVERTED when J <= 0 or F_θθ <= 0
 * (out is then left unchanged). */
int hfdea_maxwell_point(double G, const double x[HFDEA_PT_NVAR], const double A[HFDEA_SYM4_N],
                        int want_hessian, hfdea_maxwell_eval *out);

/* C̄⁻¹ = J^(2/3) C⁻¹ in the (RR, ZZ, RZ, θθ) order, and its exact derivative.
 *   x       in   the 7 point variables (only F is used)
 *   cinv    out  C̄⁻¹
 *   dcinv   out  ∂C̄⁻¹_m/∂x_i as dcinv[m][i] (E0 columns zero); may be NULL
 * Returns HFDEA_OK, or HFDEA_RECOVERABLE_INVERTED when J <= 0 or F_θθ <= 0
 * (outputs then left unchanged). */
int hfdea_cbar_inverse(const double x[HFDEA_PT_NVAR], double cinv[HFDEA_SYM4_N],
                       double dcinv[HFDEA_SYM4_N][HFDEA_PT_NVAR]);

/* Relaxed internal variable A = C̄⁻¹ (the static problem's state, T_v = 0).
 *   x       in   the 7 point variables
 *   A       out  C̄⁻¹
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED as hfdea_cbar_inverse. */
int hfdea_maxwell_relaxed(const double x[HFDEA_PT_NVAR], double A[HFDEA_SYM4_N]);
/* ==== end viscoelasticity ==== */

/* ==== Debye dielectric relaxation at a point (dielectric.c) ====
 *
 * A term of permittivity increment Δε and relaxation time τ carries a nominal
 * polarization P = (P_R, P_Z) (reference configuration, like D0).  The
 * models' static equations use the relaxed (static) permittivity
 * ε_s = ε∞ + Σ Δε; each term adds the over-polarization energy
 *   Ψ_D(F, E0; P) = (1/(2 Δε J)) (P - Δε d) · C (P - Δε d),  d = J C⁻¹ E0,
 * >= 0 and 0 when relaxed, and relaxes as dP/dt = (Δε d - P)/τ (dielectric.c
 * derives both from one enthalpy). */
enum { HFDEA_DEBYE_NP = 2 };

typedef struct hfdea_debye_eval {
  double psi;                                     /* Ψ_D                            */
  double dpsi[HFDEA_PT_NVAR];                     /* ∂Ψ_D/∂x                        */
  double dpsi_dP[HFDEA_DEBYE_NP];                 /* ∂Ψ_D/∂P                        */
  double d2psi[HFDEA_PT_NVAR][HFDEA_PT_NVAR];     /* ∂²Ψ_D/∂x² (symmetric)          */
  double d2psi_dxdP[HFDEA_PT_NVAR][HFDEA_DEBYE_NP]; /* ∂²Ψ_D/∂x∂P                   */
  double target[HFDEA_DEBYE_NP];                  /* Δε d: the relaxed P            */
  double dtarget[HFDEA_DEBYE_NP][HFDEA_PT_NVAR];  /* ∂(Δε d)/∂x                     */
} hfdea_debye_eval;

/* One Debye term at one point.
 *   delta_eps     in   Δε (consistent units, the models scale it by ε_s)
 *   x             in   the 7 point variables
 *   P             in   the term's polarization
 *   want_hessian  in   0: skip d2psi and d2psi_dxdP
 *   out           out  the evaluation
 * Returns HFDEA_OK, or HFDEA_RECOVERABLE_INVERTED when J <= 0 or F_θθ <= 0. */
int hfdea_debye_point(double delta_eps, const double x[HFDEA_PT_NVAR],
                      const double P[HFDEA_DEBYE_NP], int want_hessian, hfdea_debye_eval *out);

/* The relaxed polarization P = Δε J C⁻¹ E0 of a term at point x.
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED. */
int hfdea_debye_relaxed(double delta_eps, const double x[HFDEA_PT_NVAR],
                        double P[HFDEA_DEBYE_NP]);
/* The static (relaxed) relative permittivity ε_s/ε0 of a wall: its
 * relative_permittivity (ε∞) plus every Debye term's Δε; without terms the
 * relative_permittivity itself.  What every equilibrium uses. */
double hfdea_static_relative_permittivity(const hfdea_material *m);
/* ==== end Debye ==== */

/* Kelvin-Voigt viscous stress of the wall, P_v = η F Ċ with Ċ = ḞᵀF + FᵀḞ
 * (objective; dissipation P_v : Ḟ = (η/2) Ċ : Ċ >= 0).
 *   eta      in   viscosity (consistent units)
 *   x, xdot  in   point variables and their rates (E0 parts ignored)
 *   P        out  P_v on the F entries (7; E0 entries 0)
 *   dPdx     out  ∂P_v/∂x (7x7), or NULL with dPdxdot
 *   dPdxdot  out  ∂P_v/∂ẋ (7x7) */
void hfdea_point_kelvin_voigt(double eta, const double x[HFDEA_PT_NVAR],
                              const double xdot[HFDEA_PT_NVAR], double P[HFDEA_PT_NVAR],
                              double dPdx[HFDEA_PT_NVAR][HFDEA_PT_NVAR],
                              double dPdxdot[HFDEA_PT_NVAR][HFDEA_PT_NVAR]);

/* Rate of the volume ratio, for the bulk viscosity of the wall:
 *   x      in   point variables (F, E0)
 *   xdot   in   their rates (Ḟ; E0 rates ignored)
 *   Jdot   out  J̇ = ∂J/∂F : Ḟ
 *   dJ     out  ∂J/∂x (7; E0 entries 0)
 *   dJdot  out  ∂J̇/∂x = (∂²J/∂x²) ẋ (7; E0 entries 0) */
void hfdea_point_jdot(const double x[HFDEA_PT_NVAR], const double xdot[HFDEA_PT_NVAR],
                      double *Jdot, double dJ[HFDEA_PT_NVAR], double dJdot[HFDEA_PT_NVAR]);

#endif /* HFDEA_MATERIAL_H */
