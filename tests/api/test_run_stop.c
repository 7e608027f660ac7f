/* Runs of hfdea_run (include/hfdea/run.h) that stop early, and runs on
 * several threads:
 *   - a static run past the pull-in returns HFDEA_ERR_PHYSICS with its
 *     event and a result holding every level reached;
 *   - a progress callback that asks to stop ends a long transient at the
 *     next output time after the request (its history ends there), with a
 *     "cancelled" event; a cancel flag set before the run stops it at the
 *     first check; a cancelled static run keeps the levels done, a cancelled
 *     sweep the rows of its points so far (the points not run cancelled), a
 *     sweep in worker processes stops with its busy workers killed; with an
 *     output directory the cancelled run's files are complete and equal to
 *     what it kept, and its manifest records exit 3;
 *   - two runs on two threads give the tables of the same runs made one
 *     after the other, bit for bit. */
#include <pthread.h>
#include <signal.h>
#include <time.h>

#include "api/api_common.h"
#include "workdir.h"

static const char *scenarios_; /* tests/api/scenarios */

/* Fraction of the long transient after which the callback asks to stop. */
#define STOP_FRACTION 0.004

static void pull_in(void) {
  hfdea_scenario *s = api_load(scenarios_, "pullin.yaml", NULL, 0);
  hfdea_result *r = NULL;
  const hfdea_run_options memory = {.quiet = 1};
  const int rc = s ? hfdea_run(s, &memory, &r, NULL) : HFDEA_OK;
  CHECKF(rc == HFDEA_ERR_PHYSICS && r, "rc %d", rc);
  if (r) {
    CHECK(hfdea_result_status(r) == HFDEA_ERR_PHYSICS);
    CHECK(strstr(hfdea_result_message(r), "pull-in"));
    CHECK(hfdea_result_event_count(r) == 1 &&
          !strcmp(hfdea_result_event_type(r, 0), "electromechanical_instability") &&
          strstr(hfdea_result_event_message(r, 0), "no static equilibrium beyond"));
    const hfdea_result_table *t = hfdea_result_table_find(r, "steady");
    /* 0 .. 5 kV converge, 6 kV is beyond the long tube's 5211 V peak */
    CHECKF(t && hfdea_result_table_rows(t) == 6, "%ld levels", t ? hfdea_result_table_rows(t) : -1);
    if (t && hfdea_result_table_rows(t) == 6)
      CHECK(hfdea_result_table_data(t)[5 * hfdea_result_table_columns(t)] == 5000.0);
    const char *sum = hfdea_result_summary_json(r);
    CHECK(sum && strstr(sum, "\"exit_status\": 3") &&
          strstr(sum, "\"type\": \"electromechanical_instability\""));
  }
  hfdea_error_clear();
  hfdea_result_free(&r);
  hfdea_scenario_free(&s);
}

/* A progress callback that asks to stop past a fraction. */
typedef struct stopper {
  double at;        /* stop once the fraction reaches this                 */
  double requested; /* the fraction when it asked (NaN: it did not)        */
  int calls;
} stopper;

static int stop_at(void *ctx, double fraction, const char *what) {
  stopper *p = ctx;
  p->calls++;
  if (!what || fraction < p->at) return 0;
  if (isnan(p->requested)) p->requested = fraction;
  return 1;
}

/* The last time of a result's history (NaN without rows). */
static double last_time(const hfdea_result *r, long *rows) {
  const hfdea_result_table *h = hfdea_result_table_find(r, "history");
  *rows = h ? hfdea_result_table_rows(h) : 0;
  if (!h || *rows == 0) return NAN;
  return hfdea_result_table_data(h)[(*rows - 1) * hfdea_result_table_columns(h)];
}

