/* The transient study through the real command: every protocol puts the
 * right source voltage into history.csv (staircase, ramp, sine, a CSV table
 * with a true jump -- its units taken from the header: time_ms, voltage_kV),
 * and a dielectric breakdown ends the run with exit 3, a
 * message naming the time, a summary event, and a history that parses
 * completely up to that time with the field at the breakdown value. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spawn.h"
#include "output/output.h"
#include "workdir.h"

static char *hfdea, base[2048], dir[2048];

/* Run with overrides; returns the exit code and leaves outputs in out. */
static int run(const char *tag, const char *const *sets, int n_sets, char *out, size_t n,
               spawn_result *r) {
  snprintf(out, n, "%s/%s", dir, tag);
  char *av[32];
  int k = 0;
  av[k++] = hfdea;
  av[k++] = "run";
  av[k++] = base;
  av[k++] = "-o";
  av[k++] = out;
  av[k++] = "--quiet";
  for (int i = 0; i < n_sets; i++) {
    av[k++] = "--set";
    av[k++] = (char *)sets[i];
  }
  av[k] = NULL;
  char scratch[2100];
  snprintf(scratch, sizeof scratch, "%s/spawn-%s", dir, tag);
  return spawn_run(av, scratch, r);
}

/* max |voltage_source_V - expected(t)| over history.csv; its rows and
 * largest source voltage (V) into *rows and *peak. */
static double source_error(const char *out, double (*expected)(double), int *rows,
                           double *peak) {
  char path[2100];
  snprintf(path, sizeof path, "%s/history.csv", out);
  hfdea_table t;
  if (hfdea_table_read(path, &t) != 0) return 1e300;
  const int ct = hfdea_table_column(&t, "time_s"), cv = hfdea_table_column(&t, "voltage_source_V");
  double worst = 0.0;
  *peak = -INFINITY;
  for (int i = 0; i < t.n_rows; i++) {
    const double tt = t.data[i * t.n_columns + ct], v = t.data[i * t.n_columns + cv];
    worst = fmax(worst, fabs(v - expected(tt)));
    *peak = fmax(*peak, v);
    if (i) CHECK(tt > t.data[(i - 1) * t.n_columns + ct]);
  }
  *rows = t.n_rows;
  hfdea_table_free(&t);
  return worst;
}

/* 1 if run directory `out` has steady.csv. */
static int has_steady(const char *out) {
  char path[2200];
  snprintf(path, sizeof path, "%s/steady.csv", out);
  FILE *f = fopen(path, "r");
  if (f) fclose(f);
  return f != NULL;
}

static double staircase(double t) {
  /* levels 0, 500, ..., 2000 V: 0.2 s dwell, 1 ms rises */
  if (t <= 0.2) return 0.0;
  const double period = 0.201;
  int k = (int)((t - 0.2) / period);
  double tau = t - 0.2 - k * period;
  if (k >= 4) return 2000.0;
  return tau < 1e-3 ? 500.0 * (k + tau / 1e-3) : 500.0 * (k + 1);
}
static double ramp(double t) { return fmin(1000.0 * t, 200.0); }
static double sine(double t) { return 300.0 + 100.0 * sin(2.0 * 3.14159265358979323846 * 20.0 * t); }
/* The row at the jump time (0.05 s) is the state just before the jump, so
 * its source voltage is the left limit. */
static double table(double t) {
  if (t <= 0.05) return 6000.0 * t;
  if (t < 0.1) return 600.0;
  if (t < 0.15) return 600.0 - 12000.0 * (t - 0.1);
  return 0.0;
}
/* table-protocol-kv.csv: the same shape up to 2 kV (voltage_kV: 1, 2) */
#define KV_TABLE_PEAK 2000.0 /* V */
static double table_kv(double t) { return table(t) * (KV_TABLE_PEAK / 600.0); }


