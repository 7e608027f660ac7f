/* A sweep's tables (sweep_impl.h): points.csv, one row per point with its
 * swept values, status and design quantities (the columns named by
 * hfdea_sweep_columns, src/scenario/sweep_columns.c), and sweep.csv, every
 * steady row of every point.  Both are written whole (a temporary renamed
 * into place) from the gathered outcomes, in point order.
 *
 * What the quantities are, per point: the top level is the steady row of
 * the highest voltage the point reached (the first such row); a report_at
 * level is the first row at that voltage (the way up of an up-and-down
 * staircase); empty when the point did not reach it.
 * electrostatic_energy_density_J_m3 is the electrostatic energy Q V / 2 per unit volume of the wall (the
 * undeformed wall pi (ro^2 - ri^2) L: the volume the material keeps). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "hfdea/status.h"
#include "output/out_table.h"
#include "output/output.h"
#include "output/schema.h"
#include "study/sweep_impl.h"

#define LEVEL_MATCH_REL 1e-9 /* 1: a row is at a report_at voltage within this, relative */
#define HALF 0.5             /* the 1/2 of the energy Q V / 2 */

/* The steady columns each design quantity is read from (hfdea_sweep_quantity
 * order; energy density: the charge, see energy_density). */
static const char *const quantity_columns[HFDEA_SWEEP_Q_COUNT] = {
    "axial_strain",  "inner_radial_strain", "outer_radial_strain", "blocked_force_N",
    "capacitance_F", "max_field_V_m",       "charge_C"};

static int column_of(const hfdea_sweep_outcome *o, const char *name) {
  for (int c = 0; c < o->n_columns; c++)
    if (!strcmp(o->names[c], name)) return c;
  return -1;
}

/* The row of the top level (-1) or of report_at voltage v, or -1. */
static int level_row(const hfdea_sweep_outcome *o, int cv, int top, double v) {
  int best = -1;
  for (int r = 0; r < o->n_rows && cv >= 0; r++) {
    const double x = hfdea_sweep_cell(o, r, cv);
    if (top) {
      if (best < 0 || x > hfdea_sweep_cell(o, best, cv)) best = r;
    } else if (fabs(x - v) <= LEVEL_MATCH_REL * fmax(fabs(v), 1.0)) {
      return r;
    }
  }
  return best;
}


static double quantity_at(const hfdea_scenario *run, const hfdea_sweep_outcome *o, int row,
                          hfdea_sweep_quantity q) {
  if (row < 0) return NAN;
  const int c = column_of(o, quantity_columns[q]);
  if (c < 0) return NAN;
  const double x = hfdea_sweep_cell(o, row, c);
  if (q != HFDEA_SWEEP_Q_ENERGY) return x;
  const int cv = column_of(o, "voltage_V");
  return cv < 0 ? NAN : HALF * x * hfdea_sweep_cell(o, row, cv) / hfdea_study_wall_volume(&run->geometry);
}

/* The result columns' values of one point into v; NaN where the point has
 * none (a level it did not reach, no pull-in).
 *   run  in  the point's scenario (for the wall volume of the energy density) */
static void point_values(const hfdea_scenario *run, const hfdea_sweep_outcome *o,
                         const hfdea_sweep_column *cols, int n_cols, double *v) {
  const int cv = column_of(o, "voltage_V");
  const int top = level_row(o, cv, 1, 0.0);
  const int located = o->value[HFDEA_PV_LOCATED] == 1.0;
  static const int pullin_strain[3] = {HFDEA_PV_AXIAL, HFDEA_PV_INNER, HFDEA_PV_OUTER};
  for (int k = 0; k < n_cols; k++) {
    const hfdea_sweep_column *c = &cols[k];
    switch (c->kind) {
      case HFDEA_SWEEP_COL_PULLIN_VOLTAGE:
        v[k] = located ? o->value[HFDEA_PV_VOLTAGE] : NAN;
        break;
      case HFDEA_SWEEP_COL_PULLIN_STRAIN:
        v[k] = located && c->quantity <= HFDEA_SWEEP_Q_OUTER
                   ? o->value[pullin_strain[c->quantity]] : NAN;
        break;
      case HFDEA_SWEEP_COL_TOP_VOLTAGE:
        v[k] = top >= 0 ? hfdea_sweep_cell(o, top, cv) : NAN;
        break;
      case HFDEA_SWEEP_COL_LEVEL: {
        const int row = c->level < 0 ? top
                                     : level_row(o, cv, 0, run->sweep.report_at[c->level]);
        v[k] = quantity_at(run, o, row, c->quantity);
        break;
      }
    }
  }
}

