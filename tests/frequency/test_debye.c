/* Dielectric relaxation (Debye terms) on a stiff wall, against the closed
 * forms of a relaxing capacitor.  A tube of radii A, B and length L whose
 * wall hardly deforms (μ = 1 GPa) is a cylindrical capacitor of
 *   C∞ = 2π ε0 ε∞ L / ln(B/A)   (the instantaneous permittivity ε∞),
 * and with Debye terms (Δε_k, τ_k) its charge per volt is
 *   C(ω) = C∞ (1 + Σ (Δε_k/ε∞) / (1 + iωτ_k)).
 *  - small-signal (both models; dc 0 V, so the charge's first harmonic is
 *    linear in the drive and the wall's V² deformation is another
 *    harmonic): |q̂/V̂| and the phase of q̂ against C(ω) from 1 Hz to 10 kHz,
 *    across both terms;
 *  - a voltage step V at t0 (long-fiber transient, no series resistance):
 *    q(t) = C∞ V (1 + Σ (Δε_k/ε∞)(1 − e^(−(t−t0)/τ_k))) and the current
 *    i(t) = C∞ V Σ (Δε_k/ε∞)/τ_k e^(−(t−t0)/τ_k) in history.csv;
 *  - a static study: the relaxed capacitance C∞ ε_s/ε∞, ε_s = ε∞ + Σ Δε
 *    (long-fiber and the analytic long tube).
 * The FEM's capacitor differs from C∞ by its Q2 approximation of ln r; the
 * limits below are what the integrator and the models reach (measured:
 * small-signal 1.8e-9 and 1e-13°, the step's charge 3.2e-6 and current
 * 1.3e-4 of its peak, the static capacitance 2.8e-8). */
#include "check.h"
#include "core/constants.h"
#include "frequency/fr_common.h"
#include "output/output.h"
#include "workdir.h"

#define INNER 1e-3     /* m  A                          */
#define OUTER 1.1e-3   /* m  B                          */
#define LENGTH 10e-3   /* m  L                          */
#define EPS_INF 2.8
#define DE1 1.2
#define TAU1 1e-3      /* s                             */
#define DE2 0.5
#define TAU2 10e-3     /* s                             */
#define STEP_V 100.0   /* V                             */
#define STEP_AT 50e-3  /* s  the jump (the first dwell) */
#define SS_RTOL 1e-6   /* small-signal amplitude         */
#define SS_PHASE 1e-6  /* degrees                        */
#define STEP_Q_RTOL 2e-5
#define STEP_I_RTOL 1e-3 /* of the current's peak: the integrator's rtol 1e-6 */
#define STATIC_RTOL 1e-6

static const char BASE[] =
    "hfdea: 1\nname: debye\n"
    "geometry: {inner_radius: 1 mm, outer_radius: 1.1 mm, length: 10 mm}\n"
    "material:\n"
    "  hyperelastic: {model: neo-hookean, mu: 1 GPa}\n"
    "  bulk_modulus: 1000 GPa\n  density: 0 kg/m^3\n  relative_permittivity: 2.8\n"
    "  dielectric_relaxation: [{delta_permittivity: 1.2, relaxation_time: 1 ms},\n"
    "                          {delta_permittivity: 0.5, relaxation_time: 10 ms}]\n"
    "load: {hanging_mass: 0 kg}\n"
    "mesh: {radial_elements: 4, axial_elements: 2}\n"
    "output: {plots: false, fields: none, history_interval: 0.1 ms}\n";

static double c_inf(void) { return HFDEA_TWO_PI * HFDEA_EPSILON0 * EPS_INF * LENGTH / log(OUTER / INNER); }

/* Run BASE + `extra` (study, protocol ...) with `model` into dir. */
static int run(const char *model, const char *extra, const char *dir) {
  char text[4096];
  snprintf(text, sizeof text, "%s%s", BASE, extra);
  /* the history's interval is a transient's only */
  const int transient = strstr(extra, "study: transient") != NULL;
  /* the long fiber has no axial mesh: its key is dropped there */
  hfdea_override ov[4] = {{.key = "model", .value = model}};
  int n = 1;
  if (!strcmp(model, "long-fiber")) ov[n++] = (hfdea_override){"mesh.axial_elements", HFDEA_UNSET};
  if (!strcmp(model, "analytic")) { /* exactly incompressible, no mesh */
    ov[n++] = (hfdea_override){"mesh", HFDEA_UNSET};
    ov[n++] = (hfdea_override){"material.bulk_modulus", HFDEA_UNSET};
  }
  if (!transient) ov[n++] = (hfdea_override){"output.history_interval", HFDEA_UNSET};
  const int rc = fr_run(text, ov, n, dir, NULL);
  CHECKF(rc == HFDEA_OK, "%s: %s", dir, model);
  return rc;
}

