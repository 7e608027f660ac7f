/* compare: measured points scored against a run (see compare.h). */
#include "study_io/compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/csv_read.h"
#include "output/rundir.h"
#include "output/schema.h"

const char *const hfdea_compare_columns[HFDEA_COMPARE_QUANTITIES] = {HFDEA_STRAIN_COLUMN_NAMES};

static const char VOLTAGE_COLUMN[] = HFDEA_COL_VOLTAGE;
static const char TIME_COLUMN[] = HFDEA_COL_TIME;
static const char STEADY_FILE[] = HFDEA_FILE_STEADY;
static const char HISTORY_FILE[] = HFDEA_FILE_HISTORY;
enum { WHY_LEN = 1024 };

void hfdea_compare_release(hfdea_compare *c) {
  free(c->x);
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++) free(c->y[q]);
  memset(c, 0, sizeof *c);
}

/* The measured file's columns (csv_read.h): the strains at their plot
 * quantity's index, then the two abscissae. */
enum { COMPARE_VOLTAGE = HFDEA_COMPARE_QUANTITIES, COMPARE_TIME, COMPARE_COLUMNS };
static const hfdea_data_quantity compare_quantities_[COMPARE_COLUMNS] = {
    {"axial_strain", HFDEA_DIM_NONE, HFDEA_DATA_BLANK, NULL},
    {"inner_radial_strain", HFDEA_DIM_NONE, HFDEA_DATA_BLANK, NULL},
    {"outer_radial_strain", HFDEA_DIM_NONE, HFDEA_DATA_BLANK, NULL},
    {"thickness_strain", HFDEA_DIM_NONE, HFDEA_DATA_BLANK, NULL},
    [COMPARE_VOLTAGE] = {"voltage", HFDEA_DIM_VOLTAGE, 0, NULL},
    [COMPARE_TIME] = {"time", HFDEA_DIM_TIME, 0, NULL}};
static const hfdea_data_spec compare_spec_ = {"voltage_V,axial_strain", compare_quantities_,
                                              COMPARE_COLUMNS, 0};

/* The abscissa column of t (into c), or an error. */
static int compare_abscissa(hfdea_compare *c, const hfdea_data_table *t) {
  char v[256], tm[256];
  const int cv = hfdea_data_find(t, COMPARE_VOLTAGE, 0), ct = hfdea_data_find(t, COMPARE_TIME, 0);
  if (cv >= 0 && ct >= 0) /* exit2: compare-two-abscissae */
    return hfdea_data_error(t, -1, cv > ct ? cv : ct, "a second abscissa (found '%s' and '%s'; "
                            "expected one voltage or one time column)", t->columns[cv].header,
                            t->columns[ct].header);
  if (cv < 0 && ct < 0) /* exit2: compare-no-abscissa */
    return hfdea_data_error(t, -1, -1, "no abscissa column (found %d column%s; expected %s, or "
                            "%s)", t->n_columns, t->n_columns == 1 ? "" : "s",
                            hfdea_data_expected(&compare_spec_, COMPARE_VOLTAGE, v, sizeof v),
                            hfdea_data_expected(&compare_spec_, COMPARE_TIME, tm, sizeof tm));
  const int ax = cv >= 0 ? cv : ct;
  c->history = ct >= 0;
  c->header_line = t->header_line;
  c->abscissa_column = t->columns[ax].column;
  snprintf(c->abscissa, sizeof c->abscissa, "%s", t->columns[ax].header);
  return ax;
}

