/* The measured files of a calibration (see calibrate_data.h). */
#include "study/calibrate_data.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/csv_read.h"
#include "study_io/compare.h"
#include "study/inverse_run.h"
#include "study/study_impl.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum { WHY_LEN = 1024 };

/* The measured quantities, then the two abscissae, and the simulated
 * columns each is compared with (steady.csv, history.csv; NULL: none). */
enum { N_MEASURED = 12, CAL_VOLTAGE = N_MEASURED, CAL_TIME, CAL_COLUMNS };
#define BS (HFDEA_DATA_BLANK | HFDEA_DATA_SIGMA)
static const hfdea_data_quantity quantities_[CAL_COLUMNS] = {
    {"axial_strain", HFDEA_DIM_NONE, BS, NULL},
    {"inner_radial_strain", HFDEA_DIM_NONE, BS, NULL},
    {"outer_radial_strain", HFDEA_DIM_NONE, BS, NULL},
    {"thickness_strain", HFDEA_DIM_NONE, BS, NULL},
    {"length", HFDEA_DIM_LENGTH, BS, NULL},
    {"charge", HFDEA_DIM_CHARGE, BS, NULL},
    {"capacitance", HFDEA_DIM_CAPACITANCE, BS, NULL},
    {"current", HFDEA_DIM_CURRENT, BS, NULL},
    {"blocked_force", HFDEA_DIM_FORCE, BS, NULL},
    {"clamp_force", HFDEA_DIM_FORCE, BS, NULL},
    {"hold_force", HFDEA_DIM_FORCE, BS, NULL},
    {"max_field", HFDEA_DIM_FIELD, BS, NULL},
    [CAL_VOLTAGE] = {"voltage", HFDEA_DIM_VOLTAGE, 0, NULL},
    [CAL_TIME] = {"time", HFDEA_DIM_TIME, 0, NULL}};
static const char *const columns_[N_MEASURED][2] = {
    {"axial_strain", "axial_strain"}, {"inner_radial_strain", "inner_radial_strain"},
    {"outer_radial_strain", "outer_radial_strain"}, {"thickness_strain", "thickness_strain"},
    {"length_m", "length_m"}, {"charge_C", "charge_C"}, {"capacitance_F", "capacitance_F"},
    {NULL, "current_A"}, {"blocked_force_N", NULL}, {"clamp_force_N", "clamp_force_N"},
    {"hold_force_N", "hold_force_N"}, {"max_field_V_m", "max_field_V_m"}};
static const hfdea_data_spec spec_ = {"voltage_kV,axial_strain_pct,sigma_axial_strain_pct",
                                      quantities_, CAL_COLUMNS, 0};

const char *hfdea_calibrate_quantity_name(int q) {
  return q >= 0 && q < N_MEASURED ? quantities_[q].name : "?";
}
const char *hfdea_calibrate_quantity_unit(int q) {
  if (q < 0 || q >= CAL_COLUMNS) return "1";
  const hfdea_dimension d = quantities_[q].dim;
  return d == HFDEA_DIM_NONE ? "1" : hfdea_dimension_si_unit(d);
}

const char *hfdea_calibrate_abscissa_unit(int history) {
  return hfdea_calibrate_quantity_unit(history ? CAL_TIME : CAL_VOLTAGE);
}

const char *hfdea_calibrate_simulated_column(int q, int history) {
  return q >= 0 && q < N_MEASURED ? columns_[q][history != 0] : NULL;
}

void hfdea_calibrate_set_release(hfdea_calibrate_set *d) {
  hfdea_scenario_free(&d->scenario);
  free(d->x);
  for (int c = 0; c < HFDEA_CALIBRATE_MAX_COLUMNS; c++) free(d->y[c]), free(d->sigma[c]);
  memset(d, 0, sizeof *d);
}

/* The abscissa column of t into d, or an error. */
static int read_abscissa(hfdea_calibrate_set *d, const hfdea_data_table *t) {
  char v[256], tm[256];
  const int cv = hfdea_data_find(t, CAL_VOLTAGE, 0), ct = hfdea_data_find(t, CAL_TIME, 0);
  if ((cv >= 0) == (ct >= 0)) /* exit2: calibrate-abscissa */
    return hfdea_data_error(t, -1, cv > ct ? cv : ct, "%s (found %d column%s; expected one "
                            "of %s or %s)", cv >= 0 ? "a second abscissa" : "no abscissa "
                            "column", t->n_columns, t->n_columns == 1 ? "" : "s",
                            hfdea_data_expected(&spec_, CAL_VOLTAGE, v, sizeof v),
                            hfdea_data_expected(&spec_, CAL_TIME, tm, sizeof tm));
  const int ax = cv >= 0 ? cv : ct;
  d->history = ct >= 0;
  snprintf(d->abscissa, sizeof d->abscissa, "%s", t->columns[ax].header);
  return ax;
}

