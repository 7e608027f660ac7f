/* hfdea -- running a scenario and getting its results in memory: the entry
 * point for programs and for Python (the `hfdea` package is ctypes over
 * exactly these functions).
 *
 * hfdea_run runs the scenario's study like `hfdea run` -- the same code,
 * the same numbers -- and returns a result handle holding what the run
 * produced: its tables (history, steady, bode, points, sweep, residuals,
 * path: named columns of doubles with their units, every number the one
 * the CSV file holds, to the last digit), its summary (summary.json's text), the event it stopped
 * on, the resolved scenario and, for a sweep, each point's own results.
 * Files are written only when an output directory is given; without one
 * the run writes nothing at all: no tables, no summary, no VTK snapshots,
 * no plots, no checkpoints.
 *
 * Threads: runs on different scenarios and result handles may run at the
 * same time on different threads (each thread has its own error trace,
 * include/hfdea/status.h, and a run keeps no state outside its handles).
 * Plots are the exception: PLplot is not thread-safe, so runs that draw
 * (an output directory and output.plots: true) must not overlap; runs
 * without an output directory draw none.  hfdea_run runs in one process:
 * the library never initializes MPI, and a process that has (an MPI
 * program) is refused with HFDEA_ERR_UNSUPPORTED -- it has hfdea_study_run.
 *
 * Errors: every function returns HFDEA_OK (0) or a negative hfdea_status;
 * the message is hfdea_error_message() on the calling thread, and for bad
 * input every error is in the diagnostics list, each with its file, line,
 * column and key (hfdea_diagnostics_where). */
#ifndef HFDEA_RUN_H
#define HFDEA_RUN_H

#include "hfdea/export.h"

#include <stddef.h>

#include "hfdea/scenario.h"
#include "hfdea/study.h"