/* The measured points of a read table into c. */
static int compare_fill(hfdea_compare *c, const hfdea_data_table *t) {
  const int ax = compare_abscissa(c, t);
  if (ax < 0) return ax;
  int col[HFDEA_COMPARE_QUANTITIES], n_cols = 0;
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++) {
    col[q] = hfdea_data_find(t, q, 0);
    n_cols += col[q] >= 0;
  }
  if (n_cols == 0) /* exit2: compare-no-strain */
    return hfdea_data_error(t, -1, -1, "no strain column (found only '%s'; expected any of "
                            "axial_strain, inner_radial_strain, outer_radial_strain, "
                            "thickness_strain, as fractions or with _pct)", c->abscissa);
  const size_t n = (size_t)(t->n_rows ? t->n_rows : 1);
  c->x = malloc(sizeof(double) * n);
  if (!c->x) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s: %d rows", t->path, t->n_rows);
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++) {
    c->has[q] = col[q] >= 0;
    if (c->has[q] && !(c->y[q] = malloc(sizeof(double) * n)))
      HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s: %d rows", t->path, t->n_rows);
  }
  int numbers = 0;
  for (int r = 0; r < t->n_rows; r++, c->n++) {
    c->x[r] = hfdea_data_value(t, r, ax);
    for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++)
      if (c->has[q]) numbers += !isnan(c->y[q][r] = hfdea_data_value(t, r, col[q]));
  }
  if (numbers == 0) /* exit2: compare-no-data */
    return hfdea_data_error(t, -1, -1, "no measured number (found %d data row%s; expected rows "
                            "such as 2000,0.041 under the header)", t->n_rows,
                            t->n_rows == 1 ? "" : "s");
  return HFDEA_OK;
}

int hfdea_compare_load(const char *path, hfdea_compare *c, char *why, size_t why_size) {
  memset(c, 0, sizeof *c);
  hfdea_data_table t;
  int rc = hfdea_data_read(path, &compare_spec_, &t);
  if (rc == HFDEA_OK) rc = compare_fill(c, &t);
  hfdea_data_free(&t);
  if (rc == HFDEA_OK) return HFDEA_OK;
  snprintf(why, why_size, "%s", hfdea_error_message());
  hfdea_error_clear();
  hfdea_compare_release(c);
  return rc == HFDEA_ERR_MEMORY ? rc : HFDEA_ERR_INPUT; /* exit2: sink (the sites above) */
}

int hfdea_compare_check(const hfdea_scenario *s) {
  if (!s->has_compare) return HFDEA_OK;
  char why[WHY_LEN];
  hfdea_compare c;
  const int rc = hfdea_compare_load(s->compare_file, &c, why, sizeof why);
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "%s", why); /* exit2: sink (compare_fill, the reader) */
  const hfdea_compare m = c; /* the abscissa, for the messages below */
  hfdea_compare_release(&c);
  if (s->study == HFDEA_STUDY_SWEEP || s->study == HFDEA_STUDY_FREQUENCY_RESPONSE)
    /* exit2: compare-study */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: compare.file: a %s has no strain curve to score "
                "(found study %s; expected study static or transient)", s->source_path,
                s->study == HFDEA_STUDY_SWEEP ? "sweep" : "frequency response",
                hfdea_study_name(s->study));
  if (m.history && s->study != HFDEA_STUDY_TRANSIENT) /* exit2: compare-time-static */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s:%d:%d: column '%s': a time is compared with history.csv, "
                "which only a transient study writes (found study %s; expected study transient, "
                "or a voltage column)", s->compare_file, m.header_line, m.abscissa_column,
                m.abscissa, hfdea_study_name(s->study));
  return HFDEA_OK;
}

static double cell(const hfdea_table *t, int row, int col) {
  return t->data[(size_t)row * (size_t)t->n_columns + (size_t)col];
}

int hfdea_compare_rising(const hfdea_table *sim, int cx) {
  int n = sim->n_rows > 0 ? 1 : 0;
  while (n < sim->n_rows && cell(sim, n, cx) > cell(sim, n - 1, cx)) n++;
  return n;
}

double hfdea_compare_at(const hfdea_table *sim, int cx, int cy, int n, double x) {
  if (n == 0 || x < cell(sim, 0, cx) || x > cell(sim, n - 1, cx)) return NAN;
  if (n == 1) return cell(sim, 0, cy);
  int k = 0; /* the segment [k, k+1] holding x */
  while (k + 2 < n && x > cell(sim, k + 1, cx)) k++;
  const double x0 = cell(sim, k, cx), x1 = cell(sim, k + 1, cx);
  const double w = (x - x0) / (x1 - x0);
  return (1.0 - w) * cell(sim, k, cy) + w * cell(sim, k + 1, cy);
}

