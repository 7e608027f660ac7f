/* Private to src/study: the pieces its studies share (the steady.csv row,
 * the first members of summary.json, input checks) and the studies
 * themselves.  The equilibria they follow are the floor below
 * (equilibrium/equilibrium.h), and so is what they write besides their
 * tables (study_io/study_io.h: plots, VTK snapshots, the console). */
#ifndef HFDEA_STUDY_IMPL_H
#define HFDEA_STUDY_IMPL_H

#include "core/constants.h"
#include "hfdea/scenario.h"
#include "hfdea/study.h"
#include "equilibrium/equilibrium.h"
#include "model/model.h"
#include "output/out_table.h"
#include "output/rundir.h"
#include "output/schema.h"
#include "study/study_run.h"
#include "study_io/study_io.h"

/* steady.csv's column names (output/schema.h: HFDEA_STEADY_COLUMN_NAMES). */
extern const char *const hfdea_steady_columns[HFDEA_STEADY_COLUMNS];
/* The table steady.csv: those columns with their units. */
extern const hfdea_table_spec hfdea_steady_spec;
/* The unit of steady column `name` ("" if it is not one). */
const char *hfdea_steady_unit(const char *name);

/* One steady.csv row.
 *   settling  in  the dwell's settling measure (study/settle.h); 0 for a static level */
void hfdea_steady_row(const hfdea_reference *ref, const hfdea_observables *o, double C,
                      int fixed_length, int newton, double settling,
                      double row[HFDEA_STEADY_COLUMNS]);

/* summary.json: the members every study writes first, and the scenario.
 * The head (version, study, model, exit status) alone serves the studies
 * without one loaded reference (calibrate, optimize). */
struct hfdea_json;
void hfdea_summary_head(struct hfdea_json *j, const hfdea_scenario *s, int exit_status);
void hfdea_summary_common(struct hfdea_json *j, const hfdea_scenario *s,
                          const hfdea_reference *ref, int exit_status);
int hfdea_summary_scenario(struct hfdea_json *j, const hfdea_scenario *s);

/* ---- before a study computes (inputs.c; hfdea_study_check_inputs) ------- */

/* Whether scenario s can run as study `study` (its own study, or a sweep's
 * inner study), the data files aside: a model that has the dynamics, a
 * protocol the study steps through, a level count in range.  Every study
 * calls it before it writes anything.  Returns HFDEA_OK, or
 * HFDEA_ERR_UNSUPPORTED / HFDEA_ERR_INPUT with "file: key: what (found ...;
 * expected ...)" recorded. */
int hfdea_study_can_run(const hfdea_scenario *s, hfdea_study_type study);

/* The levels of a static study (V, or C for a charge protocol).
 *   levels  out  n values (free()); NULL on error
 * Returns HFDEA_OK; HFDEA_ERR_UNSUPPORTED for a protocol without levels,
 * HFDEA_ERR_INPUT for a level count out of range, HFDEA_ERR_MEMORY. */
int hfdea_static_levels(const hfdea_scenario *s, double **levels, int *n);

/* The scenario of a sweep's value i: s with the parameter set (the hold key
 * kept) and the inner study.
 *   run   out  the point's scenario (caller's storage)
 *   diag  in   scratch for the scenario checks' messages
 * Returns HFDEA_OK or HFDEA_ERR_INPUT (the value makes an invalid scenario;
 * recorded with the first reason). */
int hfdea_sweep_point_scenario(const hfdea_scenario *s, int i, hfdea_scenario *run,
                               hfdea_diagnostics *diag);

/* The studies.  Each writes through the run directory `rd`, prints through
 * `con` (and fills its summary), and takes the run's options `opt`. */

/* Static study: every protocol level, steady.csv and summary.json. */
/* The view of rd that the sub-runs of a sweep, a calibration or an
 * optimization open their folders from (the study lists the folders in rd's
 * manifest itself, so the view does not write it): rd's directory as a
 * non-writer, keeping the sub-runs' results when rd keeps its own; for a run
 * without files a run of its own in memory.  Worker processes (--jobs) keep
 * their sub-runs' results in their own memory: only the packed outcomes come
 * back (study/points.h).
 *   view  out  the view (hfdea_study_close_view) */
int hfdea_study_open_view(hfdea_rundir *rd, const hfdea_scenario *s,
                          const hfdea_run_options *opt, hfdea_rundir **view);

/* Hand the sub-runs' kept results of *view to rd (when rd keeps) and free
 * the view (NULL-safe; *view = NULL).  HFDEA_ERR_MEMORY. */
int hfdea_study_close_view(hfdea_rundir *rd, hfdea_rundir **view);

int hfdea_study_static(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                       const hfdea_run_options *opt);

/* Sweep study: the inner study at every value (each in a sub-run folder),
 * sweep.csv, sweep plots. */
int hfdea_study_sweep(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                      const hfdea_run_options *opt);

/* Frequency-response study: bode.csv, summary.json, plots/bode.png. */
int hfdea_study_frequency(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_run_options *opt);

/* Calibration: the parameters that fit the measured files (calibrate_study.c);
 * summary.json, residuals.csv, calibrated.yaml, data-N/ (the fitted runs). */
int hfdea_study_calibrate(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_run_options *opt);

/* Optimization: the design keys that maximize or minimize a design quantity
 * under constraints (optimize_study.c); summary.json, path.csv,
 * optimized.yaml, optimum/ (the optimum's run). */
int hfdea_study_optimize(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                         const hfdea_run_options *opt);

/* Transient study: history.csv, steady.csv (end of each dwell), summary.json. */
int hfdea_study_transient(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_run_options *opt);

/* m^3: the undeformed wall's volume pi (B^2 - A^2) L0, which a nearly
 * incompressible wall keeps (the energy densities' denominator). */
static inline double hfdea_study_wall_volume(const hfdea_geometry *g) {
  return HFDEA_PI * (g->outer_radius * g->outer_radius - g->inner_radius * g->inner_radius) *
         g->length;
}

#endif
