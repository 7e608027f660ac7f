/* What study calibrate writes (see calibrate_impl.h): summary.json with the
 * member "calibration", residuals.csv (one row per measured point),
 * plots/calibration-N.png (per file: measured points and the fitted run,
 * residuals below) and calibrated.yaml (the scenario with the fitted values,
 * its own output directory, ready for `hfdea run`).  Everything through the
 * run directory, whole files written atomically. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/plot.h"
#include "output/schema.h"
#include "study/calibrate_impl.h"
#include "study_io/compare.h"
#include "study/study_impl.h"

/* Messages and titles are built in bounded buffers and truncated on purpose
 * when a user writes absurdly long keys, names or paths. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

static const char METHOD[] =
    "bounded Levenberg-Marquardt: logistic transform of each box (of ln x with log: true), "
    "forward-difference Jacobians, steps from the SVD of the column-scaled Jacobian";
enum { PLOT_WIDTH = 1500, PLOT_HEIGHT = 1000, TEXT = 256 };
#define STRAIN_PERCENT 100.0 /* strains are drawn in % */
#define KILO 1e3             /* voltages in kV            */

/* ---- summary.json ------------------------------------------------------------ */

static void json_parameters(hfdea_json *j, const hfdea_calibration *c) {
  const hfdea_inverse *inv = &c->s->inverse;
  hfdea_json_key(j, "parameters");
  hfdea_json_array(j);
  for (int k = 0; k < inv->n_parameters; k++) {
    const hfdea_inverse_parameter *p = &inv->parameter[k];
    hfdea_json_object(j);
    hfdea_json_key(j, "key");
    hfdea_json_string(j, p->key);
    hfdea_json_key(j, "value");
    hfdea_json_number(j, c->fit.x[k]);
    hfdea_json_key(j, "start");
    hfdea_json_number(j, c->x0[k]);
    hfdea_json_key(j, "std_error");
    hfdea_json_number(j, c->stats.std_error[k]);
    hfdea_json_key(j, "ci95");
    hfdea_json_array(j);
    hfdea_json_number(j, c->stats.ci_lo[k]);
    hfdea_json_number(j, c->stats.ci_hi[k]);
    hfdea_json_close_array(j);
    hfdea_json_key(j, "interval");
    hfdea_json_string(j, p->log ? "symmetric in ln(value)" : "symmetric");
    hfdea_json_key(j, "bounds");
    hfdea_json_array(j);
    hfdea_json_number(j, p->min);
    hfdea_json_number(j, p->max);
    hfdea_json_close_array(j);
    hfdea_json_close_object(j);
  }
  hfdea_json_close_array(j);
}

static void json_matrix(hfdea_json *j, const char *name, const double *a, int n) {
  hfdea_json_key(j, name);
  hfdea_json_array(j);
  for (int r = 0; r < n; r++) {
    hfdea_json_array(j);
    for (int k = 0; k < n; k++) hfdea_json_number(j, a[r * n + k]);
    hfdea_json_close_array(j);
  }
  hfdea_json_close_array(j);
}

/* The near-singular directions, by the keys taking part. */
static void json_identifiability(hfdea_json *j, const hfdea_calibration *c) {
  const hfdea_fit_stats *st = &c->stats;
  hfdea_json_key(j, "identifiability");
  hfdea_json_object(j);
  hfdea_json_key(j, "identifiable");
  hfdea_json_bool(j, st->n_weak == 0);
  hfdea_json_key(j, "threshold");
  hfdea_json_number(j, HFDEA_IDENTIFIABLE_RATIO);
  hfdea_json_key(j, "singular_values");
  hfdea_json_array(j);
  for (int k = 0; k < st->n; k++) hfdea_json_number(j, st->singular[k]);
  hfdea_json_close_array(j);
  hfdea_json_key(j, "warnings");
  hfdea_json_array(j);
  for (int w = 0; w < st->n_weak; w++) {
    char text[1024], keys[768] = "";
    size_t used = 0;
    for (int k = 0; k < st->n; k++)
      if (st->weak_members[w] & (1u << k))
        used += (size_t)snprintf(keys + used, used < sizeof keys ? sizeof keys - used : 0,
                                 "%s%s", used ? ", " : "", c->s->inverse.parameter[k].key);
    snprintf(text, sizeof text, "the data do not determine a combination of %s (singular "
             "value %.3g of the largest, below %g): fix one of them or add data that "
             "separate them", keys, st->weak_ratio[w], HFDEA_IDENTIFIABLE_RATIO);
    hfdea_json_string(j, text);
  }
  hfdea_json_close_array(j);
  hfdea_json_close_object(j);
}

