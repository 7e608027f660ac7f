/* The point-to-element pushes through sparse B columns (bmatrix.h), shared by
 * the internal-variable kernels of both models. */
#include "fem/bmatrix.h"

#include "material/material.h"

void hfdea_bcol_gradient(const hfdea_bcol *B, int nloc, const double *g, double weight,
                         double *r) {
  for (int i = 0; i < nloc; i++) {
    double s = 0;
    for (int a = 0; a < B[i].n; a++) s += B[i].coef[a] * g[B[i].var[a]];
    r[i] += weight * s;
  }
}

void hfdea_bcol_hessian(const hfdea_bcol *B, int nloc, const double *H, double weight,
                        double *K) {
  double HB[HFDEA_PT_NVAR][HFDEA_BCOL_MAX_NLOC];
  for (int v = 0; v < HFDEA_PT_NVAR; v++)
    for (int j = 0; j < nloc; j++) {
      double h = 0;
      for (int b = 0; b < B[j].n; b++) h += H[v * HFDEA_PT_NVAR + B[j].var[b]] * B[j].coef[b];
      HB[v][j] = weight * h;
    }
  for (int i = 0; i < nloc; i++) {
    double *row = K + (size_t)i * nloc;
    for (int a = 0; a < B[i].n; a++) {
      const double c = B[i].coef[a];
      const double *hb = HB[B[i].var[a]];
      for (int j = 0; j < nloc; j++) row[j] += c * hb[j];
    }
  }
}