static void cancel_transient(const char *dir) {
  hfdea_scenario *s = api_load(scenarios_, "long-transient.yaml", NULL, 0);
  if (!s) return;
  /* 17 levels (0 .. 2 kV), each a rise and a dwell (study/source.c) */
  const int levels = (int)floor(s->protocol.max / s->protocol.step + 0.5) + 1;
  const double t_end = levels * s->protocol.dwell + (levels - 1) * s->protocol.rise_time;
  const double dt = s->output.history_interval;
  stopper p = {STOP_FRACTION, NAN, 0};
  const hfdea_run_options opt = {.output_directory = dir, .quiet = 1, .progress_fn = stop_at,
                                 .progress_ctx = &p};
  hfdea_result *r = NULL;
  const int rc = hfdea_run(s, &opt, &r, NULL);
  CHECKF(rc == HFDEA_ERR_CANCELLED && r, "rc %d: %s", rc, hfdea_error_message());
  if (r) {
    long rows = 0;
    const double t = last_time(r, &rows);
    /* the request is seen right after it is made, at most one output time on */
    CHECKF(rows > 1 && t <= p.requested * t_end + 1.01 * dt && t >= p.requested * t_end - dt,
           "stopped at t = %g s after the request at %g s (%ld rows)", t, p.requested * t_end,
           rows);
    CHECK(hfdea_result_event_count(r) == 1 && !strcmp(hfdea_result_event_type(r, 0), "cancelled"));
    CHECK(strstr(hfdea_result_message(r), "cancelled by the caller at t = "));
    const char *sum = hfdea_result_summary_json(r);
    CHECK(sum && strstr(sum, "\"type\": \"cancelled\"") && strstr(sum, "\"exit_status\": 3"));
    if (dir) { /* what was written is whole and is what was kept */
      api_compare_table(r, "history", dir, NULL, NULL);
      char *manifest = api_read_file(dir, ".hfdea-manifest");
      CHECK(manifest && strstr(manifest, " exit 3\n"));
      free(manifest);
    }
  }
  hfdea_error_clear();
  hfdea_result_free(&r);
  /* a flag set before the run: it stops at the first check */
  volatile sig_atomic_t flag = 1;
  const hfdea_run_options flagged = {.quiet = 1, .cancel = &flag};
  CHECK(hfdea_run(s, &flagged, &r, NULL) == HFDEA_ERR_CANCELLED && r);
  long rows = 0;
  if (r) CHECKF(last_time(r, &rows) <= dt * 1.01 && rows <= 2, "%ld rows", rows);
  hfdea_error_clear();
  hfdea_result_free(&r);
  hfdea_scenario_free(&s);
}

static void cancel_static(void) {
  hfdea_scenario *s = api_load(scenarios_, "static.yaml", NULL, 0);
  stopper p = {0.0, NAN, 0};
  const hfdea_run_options opt = {.quiet = 1, .progress_fn = stop_at, .progress_ctx = &p};
  hfdea_result *r = NULL;
  CHECK(s && hfdea_run(s, &opt, &r, NULL) == HFDEA_ERR_CANCELLED && r);
  if (r) {
    const hfdea_result_table *t = hfdea_result_table_find(r, "steady");
    CHECKF(t && hfdea_result_table_rows(t) == 1, "%ld levels kept",
           t ? hfdea_result_table_rows(t) : -1);
    CHECK(hfdea_result_event_count(r) == 1 && !strcmp(hfdea_result_event_type(r, 0), "cancelled"));
  }
  hfdea_error_clear();
  hfdea_result_free(&r);
  hfdea_scenario_free(&s);
}

/* A sweep stops after the point during which it was asked to: the rows of
 * that point, the points not run cancelled in points.csv. */
static void cancel_sweep(void) {
  hfdea_scenario *s = api_load(scenarios_, "sweep.yaml", NULL, 0);
  stopper p = {0.0, NAN, 0};
  const hfdea_run_options opt = {.quiet = 1, .progress_fn = stop_at, .progress_ctx = &p};
  hfdea_result *r = NULL;
  CHECK(s && hfdea_run(s, &opt, &r, NULL) == HFDEA_ERR_CANCELLED && r);
  if (r) {
    /* the first point's 3 levels (0, 1, 2 kV), then the stop */
    const hfdea_result_table *t = hfdea_result_table_find(r, "sweep");
    CHECKF(t && hfdea_result_table_rows(t) == 3, "%ld sweep rows",
           t ? hfdea_result_table_rows(t) : -1);
    const hfdea_result_table *pts = hfdea_result_table_find(r, "points");
    const int cs = pts ? hfdea_result_table_column_index(pts, "status") : -1;
    CHECK(pts && hfdea_result_table_rows(pts) == 3 && cs >= 0);
    if (pts && cs >= 0 && hfdea_result_table_rows(pts) == 3)
      CHECK(!strcmp(hfdea_result_table_text(pts, cs, 0), "ok") &&
            !strcmp(hfdea_result_table_text(pts, cs, 1), "failed") &&
            !strcmp(hfdea_result_table_text(pts, cs, 2), "failed"));
    CHECK(hfdea_result_run_count(r) == 1);
    CHECK(hfdea_result_event_count(r) == 1 && !strcmp(hfdea_result_event_type(r, 0), "cancelled"));
    const char *sum = hfdea_result_summary_json(r);
    CHECK(sum && strstr(sum, "\"exit_status\": 3") && strstr(sum, "not finished: the run was "
                                                                   "cancelled"));
  }
  hfdea_error_clear();
  hfdea_result_free(&r);
  hfdea_scenario_free(&s);
}

/* Set the flag after a moment (while the workers run). */
static void *set_flag_later(void *flag) {
  const struct timespec moment = {0, 300000000}; /* 0.3 s */
  nanosleep(&moment, NULL);
  *(volatile sig_atomic_t *)flag = 1;
  return NULL;
}