static void json_path(hfdea_json *j, const hfdea_calibration *c) {
  const int n = c->s->inverse.n_parameters;
  hfdea_json_key(j, "path");
  hfdea_json_array(j);
  for (int k = 0; k < c->fit.n_path; k++) {
    hfdea_json_object(j);
    hfdea_json_key(j, "sum_of_squares");
    hfdea_json_number(j, c->fit.path_cost[k]);
    hfdea_json_key(j, "values");
    hfdea_json_array(j);
    for (int p = 0; p < n; p++) hfdea_json_number(j, c->fit.path_x[(size_t)k * n + p]);
    hfdea_json_close_array(j);
    hfdea_json_close_object(j);
  }
  hfdea_json_close_array(j);
  hfdea_json_key(j, "starts");
  hfdea_json_array(j);
  for (int k = 0; k < c->fit.n_starts; k++) {
    const hfdea_lm_start *st = &c->fit.starts[k];
    hfdea_json_object(j);
    hfdea_json_key(j, "sum_of_squares");
    hfdea_json_number(j, st->failed ? NAN : st->cost);
    hfdea_json_key(j, "stop");
    hfdea_json_string(j, st->failed ? "the model fails at this start"
                                    : hfdea_lm_reason_name(st->reason));
    hfdea_json_key(j, "values");
    hfdea_json_array(j);
    for (int p = 0; p < n; p++) hfdea_json_number(j, st->x[p]);
    hfdea_json_close_array(j);
    hfdea_json_close_object(j);
  }
  hfdea_json_close_array(j);
}

static void json_data(hfdea_json *j, const hfdea_calibration *c) {
  hfdea_json_key(j, "data");
  hfdea_json_array(j);
  for (int i = 0; i < c->n_sets; i++) {
    const hfdea_calibrate_set *d = &c->sets[i];
    char folder[32];
    snprintf(folder, sizeof folder, HFDEA_CALIBRATE_DATA_FORMAT, i + 1);
    hfdea_json_object(j);
    hfdea_json_key(j, "file");
    hfdea_json_string(j, c->s->inverse.data[i].file);
    hfdea_json_key(j, "abscissa");
    hfdea_json_string(j, d->history ? "time_s" : "voltage_V");
    hfdea_json_key(j, "study");
    hfdea_json_string(j, hfdea_study_name(d->scenario->study));
    hfdea_json_key(j, "points");
    hfdea_json_integer(j, d->n_residuals);
    hfdea_json_key(j, "measured_sigma");
    hfdea_json_bool(j, d->measured_sigma);
    hfdea_json_key(j, "fitted_run");
    hfdea_json_string(j, folder);
    hfdea_json_close_object(j);
  }
  hfdea_json_close_array(j);
}

