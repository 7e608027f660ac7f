/* Resistive electrodes along the fiber (electrodes.core_conductivity,
 * outer_sheet_resistance, feed) on a stiff wall, against the RC transmission
 * line.  A tube of radii A, B and length L whose wall hardly deforms
 * (μ = 1 GPa) has the capacitance per length c = 2π ε / ln(B/A) and, with the
 * core's conductivity σ and the outer electrode's sheet resistance R_s, the
 * resistance per length r = 1/(σ π A²) + R_s/(2π B) (the current goes down
 * one electrode and back along the other).  Fed at one end, the far end open:
 *  - a voltage step V0 (no series resistance): the charge
 *      Q/Q∞ = 1 − Σ 8/((2n+1)²π²) exp(−(2n+1)² t/τ),   τ = 4 r c L²/π²,
 *    and the far end's potential (history.csv's voltage_far_end_V)
 *      V_far/V0 = 1 − Σ 4 (−1)ⁿ/((2n+1)π) exp(−(2n+1)² t/τ);
 *  - small signal: the admittance Y = tanh(γL)/Z0, γ = √(iωrc),
 *    Z0 = √(r/(iωc)), in amplitude (admittance_S) and phase (phase_current);
 *  fed at both ends, each half is such a line of length L/2 (the far end is
 *  the middle; Y doubles).  Cases: the core alone fed at the top, the outer
 *  electrode alone fed at the bottom, both fed at both ends; the core's case
 *  on two meshes (the error falls with h: the far end's 2.6e-5 -> 2.5e-6,
 *  |Y| at 100 Hz 4.1e-5 -> 2.4e-6 from 8 to 16 elements).
 * The 1-D line neglects the axial field inside the wall, a relative (h/L)²
 * for a wall of thickness h: the wall is thin (B = 1.01 A: 1e-6; at
 * B = 1.1 A the far end's error is 1e-4 whatever the mesh).  The small-signal
 * limits hold where the mesh resolves the line's penetration depth 1/|γ| (at
 * least RESOLVED element lengths; measured 2.6e-5 and 5e-4° there). */
#include <complex.h>

#include "check.h"
#include "core/constants.h"
#include "frequency/fr_common.h"
#include "output/output.h"
#include "workdir.h"

#define INNER 1e-3     /* m  A                                  */
#define OUTER 1.01e-3  /* m  B                                  */
#define LENGTH 10e-3   /* m  L                                  */
#define EPS_R 2.8
#define SIGMA 2e-5     /* S/m    the core: τ = 10 ms alone      */
#define SHEET 1e8      /* ohm/sq the outer electrode, about as  */
#define STEP_V 100.0   /* V                                     */
#define STEP_AT 50e-3  /* s  the jump (the first dwell)         */
#define AMPLITUDE 10.0 /* V  small-signal drive                 */
#define SERIES_TERMS 2000
#define STEP_Q_TOL 1e-3   /* of Q∞ (measured 2.8e-4 at 8 elements, the first rows)  */
#define STEP_V_TOL 2e-5   /* of V0 (measured 4e-6 at 16 elements)                  */
#define SS_AMP_TOL 1e-4
#define SS_PHASE_TOL 2e-3 /* degrees                                               */
#define RESOLVED 2.0      /* penetration depth per element length                   */
#define CONVERGENCE 4.0   /* the error at least this much smaller on the finer mesh */

static const char BASE[] =
    "hfdea: 1\nname: lines\nmodel: axisymmetric\n"
    "geometry: {inner_radius: 1 mm, outer_radius: 1.01 mm, length: 10 mm}\n"
    "material:\n"
    "  hyperelastic: {model: neo-hookean, mu: 1 GPa}\n"
    "  bulk_modulus: 1000 GPa\n  density: 0 kg/m^3\n  relative_permittivity: 2.8\n"
    "load: {hanging_mass: 0 kg}\n"
    "output: {plots: false, fields: none}\n";

static const char STEP[] =
    "study: transient\n"
    "protocol: {type: staircase, start: 0 V, step: 100 V, max: 100 V, dwell: 50 ms, "
    "rise_time: 0 s}\n";

