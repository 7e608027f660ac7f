/* Reference-element shape functions and quadrature for the Q2/Q1 wall
 * element and the quadratic edge. */
#ifndef HFDEA_FEM_SHAPE_H
#define HFDEA_FEM_SHAPE_H

enum { HFDEA_GAUSS_1D = 3, HFDEA_GAUSS_2D = 9 };

/* 3-point Gauss-Legendre abscissae and weights on [-1, 1] (exact to degree 5). */
extern const double hfdea_gauss3_x[HFDEA_GAUSS_1D];
extern const double hfdea_gauss3_w[HFDEA_GAUSS_1D];

/* Quadratic Lagrange functions on nodes -1, 0, 1 and their derivatives. */
void hfdea_shape_q2_1d(double xi, double N[3], double dN[3]);

/* Biquadratic functions, local node k = kr + 3 kz (kr along ξ, kz along η). */
void hfdea_shape_q2(double xi, double eta, double N[9], double dNdxi[9], double dNdeta[9]);

/* Bilinear functions in corner order (-,-), (+,-), (-,+), (+,+). */
void hfdea_shape_q1(double xi, double eta, double N[4]);

#endif
