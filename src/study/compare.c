/* compare: measured points scored against a run (see compare.h). */
#include "study/compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"

const char *const hfdea_compare_columns[HFDEA_COMPARE_QUANTITIES] = {
    "axial_strain", "inner_radial_strain", "outer_radial_strain", "thickness_strain"};

static const char VOLTAGE_COLUMN[] = "voltage_V";
static const char TIME_COLUMN[] = "time_s";
static const char STEADY_FILE[] = "steady.csv";
static const char HISTORY_FILE[] = "history.csv";
enum { HEADER_LINE = 1, FIRST_DATA_LINE = 2, WHY_LEN = 1024 };

void hfdea_compare_release(hfdea_compare *c) {
  free(c->x);
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++) free(c->y[q]);
  memset(c, 0, sizeof *c);
}

static int quantity_of(const char *name) {
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++)
    if (!strcmp(name, hfdea_compare_columns[q])) return q;
  return -1;
}

static double cell(const hfdea_table *t, int row, int col) {
  return t->data[(size_t)row * (size_t)t->n_columns + (size_t)col];
}

int hfdea_compare_load(const char *path, hfdea_compare *c, char *why, size_t why_size) {
  memset(c, 0, sizeof *c);
  hfdea_table t;
  if (hfdea_table_read(path, &t) != HFDEA_OK) {
    hfdea_error_clear();
    snprintf(why, why_size, "%s: compare.file: cannot read the measured file", path);
    return HFDEA_ERR_INPUT;
  }
  int rc = HFDEA_OK, ax = -1, col[HFDEA_COMPARE_QUANTITIES] = {-1, -1, -1, -1};
  for (int k = 0; k < t.n_columns && rc == HFDEA_OK; k++) {
    const char *name = t.names[k];
    const int q = quantity_of(name);
    const int is_x = !strcmp(name, VOLTAGE_COLUMN) || !strcmp(name, TIME_COLUMN);
    if (is_x && ax >= 0) {
      snprintf(why, why_size, "%s:%d: compare.file: two abscissa columns (found %s and %s; "
               "expected one of voltage_V or time_s)", path, HEADER_LINE, t.names[ax], name);
      rc = HFDEA_ERR_INPUT;
    } else if (is_x) {
      ax = k;
    } else if (q >= 0 && col[q] >= 0) {
      snprintf(why, why_size, "%s:%d: compare.file: column %s twice", path, HEADER_LINE, name);
      rc = HFDEA_ERR_INPUT;
    } else if (q >= 0) {
      col[q] = k;
    } else {
      snprintf(why, why_size, "%s:%d: compare.file: unknown column '%s' (expected voltage_V or "
               "time_s and any of axial_strain, inner_radial_strain, outer_radial_strain, "
               "thickness_strain)", path, HEADER_LINE, name);
      rc = HFDEA_ERR_INPUT;
    }
  }
  int n_cols = 0;
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++) n_cols += col[q] >= 0;
  if (rc == HFDEA_OK && ax < 0) {
    snprintf(why, why_size, "%s:%d: compare.file: no abscissa column (found %d column%s; "
             "expected a column voltage_V or time_s)", path, HEADER_LINE, t.n_columns,
             t.n_columns == 1 ? "" : "s");
    rc = HFDEA_ERR_INPUT;
  } else if (rc == HFDEA_OK && n_cols == 0) {
    snprintf(why, why_size, "%s:%d: compare.file: no strain column (expected any of axial_strain, "
             "inner_radial_strain, outer_radial_strain, thickness_strain)", path, HEADER_LINE);
    rc = HFDEA_ERR_INPUT;
  }
  if (rc == HFDEA_OK) {
    c->history = !strcmp(t.names[ax], TIME_COLUMN);
    c->x = malloc(sizeof(double) * (size_t)(t.n_rows ? t.n_rows : 1));
    for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++) {
      c->has[q] = col[q] >= 0;
      if (c->has[q]) c->y[q] = malloc(sizeof(double) * (size_t)(t.n_rows ? t.n_rows : 1));
      if (c->has[q] && !c->y[q]) rc = HFDEA_ERR_MEMORY;
    }
    if (!c->x) rc = HFDEA_ERR_MEMORY;
    if (rc == HFDEA_ERR_MEMORY) snprintf(why, why_size, "%s: out of memory", path);
  }
  int numbers = 0;
  for (int r = 0; r < t.n_rows && rc == HFDEA_OK; r++) {
    int any = 0;
    for (int k = 0; k < t.n_columns; k++) any |= isfinite(cell(&t, r, k));
    if (!any) continue; /* blank or comment line */
    const double x = cell(&t, r, ax);
    if (!isfinite(x)) {
      snprintf(why, why_size, "%s:%d: compare.file: %s: not a number (expected the %s of the "
               "point)", path,
               r + FIRST_DATA_LINE, t.names[ax], c->history ? "time in s" : "voltage in V");
      rc = HFDEA_ERR_INPUT;
      break;
    }
    c->x[c->n] = x;
    for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++)
      if (c->has[q]) {
        const double y = cell(&t, r, col[q]);
        c->y[q][c->n] = isfinite(y) ? y : NAN;
        numbers += isfinite(y) != 0;
      }
    c->n++;
  }
  if (rc == HFDEA_OK && numbers == 0) {
    snprintf(why, why_size, "%s: compare.file: no numeric data (found %d data row%s; expected "
             "rows such as 2000,0.041 under the header)", path, c->n, c->n == 1 ? "" : "s");
    rc = HFDEA_ERR_INPUT;
  }
  hfdea_table_free(&t);
  if (rc != HFDEA_OK) hfdea_compare_release(c);
  return rc;
}