int hfdea_compare_score_table(const hfdea_compare *c, const hfdea_table *sim,
                              hfdea_compare_score score[HFDEA_COMPARE_QUANTITIES]) {
  const int cx = hfdea_table_column(sim, c->history ? TIME_COLUMN : VOLTAGE_COLUMN);
  if (cx < 0)
    /* exit2: after-run (summary.json: compare.error) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "the simulated table has no %s column",
                c->history ? TIME_COLUMN : VOLTAGE_COLUMN);
  const int n = hfdea_compare_rising(sim, cx); /* the rising branch */
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++) {
    hfdea_compare_score *sc = &score[q];
    *sc = (hfdea_compare_score){0, 0, NAN, NAN, NAN, NAN};
    if (!c->has[q]) continue;
    const int cy = hfdea_table_column(sim, hfdea_compare_columns[q]);
    if (cy < 0)
      /* exit2: after-run (summary.json: compare.error) */
      HFDEA_ERROR(HFDEA_ERR_INPUT, "the simulated table has no %s column",
                  hfdea_compare_columns[q]);
    double sum2 = 0.0;
    for (int i = 0; i < c->n; i++) {
      const double x = c->x[i], y = c->y[q][i];
      if (!isfinite(y)) continue;
      const double ys = hfdea_compare_at(sim, cx, cy, n, x);
      if (isnan(ys)) {
        sc->skipped++;
        continue;
      }
      const double d = ys - y;
      sum2 += d * d;
      if (sc->n == 0 || fabs(d) > sc->max_abs) {
        sc->max_abs = fabs(d);
        sc->max_at = x;
        sc->max_signed = d;
      }
      sc->n++;
    }
    if (sc->n > 0) sc->rms = sqrt(sum2 / sc->n);
  }
  return HFDEA_OK;
}

void hfdea_compare_summary(hfdea_json *j, const hfdea_scenario *s, const hfdea_rundir *rd) {
  if (!s->has_compare) return;
  hfdea_json_key(j, "compare");
  hfdea_json_object(j);
  hfdea_json_key(j, "file");
  hfdea_json_string(j, s->compare_file);
  char why[WHY_LEN];
  hfdea_compare c;
  if (hfdea_compare_load(s->compare_file, &c, why, sizeof why) != HFDEA_OK) {
    hfdea_json_key(j, "error");
    hfdea_json_string(j, why);
    hfdea_json_close_object(j);
    return;
  }
  const char *file = c.history ? HISTORY_FILE : STEADY_FILE;
  hfdea_json_key(j, "abscissa");
  hfdea_json_string(j, c.history ? TIME_COLUMN : VOLTAGE_COLUMN);
  hfdea_json_key(j, "simulated");
  hfdea_json_string(j, file);
  hfdea_json_key(j, "deviation");
  hfdea_json_string(j, "simulated - measured, the simulated curve interpolated linearly");
  hfdea_table t;
  int rc = hfdea_rundir_read_table(rd, file, &t);
  hfdea_compare_score score[HFDEA_COMPARE_QUANTITIES];
  if (rc == HFDEA_OK) {
    rc = hfdea_compare_score_table(&c, &t, score);
    hfdea_table_free(&t);
  }
  if (rc != HFDEA_OK) {
    hfdea_json_key(j, "error");
    hfdea_json_string(j, hfdea_error_message());
    hfdea_error_clear();
  } else {
    hfdea_json_key(j, "columns");
    hfdea_json_object(j);
    for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++) {
      if (!c.has[q]) continue;
      hfdea_json_key(j, hfdea_compare_columns[q]);
      hfdea_json_object(j);
      hfdea_json_key(j, "n");
      hfdea_json_integer(j, score[q].n);
      hfdea_json_key(j, "skipped");
      hfdea_json_integer(j, score[q].skipped);
      hfdea_json_key(j, "rms");
      hfdea_json_number(j, score[q].rms);
      hfdea_json_key(j, "max_abs");
      hfdea_json_number(j, score[q].max_abs);
      hfdea_json_key(j, c.history ? "max_at_time_s" : "max_at_voltage_V");
      hfdea_json_number(j, score[q].max_at);
      hfdea_json_key(j, "max_deviation");
      hfdea_json_number(j, score[q].max_signed);
      hfdea_json_close_object(j);
    }
    hfdea_json_close_object(j);
  }
  hfdea_compare_release(&c);
  hfdea_json_close_object(j);
}
