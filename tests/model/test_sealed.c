/* Sealed core: the bore is filled with an incompressible liquid.  Under
 * voltage the radii shrink (the wall cannot thin into the bore), while the
 * bore volume stays constant to 1e-10; with an open lumen the outer radius
 * grows instead.  Both FEM models agree with the sealed long-tube solution. */
#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "equilibrium/equilibrium.h"
#include "workdir.h"

static int solve_levels(const hfdea_scenario *s, double V, hfdea_observables *ref,
                        hfdea_observables *top) {
  hfdea_equilibrium *e = NULL;
  HFDEA_CALL(hfdea_equilibrium_create(s, &e));
  int rc = HFDEA_OK;
  for (int k = 1; k <= 4 && rc == HFDEA_OK; k++) {
    hfdea_control c = {.hanging_mass = s->load.hanging_mass * k / 4.0};
    rc = hfdea_equilibrium_solve(e, &c, ref);
  }
  for (int k = 1; k <= 8 && rc == HFDEA_OK; k++) {
    hfdea_control c = {.hanging_mass = s->load.hanging_mass, .voltage = V * k / 8.0};
    rc = hfdea_equilibrium_solve(e, &c, top);
  }
  hfdea_equilibrium_free(&e);
  return rc;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  hfdea_scenario s;
  fixture_short_fiber1(&s);
  s.core.type = HFDEA_CORE_SEALED;
  s.core.liquid_density = 0.0;      /* compare with the weightless long tube */
  s.core.liquid_bulk_modulus = 0.0; /* incompressible */
  const double V = 2000.0;
  const double V0 = 3.14159265358979323846 * s.geometry.inner_radius * s.geometry.inner_radius *
                    s.geometry.length;
  hfdea_observables ref[3], top[3];
  const hfdea_model_type models[3] = {HFDEA_MODEL_AXISYMMETRIC, HFDEA_MODEL_LONG_FIBER,
                                      HFDEA_MODEL_ANALYTIC};
  for (int m = 0; m < 3; m++) {
    s.model = models[m];
    CHECK(solve_levels(&s, V, &ref[m], &top[m]) == HFDEA_OK);
    const double da = top[m].inner_radius / ref[m].inner_radius - 1.0;
    const double db = top[m].outer_radius / ref[m].outer_radius - 1.0;
    const double dl = top[m].length / ref[m].length - 1.0;
    const double dv = top[m].bore_volume / V0 - 1.0;
    printf("sealed %-12s at %g V: axial %+.6e, inner radial %+.6e, outer radial %+.6e, "
           "bore volume change %+.2e, lumen pressure %.4g Pa\n",
           hfdea_model_name(models[m]), V, dl, da, db, dv, top[m].lumen_pressure);
    CHECK(da < 0.0);
    CHECK(db < 0.0);
    CHECK(dl > 0.0);
    CHECK(fabs(dv) < 1e-10);
    CHECK(fabs(ref[m].bore_volume / V0 - 1.0) < 1e-10);
  }
  for (int m = 0; m < 2; m++) {
    CHECK_REL(top[m].inner_radius, top[2].inner_radius, 1e-6, 0.0);
    CHECK_REL(top[m].length, top[2].length, 1e-6, 0.0);
    CHECK_REL(top[m].lumen_pressure, top[2].lumen_pressure, 1e-4, 0.0);
  }
  /* open lumen, same fiber: the outer radius grows (the paper's Figure 5) */
  s.core.type = HFDEA_CORE_OPEN;
  s.model = HFDEA_MODEL_AXISYMMETRIC;
  hfdea_observables r0, r1;
  CHECK(solve_levels(&s, V, &r0, &r1) == HFDEA_OK);
  printf("open   axisymmetric at %g V: outer radial %+.6e, inner radial %+.6e\n", V,
         r1.outer_radius / r0.outer_radius - 1.0, r1.inner_radius / r0.inner_radius - 1.0);
  CHECK(r1.outer_radius > r0.outer_radius);
  CHECK_DONE();
}
