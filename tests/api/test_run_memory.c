/* The in-memory results of hfdea_run (include/hfdea/run.h) against the
 * files of the same run written by hfdea_study_run (the CLI's code path):
 *   - static, transient, sweep, frequency-response, calibrate and optimize
 *     runs: every table equal to its CSV file, double for double and with
 *     its units, the summary equal but for its wall-clock seconds, the
 *     sweep's points kept with their own tables (serial), the same tables
 *     from two worker processes;
 *   - with an output directory the kept summary is the file's bytes and the
 *     tables equal the files; without one nothing at all is written;
 *   - the resolved scenario loads back; bad input returns no result and its
 *     diagnostics, written nowhere.
 * Stopping runs (pull-in, cancel) and threads: test_run_stop.c. */
#include <dirent.h>
#include <unistd.h>

#include "api/api_common.h"
#include "workdir.h"

static const char *scenarios_; /* tests/api/scenarios */

/* Entries of directory `dir` besides . and .. (-1 if it cannot be read). */
static int entries(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return -1;
  int n = 0;
  for (struct dirent *e; (e = readdir(d));) n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
  closedir(d);
  return n;
}

/* The summaries a and b agree line by line, but for the wall-clock lines
 * (their keys name "seconds": wall_seconds, point_seconds_max) and the
 * directory the run was written to (summary.json records -o; a run in
 * memory its scenario's own). */
static void check_same_summary(const char *a, const char *b, const char *what) {
  CHECKF(a && b, "%s: a summary is missing", what);
  if (!a || !b) return;
  int lines = 0, differ = 0;
  while (*a && *b) {
    const char *ea = strchr(a, '\n'), *eb = strchr(b, '\n');
    const size_t na = ea ? (size_t)(ea - a) : strlen(a), nb = eb ? (size_t)(eb - b) : strlen(b);
    const int same = na == nb && !memcmp(a, b, na);
    const char *sec = strstr(a, "seconds"), *colon = strchr(a, ':');
    const char *dir = strstr(a, "\"directory\": ");
    const int timing = (sec && colon && sec < colon && colon < a + na) || (dir && dir < a + na);
    if (!same && !timing) {
      differ++;
      fprintf(stderr, "%s: summary line %d differs:\n  %.*s\n  %.*s\n", what, lines + 1,
              (int)na, a, (int)nb, b);
    }
    lines++;
    a += na + (ea != NULL);
    b += nb + (eb != NULL);
  }
  CHECKF(differ == 0 && !*a && !*b, "%s: %d of %d summary lines differ", what, differ, lines);
}

/* The sub-runs a result keeps: a sweep's every point, a calibration's
 * evaluation folder (its last run, the fitted one). */
static void check_sub_runs(const hfdea_result *r, const hfdea_scenario *s, const char *name) {
  if (r && s->study == HFDEA_STUDY_SWEEP)
    CHECKF(hfdea_result_run_count(r) == hfdea_sweep_point_count(s), "%s: %d of %d points kept",
           name, hfdea_result_run_count(r), hfdea_sweep_point_count(s));
  if (r && s->study == HFDEA_STUDY_CALIBRATE)
    CHECKF(hfdea_result_run_count(r) == 1 && !strcmp(hfdea_result_run_name(r, 0), "data-1") &&
               hfdea_result_table_find(hfdea_result_run(r, 0), "steady"),
           "%s: the evaluation's folder is not kept", name);
}

/* Run `name` both ways and compare.  tables: the table names the run makes;
 * key_unit: the unit of a sweep table's key columns (else NULL); units: the
 * columns' units of a table whose names do not say them (else NULL). */
