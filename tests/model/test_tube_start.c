/* The first static solve starts from the incompressible long tube mapped
 * onto the model (model op tube_state).  Without wall weight, under a
 * hanging mass and sliding ends, the uniform stretch is the exact solution
 * of the incompressible problem, so the nearly incompressible FEM
 * equilibrium (κ = 1000 μ0) must lie within O(μ0/κ) of the start in every
 * field: displacements, pressures (from the tube's radial stress, Maxwell
 * stress included: 13 % off at 1 kV if it is left out) and, at a voltage,
 * the logarithmic potential.  And Newton from there must need only the few
 * iterations of a start that close.
 * With clamped ends the tube is no solution near the clamps, but the start
 * must not depend on the mesh there: its residual (scaled as the static
 * solver scales it) stays the same as the axial elements shrink 16-fold.
 * A start that sets u_r = 0 on the end row alone jumps within the end
 * element, and its residual grows with the axial element count. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "equilibrium/equilibrium.h"
#include "model/model.h"
#include "workdir.h"

/* the start is within this of the equilibrium, relative to each field's
 * largest magnitude: a few μ0/κ = 1e-3 */
#define FIELD_TOLERANCE 5e-3
/* iterations of the first solve from the tube start */
enum { MAX_FIRST_ITERATIONS = 3 };
/* the clamped start's residual on 4 x 688 over that on 4 x 43, at most */
#define CLAMPED_GROWTH_MAX 1.5
#define HELD_PRESTRETCH 1.1248 /* the held fiber of bench/peer/fiber1-held.yaml */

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

/* Max-norm of the clamped held fiber's residual at the tube start on a
 * 4 x nz mesh, each row scaled by 1 / unknown_scale (the static solver's
 * norm); < 0 on failure. */
static double clamped_start_residual(int nz) {
  hfdea_scenario s;
  fixture_fiber1(&s);
  s.mesh.radial_elements = 4;
  s.mesh.axial_elements = nz;
  s.ends.top = s.ends.bottom = HFDEA_END_CLAMPED;
  const double lambda = HELD_PRESTRETCH;
  hfdea_model *m = NULL;
  if (hfdea_model_create(&s, &m) != HFDEA_OK) return -1.0;
  const hfdea_control c = {.length_control = 1, .length = lambda * s.geometry.length};
  double *x = malloc(sizeof(double) * (size_t)m->n), *r = malloc(sizeof(double) * (size_t)m->n);
  double norm = -1.0;
  if (x && r && m->ops->set_control(m, &c) == HFDEA_OK) {
    m->ops->tube_state(m, lambda, s.geometry.inner_radius / sqrt(lambda), 0.0, x);
    if (m->ops->residual(m, x, r) == HFDEA_OK) {
      norm = 0.0;
      for (hfdea_index i = 0; i < m->n; i++) norm = fmax(norm, fabs(r[i]) / m->unknown_scale[i]);
    }
  }
  free(x);
  free(r);
  hfdea_model_free(&m);
  return norm;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  run_case("long-fiber, 0 V", HFDEA_MODEL_LONG_FIBER, 0.0);
  run_case("long-fiber, 1 kV", HFDEA_MODEL_LONG_FIBER, 1000.0);
  run_case("axisymmetric 4x8, 0 V", HFDEA_MODEL_AXISYMMETRIC, 0.0);
  run_case("axisymmetric 4x8, 1 kV", HFDEA_MODEL_AXISYMMETRIC, 1000.0);
  const double coarse = clamped_start_residual(43), fine = clamped_start_residual(688);
  printf("clamped held start: residual %.3e on 4x43, %.3e on 4x688 (ratio %.2f)\n", coarse, fine,
         fine / coarse);
  CHECK(coarse > 0.0 && fine > 0.0);
  CHECK(fine <= CLAMPED_GROWTH_MAX * coarse);
  CHECK_DONE();
}
