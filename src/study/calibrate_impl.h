/* study calibrate, private to its two files: the study (calibrate_study.c:
 * the measured files, the evaluations, the fit) hands its result to the
 * report (calibrate_report.c: summary.json, residuals.csv, the plots and
 * calibrated.yaml). */
#ifndef HFDEA_STUDY_CALIBRATE_IMPL_H
#define HFDEA_STUDY_CALIBRATE_IMPL_H

#include "inverse/lm.h"
#include "inverse/stats.h"
#include "study/calibrate_data.h"
#include "study_io/console.h"
#include "study/inverse_run.h"

typedef struct hfdea_calibration {
  const hfdea_scenario *s;
  hfdea_rundir *rd;
  hfdea_rundir *view;                  /* rd as a non-writer: the evaluations open
                                          their folders (listed in rd) from it   */
  hfdea_inverse_batch batch;           /* the batches on the points engine       */
  hfdea_console *con;
  const hfdea_run_options *opt;
  int n_sets;
  hfdea_calibrate_set sets[HFDEA_MAX_CALIBRATE_DATA];
  int m;                               /* residuals of one evaluation          */
  int measured_sigma;                  /* every residual divided by its sigma   */
  hfdea_bound bounds[HFDEA_MAX_INVERSE_PARAMETERS];
  double x0[HFDEA_MAX_INVERSE_PARAMETERS];   /* the scenario's own values       */
  hfdea_scenario *run;                 /* work copy of one evaluation           */
  int failures;                        /* evaluations where the model failed    */
  char last_failure[HFDEA_INVERSE_MESSAGE];
  hfdea_lm_result fit;
  int fit_status;                      /* hfdea_lm_solve's                      */
  hfdea_fit_stats stats;
  double *simulated;                   /* m values at the fit (final runs)      */
  double wall_seconds;
  char failure[HFDEA_CONSOLE_TEXT];    /* why the fit failed ("" when it did not) */
} hfdea_calibration;

/* summary.json, residuals.csv, plots/calibration-N.png and calibrated.yaml
 * of a finished fit (c->fit_status HFDEA_OK), or summary.json saying why
 * it failed.  A plot that cannot be drawn is a warning. */
int hfdea_calibration_report(hfdea_calibration *c);

/* "key = 2.8 (std error 0.01)"-style line of parameter j for the console. */
void hfdea_calibration_parameter_text(const hfdea_calibration *c, int j, char *buf,
                                      size_t size);

#endif /* HFDEA_STUDY_CALIBRATE_IMPL_H */