static void compare_run(const char *name, const char *const *tables, int n_tables,
                        const char *key_unit, const char *const *units) {
  char file[256], cli[256], kept[256];
  snprintf(file, sizeof file, "%s.yaml", name);
  snprintf(cli, sizeof cli, "cli-%s", name);
  snprintf(kept, sizeof kept, "kept-%s", name);
  hfdea_scenario *s = api_load(scenarios_, file, NULL, 0);
  CHECK(s != NULL);
  if (!s) return;
  /* one process each (the summary of a sweep names its jobs) */
  const hfdea_run_options files = {.output_directory = cli, .quiet = 1, .jobs = 1};
  const int rc_cli = hfdea_study_run(s, &files);
  CHECKF(rc_cli == HFDEA_OK, "%s: hfdea_study_run: %s", name, hfdea_error_message());
  /* without an output directory, from an empty folder: nothing is written */
  CHECK(hfdea_output_mkdir("empty") == HFDEA_OK && chdir("empty") == 0);
  hfdea_result *r = NULL;
  const hfdea_run_options memory = {.quiet = 1};
  const int rc = hfdea_run(s, &memory, &r, NULL);
  CHECK(chdir("..") == 0);
  CHECKF(rc == rc_cli && r, "%s: hfdea_run returned %d (%s)", name, rc, hfdea_error_message());
  CHECKF(entries("empty") == 0, "%s: a run without a directory wrote %d entries", name,
         entries("empty"));
  if (!r) {
    hfdea_scenario_free(&s);
    return;
  }
  CHECK(hfdea_result_status(r) == rc && !strcmp(hfdea_result_message(r), ""));
  check_sub_runs(r, s, name);
  CHECK(hfdea_result_event_count(r) == 0);
  CHECKF(hfdea_result_table_count(r) == n_tables, "%s: %d tables", name,
         hfdea_result_table_count(r));
  for (int i = 0; i < n_tables; i++)
    CHECKF(api_compare_table(r, tables[i], cli, key_unit, units) > 0, "%s: %s is empty", name,
           tables[i]);
  char *file_summary = api_read_file(cli, "summary.json");
  if (file_summary || hfdea_result_summary_json(r))
    check_same_summary(hfdea_result_summary_json(r), file_summary, name);
  free(file_summary);
  /* the resolved scenario reads back */
  const char *yaml = hfdea_result_scenario_yaml(r);
  hfdea_scenario *back = NULL;
  CHECK(yaml && hfdea_scenario_load_string(yaml, strlen(yaml), "back.yaml", NULL, 0, &back,
                                           NULL) == HFDEA_OK);
  CHECK(back && !strcmp(back->name, s->name) && back->study == s->study);
  hfdea_scenario_free(&back);
  hfdea_result_free(&r);
  CHECK(r == NULL);
  /* with a directory: the same files, and the kept summary is the file's text */
  const hfdea_run_options both = {.output_directory = kept, .quiet = 1};
  CHECK(hfdea_run(s, &both, &r, NULL) == rc_cli && r);
  for (int i = 0; r && i < n_tables; i++)
    api_compare_table(r, tables[i], kept, key_unit, units);
  check_sub_runs(r, s, name); /* kept with files too (a view of the directory) */
  char *kept_summary = api_read_file(kept, "summary.json");
  CHECKF(r && (kept_summary == NULL) == (hfdea_result_summary_json(r) == NULL) &&
             (!kept_summary || !strcmp(kept_summary, hfdea_result_summary_json(r))),
         "%s: the kept summary is not the file's text", name);
  free(kept_summary);
  char *manifest = api_read_file(kept, ".hfdea-manifest");
  CHECKF(manifest && strstr(manifest, "finished ") && strstr(manifest, " exit 0"),
         "%s: the kept run's manifest does not record its end", name);
  free(manifest);
  hfdea_result_free(&r);
  hfdea_scenario_free(&s);
}

/* A sweep keeps each point's own results: its steady table, its record
 * (point.csv) and summary; run in two worker processes the sweep's tables
 * are the same numbers and the points' own results are not kept. */