static const char SMALL_SIGNAL[] =
    "study: frequency-response\n"
    "frequency_response: {method: small-signal, dc: 0 V, amplitude: 10 V, "
    "frequencies: {from: 1 Hz, to: 10 kHz, points: 9}}\n";

/* One line: its electrodes' keys and the analytic line they make. */
typedef struct line_case {
  const char *name, *electrodes; /* YAML flow map of the electrodes        */
  double r;                      /* ohm/m, resistance per length            */
  int both;                      /* fed at both ends                        */
} line_case;

static double cap_per_length(void) {
  return HFDEA_TWO_PI * HFDEA_EPSILON0 * EPS_R / log(OUTER / INNER);
}

/* The length of each fed line: L, or L/2 fed at both ends. */
static double line_length(const line_case *lc) { return lc->both ? 0.5 * LENGTH : LENGTH; }

/* Run BASE + electrodes + mesh + `study` into dir. */
static int run(const line_case *lc, int nz, const char *study, const char *dir) {
  char text[4096];
  snprintf(text, sizeof text, "%selectrodes: %s\nmesh: {radial_elements: 2, axial_elements: "
           "%d}\n%s", BASE, lc->electrodes, nz, study);
  hfdea_override ov[1] = {{.key = "output.history_interval", .value = "0.1 ms"}};
  const int rc = fr_run(text, ov, study == STEP ? 1 : 0, dir, NULL);
  CHECKF(rc == HFDEA_OK, "%s", dir);
  return rc;
}

/* The step's worst errors of Q/Q∞ and V_far/V0 after the jump; 0 on success. */
static int step_errors(const line_case *lc, int nz, double *eq, double *ev) {
  char dir[64], path[96];
  snprintf(dir, sizeof dir, "step-%s-%d", lc->name, nz);
  snprintf(path, sizeof path, "%s/history.csv", dir);
  if (run(lc, nz, STEP, dir) != HFDEA_OK) return -1;
  hfdea_table t;
  CHECK(hfdea_table_read(path, &t) == HFDEA_OK);
  const int ct = hfdea_table_column(&t, "time_s"), cq = hfdea_table_column(&t, "charge_C"),
            cv = hfdea_table_column(&t, "voltage_far_end_V");
  CHECK(ct >= 0 && cq >= 0 && cv >= 0);
  const double Lh = line_length(lc), c = cap_per_length();
  const double tau = 4.0 * lc->r * c * Lh * Lh / (HFDEA_PI * HFDEA_PI);
  const double Qinf = c * LENGTH * STEP_V;
  int rows = 0;
  *eq = *ev = 0.0;
  for (int i = 0; ct >= 0 && cq >= 0 && cv >= 0 && i < t.n_rows; i++) {
    const double *row = &t.data[(size_t)i * t.n_columns];
    const double s = row[ct] - STEP_AT;
    if (!(s > 0.0)) continue;
    double q = 1.0, v = 1.0;
    for (int n = 0; n < SERIES_TERMS; n++) {
      const double k = 2.0 * n + 1.0, x = exp(-k * k * s / tau);
      q -= 8.0 / (k * k * HFDEA_PI * HFDEA_PI) * x;
      v -= (n % 2 ? -4.0 : 4.0) / (k * HFDEA_PI) * x;
    }
    *eq = fmax(*eq, fabs(row[cq] / Qinf - q));
    *ev = fmax(*ev, fabs(row[cv] / STEP_V - v));
    rows++;
  }
  hfdea_table_free(&t);
  printf("%-6s %2d elements, step: tau %.4g ms, %d rows, Q/Q_inf within %.2e, V_far/V0 within "
         "%.2e\n", lc->name, nz, tau * 1e3, rows, *eq, *ev);
  CHECK(rows >= 400);
  return rows >= 400 ? 0 : -1;
}

/* The small-signal worst errors of |Y| and arg Y at the resolved
 * frequencies, and at 100 Hz (e100); 0 on success. */