static void json_calibration(hfdea_json *j, const hfdea_calibration *c) {
  const hfdea_fit_stats *st = &c->stats;
  hfdea_json_key(j, "calibration");
  hfdea_json_object(j);
  hfdea_json_key(j, "method");
  hfdea_json_string(j, METHOD);
  if (c->fit_status != HFDEA_OK) {
    hfdea_json_key(j, "error");
    hfdea_json_string(j, c->failure);
  } else {
    hfdea_json_key(j, "stop");
    hfdea_json_object(j);
    hfdea_json_key(j, "reason");
    hfdea_json_string(j, hfdea_lm_reason_name(c->fit.reason));
    hfdea_json_key(j, "text");
    hfdea_json_string(j, hfdea_lm_reason_text(c->fit.reason));
    hfdea_json_close_object(j);
    hfdea_json_key(j, "iterations");
    hfdea_json_integer(j, c->fit.iterations);
    hfdea_json_key(j, "evaluations");
    hfdea_json_integer(j, c->fit.evaluations);
    hfdea_json_key(j, "failed_evaluations");
    hfdea_json_integer(j, c->failures);
    json_parameters(j, c);
    hfdea_json_key(j, "residuals");
    hfdea_json_integer(j, st->m);
    hfdea_json_key(j, "degrees_of_freedom");
    hfdea_json_integer(j, st->dof);
    hfdea_json_key(j, "sum_of_squares");
    hfdea_json_number(j, st->sum_squares);
    hfdea_json_key(j, "residual_variance");
    hfdea_json_number(j, st->residual_variance);
    hfdea_json_key(j, "covariance_basis");
    hfdea_json_string(j, st->measured_sigma ? "measured sigma: (J^T J)^-1, normal quantile"
                                            : "residual variance: s^2 (J^T J)^-1, Student t "
                                              "quantile");
    hfdea_json_key(j, "interval_quantile");
    hfdea_json_number(j, st->quantile);
    json_matrix(j, "correlation", st->correlation, st->n);
    hfdea_json_key(j, "condition_number");
    hfdea_json_number(j, st->condition_number);
    json_identifiability(j, c);
    json_path(j, c);
  }
  json_data(j, c);
  hfdea_json_key(j, "wall_seconds");
  hfdea_json_number(j, c->wall_seconds);
  hfdea_json_close_object(j);
}

static int write_summary(FILE *f, void *ctx) {
  const hfdea_calibration *c = ctx;
  hfdea_json j;
  hfdea_json_begin(&j, f);
  hfdea_summary_head(&j, c->s, hfdea_status_exit_code(c->fit_status));
  json_calibration(&j, c);
  hfdea_console_json_warnings(&j, c->con, 0);
  const int rc = hfdea_summary_scenario(&j, c->s);
  hfdea_json_end(&j);
  return rc == HFDEA_OK && !ferror(f) ? HFDEA_OK : HFDEA_ERR_IO;
}

/* ---- residuals.csv --------------------------------------------------------------- */

/* The unit residuals.csv gives a column whose rows hold different
 * quantities (files of strains and of forces). */
#define MIXED_UNIT "mixed"

/* The unit every measured row shares (abscissa: of the files' abscissae),
 * or MIXED_UNIT. */
static const char *common_unit(const hfdea_calibration *c, int abscissa) {
  const char *unit = NULL;
  for (int i = 0; i < c->n_sets; i++) {
    const hfdea_calibrate_set *d = &c->sets[i];
    for (int q = 0; q < (abscissa ? 1 : d->n_columns); q++) {
      const char *u = abscissa ? hfdea_calibrate_abscissa_unit(d->history)
                               : hfdea_calibrate_quantity_unit(d->quantity[q]);
      if (unit && strcmp(unit, u)) return MIXED_UNIT;
      unit = u;
    }
  }
  return unit ? unit : "1";
}

/* Column `base` named with unit u as every other table's ("measured_C");
 * bare for a fraction ("1") or rows of several units (the quantity column
 * names each row's: "charge_C"). */
static void unit_name(char *buf, size_t size, const char *base, const char *u) {
  if (!strcmp(u, "1") || !strcmp(u, MIXED_UNIT)) {
    snprintf(buf, size, "%s", base);
    return;
  }
  snprintf(buf, size, "%s_%s", base, u);
  for (char *p = buf; *p; p++)
    if (*p == '/') *p = '_'; /* V/m -> V_m, as max_field_V_m */
}

