/* What the two FEM models share of their plumbing (model_impl.h): the
 * Jacobian pattern of the internal variables of one element, and the Debye
 * terms' element loops.  Written once because both models store the same
 * kinds of internal variables (a symmetric 2-tensor per quadrature point and
 * Maxwell branch, a polarization vector per point and Debye term) against
 * their own dofs, and the pattern's order is part of the DAE's layout. */
#include "model/model_impl.h"

#include <string.h>

#include "fem/debye_qp.h"
#include "hfdea/status.h"
#include "material/material.h"

hfdea_index hfdea_model_internal_pairs(const hfdea_index *udof, int nu, const hfdea_index *a0,
                                       int n_a0, int ncomp, hfdea_index *row, hfdea_index *col) {
  hfdea_index p = 0;
  for (int i = 0; i < nu; i++)
    for (int j = 0; j < nu; j++, p++) {
      row[p] = udof[i];
      col[p] = udof[j];
    }
  for (int q = 0; q < n_a0; q++) {
    for (int i = 0; i < nu; i++)
      for (int m = 0; m < ncomp; m++, p++) {
        row[p] = udof[i];
        col[p] = a0[q] + m;
      }
    for (int m = 0; m < ncomp; m++)
      for (int i = 0; i < nu; i++, p++) {
        row[p] = a0[q] + m;
        col[p] = udof[i];
      }
    for (int m = 0; m < ncomp; m++, p++) row[p] = col[p] = a0[q] + m;
  }
  return p;
}

/* ---- Debye terms ---------------------------------------------------------- */

void hfdea_model_debye_terms(const hfdea_scenario *s, hfdea_debye_terms *d) {
  const double eps_s = hfdea_static_relative_permittivity(&s->material);
  d->n = s->material.n_debye;
  for (int k = 0; k < d->n; k++) {
    d->delta[k] = s->material.debye[k].delta_permittivity / eps_s;
    d->tau[k] = s->material.debye[k].relaxation_time;
  }
}

int hfdea_model_debye_element(const hfdea_debye_terms *d, int n_pts,
                              const double (*pt)[HFDEA_PT_NVAR], const double *w,
                              const hfdea_bcol *B, int nx, const double *P, double *r,
                              double *gP, double *jac) {
  double *K_xx = jac, *blocks = jac ? jac + (size_t)nx * nx : NULL;
  if (jac) memset(K_xx, 0, sizeof(double) * (size_t)nx * nx);
  for (int g = 0; g < n_pts; g++)
    for (int k = 0; k < d->n; k++) {
      const size_t o = ((size_t)g * d->n + k) * HFDEA_DEBYE_NP;
      double *K_xP = blocks, *K_Px = blocks ? blocks + (size_t)nx * HFDEA_DEBYE_NP : NULL;
      const int rc = hfdea_debye_qp(d->delta[k], d->tau[k], pt[g], P + o, B + (size_t)g * nx, nx,
                                    w[g], r, gP + o, K_xx, K_xP, K_Px);
      if (rc != HFDEA_OK) return rc;
      if (blocks) {
        double *K_PP = K_Px + (size_t)HFDEA_DEBYE_NP * nx;
        for (int c = 0; c < HFDEA_DEBYE_NP; c++) K_PP[c] = 1.0 / d->tau[k];
        blocks = K_PP + HFDEA_DEBYE_NP;
      }
    }
  return HFDEA_OK;
}

int hfdea_model_debye_relaxed(const hfdea_debye_terms *d, int n_pts,
                              const double (*pt)[HFDEA_PT_NVAR], double *P) {
  for (int g = 0; g < n_pts; g++)
    for (int k = 0; k < d->n; k++) {
      const size_t o = ((size_t)g * d->n + k) * HFDEA_DEBYE_NP;
      const int rc = hfdea_debye_relaxed(d->delta[k], pt[g], P + o);
      if (rc != HFDEA_OK) return rc;
    }
  return HFDEA_OK;
}

int hfdea_model_debye_energy(const hfdea_debye_terms *d, int n_pts,
                             const double (*pt)[HFDEA_PT_NVAR], const double *w, const double *P,
                             double e[2]) {
  for (int g = 0; g < n_pts; g++)
    for (int k = 0; k < d->n; k++) {
      const size_t o = ((size_t)g * d->n + k) * HFDEA_DEBYE_NP;
      const int rc = hfdea_debye_qp_energy(d->delta[k], d->tau[k], pt[g], P + o, w[g], e);
      if (rc != HFDEA_OK) return rc;
    }
  return HFDEA_OK;
}
