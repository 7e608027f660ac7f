/* hfdea_run (include/hfdea/run.h): the study of `hfdea run`, with its
 * results kept in memory.
 *
 * Why it is built this way: it is hfdea_study_run with one difference, the
 * run directory.  Without an output directory the run gets a directory
 * object that has no files (output/rundir.h: hfdea_rundir_open_memory);
 * with one, the directory `hfdea run -o DIR` would get, told to keep its
 * results too.  Everything else -- the input checks, the studies, the
 * console, the summary -- is the CLI's code (study/study.c:
 * study/study_run.h), so the two cannot drift apart:
 * the tests compare the kept tables with the CLI's files to the last digit.
 * The result takes the store the run directory kept (api/result.c). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api/result_impl.h"
#include "hfdea/run.h"
#include "hfdea/status.h"
#include "output/rundir.h"
#include "study/distribute.h"
#include "study/study_run.h"
#include "study_io/console.h"

/* How the console names a run without files. */
static const char NO_DIRECTORY[] = "(no output directory: results in memory)";

/* The run's directory: files in opt->output_directory (kept too), or none. */
static int open_rundir(const hfdea_scenario *s, const hfdea_run_options *opt,
                       hfdea_rundir **rd) {
  const hfdea_rundir_info info = {hfdea_version(), s->name, hfdea_study_name(s->study)};
  if (!opt->output_directory) return hfdea_rundir_open_memory(&info, rd);
  const hfdea_rundir_mode mode = opt->force ? HFDEA_RUNDIR_FORCE : HFDEA_RUNDIR_NEW;
  HFDEA_CALL(hfdea_rundir_open(opt->output_directory, mode, &info, 1, rd));
  const int rc = hfdea_rundir_keep(*rd);
  if (rc != HFDEA_OK) hfdea_rundir_free(rd);
  return rc;
}

/* The result of the run that ended with status rc in rd. */
static int make_result(const hfdea_scenario *s, hfdea_rundir *rd, const hfdea_console *con,
                       int rc, hfdea_result **out) {
  char *yaml = NULL;
  /* the message of the run's status, before anything below records one */
  char *message = rc != HFDEA_OK ? strdup(hfdea_error_message()) : NULL;
  const int yrc = hfdea_scenario_yaml(s, &yaml);
  const hfdea_result_info info = {rc, message ? message : "", con->summary.event_type,
                                  con->summary.event, yaml};
  hfdea_out_store *st = hfdea_rundir_take_store(rd);
  int crc = yrc == HFDEA_OK && st ? hfdea_result_create(&st, &info, out)
                                  : HFDEA_RECORD(HFDEA_ERR_MEMORY, "run result");
  hfdea_out_store_free(&st);
  hfdea_text_free(yaml);
  free(message);
  return crc;
}

int hfdea_run(const hfdea_scenario *s, const hfdea_run_options *given, hfdea_result **out,
              hfdea_diagnostics *diag) {
  *out = NULL;
  hfdea_run_options run_opt = {0};
  if (given) run_opt = *given;
  /* serial unless asked (run.h): the points' own results are kept, and no
   * process is forked from a caller that may be running threads */
  if (run_opt.jobs <= 0) run_opt.jobs = 1;
  const hfdea_run_options *opt = &run_opt;
  if (opt->resume) /* tests/api/test_run_memory.c */
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "hfdea_run: resume is not supported (found resume = 1; "
                "expected 0: continue an interrupted run with hfdea_study_run or `hfdea run "
                "--resume DIR`)");
  /* the results are this process's: points shared over MPI ranks would be
   * gathered on rank 0 only, and every rank would have to take part */
  if (hfdea_distribute_size() > 1)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "hfdea_run runs in one process (found %d MPI ranks; "
                "expected MPI not initialized: under mpirun use hfdea_study_run)",
                hfdea_distribute_size());
  HFDEA_CALL(hfdea_study_inputs_ok(s, diag));
  hfdea_rundir *rd = NULL;
  HFDEA_CALL(open_rundir(s, opt, &rd));
  hfdea_console con;
  hfdea_console_init(&con, opt, 1);
  int rc = hfdea_study_in(s, rd, opt->output_directory ? opt->output_directory : NO_DIRECTORY,
                          &con, opt);
  const int mrc = make_result(s, rd, &con, rc, out);
  hfdea_rundir_free(&rd);
  if (rc == HFDEA_OK) rc = mrc;
  return rc;
}
