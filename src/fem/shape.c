#include "fem/shape.h"

#include <math.h>

/* ±sqrt(3/5), weights 5/9, 8/9 */
const double hfdea_gauss3_x[HFDEA_GAUSS_1D] = {-0.77459666924148337704, 0.0,
                                               0.77459666924148337704};
const double hfdea_gauss3_w[HFDEA_GAUSS_1D] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

void hfdea_shape_q2_1d(double x, double N[3], double dN[3]) {
  N[0] = 0.5 * x * (x - 1.0);
  N[1] = 1.0 - x * x;
  N[2] = 0.5 * x * (x + 1.0);
  dN[0] = x - 0.5;
  dN[1] = -2.0 * x;
  dN[2] = x + 0.5;
}

void hfdea_shape_q2(double xi, double eta, double N[9], double dNdxi[9], double dNdeta[9]) {
  double a[3], da[3], b[3], db[3];
  hfdea_shape_q2_1d(xi, a, da);
  hfdea_shape_q2_1d(eta, b, db);
  for (int kz = 0; kz < 3; kz++)
    for (int kr = 0; kr < 3; kr++) {
      const int k = kr + 3 * kz;
      N[k] = a[kr] * b[kz];
      dNdxi[k] = da[kr] * b[kz];
      dNdeta[k] = a[kr] * db[kz];
    }
}

void hfdea_shape_q1(double xi, double eta, double N[4]) {
  N[0] = 0.25 * (1.0 - xi) * (1.0 - eta);
  N[1] = 0.25 * (1.0 + xi) * (1.0 - eta);
  N[2] = 0.25 * (1.0 - xi) * (1.0 + eta);
  N[3] = 0.25 * (1.0 + xi) * (1.0 + eta);
}