static int admittance_errors(const line_case *lc, int nz, double *ea, double *ep,
                             double *e100) {
  char dir[64];
  snprintf(dir, sizeof dir, "ss-%s-%d", lc->name, nz);
  if (run(lc, nz, SMALL_SIGNAL, dir) != HFDEA_OK) return -1;
  static fr_table t;
  CHECK(fr_read_bode(dir, &t) == 0);
  const double Lh = line_length(lc), c = cap_per_length(), h = LENGTH / nz;
  int n = 0;
  *ea = *ep = *e100 = 0.0;
  for (int i = 0; i < t.n; i++) {
    const fr_row *row = &t.row[i];
    if (row->harmonic != 1) continue;
    const double w = HFDEA_TWO_PI * row->f;
    const double complex g = csqrt(I * w * lc->r * c), Z0 = csqrt(lc->r / (I * w * c));
    const double complex Y = (lc->both ? 2.0 : 1.0) * ctanh(g * Lh) / Z0;
    const double da = fabs(row->admittance / cabs(Y) - 1.0);
    const double dp = fabs(fr_phase_diff(row->phase[FR_CURRENT], carg(Y) * 180.0 / HFDEA_PI));
    if (fabs(row->f - 100.0) < 1e-6) *e100 = da;
    if (1.0 / cabs(g) < RESOLVED * h) continue;
    *ea = fmax(*ea, da);
    *ep = fmax(*ep, dp);
    n++;
  }
  printf("%-6s %2d elements, small signal: %d resolved frequencies, |Y| within %.2e, phase "
         "within %.2e deg; at 100 Hz %.2e\n", lc->name, nz, n, *ea, *ep, *e100);
  CHECK(n >= 4);
  return n >= 4 ? 0 : -1;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const double r_core = 1.0 / (SIGMA * HFDEA_PI * INNER * INNER);
  const double r_outer = SHEET / (HFDEA_TWO_PI * OUTER);
  const line_case cases[] = {
      {"core", "{core_conductivity: 2e-5 S/m}", r_core, 0},
      {"outer", "{outer_sheet_resistance: 100 Mohm, feed: bottom}", r_outer, 0},
      {"both", "{core_conductivity: 2e-5 S/m, outer_sheet_resistance: 100 Mohm, feed: both}",
       r_core + r_outer, 1}};
  const int meshes[2] = {8, 16};
  double eq[2], ev[2], ea[2], ep[2], e100[2];
  /* the core on two meshes: both limits, and the error falls */
  for (int k = 0; k < 2; k++) {
    if (step_errors(&cases[0], meshes[k], &eq[k], &ev[k]) == 0) {
      CHECK(eq[k] < STEP_Q_TOL);
      if (k) CHECK(ev[k] < STEP_V_TOL);
    }
    if (admittance_errors(&cases[0], meshes[k], &ea[k], &ep[k], &e100[k]) == 0) {
      CHECK(ea[k] < SS_AMP_TOL);
      CHECK(ep[k] < SS_PHASE_TOL);
    }
  }
  CHECKF(ev[1] * CONVERGENCE < ev[0], "far end: %.2e (8) -> %.2e (16)", ev[0], ev[1]);
  CHECKF(e100[1] * CONVERGENCE < e100[0], "|Y| at 100 Hz: %.2e (8) -> %.2e (16)", e100[0],
         e100[1]);
  /* the outer electrode, and both electrodes fed at both ends (each half
   * line on the finer mesh's element count) */
  for (int c = 1; c < 3; c++) {
    double q, v, a, p, a100;
    const int nz = meshes[1] * (cases[c].both ? 2 : 1);
    if (step_errors(&cases[c], nz, &q, &v) == 0) {
      CHECK(q < STEP_Q_TOL);
      CHECK(v < STEP_V_TOL);
    }
    if (admittance_errors(&cases[c], nz, &a, &p, &a100) == 0) {
      CHECK(a < SS_AMP_TOL);
      CHECK(p < SS_PHASE_TOL);
    }
  }
  CHECK_DONE();
}
