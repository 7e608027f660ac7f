/* The DAE tests' common pieces: the small fiber I they set up (test_dae_jacobian.c,
 * test_small_signal.c), and the perturbed non-equilibrium state at which
 * the Jacobian tests (test_dae_jacobian*.c) compare the iteration matrix
 * with differences: the static state plus a reproducible random offset,
 * random rates, the weight's displacement and the electrode potential
 * moved off it. */
#ifndef HFDEA_TESTS_SOLVER_DAE_STATE_H
#define HFDEA_TESTS_SOLVER_DAE_STATE_H

#include <stdlib.h>

#include "fixtures.h"
#include "model/model_impl.h"
#include "solver/transient.h"

/* Fiber I, 0.5 mm long on 2 x 2 elements (a few hundred unknowns), the
 * FEM model `model` (0 axisymmetric, 1 long fiber), damped, with two
 * Maxwell branches when bit 0 of `visco` is set and two Debye terms when
 * bit 1 is. */
static inline void dae_small_fiber1(hfdea_scenario *s, int model, int visco) {
  fixture_fiber1(s);
  s->model = model ? HFDEA_MODEL_LONG_FIBER : HFDEA_MODEL_AXISYMMETRIC;
  s->geometry.length = 0.5e-3;
  s->mesh.radial_elements = 2;
  s->mesh.axial_elements = 2;
  s->load.mass_damping = 0.01;
  if (visco & 1) {
    s->material.n_branches = 2;
    s->material.branch[0] = (hfdea_maxwell_branch){20e3, 0.5};
    s->material.branch[1] = (hfdea_maxwell_branch){50e3, 0.01};
  }
  if (visco & 2) {
    s->material.n_debye = 2;
    s->material.debye[0] = (hfdea_debye_term){1.2, 1e-3};
    s->material.debye[1] = (hfdea_debye_term){0.4, 0.2};
  }
}

/* The DAE tests' problem: the 0.6 g weight, rtol 1e-6, and with
 * `rc_circuit` a 1 GΩ series resistance (and leakage without Debye terms,
 * bit 1 of `visco`: a scenario refuses the two together). */
static inline hfdea_transient_params dae_test_params(int visco, int rc_circuit,
                                                     double (*source)(void *, double)) {
  return (hfdea_transient_params){.control = {.hanging_mass = 0.6e-3},
                                  .rtol = 1e-6, .atol = 1e-10,
                                  .series_resistance = rc_circuit ? 1e9 : 0.0,
                                  .leakage_rate = rc_circuit && !(visco & 2) ? 0.3 : 0.0,
                                  .source = source};
}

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
