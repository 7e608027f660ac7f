/* The electro-elastic wall element: Q2 displacement (u_r, u_z) and potential
 * φ, Q1 pressure p, on an isoparametric 9-node quadrilateral in (R, Z).
 * Residual and Jacobian are the gradient and Hessian of the element's part
 * of the enthalpy functional Π = ∫ Ψ R dR dZ (2π dropped), so the element
 * matrix is symmetric. */
#ifndef HFDEA_FEM_WALL_ELEMENT_H
#define HFDEA_FEM_WALL_ELEMENT_H

#include "fem/shape.h"
#include "material/material.h"

/* Local dof layout: u_r of the 9 nodes, u_z, φ, then p of the 4 corners. */
enum { WALL_UR = 0, WALL_UZ = 9, WALL_PHI = 18, WALL_P = 27, WALL_NLOC = 31 };

/* Precomputed data of one quadrature point. */
typedef struct hfdea_wall_qp {
  double N[9], dNdR[9], dNdZ[9]; /* Q2 functions and reference gradients   */
  double NoR[9];                 /* N / R: ∂F_θθ/∂u_r of each node          */
  double Np[4];                  /* Q1 pressure functions                  */
  double R;                      /* radius of the point                    */
  double weight;                 /* w_ξ w_η |det ∂(R,Z)/∂(ξ,η)| R          */
} hfdea_wall_qp;

/* Shape data at local point (ξ, η) of the element with node coordinates Rn, Zn.
 * Returns HFDEA_OK or HFDEA_ERR_INPUT when the map is singular or inverted. */
int hfdea_wall_point_geometry(const double Rn[9], const double Zn[9], double xi, double eta,
                              hfdea_wall_qp *qp);

/* Shape data at the 3x3 Gauss points. */
int hfdea_wall_geometry(const double Rn[9], const double Zn[9], hfdea_wall_qp qp[HFDEA_GAUSS_2D]);

/* The 7 point variables x = (F, E0) and the pressure at a point.
 *   qp  in   shape data of the point
 *   ue  in   element dofs (WALL_NLOC)
 *   x   out  F_rr, F_rz, F_zr, F_zz, F_θθ, E0_R, E0_Z
 *   p   out  pressure (may be NULL) */
void hfdea_wall_point_state(const hfdea_wall_qp *qp, const double ue[WALL_NLOC],
                            double x[HFDEA_PT_NVAR], double *p);

/* Element residual and (optionally) Jacobian.
 *   prm          in   material
 *   qp           in   the element's Gauss-point data
 *   body_force   in   weight per unit volume (acts in -z)
 *   ue           in   element dofs
 *   re           out  residual (WALL_NLOC), overwritten
 *   Ke           out  Jacobian, row-major WALL_NLOC x WALL_NLOC, overwritten; NULL to skip
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED (> 0). */
int hfdea_wall_element(const hfdea_point_params *prm, const hfdea_wall_qp qp[HFDEA_GAUSS_2D],
                       double body_force, const double ue[WALL_NLOC], double re[WALL_NLOC],
                       double *Ke);

/* The potential rows of the element residual alone (the charge of a state
 * needs no more), the same bits as hfdea_wall_element's re[WALL_PHI + k].
 *   prm     in   material
 *   qp      in   the element's Gauss-point data
 *   ue      in   element dofs
 *   re_phi  out  the 9 potential rows, overwritten
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED (> 0). */
int hfdea_wall_element_potential(const hfdea_point_params *prm,
                                 const hfdea_wall_qp qp[HFDEA_GAUSS_2D],
                                 const double ue[WALL_NLOC], double re_phi[9]);

/* The wall's damping (model.h: bulk_damping_time, wall_damping_time). */
typedef struct hfdea_wall_damping {
  double tau_b;  /* s, bulk viscosity η_bulk / κ (0: none)        */
  double tau_v;  /* s, Kelvin-Voigt viscosity η / μ0 (0: none)    */
} hfdea_wall_damping;

/* The element of the transient: the static residual with the viscous rate
 * terms at (ue, ue_dot) — the Kelvin-Voigt stress in the momentum rows and
 * κ τ_b J̇ in the pressure rows — and (Ke) its derivative ∂r/∂ue + cj ∂r/∂ue_dot,
 * in one pass (the point state is shared).  Arguments as hfdea_wall_element,
 * and
 *   damp     in   the viscosities
 *   ue_dot   in   element dof rates
 *   cj       in   the rates' weight in Ke (IDA's α/h)
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED (> 0). */
int hfdea_wall_element_rate(const hfdea_point_params *prm, const hfdea_wall_qp qp[HFDEA_GAUSS_2D],
                            double body_force, const hfdea_wall_damping *damp,
                            const double ue[WALL_NLOC], const double ue_dot[WALL_NLOC],
                            double cj, double re[WALL_NLOC], double *Ke);

#endif
