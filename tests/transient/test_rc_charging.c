/* RC charging through the series resistance (docs/physics.md §5): the source
 * jumps 0 -> V1 at t = 0 and the electrode voltage follows
 * V_e(t) = V1 (1 - exp(-t / RC)), C = q/V of the fiber from a static solve
 * at V1.  V1 = 50 V is small (V1/V_ref ≈ 7e-3): the actuation strain, and so
 * the relative change of C during the charge, is ~1e-5, well below the 1e-3
 * tolerance on |V_e - V_RC| / V1 over 0 .. 6 RC.  The electrode current
 * (V_s - V_e)/R, and q = C V_e are checked the same way.  Long-fiber model
 * (C = 2π ε l / ln(b/a), the long-tube value, printed); then the
 * axisymmetric model (sliding ends, full electrodes, small mesh). */
#include "check.h"
#include "core/constants.h"
#include "fixtures.h"
#include "tr_common.h"
#include "workdir.h"

static void rc_case(hfdea_scenario *s, double R, double V1) {
  hfdea_equilibrium *eq_s = NULL, *eq = NULL;
  hfdea_reference ref, ref0;
  hfdea_observables o1, o0;
  CHECK(tr_static(s, V1, &eq_s, &ref, &o1) == HFDEA_OK);
  const double C = o1.charge / o1.voltage;
  const double eps = HFDEA_EPSILON0 * s->material.relative_permittivity;
  const double C_tube = 2.0 * TR_PI * eps * o1.length / log(o1.outer_radius / o1.inner_radius);
  const double RC = R * C;
  hfdea_equilibrium_free(&eq_s);
  CHECK(tr_static(s, 0.0, &eq, &ref0, &o0) == HFDEA_OK);
  const tr_step st = {.V0 = 0.0, .V1 = V1, .rise = 0.0};
  tr_history h;
  CHECK(tr_run_step(eq, &ref0.control, &st, 1e-8, 1e-12, R, 6.0 * RC, RC / 50.0, &h) ==
        HFDEA_OK);
  double err_v = 0.0, err_q = 0.0, err_i = 0.0, t_worst = 0.0;
  for (int i = 1; i < h.n; i++) { /* row 0: before the jump */
    const double x = exp(-h.t[i] / RC);
    const double Ve = V1 * (1.0 - x);
    const double e = fabs(h.ve[i] - Ve) / V1;
    if (e > err_v) {
      err_v = e;
      t_worst = h.t[i];
    }
    err_q = fmax(err_q, fabs(h.charge[i] - C * h.ve[i]) / (C * V1));
    /* current from the source: (V_s - V_e)/R = (V1/R) exp(-t/RC) */
    err_i = fmax(err_i, fabs((h.vs[i] - h.ve[i]) / R - V1 / R * x) / (V1 / R));
  }
  const double strain = (h.length[h.n - 1] - o0.length) / o0.length;
  printf("%s: C %.6e F (long tube %.6e, %+.2e), R %.3g ohm, RC %.6e s\n",
         hfdea_model_name(s->model), C, C_tube, C / C_tube - 1.0, R, RC);
  printf("  max |V_e - V1 (1 - exp(-t/RC))| / V1 = %.3e (at t = %.2f RC); "
         "max |q - C V_e| / (C V1) = %.3e; current %.3e; V_e(6RC)/V1 = %.6f\n",
         err_v, t_worst / RC, err_q, err_i, h.ve[h.n - 1] / V1);
  printf("  axial strain at 6 RC %.3e; %ld steps, %.2f s\n", strain, h.stats.steps,
         h.wall_seconds);
  CHECK(h.n > 300);
  CHECK(err_v < 1e-3);
  CHECK(err_q < 1e-3);
  CHECK(err_i < 1e-3);
  CHECK(fabs(h.ve[0]) < 1e-12 * V1); /* V_e continuous across the source jump */
  CHECK(fabs(h.ve[1]) < 1e-6 * V1);
  tr_history_free(&h);
  hfdea_equilibrium_free(&eq);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const double w0 = hfdea_wall_clock();
  hfdea_scenario s;
  fixture_long_fiber1(&s);
  s.load.mass_damping = 0.05;
  rc_case(&s, 1e9, 50.0);
  fixture_fiber1(&s);
  s.model = HFDEA_MODEL_AXISYMMETRIC;
  s.geometry.length = 2e-3;
  s.mesh.radial_elements = 2;
  s.mesh.axial_elements = 4;
  s.load.hanging_mass = 0.1e-3;
  s.load.mass_damping = 0.05;
  rc_case(&s, 1e10, 50.0);
  printf("total %.2f s\n", hfdea_wall_clock() - w0);
  CHECK_DONE();
}
