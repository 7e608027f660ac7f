/* The `settled` column of a transient's steady.csv (study/settle.h).
 *
 * 1. The measure against its closed form: a first-order creep
 *    q = Δ (1 - e^{-t/τ}) sampled as the study samples it gives
 *    (e^{-0.9 D/τ} - e^{-D/τ}) / (0.1 (1 - e^{-D/τ})), not settled for
 *    D = 5 τ, settled for D = 8 τ; an oscillation whose period is the
 *    window (equal at both ends of it) is still not settled.
 * 2. Through the real command: 20 ms dwells with little drag on the weight
 *    (the ~9 Hz mass mode has no time to settle) are flagged settled = 0,
 *    with a one-line warning and the count in summary.json; the measure does
 *    not depend on output.history_interval; 2 s dwells of the same fiber and
 *    the main job's elastic twin are settled, silently; the main job as
 *    shipped (scenarios/fiber1-staircase.yaml, with a slow viscoelastic
 *    branch) has 8 of its 9 dwells flagged, and its 2 kV row is indeed below
 *    the static equilibrium.
 *
 * argv: hfdea, tests/study, scenarios; the runs go into the work directory. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spawn.h"
#include "robustness/robust.h"
#include "output/output.h"
#include "study/settle.h"
#include "workdir.h"

static char *hfdea, *study_dir, *scenarios_dir, dir[2048];
/* An unsettled 2 kV row of the main job lies this far below the static
 * equilibrium at least (1.7 % measured: 1.409 % against 1.434 %). */
#define BELOW_STATIC 0.995

/* The measure of a dwell [0, D] of q(t), sampled at the study's times. */
static double measure_of(double (*q)(double, const double *), const double *p, double D) {
  hfdea_settle st;
  hfdea_settle_begin(&st, q(0.0, p));
  for (double t = 0.0; t < D;) {
    t = hfdea_settle_next_sample(0.0, D, t);
    if (t < D) hfdea_settle_add(&st, 0.0, D, t, q(t, p));
    else break;
  }
  return hfdea_settle_measure(&st, q(D, p));
}

static double creep(double t, const double *p) { return p[0] * (1.0 - exp(-t / p[1])); }
/* a step that rises fast (time constant p[3]) and keeps swinging (p[1], period p[2]) */
static double ringing(double t, const double *p) {
  return p[0] * (1.0 - exp(-t / p[3])) + p[1] * sin(2.0 * 3.14159265358979323846 * t / p[2]);
}

static void test_closed_form(void) {
  const double delta = 0.01, tau = 0.3;
  for (int k = 0; k < 2; k++) {
    const double D = (k ? 8.0 : 5.0) * tau, p[2] = {delta, tau};
    const double want = (exp(-0.9 * D / tau) - exp(-D / tau)) / (0.1 * (1.0 - exp(-D / tau)));
    const double got = measure_of(creep, p, D);
    printf("creep, dwell %g tau: settling %.6g (closed form %.6g)\n", D / tau, got, want);
    CHECK_REL(got, want, 1e-12, 0.0);
    CHECK(k ? got <= HFDEA_SETTLE_THRESHOLD : got > HFDEA_SETTLE_THRESHOLD);
  }
  /* a swing of 1 % of the step, its period the window: equal at both ends */
  const double D = 1.0, p[4] = {0.01, 1e-4, 0.1 * D, 0.01 * D};
  const double got = measure_of(ringing, p, D);
  printf("ringing of 1 %% of the step over the window: settling %.4g\n", got);
  /* sampled at 36° steps of the swing: spread 2 sin(72°) of its amplitude */
  CHECK_REL(got, 2.0 * sin(0.4 * 3.14159265358979323846) * p[1] / 0.1 / p[0], 1e-6, 0.0);
  CHECK(got > HFDEA_SETTLE_THRESHOLD);
  /* a level that changes nothing: judged against the 1e-6 floor */
  const double flat[2] = {0.0, 1.0};
  CHECK(measure_of(creep, flat, 1.0) == 0.0);
}

/* Run SRC/SCENARIO with overrides into dir/tag, without --quiet (warnings
 * are silenced by it); exit code, r filled. */
