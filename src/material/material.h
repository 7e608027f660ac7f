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

/* Evaluate W and its derivatives.
 *   h      in   model and constants
 *   I1b    in   Ī1 (>= 3 for a real deformation)
 *   I2b    in   Ī2
 *   out    out  energy and partials
 * Returns HFDEA_OK, or HFDEA_RECOVERABLE_INVERTED (> 0) when Gent's locking
 * stretch is reached (Ī1 - 3 >= Jm): the caller should cut the step. */
int hfdea_wiso_eval(const hfdea_hyperelastic *h, double I1b, double I2b, hfdea_wiso *out);

/* Principal-stretch "tensions" m_i = λ_i ∂W/∂λ_i of the incompressible
 * material (λr λθ λz = 1, so Ī = I), as used by the long-tube solution:
 *   lambda  in   principal stretches (λr, λz, λθ)
 *   m       out  m_i, same order
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED (Gent locking). */
int hfdea_principal_tensions(const hfdea_hyperelastic *h, const double lambda[3], double m[3]);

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

#endif /* HFDEA_MATERIAL_H */
