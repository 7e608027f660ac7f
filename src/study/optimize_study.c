/* study optimize: the design keys (radii, wall, prestretch, coverage, mass,
 * ...) that maximize or minimize a design quantity of the inner study's run
 * under constraints on others.
 *
 * Method: the constrained coordinate pattern search of inverse/pattern.h
 * (derivative-free; why: see there -- the design quantities are piecewise
 * smooth, a point past pull-in has no value, bounds are exact).  An
 * evaluation runs the inner study at the point into the folder optimum/
 * (study/inverse_run.h) and reads the quantities from its steady.csv and its
 * run summary (the pull-in bracket).  The outputs of an evaluation for the
 * search are [f, g_1, ...]: f the objective (negated to maximize), g_k <= 0
 * the constraints, each divided by its limit's magnitude so that violations
 * of different units add up.  A last run at the optimum with the scenario's
 * plots leaves optimum/ as the optimum's run; then summary.json, path.csv,
 * plots/objective.png and optimized.yaml.  A search that finds no point
 * satisfying every constraint is not an optimum: summary.json keeps the
 * least violating point (feasible false, each constraint's violation),
 * optimum/ its run, no optimized.yaml is written, and the study ends with
 * exit 3 naming the violated constraints (review F15: it exited 0 and
 * printed an "optimum"). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "core/constants.h"
#include "hfdea/status.h"
#include "inverse/pattern.h"
#include "output/plot.h"
#include "output/schema.h"
#include "scenario/scenario.h"
#include "study_io/compare.h"
#include "study/inverse_run.h"
#include "study/study_impl.h"

/* Messages and titles are built in bounded buffers and truncated on purpose
 * when a user writes absurdly long keys, names or paths. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

#define ACTIVE_TOLERANCE 1e-3 /* a constraint within this of its limit (relative) is active */
enum { TEXT = 512, PATH_COLUMNS_MAX = 3 + HFDEA_MAX_INVERSE_PARAMETERS };

typedef struct optimization {
  const hfdea_scenario *s;
  hfdea_rundir *rd;
  hfdea_rundir *view;                      /* rd as a non-writer (inverse_run.h) */
  hfdea_inverse_batch batch;               /* the polls on the points engine     */
  hfdea_console *con;
  const hfdea_run_options *opt;
  hfdea_scenario *base, *run;
  hfdea_bound bounds[HFDEA_MAX_INVERSE_PARAMETERS];
  double x0[HFDEA_MAX_INVERSE_PARAMETERS];
  int m;                                   /* 1 + constraints                     */
  int failures;
  char last_failure[HFDEA_INVERSE_MESSAGE];
  hfdea_pattern_result res;
  double values[1 + HFDEA_MAX_CONSTRAINTS]; /* the quantities at the optimum (SI)  */
  double wall_seconds;
} optimization;

/* ---- the quantities of one run ------------------------------------------------ */

/* Quantity q of a finished run (NaN when the run does not give it). */
static double quantity(const optimization *o, const hfdea_design_quantity *q,
                       const hfdea_inverse_outcome *out) {
  const hfdea_scenario *s = o->s;
  if (!strcmp(q->quantity, "pullin_voltage_V")) {
    if (out->summary.pull_in == HFDEA_PULL_IN_BRACKET)
      return 0.5 * (out->summary.pull_in_voltage[0] + out->summary.pull_in_voltage[1]);
    if (out->summary.pull_in == HFDEA_PULL_IN_FOLD) return out->summary.pull_in_voltage[0];
    return out->status == HFDEA_OK ? s->protocol.max : NAN; /* not reached: its lower bound */
  }
  const hfdea_table *t = &out->table;
  const int cx = hfdea_table_column(t, "voltage_V");
  const int n = cx >= 0 ? hfdea_compare_rising(t, cx) : 0;
  if (n == 0) return NAN;
  const double at = q->has_at ? q->at : t->data[(size_t)(n - 1) * t->n_columns + cx];
  const hfdea_design_quantity_info *qi =
      hfdea_design_quantity_get(hfdea_design_quantity_find(q->quantity));
  if (qi->column) {
    const int cy = hfdea_table_column(t, qi->column);
    return cy >= 0 ? hfdea_compare_at(t, cx, cy, n, at) : NAN;
  }
  const hfdea_geometry *g = &o->run->geometry;
  const double volume = hfdea_study_wall_volume(g);
  if (!strcmp(q->quantity, "electrostatic_energy_density_J_m3")) {
    /* Q V / 2 per volume of the wall, as points.csv's column */
    const int cq = hfdea_table_column(t, "charge_C");
    return cq >= 0 ? 0.5 * hfdea_compare_at(t, cx, cq, n, at) * at / volume : NAN;
  }
  /* work_density_J_m3: the work on the weight per volume of the wall */
  const int cl = hfdea_table_column(t, "length_m");
  const double l = cl >= 0 ? hfdea_compare_at(t, cx, cl, n, at) : NAN;
  const hfdea_run_summary *m = &out->summary;
  return m->hanging_mass * s->load.gravity * (l - m->prestretch * g->length) / volume;
}