static int run(const char *src, const char *scenario, const char *tag, const char *const *sets,
               int n_sets, char *out, size_t n, spawn_result *r) {
  snprintf(out, n, "%s/%s", dir, tag);
  char file[ROBUST_PATH], *av[ROBUST_MAX_ARGS], scratch[2200];
  const int k = robust_run_args(av, file, hfdea, src, scenario, "-o", out, sets, n_sets);
  /* no --quiet; a "set" that is an option ("--drop-unused") goes alone */
  int m = 0;
  for (int i = 0; i <= k; i++) {
    if (av[i] && !strcmp(av[i], "--quiet")) continue;
    if (av[i] && (!strcmp(av[i], "--set") || !strcmp(av[i], "--unset")) && i + 1 < k &&
        !strncmp(av[i + 1], "--", 2))
      continue;
    av[m++] = av[i];
  }
  snprintf(scratch, sizeof scratch, "%s/spawn-%s", dir, tag);
  return spawn_run(av, scratch, r);
}

typedef struct settled_rows {
  int rows, unsettled;
  double worst, measure[16];
  double last_axial; /* axial strain of the last row */
} settled_rows;

static settled_rows read_settled(const char *out) {
  settled_rows s = {0};
  char path[2200];
  snprintf(path, sizeof path, "%s/steady.csv", out);
  hfdea_table t;
  if (hfdea_table_read(path, &t) != 0) return s;
  const int cm = hfdea_table_column(&t, "settling_measure"), cs = hfdea_table_column(&t, "settled");
  CHECK(cm == t.n_columns - 2 && cs == t.n_columns - 1); /* the new columns come last */
  s.rows = t.n_rows;
  for (int i = 0; cm >= 0 && cs >= 0 && i < t.n_rows; i++) {
    const double m = t.data[i * t.n_columns + cm], flag = t.data[i * t.n_columns + cs];
    CHECK(flag == (m <= HFDEA_SETTLE_THRESHOLD ? 1.0 : 0.0));
    s.unsettled += flag == 0.0;
    s.worst = fmax(s.worst, m);
    if (i < 16) s.measure[i] = m;
  }
  const int ca = hfdea_table_column(&t, "axial_strain");
  if (ca >= 0 && t.n_rows > 0) s.last_axial = t.data[(t.n_rows - 1) * t.n_columns + ca];
  hfdea_table_free(&t);
  return s;
}

static int summary_unsettled(const char *out) {
  char path[2200];
  snprintf(path, sizeof path, "%s/summary.json", out);
  char *js = spawn_slurp(path);
  const char *at = js ? strstr(js, "\"unsettled_dwells\": ") : NULL;
  const int n = at ? atoi(at + strlen("\"unsettled_dwells\": ")) : -1;
  free(js);
  return n;
}

