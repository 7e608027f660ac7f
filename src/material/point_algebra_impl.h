/* Private to src/material: 7-vectors and symmetric 7x7 matrices of the point
 * variables x = (F_rr, F_rz, F_zr, F_zz, F_θθ, E0_R, E0_Z), and the small
 * rank-one updates the chain rules are built from. */
#ifndef HFDEA_POINT_ALGEBRA_IMPL_H
#define HFDEA_POINT_ALGEBRA_IMPL_H

#include <math.h>

#include "material/material.h"

typedef double vec7[HFDEA_PT_NVAR];
typedef double mat7[HFDEA_PT_NVAR][HFDEA_PT_NVAR];

/* J^(-1/3), the isochoric scaling's root.  The wall is nearly incompressible
 * (|J - 1| ~ p/κ, below 1e-2), and there three division-free Newton steps on
 * y^-3 = J from the linear guess reach the rounding floor (2 ulp against
 * pow) for half pow's cost; elsewhere it is 1/cbrt. */
static inline double inv_cbrt(double J) {
  const double newton_range = 0.1; /* |J - 1| where 3 steps converge (error 1e-19) */
  const int newton_steps = 3;
  if (!(fabs(J - 1.0) <= newton_range)) return 1.0 / cbrt(J);
  double y = 1.0 - (J - 1.0) * (1.0 / 3.0);
  for (int k = 0; k < newton_steps; k++) y = y * (4.0 - J * y * y * y) * (1.0 / 3.0);
  return y;
}

/* H += s (u vᵀ + v uᵀ) */
static inline void add_sym_outer(mat7 H, double s, const vec7 u, const vec7 v) {
  for (int i = 0; i < HFDEA_PT_NVAR; i++)
    for (int j = 0; j < HFDEA_PT_NVAR; j++) H[i][j] += s * (u[i] * v[j] + v[i] * u[j]);
}

/* H += s u uᵀ */
static inline void add_outer(mat7 H, double s, const vec7 u) {
  for (int i = 0; i < HFDEA_PT_NVAR; i++)
    for (int j = 0; j < HFDEA_PT_NVAR; j++) H[i][j] += s * u[i] * u[j];
}

/* H += s G */
static inline void add_scaled(mat7 H, double s, const mat7 G) {
  for (int i = 0; i < HFDEA_PT_NVAR; i++)
    for (int j = 0; j < HFDEA_PT_NVAR; j++) H[i][j] += s * G[i][j];
}

/* Set a symmetric pair of entries. */
static inline void set_pair(mat7 H, int i, int j, double v) {
  H[i][j] = v;
  H[j][i] = v;
}

/* The ideal dielectric's field invariant f = J C⁻¹ : (E0 ⊗ E0) of the point
 * variables x, its gradient df and, if want_hessian, its Hessian Hf
 * (enthalpy.c; the Debye terms of dielectric.c use it too). */
void hfdea_field_invariant(const double x[HFDEA_PT_NVAR], int want_hessian, double *f,
                           vec7 df, mat7 Hf);

#endif