static int write_residuals(hfdea_calibration *c) {
  enum { N_COLS = 8, NAME_LEN = 48 };
  static const char *const base[N_COLS] = {"data", "quantity", "abscissa", "measured",
                                           "simulated", "deviation", "sigma", "residual"};
  const char *y = common_unit(c, 0), *x = common_unit(c, 1);
  /* a residual is divided by its sigma when the files give one */
  const char *const units[N_COLS] = {"1", "", x, y, y, y, y, c->measured_sigma ? "1" : y};
  char names[N_COLS][NAME_LEN];
  const char *cols[N_COLS];
  for (int i = 0; i < N_COLS; i++) {
    if (i == 2 && strcmp(x, MIXED_UNIT)) /* one kind of abscissa: voltage_V or time_s */
      snprintf(names[i], NAME_LEN, "%s_%s", strcmp(x, "s") ? "voltage" : "time", x);
    else if (i >= 3)
      unit_name(names[i], NAME_LEN, base[i], units[i]);
    else
      snprintf(names[i], NAME_LEN, "%s", base[i]);
    cols[i] = names[i];
  }
  const hfdea_table_spec spec = {cols, units, N_COLS, 1};
  hfdea_out_table *csv = NULL;
  HFDEA_CALL(hfdea_rundir_table_open(c->rd, HFDEA_FILE_RESIDUALS, &spec, HFDEA_TABLE_WHOLE,
                                     &csv));
  hfdea_out_table_blank_nan(csv); /* no sigma column: blank, as "not measured" elsewhere */
  int rc = HFDEA_OK, k = 0;
  for (int i = 0; i < c->n_sets && rc == HFDEA_OK; i++) {
    const hfdea_calibrate_set *d = &c->sets[i];
    for (int q = 0; q < d->n_columns && rc == HFDEA_OK; q++)
      for (int r = 0; r < d->n_rows && rc == HFDEA_OK; r++) {
        if (isnan(d->y[q][r])) continue;
        const double sim = c->simulated[k], sg = d->sigma[q] ? d->sigma[q][r] : NAN;
        const double row[8] = {i + 1, 0, d->x[r], d->y[q][r], sim, sim - d->y[q][r], sg,
                               c->fit.r[k]};
        /* the quantity as steady.csv or history.csv names it, its unit with it */
        rc = hfdea_out_table_row(csv, row,
                                 hfdea_calibrate_simulated_column(d->quantity[q], d->history));
        k++;
      }
  }
  return hfdea_rundir_table_close(c->rd, &csv, rc);
}

/* ---- the plots ------------------------------------------------------------------- */

static double display_scale(int q) { return q < 4 ? STRAIN_PERCENT : 1.0; }

