/* Private to src/study: the pieces its studies share (the steady.csv row,
 * the first members of summary.json, plots, VTK snapshots, input checks) and
 * the studies themselves.  The equilibria they follow are the floor below,
 * equilibrium/equilibrium.h. */
#ifndef HFDEA_STUDY_IMPL_H
#define HFDEA_STUDY_IMPL_H

#include "hfdea/scenario.h"
#include "hfdea/study.h"
#include "equilibrium/equilibrium.h"
#include "model/model.h"
#include "output/rundir.h"
#include "study/console.h"

/* steady.csv: the contract's 16 columns, then settling_measure and settled
 * (study/settle.h; a static level is an equilibrium: 0 and 1). */
enum { HFDEA_STEADY_COLUMNS = 18, HFDEA_STEADY_SETTLED = 17 };
extern const char *const hfdea_steady_columns[HFDEA_STEADY_COLUMNS];

/* One steady.csv row.
 *   settling  in  the dwell's settling measure (study/settle.h); 0 for a static level */
void hfdea_steady_row(const hfdea_reference *ref, const hfdea_observables *o, double C,
                      int fixed_length, int newton, double settling,
                      double row[HFDEA_STEADY_COLUMNS]);

/* summary.json: the members every study writes first, and the scenario. */
struct hfdea_json;
void hfdea_summary_common(struct hfdea_json *j, const hfdea_scenario *s,
                          const hfdea_reference *ref, int exit_status);
int hfdea_summary_scenario(struct hfdea_json *j, const hfdea_scenario *s);

/* ---- plots (plots.c): drawn from the run's own tables into plots/ --------- */
/* Every plot of a run is written through these two, so it is listed in the
 * manifest and appears whole or not at all.  Begin: list plots/<file>, create
 * the folder and give the temporary path to draw into (buf, size n); commit:
 * with the drawing's status rc, rename the temporary into place (rc ==
 * HFDEA_OK) or remove it, and return rc (or the rename's error).
 *   rd    in  the run directory (the writer)
 *   file  in  the file name inside plots/ (output/schema.h) */
int hfdea_study_plot_begin(hfdea_rundir *rd, const char *file, char *buf, size_t n);
int hfdea_study_plot_commit(hfdea_rundir *rd, const char *file, int rc);
/* The event a run ended on, for its plots: what it was and where (SI: V for
 * the steady plots, s for the history).  label NULL: none. */
typedef struct hfdea_study_event {
  const char *label;          /* what and a preposition: "pull-in beyond",
                                 "dielectric breakdown at"; the plot adds where */
  double voltage_V;           /* where on the steady plots (NAN: not shown)   */
  double voltage_to_V;        /* > voltage_V: a bracket up to here            */
  double time_s;              /* where on the history (NAN: not shown)        */
} hfdea_study_event;

/* strain_voltage.png, charge_density.png and (fixed length) force_voltage.png
 * from steady.csv; `ev` may be NULL. */
int hfdea_study_plot_steady(const hfdea_scenario *s, hfdea_rundir *rd,
                            const hfdea_study_event *ev);
/* strain_history.png from history.csv; `ev` may be NULL. */
int hfdea_study_plot_history(const hfdea_scenario *s, hfdea_rundir *rd,
                             const hfdea_study_event *ev);
/* From sweep.csv: sweep.png (the four strains at the top level of each run,
 * Fig. 8), sweep_levels.png (axial strain against the swept value, one
 * curve per voltage level) and, for a load.hanging_mass sweep,
 * force_stroke.png (elongation against the weight, one line per voltage). */
int hfdea_study_plot_sweep(const hfdea_scenario *s, hfdea_rundir *rd);
/* Deformed section (axisymmetric only) at state x, the change from x_ref
 * exaggerated. */
int hfdea_study_plot_section(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_model *m,
                             const double *x_ref, const double *x, double voltage);
/* A plot failure does not fail the run: it is a warning of the console. */
void hfdea_study_plot_warn(hfdea_console *con, int rc);

/* ---- VTK snapshots (fields.c) ------------------------------------------- */
typedef struct hfdea_fields {
  int n, cap;
  double *stamps;  /* time (s) or voltage level (V) of each snapshot */
  char **files;    /* their paths relative to the output directory  */
} hfdea_fields;

/* Write one snapshot of state x (axisymmetric model; a no-op otherwise or
 * when output.fields is none) and rewrite fields.pvd. */
int hfdea_fields_snapshot(hfdea_fields *f, const hfdea_scenario *s, hfdea_rundir *rd,
                          hfdea_model *m, const double *x, double stamp);
/* The list of the first n snapshots of an interrupted run (resume), named as
 * hfdea_fields_snapshot names them, and its collections rewritten.
 *   stamps  in  n stamps (copied) */
int hfdea_fields_restore(hfdea_fields *f, const hfdea_scenario *s, hfdea_rundir *rd, int n,
                         const double *stamps);
void hfdea_fields_release(hfdea_fields *f);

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
int hfdea_study_static(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                       const hfdea_run_options *opt);

/* Sweep study: the inner study at every value (each in a sub-run folder),
 * sweep.csv, sweep plots. */
int hfdea_study_sweep(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                      const hfdea_run_options *opt);

/* Frequency-response study: bode.csv, summary.json, plots/bode.png. */
int hfdea_study_frequency(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_run_options *opt);

/* Transient study: history.csv, steady.csv (end of each dwell), summary.json. */
int hfdea_study_transient(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_run_options *opt);

#endif
