/* The axisymmetric FEM (sliding ends, full electrodes, no wall weight, nearly
 * incompressible) against the exact long-tube solution at 0 ... 2 kV, for
 * both paper fibers, two other geometries and the Arruda-Boyce and Ogden
 * materials of tests/fixtures.h; then the observed convergence
 * rate of the inner-radius error under radial refinement. */
#include <stdlib.h>

#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "equilibrium/equilibrium.h"
#include "workdir.h"

typedef struct geometry_case {
  const char *name;
  double A, B, L; /* m */
  hfdea_hyper_model hyper;
} geometry_case;

/* Solve 0 V (loaded) then each level; returns the largest relative difference. */
static double compare(const hfdea_scenario *base, hfdea_model_type model, int nr, double vmax,
                      int print) {
  hfdea_scenario fem = *base, ana = *base;
  fem.model = model;
  fem.mesh.radial_elements = nr;
  ana.model = HFDEA_MODEL_ANALYTIC;
  hfdea_equilibrium *ef = NULL, *ea = NULL;
  CHECK(hfdea_equilibrium_create(&fem, &ef) == HFDEA_OK);
  CHECK(hfdea_equilibrium_create(&ana, &ea) == HFDEA_OK);
  if (!ef || !ea) return 1.0;
  double worst = 0.0;
  /* ramp the mass in four steps for the FEM (Newton from the reference state) */
  hfdea_observables of, oa;
  for (int k = 1; k <= 4; k++) {
    hfdea_control c = {.hanging_mass = base->load.hanging_mass * k / 4.0};
    CHECK(hfdea_equilibrium_solve(ef, &c, &of) == HFDEA_OK);
  }
  for (int level = 0; level <= 8; level++) {
    hfdea_control c = {.hanging_mass = base->load.hanging_mass, .voltage = vmax * level / 8.0};
    int rf = hfdea_equilibrium_solve(ef, &c, &of), ra = hfdea_equilibrium_solve(ea, &c, &oa);
    CHECK(rf == HFDEA_OK);
    CHECK(ra == HFDEA_OK);
    if (rf || ra) {
      hfdea_error_print(stderr);
      break;
    }
    const double dl = fabs(of.length / oa.length - 1.0);
    const double da = fabs(of.inner_radius / oa.inner_radius - 1.0);
    const double db = fabs(of.outer_radius / oa.outer_radius - 1.0);
    const double dq = level ? fabs(of.charge / oa.charge - 1.0) : 0.0;
    worst = fmax(worst, fmax(dl, fmax(da, db)));
    if (print)
      printf("  V = %6.0f V: length %.3e, a %.3e, b %.3e, charge %.3e (relative differences)\n",
             c.voltage, dl, da, db, dq);
    CHECK(dq < 1e-4);
  }
  hfdea_equilibrium_free(&ef);
  hfdea_equilibrium_free(&ea);
  return worst;
}

static double inner_radius_error(const hfdea_scenario *base, int nr, double V) {
  hfdea_scenario fem = *base, ana = *base;
  fem.mesh.radial_elements = nr;
  ana.model = HFDEA_MODEL_ANALYTIC;
  hfdea_equilibrium *ef = NULL, *ea = NULL;
  CHECK(hfdea_equilibrium_create(&fem, &ef) == HFDEA_OK);
  CHECK(hfdea_equilibrium_create(&ana, &ea) == HFDEA_OK);
  hfdea_observables of, oa;
  for (int k = 1; k <= 4; k++) {
    hfdea_control c = {.hanging_mass = base->load.hanging_mass * k / 4.0};
    CHECK(hfdea_equilibrium_solve(ef, &c, &of) == HFDEA_OK);
  }
  for (int k = 1; k <= 4; k++) {
    hfdea_control c = {.hanging_mass = base->load.hanging_mass, .voltage = V * k / 4.0};
    CHECK(hfdea_equilibrium_solve(ef, &c, &of) == HFDEA_OK);
  }
  hfdea_control c = {.hanging_mass = base->load.hanging_mass, .voltage = V};
  CHECK(hfdea_equilibrium_solve(ea, &c, &oa) == HFDEA_OK);
  hfdea_equilibrium_free(&ef);
  hfdea_equilibrium_free(&ea);
  return fabs(of.inner_radius - oa.inner_radius) / oa.inner_radius;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const geometry_case cases[] = {
      {"fiber I (Table 1)", 142e-6, 235e-6, 2e-3, HFDEA_HYPER_MOONEY_RIVLIN},
      {"fiber II (Table 1)", 222e-6, 303e-6, 2e-3, HFDEA_HYPER_MOONEY_RIVLIN},
      {"thick wall, neo-Hookean", 60e-6, 250e-6, 1e-3, HFDEA_HYPER_NEO_HOOKEAN},
      {"thin wall, Gent", 400e-6, 450e-6, 3e-3, HFDEA_HYPER_GENT},
      {"fiber I section, Arruda-Boyce", 142e-6, 235e-6, 2e-3, HFDEA_HYPER_ARRUDA_BOYCE},
      {"fiber I section, Ogden (3 terms)", 142e-6, 235e-6, 2e-3, HFDEA_HYPER_OGDEN},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    hfdea_scenario s;
    fixture_fiber1(&s);
    s.geometry.inner_radius = cases[i].A;
    s.geometry.outer_radius = cases[i].B;
    s.geometry.wall_thickness = cases[i].B - cases[i].A;
    s.geometry.length = cases[i].L;
    fixture_set_hyper(&s, cases[i].hyper);
    s.material.density = 0.0;  /* the long tube carries no self-weight */
    s.material.bulk_modulus = 1e8 * 2.0 * (64.5e3 + 17.3e3); /* incompressible limit */
    s.mesh.axial_elements = 2; /* the exact solution is Z-independent */
    /* the thin Gent tube would pull in before 2 kV: stay below its peak */
    const double vmax = cases[i].hyper == HFDEA_HYPER_GENT ? 700.0 : 2000.0;
    printf("%s, A = %g um, B = %g um, up to %g V, 8 radial elements:\n", cases[i].name,
           cases[i].A * 1e6, cases[i].B * 1e6, vmax);
    const double worst = compare(&s, HFDEA_MODEL_AXISYMMETRIC, 8, vmax, 1);
    printf("  axisymmetric: largest relative difference %.3e\n", worst);
    CHECK(worst < 1e-5);
    const double worst1d = compare(&s, HFDEA_MODEL_LONG_FIBER, 32, vmax, 0);
    printf("  long-fiber, 32 radial elements: largest relative difference %.3e\n", worst1d);
    CHECK(worst1d < 1e-7);
  }

  /* convergence of the inner radius at 2 kV, fiber I */
  hfdea_scenario s;
  fixture_fiber1(&s);
  s.geometry.length = 2e-3;
  s.material.density = 0.0;
  s.material.bulk_modulus = 1e8 * 2.0 * (64.5e3 + 17.3e3);
  s.mesh.axial_elements = 2;
  const int nrs[] = {1, 2, 4};
  double err[3];
  printf("axisymmetric, fiber I at 2 kV, radial refinement:\n");
  for (int k = 0; k < 3; k++) {
    err[k] = inner_radius_error(&s, nrs[k], 2000.0);
    printf("radial elements %d: inner-radius relative error %.3e", nrs[k], err[k]);
    if (k) printf(", observed rate %.2f", log(err[k - 1] / err[k]) / log(2.0));
    printf("\n");
  }
  CHECK(log(err[0] / err[1]) / log(2.0) >= 2.9);
  CHECK(log(err[1] / err[2]) / log(2.0) >= 2.9);
  CHECK_DONE();
}
