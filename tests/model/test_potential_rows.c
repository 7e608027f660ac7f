/* The charge's shortcut: the observables read the inner electrode's charge
 * (every history row, and once more for the current) from the potential
 * rows alone, hfdea_wall_element_potential over hfdea_point_electric.  They
 * must be the full evaluation's bits, not just close: the charge, the
 * current and the capacitance of a run do not change when the shortcut is
 * taken.  Checked for every hyperelastic model at random states (pressures
 * of both signs, fields of both signs, a field of zero) at the point, and
 * on a curved, distorted element against hfdea_wall_element's potential
 * rows; the inverted states are reported alike. */
#include <math.h>
#include <string.h>

#include "check.h"
#include "fem/wall_element.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "workdir.h"

enum { N_STATES = 300 };

static double unit_random(unsigned long long *state) {
  *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*state >> 11) / 4503599627370496.0 - 1.0; /* 2^52: [-1, 1) */
}

static hfdea_point_params params_for(hfdea_hyper_model m) {
  hfdea_point_params prm = {.bulk_modulus = 1000.0, .permittivity = 0.83};
  prm.hyper.model = m;
  switch (m) {
    case HFDEA_HYPER_NEO_HOOKEAN: prm.hyper.mu = 1.0; break;
    case HFDEA_HYPER_MOONEY_RIVLIN: prm.hyper.C10 = 0.39; prm.hyper.C01 = 0.11; break;
    case HFDEA_HYPER_YEOH: prm.hyper.C10 = 0.5; prm.hyper.C20 = -0.05; prm.hyper.C30 = 0.01; break;
    case HFDEA_HYPER_GENT: prm.hyper.mu = 1.0; prm.hyper.Jm = 30.0; break;
    case HFDEA_HYPER_ARRUDA_BOYCE: prm.hyper.mu = 1.0; prm.hyper.locking_stretch = 4.0; break;
    case HFDEA_HYPER_OGDEN:
      prm.hyper.n_terms = 2;
      prm.hyper.mu_p[0] = 0.7; prm.hyper.alpha_p[0] = 1.3;
      prm.hyper.mu_p[1] = 0.3; prm.hyper.alpha_p[1] = -2.0;
      break;
  }
  return prm;
}

/* Point: electric gradient against hfdea_point_enthalpy's, bit for bit. */
static void test_point(const hfdea_point_params *prm, unsigned long long *rng, int *mismatches) {
  for (int s = 0; s < N_STATES; s++) {
    double x[HFDEA_PT_NVAR];
    x[HFDEA_PT_FRR] = 1.0 + 0.3 * unit_random(rng);
    x[HFDEA_PT_FRZ] = 0.2 * unit_random(rng);
    x[HFDEA_PT_FZR] = 0.2 * unit_random(rng);
    x[HFDEA_PT_FZZ] = 1.0 + 0.3 * unit_random(rng);
    x[HFDEA_PT_FTT] = 1.0 + 0.3 * unit_random(rng);
    x[HFDEA_PT_ER] = s % 7 == 0 ? 0.0 : 2.0 * unit_random(rng);
    x[HFDEA_PT_EZ] = s % 5 == 0 ? 0.0 : unit_random(rng);
    const double p = 0.5 * unit_random(rng);
    hfdea_point_eval ev;
    double dE[2];
    const int rc_full = hfdea_point_enthalpy(prm, x, p, s % 2, &ev);
    const int rc = hfdea_point_electric(prm, x, dE);
    CHECK(rc == HFDEA_OK && rc_full == HFDEA_OK);
    if (dE[0] != ev.dpsi[HFDEA_PT_ER] || dE[1] != ev.dpsi[HFDEA_PT_EZ]) (*mismatches)++;
  }
  const double inverted[HFDEA_PT_NVAR] = {0.5, 1.0, 1.0, 0.5, 1.0, 0.3, 0.1}; /* j2 < 0 */
  double dE[2];
  CHECK(hfdea_point_electric(prm, inverted, dE) == HFDEA_RECOVERABLE_INVERTED);
}

/* Element: a curved, distorted 9-node element near the bore, random dofs. */
static void test_element(const hfdea_point_params *prm, unsigned long long *rng,
                         int *mismatches) {
  double Rn[9], Zn[9];
  for (int k = 0; k < 9; k++) {
    const double xi = k % 3 - 1.0, eta = k / 3 - 1.0;
    Rn[k] = 1.5 + 0.25 * xi + 0.04 * eta * eta + 0.02 * unit_random(rng);
    Zn[k] = 3.0 + 0.4 * eta + 0.05 * xi * eta + 0.02 * unit_random(rng);
  }
  hfdea_wall_qp qp[HFDEA_GAUSS_2D];
  CHECK(hfdea_wall_geometry(Rn, Zn, qp) == HFDEA_OK);
  for (int s = 0; s < N_STATES / 10; s++) {
    double ue[WALL_NLOC], re[WALL_NLOC], re_phi[9];
    for (int i = 0; i < WALL_NLOC; i++) ue[i] = 0.03 * unit_random(rng);
    for (int k = 0; k < 9; k++) ue[WALL_PHI + k] = Rn[k] * unit_random(rng);
    CHECK(hfdea_wall_element(prm, qp, 0.01, ue, re, NULL) == HFDEA_OK);
    CHECK(hfdea_wall_element_potential(prm, qp, ue, re_phi) == HFDEA_OK);
    for (int k = 0; k < 9; k++)
      if (re_phi[k] != re[WALL_PHI + k]) (*mismatches)++;
  }
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  unsigned long long rng = 2026;
  for (int m = HFDEA_HYPER_NEO_HOOKEAN; m <= HFDEA_HYPER_OGDEN; m++) {
    const hfdea_point_params prm = params_for((hfdea_hyper_model)m);
    int point_mismatches = 0, element_mismatches = 0;
    test_point(&prm, &rng, &point_mismatches);
    test_element(&prm, &rng, &element_mismatches);
    printf("model %d: %d point states, %d element states: %d and %d values differ in a bit\n", m,
           N_STATES, N_STATES / 10, point_mismatches, element_mismatches);
    CHECK(point_mismatches == 0);
    CHECK(element_mismatches == 0);
  }
  CHECK_DONE();
}
