/* Pull-in: a fiber driven by voltage past its electromechanical instability
 * stops with exit 3, a message naming the voltage bracket, a summary.json
 * event with the bracket, and a valid steady.csv of every converged level;
 * the peak of the charge-controlled equilibrium curve V(Q), which
 * summary.json's "pull_in" gives (a parabola through the three levels around
 * the largest V), lies in that bracket.  The same summary of the analytic
 * long tube agrees with the tube's own fold, found here by a golden-section
 * search of V(Q) to 1e-10, within PEAK_REL_TOL: what the parabola costs on a
 * 0.5 nC grid; the axisymmetric model's, in the long-tube limit, within
 * FEM_PEAK_REL_TOL.  Runs the real `hfdea` command. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spawn.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "equilibrium/equilibrium.h"
#include "workdir.h"

/* Relative error allowed of the interpolated peak voltage against the fold
 * (measured: 1.4e-7 for 49 levels up to 24 nC, the fold at 12.5 nC). */
#define PEAK_REL_TOL 1e-6
/* ... and of the peak charge, where V is flat (measured: 1.2e-3). */
#define PEAK_CHARGE_REL_TOL 5e-3
/* The axisymmetric peak (4 x 2 elements, sliding ends, weightless wall: the
 * long-tube limit) against the tube's fold (measured: 9.9e-5). */
#define FEM_PEAK_REL_TOL 5e-4
/* Golden-section search of the fold: stop at this relative width in Q. */
#define FOLD_REL_TOL 1e-10
enum { FOLD_GRID = 400, FOLD_MAX_ITER = 200 };

static double json_number(const char *text, const char *key) {
  const char *p = strstr(text, key);
  if (!p) return NAN;
  p = strchr(p, ':');
  return p ? strtod(p + 1, NULL) : NAN;
}

/* V(Q) of the analytic long tube of `s`, from its loaded reference. */
static double tube_voltage(hfdea_equilibrium *eq, const hfdea_control *c0, double q) {
  hfdea_control c = *c0;
  c.charge_control = 1;
  c.charge = q;
  hfdea_observables o;
  if (hfdea_equilibrium_solve(eq, &c, &o) != HFDEA_OK) {
    hfdea_error_clear();
    return NAN;
  }
  return o.voltage;
}