int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  hfdea = argv[1];
  snprintf(base, sizeof base, "%s/transient-base.yaml", argv[2]);
  snprintf(dir, sizeof dir, "%s", argv[3]);
  char out[2100], table_set[2300];
  spawn_result r;
  int rows = 0;
  double peak = 0.0;

  const char *st[] = {"protocol.type=staircase", "protocol.step=500 V", "protocol.max=2 kV",
                      "protocol.dwell=0.2 s", "protocol.rise_time=1 ms"};
  CHECK(run("staircase", st, 5, out, sizeof out, &r) == 0);
  spawn_free(&r);
  double e = source_error(out, staircase, &rows, &peak);
  printf("staircase: %d rows, source voltage error %.3g V\n", rows, e);
  CHECK(e < 1e-6 && rows == 1005); /* 0.2 s + 4 x 0.201 s at 1 ms */
  CHECK(has_steady(out)); /* a row per dwell */

  const char *rp[] = {"protocol.type=ramp", "protocol.rate=1 kV/s", "protocol.max=200 V",
                      "protocol.start=0 V"};
  CHECK(run("ramp", rp, 4, out, sizeof out, &r) == 0);
  spawn_free(&r);
  e = source_error(out, ramp, &rows, &peak);
  printf("ramp: %d rows, source voltage error %.3g V\n", rows, e);
  CHECK(e < 1e-6 && rows == 201);
  CHECK(!has_steady(out));

  const char *sn[] = {"protocol.type=sine", "protocol.dc=300 V", "protocol.amplitude=100 V",
                      "protocol.frequency=20 Hz", "protocol.cycles=4"};
  CHECK(run("sine", sn, 5, out, sizeof out, &r) == 0);
  spawn_free(&r);
  e = source_error(out, sine, &rows, &peak);
  printf("sine: %d rows, source voltage error %.3g V\n", rows, e);
  CHECK(e < 1e-6 && rows == 201);

  /* the table in s and V; in ms (with CRLF, a comment, a blank after the
   * comma); in kV (a byte order mark, quoted names): a 2 kV peak, not 2 V */
  const struct { const char *file; double (*expected)(double); double peak; } tables[] = {
      {"table-protocol.csv", table, 600.0},
      {"table-protocol-ms.csv", table, 600.0},
      {"table-protocol-kv.csv", table_kv, KV_TABLE_PEAK}};
  for (int k = 0; k < 3; k++) {
    snprintf(table_set, sizeof table_set, "protocol.file=%s/%s", argv[2], tables[k].file);
    const char *tb[] = {"protocol.type=table", table_set};
    CHECK(run(tables[k].file, tb, 2, out, sizeof out, &r) == 0);
    spawn_free(&r);
    e = source_error(out, tables[k].expected, &rows, &peak);
    printf("%s: %d rows, source voltage error %.3g V, peak %.17g V\n", tables[k].file, rows, e,
           peak);
    CHECK(e < 1e-6 && rows == 151 && peak == tables[k].peak);
    /* no dwells, no steady.csv (review F13: a header alone) */
    CHECKF(!has_steady(out), "%s: a steady.csv without dwells", tables[k].file);
  }

  /* breakdown: the field at 2 kV is ~30 V/um; stop at 12 V/um (reached near 800 V) */
  const char *bd[] = {"material.breakdown_field=12 V/um", "protocol.step=500 V",
                      "protocol.dwell=0.2 s"};
  CHECK(run("breakdown", bd, 3, out, sizeof out, &r) == 3);
  printf("breakdown: %.200s\n", r.err);
  CHECK(strstr(r.err, "dielectric breakdown at t = ") != NULL);
  const char *at = strstr(r.err, "t = ");
  const double t_bd = at ? strtod(at + 4, NULL) : -1.0;
  spawn_free(&r);
  char path[2200];
  snprintf(path, sizeof path, "%s/summary.json", out);
  char *js = spawn_slurp(path);
  CHECK(strstr(js, "\"dielectric_breakdown\"") != NULL);
  CHECK(strstr(js, "\"exit_status\": 3") != NULL);
  free(js);
  snprintf(path, sizeof path, "%s/history.csv", out);
  hfdea_table t;
  CHECK(hfdea_table_read(path, &t) == 0);
  const int ct = hfdea_table_column(&t, "time_s"), cf = hfdea_table_column(&t, "max_field_V_m");
  CHECK(t.n_rows > 10);
  for (int i = 0; i < t.n_rows; i++)
    for (int c = 0; c < t.n_columns; c++) CHECK(isfinite(t.data[i * t.n_columns + c]));
  const double *last = t.data + (size_t)(t.n_rows - 1) * t.n_columns;
  printf("breakdown at t = %.6g s; last history row t = %.6g s, field %.6g V/m\n", t_bd, last[ct],
         last[cf]);
  CHECK_CLOSE(last[ct], t_bd, 1e-9);
  CHECK_REL(last[cf], 12e6, 1e-6, 0.0);
  for (int i = 0; i + 1 < t.n_rows; i++) CHECK(t.data[i * t.n_columns + cf] < 12e6);
  hfdea_table_free(&t);
  CHECK_DONE();
}