int hfdea_sweep_values_build(const hfdea_scenario *s, const hfdea_sweep_outcome *o, int n,
                             hfdea_sweep_values *out) {
  memset(out, 0, sizeof *out);
  out->cols = malloc(sizeof *out->cols * HFDEA_SWEEP_MAX_COLUMNS);
  if (out->cols) out->n_cols = hfdea_sweep_columns(s, out->cols, HFDEA_SWEEP_MAX_COLUMNS);
  out->v = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1) * (size_t)(out->n_cols + 1));
  hfdea_scenario *run = malloc(sizeof *run);
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  int rc = out->cols && out->v && run && diag
               ? HFDEA_OK
               : HFDEA_RECORD(HFDEA_ERR_MEMORY, "points.csv");
  out->n_points = n;
  for (int i = 0; i < n && rc == HFDEA_OK; i++) {
    rc = hfdea_sweep_point_scenario(s, i, run, diag);
    if (rc == HFDEA_OK)
      point_values(run, &o[i], out->cols, out->n_cols, out->v + (size_t)i * out->n_cols);
  }
  free(run);
  hfdea_diagnostics_free(&diag);
  if (rc != HFDEA_OK) hfdea_sweep_values_free(out);
  return rc;
}

void hfdea_sweep_values_free(hfdea_sweep_values *t) {
  free(t->cols);
  free(t->v);
  memset(t, 0, sizeof *t);
}

/* The swept keys' column names, each with its unit (hfdea_key_column). */
typedef struct key_columns {
  char name[HFDEA_MAX_SWEEP_KEYS][HFDEA_KEY_COLUMN_LEN];
} key_columns;

static void key_columns_of(const hfdea_scenario *s, key_columns *kc) {
  for (int k = 0; k < hfdea_sweep_key_count(s) && k < HFDEA_MAX_SWEEP_KEYS; k++)
    hfdea_key_column(s, hfdea_sweep_key(s, k), kc->name[k], sizeof kc->name[k]);
}

/* The header of points.csv: point, the keys, status, the result columns. */
static const char **points_header(const hfdea_scenario *s, const hfdea_sweep_values *t,
                                  const key_columns *kc, int *n) {
  const int nk = hfdea_sweep_key_count(s);
  *n = 2 + nk + t->n_cols;
  const char **names = malloc(sizeof *names * (size_t)*n);
  if (!names) return NULL;
  names[0] = "point";
  for (int k = 0; k < nk; k++) names[1 + k] = kc->name[k];
  names[1 + nk] = "status";
  for (int c = 0; c < t->n_cols; c++) names[2 + nk + c] = t->cols[c].name;
  return names;
}

/* Their units: point and status none, a key its SI unit, a result column
 * from its name's suffix (hfdea_sweep_column_unit). */
static const char **points_units(const hfdea_scenario *s, const hfdea_sweep_values *t, int n) {
  const char **units = malloc(sizeof *units * (size_t)n);
  if (!units) return NULL;
  const int nk = hfdea_sweep_key_count(s);
  units[0] = "1";
  for (int k = 0; k < nk; k++) units[1 + k] = hfdea_key_unit(s, hfdea_sweep_key(s, k));
  units[1 + nk] = "";
  for (int c = 0; c < t->n_cols; c++) units[2 + nk + c] = hfdea_sweep_column_unit(&t->cols[c]);
  return units;
}

