/* study calibrate: which values of some scenario keys make the model
 * reproduce measured files, and how well the data determine them.
 *
 * Each measured file (study/calibrate_data.h) has its own scenario; an
 * evaluation at parameter values x runs every file's scenario with x set
 * (study/inverse_run.h: the inner study into the folder data-N of the run
 * directory) and stacks the residuals of all files.  The fit is bounded
 * Levenberg-Marquardt (inverse/lm.h) with the scenario's own values as the
 * start (and multistart on request); the statistics (inverse/stats.h) come
 * from the Jacobian at the fit.  A last run per file at the fitted values,
 * with the scenario's plots, leaves data-N/ as the fitted run; the report
 * (calibrate_report.c) writes the rest. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "output/schema.h"
#include "scenario/scenario.h"
#include "study/calibrate_impl.h"
#include "study/study_impl.h"

/* Messages and titles are built in bounded buffers and truncated on purpose
 * when a user writes absurdly long keys, names or paths. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

#define AT_BOUND 1e-6 /* a fitted value this close to a bound (of the box) is at it */

_Static_assert((int)HFDEA_MAX_INVERSE_PARAMETERS == (int)HFDEA_INVERSE_MAX_PARAMETERS,
               "the scenario's parameters fit the inverse methods");

/* The folder of data file i's runs in batch slot `slot`. */
static void data_folder(int i, int slot, char *buf, size_t size) {
  char base[32];
  snprintf(base, sizeof base, HFDEA_CALIBRATE_DATA_FORMAT, i + 1);
  hfdea_inverse_slot_folder(base, slot, buf, size);
}

/* The residuals of every file at x into r; *ok 0 when the model fails. */
static int evaluate_point(hfdea_calibration *c, const double *x, int slot, int plots, double *r,
                          double *simulated, int *ok) {
  *ok = 1;
  int offset = 0;
  for (int i = 0; i < c->n_sets && *ok; i++) {
    const hfdea_calibrate_set *d = &c->sets[i];
    int rc = hfdea_inverse_point(d->scenario, &c->s->inverse, x, c->run, c->last_failure,
                                 sizeof c->last_failure);
    if (rc == HFDEA_INVERSE_INVALID) {
      *ok = 0;
      break;
    }
    HFDEA_CALL(rc);
    char folder[64];
    data_folder(i, slot, folder, sizeof folder);
    hfdea_inverse_outcome o;
    HFDEA_CALL(hfdea_inverse_run(c->view, folder, c->run, c->opt, plots, d->history, &o));
    rc = o.status == HFDEA_OK ? hfdea_calibrate_residuals(d, &o.table, r + offset,
                                                          simulated ? simulated + offset : NULL)
                              : HFDEA_INVERSE_INVALID;
    if (o.status != HFDEA_OK)
      snprintf(c->last_failure, sizeof c->last_failure, "%s", o.message);
    else if (rc == HFDEA_INVERSE_INVALID)
      snprintf(c->last_failure, sizeof c->last_failure, "the run of %s does not reach every "
               "measured %s", folder, d->history ? "time" : "voltage");
    hfdea_inverse_outcome_release(&o);
    if (rc == HFDEA_INVERSE_INVALID) *ok = 0;
    else HFDEA_CALL(rc);
    offset += d->n_residuals;
  }
  return HFDEA_OK;
}

/* One evaluation of a batch (study/inverse_run.h), in a worker or here. */
static int batch_point(void *ctx, const double *x, int slot, double *out, int *ok, char *why,
                       size_t why_size) {
  hfdea_calibration *c = ctx;
  HFDEA_CALL(evaluate_point(c, x, slot, 0, out, NULL, ok));
  if (!*ok) snprintf(why, why_size, "%s", c->last_failure);
  return HFDEA_OK;
}

/* The evaluator of the fit (inverse/bounds.h): points one after the other. */
static int evaluate(void *ctx, int n_points, const double *x, double *out, int *ok) {
  hfdea_calibration *c = ctx;
  const int n = c->s->inverse.n_parameters;
  HFDEA_CALL(hfdea_inverse_batch_run(&c->batch, n_points, x, out, ok));
  for (int p = 0; p < n_points; p++) {
    if (ok[p]) continue;
    c->failures++;
    char v[512];
    hfdea_inverse_values_text(c->s, &c->s->inverse, x + (size_t)p * n, v, sizeof v);
    hfdea_console_line(c->con, "  evaluation failed at %s: %s", v, c->batch.why);
  }
  return HFDEA_OK;
}

/* One console line per accepted point of the fit. */
static void progress(void *ctx, int iteration, double value, const double *x, int evaluations) {
  hfdea_calibration *c = ctx;
  char v[512];
  hfdea_inverse_values_text(c->s, &c->s->inverse, x, v, sizeof v);
  hfdea_console_line(c->con, "%s %3d  sum of squares %-12.6g %s  (%d evaluations)",
                     iteration ? "step " : "start", iteration, value, v, evaluations);
}

