/* hfdea -- running a scenario's study (static, transient, frequency response,
 * sweep) and writing its output directory. */
#ifndef HFDEA_STUDY_H
#define HFDEA_STUDY_H

#include "hfdea/export.h"

#include "hfdea/scenario.h"

#include <signal.h>

#ifdef __cplusplus
extern "C" {
#endif
HFDEA_PUBLIC_BEGIN

/* Told how far a run is, at most every 0.2 s of wall time while it runs
 * (and at the end of each level, frequency or sweep point):
 *   ctx       in  the caller's pointer (hfdea_run_options.progress_ctx)
 *   fraction  in  0..1 of the current task (a sweep point's own study, a method
 *                 of a frequency response)
 *   what      in  what is being done, e.g. "t = 3.2 / 45 s  steps 1200"
 *                 (valid during the call)
 * Returns 0 to go on, nonzero to stop the run (as the cancel flag does). */
typedef int (*hfdea_progress_fn)(void *ctx, double fraction, const char *what);

typedef struct hfdea_run_options {
  const char *output_directory; /* overrides scenario output.directory when non-NULL */
  int quiet;                    /* 1: print nothing (errors are the caller's); 0: a
                                   line per level, dwell or frequency and the summary
                                   of the run on stdout, warnings on stderr           */
  int progress;                 /* 1: progress bar on stderr (CLI: when a terminal)   */
  int resume;                   /* 1: continue the interrupted run in the output
                                   directory: a transient run from its checkpoint
                                   file, a sweep with the points not yet done        */
  int force;                    /* 1: write into a non-empty directory that no hfdea
                                   run wrote (overwriting files of the same names,
                                   deleting nothing); 0: refuse it (HFDEA_ERR_INPUT)  */
  int debug;                    /* 1: warnings carry the whole error trace            */
  int jobs;                     /* sweep, calibrate, optimize: worker processes on
                                   this machine (1: this process alone; 0: one per
                                   processor online for a sweep, one for the
                                   others); not used under MPI (a sweep: one process
                                   per rank; the others: serial)                      */
  hfdea_progress_fn progress_fn; /* NULL, or told the progress (above)                */
  void *progress_ctx;           /* passed to progress_fn                              */
  const volatile sig_atomic_t *cancel; /* NULL, or a flag the caller owns: once it is
                                   nonzero (set from a signal handler or another
                                   thread) the run stops at its next check -- between
                                   output times of a transient (a few IDA steps),
                                   between static levels, frequencies and sweep
                                   points -- and returns HFDEA_ERR_CANCELLED with the
                                   results so far, as after a physical event          */
} hfdea_run_options;

/* Every check `hfdea run` makes before it computes, beyond the scenario's
 * own (hfdea_scenario_load): the data files read as the run reads them (the
 * protocol table, compare: data), what the study can run (a model with the
 * dynamics, a protocol with levels), every value of a sweep, checkpoint
 * rules.  `hfdea validate` calls it after loading; hfdea_study_run calls it
 * first.
 *   s     in   a loaded scenario
 *   diag  out  receives every error, "file:line:col: column 'x': what (found
 *              ...; expected ...)" for data files, "file: key: what (found
 *              ...; expected ...)" for the rest (may be NULL)
 * Returns HFDEA_OK, HFDEA_ERR_INPUT (see diag) or HFDEA_ERR_MEMORY.  Reads
 * files, writes nothing. */
int hfdea_study_check_inputs(const hfdea_scenario *s, hfdea_diagnostics *diag);

/* Run the scenario's study and write its outputs.
 *   s     in  a validated scenario (hfdea_scenario_load)
 *   opt   in  options (may be NULL: defaults)
 * The output directory is the run's (src/output/rundir.h): the files the
 * previous hfdea run there listed in its manifest are deleted first, nothing
 * else is; a non-empty directory no hfdea run wrote is refused
 * (HFDEA_ERR_INPUT) unless opt->force.  Every input check comes first: a bad
 * input leaves the directory as it was.
 * Returns HFDEA_OK; HFDEA_ERR_PHYSICS or HFDEA_ERR_SOLVER when the simulation
 * stopped early (the outputs so far are kept and valid, summary.json names the
 * event); HFDEA_ERR_CANCELLED likewise when opt->cancel or opt->progress_fn
 * stopped it; HFDEA_ERR_IO when the outputs cannot be written; HFDEA_ERR_UNSUPPORTED
 * for a valid combination this version cannot run; other negative codes on
 * internal errors.  Bad input (hfdea_study_check_inputs) is HFDEA_ERR_INPUT
 * before anything is written.  The error trace (hfdea_error_print) says what
 * happened. */
int hfdea_study_run(const hfdea_scenario *s, const hfdea_run_options *opt);

/* Library version string, e.g. "0.1.0" (static storage). */
const char *hfdea_version(void);

HFDEA_PUBLIC_END
#ifdef __cplusplus
}
#endif
#endif /* HFDEA_STUDY_H */