/* A sweep in two worker processes whose points take minutes: the flag set
 * from another thread stops it (the busy workers killed), both points
 * cancelled, no levels. */
static void cancel_pool(void) {
  hfdea_scenario *s = api_load(scenarios_, "long-sweep.yaml", NULL, 0);
  volatile sig_atomic_t flag = 0;
  const hfdea_run_options opt = {.quiet = 1, .jobs = 2, .cancel = &flag};
  pthread_t th;
  CHECK(pthread_create(&th, NULL, set_flag_later, (void *)&flag) == 0);
  hfdea_result *r = NULL;
  const int rc = s ? hfdea_run(s, &opt, &r, NULL) : HFDEA_ERR_INPUT;
  CHECK(pthread_join(th, NULL) == 0);
  CHECKF(rc == HFDEA_ERR_CANCELLED && r, "rc %d: %s", rc, hfdea_error_message());
  if (r) {
    const hfdea_result_table *pts = hfdea_result_table_find(r, "points");
    const int cs = pts ? hfdea_result_table_column_index(pts, "status") : -1;
    CHECK(pts && hfdea_result_table_rows(pts) == 2 && cs >= 0);
    for (long i = 0; pts && cs >= 0 && i < hfdea_result_table_rows(pts); i++)
      CHECK(!strcmp(hfdea_result_table_text(pts, cs, i), "failed"));
    CHECK(hfdea_result_table_find(r, "sweep") == NULL); /* not one level */
    const char *sum = hfdea_result_summary_json(r);
    CHECK(sum && strstr(sum, "\"exit_status\": 3") && strstr(sum, "point 2: not finished"));
  }
  hfdea_error_clear();
  hfdea_result_free(&r);
  hfdea_scenario_free(&s);
}

/* ---- threads --------------------------------------------------------------- */

typedef struct job {
  const char *file;
  hfdea_result *r;
  int rc;
} job;

static void *run_job(void *ctx) {
  job *j = ctx;
  hfdea_scenario *s = api_load(scenarios_, j->file, NULL, 0);
  const hfdea_run_options memory = {.quiet = 1};
  j->rc = s ? hfdea_run(s, &memory, &j->r, NULL) : HFDEA_ERR_INPUT;
  hfdea_scenario_free(&s);
  return NULL;
}

/* 1 if every table of a and b is the same, bit for bit. */
static int same_tables(const hfdea_result *a, const hfdea_result *b) {
  if (hfdea_result_table_count(a) != hfdea_result_table_count(b)) return 0;
  for (int i = 0; i < hfdea_result_table_count(a); i++) {
    const hfdea_result_table *x = hfdea_result_table_at(a, i), *y = hfdea_result_table_at(b, i);
    const long n = hfdea_result_table_rows(x) * hfdea_result_table_columns(x);
    if (hfdea_result_table_rows(y) * hfdea_result_table_columns(y) != n) return 0;
    for (long k = 0; k < n; k++)
      if (!api_same_double(hfdea_result_table_data(x)[k], hfdea_result_table_data(y)[k]))
        return 0;
  }
  return 1;
}

static void threads(void) {
  job serial[2] = {{"transient.yaml", NULL, 0}, {"frequency.yaml", NULL, 0}};
  job parallel[2] = {{"transient.yaml", NULL, 0}, {"frequency.yaml", NULL, 0}};
  for (int i = 0; i < 2; i++) run_job(&serial[i]);
  pthread_t th[2];
  for (int i = 0; i < 2; i++) CHECK(pthread_create(&th[i], NULL, run_job, &parallel[i]) == 0);
  for (int i = 0; i < 2; i++) CHECK(pthread_join(th[i], NULL) == 0);
  for (int i = 0; i < 2; i++) {
    CHECKF(serial[i].rc == HFDEA_OK && parallel[i].rc == HFDEA_OK, "%s: %d / %d",
           serial[i].file, serial[i].rc, parallel[i].rc);
    CHECKF(serial[i].r && parallel[i].r && same_tables(serial[i].r, parallel[i].r),
           "%s: the threaded run's tables differ from the serial run's", serial[i].file);
    hfdea_result_free(&serial[i].r);
    hfdea_result_free(&parallel[i].r);
  }
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 2) {
    fprintf(stderr, "usage: test_run_stop WORK_DIR SCENARIOS_DIR\n");
    return TEST_USAGE_EXIT;
  }
  scenarios_ = argv[1];
  pull_in();
  cancel_transient(NULL);
  cancel_transient("cancelled");
  cancel_static();
  cancel_sweep();
  cancel_pool();
  threads();
  CHECK_DONE();
}
