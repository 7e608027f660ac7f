/* One evaluation of a calibration or an optimization: the inner study of
 * the scenario with the parameters set, run into a folder of the run
 * directory and read back (private to src/study).
 *
 * Why through the study entry points and the disk: an evaluation is then
 * exactly the run `hfdea run` makes of the same scenario (its levels, its
 * pull-in bracket, its steady.csv), and the fitted or optimal point's folder
 * is a complete run the user can open.  The folder is reused: a run
 * directory deletes the previous run's files before the next one writes
 * (src/output/rundir.h).  An evaluation that stops on a physical event or a
 * solver failure is an outcome (what converged is kept); only I/O, memory
 * and internal errors end the study.
 *
 * A batch of evaluations (the columns of a Jacobian, a poll) runs on the
 * points engine of the design studies (study/points.h): with --jobs N in N
 * forked worker processes, each point of the batch in its own folder (slot
 * k of the batch: its own name), the results packed as bytes; serial
 * otherwise, and always under MPI (a calibration runs on rank 0 alone).  A
 * point computes the same numbers in either mode, so the fit is the same. */
#ifndef HFDEA_STUDY_INVERSE_RUN_H
#define HFDEA_STUDY_INVERSE_RUN_H

#include "hfdea/scenario.h"
#include "hfdea/study.h"
#include "output/output.h"
#include "output/rundir.h"
#include "study_io/console.h"

enum { HFDEA_INVERSE_MESSAGE = 512,
       HFDEA_INVERSE_INVALID = 1 /* (> 0: an outcome) the values make an invalid scenario */ };

/* The scenario the evaluations of s start from: s written out and loaded
 * again with its calibrate: and optimize: blocks unset, its study replaced
 * by the inner study, then `sets` ("KEY=VALUE", as --set takes them).
 *   s      in   a calibrate or optimize scenario
 *   sets   in   n_sets overrides (a data file's set:), may be NULL
 *   out    out  the scenario (hfdea_scenario_free); NULL on error
 *   diag   out  the loader's messages ("--set KEY: ...")
 * Returns HFDEA_OK, HFDEA_ERR_INPUT (see diag), HFDEA_ERR_MEMORY or
 * HFDEA_ERR_IO. */
int hfdea_inverse_base(const hfdea_scenario *s, const char *const *sets, int n_sets,
                       hfdea_scenario **out, hfdea_diagnostics *diag);

/* base with the parameters of inv set to x (SI), each by
 * hfdea_scenario_set_number: every rule of the scenario holds.
 *   run  out  the point's scenario (caller's storage)
 *   why  out  with HFDEA_INVERSE_INVALID, the first reason
 * Returns HFDEA_OK, HFDEA_INVERSE_INVALID (the point is not a valid
 * scenario: an outcome, nothing on the trace) or HFDEA_ERR_MEMORY. */
int hfdea_inverse_point(const hfdea_scenario *base, const hfdea_inverse *inv, const double *x,
                        hfdea_scenario *run, char *why, size_t why_size);

/* What one run of the inner study left. */
typedef struct hfdea_inverse_outcome {
  int status;                 /* HFDEA_OK, or the event: HFDEA_ERR_PHYSICS (pull-in,
                                 breakdown), HFDEA_ERR_SOLVER                      */
  char message[HFDEA_INVERSE_MESSAGE]; /* why, when status != HFDEA_OK            */
  hfdea_table table;          /* steady.csv, or history.csv (history): the rows up
                                 to where the run stopped (possibly none)          */
  hfdea_run_summary summary;  /* the run's: pull-in bracket, highest level         */
} hfdea_inverse_outcome;

/* Run `run`'s study in the sub-run `folder` of rd, quietly.
 *   opt      in   the calibration's run options (force and debug are kept)
 *   plots    in   1: with the scenario's plots and fields (the final run); 0: none
 *   history  in   1: read history.csv back, else steady.csv
 *   out      out  the outcome (hfdea_inverse_outcome_release)
 * Returns HFDEA_OK when the outcome is known (whatever its status), or the
 * error that ends the study (I/O, memory, internal). */
int hfdea_inverse_run(hfdea_rundir *rd, const char *folder, const hfdea_scenario *run,
                      const hfdea_run_options *opt, int plots, int history,
                      hfdea_inverse_outcome *out);

void hfdea_inverse_outcome_release(hfdea_inverse_outcome *o);

/* A parameter's value in its key's unit for messages ("150 um"). */
void hfdea_inverse_value_text(const hfdea_scenario *s, const char *key, double v, char *buf,
                              size_t size);

/* ---- batches of evaluations on the points engine ------------------------- */

/* One evaluation in batch slot `slot` (its folder's name depends on it).
 *   x    in   the n parameter values
 *   out  out  the m outputs
 *   ok   out  1 evaluated; 0 the model failed there (why says how)
 * Returns HFDEA_OK or an error that ends the study. */
typedef int (*hfdea_inverse_point_fn)(void *ctx, const double *x, int slot, double *out,
                                      int *ok, char *why, size_t why_size);

typedef struct hfdea_inverse_batch {
  int n, m;                     /* parameters, outputs of one evaluation          */
  int jobs;                     /* worker processes (1: this process alone)        */
  hfdea_inverse_point_fn point;
  void *ctx;
  const double *x;              /* the batch being run (set by hfdea_inverse_batch_run) */
  char why[HFDEA_INVERSE_MESSAGE]; /* the last failed point's reason               */
} hfdea_inverse_batch;

/* The worker processes of a calibration or optimization: opt->jobs when it
 * is 2 or more, else 1 (not one per processor: see inverse_run.c); 1 under
 * MPI. */
int hfdea_inverse_jobs(const hfdea_run_options *opt);

/* Evaluate np points x (np x n) into out (np x m) and ok (np).
 * Returns HFDEA_OK, or the first point's error that ends the study. */
int hfdea_inverse_batch_run(hfdea_inverse_batch *b, int np, const double *x, double *out, int *ok);

/* The folder of batch slot `slot` of a run folder `base` ("data-1", then
 * "data-1-2", "data-1-3", ... for the other slots of a batch). */
void hfdea_inverse_slot_folder(const char *base, int slot, char *buf, size_t size);

/* The parameters of inv at x as "key = value, ..." in their units (buf). */
void hfdea_inverse_values_text(const hfdea_scenario *s, const hfdea_inverse *inv, const double *x,
                               char *buf, size_t size);

#endif /* HFDEA_STUDY_INVERSE_RUN_H */
