/* Debye (dielectric relaxation) contributions of one quadrature point to the
 * element equations, for any element whose displacement and potential dofs
 * map to the point variables through sparse B columns (both models), and the
 * term's stored energy and dissipation there.  The pattern of the Maxwell
 * branches (visco_qp.h), with a vector internal variable that couples to the
 * potentials as well as the displacements. */
#ifndef HFDEA_FEM_DEBYE_QP_H
#define HFDEA_FEM_DEBYE_QP_H

#include "fem/bmatrix.h"
#include "material/material.h"

/* Element dofs a point's Debye term may couple (axisymmetric: 18 u + 9 φ). */
enum { DEBYE_MAX_NLOC = HFDEA_BCOL_MAX_NLOC };

/* Blocks of one term at one point, accumulated (+=) into caller arrays.
 *   delta_eps, tau  in   Δε (scaled by ε_s) and τ (s)
 *   x          in   point variables (F, E0)
 *   P          in   the term's polarization at this point
 *   B          in   nloc <= DEBYE_MAX_NLOC sparse columns (the element's dofs)
 *   weight     in   quadrature weight
 *   r          i/o  nloc: + weight Bᵀ ∂Ψ_D/∂x
 *   g_P        out  2: (P - Δε d)/τ, the evolution residual without dP/dt
 *   K_xx       i/o  nloc x nloc row-major, + weight Bᵀ ∂²Ψ_D/∂x² B (NULL: skip all K)
 *   K_xP       out  nloc x 2: weight Bᵀ ∂²Ψ_D/∂x∂P
 *   K_Px       out  2 x nloc: -(1/τ) ∂(Δε d)/∂x B   (the P-P block is I/τ)
 * Returns HFDEA_OK, HFDEA_RECOVERABLE_INVERTED, or HFDEA_ERR_INTERNAL for
 * nloc > DEBYE_MAX_NLOC. */
int hfdea_debye_qp(double delta_eps, double tau, const double x[HFDEA_PT_NVAR],
                   const double P[HFDEA_DEBYE_NP], const hfdea_bcol *B, int nloc, double weight,
                   double *r, double g_P[HFDEA_DEBYE_NP], double *K_xx, double *K_xP,
                   double *K_Px);

/* Energy of one term at one point, accumulated (+=):
 *   e  i/o  e[0] += weight Ψ_D (stored), e[1] += weight 2 Ψ_D/τ (the
 *           dissipation rate -∂Ψ_D/∂P · Ṗ with Ṗ = (Δε d - P)/τ)
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED. */
int hfdea_debye_qp_energy(double delta_eps, double tau, const double x[HFDEA_PT_NVAR],
                          const double P[HFDEA_DEBYE_NP], double weight, double e[2]);

#endif
