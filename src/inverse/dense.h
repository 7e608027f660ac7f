/* Small dense linear algebra for the inverse problems (src/inverse/): the
 * singular value decomposition of a Jacobian with a handful of columns.
 *
 * Why an SVD and not the normal equations: a calibration asks how well the
 * data determine each direction of the parameters, and the answer is the
 * singular values of the (column-scaled) Jacobian -- the condition number,
 * the near-singular directions that an identifiability warning names, the
 * covariance (J^T J)^-1 = V S^-2 V^T and the Levenberg-Marquardt step for
 * any damping, all from one factorization that never squares the condition
 * number.  The problems have at most HFDEA_INVERSE_MAX_PARAMETERS columns,
 * so one-sided Jacobi (Hestenes) is the simplest accurate method: it
 * orthogonalizes the columns by plane rotations and works for m < n (fewer
 * data than parameters: zero singular values), which LAPACK-free C needs.
 * Private to the library. */
#ifndef HFDEA_INVERSE_DENSE_H
#define HFDEA_INVERSE_DENSE_H

/* Singular value decomposition A = U S V^T by one-sided Jacobi.
 *   m, n  in      rows and columns (n >= 1, m >= 1)
 *   a     in/out  m x n, column-major (column j at a + j m); on return
 *                 column j is s[j] u_j (the rotated columns, unnormalized:
 *                 zero for a zero singular value), sorted like s
 *   s     out     n singular values, descending (zeros included)
 *   v     out     n x n, column-major: column j is the right singular
 *                 vector of s[j]
 * Returns HFDEA_OK, or HFDEA_ERR_SOLVER when the sweeps did not converge
 * (not seen for finite input) or the input holds a NaN or infinity. */
int hfdea_dense_svd(int m, int n, double *a, double *s, double *v);

#endif /* HFDEA_INVERSE_DENSE_H */