static void test_runs(void) {
  char out[2100];
  spawn_result r;
  /* 0, 500, ..., 2000 V in 20 ms dwells, 0.002 N s/m: the mass swings */
  const char *fast[] = {"protocol.step=500 V", "protocol.dwell=20 ms", "load.mass_damping=0.002 N s/m",
                        "output.history_interval=1 ms"};
  CHECK(run(study_dir, "transient-base.yaml", "short", fast, 4, out, sizeof out, &r) == 0);
  const settled_rows a = read_settled(out);
  printf("20 ms dwells: %d rows, %d not settled, worst %.3g; stderr: %s", a.rows, a.unsettled,
         a.worst, r.err);
  CHECK(a.rows == 5 && a.unsettled == 4); /* all but the first, 0 V level */
  CHECK(a.measure[0] <= HFDEA_SETTLE_THRESHOLD && a.worst > 10.0 * HFDEA_SETTLE_THRESHOLD);
  CHECK(strstr(r.err, "warning: 4 of 5 dwells ended before the response settled") != NULL);
  CHECK(strchr(r.err, '\n') == strrchr(r.err, '\n')); /* one line */
  CHECK(summary_unsettled(out) == 4);
  spawn_free(&r);
  /* the same with a history row every 10 ms: the same verdicts and measures */
  fast[3] = "output.history_interval=10 ms";
  CHECK(run(study_dir, "transient-base.yaml", "short-coarse", fast, 4, out, sizeof out, &r) == 0);
  spawn_free(&r);
  const settled_rows b = read_settled(out);
  CHECK(b.rows == a.rows && b.unsettled == a.unsettled);
  for (int i = 1; i < a.rows && i < 16; i++) CHECK_REL(b.measure[i], a.measure[i], 1e-3, 0.0);

  /* 2 s dwells with the scenario's drag (the mass settles in ~0.1 s) */
  const char *slow[] = {"protocol.step=500 V", "protocol.dwell=2 s", "output.history_interval=10 ms"};
  CHECK(run(study_dir, "transient-base.yaml", "long", slow, 3, out, sizeof out, &r) == 0);
  const settled_rows c = read_settled(out);
  printf("2 s dwells: %d rows, %d not settled, worst %.3g\n", c.rows, c.unsettled, c.worst);
  CHECK(c.rows == 5 && c.unsettled == 0 && strstr(r.err, "warning") == NULL);
  spawn_free(&r);

  /* the main job's elastic twin (no viscoelastic branches): the weight and
   * the wall settle well inside the 5 s dwells */
  const char *elastic[] = {"--drop-unused", "output.plots=false", "material.viscoelastic=[]",
                           "model=long-fiber"};
  CHECK(run(scenarios_dir, "fiber1-staircase.yaml", "main-elastic", elastic, 4, out, sizeof out,
            &r) == 0);
  if (r.exit_code) fprintf(stderr, "%s", r.err);
  const settled_rows e = read_settled(out);
  printf("main job, elastic: %d rows, %d not settled, worst %.3g\n", e.rows, e.unsettled,
         e.worst);
  CHECK(e.rows == 9 && e.unsettled == 0 && strstr(r.err, "warning") == NULL);
  CHECK(summary_unsettled(out) == 0);
  spawn_free(&r);

  /* the main job as shipped: its slow branch (a twentieth of the modulus
   * relaxing over ~10 s) still creeps at the end of every dwell but the
   * first.  Flagged -- and rightly: the end-of-dwell strain at 2 kV is below
   * the static equilibrium of the same fiber (the branches relaxed).  Under
   * the sanitizers the long-fiber twin (minutes for the axisymmetric wall). */
  const char *shipped[] = {"--drop-unused", "output.plots=false", "output.fields=none",
                           "model=long-fiber"};
#ifdef HFDEA_TEST_SANITIZE
  const int n_shipped = 4;
#else
  const int n_shipped = 3;
#endif
  CHECK(run(scenarios_dir, "fiber1-staircase.yaml", "main-job", shipped, n_shipped, out,
            sizeof out, &r) == 0);
  const settled_rows m = read_settled(out);
  CHECK(strstr(r.err, "warning: 8 of 9 dwells ended before the response settled") != NULL);
  CHECK(summary_unsettled(out) == 8);
  spawn_free(&r);
  const char *statics[] = {"study=static", "--drop-unused", "output.plots=false",
                           "output.fields=none", "model=long-fiber"};
  CHECK(run(scenarios_dir, "fiber1-staircase.yaml", "main-static", statics, n_shipped + 1, out,
            sizeof out, &r) == 0);
  if (r.exit_code) fprintf(stderr, "%s", r.err);
  const settled_rows st = read_settled(out);
  spawn_free(&r);
  printf("main job: %d rows, %d not settled, worst %.3g; axial strain at 2 kV %.6g against "
         "the static %.6g\n", m.rows, m.unsettled, m.worst, m.last_axial, st.last_axial);
  CHECK(m.rows == 9 && m.unsettled == 8 && m.measure[0] <= HFDEA_SETTLE_THRESHOLD);
  CHECK(st.rows == 9 && st.unsettled == 0); /* static levels: settled by construction */
  CHECK(m.last_axial < BELOW_STATIC * st.last_axial);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  hfdea = argv[1];
  study_dir = argv[2];
  scenarios_dir = argv[3];
  snprintf(dir, sizeof dir, "settle");
  CHECK(hfdea_output_mkdir(dir) == 0);
  test_closed_form();
  test_runs();
  CHECK_DONE();
}
