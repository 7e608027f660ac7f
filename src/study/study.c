/* Study dispatch: checks the inputs (inputs.c), opens the output directory
 * as the run's (output/rundir.h: the previous run's files go, a foreign
 * directory is refused), runs the study the scenario names and prints the
 * end-of-run summary (study_io/console.h). */
#include "hfdea/study.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/output.h"
#include "output/rundir.h"
#include "study_io/console.h"
#include "study/distribute.h"
#include "study/study_impl.h"

#ifndef HFDEA_VERSION_STRING
#define HFDEA_VERSION_STRING "unknown"
#endif

const char *hfdea_version(void) { return HFDEA_VERSION_STRING; }

int hfdea_study_in(const hfdea_scenario *s, hfdea_rundir *rd, const char *where,
                   hfdea_console *con, const hfdea_run_options *opt) {
  hfdea_console_line(con, "hfdea %s: %s, %s study, %s model -> %s", hfdea_version(), s->name,
                     hfdea_study_name(s->study), hfdea_model_name(s->model), where);
  int rc = HFDEA_OK;
  switch (s->study) {
    case HFDEA_STUDY_STATIC: rc = hfdea_study_static(s, rd, con, opt); break;
    case HFDEA_STUDY_TRANSIENT: rc = hfdea_study_transient(s, rd, con, opt); break;
    case HFDEA_STUDY_SWEEP: rc = hfdea_study_sweep(s, rd, con, opt); break;
    case HFDEA_STUDY_FREQUENCY_RESPONSE: rc = hfdea_study_frequency(s, rd, con, opt); break;
    case HFDEA_STUDY_CALIBRATE: rc = hfdea_study_calibrate(s, rd, con, opt); break;
    case HFDEA_STUDY_OPTIMIZE: rc = hfdea_study_optimize(s, rd, con, opt); break;
  }
  const int frc = hfdea_rundir_finish(rd, hfdea_status_exit_code(rc));
  if (rc == HFDEA_OK) rc = frc;
  hfdea_console_summary(con, s, where, rc);
  return rc;
}

/* The study in its run directory, after every input check.  rank0: this
 * process writes and prints (the others of a distributed study compute). */
static int run_in(const hfdea_scenario *s, const char *dir, const hfdea_run_options *opt,
                  int rank0) {
  const hfdea_rundir_mode mode = opt->resume  ? HFDEA_RUNDIR_RESUME
                                 : opt->force ? HFDEA_RUNDIR_FORCE
                                              : HFDEA_RUNDIR_NEW;
  const hfdea_rundir_info info = {hfdea_version(), s->name, hfdea_study_name(s->study)};
  hfdea_rundir *rd = NULL;
  int rc = hfdea_rundir_open(dir, mode, &info, rank0, &rd);
  /* every rank learns whether rank 0 could take the directory, and none
   * writes a sweep point into it before rank 0 has cleaned it */
  const int shared = hfdea_distribute_share_status(rc);
  if (rc == HFDEA_OK && shared != HFDEA_OK) {
    rc = HFDEA_RECORD(shared,
                          "rank 0 could not use the output directory %s (its message says why)",
                          dir);
  }
  if (rc != HFDEA_OK) {
    hfdea_rundir_free(&rd);
    return rc;
  }
  hfdea_console con;
  hfdea_console_init(&con, opt, rank0);
  rc = hfdea_study_in(s, rd, dir, &con, opt);
  hfdea_rundir_free(&rd);
  if (rc != HFDEA_OK) return rc; /* the trace says what happened */
  return HFDEA_OK;
}

int hfdea_study_inputs_ok(const hfdea_scenario *s, hfdea_diagnostics *diag) {
  hfdea_diagnostics *own = diag ? NULL : hfdea_diagnostics_create();
  if (!diag && !own) HFDEA_ERROR(HFDEA_ERR_MEMORY, "diagnostics");
  hfdea_diagnostics *d = diag ? diag : own;
  const int before = hfdea_diagnostics_count(d);
  const int rc = hfdea_study_check_inputs(s, d);
  if (rc != HFDEA_OK) {
    const int n = hfdea_diagnostics_count(d) - before;
    HFDEA_RECORD(rc, "%s%s", n > 0 ? hfdea_diagnostics_message(d, before) : "bad input",
                 n > 1 ? " (and more: see hfdea validate)" : ""); /* exit2: sink (the checks) */
  }
  hfdea_diagnostics_free(&own);
  return rc;
}

int hfdea_study_run(const hfdea_scenario *s, const hfdea_run_options *opt) {
  static const hfdea_run_options defaults = {0};
  if (!opt) opt = &defaults;
  const char *dir = opt->output_directory ? opt->output_directory : s->output.directory;
  /* every input error before anything is written (what validate checks) */
  HFDEA_CALL(hfdea_study_inputs_ok(s, NULL));
  if (opt->resume && s->study != HFDEA_STUDY_TRANSIENT &&
      s->study != HFDEA_STUDY_SWEEP) /* exit2: resume-study */
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "--resume continues a transient study from its "
                "checkpoint or a sweep with its points not yet done (found study %s; "
                "expected study transient or sweep)", hfdea_study_name(s->study));
  /* under mpirun a sweep and a frequency response share their points; other
   * studies run on rank 0 */
  const int rank0 = hfdea_distribute_rank() == 0;
  if (s->study != HFDEA_STUDY_SWEEP && s->study != HFDEA_STUDY_FREQUENCY_RESPONSE && !rank0)
    return HFDEA_OK;
  if (!strcmp(dir, s->output.directory)) return run_in(s, dir, opt, rank0);
  /* `-o DIR`: the scenario summary.json records is the one run, in DIR
   * (review F13: it named the file's output.directory) */
  hfdea_scenario *in_dir = malloc(sizeof *in_dir);
  if (!in_dir) HFDEA_ERROR(HFDEA_ERR_MEMORY, "the scenario");
  *in_dir = *s; /* shares the lists: only the directory differs */
  snprintf(in_dir->output.directory, sizeof in_dir->output.directory, "%s", dir);
  const int rc = run_in(in_dir, dir, opt, rank0);
  free(in_dir);
  return rc;
}
