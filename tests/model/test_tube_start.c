/* The first static solve starts from the incompressible long tube mapped
 * onto the model (model op tube_state).  Without wall weight, under a
 * hanging mass and sliding ends, the uniform stretch is the exact solution
 * of the incompressible problem, so the nearly incompressible FEM
 * equilibrium (κ = 1000 μ0) must lie within O(μ0/κ) of the start in every
 * field: displacements, pressures (from the tube's radial stress, Maxwell
 * stress included: 13 % off at 1 kV if it is left out) and, at a voltage,
 * the logarithmic potential.  And Newton from there must need only the few
 * iterations of a start that close. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "equilibrium/equilibrium.h"
#include "workdir.h"

/* the start is within this of the equilibrium, relative to each field's
 * largest magnitude: a few μ0/κ = 1e-3 */
#define FIELD_TOLERANCE 5e-3
/* iterations of the first solve from the tube start */
enum { MAX_FIRST_ITERATIONS = 3 };

static void run_case(const char *label, hfdea_model_type model, double V) {
  hfdea_scenario s;
  fixture_fiber1(&s);
  s.material.density = 0.0; /* no wall weight: the uniform stretch holds */
  s.model = model;
  s.mesh.radial_elements = 4;
  s.mesh.axial_elements = 8;
  hfdea_scenario ana = s;
  ana.model = HFDEA_MODEL_ANALYTIC;
  const hfdea_control c = {.hanging_mass = s.load.hanging_mass, .voltage = V};
  hfdea_equilibrium *ef = NULL, *ea = NULL;
  hfdea_observables of, oa;
  CHECK(hfdea_equilibrium_create(&s, &ef) == HFDEA_OK);
  CHECK(hfdea_equilibrium_create(&ana, &ea) == HFDEA_OK);
  if (!ef || !ea) return;
  CHECK(hfdea_equilibrium_solve(ea, &c, &oa) == HFDEA_OK);
  CHECK(hfdea_equilibrium_solve(ef, &c, &of) == HFDEA_OK);
  hfdea_equilibrium_stats st;
  hfdea_equilibrium_get_stats(ef, &st);
  hfdea_model *m = hfdea_equilibrium_model(ef);
  const double *x = hfdea_equilibrium_state(ef);
  double *xt = malloc(sizeof(double) * (size_t)m->n);
  hfdea_dynamics dyn;
  CHECK(xt && m->ops->tube_state && m->ops->dynamics(m, &dyn) == HFDEA_OK);
  if (!xt || !m->ops->tube_state) {
    free(xt);
    hfdea_equilibrium_free(&ef);
    hfdea_equilibrium_free(&ea);
    return;
  }
  m->ops->tube_state(m, oa.length / s.geometry.length, oa.inner_radius, V, xt);
  /* field by field: 0 displacement, 1 potential, 2 pressure */
  double diff[3] = {0}, size[3] = {0};
  for (hfdea_index i = 0; i < m->n; i++) {
    const int f = dyn.is_displacement[i] ? 0 : m->is_potential[i] ? 1 : 2;
    diff[f] = fmax(diff[f], fabs(x[i] - xt[i]));
    size[f] = fmax(size[f], fabs(x[i]));
  }
  printf("%-28s first solve %ld iterations; start against the equilibrium: displacement "
         "%.2e, potential %.2e, pressure %.2e (relative)\n",
         label, st.newton_iterations, diff[0] / size[0], size[1] > 0 ? diff[1] / size[1] : 0.0,
         diff[2] / size[2]);
  CHECK(st.newton_iterations <= MAX_FIRST_ITERATIONS);
  for (int f = 0; f < 3; f++)
    if (size[f] > 0.0) CHECK(diff[f] <= FIELD_TOLERANCE * size[f]);
  /* a wrong start is noticed: the reference state is far from it */
  double far = 0.0;
  for (hfdea_index i = 0; i < m->n; i++)
    if (dyn.is_displacement[i]) far = fmax(far, fabs(xt[i]));
  CHECK(far > 20.0 * diff[0]);
  free(xt);
  hfdea_equilibrium_free(&ef);
  hfdea_equilibrium_free(&ea);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  run_case("long-fiber, 0 V", HFDEA_MODEL_LONG_FIBER, 0.0);
  run_case("long-fiber, 1 kV", HFDEA_MODEL_LONG_FIBER, 1000.0);
  run_case("axisymmetric 4x8, 0 V", HFDEA_MODEL_AXISYMMETRIC, 0.0);
  run_case("axisymmetric 4x8, 1 kV", HFDEA_MODEL_AXISYMMETRIC, 1000.0);
  CHECK_DONE();
}