/* A measured column c of t into d (its values and uncertainties). */
static int read_column(hfdea_calibrate_set *d, const hfdea_data_table *t, int c) {
  const int q = t->columns[c].quantity, k = d->n_columns, cs = hfdea_data_find(t, q, 1);
  if (!hfdea_calibrate_simulated_column(q, d->history)) /* exit2: calibrate-column */
    return hfdea_data_error(t, -1, c, "not in %s (found '%s' with a %s abscissa; expected a "
                            "quantity that %s has)", d->history ? "history.csv" : "steady.csv",
                            t->columns[c].header, d->history ? "time" : "voltage",
                            d->history ? "a transient's history" : "every level");
  const size_t n = (size_t)(t->n_rows ? t->n_rows : 1);
  d->quantity[k] = q;
  snprintf(d->header[k], sizeof d->header[k], "%s", t->columns[c].header);
  d->y[k] = malloc(sizeof(double) * n);
  d->sigma[k] = cs >= 0 ? malloc(sizeof(double) * n) : NULL;
  if (!d->y[k] || (cs >= 0 && !d->sigma[k])) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s", t->path);
  d->n_columns++;
  int all_sigma = 1;
  for (int r = 0; r < t->n_rows; r++) {
    d->y[k][r] = hfdea_data_value(t, r, c);
    if (isnan(d->y[k][r])) continue;
    d->n_residuals++;
    const double sg = cs >= 0 ? hfdea_data_value(t, r, cs) : NAN;
    if (cs >= 0) d->sigma[k][r] = sg;
    all_sigma &= cs >= 0;
    if (cs >= 0 && !(sg > 0)) /* exit2: calibrate-sigma */
      return hfdea_data_error(t, r, cs, "not a positive uncertainty (found %g; expected sigma "
                              "> 0 beside every measured value)", sg);
  }
  d->measured_sigma &= all_sigma;
  return HFDEA_OK;
}

/* The measured points of a read table into d. */
static int read_points(hfdea_calibrate_set *d, const hfdea_data_table *t) {
  const int ax = read_abscissa(d, t);
  if (ax < 0) return ax;
  d->x = malloc(sizeof(double) * (size_t)(t->n_rows ? t->n_rows : 1));
  if (!d->x) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s", t->path);
  d->n_rows = t->n_rows;
  for (int r = 0; r < t->n_rows; r++) d->x[r] = hfdea_data_value(t, r, ax);
  d->measured_sigma = 1;
  for (int c = 0; c < t->n_columns; c++) {
    if (c == ax || t->columns[c].sigma || t->columns[c].quantity < 0) continue;
    if (d->n_columns == HFDEA_CALIBRATE_MAX_COLUMNS) break; /* (N_MEASURED columns at most) */
    HFDEA_CALL(read_column(d, t, c));
  }
  if (d->n_residuals == 0) /* exit2: calibrate-no-data */
    return hfdea_data_error(t, -1, -1, "no measured number (found %d data row%s and %d "
                            "measured column%s; expected rows such as 2,4.1 under a header "
                            "such as %s)", t->n_rows, t->n_rows == 1 ? "" : "s", d->n_columns,
                            d->n_columns == 1 ? "" : "s", spec_.example);
  return HFDEA_OK;
}

/* "file:line:col: " of an item (a location from --set: "--set calibrate.data: "). */
static void where(const hfdea_scenario *s, hfdea_source_loc loc, char *buf, size_t size) {
  if (loc.line > 0)
    snprintf(buf, size, "%s:%d:%d: ", s->source_path, loc.line, loc.column);
  else
    snprintf(buf, size, "--set calibrate.data: ");
}

/* The loader's message m without the "file:line:col: " of the scenario's
 * written-out text (its lines are not the user's file's). */
static const char *without_text_location(const hfdea_scenario *s, const char *m) {
  const char *name = s->source_path[0] ? s->source_path : "scenario.yaml";
  const size_t n = strlen(name);
  int line, col, used = 0;
  if (strncmp(m, name, n) || sscanf(m + n, ":%d:%d: %n", &line, &col, &used) != 2 || !used)
    return m;
  return m + n + used;
}

/* The file's scenario; a loader error is reported at the set: value that
 * caused it (its message begins "--set KEY: "), else at the item. */
