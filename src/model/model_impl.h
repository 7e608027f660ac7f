/* Private to src/model: constructors of the concrete models and the shared
 * non-dimensionalization.  (What the writers above read of the axisymmetric
 * section is model/section.h.) */
#ifndef HFDEA_MODEL_IMPL_H
#define HFDEA_MODEL_IMPL_H

#include "model/model.h"

/* Fill length_scale (wall thickness), stress_scale (mu0) and voltage_scale
 * (H sqrt(mu0/ε)) of `m` from the scenario. */
int hfdea_model_scales(const hfdea_scenario *s, hfdea_model *m);

int hfdea_model_axisymmetric_create(const hfdea_scenario *s, hfdea_model **out);
int hfdea_model_long_fiber_create(const hfdea_scenario *s, hfdea_model **out);

/* The Jacobian pairs of one element's Maxwell-branch variables (common.c):
 * (u_i, u_j) for its nu displacement dofs, then for each of its n_a0
 * (quadrature point, branch) blocks, in that order, (u_i, a + m), (a + m,
 * u_i) and (a + m, a + m) for the block's HFDEA_SYM4_N variables from a.
 *   udof      in   nu global displacement dofs
 *   a0        in   n_a0 first indices of the blocks (extended unknowns)
 *   row, col  out  the pairs (room for nu^2 + n_a0 (2 nu + 1) HFDEA_SYM4_N)
 * Returns the number of pairs written. */
hfdea_index hfdea_model_internal_pairs(const hfdea_index *udof, int nu, const hfdea_index *a0,
                                       int n_a0, hfdea_index *row, hfdea_index *col);

/* Verification only: distort the axisymmetric mesh's interior nodes. */
int hfdea_model_axisymmetric_distort(hfdea_model *m, double amplitude);

#endif
