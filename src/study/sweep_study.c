/* Sweep study: the inner study (static or transient) at every value of one
 * numeric key, optionally holding another key fixed (the paper's inner
 * diameter study holds geometry.wall_thickness).  Each run writes its full
 * outputs into <dir>/sweep-NNN/; sweep.csv gathers the swept value and the
 * steady columns of every level of every run. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/output.h"
#include "output/plot.h"
#include "study/study_impl.h"

enum { SWEEP_MAX_COLUMNS = 64 };

/* Append the rows of one run's steady.csv to sweep.csv, with the value first. */
static int gather_rows(hfdea_csv **csv, const char *sweep_path, const char *run_dir,
                       const char *parameter, double value, hfdea_table *last) {
  char path[HFDEA_PATH_LEN + 32];
  HFDEA_CALL(hfdea_output_path(path, sizeof path, run_dir, "steady.csv"));
  hfdea_table t;
  HFDEA_CALL(hfdea_table_read(path, &t));
  if (t.n_columns + 1 > SWEEP_MAX_COLUMNS) {
    hfdea_table_free(&t);
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "steady.csv has %d columns", t.n_columns);
  }
  int rc = HFDEA_OK;
  if (!*csv) {
    const char *names[SWEEP_MAX_COLUMNS];
    names[0] = parameter;
    for (int c = 0; c < t.n_columns; c++) names[c + 1] = t.names[c];
    rc = hfdea_csv_open(sweep_path, names, t.n_columns + 1, csv);
  }
  double row[SWEEP_MAX_COLUMNS];
  for (int r = 0; r < t.n_rows && rc == HFDEA_OK; r++) {
    row[0] = value;
    memcpy(row + 1, t.data + (size_t)r * t.n_columns, sizeof(double) * (size_t)t.n_columns);
    rc = hfdea_csv_row(*csv, row);
  }
  hfdea_table_free(last);
  *last = t;
  return rc;
}

int hfdea_study_sweep(const hfdea_scenario *s, const char *dir, const hfdea_run_options *opt) {
  const int n = s->sweep.n_values;
  hfdea_scenario *run = malloc(sizeof *run);
  double(*top)[4] = calloc((size_t)n, sizeof *top);
  double *x = calloc((size_t)n, sizeof(double));
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  if (!run || !top || !x || !diag) {
    free(run);
    free(top);
    free(x);
    hfdea_diagnostics_free(&diag);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "sweep");
  }
  char sweep_path[HFDEA_PATH_LEN + 32], run_dir[HFDEA_PATH_LEN + 32];
  hfdea_csv *csv = NULL;
  hfdea_table last = {0};
  int rc = hfdea_output_path(sweep_path, sizeof sweep_path, dir, "sweep.csv"), done = 0;
  for (int i = 0; i < n && rc == HFDEA_OK; i++) {
    *run = *s;
    rc = hfdea_scenario_set_number(run, s->sweep.parameter, s->sweep.values[i], s->sweep.hold,
                                   diag);
    if (rc != HFDEA_OK) {
      hfdea_error_clear();
      rc = hfdea_error_push(HFDEA_ERR_INPUT, __FILE__, __LINE__, __func__,
                            "sweep value %d (%s = %g): %s", i + 1, s->sweep.parameter,
                            s->sweep.values[i],
                            hfdea_diagnostics_count(diag) ? hfdea_diagnostics_message(diag, 0)
                                                          : "invalid");
      break;
    }
    run->study = s->sweep.inner_study;
    run->has_sweep = 0;
    snprintf(run_dir, sizeof run_dir, "%s/sweep-%03d", dir, i + 1);
    rc = hfdea_output_mkdir(run_dir);
    if (rc == HFDEA_OK) {
      if (opt && !opt->quiet)
        fprintf(stderr, "sweep %d/%d: %s = %.6g\n", i + 1, n, s->sweep.parameter,
                s->sweep.values[i]);
      rc = run->study == HFDEA_STUDY_STATIC ? hfdea_study_static(run, run_dir, opt)
                                            : hfdea_study_transient(run, run_dir, opt);
    }
    /* keep what converged, also from a run that stopped on an event */
    int grc = gather_rows(&csv, sweep_path, run_dir, s->sweep.parameter, s->sweep.values[i],
                          &last);
    if (grc == HFDEA_OK && last.n_rows > 0) {
      const double *r = last.data + (size_t)(last.n_rows - 1) * last.n_columns;
      for (int k = 0; k < 4; k++) top[done][k] = r[1 + k];
      x[done++] = s->sweep.values[i];
    }
    if (rc == HFDEA_OK) rc = grc;
  }
  int crc = hfdea_csv_close(&csv);
  if (rc == HFDEA_OK) rc = crc;
  if (s->output.plots && done > 1) hfdea_study_plot_warn(hfdea_study_plot_sweep(s, dir));
  hfdea_table_free(&last);
  hfdea_diagnostics_free(&diag);
  free(run);
  free(top);
  free(x);
  return rc;
}