static void sweep_points(void) {
  hfdea_scenario *s = api_load(scenarios_, "sweep.yaml", NULL, 0);
  hfdea_result *r = NULL;
  const hfdea_run_options memory = {.quiet = 1};
  CHECK(s && hfdea_run(s, &memory, &r, NULL) == HFDEA_OK && r);
  if (!r) {
    hfdea_scenario_free(&s);
    return;
  }
  const hfdea_result_table *sweep = hfdea_result_table_find(r, "sweep.csv");
  CHECK(sweep && hfdea_result_table_find(r, "sweep") == sweep);
  CHECK(hfdea_result_summary_json(r) && strstr(hfdea_result_summary_json(r), "\"statuses\""));
  const int n_points = hfdea_sweep_point_count(s);
  CHECKF(hfdea_result_run_count(r) == n_points, "%d points kept", hfdea_result_run_count(r));
  long rows = 0;
  for (int i = 0; i < hfdea_result_run_count(r); i++) {
    const hfdea_result *p = hfdea_result_run(r, i);
    char want[32];
    snprintf(want, sizeof want, "sweep-%03d", i + 1);
    CHECKF(!strcmp(hfdea_result_run_name(r, i), want), "point %d is %s", i,
           hfdea_result_run_name(r, i));
    const hfdea_result_table *st = hfdea_result_table_find(p, "steady");
    CHECK(st && hfdea_result_summary_json(p) && strstr(hfdea_result_summary_json(p), "\"static\""));
    const hfdea_result_table *rec = hfdea_result_table_find(p, "point");
    CHECK(rec && hfdea_result_table_rows(rec) == 1 && hfdea_result_table_data(rec)[0] == 0.0);
    if (!st) continue;
    rows += hfdea_result_table_rows(st);
    /* the sweep's rows are the points' rows, the swept value first */
    const int nc = hfdea_result_table_columns(st), ns = hfdea_result_table_columns(sweep);
    CHECK(ns == nc + 1);
    for (long k = 0; k < hfdea_result_table_rows(st) && ns == nc + 1; k++) {
      const long row = i * hfdea_result_table_rows(st) + k;
      const double *a = hfdea_result_table_data(sweep) + row * ns;
      CHECK(api_same_double(a[0], hfdea_sweep_value(s, i, 0)));
      CHECK(memcmp(a + 1, hfdea_result_table_data(st) + k * nc, sizeof(double) * nc) == 0);
    }
  }
  CHECK(rows == hfdea_result_table_rows(sweep));
  /* two worker processes: the same tables, number for number */
  hfdea_result *pool = NULL;
  const hfdea_run_options jobs = {.quiet = 1, .jobs = 2};
  CHECK(hfdea_run(s, &jobs, &pool, NULL) == HFDEA_OK && pool);
  static const char *const names[] = {"points", "sweep"};
  for (int k = 0; pool && k < 2; k++) {
    const hfdea_result_table *a = hfdea_result_table_find(r, names[k]);
    const hfdea_result_table *b = hfdea_result_table_find(pool, names[k]);
    const long cells = a && b ? hfdea_result_table_rows(a) * hfdea_result_table_columns(a) : 0;
    CHECKF(a && b && hfdea_result_table_rows(a) == hfdea_result_table_rows(b) &&
               hfdea_result_table_columns(a) == hfdea_result_table_columns(b) && cells > 0,
           "%s: serial and jobs 2 differ in shape", names[k]);
    for (long c = 0; c < cells && b && hfdea_result_table_rows(a) == hfdea_result_table_rows(b);
         c++)
      CHECKF(api_same_double(hfdea_result_table_data(a)[c], hfdea_result_table_data(b)[c]),
             "%s: cell %ld differs with jobs 2", names[k], c);
  }
  CHECK(pool && hfdea_result_run_count(pool) == 0);
  hfdea_result_free(&pool);
  hfdea_result_free(&r);
  hfdea_scenario_free(&s);
}