/* Outputs [f, g...] of the search from the quantities v (NaN: missing). */
static int search_outputs(const optimization *o, const double *v, double *out) {
  const hfdea_inverse *inv = &o->s->inverse;
  out[0] = inv->objective.goal == HFDEA_GOAL_MAXIMIZE ? -v[0] : v[0];
  for (int k = 0; k < inv->n_constraints; k++) {
    const hfdea_design_quantity *c = &inv->constraint[k];
    double g = -INFINITY;
    if (c->has_min) g = fmax(g, (c->min - v[k + 1]) / (c->min != 0 ? fabs(c->min) : 1.0));
    if (c->has_max) g = fmax(g, (v[k + 1] - c->max) / (c->max != 0 ? fabs(c->max) : 1.0));
    out[k + 1] = g;
  }
  for (int i = 0; i < o->m; i++)
    if (isnan(out[i])) return 0;
  return 1;
}

/* One point: run it, read its quantities into v; *ok 0 when it fails. */
static int evaluate_point(optimization *o, const double *x, int slot, int plots, double *v,
                          int *ok) {
  const hfdea_inverse *inv = &o->s->inverse;
  *ok = 0;
  const int rc = hfdea_inverse_point(o->base, inv, x, o->run, o->last_failure,
                                     sizeof o->last_failure);
  if (rc == HFDEA_INVERSE_INVALID) return HFDEA_OK;
  HFDEA_CALL(rc);
  hfdea_inverse_outcome out;
  char folder[64];
  hfdea_inverse_slot_folder(HFDEA_OPTIMUM_DIR, slot, folder, sizeof folder);
  HFDEA_CALL(hfdea_inverse_run(o->view, folder, o->run, o->opt, plots, 0, &out));
  v[0] = quantity(o, &inv->objective, &out);
  for (int k = 0; k < inv->n_constraints; k++) v[k + 1] = quantity(o, &inv->constraint[k], &out);
  *ok = 1;
  for (int k = 0; k < o->m; k++) *ok &= !isnan(v[k]);
  if (!*ok)
    snprintf(o->last_failure, sizeof o->last_failure, "%s", out.status != HFDEA_OK
             ? out.message : "a quantity's level was not reached");
  hfdea_inverse_outcome_release(&out);
  return HFDEA_OK;
}

/* One evaluation of a batch (study/inverse_run.h): the search's outputs. */
static int batch_point(void *ctx, const double *x, int slot, double *out, int *ok, char *why,
                       size_t why_size) {
  optimization *o = ctx;
  double v[1 + HFDEA_MAX_CONSTRAINTS];
  HFDEA_CALL(evaluate_point(o, x, slot, 0, v, ok));
  if (*ok) *ok = search_outputs(o, v, out);
  if (!*ok) snprintf(why, why_size, "%s", o->last_failure);
  return HFDEA_OK;
}

