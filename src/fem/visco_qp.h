/* Viscoelastic (Maxwell-branch) contributions of one quadrature point to the
 * element equations, for any element whose displacement dofs map to the
 * point variables through sparse B columns, and the branch's stored energy
 * and dissipation there (the energy balance of the transient). */
#ifndef HFDEA_FEM_VISCO_QP_H
#define HFDEA_FEM_VISCO_QP_H

#include "fem/bmatrix.h"
#include "material/material.h"

/* Element displacement dofs a point may have (the axisymmetric wall: 18). */
enum { VISCO_MAX_NLOC = 18 };

/* Blocks of a point's branches, all at once, accumulated (+=) into caller arrays.
 *   n_branches  in   number of branches
 *   G, tau      in   n_branches moduli (scaled) and relaxation times (s)
 *   x           in   point variables (F, E0)
 *   A           in   n_branches x 4: each branch's internal variable at this point
 *   B           in   nloc <= VISCO_MAX_NLOC sparse columns (the element's displacement dofs)
 *   weight      in   quadrature weight (incl. R and the Jacobian determinant)
 *   r_u         i/o  nloc: + weight Bᵀ Σ_k ∂Ψv_k/∂F
 *   g_A         out  n_branches x 4: (A_k - C̄⁻¹)/τ_k, the evolution residuals without
 *                    dA/dt; NULL skips them (the overstress alone, e.g. for reactions)
 *   K_uu        i/o  nloc x nloc row-major, + weight Bᵀ Σ_k ∂²Ψv_k/∂F² B   (NULL: skip all K)
 *   blocks      out  per branch, one after the other (2 nloc 4 + 4 values each):
 *                    K_uA  nloc x 4: weight Bᵀ ∂²Ψv_k/∂F∂A_k,
 *                    K_Au  4 x nloc: -(1/τ_k) ∂C̄⁻¹/∂F B,
 *                    K_AA  4: the A-A block's diagonal 1/τ_k.
 *                    Needs g_A when K_uu is given.
 * Returns HFDEA_OK, HFDEA_RECOVERABLE_INVERTED, or HFDEA_ERR_INTERNAL for nloc > VISCO_MAX_NLOC
 * (or K_uu without g_A). */
int hfdea_visco_qp(int n_branches, const double *G, const double *tau,
                   const double x[HFDEA_PT_NVAR], const double *A, const hfdea_bcol *B, int nloc,
                   double weight, double *r_u, double *g_A, double *K_uu, double *blocks);

/* Values per branch in hfdea_visco_qp's blocks. */
#define HFDEA_VISCO_BLOCK(nloc) (2 * (nloc) * HFDEA_SYM4_N + HFDEA_SYM4_N)

/* Energy of one branch at one point, accumulated (+=):
 *   G, tau, x, A, weight   in   as hfdea_visco_qp
 *   e      i/o  e[0] += weight Ψ_v (stored), e[1] += weight Ψ_v/τ (dissipation
 *               rate: -∂Ψ_v/∂A : Ȧ with Ȧ = (C̄⁻¹ - A)/τ is (G/2τ)(C̄:A - 3))
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED. */
int hfdea_visco_qp_energy(double G, double tau, const double x[HFDEA_PT_NVAR],
                          const double A[HFDEA_SYM4_N], double weight, double e[2]);

#endif