/* Columns of different units without their sigma_ columns are compared in
 * SI (a charge in C against a strain): the largest-valued quantity decides
 * the fit and the intervals assume one noise level for all.  Say so, naming
 * two of them. */
static void warn_mixed_units(hfdea_calibration *c) {
  const char *first = NULL, *first_unit = NULL;
  for (int i = 0; i < c->n_sets; i++)
    for (int k = 0; k < c->sets[i].n_columns; k++) {
      if (c->sets[i].sigma[k]) continue;
      const char *unit = hfdea_calibrate_quantity_unit(c->sets[i].quantity[k]);
      if (!first) {
        first = c->sets[i].header[k];
        first_unit = unit;
      } else if (strcmp(unit, first_unit) != 0) {
        hfdea_console_warning(c->con, "calibrate: %s [%s] and %s [%s] have no sigma_ columns, "
                              "so their residuals are compared in SI units: the fit follows "
                              "the larger-valued quantity and its intervals assume one noise "
                              "level for both. Give each column its sigma_<column> (its "
                              "measurement uncertainty, in the column's unit)", first,
                              first_unit, c->sets[i].header[k], unit);
        return;
      }
    }
}

/* Every file read, the bounds and the start. */
static int prepare(hfdea_calibration *c) {
  const hfdea_inverse *inv = &c->s->inverse;
  c->measured_sigma = 1;
  for (int i = 0; i < inv->n_data; i++) {
    HFDEA_CALL(hfdea_calibrate_set_load(c->s, i, &c->sets[i]));
    c->n_sets = i + 1;
    c->m += c->sets[i].n_residuals;
    c->measured_sigma &= c->sets[i].measured_sigma;
  }
  warn_mixed_units(c);
  hfdea_scenario *probe = malloc(sizeof *probe);
  if (!probe) HFDEA_ERROR(HFDEA_ERR_MEMORY, "calibration");
  *probe = *c->s;
  probe->study = inv->inner_study;
  for (int j = 0; j < inv->n_parameters; j++) {
    const hfdea_inverse_parameter *p = &inv->parameter[j];
    c->bounds[j] = (hfdea_bound){p->min, p->max, p->log};
    if (hfdea_scenario_get_number(probe, p->key, &c->x0[j]) != HFDEA_OK) {
      free(probe);
      HFDEA_ERROR(HFDEA_ERR_INTERNAL, "parameter %s", p->key);
    }
  }
  free(probe);
  c->run = malloc(sizeof *c->run);
  c->simulated = malloc(sizeof(double) * (size_t)(c->m ? c->m : 1));
  if (!c->run || !c->simulated) HFDEA_ERROR(HFDEA_ERR_MEMORY, "calibration");
  c->batch = (hfdea_inverse_batch){inv->n_parameters, c->m, hfdea_inverse_jobs(c->opt),
                                   batch_point, c, NULL, ""};
  /* every folder a batch may use is the run's before a worker writes one */
  for (int i = 0; i < inv->n_data; i++)
    for (int slot = 0; slot < (c->batch.jobs > 1 ? inv->n_parameters : 1); slot++) {
      char folder[64];
      data_folder(i, slot, folder, sizeof folder);
      HFDEA_CALL(hfdea_rundir_add_run(c->rd, folder));
    }
  return hfdea_study_open_view(c->rd, c->s, c->opt, &c->view);
}

/* The fit, its statistics, and the final runs at the fitted values. */
static int fit(hfdea_calibration *c) {
  const hfdea_inverse *inv = &c->s->inverse;
  hfdea_lm_options o = hfdea_lm_defaults();
  o.max_iterations = inv->max_iterations;
  o.starts = inv->multistart;
  o.fd_step = inv->fd_step;
  const hfdea_inverse_problem p = {inv->n_parameters, c->m, c->bounds, evaluate, c, progress};
  c->fit_status = hfdea_lm_solve(&p, c->x0, &o, &c->fit);
  if (c->fit_status != HFDEA_OK) return c->fit_status;
  HFDEA_CALL(hfdea_fit_stats_compute(c->m, inv->n_parameters, c->fit.jacobian, c->fit.r,
                                     c->fit.x, c->bounds, c->measured_sigma, &c->stats));
  int ok = 0;
  double *r = malloc(sizeof(double) * (size_t)c->m);
  if (!r) HFDEA_ERROR(HFDEA_ERR_MEMORY, "calibration");
  const int rc = evaluate_point(c, c->fit.x, 0, c->s->output.plots, r, c->simulated, &ok);
  free(r);
  HFDEA_CALL(rc);
  if (!ok) HFDEA_ERROR(HFDEA_ERR_SOLVER, "the run at the fitted values failed: %s",
                       c->last_failure);
  return HFDEA_OK;
}