static int evaluate(void *ctx, int n_points, const double *x, double *out, int *ok) {
  optimization *o = ctx;
  HFDEA_CALL(hfdea_inverse_batch_run(&o->batch, n_points, x, out, ok));
  for (int p = 0; p < n_points; p++) o->failures += !ok[p];
  return HFDEA_OK;
}

static void progress(void *ctx, int iteration, double value, const double *x, int evaluations) {
  optimization *o = ctx;
  char v[TEXT];
  hfdea_inverse_values_text(o->s, &o->s->inverse, x, v, sizeof v);
  const double f = o->s->inverse.objective.goal == HFDEA_GOAL_MAXIMIZE ? -value : value;
  hfdea_console_line(o->con, "%s %3d  %s %-12.6g %s  (%d evaluations)",
                     iteration ? "move " : "start", iteration, o->s->inverse.objective.quantity,
                     f, v, evaluations);
}

/* ---- outputs --------------------------------------------------------------------- */

/* 1 if no point of the search satisfies every constraint. */
static int infeasible(const optimization *o) { return o->res.violation > 0.0; }

/* " V/m": the unit of design quantity `name` after a space, "" for a fraction. */
static const char *unit_suffix(const char *name, char *buf, size_t size) {
  const char *u = hfdea_design_quantity_unit(name);
  snprintf(buf, size, "%s%s", strcmp(u, "1") ? " " : "", strcmp(u, "1") ? u : "");
  return buf;
}

/* How far value v of constraint c is past its limit, in its unit (0: within). */
static double violated_by(const hfdea_design_quantity *c, double v) {
  double d = 0.0;
  if (c->has_min) d = fmax(d, c->min - v);
  if (c->has_max) d = fmax(d, v - c->max);
  return d;
}

static void json_quantity(hfdea_json *j, const hfdea_design_quantity *q, double v, int active) {
  hfdea_json_object(j);
  hfdea_json_key(j, "quantity");
  hfdea_json_string(j, q->quantity);
  if (q->has_at) {
    hfdea_json_key(j, "at_V");
    hfdea_json_number(j, q->at);
  }
  hfdea_json_key(j, "value");
  hfdea_json_number(j, v);
  if (active >= 0) {
    hfdea_json_key(j, "min");
    hfdea_json_number(j, q->has_min ? q->min : NAN);
    hfdea_json_key(j, "max");
    hfdea_json_number(j, q->has_max ? q->max : NAN);
    hfdea_json_key(j, "active");
    hfdea_json_bool(j, active);
    hfdea_json_key(j, "violated_by");
    hfdea_json_number(j, violated_by(q, v));
  }
  hfdea_json_close_object(j);
}

/* 1 if constraint k is at its limit at the optimum (or beyond it). */
static int constraint_active(const optimization *o, int k) {
  return o->res.out[k + 1] > -ACTIVE_TOLERANCE;
}

static void json_parameters(hfdea_json *j, const optimization *o) {
  const hfdea_inverse *inv = &o->s->inverse;
  hfdea_json_key(j, "parameters");
  hfdea_json_array(j);
  for (int p = 0; p < inv->n_parameters; p++) {
    const double x = o->res.x[p];
    hfdea_json_object(j);
    hfdea_json_key(j, "key");
    hfdea_json_string(j, inv->parameter[p].key);
    hfdea_json_key(j, "value");
    hfdea_json_number(j, x);
    hfdea_json_key(j, "start");
    hfdea_json_number(j, o->x0[p]);
    hfdea_json_key(j, "bounds");
    hfdea_json_array(j);
    hfdea_json_number(j, inv->parameter[p].min);
    hfdea_json_number(j, inv->parameter[p].max);
    hfdea_json_close_array(j);
    hfdea_json_key(j, "at_bound");
    hfdea_json_string(j, x <= inv->parameter[p].min ? "min" : x >= inv->parameter[p].max ? "max"
                                                                                       : "none");
    hfdea_json_close_object(j);
  }
  hfdea_json_close_array(j);
}

