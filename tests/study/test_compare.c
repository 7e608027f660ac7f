/* compare: measured points scored against a run.
 *   1. a tiny synthetic case: the RMS, max and skipped counts equal the
 *      values worked out by hand (see the numbers below);
 *   2. the real command, static (analytic model) and transient (long fiber,
 *      time_s): summary.json's compare numbers equal the linear interpolation
 *      of the run's own steady.csv / history.csv done here;
 *   3. the same points in kV and percent (measured-voltage-units.csv) read as
 *      the same doubles and score exactly as the SI file;
 *   4. bad measured files are refused with exit 2, a message naming the file
 *      and line, and nothing written.
 *
 * usage: test_compare HFDEA_EXECUTABLE SOURCE_DIR(tests/study) BINARY_DIR */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "check/check.h"
#include "spawn.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "study_io/compare.h"
#include "workdir.h"

#define EXACT 1e-15 /* the synthetic numbers are exact to round-off */

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (!f) return;
  fputs(text, f);
  fclose(f);
}

/* 1. Simulated: 0, 1000, 2000 V -> axial 0, 0.01, 0.04; outer 0, 0.001,
 * 0.004; then a falling branch (ignored).  Measured axial at 500, 1500,
 * 2000, 2500 V: 0.006, 0.02, 0.041, 0.05 -> deviations -0.001, +0.005,
 * -0.001 and 2500 V skipped: RMS sqrt((1 + 25 + 1)/3) 1e-3 = 3e-3, max 5e-3
 * at 1500 V.  Outer at 1500, 2000, 2500 V: 0.003, 0.0035, 0.005 -> -5e-4,
 * +5e-4, skipped: RMS 5e-4, max 5e-4 first reached at 1500 V (-5e-4). */
static void test_synthetic(const char *bin) {
  char sim[2048], meas[2048];
  snprintf(sim, sizeof sim, "%s/compare-sim.csv", bin);
  snprintf(meas, sizeof meas, "%s/compare-meas.csv", bin);
  write_file(sim, "voltage_V,axial_strain,outer_radial_strain\n"
                  "0,0,0\n1000,0.01,0.001\n2000,0.04,0.004\n1000,0.012,0.0011\n0,0.001,0\n");
  write_file(meas, "voltage_V, axial_strain, outer_radial_strain\n"
                   "500,0.006,\n1500,0.02,0.003\n\n2000,0.041,0.0035\n2500,0.05,0.005\n");
  hfdea_compare c;
  char why[1024];
  CHECK(hfdea_compare_load(meas, &c, why, sizeof why) == HFDEA_OK);
  CHECK(c.n == 4 && !c.history && c.has[0] && !c.has[1] && c.has[2] && !c.has[3]);
  hfdea_table t;
  CHECK(hfdea_table_read(sim, &t) == HFDEA_OK);
  hfdea_compare_score sc[HFDEA_COMPARE_QUANTITIES];
  CHECK(hfdea_compare_score_table(&c, &t, sc) == HFDEA_OK);
  printf("synthetic axial: n %d, skipped %d, rms %.17g, max %.17g at %g V (%.3g)\n", sc[0].n,
         sc[0].skipped, sc[0].rms, sc[0].max_abs, sc[0].max_at, sc[0].max_signed);
  printf("synthetic outer: n %d, skipped %d, rms %.17g, max %.17g at %g V (%.3g)\n", sc[2].n,
         sc[2].skipped, sc[2].rms, sc[2].max_abs, sc[2].max_at, sc[2].max_signed);
  CHECK(sc[0].n == 3 && sc[0].skipped == 1);
  CHECK_CLOSE(sc[0].rms, 3e-3, EXACT);
  CHECK_CLOSE(sc[0].max_abs, 5e-3, EXACT);
  CHECK_CLOSE(sc[0].max_signed, 5e-3, EXACT);
  CHECK(sc[0].max_at == 1500.0);
  CHECK(sc[2].n == 2 && sc[2].skipped == 1);
  CHECK_CLOSE(sc[2].rms, 5e-4, EXACT);
  CHECK_CLOSE(sc[2].max_abs, 5e-4, EXACT);
  CHECK_CLOSE(sc[2].max_signed, -5e-4, EXACT);
  CHECK(sc[2].max_at == 1500.0);
  CHECK(sc[1].n == 0 && isnan(sc[1].rms));
  hfdea_table_free(&t);
  /* a simulated table without the column is an error */
  write_file(sim, "voltage_V,axial_strain\n0,0\n2000,0.04\n");
  CHECK(hfdea_table_read(sim, &t) == HFDEA_OK);
  CHECK(hfdea_compare_score_table(&c, &t, sc) == HFDEA_ERR_INPUT);
  hfdea_error_clear();
  hfdea_table_free(&t);
  hfdea_compare_release(&c);
}