static int build_scenario(const hfdea_scenario *s, hfdea_calibrate_set *d) {
  const hfdea_calibrate_data *cd = &s->inverse.data[d->index];
  const char *sets[HFDEA_MAX_DATA_SETS];
  for (int j = 0; j < cd->n_set; j++) sets[j] = cd->set[j];
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  if (!diag) HFDEA_ERROR(HFDEA_ERR_MEMORY, "diagnostics");
  const int rc = hfdea_inverse_base(s, sets, cd->n_set, &d->scenario, diag);
  if (rc == HFDEA_OK || hfdea_diagnostics_count(diag) == 0) { /* exit2: sink (the loader) */
    hfdea_diagnostics_free(&diag);
    return rc;
  }
  hfdea_error_clear();
  const char *m = without_text_location(s, hfdea_diagnostics_message(diag, 0));
  hfdea_source_loc loc = cd->loc;
  char at[HFDEA_PATH_LEN + 64], path[2 * HFDEA_KEY_LEN];
  snprintf(path, sizeof path, "calibrate.data[%d]", d->index);
  for (int j = 0; j < cd->n_set; j++) {
    const size_t kl = strcspn(cd->set[j], "=");
    if (!strncmp(m, "--set ", 6) && !strncmp(m + 6, cd->set[j], kl) && m[6 + kl] == ':') {
      loc = cd->set_loc[j];
      snprintf(path, sizeof path, "calibrate.data[%d].set.%.*s", d->index, (int)kl, cd->set[j]);
      m += 6 + kl + 2; /* the loader's own "--set KEY: " prefix */
    }
  }
  where(s, loc, at, sizeof at);
  char msg[WHY_LEN];
  snprintf(msg, sizeof msg, "%s%s: this file's scenario is invalid: %s", at, path, m);
  hfdea_diagnostics_free(&diag);
  HFDEA_ERROR(HFDEA_ERR_INPUT, "%s", msg); /* exit2: calibrate-data-scenario */
}

/* The file's abscissa and study agree, and its study can run. */
static int check_study(const hfdea_scenario *s, const hfdea_calibrate_set *d) {
  const hfdea_scenario *ds = d->scenario;
  if (d->history && ds->study != HFDEA_STUDY_TRANSIENT) {
    char at[HFDEA_PATH_LEN + 64];
    where(s, s->inverse.data[d->index].loc, at, sizeof at);
    /* exit2: calibrate-time-static */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%scalibrate.data[%d]: column '%s': a time is compared with "
                "history.csv, which only a transient study writes (found study %s; expected "
                "set: {study: transient} or calibrate.inner_study: transient)", at, d->index,
                d->abscissa, hfdea_study_name(ds->study));
  }
  HFDEA_CALL(hfdea_study_can_run(ds, ds->study));
  return HFDEA_OK;
}

int hfdea_calibrate_set_load(const hfdea_scenario *s, int i, hfdea_calibrate_set *d) {
  memset(d, 0, sizeof *d);
  d->index = i;
  d->weight = s->inverse.data[i].weight;
  hfdea_data_table t;
  int rc = hfdea_data_read(s->inverse.data[i].file, &spec_, &t);
  if (rc == HFDEA_OK) rc = read_points(d, &t);
  hfdea_data_free(&t);
  if (rc == HFDEA_OK) rc = build_scenario(s, d);
  if (rc == HFDEA_OK) rc = check_study(s, d);
  if (rc == HFDEA_ERR_IO) /* exit2: sink (the reader) */
    rc = hfdea_error_push(HFDEA_ERR_INPUT, __FILE__, __LINE__, __func__, "%s",
                          hfdea_error_message());
  return rc;
}

int hfdea_calibrate_residuals(const hfdea_calibrate_set *d, const hfdea_table *sim, double *r,
                              double *simulated) {
  const int cx = hfdea_table_column(sim, d->history ? "time_s" : "voltage_V");
  if (cx < 0) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "the simulated table has no abscissa");
  const int n = hfdea_compare_rising(sim, cx);
  const double w = sqrt(d->weight);
  int k = 0;
  for (int c = 0; c < d->n_columns; c++) {
    const int cy = hfdea_table_column(sim, hfdea_calibrate_simulated_column(d->quantity[c],
                                                                           d->history));
    if (cy < 0) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "the simulated table has no %s", d->header[c]);
    for (int row = 0; row < d->n_rows; row++) {
      const double y = d->y[c][row];
      if (isnan(y)) continue;
      const double ys = hfdea_compare_at(sim, cx, cy, n, d->x[row]);
      if (isnan(ys)) return HFDEA_INVERSE_INVALID;
      if (simulated) simulated[k] = ys;
      r[k++] = w * (ys - y) / (d->sigma[c] ? d->sigma[c][row] : 1.0);
    }
  }
  return HFDEA_OK;
}