static void json_optimization(hfdea_json *j, const optimization *o) {
  const hfdea_inverse *inv = &o->s->inverse;
  hfdea_json_key(j, "optimization");
  hfdea_json_object(j);
  hfdea_json_key(j, "method");
  hfdea_json_string(j, "coordinate pattern search in the unit box of the parameters (poll "
                       "-/+ step, step halved after a poll without improvement), constraints "
                       "by the extreme barrier once feasible, total violation before");
  hfdea_json_key(j, "goal");
  hfdea_json_string(j, inv->objective.goal == HFDEA_GOAL_MAXIMIZE ? "maximize" : "minimize");
  hfdea_json_key(j, "stop");
  hfdea_json_string(j, hfdea_pattern_reason_name(o->res.reason));
  hfdea_json_key(j, "final_step");
  hfdea_json_number(j, o->res.step);
  hfdea_json_key(j, "iterations");
  hfdea_json_integer(j, o->res.iterations);
  hfdea_json_key(j, "evaluations");
  hfdea_json_integer(j, o->res.evaluations);
  hfdea_json_key(j, "failed_evaluations");
  hfdea_json_integer(j, o->failures);
  hfdea_json_key(j, "feasible");
  hfdea_json_bool(j, !infeasible(o));
  hfdea_json_key(j, "optimized_scenario");
  if (infeasible(o))
    hfdea_json_null(j); /* not written: no design satisfies the constraints */
  else
    hfdea_json_string(j, HFDEA_FILE_OPTIMIZED);
  json_parameters(j, o);
  hfdea_json_key(j, "objective");
  json_quantity(j, &inv->objective, o->values[0], -1);
  hfdea_json_key(j, "constraints");
  hfdea_json_array(j);
  for (int k = 0; k < inv->n_constraints; k++)
    json_quantity(j, &inv->constraint[k], o->values[k + 1], constraint_active(o, k));
  hfdea_json_close_array(j);
  hfdea_json_key(j, "path");
  hfdea_json_string(j, HFDEA_FILE_OPTIMIZE_PATH);
  hfdea_json_key(j, "optimum_run");
  hfdea_json_string(j, HFDEA_OPTIMUM_DIR);
  hfdea_json_key(j, "wall_seconds");
  hfdea_json_number(j, o->wall_seconds);
  hfdea_json_close_object(j);
}

static int write_summary(FILE *f, void *ctx) {
  const optimization *o = ctx;
  hfdea_json j;
  hfdea_json_begin(&j, f);
  hfdea_summary_head(&j, o->s, infeasible(o) ? HFDEA_EXIT_STOPPED : HFDEA_EXIT_OK);
  json_optimization(&j, o);
  hfdea_console_json_warnings(&j, o->con, 0);
  const int rc = hfdea_summary_scenario(&j, o->s);
  hfdea_json_end(&j);
  return rc == HFDEA_OK && !ferror(f) ? HFDEA_OK : HFDEA_ERR_IO;
}

/* path.csv: every accepted point of the search. */
static int write_path(optimization *o) {
  const hfdea_inverse *inv = &o->s->inverse;
  const char *cols[PATH_COLUMNS_MAX];
  char keys[HFDEA_MAX_INVERSE_PARAMETERS][HFDEA_KEY_COLUMN_LEN]; /* each with its unit */
  cols[0] = "evaluations";
  cols[1] = inv->objective.quantity;
  cols[2] = "violation";
  for (int p = 0; p < inv->n_parameters; p++) {
    hfdea_key_column(o->s, inv->parameter[p].key, keys[p], sizeof keys[p]);
    cols[3 + p] = keys[p];
  }
  const char *units[PATH_COLUMNS_MAX];
  units[0] = "1";
  units[1] = hfdea_design_quantity_unit(inv->objective.quantity);
  units[2] = "1"; /* the constraints' violation, each relative to its limit */
  for (int p = 0; p < inv->n_parameters; p++)
    units[3 + p] = hfdea_key_unit(o->s, inv->parameter[p].key);
  const hfdea_table_spec spec = {cols, units, 3 + inv->n_parameters, -1};
  hfdea_out_table *csv = NULL;
  HFDEA_CALL(hfdea_rundir_table_open(o->rd, HFDEA_FILE_OPTIMIZE_PATH, &spec, HFDEA_TABLE_WHOLE,
                                     &csv));
  int rc = HFDEA_OK;
  for (int k = 0; k < o->res.n_path && rc == HFDEA_OK; k++) {
    const double *out = o->res.path_out + (size_t)k * o->m;
    double row[PATH_COLUMNS_MAX] = {o->res.path_evaluations[k],
                                    inv->objective.goal == HFDEA_GOAL_MAXIMIZE ? -out[0] : out[0],
                                    hfdea_pattern_violation(o->m, out)};
    memcpy(row + 3, o->res.path_x + (size_t)k * inv->n_parameters,
           sizeof(double) * inv->n_parameters);
    rc = hfdea_out_table_row(csv, row, NULL);
  }
  return hfdea_rundir_table_close(o->rd, &csv, rc);
}

