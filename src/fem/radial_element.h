/* The 1-D radial element of the long-fiber model: Q2 u_r and φ, Q1 p on
 * [R0, R1], plus the global axial unknown w (bottom-cap displacement, so
 * λz = 1 - w / L0).  Residual and Jacobian are the gradient and Hessian of
 * L0 ∫ Ψ R dR (2π dropped). */
#ifndef HFDEA_FEM_RADIAL_ELEMENT_H
#define HFDEA_FEM_RADIAL_ELEMENT_H

#include "fem/shape.h"
#include "material/material.h"

enum { RAD_UR = 0, RAD_PHI = 3, RAD_P = 6, RAD_W = 8, RAD_NLOC = 9 };

typedef struct hfdea_radial_qp {
  double N[3], dNdR[3], Np[2];
  double R, weight; /* w_ξ (dR/dξ) R */
} hfdea_radial_qp;

/* Gauss-point data of the element [R0, R1] (nodes R0, mid, R1). */
void hfdea_radial_geometry(double R0, double R1, hfdea_radial_qp qp[HFDEA_GAUSS_1D]);

/* Shape data at local point ξ. */
void hfdea_radial_point_geometry(double R0, double R1, double xi, hfdea_radial_qp *qp);

/* Point variables (F, E0) and pressure at a point; L0 the reference length. */
void hfdea_radial_point_state(const hfdea_radial_qp *q, double L0, const double ue[RAD_NLOC],
                              double x[HFDEA_PT_NVAR], double *p);

/* Element residual and (optionally) Jacobian (row-major RAD_NLOC²). */
int hfdea_radial_element(const hfdea_point_params *prm, const hfdea_radial_qp qp[HFDEA_GAUSS_1D],
                         double L0, const double ue[RAD_NLOC], double re[RAD_NLOC], double *Ke);

#endif