void hfdea_calibration_parameter_text(const hfdea_calibration *c, int j, char *buf,
                                      size_t size) {
  const char *key = c->s->inverse.parameter[j].key;
  char v[64], se[64], lo[64], hi[64];
  hfdea_inverse_value_text(c->s, key, c->fit.x[j], v, sizeof v);
  hfdea_inverse_value_text(c->s, key, c->stats.std_error[j], se, sizeof se);
  hfdea_inverse_value_text(c->s, key, c->stats.ci_lo[j], lo, sizeof lo);
  hfdea_inverse_value_text(c->s, key, c->stats.ci_hi[j], hi, sizeof hi);
  if (isfinite(c->stats.std_error[j]))
    snprintf(buf, size, "%s = %s (std error %s, 95 %% interval %s .. %s)", key, v, se, lo, hi);
  else
    snprintf(buf, size, "%s = %s (no std error: %s)", key, v,
             c->stats.dof <= 0 && !c->measured_sigma
                 ? "as many parameters as measured points"
                 : "not identifiable from these data");
}

/* The console's end: the stop, the values, the warnings. */
static void console_result(hfdea_calibration *c) {
  hfdea_console_line(c->con, "fit stopped: %s (%s) after %d iterations, %d evaluations",
                     hfdea_lm_reason_name(c->fit.reason), hfdea_lm_reason_text(c->fit.reason),
                     c->fit.iterations, c->fit.evaluations);
  for (int j = 0; j < c->s->inverse.n_parameters; j++) {
    char t[512];
    hfdea_calibration_parameter_text(c, j, t, sizeof t);
    hfdea_console_line(c->con, "  %s", t);
  }
  if (c->fit.reason == HFDEA_LM_MAX_ITERATIONS || c->fit.reason == HFDEA_LM_NO_PROGRESS)
    hfdea_console_warning(c->con, "the fit did not converge: %s (calibrate.max_iterations "
                          "%d)", hfdea_lm_reason_text(c->fit.reason),
                          c->s->inverse.max_iterations);
  for (int j = 0; j < c->s->inverse.n_parameters; j++) {
    const hfdea_bound *b = &c->bounds[j];
    const double t = hfdea_bound_to_unit(b, c->fit.x[j]);
    if (t < AT_BOUND || t > 1.0 - AT_BOUND)
      hfdea_console_warning(c->con, "%s ended at its bound %s: the data ask for a value beyond "
                            "it (or the model cannot fit them)", c->s->inverse.parameter[j].key,
                            t < AT_BOUND ? "min" : "max");
  }
  if (c->stats.n_weak)
    hfdea_console_warning(c->con, "%d direction%s of the parameters %s not determined by the "
                          "data (summary.json: calibration.identifiability)", c->stats.n_weak,
                          c->stats.n_weak == 1 ? "" : "s", c->stats.n_weak == 1 ? "is" : "are");
  hfdea_run_summary *m = &c->con->summary;
  m->has_reference = m->has_final = 0;
  m->pull_in = HFDEA_PULL_IN_UNKNOWN;
  snprintf(m->note, sizeof m->note, "calibration       %d parameter%s from %d measured point%s "
           "in %d file%s: sum of squares %.6g (%s)", c->s->inverse.n_parameters,
           c->s->inverse.n_parameters == 1 ? "" : "s", c->m, c->m == 1 ? "" : "s", c->n_sets,
           c->n_sets == 1 ? "" : "s", c->fit.cost, HFDEA_FILE_CALIBRATED);
}

int hfdea_study_calibrate(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_run_options *opt) {
  hfdea_calibration *c = calloc(1, sizeof *c);
  if (!c) HFDEA_ERROR(HFDEA_ERR_MEMORY, "calibration");
  c->s = s, c->rd = rd, c->con = con, c->opt = opt;
  const double start = hfdea_wall_clock();
  int rc = prepare(c);
  if (rc == HFDEA_OK) rc = fit(c);
  c->wall_seconds = hfdea_wall_clock() - start;
  if (rc == HFDEA_OK) console_result(c);
  snprintf(c->failure, sizeof c->failure, "%s", rc == HFDEA_OK ? "" : hfdea_error_message());
  if (c->n_sets == s->inverse.n_data && (rc == HFDEA_OK || rc == HFDEA_ERR_SOLVER)) {
    if (rc != HFDEA_OK) snprintf(con->summary.event, sizeof con->summary.event, "%s", c->failure);
    const int report = hfdea_calibration_report(c);
    if (rc == HFDEA_OK) rc = report;
  }
  for (int i = 0; i < c->n_sets; i++) hfdea_calibrate_set_release(&c->sets[i]);
  hfdea_lm_result_free(&c->fit);
  const int vrc = hfdea_study_close_view(rd, &c->view);
  if (rc == HFDEA_OK) rc = vrc;
  free(c->run), free(c->simulated), free(c);
  return rc;
}