/* plots/objective.png: the objective of each accepted point against the
 * evaluations spent. */
static int plot_objective(optimization *o) {
  const int n = o->res.n_path;
  double *x = malloc(sizeof(double) * 2 * (size_t)n);
  if (!x) HFDEA_ERROR(HFDEA_ERR_MEMORY, "objective plot");
  double *y = x + n;
  const int maximize = o->s->inverse.objective.goal == HFDEA_GOAL_MAXIMIZE;
  for (int k = 0; k < n; k++) {
    x[k] = o->res.path_evaluations[k];
    y[k] = (maximize ? -1 : 1) * o->res.path_out[(size_t)k * o->m];
  }
  char title[TEXT], ylabel[TEXT], png[HFDEA_PATH_LEN + 64];
  snprintf(title, sizeof title, "%s: %s of %s", o->s->name, maximize ? "maximizing" : "minimizing",
           o->s->inverse.objective.quantity);
  snprintf(ylabel, sizeof ylabel, "%s (SI)", o->s->inverse.objective.quantity);
  const hfdea_plot_series s = {n, x, y, "accepted points", HFDEA_PLOT_LINE_POINTS,
                               HFDEA_PLOT_AXIS_LEFT, HFDEA_PLOT_COLOR_BLUE, 0, 0};
  const hfdea_plot_spec spec = {.title = title, .x_label = "evaluations", .y_label = ylabel,
                                .series = &s, .n_series = 1};
  int rc = hfdea_study_plot_begin(o->rd, HFDEA_PLOT_OBJECTIVE, png, sizeof png);
  if (rc == HFDEA_OK)
    rc = hfdea_study_plot_commit(o->rd, HFDEA_PLOT_OBJECTIVE, hfdea_plot_lines(&spec, png));
  free(x);
  return rc;
}

static int write_optimized(FILE *f, void *ctx) {
  const optimization *o = ctx;
  char v[TEXT];
  hfdea_inverse_values_text(o->s, &o->s->inverse, o->res.x, v, sizeof v);
  fprintf(f, "# %s at the optimum study optimize found (hfdea %s; %s %s = %.9g, %s):\n#   %s\n"
          "# Written in SI; `hfdea run` it as it is.\n", o->s->name, hfdea_version(),
          o->s->inverse.objective.goal == HFDEA_GOAL_MAXIMIZE ? "maximum" : "minimum",
          o->s->inverse.objective.quantity, o->values[0], hfdea_pattern_reason_name(o->res.reason),
          v);
  HFDEA_CALL(hfdea_scenario_write_yaml(o->run, f));
  return ferror(f) ? HFDEA_ERR_IO : HFDEA_OK;
}

