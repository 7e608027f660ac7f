/* A scenario built in code (no YAML), for tests below the loader: fiber I of
 * the paper with every value the loader would default filled in. */
#ifndef HFDEA_TESTS_FIXTURES_H
#define HFDEA_TESTS_FIXTURES_H

#include <string.h>

#include "hfdea/scenario.h"

static inline void fixture_fiber1(hfdea_scenario *s) {
  memset(s, 0, sizeof *s);
  s->schema_version = 1;
  strcpy(s->name, "fixture-fiber-I");
  s->geometry.inner_radius = 142e-6;
  s->geometry.outer_radius = 235e-6;
  s->geometry.wall_thickness = 93e-6;
  s->geometry.length = 20e-3;
  s->material.hyperelastic.model = HFDEA_HYPER_MOONEY_RIVLIN;
  s->material.hyperelastic.C10 = 64.5e3;
  s->material.hyperelastic.C01 = 17.3e3;
  s->material.bulk_modulus = 1000.0 * 2.0 * (64.5e3 + 17.3e3);
  s->material.density = 1000.0;
  s->material.relative_permittivity = 2.8;
  s->material.wall_damping = 1;
  s->core.type = HFDEA_CORE_OPEN;
  s->ends.top = s->ends.bottom = HFDEA_END_SLIDING;
  s->electrodes.outer_coverage[0] = 0.0;
  s->electrodes.outer_coverage[1] = 1.0;
  s->load.hanging_mass = 0.6e-3;
  s->load.gravity = 9.81;
  s->protocol.type = HFDEA_PROTOCOL_STAIRCASE;
  s->protocol.start = 0.0;
  s->protocol.step = 250.0;
  s->protocol.max = 2000.0;
  s->protocol.dwell = 5.0;
  s->protocol.rise_time = 1e-3;
  s->study = HFDEA_STUDY_STATIC;
  s->model = HFDEA_MODEL_AXISYMMETRIC;
  s->mesh.radial_elements = 4;
  s->mesh.axial_elements = 8;
  s->mesh.order = 2;
  s->mesh.axial_grading = 1.0;
  s->solver.rtol = 1e-6;
  s->solver.atol = 1e-10;
  strcpy(s->output.directory, "out/fixture");
}

/* Fiber I shortened to 2 mm, without inertia and nearly incompressible
 * (kappa = 1e8 mu0), on 8 x 2 elements: an end-dominated piece that solves
 * in milliseconds (the blocked-force and sealed-core tests). */
static inline void fixture_short_fiber1(hfdea_scenario *s) {
  fixture_fiber1(s);
  s->geometry.length = 2e-3;
  s->material.density = 0.0;
  s->material.bulk_modulus = 1e8 * 2.0 * (64.5e3 + 17.3e3);
  s->mesh.radial_elements = 8;
  s->mesh.axial_elements = 2;
}

/* Fiber I as the 1-D long-fiber model on 4 radial elements (the transient
 * tests' fast twin of the axisymmetric model). */
static inline void fixture_long_fiber1(hfdea_scenario *s) {
  fixture_fiber1(s);
  s->model = HFDEA_MODEL_LONG_FIBER;
  s->mesh.radial_elements = 4;
}

/* Set the hyperelastic model with constants of the same initial modulus as fiber I. */
static inline void fixture_set_hyper(hfdea_scenario *s, hfdea_hyper_model m) {
  const double mu0 = 2.0 * (64.5e3 + 17.3e3);
  hfdea_hyperelastic *h = &s->material.hyperelastic;
  memset(h, 0, sizeof *h);
  h->model = m;
  switch (m) {
    case HFDEA_HYPER_NEO_HOOKEAN: h->mu = mu0; break;
    case HFDEA_HYPER_MOONEY_RIVLIN: h->C10 = 64.5e3; h->C01 = 17.3e3; break;
    case HFDEA_HYPER_YEOH: h->C10 = 0.5 * mu0; h->C20 = -0.02 * mu0; h->C30 = 0.004 * mu0; break;
    case HFDEA_HYPER_GENT: h->mu = mu0; h->Jm = 10.0; break;
    case HFDEA_HYPER_ARRUDA_BOYCE: h->mu = mu0; h->locking_stretch = 2.5; break;
    case HFDEA_HYPER_OGDEN: /* Σ mu_p = mu0; a stiffening and a negative-exponent term */
      h->n_terms = 3;
      h->mu_p[0] = 0.8 * mu0; h->alpha_p[0] = 1.3;
      h->mu_p[1] = 0.05 * mu0; h->alpha_p[1] = 5.0;
      h->mu_p[2] = 0.15 * mu0; h->alpha_p[2] = -2.0;
      break;
  }
}
#endif