int hfdea_sweep_write_points(const hfdea_scenario *s, hfdea_rundir *rd,
                             const hfdea_sweep_outcome *o, const hfdea_sweep_values *t) {
  int width = 0;
  key_columns kc;
  key_columns_of(s, &kc);
  const char **names = points_header(s, t, &kc, &width);
  const char **units = names ? points_units(s, t, width) : NULL;
  double *row = units ? malloc(sizeof(double) * (size_t)width) : NULL;
  int rc = row ? HFDEA_OK : HFDEA_RECORD(HFDEA_ERR_MEMORY, "points.csv");
  const int nk = hfdea_sweep_key_count(s);
  const hfdea_table_spec spec = {names, units, width, 1 + nk};
  hfdea_out_table *csv = NULL;
  if (rc == HFDEA_OK)
    rc = hfdea_rundir_table_open(rd, HFDEA_FILE_POINTS, &spec, HFDEA_TABLE_WHOLE, &csv);
  if (rc == HFDEA_OK) hfdea_out_table_blank_nan(csv);
  for (int i = 0; i < t->n_points && rc == HFDEA_OK; i++) {
    row[0] = i + 1;
    for (int k = 0; k < nk; k++) row[1 + k] = hfdea_sweep_value(s, i, k);
    row[1 + nk] = 0.0; /* the status text */
    memcpy(row + 2 + nk, t->v + (size_t)i * t->n_cols, sizeof(double) * (size_t)t->n_cols);
    rc = hfdea_out_table_row(csv, row, hfdea_point_status_name(o[i].status));
  }
  rc = hfdea_rundir_table_close(rd, &csv, rc);
  free(row);
  free(units);
  free(names);
  return rc;
}

int hfdea_sweep_write_levels(const hfdea_scenario *s, hfdea_rundir *rd,
                             const hfdea_sweep_outcome *o, int n) {
  int first = -1;
  for (int i = 0; i < n && first < 0; i++)
    if (o[i].n_rows > 0) first = i;
  if (first < 0) return HFDEA_OK; /* no level anywhere: no table */
  const int nk = hfdea_sweep_key_count(s), nc = o[first].n_columns;
  const char *names[HFDEA_MAX_SWEEP_KEYS + HFDEA_SWEEP_MAX_STEADY];
  const char *units[HFDEA_MAX_SWEEP_KEYS + HFDEA_SWEEP_MAX_STEADY];
  double row[HFDEA_MAX_SWEEP_KEYS + HFDEA_SWEEP_MAX_STEADY];
  key_columns kc;
  key_columns_of(s, &kc);
  for (int k = 0; k < nk; k++) {
    names[k] = kc.name[k];
    units[k] = hfdea_key_unit(s, hfdea_sweep_key(s, k));
  }
  for (int c = 0; c < nc; c++) {
    names[nk + c] = o[first].names[c];
    units[nk + c] = hfdea_steady_unit(names[nk + c]);
  }
  const hfdea_table_spec spec = {names, units, nk + nc, -1};
  hfdea_out_table *csv = NULL;
  HFDEA_CALL(hfdea_rundir_table_open(rd, HFDEA_FILE_SWEEP, &spec, HFDEA_TABLE_WHOLE, &csv));
  int rc = HFDEA_OK;
  for (int i = 0; i < n && rc == HFDEA_OK; i++) {
    if (o[i].n_rows == 0) continue;
    if (o[i].n_columns != nc) { /* every point's steady.csv has the one layout */
      rc = HFDEA_RECORD(HFDEA_ERR_INTERNAL, "point %d has %d steady columns, point %d has %d", i + 1,
                            o[i].n_columns, first + 1, nc);
      break;
    }
    for (int k = 0; k < nk; k++) row[k] = hfdea_sweep_value(s, i, k);
    for (int r = 0; r < o[i].n_rows && rc == HFDEA_OK; r++) {
      for (int c = 0; c < nc; c++) row[nk + c] = hfdea_sweep_cell(&o[i], r, c);
      rc = hfdea_out_table_row(csv, row, NULL);
    }
  }
  return hfdea_rundir_table_close(rd, &csv, rc);
}