static int report(optimization *o) {
  int rc = write_path(o);
  if (rc == HFDEA_OK) {
    char why[HFDEA_INVERSE_MESSAGE];
    rc = hfdea_inverse_point(o->base, &o->s->inverse, o->res.x, o->run, why, sizeof why);
    if (rc == HFDEA_OK && infeasible(o)) {
      /* no optimized.yaml: the least violating point is not a design */
    } else if (rc == HFDEA_OK) {
      snprintf(o->run->name, sizeof o->run->name, "%.100s-optimized", o->s->name);
      snprintf(o->run->output.directory, sizeof o->run->output.directory, "%.900s-optimized",
               hfdea_rundir_dir(o->rd));
      rc = hfdea_rundir_write(o->rd, HFDEA_FILE_OPTIMIZED, write_optimized, o);
    } else if (rc == HFDEA_INVERSE_INVALID) {
      rc = hfdea_error_push(HFDEA_ERR_INTERNAL, __FILE__, __LINE__, __func__, "%s", why);
    }
  }
  if (rc == HFDEA_OK && hfdea_study_plots_wanted(o->s, o->rd))
    hfdea_study_plot_warn(o->con, plot_objective(o));
  if (rc == HFDEA_OK) rc = hfdea_rundir_write(o->rd, HFDEA_FILE_SUMMARY, write_summary, o);
  return rc;
}

/* ---- the study ------------------------------------------------------------------- */

static int prepare(optimization *o) {
  const hfdea_inverse *inv = &o->s->inverse;
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  if (!d) HFDEA_ERROR(HFDEA_ERR_MEMORY, "optimization");
  const int rc = hfdea_inverse_base(o->s, NULL, 0, &o->base, d);
  hfdea_diagnostics_free(&d);
  HFDEA_CALL(rc);
  o->run = malloc(sizeof *o->run);
  if (!o->run) HFDEA_ERROR(HFDEA_ERR_MEMORY, "optimization");
  o->m = 1 + inv->n_constraints;
  o->batch = (hfdea_inverse_batch){inv->n_parameters, o->m, hfdea_inverse_jobs(o->opt),
                                   batch_point, o, NULL, ""};
  /* every folder a poll may use is the run's before a worker writes one */
  for (int slot = 0; slot < (o->batch.jobs > 1 ? 2 * inv->n_parameters : 1); slot++) {
    char folder[64];
    hfdea_inverse_slot_folder(HFDEA_OPTIMUM_DIR, slot, folder, sizeof folder);
    HFDEA_CALL(hfdea_rundir_add_run(o->rd, folder));
  }
  HFDEA_CALL(hfdea_study_open_view(o->rd, o->s, o->opt, &o->view));
  for (int j = 0; j < inv->n_parameters; j++) {
    const hfdea_inverse_parameter *p = &inv->parameter[j];
    o->bounds[j] = (hfdea_bound){p->min, p->max, p->log};
    HFDEA_CALL(hfdea_scenario_get_number(o->base, p->key, &o->x0[j]));
  }
  return HFDEA_OK;
}

static int search(optimization *o) {
  const hfdea_inverse *inv = &o->s->inverse;
  hfdea_pattern_options po = hfdea_pattern_defaults();
  po.tolerance = inv->tolerance;
  po.max_evaluations = inv->max_evaluations;
  const hfdea_inverse_problem p = {inv->n_parameters, o->m, o->bounds, evaluate, o, progress};
  HFDEA_CALL(hfdea_pattern_search(&p, o->x0, &po, &o->res));
  int ok = 0; /* the optimum's run, with the scenario's plots, stays in optimum/ */
  HFDEA_CALL(evaluate_point(o, o->res.x, 0, o->s->output.plots, o->values, &ok));
  if (!ok) HFDEA_ERROR(HFDEA_ERR_SOLVER, "the run at the optimum failed: %s", o->last_failure);
  return HFDEA_OK;
}

