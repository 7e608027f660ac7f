/* The two steps of hfdea_study_run that the library's other entry point,
 * hfdea_run (src/api/run.c: results in memory), shares with it, so that both
 * check the same inputs and run the same studies: the input checks with
 * their first error as the message, and a study in an open run directory. */
#ifndef HFDEA_STUDY_RUN_H
#define HFDEA_STUDY_RUN_H

#include "hfdea/scenario.h"
#include "hfdea/study.h"
#include "output/rundir.h"
#include "study_io/console.h"

/* hfdea_study_check_inputs, its first error as the error trace's message
 * ("... (and more: see hfdea validate)").
 *   diag  out  every error (NULL: a list of its own, freed)
 * Returns HFDEA_OK or the checks' status. */
int hfdea_study_inputs_ok(const hfdea_scenario *s, hfdea_diagnostics *diag);

/* Run the scenario's study in the run directory rd (open, its inputs
 * checked): the header line, the study, the manifest's end, the end-of-run
 * summary.
 *   where  in  the output directory as the console names it
 *   con    in  the run's console (hfdea_console_init)
 *   opt    in  the run's options
 * Returns the study's status. */
int hfdea_study_in(const hfdea_scenario *s, hfdea_rundir *rd, const char *where,
                   hfdea_console *con, const hfdea_run_options *opt);

#endif /* HFDEA_STUDY_RUN_H */
