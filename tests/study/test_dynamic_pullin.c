/* The rate-dependent pull-in of a viscoelastic wall, and its two limits.
 *
 * A thin free tube (A = 1 mm, B/A = 1.01, no load, open core, sliding ends)
 * of neo-Hookean silicone (μ = 100 kPa) with one Maxwell branch (100 kPa,
 * τ = 1 s) and a massless wall is ramped from 0 V until it collapses.  The
 * transient must end on an electromechanical_instability event (exit 3)
 * whose voltage is
 *   - for a ramp fast against τ (1e5 V/s: ~6 ms to the pull-in), the
 *     elastic pull-in of the instantaneous modulus μ + G = 200 kPa (the
 *     branch has no time to relax; a Maxwell branch from A = I is a
 *     neo-Hookean solid of modulus G);
 *   - for a slow one (0.01 V/s: ~4e4 s), the elastic pull-in of the
 *     equilibrium modulus μ = 100 kPa;
 * each within 1 %; and, at intermediate rates, between the two and
 * decreasing monotonically with the rate.
 * The elastic pull-ins are computed here independently of the FEM and of
 * the transient: the fold of the exact long tube's V(Q) (src/analytic, a
 * closed-form equilibrium), found by a scan and a golden-section search.
 * The fast ramp's thickness strain at the event is the fold's (0.37 thinner).
 * The axisymmetric model runs one intermediate rate and must agree with the
 * long-fiber model there; an inertial wall (density 1000 kg/m³) at the same
 * rate must be caught as the same instability, its collapse delayed by its
 * axial inertia by little.  With resistive electrodes (axisymmetric, the
 * same rate): a core line fast against the ramp (the paper's liquid, ~1 µs)
 * pulls in where ideal electrodes do; a slow one (~50 s, the ramp's time)
 * is caught as the same instability, at a source voltage no lower, with
 * the far end behind the source.  With one Debye term (eps_s = 2 eps_inf,
 * τ = 1 s) instead of the branch, the fast ramp pulls in at the elastic fold
 * with eps_inf (measured 1e-6 from it), the slow one at eps_s's, sqrt 2
 * lower (0.23 %: not quite relaxed at 0.01 V/s), each within 1 % and named
 * as dielectric relaxation in the message. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analytic/longtube.h"
#include "check.h"
#include "check/check.h"
#include "core/constants.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "hfdea/study.h"
#include "output/output.h"
#include "workdir.h"

#define INNER_RADIUS 1e-3  /* m  A                                     */
#define OUTER_RADIUS 1.01e-3 /* m B                                    */
#define EPS_R 3.0          /* relative permittivity                    */
#define MU_EQ 100e3        /* Pa equilibrium shear modulus             */
#define BRANCH_G 100e3     /* Pa the Maxwell branch's modulus          */
#define BRANCH_TAU 1.0     /* s  its relaxation time                   */
#define FAST_RATE 1e5      /* V/s: ~6 ms to the pull-in, << τ          */
#define SLOW_RATE 1e-2     /* V/s: ~4e4 s to the pull-in, >> τ         */
#define LIMIT_RTOL 0.01    /* the 1 % for both limits          */
/* The two FEM models of the same tube at the same rate (a 1-D and a 2-D
 * mesh of a uniform state): measured 1e-7 apart. */
#define MODELS_RTOL 1e-4
/* A fold's thickness strain, and the fast ramp's at its event (measured
 * 2e-4 apart: the branch relaxes by ~ramp time / τ). */
#define FOLD_THICKNESS_TOL 2e-3
#define FAST_LINE "{core_conductivity: 0.5 S/m}"  /* r c L^2 ~ 1 us  */
/* The wall's relaxation: the Maxwell branch, or instead one Debye term that
 * doubles the permittivity when relaxed (eps_s = 2 eps_inf: the fold's
 * voltage, as 1/sqrt(eps), drops by sqrt 2) with the same time. */