/* Measured points, the fitted run's curve and the residuals of file i. */
static int draw_set(const hfdea_calibration *c, int i, const hfdea_table *t, int offset,
                    const char *png) {
  const hfdea_calibrate_set *d = &c->sets[i];
  const double xs = d->history ? 1.0 : 1.0 / KILO;
  const int cx = hfdea_table_column(t, d->history ? "time_s" : "voltage_V");
  const int n = cx >= 0 ? hfdea_compare_rising(t, cx) : 0;
  double *buf = malloc(sizeof(double) * (size_t)(3 * d->n_rows + 2 * n + 2) * d->n_columns);
  if (!buf || n == 0) {
    free(buf);
    HFDEA_ERROR(buf ? HFDEA_ERR_INTERNAL : HFDEA_ERR_MEMORY, "plot of data file %d", i + 1);
  }
  hfdea_plot_series s[2 * HFDEA_CALIBRATE_MAX_COLUMNS], res[HFDEA_CALIBRATE_MAX_COLUMNS];
  char labels[2 * HFDEA_CALIBRATE_MAX_COLUMNS][TEXT];
  memset(s, 0, sizeof s);
  memset(res, 0, sizeof res);
  double *p = buf;
  for (int q = 0, k = offset; q < d->n_columns; q++) {
    const int cy = hfdea_table_column(t, hfdea_calibrate_simulated_column(d->quantity[q],
                                                                         d->history));
    const double ys = display_scale(d->quantity[q]);
    const hfdea_plot_color color = (hfdea_plot_color)(HFDEA_PLOT_COLOR_BLUE + q % 9);
    double *mx = p, *my = p + d->n_rows, *rr = p + 2 * d->n_rows, *fx = p + 3 * d->n_rows,
           *fy = fx + n;
    int nm = 0;
    for (int r = 0; r < d->n_rows; r++) {
      if (isnan(d->y[q][r])) continue;
      mx[nm] = d->x[r] * xs, my[nm] = d->y[q][r] * ys;
      rr[nm++] = (c->simulated[k++] - d->y[q][r]) * ys;
    }
    for (int r = 0; r < n; r++)
      fx[r] = t->data[(size_t)r * t->n_columns + cx] * xs,
      fy[r] = cy >= 0 ? t->data[(size_t)r * t->n_columns + cy] * ys : NAN;
    p = fy + n;
    snprintf(labels[2 * q], TEXT, "%s (measured)", d->header[q]);
    snprintf(labels[2 * q + 1], TEXT, "fitted");
    s[2 * q] = (hfdea_plot_series){nm, mx, my, labels[2 * q], HFDEA_PLOT_POINTS,
                                   HFDEA_PLOT_AXIS_LEFT, color, 0, q % 4};
    s[2 * q + 1] = (hfdea_plot_series){n, fx, fy, labels[2 * q + 1], HFDEA_PLOT_LINE,
                                       HFDEA_PLOT_AXIS_LEFT, color, 0, 0};
    res[q] = (hfdea_plot_series){nm, mx, rr, NULL, HFDEA_PLOT_LINE_POINTS, HFDEA_PLOT_AXIS_LEFT,
                                 color, 0, q % 4};
  }
  char title[TEXT], sub[TEXT];
  const char *base = strrchr(c->s->inverse.data[i].file, '/');
  snprintf(title, sizeof title, "%s: calibration against %s", c->s->name,
           base ? base + 1 : c->s->inverse.data[i].file);
  snprintf(sub, sizeof sub, "measured points and the run at the fitted values (strains in %%, "
           "other quantities in SI); below: fitted - measured");
  const hfdea_plot_mark zero = {.horizontal = 1, .at = 0.0, .color = HFDEA_PLOT_COLOR_GREY};
  hfdea_plot_spec panels[2];
  memset(panels, 0, sizeof panels);
  panels[0] = (hfdea_plot_spec){.title = title, .subtitle = sub, .y_label = "value",
                                .series = s, .n_series = 2 * d->n_columns,
                                .legend = HFDEA_PLOT_LEGEND_OUTSIDE};
  panels[1] = (hfdea_plot_spec){.x_label = d->history ? "time (s)" : "voltage (kV)",
                                .y_label = "fitted - measured", .series = res,
                                .n_series = d->n_columns, .legend = HFDEA_PLOT_LEGEND_NONE,
                                .marks = &zero, .n_marks = 1};
  const int rc = hfdea_plot_panels(panels, 2, PLOT_WIDTH, PLOT_HEIGHT, png);
  free(buf);
  return rc;
}

