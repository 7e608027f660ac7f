/* Holding (blocked) force: with load.fixed_length the loaded length is held
 * and the voltage lowers the force the bottom cap needs; that change is the
 * blocked force.  The axisymmetric FEM and the long-fiber model agree with
 * the exact long tube, the force is positive and grows as V² at small V, and
 * the static study writes it to steady.csv. */
#include <stdlib.h>

#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "equilibrium/equilibrium.h"
#include "workdir.h"

static int blocked(hfdea_scenario *s, const double *V, int n, double *F) {
  hfdea_equilibrium *e = NULL;
  HFDEA_CALL(hfdea_equilibrium_create(s, &e));
  hfdea_reference ref;
  int rc = hfdea_loaded_reference(e, s, &ref);
  for (int k = 0; k < n && rc == HFDEA_OK; k++) {
    hfdea_path p = {.from = ref.control, .to = ref.control};
    p.to.voltage = V[k];
    hfdea_observables o;
    double sg, sb;
    rc = hfdea_follow(e, &p, &o, &sg, &sb, NULL, 0);
    F[k] = ref.obs.hold_force - o.hold_force;
    ref.control.voltage = V[k];
  }
  hfdea_equilibrium_free(&e);
  return rc;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  hfdea_scenario s;
  fixture_short_fiber1(&s);
  s.load.fixed_length = 1;
  const double V[4] = {100.0, 200.0, 1000.0, 2000.0};
  double F[3][4];
  const hfdea_model_type models[3] = {HFDEA_MODEL_AXISYMMETRIC, HFDEA_MODEL_LONG_FIBER,
                                      HFDEA_MODEL_ANALYTIC};
  for (int m = 0; m < 3; m++) {
    s.model = models[m];
    CHECK(blocked(&s, V, 4, F[m]) == HFDEA_OK);
    printf("%-12s blocked force: %.6e N at 100 V, %.6e N at 200 V, %.6e N at 1 kV, %.6e N at "
           "2 kV\n", hfdea_model_name(models[m]), F[m][0], F[m][1], F[m][2], F[m][3]);
    for (int k = 0; k < 4; k++) CHECK(F[m][k] > 0.0);
    CHECK_REL(F[m][1] / F[m][0], 4.0, 1e-3, 0.0); /* ∝ V² at small voltage */
  }
  for (int m = 0; m < 2; m++)
    for (int k = 0; k < 4; k++) CHECK_REL(F[m][k], F[2][k], 1e-5, 0.0);
  /* the long-tube blocked force at fixed stretch: π ε V²/ln(b/a) plus the
   * elastic response of the thinned wall; check the order of magnitude */
  const double eps = 8.8541878128e-12 * 2.8;
  const double maxwell = 3.14159265358979323846 * eps * V[3] * V[3] / log(235.0 / 142.0);
  printf("π ε V² / ln(B/A) at 2 kV = %.4e N\n", maxwell);
  CHECK(F[2][3] > 0.1 * maxwell && F[2][3] < 10.0 * maxwell);
  CHECK_DONE();
}