#define BRANCH_YAML "  viscoelastic: [{shear_modulus: %.17g, relaxation_time: %.17g}]\n"
#define DEBYE_DELTA EPS_R
#define DEBYE_YAML "  dielectric_relaxation: [{delta_permittivity: %.17g, relaxation_time: %.17g}]\n"
#define SLOW_LINE "{core_conductivity: 1e-8 S/m}" /* r c L^2 ~ 50 s  */
#define LAG_AT 0.9     /* the slow line's far end: at 90 % of the pull-in   */
#define LAG_BELOW 0.9  /* ... below 90 % of the source (measured 46 %)      */

/* V at inner-electrode charge Q per reference length (C/m), F = 0. */
static double tube_voltage(const hfdea_longtube_params *p, double Q, hfdea_longtube_state *st) {
  if (hfdea_longtube_solve_force_charge(p, Q, 0.0, NULL, st) != HFDEA_OK) {
    hfdea_error_clear();
    return NAN;
  }
  return st->voltage;
}

/* The fold of the neo-Hookean tube of modulus mu: max over Q of V(Q). */
static double elastic_pullin(double mu, double *thickness_strain) {
  hfdea_longtube_params p;
  memset(&p, 0, sizeof p);
  p.hyper.model = HFDEA_HYPER_NEO_HOOKEAN;
  p.hyper.mu = mu;
  p.A = INNER_RADIUS;
  p.B = OUTER_RADIUS;
  p.permittivity = HFDEA_EPSILON0 * EPS_R;
  hfdea_longtube_state st;
  const double grow = 1.02;
  double best = 0.0, q_best = 0.0;
  for (double Q = 1e-9; Q < 1e-3; Q *= grow) {
    const double V = tube_voltage(&p, Q, &st);
    if (!(V > best)) break; /* past the maximum (or no solution) */
    best = V;
    q_best = Q;
  }
  const double g = 0.5 * (sqrt(5.0) - 1.0);
  double lo = q_best / grow, hi = q_best * grow;
  while (hi - lo > 1e-12 * hi) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (tube_voltage(&p, a, &st) > tube_voltage(&p, b, &st)) hi = b;
    else lo = a;
  }
  const double V = tube_voltage(&p, 0.5 * (lo + hi), &st);
  *thickness_strain = (st.b - st.a) / (OUTER_RADIUS - INNER_RADIUS) - 1.0;
  return V;
}

/* Ramp the tube at `rate` (V/s) with `model`, the wall `density`,
 * `electrodes` (a YAML flow map, or NULL for ideal ones) and the Maxwell
 * branch (debye 0) or the Debye term (1); return the event's voltage (NaN
 * if the run did not end on the instability) and its thickness strain. */