#ifdef __cplusplus
extern "C" {
#endif
HFDEA_PUBLIC_BEGIN

typedef struct hfdea_result hfdea_result;
/* One table of a result (owned by its result). */
typedef struct hfdea_out_table hfdea_result_table;

/* Run the scenario's study and keep its results.
 *   s     in   a loaded scenario (hfdea_scenario_load); not changed
 *   opt   in   options (NULL: defaults): output_directory NULL means no files
 *              at all (the scenario's output.directory is NOT used, unlike
 *              hfdea_study_run); given, the run writes there exactly what
 *              `hfdea run -o DIR` writes (manifest, tables, plots, VTK) and
 *              keeps the same results in memory.  quiet 1 (as Python sets it)
 *              prints nothing; progress_fn and cancel as in hfdea_run_options.
 *              resume is refused (HFDEA_ERR_UNSUPPORTED): use hfdea_study_run.
 *              jobs (sweep, calibrate, optimize): 0 or 1 runs the points one
 *              after the other in this process (the default here, unlike the
 *              CLI's one process per processor), and each point's own results
 *              are kept (hfdea_result_run); N > 1 runs them in N forked worker
 *              processes (study/points.h) -- the same tables to the last
 *              digit, also without an output directory (a worker sends each
 *              point's outcome back as bytes, no temporary files), but the
 *              points' own results stay in the workers: hfdea_result_run_count
 *              is then 0.  A cancel flag set from another thread stops a
 *              pool within 0.1 s: no point starts again and the busy workers
 *              are killed (their points are reported as cancelled).
 *   out   out  the result (hfdea_result_free), also when the run stopped: on
 *              HFDEA_OK, HFDEA_ERR_PHYSICS / HFDEA_ERR_SOLVER (an event:
 *              hfdea_result_event_*), HFDEA_ERR_CANCELLED, and any error after
 *              the run started, with what it produced so far.  NULL when
 *              nothing ran: bad input (every check of `hfdea validate`,
 *              hfdea_study_check_inputs, then the output directory), out of
 *              memory before the start.
 *   diag  out  the input errors (may be NULL)
 * Returns the run's status (the same codes as hfdea_study_run, plus
 * HFDEA_ERR_CANCELLED); hfdea_error_message() says what happened. */
int hfdea_run(const hfdea_scenario *s, const hfdea_run_options *opt, hfdea_result **out,
              hfdea_diagnostics *diag);

/* The status the run ended with (what hfdea_run returned) and its message
 * ("" on success; owned by r).  A sweep point's result (hfdea_result_run)
 * reports HFDEA_OK: its summary's exit_status says how it ended. */
int hfdea_result_status(const hfdea_result *r);
const char *hfdea_result_message(const hfdea_result *r);

/* The tables, in the order the run made them. */
int hfdea_result_table_count(const hfdea_result *r);
const hfdea_result_table *hfdea_result_table_at(const hfdea_result *r, int i);
/* The table named `name` ("history", "steady", "bode", "points", "sweep",
 * "residuals", "path", "point", or the file
 * name "history.csv"), or NULL if the run made none. */
const hfdea_result_table *hfdea_result_table_find(const hfdea_result *r, const char *name);

/* A table's name ("history": its file name without .csv; owned by t). */
const char *hfdea_result_table_name(const hfdea_result_table *t);
int hfdea_result_table_columns(const hfdea_result_table *t);
long hfdea_result_table_rows(const hfdea_result_table *t);
/* Column c's name (the CSV header's) and SI unit ("s", "V", "m/s", "C/m^2";
 * "1" for a dimensionless number, "" for a text column); NULL if out of range. */
const char *hfdea_result_table_column(const hfdea_result_table *t, int c);
const char *hfdea_result_table_unit(const hfdea_result_table *t, int c);
/* The index of the column named `name`, or -1. */
int hfdea_result_table_column_index(const hfdea_result_table *t, const char *name);
/* The rows, row-major (rows x columns doubles; NULL when there are no rows):
 * each number as its CSV file reads back (a zero is +0, a non-finite value
 * NaN, a text column NaN). */
const double *hfdea_result_table_data(const hfdea_result_table *t);
/* The cell of text column c in row `row` (NULL if c is not the text column). */
const char *hfdea_result_table_text(const hfdea_result_table *t, int c, long row);

/* summary.json's text, exactly the file's bytes (a study without one, a
 * sweep: NULL). */
const char *hfdea_result_summary_json(const hfdea_result *r);

/* The event the run stopped on (0 or 1 of them): its type as summary.json
 * names it ("electromechanical_instability", "dielectric_breakdown",
 * "physical_event", "solver_failure", "cancelled") and its message. */
int hfdea_result_event_count(const hfdea_result *r);
const char *hfdea_result_event_type(const hfdea_result *r, int i);
const char *hfdea_result_event_message(const hfdea_result *r, int i);

/* The resolved scenario the run ran, as `hfdea validate` prints it (a YAML
 * scenario file that loads back to the same scenario; owned by r). */
const char *hfdea_result_scenario_yaml(const hfdea_result *r);

/* The runs inside this one: a sweep's points, a calibration's or an
 * optimization's evaluation folders ("data-1", "optimum": the last run in
 * each), each with its own tables and summary, named by folder
 * ("sweep-001"); owned by r.  Only runs made in this process (jobs 1). */
int hfdea_result_run_count(const hfdea_result *r);
const char *hfdea_result_run_name(const hfdea_result *r, int i);
const hfdea_result *hfdea_result_run(const hfdea_result *r, int i);

/* Free *r (NULL-safe) and set it to NULL. */
void hfdea_result_free(hfdea_result **r);

/* ---- for callers that show errors and scenarios ---------------------------- */

/* Where diagnostic i points (bad input):
 *   file    out  the file ("" for a --set override; size file_size)
 *   line    out  1-based, 0 when the message names no line
 *   column  out  1-based, 0 when none
 *   key     out  the key path or data column ("geometry.inner_radius",
 *                "column 'x'"; "" when none; size key_size)
 * Returns HFDEA_OK, or HFDEA_ERR_INPUT when i is out of range. */
int hfdea_diagnostics_where(const hfdea_diagnostics *d, int i, char *file, size_t file_size,
                            int *line, int *column, char *key, size_t key_size);

/* The resolved scenario as YAML text (hfdea_scenario_write_yaml) in a new
 * string (free it with hfdea_text_free). */
int hfdea_scenario_yaml(const hfdea_scenario *s, char **text);

/* Free a string the library returned (NULL-safe). */
void hfdea_text_free(char *text);

HFDEA_PUBLIC_END
#ifdef __cplusplus
}
#endif
#endif /* HFDEA_RUN_H */
