/* hfdea check -- run scenarios that carry an `expect:` list and compare their
 * outputs with the expected values (the regression runner behind
 * `hfdea check FILE|DIR...`).
 *
 * What is checked
 *   steady.<column>   a column of steady.csv: with `at` (a voltage, V) the first
 *                     row whose voltage_V equals `at` to HFDEA_CHECK_AT_REL_TOL
 *                     relative (an error if there is none); without `at` the
 *                     last row.
 *   history.<column>  a column of history.csv: with `at` (a time, s) linearly
 *                     interpolated between the two rows around it (an error
 *                     outside the recorded times); without `at` the last row.
 *   sweep.<column>    (trend only) a column of sweep.csv, one value per run
 *                     of the sweep in the order of sweep.values: with `at` (a
 *                     voltage) the row of each run at that voltage (an error
 *                     if a run has none, e.g. it stopped before it), without
 *                     `at` the last row of each run (its top level).
 *   summary.<path>    a number in summary.json by dotted path: objects by key,
 *                     arrays by 0-based index (summary.prestretch,
 *                     summary.reference.length_m, summary.solver.steps,
 *                     summary.events.0.last_converged); true/false read as 1/0.
 * Trends: `trend: increasing` (or decreasing) instead of a value passes when
 * every value is strictly above (below) the one before: steady.<column> over
 * the rows of steady.csv (the protocol's levels in order), history.<column>
 * over the rows of history.csv, sweep.<column> over the runs.  Fewer than
 * two values is an ERROR.
 * Tolerance: pass when |got - value| <= max(abs_tol, rel_tol |value|) with
 * whichever of abs_tol and rel_tol is given; with neither, rel_tol defaults to
 * HFDEA_CHECK_DEFAULT_REL_TOL (so an expected 0 must then be met exactly).
 * An unknown prefix, column or summary key, a missing output file or an `at`
 * outside the data is an ERROR: it counts as a failure and its message names
 * file:line of the expectation and the valid names.
 *
 * Runs
 *   Each scenario runs (quietly) into a fresh directory made with mkdtemp under
 *   options->work_directory, else $TMPDIR, else /tmp; it is removed afterwards
 *   unless options->keep.  Plots are switched off unless options->plots: they
 *   cannot change a checked number and are the slowest output.
 *   A run that stops early (exit 3: pull-in, breakdown, solver failure) is a
 *   FAIL line of its own -- unless the scenario expects summary.exit_status,
 *   i.e. the stop is part of what it tests; the expectations are then evaluated
 *   on the outputs written so far (all valid by the output contract).  Any
 *   other run error (unsupported study, I/O) is one ERROR line; the scenario's
 *   expectations are then not evaluated.
 *
 * Paths: a file is checked as given (whatever its extension); a directory
 * contributes every *.yaml and *.yml file directly inside it (not recursive),
 * sorted by name.  Scenario files without `expect:` are reported as SKIP.
 */
#ifndef HFDEA_CHECK_H
#define HFDEA_CHECK_H

#include <stdio.h>

#include "hfdea/scenario.h"
#include "scenario/scenario.h"

#define HFDEA_CHECK_DEFAULT_REL_TOL 1e-6 /* when neither rel_tol nor abs_tol is given */
#define HFDEA_CHECK_AT_REL_TOL 1e-9      /* steady `at` voltage match, relative        */

enum { HFDEA_CHECK_MESSAGE_LEN = 2048 };

typedef struct hfdea_check_options {
  const char *work_directory; /* parent of the run directories (created if missing);
                                 NULL: $TMPDIR or /tmp                                  */
  int keep;                   /* 1: keep each run directory (its path is printed)      */
  int plots;                  /* 1: write plots when the scenario asks for them        */
  int verbose;                /* 1: let the studies print their own messages           */
} hfdea_check_options;

typedef enum { HFDEA_CHECK_PASS, HFDEA_CHECK_FAIL, HFDEA_CHECK_ERROR } hfdea_check_verdict;

/* The outcome of one expectation. */
typedef struct hfdea_check_result {
  hfdea_check_verdict verdict;
  double got;       /* the value found (NaN on ERROR)                    */
  double tolerance; /* the absolute tolerance applied                    */
  char message[HFDEA_CHECK_MESSAGE_LEN]; /* ERROR: what is wrong         */
  /* trend expectations */
  int n_values;       /* values in the sequence                          */
  double first, last; /* its first and last value                        */
  int broken_at;      /* FAIL: 0-based index of the first value off the trend */
  double before, after; /* FAIL: the values at broken_at - 1 and broken_at */
} hfdea_check_result;

/* Check every scenario named by `paths` (files or directories) and print one
 * line per scenario event and expectation to `out`:
 *   RUN   file: name (study, model)[ -> kept run directory]
 *   SKIP  file: no expect: list
 *   PASS  file:line quantity [at X V|s] = got (expected value ± tol)
 *   FAIL  file:line quantity [at X V|s] = got (expected value ± tol; off by d)
 *   ERROR file:line quantity: why (e.g. unknown column, with the valid ones)
 *   FAIL  file: the run stopped (exit 3): message      (see "Runs" above)
 *   ERROR file: cannot load / run ...  (load diagnostics follow, indented)
 * and close with "N passed, N failed" on a line of its own.
 *   paths, n      in   n >= 0 paths
 *   options       in   may be NULL (defaults: all members 0 / NULL)
 *   passed,failed out  PASS lines, FAIL + ERROR lines (either may be NULL)
 * Returns HFDEA_OK when every path was read and every scenario loaded (whatever
 * the verdicts); HFDEA_ERR_INPUT when a path is unreadable or invalid or no
 * scenario file was found (the rest is still checked); HFDEA_ERR_IO when a
 * run directory cannot be made; HFDEA_ERR_MEMORY. */
int hfdea_check_run(const char *const *paths, int n, const hfdea_check_options *options,
                    FILE *out, int *passed, int *failed);

/* Evaluate one expectation against the output directory `run_dir`.
 *   e          in   the expectation
 *   file       in   the scenario file, for messages ("file:line")
 *   run_dir    in   the directory holding steady.csv, history.csv, summary.json
 *   r          out  the verdict, value and tolerance, or the error message
 * Returns r->verdict. */
hfdea_check_verdict hfdea_check_expectation(const hfdea_expect *e, const char *file,
                                            const char *run_dir, hfdea_check_result *r);

/* Look up a number in JSON text by dotted path ("reference.length_m",
 * "events.0.type").  On failure returns HFDEA_ERR_INPUT and writes why to
 * `why` (for a missing key: the keys that exist at that level).  Returns
 * HFDEA_OK and sets *value otherwise.  true/false give 1/0. */
int hfdea_check_json_number(const char *json, const char *path, double *value, char *why,
                            size_t why_size);

#endif /* HFDEA_CHECK_H */