/* Bad input: no result, the errors in diag, nothing written. */
static void bad_input(void) {
  /* a measured file with a bad cell: found by the input checks, not the loader */
  char cwd[1024], bad[1100];
  FILE *f = fopen("bad.csv", "w");
  CHECK(f && getcwd(cwd, sizeof cwd));
  if (!f) return;
  fputs("voltage_V,axial_strain\n0,abc\n", f);
  fclose(f);
  snprintf(bad, sizeof bad, "%s/bad.csv", cwd);
  const hfdea_override compare[] = {{"compare.file", bad}};
  hfdea_scenario *s = api_load(scenarios_, "static.yaml", compare, 1);
  CHECK(s != NULL);
  if (!s) return;
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  hfdea_result *r = (hfdea_result *)1;
  const hfdea_run_options opt = {.output_directory = "bad-input", .quiet = 1};
  const int rc = hfdea_run(s, &opt, &r, d);
  CHECKF(rc == HFDEA_ERR_INPUT && r == NULL, "rc %d", rc);
  CHECK(hfdea_diagnostics_count(d) >= 1 && strstr(hfdea_error_message(), "not a number"));
  CHECK(entries("bad-input") == -1);
  char file[512], key[128];
  int line = -1, column = -1;
  CHECK(hfdea_diagnostics_where(d, 0, file, sizeof file, &line, &column, key, sizeof key) ==
        HFDEA_OK);
  CHECKF(!strcmp(file, bad) && !strcmp(key, "column 'axial_strain'") && line == 2 && column == 3,
         "where: '%s' %d:%d '%s' of '%s'", file, line, column, key,
         hfdea_diagnostics_message(d, 0));
  hfdea_error_clear();
  hfdea_diagnostics_free(&d);
  const hfdea_run_options resume = {.resume = 1, .quiet = 1};
  CHECK(hfdea_run(s, &resume, &r, NULL) == HFDEA_ERR_UNSUPPORTED && r == NULL);
  hfdea_error_clear();
  hfdea_scenario_free(&s);
}

/* hfdea_diagnostics_where on the loader's own messages. */
static void diagnostics_where(void) {
  static const char text[] = "hfdea: 1\nname: where\ngeometry:\n  inner_radius: 142 um\n"
                             "  outer_radus: 235 um\n";
  const hfdea_override set[] = {{"material.relative_permitivity", "3"}};
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  hfdea_scenario *s = NULL;
  CHECK(hfdea_scenario_load_string(text, sizeof text - 1, "dir/where.yaml", set, 1, &s, d) ==
        HFDEA_ERR_INPUT);
  int found_key = 0, found_set = 0;
  for (int i = 0; i < hfdea_diagnostics_count(d); i++) {
    char file[512], key[128];
    int line, column;
    CHECK(hfdea_diagnostics_where(d, i, file, sizeof file, &line, &column, key, sizeof key) ==
          HFDEA_OK);
    if (!strcmp(key, "geometry.outer_radus"))
      found_key = !strcmp(file, "dir/where.yaml") && line == 5 && column == 3;
    if (!strcmp(key, "material.relative_permitivity")) found_set = file[0] == '\0' && line == 0;
  }
  for (int i = 0; !(found_key && found_set) && i < hfdea_diagnostics_count(d); i++)
    fprintf(stderr, "  %s\n", hfdea_diagnostics_message(d, i));
  CHECK(found_key && found_set);
  char file[8], key[8];
  int line, column;
  CHECK(hfdea_diagnostics_where(d, hfdea_diagnostics_count(d), file, sizeof file, &line, &column,
                                key, sizeof key) == HFDEA_ERR_INPUT);
  hfdea_error_clear();
  hfdea_diagnostics_free(&d);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 2) {
    fprintf(stderr, "usage: test_run_memory WORK_DIR SCENARIOS_DIR\n");
    return TEST_USAGE_EXIT;
  }
  scenarios_ = argv[1];
  static const char *const steady[] = {"steady"}, *const transient[] = {"history", "steady"},
                           *const sweep[] = {"points", "sweep"}, *const bode[] = {"bode"};
  /* residuals.csv: data, quantity (text), abscissa (V), the strains, the
   * residual (a strain: no sigma given); path.csv: evaluations, the
   * objective (a strain), the violation, the inner radius */
  static const char *const residuals[] = {"residuals"}, *const path[] = {"path"};
  static const char *const residual_units[] = {"1", "", "V", "1", "1", "1", "1", "1"};
  static const char *const path_units[] = {"1", "1", "1", "m"};
  compare_run("static", steady, 1, NULL, NULL);
  compare_run("transient", transient, 2, NULL, NULL);
  compare_run("sweep", sweep, 2, "m", NULL);
  compare_run("frequency", bode, 1, NULL, NULL);
  compare_run("calibrate", residuals, 1, NULL, residual_units);
  compare_run("optimize", path, 1, NULL, path_units);
  sweep_points();
  bad_input();
  diagnostics_where();
  CHECK_DONE();
}