/* Linear interpolation of column `col` of t against column `xcol` at x. */
static double interpolate(const hfdea_table *t, const char *xcol, const char *col, double x) {
  const int cx = hfdea_table_column(t, xcol), cy = hfdea_table_column(t, col);
  CHECK(cx >= 0 && cy >= 0);
  for (int r = 0; r + 1 < t->n_rows; r++) {
    const double x0 = t->data[r * t->n_columns + cx], x1 = t->data[(r + 1) * t->n_columns + cx];
    if (x >= x0 && x <= x1) {
      const double w = (x - x0) / (x1 - x0);
      return (1 - w) * t->data[r * t->n_columns + cy] + w * t->data[(r + 1) * t->n_columns + cy];
    }
  }
  return NAN;
}

static double summary_number(const char *summary, const char *key) {
  double v = NAN;
  char why[512];
  if (hfdea_check_json_number(summary, key, &v, why, sizeof why) != HFDEA_OK)
    printf("summary.json: %s: %s\n", key, why);
  return v;
}

/* 2a. static, analytic: measured-voltage.csv (axial at 750 and 2000 V scored,
 * 2500 V skipped; outer at 2000 V scored, 2500 V skipped). */
static void test_static_run(const char *hfdea, const char *src, const char *bin) {
  char yaml[2048], out[2048], path[2300];
  snprintf(yaml, sizeof yaml, "%s/compare/analytic.yaml", src);
  snprintf(out, sizeof out, "%s/compare-static", bin);
  snprintf(path, sizeof path, "%s/spawn-cs", bin);
  char *a[] = {(char *)hfdea, "run", yaml, "-o", out, "--quiet", NULL};
  spawn_result r;
  CHECK(spawn_run(a, path, &r) == 0);
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/steady.csv", out);
  hfdea_table t;
  CHECK(hfdea_table_read(path, &t) == HFDEA_OK);
  const double d750 = interpolate(&t, "voltage_V", "axial_strain", 750.0) - 0.002;
  const double d2000 = interpolate(&t, "voltage_V", "axial_strain", 2000.0) - 0.041;
  const double o2000 = interpolate(&t, "voltage_V", "outer_radial_strain", 2000.0) - 0.001;
  hfdea_table_free(&t);
  snprintf(path, sizeof path, "%s/summary.json", out);
  char *summary = spawn_slurp(path);
  const double rms = summary_number(summary, "compare.columns.axial_strain.rms");
  const double mx = summary_number(summary, "compare.columns.axial_strain.max_abs");
  const double at = summary_number(summary, "compare.columns.axial_strain.max_at_voltage_V");
  printf("static: axial deviations %.6g (750 V), %.6g (2 kV): rms %.6g, max %.6g at %g V\n",
         d750, d2000, rms, mx, at);
  CHECK_REL(rms, sqrt(0.5 * (d750 * d750 + d2000 * d2000)), 1e-12, 1e-12);
  CHECK_REL(mx, fmax(fabs(d750), fabs(d2000)), 1e-12, 1e-12);
  CHECK(at == (fabs(d750) > fabs(d2000) ? 750.0 : 2000.0));
  CHECK(summary_number(summary, "compare.columns.axial_strain.n") == 2);
  CHECK(summary_number(summary, "compare.columns.axial_strain.skipped") == 1);
  CHECK(summary_number(summary, "compare.columns.outer_radial_strain.n") == 1);
  CHECK_REL(summary_number(summary, "compare.columns.outer_radial_strain.max_deviation"), o2000,
            1e-12, 1e-12);
  free(summary);
  struct stat st;
  snprintf(path, sizeof path, "%s/plots/strain_voltage.png", out);
  CHECK(stat(path, &st) == 0 && st.st_size > 0); /* with the measured points */
}