static int plot_set(const hfdea_calibration *c, int i, int offset) {
  char file[64], png[HFDEA_PATH_LEN + 64], rel[64], path[HFDEA_PATH_LEN + 64];
  snprintf(file, sizeof file, HFDEA_PLOT_CALIBRATION_FORMAT, i + 1);
  snprintf(rel, sizeof rel, HFDEA_CALIBRATE_DATA_FORMAT "/%s", i + 1,
           c->sets[i].history ? HFDEA_FILE_HISTORY : HFDEA_FILE_STEADY);
  hfdea_table t;
  HFDEA_CALL(hfdea_rundir_path(c->rd, rel, path, sizeof path));
  HFDEA_CALL(hfdea_table_read(path, &t));
  int rc = hfdea_study_plot_begin(c->rd, file, png, sizeof png);
  if (rc == HFDEA_OK) rc = hfdea_study_plot_commit(c->rd, file, draw_set(c, i, &t, offset, png));
  hfdea_table_free(&t);
  return rc;
}

/* ---- calibrated.yaml --------------------------------------------------------------- */

typedef struct calibrated {
  const hfdea_calibration *c;
  hfdea_scenario *s;
} calibrated;

static int write_calibrated(FILE *f, void *ctx) {
  const calibrated *k = ctx;
  const hfdea_calibration *c = k->c;
  fprintf(f, "# %s with the values study calibrate fitted (hfdea %s; %s, sum of squares "
          "%.6g):\n", c->s->name, hfdea_version(), hfdea_lm_reason_name(c->fit.reason),
          c->fit.cost);
  for (int j = 0; j < c->s->inverse.n_parameters; j++) {
    char t[512];
    hfdea_calibration_parameter_text(c, j, t, sizeof t);
    fprintf(f, "#   %s\n", t);
  }
  fprintf(f, "# Written in SI; `hfdea run` it as it is.\n");
  HFDEA_CALL(hfdea_scenario_write_yaml(k->s, f));
  return ferror(f) ? HFDEA_ERR_IO : HFDEA_OK;
}

/* The calibration's scenario, its inner study, with the fitted values and
 * its own name and output directory. */
static int save_calibrated(const hfdea_calibration *c) {
  hfdea_scenario *base = NULL;
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  if (!d) HFDEA_ERROR(HFDEA_ERR_MEMORY, "calibrated scenario");
  int rc = hfdea_inverse_base(c->s, NULL, 0, &base, d);
  hfdea_diagnostics_free(&d);
  HFDEA_CALL(rc);
  char why[HFDEA_INVERSE_MESSAGE];
  calibrated k = {c, malloc(sizeof *k.s)};
  rc = k.s ? hfdea_inverse_point(base, &c->s->inverse, c->fit.x, k.s, why, sizeof why)
           : HFDEA_ERR_MEMORY;
  if (rc == HFDEA_OK) {
    snprintf(k.s->name, sizeof k.s->name, "%.100s-calibrated", c->s->name);
    snprintf(k.s->output.directory, sizeof k.s->output.directory, "%.900s-calibrated",
             hfdea_rundir_dir(c->rd));
    rc = hfdea_rundir_write(c->rd, HFDEA_FILE_CALIBRATED, write_calibrated, &k);
  } else if (rc == HFDEA_INVERSE_INVALID) {
    rc = hfdea_error_push(HFDEA_ERR_INTERNAL, __FILE__, __LINE__, __func__, "the fitted "
                          "values make an invalid scenario: %s", why);
  }
  free(k.s);
  hfdea_scenario_free(&base);
  return rc;
}

int hfdea_calibration_report(hfdea_calibration *c) {
  int rc = HFDEA_OK;
  if (c->fit_status == HFDEA_OK) {
    rc = write_residuals(c);
    if (rc == HFDEA_OK) rc = save_calibrated(c);
    for (int i = 0, offset = 0; rc == HFDEA_OK && hfdea_study_plots_wanted(c->s, c->rd) &&
                              i < c->n_sets; i++) {
      hfdea_study_plot_warn(c->con, plot_set(c, i, offset));
      offset += c->sets[i].n_residuals;
    }
  }
  const int src = hfdea_rundir_write(c->rd, HFDEA_FILE_SUMMARY, write_summary, c);
  return rc == HFDEA_OK ? src : rc;
}
