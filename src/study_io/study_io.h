/* The study-side files of a run, besides its tables: the plots drawn from
 * the run's own tables (plots.c), the VTK snapshots (fields.c), and, in their
 * own headers, the console (console.h), the transient checkpoint
 * (checkpoint.h), the comparison with measured data (compare.h) and the
 * section plot's geometry (section_view.h).
 *
 * Why a floor of its own, between the scenario and the studies: these files
 * know the scenario, the model's section and the run directory, but nothing
 * of how a study computes; the output floor below them knows no scenario.
 * The study files above then only orchestrate. */
#ifndef HFDEA_STUDY_IO_H
#define HFDEA_STUDY_IO_H

#include <stddef.h>

#include "hfdea/scenario.h"
#include "model/model.h"
#include "output/rundir.h"
#include "study_io/console.h"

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
/* 1 if the run draws its plots: output.plots, and a run with files (a run
 * without an output directory draws none -- nor could it: PLplot is not
 * thread-safe, and such runs may share a process with others). */
int hfdea_study_plots_wanted(const hfdea_scenario *s, const hfdea_rundir *rd);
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

#endif
