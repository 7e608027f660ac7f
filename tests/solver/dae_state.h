/* The perturbed non-equilibrium state at which the DAE Jacobian tests
 * (test_dae_jacobian*.c) compare the iteration matrix with differences:
 * the static state plus a reproducible random offset, random rates, the
 * weight's displacement and the electrode potential moved off it. */
#ifndef HFDEA_TESTS_SOLVER_DAE_STATE_H
#define HFDEA_TESTS_SOLVER_DAE_STATE_H

#include <stdlib.h>

#include "model/model_impl.h"
#include "solver/transient.h"

/* y, ẏ (N = hfdea_transient_size(tr) values each, caller's) of transient
 * tr on model m, from the seed. */
static inline void dae_perturbed_state(hfdea_transient *tr, const hfdea_model *m, unsigned seed,
                                       double *y, double *yp) {
  const hfdea_index N = hfdea_transient_size(tr);
  const double *y0 = hfdea_transient_static_state(tr);
  srand(seed);
  for (hfdea_index i = 0; i < N; i++) {
    y[i] = y0[i] + 0.02 * ((double)rand() / RAND_MAX - 0.5);
    yp[i] = 0.5 * ((double)rand() / RAND_MAX - 0.5);
  }
  y[m->w_index] = -0.2;
  y[m->ve_index] = 0.05;
}

#endif
