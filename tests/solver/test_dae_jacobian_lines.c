/* The transient DAE's iteration matrix with resistive electrodes along the
 * fiber (src/model/axi_lines.c) equals central differences of its residual:
 * the line nodes' charges (internal variables) and their conduction, whose
 * entries follow the deformed bore (u_r), the stretched length (u_z) and the
 * potentials along the electrodes.  Axisymmetric model (the only one with
 * the lines), the core and the outer electrode resistive alone and together,
 * fed at the top, the bottom or both, on a full and a partial outer
 * coverage, elastic and with a Maxwell branch and a Debye term, with and
 * without the series resistance, at a perturbed non-equilibrium state.
 * Twice: with slow lines (their entries of the order of the wall's) and with
 * the paper's ionic liquid and a carbon grease (the lines' entries 1e7 times
 * the wall's: the check's error, relative to the largest entry, is then the
 * lines' own).  The condensed solver (each line charge eliminated with the
 * wall's internal variables) solves that matrix's system to round-off with
 * the slow lines (with the fast ones the residual is round-off of a matrix
 * of norm 1e10: 1e-6 measured, not a check). */
#include <stdlib.h>

#include "check.h"
#include "dae_state.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "model/model_impl.h"
#include "solver/transient.h"
#include "workdir.h"

#define SLOW_SIGMA 1e-7     /* S/m    the slow lines */
#define SLOW_SHEET 1e11     /* ohm/sq                  */
#define FAST_SIGMA 0.5      /* S/m    an ionic liquid  */
#define FAST_SHEET 1e4      /* ohm/sq a carbon grease  */
#define JAC_RTOL 1e-6       /* FD against the analytic matrix */
#define CONDENSED_RTOL 1e-10

static double ramp_source(void *ctx, double t) {
  (void)ctx;
  return 300.0 + 1e4 * t;
}

/* One case: which electrodes resist (bit 0 core, bit 1 outer), the feed,
 * the coverage, the wall's internal variables (bit 0 branch, bit 1 Debye)
 * and the circuit. */
static void one_case(int resist, hfdea_feed_end feed, int partial, int visco, int rc_circuit,
                     int fast) {
  hfdea_scenario s;
  fixture_fiber1(&s);
  s.model = HFDEA_MODEL_AXISYMMETRIC;
  s.geometry.length = 0.5e-3;
  s.mesh.radial_elements = 2;
  s.mesh.axial_elements = 3;
  s.load.mass_damping = 0.01;
  s.electrodes.core_conductivity = resist & 1 ? (fast ? FAST_SIGMA : SLOW_SIGMA) : 0.0;
  s.electrodes.outer_sheet_resistance = resist & 2 ? (fast ? FAST_SHEET : SLOW_SHEET) : 0.0;
  s.electrodes.feed = feed;
  if (partial) {
    s.electrodes.outer_coverage[0] = 1.0 / 3.0;
    s.electrodes.outer_coverage[1] = 1.0;
  }
  if (visco & 1) {
    s.material.n_branches = 1;
    s.material.branch[0] = (hfdea_maxwell_branch){20e3, 0.5};
  }
  if (visco & 2) {
    s.material.n_debye = 1;
    s.material.debye[0] = (hfdea_debye_term){1.2, 1e-3};
  }
  hfdea_model *m = NULL;
  CHECK(hfdea_model_create(&s, &m) == HFDEA_OK);
  if (!m) {
    hfdea_error_print(stderr);
    return;
  }
  double *x0 = calloc((size_t)m->n, sizeof(double));
  hfdea_transient_params prm = {.control = {.hanging_mass = 0.6e-3},
                                .rtol = 1e-6, .atol = 1e-10,
                                .series_resistance = rc_circuit ? 1e9 : 0.0,
                                .source = ramp_source};
  hfdea_transient *tr = NULL;
  CHECK(hfdea_transient_create(m, x0, 0.0, &prm, &tr) == HFDEA_OK);
  if (!tr) {
    hfdea_error_print(stderr);
    free(x0);
    hfdea_model_free(&m);
    return;
  }
  const hfdea_index N = hfdea_transient_size(tr);
  double *y = malloc(sizeof(double) * (size_t)N), *yp = malloc(sizeof(double) * (size_t)N);
  /* the same state for both speeds: the lines' entries scale with k */
  dae_perturbed_state(tr, m, 4242u + (unsigned)(resist * 64 + (int)feed * 16 + partial * 8 +
                                                visco * 2 + rc_circuit), y, yp);
  double err = 1.0;
  CHECK(hfdea_dae_check_jacobian(hfdea_transient_dae(tr), 0.001, 350.0, y, yp, &err) ==
        HFDEA_OK);
  printf("%s resist %d feed %d partial %d visco %d RC %d: N = %lld, relative error %.2e\n",
         fast ? "fast" : "slow", resist, (int)feed, partial, visco, rc_circuit, (long long)N, err);
  CHECK(err < JAC_RTOL);
  for (int c = 0; !fast && c < 2; c++) {
    const double cj = c ? 1e7 : 350.0;
    double res = 1.0;
    CHECK(hfdea_transient_check_condensed(tr, 0.001, cj, y, yp, &res) == HFDEA_OK);
    printf("    condensed solve at cj %.0e: relative residual %.2e\n", cj, res);
    CHECK(res < CONDENSED_RTOL);
  }
  free(y);
  free(yp);
  free(x0);
  hfdea_transient_free(&tr);
  hfdea_model_free(&m);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  for (int fast = 0; fast < 2; fast++) {
    for (int resist = 1; resist < 4; resist++)
      for (int feed = 0; feed < 3; feed++) one_case(resist, (hfdea_feed_end)feed, 0, 0, 0, fast);
    one_case(3, HFDEA_FEED_TOP, 1, 0, 0, fast);    /* partial outer coverage */
    one_case(2, HFDEA_FEED_BOTH, 1, 0, 1, fast);
    one_case(3, HFDEA_FEED_TOP, 0, 1, 0, fast);    /* with a Maxwell branch */
    one_case(3, HFDEA_FEED_BOTTOM, 0, 2, 1, fast); /* with a Debye term, and the circuit */
    one_case(1, HFDEA_FEED_BOTH, 1, 3, 1, fast);
  }
  CHECK_DONE();
}