/* 2b. transient, long fiber, time_s: 0 -> 1 kV -> 2 kV, 0.05 s each. */
static void test_history_run(const char *hfdea, const char *src, const char *bin) {
  char yaml[2048], out[2048], path[2300], set[2300];
  snprintf(yaml, sizeof yaml, "%s/transient-base.yaml", src);
  snprintf(out, sizeof out, "%s/compare-history", bin);
  snprintf(path, sizeof path, "%s/spawn-ch", bin);
  snprintf(set, sizeof set, "compare.file=%s/compare/measured-time.csv", src);
  char *a[] = {(char *)hfdea, "run", yaml, "-o", out, "--quiet", "--set", set,
               "--set", "protocol.step=1 kV", "--set", "protocol.dwell=0.05 s",
               "--set", "output.plots=true", NULL};
  spawn_result r;
  CHECK(spawn_run(a, path, &r) == 0);
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/history.csv", out);
  hfdea_table t;
  CHECK(hfdea_table_read(path, &t) == HFDEA_OK);
  const double d1 = interpolate(&t, "time_s", "axial_strain", 0.04) - 0.001;
  const double d2 = interpolate(&t, "time_s", "axial_strain", 0.09) - 0.002;
  hfdea_table_free(&t);
  snprintf(path, sizeof path, "%s/summary.json", out);
  char *summary = spawn_slurp(path);
  const double rms = summary_number(summary, "compare.columns.axial_strain.rms");
  printf("history: deviations %.6g (0.04 s), %.6g (0.09 s): rms %.6g\n", d1, d2, rms);
  CHECK_REL(rms, sqrt(0.5 * (d1 * d1 + d2 * d2)), 1e-12, 1e-12);
  CHECK(summary_number(summary, "compare.columns.axial_strain.n") == 2);
  CHECK(strstr(summary, "\"abscissa\": \"time_s\"") || strstr(summary, "\"abscissa\":\"time_s\""));
  free(summary);
  struct stat st;
  snprintf(path, sizeof path, "%s/plots/strain_history.png", out);
  CHECK(stat(path, &st) == 0 && st.st_size > 0);
}

