/* Private to src/model: constructors of the concrete models and the shared
 * non-dimensionalization.  (What the writers above read of the axisymmetric
 * section is model/section.h.) */
#ifndef HFDEA_MODEL_IMPL_H
#define HFDEA_MODEL_IMPL_H

#include "fem/bmatrix.h"
#include "material/material.h"
#include "model/model.h"

/* Fill length_scale (wall thickness), stress_scale (mu0) and voltage_scale
 * (H sqrt(mu0/ε)) of `m` from the scenario. */
int hfdea_model_scales(const hfdea_scenario *s, hfdea_model *m);

int hfdea_model_axisymmetric_create(const hfdea_scenario *s, hfdea_model **out);
int hfdea_model_long_fiber_create(const hfdea_scenario *s, hfdea_model **out);

/* The Jacobian pairs of one element's internal variables (common.c): (u_i,
 * u_j) for the nu element dofs they act on, then for each of its n_a0
 * (quadrature point, branch or term) blocks, in that order, (u_i, a + m),
 * (a + m, u_i) and (a + m, a + m) for the block's ncomp variables from a
 * (Maxwell branches: HFDEA_SYM4_N on the displacements; Debye terms:
 * HFDEA_DEBYE_NP on the displacements and potentials).
 *   udof      in   nu global dofs (-1: a fixed one, skipped by the DAE)
 *   a0        in   n_a0 first indices of the blocks (extended unknowns)
 *   row, col  out  the pairs (room for nu^2 + n_a0 (2 nu + 1) ncomp)
 * Returns the number of pairs written. */
hfdea_index hfdea_model_internal_pairs(const hfdea_index *udof, int nu, const hfdea_index *a0,
                                       int n_a0, int ncomp, hfdea_index *row, hfdea_index *col);

/* ---- Debye terms (common.c): what both models do with them ---------------- */

/* A model's Debye terms, scaled: Δε_k/ε_s and τ_k (s). */
typedef struct hfdea_debye_terms {
  int n;
  double delta[HFDEA_MAX_DEBYE_TERMS];
  double tau[HFDEA_MAX_DEBYE_TERMS];
} hfdea_debye_terms;

/* The scenario's terms, scaled by its static permittivity. */
void hfdea_model_debye_terms(const hfdea_scenario *s, hfdea_debye_terms *d);

/* One element's Debye terms at its n_pts points.  The element's
 * polarizations P are point-major, then term, then component (2 each).
 *   pt      in   n_pts point states
 *   w       in   n_pts quadrature weights
 *   B       in   n_pts x nx sparse columns (point-major) over the element's
 *                nx dofs (displacements and potentials)
 *   r       i/o  nx: + the terms' forces and charges
 *   gP      out  the element's P rates' residual without Ṗ
 *   jac     out  NULL, or the element's pair values in the order of
 *                hfdea_model_internal_pairs(nx, one block per point and term)
 * Returns HFDEA_OK or HFDEA_RECOVERABLE_INVERTED. */
int hfdea_model_debye_element(const hfdea_debye_terms *d, int n_pts,
                              const double (*pt)[HFDEA_PT_NVAR], const double *w,
                              const hfdea_bcol *B, int nx, const double *P, double *r,
                              double *gP, double *jac);

/* The relaxed P of one element's points (as hfdea_model_debye_element's layout). */
int hfdea_model_debye_relaxed(const hfdea_debye_terms *d, int n_pts,
                              const double (*pt)[HFDEA_PT_NVAR], double *P);

/* Stored energy and dissipation rate (+= into e, scaled) of one element's terms. */
int hfdea_model_debye_energy(const hfdea_debye_terms *d, int n_pts,
                             const double (*pt)[HFDEA_PT_NVAR], const double *w, const double *P,
                             double e[2]);

/* Verification only: distort the axisymmetric mesh's interior nodes. */
int hfdea_model_axisymmetric_distort(hfdea_model *m, double amplitude);

#endif