static void console_result(optimization *o) {
  const hfdea_inverse *inv = &o->s->inverse;
  char v[TEXT];
  hfdea_inverse_values_text(o->s, &o->s->inverse, o->res.x, v, sizeof v);
  hfdea_console_line(o->con, "search stopped: %s (step %.3g of each box) after %d evaluations",
                     hfdea_pattern_reason_name(o->res.reason), o->res.step, o->res.evaluations);
  const char *what = infeasible(o) ? "no feasible design; the least violating point:"
                     : inv->objective.goal == HFDEA_GOAL_MAXIMIZE ? "maximum" : "minimum";
  hfdea_console_line(o->con, "  %s %s = %.9g at %s", what, inv->objective.quantity,
                     o->values[0], v);
  for (int k = 0; k < inv->n_constraints; k++) {
    const hfdea_design_quantity *c = &inv->constraint[k];
    const double d = violated_by(c, o->values[k + 1]);
    char past[TEXT] = "", unit[32];
    if (d > 0)
      snprintf(past, sizeof past, " (violated by %.6g%s)", d,
               unit_suffix(c->quantity, unit, sizeof unit));
    hfdea_console_line(o->con, "  constraint %s = %.9g%s", c->quantity, o->values[k + 1],
                       d > 0 ? past : constraint_active(o, k) ? " (active)" : "");
  }
  if (o->res.reason == HFDEA_PATTERN_MAX_EVALUATIONS)
    hfdea_console_warning(o->con, "the search stopped at optimize.max_evaluations (%d) before "
                          "its step reached optimize.tolerance", inv->max_evaluations);
  hfdea_run_summary *m = &o->con->summary;
  m->has_reference = m->has_final = 0;
  m->pull_in = HFDEA_PULL_IN_UNKNOWN;
  if (infeasible(o))
    snprintf(m->note, sizeof m->note, "no feasible design (the least violating point: "
             "summary.json, %s/; no %s)", HFDEA_OPTIMUM_DIR, HFDEA_FILE_OPTIMIZED);
  else
    snprintf(m->note, sizeof m->note, "optimum           %s = %.9g (%s)",
             inv->objective.quantity, o->values[0], HFDEA_FILE_OPTIMIZED);
}

/* The outcome of an infeasible search: HFDEA_ERR_PHYSICS (exit 3) naming
 * every violated constraint by how much, after the outputs are written. */
static int no_feasible_design(const optimization *o) {
  const hfdea_inverse *inv = &o->s->inverse;
  char text[TEXT] = "";
  for (int k = 0; k < inv->n_constraints; k++) {
    const hfdea_design_quantity *c = &inv->constraint[k];
    const double d = violated_by(c, o->values[k + 1]);
    if (!(d > 0)) continue;
    const size_t used = strlen(text);
    char lim[TEXT] = "";
    if (c->has_min) snprintf(lim, sizeof lim, ">= %.6g", c->min);
    if (c->has_max)
      snprintf(lim + strlen(lim), sizeof lim - strlen(lim), "%s<= %.6g", c->has_min ? ", " : "",
               c->max);
    char unit[32];
    snprintf(text + used, sizeof text - used, "%sconstraint %s %s violated by %.6g%s (found "
             "%.9g)", used ? "; " : "", c->quantity, lim, d,
             unit_suffix(c->quantity, unit, sizeof unit), o->values[k + 1]);
  }
  HFDEA_ERROR(HFDEA_ERR_PHYSICS, "no feasible design: %s, at the least violating point of %d "
              "evaluations (summary.json feasible false; its run in %s/; no %s written)", text,
              o->res.evaluations, HFDEA_OPTIMUM_DIR, HFDEA_FILE_OPTIMIZED);
}

int hfdea_study_optimize(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                         const hfdea_run_options *opt) {
  optimization *o = calloc(1, sizeof *o);
  if (!o) HFDEA_ERROR(HFDEA_ERR_MEMORY, "optimization");
  o->s = s, o->rd = rd, o->con = con, o->opt = opt;
  const double start = hfdea_wall_clock();
  int rc = prepare(o);
  if (rc == HFDEA_OK) rc = search(o);
  o->wall_seconds = hfdea_wall_clock() - start;
  if (rc == HFDEA_OK) console_result(o);
  if (rc == HFDEA_OK) rc = report(o);
  if (rc == HFDEA_OK && infeasible(o)) rc = no_feasible_design(o);
  hfdea_pattern_result_free(&o->res);
  hfdea_scenario_free(&o->base);
  const int vrc = hfdea_study_close_view(rd, &o->view);
  if (rc == HFDEA_OK) rc = vrc;
  free(o->run), free(o);
  return rc;
}