/* The fold of the analytic model: the largest V(Q) over [0, q_max]. */
static int analytic_fold(const char *yaml, double *v_fold, double *q_fold) {
  /* the analytic tube is incompressible and has no mesh: the file's are removed */
  const hfdea_override set[] = {{"model", "analytic"},
                                {"mesh", HFDEA_UNSET},
                                {"material.bulk_modulus", HFDEA_UNSET}};
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  hfdea_scenario *s = NULL;
  hfdea_equilibrium *eq = NULL;
  hfdea_reference ref;
  int rc = hfdea_scenario_load(yaml, set, 3, &s, d);
  if (rc == HFDEA_OK) rc = hfdea_equilibrium_create(s, &eq);
  if (rc == HFDEA_OK) rc = hfdea_loaded_reference(eq, s, &ref);
  if (rc == HFDEA_OK) {
    /* the grid maximum brackets the fold, golden section narrows it */
    const double q_max = s->protocol.max, h = q_max / FOLD_GRID;
    int best = 0;
    double v_best = 0.0;
    for (int i = 1; i <= FOLD_GRID; i++) {
      const double v = tube_voltage(eq, &ref.control, i * h);
      if (v > v_best) {
        v_best = v;
        best = i;
      }
    }
    double lo = (best - 1) * h, hi = (best + 1) * h;
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = tube_voltage(eq, &ref.control, x1), f2 = tube_voltage(eq, &ref.control, x2);
    for (int it = 0; it < FOLD_MAX_ITER && hi - lo > FOLD_REL_TOL * hi; it++) {
      if (f1 > f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo);
        f1 = tube_voltage(eq, &ref.control, x1);
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo);
        f2 = tube_voltage(eq, &ref.control, x2);
      }
    }
    *q_fold = 0.5 * (lo + hi);
    *v_fold = tube_voltage(eq, &ref.control, *q_fold);
  }
  hfdea_equilibrium_free(&eq);
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
  return rc;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  char *hfdea = argv[1];
  const char *dir = argv[3];
  char voltage_yaml[2048], charge_yaml[2048], out_v[2048], out_q[2048], path[2100];
  snprintf(voltage_yaml, sizeof voltage_yaml, "%s/pullin-voltage.yaml", argv[2]);
  snprintf(charge_yaml, sizeof charge_yaml, "%s/pullin-charge.yaml", argv[2]);
  snprintf(out_v, sizeof out_v, "%s/pullin-voltage", dir);
  snprintf(out_q, sizeof out_q, "%s/pullin-charge", dir);

  /* voltage control past the peak */
  char *av[] = {hfdea, "run", voltage_yaml, "-o", out_v, "--quiet", NULL};
  spawn_result r;
  snprintf(path, sizeof path, "%s/spawn-v", dir);
  spawn_run(av, path, &r);
  printf("voltage control: exit %d, message: %.300s\n", r.exit_code, r.err);
  CHECK(r.exit_code == 3);
  CHECK(strstr(r.err, "pull-in") != NULL);
  CHECK(strstr(r.err, "last converged") != NULL && strstr(r.err, "first failed") != NULL);
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/summary.json", out_v);
  char *summary = spawn_slurp(path);
  CHECK(strstr(summary, "\"electromechanical_instability\"") != NULL);
  CHECK(strstr(summary, "\"exit_status\": 3") != NULL);
  const double lo = json_number(summary, "\"last_converged\""),
               hi = json_number(summary, "\"first_failed\"");
  free(summary);
  printf("bracket: [%.6g, %.6g] V\n", lo, hi);
  CHECK(lo > 0.0 && hi > lo && hi - lo < 1e-2 * lo);
  hfdea_table t;
  snprintf(path, sizeof path, "%s/steady.csv", out_v);
  CHECK(hfdea_table_read(path, &t) == 0);
  const int cv = hfdea_table_column(&t, "voltage_V"), ca = hfdea_table_column(&t, "axial_strain");
  CHECK(cv == 0 && ca == 1 && t.n_columns >= 12);
  /* every level up to the last below the bracket converged: 0, 500, ..., 5000 V */
  CHECK(t.n_rows == 11);
  for (int i = 0; i < t.n_rows; i++) {
    for (int c = 0; c < t.n_columns; c++) CHECK(isfinite(t.data[i * t.n_columns + c]));
    CHECK_CLOSE(t.data[i * t.n_columns + cv], 500.0 * i, 1e-9);
    if (i) CHECK(t.data[i * t.n_columns + ca] > t.data[(i - 1) * t.n_columns + ca]);
  }
  CHECK(t.data[(t.n_rows - 1) * t.n_columns + cv] <= lo);
  hfdea_table_free(&t);

  /* charge control through the peak */
  char *aq[] = {hfdea, "run", charge_yaml, "-o", out_q, "--quiet", NULL};
  snprintf(path, sizeof path, "%s/spawn-q", dir);
  spawn_run(aq, path, &r);
  CHECK(r.exit_code == 0);
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/steady.csv", out_q);
  CHECK(hfdea_table_read(path, &t) == 0);
  const int qv = hfdea_table_column(&t, "voltage_V"), qq = hfdea_table_column(&t, "charge_C");
  CHECK(qv >= 0 && qq >= 0 && t.n_rows == 49);
  int k = 0;
  for (int i = 1; i < t.n_rows; i++)
    if (t.data[i * t.n_columns + qv] > t.data[k * t.n_columns + qv]) k = i;
  CHECK(k > 0 && k < t.n_rows - 1); /* an interior maximum: the curve turns back */
  snprintf(path, sizeof path, "%s/summary.json", out_q);
  summary = spawn_slurp(path);
  const char *pull_in = strstr(summary, "\"pull_in\": {");
  CHECK(pull_in && strstr(pull_in, "\"reached\": true") && strstr(pull_in, "\"method\": \"parabola"));
  const double vpeak = pull_in ? json_number(pull_in, "\"voltage_V\"") : NAN;
  const double qpeak = pull_in ? json_number(pull_in, "\"charge_C\"") : NAN;
  const double apeak = pull_in ? json_number(pull_in, "\"axial_strain\"") : NAN;
  free(summary);
  printf("charge control: V(Q) peaks at %.6g V (Q = %.4g C, axial strain %.4g); voltage-control "
         "bracket [%.6g, %.6g] V\n", vpeak, qpeak, apeak, lo, hi);
  CHECK(vpeak >= lo * (1.0 - 1e-4));
  CHECK(vpeak <= hi * (1.0 + 1e-4));
  /* the peak's strain lies between those of the levels around it */
  CHECK(apeak > t.data[(k - 1) * t.n_columns + 1] && apeak < t.data[(k + 1) * t.n_columns + 1]);
  hfdea_table_free(&t);

  /* the analytic long tube: the summary's peak against its own fold */
  double v_fold = NAN, q_fold = NAN;
  CHECK(analytic_fold(charge_yaml, &v_fold, &q_fold) == HFDEA_OK);
  char out_a[2048];
  snprintf(out_a, sizeof out_a, "%s/pullin-analytic", dir);
  char *aa[] = {hfdea, "run", charge_yaml, "-o", out_a, "--quiet", "--set", "model=analytic",
                "--unset", "mesh", "--unset", "material.bulk_modulus", NULL};
  snprintf(path, sizeof path, "%s/spawn-a", dir);
  CHECK(spawn_run(aa, path, &r) == 0);
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/summary.json", out_a);
  summary = spawn_slurp(path);
  pull_in = strstr(summary, "\"pull_in\": {");
  const double va = pull_in ? json_number(pull_in, "\"voltage_V\"") : NAN;
  const double qa = pull_in ? json_number(pull_in, "\"charge_C\"") : NAN;
  free(summary);
  printf("analytic long tube: fold %.9g V at %.6g C; summary.json's peak %.9g V at %.6g C "
         "(rel. %.2g, %.2g); the axisymmetric peak is %.3g off the fold\n", v_fold, q_fold, va,
         qa, fabs(va / v_fold - 1.0), fabs(qa / q_fold - 1.0), vpeak / v_fold - 1.0);
  CHECK_REL(va, v_fold, PEAK_REL_TOL, 0.0);
  CHECK_REL(qa, q_fold, PEAK_CHARGE_REL_TOL, 0.0);
  CHECK_REL(vpeak, v_fold, FEM_PEAK_REL_TOL, 0.0);

  /* charge control on the full-length fiber: the path folds before V peaks,
   * and the pull-in is the last converged state, just below the tube's fold */
  char fold_yaml[2048], out_f[2048];
  snprintf(fold_yaml, sizeof fold_yaml, "%s/pullin-charge-fold.yaml", argv[2]);
  snprintf(out_f, sizeof out_f, "%s/pullin-charge-fold", dir);
  char *af[] = {hfdea, "run", fold_yaml, "-o", out_f, "--quiet", NULL};
  snprintf(path, sizeof path, "%s/spawn-f", dir);
  CHECK(spawn_run(af, path, &r) == 3);
  CHECK(strstr(r.err, "under charge control") != NULL);
  CHECK(strstr(r.err, "Try protocol type 'charge'") == NULL); /* it is the charge protocol */
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/summary.json", out_f);
  summary = spawn_slurp(path);
  pull_in = summary ? strstr(summary, "\"pull_in\": {") : NULL;
  CHECK(pull_in && strstr(pull_in, "\"reached\": true") && strstr(pull_in, "folds"));
  const double vf = pull_in ? json_number(pull_in, "\"voltage_V\"") : NAN;
  const double qf = pull_in ? json_number(pull_in, "\"charge_C\"") : NAN;
  free(summary);
  double v_tube = NAN, q_tube = NAN;
  CHECK(analytic_fold(fold_yaml, &v_tube, &q_tube) == HFDEA_OK);
  printf("full length, charge control: the path folds at %.9g V, %.6g C; the tube's fold %.9g V, "
         "%.6g C (rel. %.2g)\n", vf, qf, v_tube, q_tube, vf / v_tube - 1.0);
  CHECK(vf < v_tube && qf < q_tube); /* the snap comes before the tube's peak */
  CHECK_REL(vf, v_tube, FEM_PEAK_REL_TOL, 0.0);
  snprintf(path, sizeof path, "%s/steady.csv", out_f);
  CHECK(hfdea_table_read(path, &t) == 0);
  /* V still rose at every level: no interior peak for the parabola */
  for (int i = 1; i < t.n_rows; i++) CHECK(t.data[i * t.n_columns] > t.data[(i - 1) * t.n_columns]);
  CHECK(t.n_rows > 2 && vf >= t.data[(t.n_rows - 1) * t.n_columns]);
  hfdea_table_free(&t);

  /* breakdown in a static study: the level that reaches the field is kept,
   * the run stops there with exit 3 and a dielectric_breakdown event */
  char out_b[2048];
  snprintf(out_b, sizeof out_b, "%s/breakdown-static", dir);
  char *ab[] = {hfdea, "run", voltage_yaml, "-o", out_b, "--quiet",
                "--set", "material.breakdown_field=30 V/um", NULL};
  snprintf(path, sizeof path, "%s/spawn-b", dir);
  CHECK(spawn_run(ab, path, &r) == 3);
  CHECK(strstr(r.err, "dielectric breakdown at level 5 (2000 V)") != NULL);
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/summary.json", out_b);
  summary = spawn_slurp(path);
  CHECK(strstr(summary, "\"dielectric_breakdown\"") != NULL);
  free(summary);
  snprintf(path, sizeof path, "%s/steady.csv", out_b);
  CHECK(hfdea_table_read(path, &t) == 0);
  CHECK(t.n_rows == 5);
  const int cf = hfdea_table_column(&t, "max_field_V_m");
  CHECK(cf > 0 && t.data[4 * t.n_columns + cf] >= 30e6 && t.data[3 * t.n_columns + cf] < 30e6);
  hfdea_table_free(&t);

  /* a compare file that is not a measured table (a YAML file): refused as bad
   * input before anything is written */
  char out_c[2048], compare_set[2200];
  snprintf(out_c, sizeof out_c, "%s/compare-refused", dir);
  snprintf(compare_set, sizeof compare_set, "compare.file=%s", charge_yaml);
  char *ac[] = {hfdea, "run", voltage_yaml, "-o", out_c, "--quiet", "--set", compare_set, NULL};
  snprintf(path, sizeof path, "%s/spawn-c", dir);
  CHECK(spawn_run(ac, path, &r) == 2);
  CHECK(strstr(r.err, "pullin-charge.yaml:3:1: column 'hfdea: 1': unknown column") != NULL);
  spawn_free(&r);
  FILE *probe = fopen(out_c, "r");
  CHECK(probe == NULL); /* no output directory */
  if (probe) fclose(probe);
  CHECK_DONE();
}