int hfdea_compare_check(const hfdea_scenario *s) {
  if (!s->has_compare) return HFDEA_OK;
  char why[WHY_LEN];
  hfdea_compare c;
  if (hfdea_compare_load(s->compare_file, &c, why, sizeof why) != HFDEA_OK)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s (scenario %s)", why, s->source_path);
  const int history = c.history;
  hfdea_compare_release(&c);
  if (s->study == HFDEA_STUDY_SWEEP || s->study == HFDEA_STUDY_FREQUENCY_RESPONSE)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: compare.file: a %s has no strain curve to score "
                "(found study %s; expected study static or transient)", s->source_path,
                s->study == HFDEA_STUDY_SWEEP ? "sweep" : "frequency response",
                hfdea_study_name(s->study));
  if (history && s->study != HFDEA_STUDY_TRANSIENT)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s:1: compare.file: a time_s column is compared with "
                "history.csv (found study %s; expected study transient, or a voltage_V column)",
                s->compare_file, hfdea_study_name(s->study));
  return HFDEA_OK;
}

int hfdea_compare_score_table(const hfdea_compare *c, const hfdea_table *sim,
                              hfdea_compare_score score[HFDEA_COMPARE_QUANTITIES]) {
  const int cx = hfdea_table_column(sim, c->history ? TIME_COLUMN : VOLTAGE_COLUMN);
  if (cx < 0)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "the simulated table has no %s column",
                c->history ? TIME_COLUMN : VOLTAGE_COLUMN);
  /* the rising branch: the rows up to the first one that does not increase */
  int n = sim->n_rows > 0 ? 1 : 0;
  while (n < sim->n_rows && cell(sim, n, cx) > cell(sim, n - 1, cx)) n++;
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++) {
    hfdea_compare_score *sc = &score[q];
    *sc = (hfdea_compare_score){0, 0, NAN, NAN, NAN, NAN};
    if (!c->has[q]) continue;
    const int cy = hfdea_table_column(sim, hfdea_compare_columns[q]);
    if (cy < 0)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "the simulated table has no %s column",
                  hfdea_compare_columns[q]);
    double sum2 = 0.0;
    for (int i = 0; i < c->n; i++) {
      const double x = c->x[i], y = c->y[q][i];
      if (!isfinite(y)) continue;
      if (n == 0 || x < cell(sim, 0, cx) || x > cell(sim, n - 1, cx)) {
        sc->skipped++;
        continue;
      }
      int k = 0; /* the segment [k, k+1] holding x */
      while (k + 2 < n && x > cell(sim, k + 1, cx)) k++;
      double ys;
      if (n == 1) {
        ys = cell(sim, 0, cy);
      } else {
        const double x0 = cell(sim, k, cx), x1 = cell(sim, k + 1, cx);
        const double w = (x - x0) / (x1 - x0);
        ys = (1.0 - w) * cell(sim, k, cy) + w * cell(sim, k + 1, cy);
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

void hfdea_compare_summary(hfdea_json *j, const hfdea_scenario *s, const char *dir) {
  if (!s->has_compare) return;
  hfdea_json_key(j, "compare");
  hfdea_json_object(j);
  hfdea_json_key(j, "file");
  hfdea_json_string(j, s->compare_file);
  char why[WHY_LEN], path[HFDEA_PATH_LEN + 32];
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
  int rc = hfdea_output_path(path, sizeof path, dir, file);
  if (rc == HFDEA_OK) rc = hfdea_table_read(path, &t);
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