static double ramp_pullin(const char *model, double rate, double density, const char *electrodes,
                          int debye, const char *dir, double *thickness) {
  char relaxation[256], text[2048];
  if (debye) snprintf(relaxation, sizeof relaxation, DEBYE_YAML, DEBYE_DELTA, BRANCH_TAU);
  else snprintf(relaxation, sizeof relaxation, BRANCH_YAML, BRANCH_G, BRANCH_TAU);
  snprintf(text, sizeof text,
           "hfdea: 1\nname: dynamic-pullin\n"
           "geometry: {inner_radius: %.17g, outer_radius: %.17g, length: 10 mm}\n"
           "material:\n  hyperelastic: {model: neo-hookean, mu: %.17g}\n"
           "%s"
           "  bulk_modulus: %.17g\n  density: %.17g\n  relative_permittivity: %.17g\n"
           "load: {hanging_mass: 0 kg}\n"
           "protocol: {type: ramp, start: 0 V, max: 1 kV, rate: %.17g}\n"
           "study: transient\nmodel: %s\nmesh: {radial_elements: 2%s}\n"
           "output: {plots: false, fields: none}\nelectrodes: %s\n",
           INNER_RADIUS, OUTER_RADIUS, MU_EQ, relaxation, 1e5 * MU_EQ, density, EPS_R,
           rate, model, strcmp(model, "axisymmetric") ? "" : ", axial_elements: 2",
           electrodes ? electrodes : "{}");
  hfdea_scenario *s = NULL;
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  CHECK(hfdea_scenario_load_string(text, strlen(text), "ramp.yaml", NULL, 0, &s, diag) ==
        HFDEA_OK);
  hfdea_diagnostics_print(diag, stderr);
  hfdea_diagnostics_free(&diag);
  if (!s) return NAN;
  hfdea_run_options opt = {.output_directory = dir, .quiet = 1};
  const int rc = hfdea_study_run(s, &opt);
  hfdea_scenario_free(&s);
  /* the pull-in stops the run as a physical event: exit 3 */
  CHECKF(rc == HFDEA_ERR_PHYSICS && hfdea_status_exit_code(rc) == 3, "%s at %g V/s: rc %d",
         model, rate, rc);
  const char *msg = hfdea_error_message();
  CHECKF(msg && strstr(msg, "rate-dependent pull-in at t = ") &&
             strstr(msg, electrodes ? "With resistive electrodes the fed end"
                         : debye    ? "With dielectric relaxation the wall pulls in between"
                                    : "A viscoelastic wall pulls in between"),
         "message: %s", msg ? msg : "(none)");
  hfdea_error_clear();
  char path[HFDEA_PATH_LEN + 16];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  FILE *f = fopen(path, "rb");
  CHECK(f != NULL);
  if (!f) return NAN;
  static char json[1 << 20];
  const size_t n = fread(json, 1, sizeof json - 1, f);
  fclose(f);
  json[n] = '\0';
  CHECK(strstr(json, "\"type\": \"electromechanical_instability\"") != NULL);
  CHECK(strstr(json, "\"kind\": \"rate-dependent pull-in\"") != NULL);
  double V = NAN, t = NAN, ratio = NAN;
  char why[512];
  CHECK(hfdea_check_json_number(json, "events.0.voltage_V", &V, why, sizeof why) == HFDEA_OK);
  CHECK(hfdea_check_json_number(json, "events.0.time_s", &t, why, sizeof why) == HFDEA_OK);
  CHECK(hfdea_check_json_number(json, "events.0.thickness_strain", thickness, why,
                                sizeof why) == HFDEA_OK);
  CHECK(hfdea_check_json_number(json, "events.0.stability_test.sigma_min_ratio", &ratio, why,
                                sizeof why) == HFDEA_OK);
  /* the ramp from 0 V: the voltage is the rate times the time */
  CHECK_CLOSE(V, rate * t, 1e-9 * V);
  printf("%-12s %8g V/s  density %4g: pull-in %.6f V at t = %.6g s, thickness %.5f, "
         "sigma ratio %.2g\n", model, rate, density, V, t, *thickness, ratio);
  return V;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  double th_eq, th_inst, th;
  const double v_eq = elastic_pullin(MU_EQ, &th_eq);
  const double v_inst = elastic_pullin(MU_EQ + BRANCH_G, &th_inst);
  printf("elastic pull-in (long tube's fold): equilibrium modulus %.6f V, instantaneous "
         "%.6f V (thickness strain %.5f)\n", v_eq, v_inst, th_inst);
  CHECK(v_eq > 0.0 && v_inst > v_eq);
  /* the neo-Hookean membrane's classic 0.687 H √(μ/ε), to O(H/A) */
  const double H = OUTER_RADIUS - INNER_RADIUS;
  CHECK_CLOSE(v_eq, 0.687365 * H * sqrt(MU_EQ / (HFDEA_EPSILON0 * EPS_R)), 0.01 * v_eq);

  /* fast to slow: the limits and the monotonic decrease between them */
  const double rates[] = {FAST_RATE, 1e3, 1e2, 1e1, 1.0, SLOW_RATE};
  enum { N_RATES = sizeof rates / sizeof rates[0] };
  double v[N_RATES];
  for (int k = 0; k < N_RATES; k++) {
    char dir[64];
    snprintf(dir, sizeof dir, "long-fiber-%d", k);
    v[k] = ramp_pullin("long-fiber", rates[k], 0.0, NULL, 0, dir, &th);
    if (k == 0) CHECK_CLOSE(th, th_inst, FOLD_THICKNESS_TOL);
  }
  CHECKF(fabs(v[0] - v_inst) <= LIMIT_RTOL * v_inst, "fast ramp %.6f V, instantaneous %.6f V",
         v[0], v_inst);
  CHECKF(fabs(v[N_RATES - 1] - v_eq) <= LIMIT_RTOL * v_eq, "slow ramp %.6f V, relaxed %.6f V",
         v[N_RATES - 1], v_eq);
  for (int k = 0; k < N_RATES; k++) {
    CHECKF(v[k] > v_eq && v[k] < v_inst, "rate %g: %.6f V outside (%.6f, %.6f)", rates[k], v[k],
           v_eq, v_inst);
    if (k > 0) CHECKF(v[k] < v[k - 1], "rate %g: %.6f V, not below %.6f V at %g V/s", rates[k],
                      v[k], v[k - 1], rates[k - 1]);
  }

  /* dielectric relaxation instead of the branch: a fast ramp pulls in at the
   * elastic fold with the instantaneous permittivity, a slow one at the
   * relaxed permittivity's (the fold's voltage goes as 1/sqrt(eps)) */
  const double v_debye_fast = ramp_pullin("long-fiber", FAST_RATE, 0.0, NULL, 1, "debye-fast", &th);
  const double v_debye_slow = ramp_pullin("long-fiber", SLOW_RATE, 0.0, NULL, 1, "debye-slow", &th);
  const double v_debye_relaxed = v_eq * sqrt(EPS_R / (EPS_R + DEBYE_DELTA));
  CHECKF(fabs(v_debye_fast - v_eq) <= LIMIT_RTOL * v_eq, "Debye, fast ramp %.6f V, eps_inf's "
         "fold %.6f V", v_debye_fast, v_eq);
  CHECKF(fabs(v_debye_slow - v_debye_relaxed) <= LIMIT_RTOL * v_debye_relaxed,
         "Debye, slow ramp %.6f V, eps_s's fold %.6f V", v_debye_slow, v_debye_relaxed);

  /* the axisymmetric model once, at an intermediate rate */
  const double v_axi = ramp_pullin("axisymmetric", 1e1, 0.0, NULL, 0, "axisymmetric", &th);
  CHECK_CLOSE(v_axi, v[3], MODELS_RTOL * v[3]);
  /* resistive electrodes: a fast line is the ideal electrode, a slow one lags */
  const double v_fast = ramp_pullin("axisymmetric", 1e1, 0.0, FAST_LINE, 0, "fast-line", &th);
  CHECK_CLOSE(v_fast, v_axi, MODELS_RTOL * v_axi);
  const double v_slow = ramp_pullin("axisymmetric", 1e1, 0.0, SLOW_LINE, 0, "slow-line", &th);
  CHECKF(v_slow >= v_axi * (1.0 - MODELS_RTOL), "slow line %.6f V, ideal %.6f V", v_slow, v_axi);
  hfdea_table h;
  CHECK(hfdea_table_read("slow-line/history.csv", &h) == HFDEA_OK);
  const int cs = hfdea_table_column(&h, "voltage_source_V"),
            cf = hfdea_table_column(&h, "voltage_far_end_V");
  CHECK(cs >= 0 && cf >= 0 && h.n_rows > 1);
  const double *lag = NULL;
  /* behind before the collapse (in the runaway the 2-element line's last
   * state is no measure of it) */
  for (int i = 0; cs >= 0 && cf >= 0 && i < h.n_rows; i++) {
    const double *row = &h.data[(size_t)i * h.n_columns];
    if (row[cs] > LAG_AT * v_slow) break;
    lag = row;
  }
  CHECK(lag != NULL);
  if (lag) {
    printf("slow line: the far end at %.6f V when the source is at %.6f V\n", lag[cf], lag[cs]);
    CHECK(lag[cf] < LAG_BELOW * lag[cs]);
  }
  hfdea_table_free(&h);
#ifndef HFDEA_TEST_SANITIZE /* 65 000 steps through the collapse: long under the sanitizers */
  /* an inertial wall: the same instability, reached a little later */
  const double v_inertial = ramp_pullin("long-fiber", 1e1, 1000.0, NULL, 0, "inertial", &th);
  CHECK(v_inertial >= v[3] && v_inertial < v[2]);
#endif
  CHECK_DONE();
}