static void small_signal(const char *model) {
  char dir[64];
  snprintf(dir, sizeof dir, "ss-%s", model);
  if (run(model, "study: frequency-response\nfrequency_response: {method: small-signal, dc: 0 V, "
                 "amplitude: 10 V, frequencies: {from: 1 Hz, to: 10 kHz, points: 9}}\n",
          dir) != HFDEA_OK)
    return;
  static fr_table t;
  CHECK(fr_read_bode(dir, &t) == 0);
  int n = 0;
  double worst_a = 0.0, worst_p = 0.0;
  for (int i = 0; i < t.n; i++) {
    const fr_row *r = &t.row[i];
    if (r->harmonic != 1) continue;
    const double w = HFDEA_TWO_PI * r->f;
    /* C(ω) = C∞ (1 + Σ (Δε/ε∞)/(1 + iωτ)) */
    double re = 1.0, im = 0.0;
    const double de[2] = {DE1, DE2}, tau[2] = {TAU1, TAU2};
    for (int k = 0; k < 2; k++) {
      const double wt = w * tau[k], den = 1.0 + wt * wt;
      re += de[k] / EPS_INF / den;
      im -= de[k] / EPS_INF * wt / den;
    }
    const double amp = c_inf() * hypot(re, im), ph = atan2(im, re) * 180.0 / HFDEA_PI;
    worst_a = fmax(worst_a, fabs(r->amp[FR_CHARGE] / 10.0 / amp - 1.0));
    worst_p = fmax(worst_p, fabs(r->phase[FR_CHARGE] - ph));
    n++;
  }
  printf("%-12s small-signal: %d frequencies, charge per volt within %.2e of C(w), phase "
         "within %.2e deg\n", model, n, worst_a, worst_p);
  CHECK(n == 9);
  CHECK(worst_a < SS_RTOL);
  CHECK(worst_p < SS_PHASE);
}

static void step_response(void) {
  if (run("long-fiber", "study: transient\nprotocol: {type: staircase, start: 0 V, step: 100 V, "
                        "max: 100 V, dwell: 50 ms, rise_time: 0 s}\n",
          "step") != HFDEA_OK)
    return;
  hfdea_table t;
  CHECK(hfdea_table_read("step/history.csv", &t) == HFDEA_OK);
  const int ct = hfdea_table_column(&t, "time_s"), cq = hfdea_table_column(&t, "charge_C"),
            ci = hfdea_table_column(&t, "current_A");
  CHECK(ct >= 0 && cq >= 0 && ci >= 0);
  const double C = c_inf(), peak = C * STEP_V * (DE1 / EPS_INF / TAU1 + DE2 / EPS_INF / TAU2);
  double worst_q = 0.0, worst_i = 0.0;
  int n = 0;
  for (int r = 0; r < t.n_rows && ct >= 0 && cq >= 0 && ci >= 0; r++) {
    const double *row = &t.data[(size_t)r * t.n_columns];
    const double s = row[ct] - STEP_AT;
    if (!(s > 0.0)) continue;
    const double e1 = exp(-s / TAU1), e2 = exp(-s / TAU2);
    const double q = C * STEP_V * (1.0 + DE1 / EPS_INF * (1.0 - e1) + DE2 / EPS_INF * (1.0 - e2));
    const double i = C * STEP_V * (DE1 / EPS_INF / TAU1 * e1 + DE2 / EPS_INF / TAU2 * e2);
    worst_q = fmax(worst_q, fabs(row[cq] / q - 1.0));
    worst_i = fmax(worst_i, fabs(row[ci] - i) / peak);
    n++;
  }
  hfdea_table_free(&t);
  printf("step of %g V: %d rows after it, charge within %.2e, current within %.2e of its "
         "peak %.4g A\n", STEP_V, n, worst_q, worst_i, peak);
  CHECK(n >= 400);
  CHECK(worst_q < STEP_Q_RTOL);
  CHECK(worst_i < STEP_I_RTOL);
}

static void relaxed_static(const char *model) {
  char dir[64], path[96];
  snprintf(dir, sizeof dir, "static-%s", model);
  snprintf(path, sizeof path, "%s/steady.csv", dir);
  if (run(model, "study: static\nprotocol: {type: staircase, start: 0 V, step: 100 V, "
                 "max: 100 V}\n", dir) != HFDEA_OK)
    return;
  hfdea_table t;
  CHECK(hfdea_table_read(path, &t) == HFDEA_OK);
  const int cc = hfdea_table_column(&t, "capacitance_F");
  CHECK(cc >= 0 && t.n_rows == 2);
  if (cc >= 0 && t.n_rows == 2) {
    const double C = t.data[(size_t)1 * t.n_columns + cc];
    const double Cs = c_inf() * (EPS_INF + DE1 + DE2) / EPS_INF;
    printf("%-12s static: capacitance %.10e F, relaxed C_inf eps_s/eps_inf %.10e F (%+.2e)\n",
           model, C, Cs, C / Cs - 1.0);
    CHECK(fabs(C / Cs - 1.0) < STATIC_RTOL);
  }
  hfdea_table_free(&t);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  small_signal("long-fiber");
  small_signal("axisymmetric");
  step_response();
  relaxed_static("long-fiber");
  relaxed_static("analytic");
  CHECK_DONE();
}
