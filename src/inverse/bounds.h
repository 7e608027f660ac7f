/* Bounded parameters of the inverse problems: the map between a parameter's
 * value x in its box [min, max] (SI) and an unbounded search coordinate z.
 *
 * Why transforms: Levenberg-Marquardt is an unconstrained method, and a
 * model cannot be evaluated outside its bounds (a negative modulus, a
 * permittivity below 1).  With x = min + (max - min) sig(z), sig the
 * logistic function, every z is a valid x and the bounds are never
 * reached; `log: true` applies the same to ln x, so a relaxation time from
 * 10 ms to 100 s is searched in decades.  The pattern search of `optimize`
 * works in the unit coordinate t = (x - min)/(max - min) (or of ln x)
 * instead, where a bound is a reachable point.  Private to the library. */
#ifndef HFDEA_INVERSE_BOUNDS_H
#define HFDEA_INVERSE_BOUNDS_H

enum { HFDEA_INVERSE_MAX_PARAMETERS = 8 };

typedef struct hfdea_bound {
  double min, max; /* SI, min < max (min > 0 when log)       */
  int log;         /* 1: the coordinate is ln x, not x       */
} hfdea_bound;

/* The unit coordinate t in [0, 1] of x, and back. */
double hfdea_bound_to_unit(const hfdea_bound *b, double x);
double hfdea_bound_from_unit(const hfdea_bound *b, double t);

/* The unbounded coordinate z of x (x strictly inside the box), and back. */
double hfdea_bound_to_z(const hfdea_bound *b, double x);
double hfdea_bound_from_z(const hfdea_bound *b, double z);

/* dx/dz at z: the chain rule from the search coordinate to the value. */
double hfdea_bound_dx_dz(const hfdea_bound *b, double z);

/* ---- the problem: a model evaluated at many parameter vectors at once ----
 *
 * Both methods (lm.h, pattern.h) ask for batches of independent
 * evaluations -- the n columns of a finite-difference Jacobian, the 2n
 * points of a poll -- so that the caller can run them in parallel. */

/* Evaluate the model at n_points parameter vectors.
 *   ctx       in   the caller's context
 *   n_points  in   how many
 *   x         in   n_points x n values (SI), point p at x + p n
 *   out       out  n_points x m outputs, point p at out + p m (residuals
 *                  for a fit; objective and constraints for an optimum)
 *   ok        out  per point: 1 evaluated; 0 the model failed there (a
 *                  solver failure, a pull-in): the method steps back
 * Returns HFDEA_OK, or a negative status that ends the search (memory,
 * I/O, an internal error), its trace recorded. */
typedef int (*hfdea_inverse_eval)(void *ctx, int n_points, const double *x, double *out,
                                  int *ok);

/* Told after every accepted point (the start included), for the console.
 *   ctx          in  the problem's context
 *   iteration    in  0 for the start
 *   value        in  its sum of squares (fit) or objective (search)
 *   x            in  its n values
 *   evaluations  in  the model evaluations so far */
typedef void (*hfdea_inverse_progress)(void *ctx, int iteration, double value, const double *x,
                                       int evaluations);

typedef struct hfdea_inverse_problem {
  int n;                      /* parameters, 1..HFDEA_INVERSE_MAX_PARAMETERS */
  int m;                      /* outputs of one evaluation (>= 1)            */
  const hfdea_bound *bounds;  /* n boxes                                     */
  hfdea_inverse_eval eval;
  void *ctx;
  hfdea_inverse_progress progress; /* may be NULL                          */
} hfdea_inverse_problem;

#endif /* HFDEA_INVERSE_BOUNDS_H */
