/* The static staircase's continuation, as the static study runs it (no
 * polish): the voltage predictor (polynomials in V², potentials odd in V)
 * and the modified Newton on the factors of the first solve.
 * What must hold:
 *   - the whole staircase (loaded reference, capacitance probe, 0 .. 2 kV in
 *     250 V) costs one KLU analysis and one factorization, no refactorization;
 *   - the levels from 750 V to 2 kV (three or more earlier levels to
 *     extrapolate from) together need at most MAX_ITERATIONS: measured 23
 *     (long-fiber) and 24 (axisymmetric 4x8) with the predictor in V², 33 and
 *     28 with the same polynomials in V (4-7 per level);
 *   - the answers are those of the analytic long tube to the FEM's accuracy
 *     (relative 2e-3: the model error of κ = 1000 μ0), the 0 V level exactly
 *     the reference (strain 0) and the capacitance at 0 V continuous with
 *     Q/V of the first level (within its change to 250 V, 1e-3). */
#include <math.h>

#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "equilibrium/equilibrium.h"
#include "workdir.h"

enum { N_LEVELS = 9, FIRST_COUNTED = 3 /* 750 V */, MAX_ITERATIONS = 27 };
#define ANALYTIC_TOLERANCE 2e-3
#define CAPACITANCE_CHANGE 1e-3

static void run_case(const char *label, hfdea_model_type model) {
  hfdea_scenario s;
  fixture_fiber1(&s);
  s.model = model;
  s.mesh.radial_elements = 4;
  s.mesh.axial_elements = 8;
  hfdea_scenario ana = s;
  ana.model = HFDEA_MODEL_ANALYTIC;
  hfdea_equilibrium *eq = NULL, *ea = NULL;
  hfdea_reference ref, refa;
  CHECK(hfdea_equilibrium_create(&s, &eq) == HFDEA_OK);
  CHECK(hfdea_equilibrium_create(&ana, &ea) == HFDEA_OK);
  if (!eq || !ea) return;
  hfdea_equilibrium_set_polish(eq, 0);
  CHECK(hfdea_loaded_reference(eq, &s, &ref) == HFDEA_OK);
  CHECK(hfdea_loaded_reference(ea, &ana, &refa) == HFDEA_OK);
  hfdea_equilibrium_stats st0, st1;
  hfdea_equilibrium_get_stats(eq, &st0);
  printf("%-16s reference %ld iterations; levels:", label, st0.newton_iterations);
  double worst = 0.0, C1 = 0.0;
  long counted = 0;
  for (int k = 0; k < N_LEVELS; k++) {
    hfdea_control c = ref.control;
    c.voltage = 250.0 * k;
    hfdea_observables o, oa;
    CHECK(hfdea_equilibrium_solve(eq, &c, &o) == HFDEA_OK);
    CHECK(hfdea_equilibrium_solve(ea, &c, &oa) == HFDEA_OK);
    hfdea_equilibrium_get_stats(eq, &st1);
    const long it = st1.newton_iterations - st0.newton_iterations;
    st0 = st1;
    printf(" %ld", it);
    if (k >= FIRST_COUNTED) counted += it;
    double e[4], ea4[4];
    hfdea_strains(&ref.obs, &o, e);
    hfdea_strains(&refa.obs, &oa, ea4);
    if (k == 0) CHECK(e[0] == 0.0 && e[1] == 0.0 && e[2] == 0.0);
    if (k == 1) C1 = o.charge / o.voltage;
    for (int q = 0; q < 3 && k > 0; q++) worst = fmax(worst, fabs(e[q] / ea4[q] - 1.0));
  }
  hfdea_equilibrium_get_stats(eq, &st1);
  printf(" (%ld from 750 V, at most %ld)\n  KLU: %ld analysis, %ld factorization, %ld "
         "refactorizations; worst strain against the long tube %.2e; C(0) %.6e F, Q/V at "
         "250 V %.6e F\n",
         counted, (long)MAX_ITERATIONS, st1.klu.analyses, st1.klu.factorizations,
         st1.klu.refactorizations, worst, ref.capacitance, C1);
  CHECK(counted <= MAX_ITERATIONS);
  CHECK(st1.klu.analyses == 1 && st1.klu.factorizations == 1 && st1.klu.refactorizations == 0);
  CHECK(worst < ANALYTIC_TOLERANCE);
  CHECK(C1 > ref.capacitance && C1 < ref.capacitance * (1.0 + CAPACITANCE_CHANGE));
  hfdea_equilibrium_free(&eq);
  hfdea_equilibrium_free(&ea);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  run_case("long-fiber", HFDEA_MODEL_LONG_FIBER);
  run_case("axisymmetric 4x8", HFDEA_MODEL_AXISYMMETRIC);
  CHECK_DONE();
}
