/* What the two FEM models share of their plumbing (model_impl.h): the
 * Jacobian pattern of the Maxwell-branch variables of one element.  Written
 * once because both models store the same kind of internal variables (one
 * symmetric 2-tensor per quadrature point and branch) against their own
 * displacement dofs, and the pattern's order is part of the DAE's layout. */
#include "model/model_impl.h"

#include "material/material.h"

hfdea_index hfdea_model_internal_pairs(const hfdea_index *udof, int nu, const hfdea_index *a0,
                                       int n_a0, hfdea_index *row, hfdea_index *col) {
  hfdea_index p = 0;
  for (int i = 0; i < nu; i++)
    for (int j = 0; j < nu; j++, p++) {
      row[p] = udof[i];
      col[p] = udof[j];
    }
  for (int q = 0; q < n_a0; q++) {
    for (int i = 0; i < nu; i++)
      for (int m = 0; m < HFDEA_SYM4_N; m++, p++) {
        row[p] = udof[i];
        col[p] = a0[q] + m;
      }
    for (int m = 0; m < HFDEA_SYM4_N; m++)
      for (int i = 0; i < nu; i++, p++) {
        row[p] = a0[q] + m;
        col[p] = udof[i];
      }
    for (int m = 0; m < HFDEA_SYM4_N; m++, p++) row[p] = col[p] = a0[q] + m;
  }
  return p;
}