/* 3. Units from the header: the kV / percent file is the SI file. */
static void test_units(const char *hfdea, const char *src, const char *bin) {
  char si[2048], units[2048], yaml[2048], out[2048], path[2300], set[2300];
  snprintf(si, sizeof si, "%s/compare/measured-voltage.csv", src);
  snprintf(units, sizeof units, "%s/compare/measured-voltage-units.csv", src);
  hfdea_compare a, b;
  char why[1024];
  CHECK(hfdea_compare_load(si, &a, why, sizeof why) == HFDEA_OK);
  CHECK(hfdea_compare_load(units, &b, why, sizeof why) == HFDEA_OK);
  CHECK(a.n == 3 && b.n == 3 && !b.history && b.has[0] && b.has[2] && !b.has[1]);
  for (int i = 0; i < a.n && i < b.n; i++) {
    printf("units: %.17g V %.17g %.17g  |  %.17g V %.17g %.17g\n", a.x[i], a.y[0][i],
           a.y[2][i], b.x[i], b.y[0][i], b.y[2][i]);
    CHECK(a.x[i] == b.x[i] && a.y[0][i] == b.y[0][i]);
    CHECK(a.y[2][i] == b.y[2][i] || (isnan(a.y[2][i]) && isnan(b.y[2][i])));
  }
  hfdea_compare_release(&a);
  hfdea_compare_release(&b);
  /* through the command: summary.json scores equal the SI run's (2a) */
  snprintf(yaml, sizeof yaml, "%s/compare/analytic.yaml", src);
  snprintf(out, sizeof out, "%s/compare-units", bin);
  snprintf(path, sizeof path, "%s/spawn-cu", bin);
  snprintf(set, sizeof set, "compare.file=%s", units);
  char *av[] = {(char *)hfdea, "run", yaml, "-o", out, "--quiet", "--set", set, NULL};
  spawn_result r;
  CHECK(spawn_run(av, path, &r) == 0);
  spawn_free(&r);
  snprintf(path, sizeof path, "%s/summary.json", out);
  char *su = spawn_slurp(path);
  snprintf(path, sizeof path, "%s/compare-static/summary.json", bin);
  char *ss = spawn_slurp(path);
  const char *keys[] = {"compare.columns.axial_strain.rms", "compare.columns.axial_strain.max_abs",
                        "compare.columns.outer_radial_strain.max_deviation"};
  for (int k = 0; k < 3; k++) {
    const double vu = summary_number(su, keys[k]), vs = summary_number(ss, keys[k]);
    printf("units: %s %.17g (SI file %.17g)\n", keys[k], vu, vs);
    CHECK(vu == vs && isfinite(vu));
  }
  free(su);
  free(ss);
}

/* 4. Bad files: exit 2, the message, no output directory. */
static void refused(const char *hfdea, const char *src, const char *bin, const char *file,
                    const char *study, const char *want) {
  char yaml[2048], out[2048], path[2300], set[2300], st[64];
  snprintf(yaml, sizeof yaml, "%s/compare/analytic.yaml", src);
  snprintf(out, sizeof out, "%s/compare-refused-%s", bin, file);
  snprintf(path, sizeof path, "%s/spawn-cr", bin);
  snprintf(set, sizeof set, "compare.file=%s/compare/%s", src, file);
  snprintf(st, sizeof st, "study=%s", study);
  char *a[] = {(char *)hfdea, "run", yaml, "-o", out, "--set", set, "--set", st, NULL};
  spawn_result r;
  const int code = spawn_run(a, path, &r);
  printf("%s: exit %d: %s", file, code, r.err);
  CHECK(code == 2);
  CHECK(strstr(r.err, want) != NULL);
  spawn_free(&r);
  struct stat sb;
  CHECK(stat(out, &sb) != 0); /* nothing written */
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  test_synthetic(argv[3]);
  test_static_run(argv[1], argv[2], argv[3]);
  test_history_run(argv[1], argv[2], argv[3]);
  test_units(argv[1], argv[2], argv[3]);
  refused(argv[1], argv[2], argv[3], "no-abscissa.csv", "static",
          "no-abscissa.csv:1:1: no abscissa column (found 2 columns; expected voltage_<unit>");
  refused(argv[1], argv[2], argv[3], "unknown-column.csv", "static",
          "unknown-column.csv:1:24: column 'hoop_strain': unknown column");
  refused(argv[1], argv[2], argv[3], "no-numbers.csv", "static",
          "no-numbers.csv:3:1: column 'voltage_V': not a number (found 'abc'");
  refused(argv[1], argv[2], argv[3], "strain-blank.csv", "static",
          "strain-blank.csv:1:1: no measured number (found 2 data rows");
  refused(argv[1], argv[2], argv[3], "bad-abscissa.csv", "static",
          "bad-abscissa.csv:3:1: column 'voltage_V': not a number (found 'abc'; expected a "
          "number: the voltage in V)");
  refused(argv[1], argv[2], argv[3], "measured-time.csv", "static",
          "measured-time.csv:1:1: column 'time_s': a time is compared with history.csv");
  refused(argv[1], argv[2], argv[3], "missing.csv", "static", "compare.file");
  CHECK_DONE();
}
