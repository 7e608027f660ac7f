/* A sweep's figures of its points.csv columns (sweep_impl.h,
 * hfdea_sweep_plot_maps): for each sweep.map column a map over a grid of
 * two keys (output/plot.h: hfdea_plot_map, one cell per point) or a line
 * over one key, drawn from the values points.csv holds.  The keys are shown
 * in the units the scenario wrote them in, the quantities in readable ones
 * (kV, %, pF, MV/m, mN, kJ/m^3); the title names the scenario and the
 * quantity, the subtitle the held radius and the points' statuses; a point
 * that pulled in is crossed (map) or ringed (line). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/plot.h"
#include "output/schema.h"
#include "study/sweep_impl.h"

enum { LABEL_LEN = 256, LOG_SPAN = 10 }; /* keys spanning more than this ratio: log axis */

/* How a design quantity is shown. */
typedef struct shown {
  const char *what, *unit;
  double scale; /* displayed = SI x scale */
} shown;

static const shown quantities[HFDEA_SWEEP_Q_COUNT] = {
    {"axial strain", "%", 100.0},       {"inner radial strain", "%", 100.0},
    {"outer radial strain", "%", 100.0}, {"blocked force", "mN", 1e3},
    {"capacitance", "pF", 1e12},        {"max field", "MV/m", 1e-6},
    {"energy density", "kJ/m³", 1e-3}};
#define KILO 1e-3 /* V -> kV */

/* The label and scale of result column c. */
static double column_label(const hfdea_scenario *s, const hfdea_sweep_column *c, char *buf,
                           size_t n) {
  switch (c->kind) {
    case HFDEA_SWEEP_COL_PULLIN_VOLTAGE: snprintf(buf, n, "pull-in voltage (kV)"); return KILO;
    case HFDEA_SWEEP_COL_TOP_VOLTAGE: snprintf(buf, n, "highest level reached (kV)"); return KILO;
    case HFDEA_SWEEP_COL_PULLIN_STRAIN:
      snprintf(buf, n, "%s at the pull-in (%%)", quantities[c->quantity].what);
      return quantities[c->quantity].scale;
    case HFDEA_SWEEP_COL_LEVEL: break;
  }
  const shown *q = &quantities[c->quantity];
  if (c->level < 0) snprintf(buf, n, "%s at the highest level (%s)", q->what, q->unit);
  else snprintf(buf, n, "%s at %.4g kV (%s)", q->what, s->sweep.report_at[c->level] * KILO,
                q->unit);
  return q->scale;
}

/* Key k's axis label ("inner_radius (um)") and the scale of its values. */
static double key_label(const hfdea_scenario *s, int k, char *buf, size_t n) {
  double si = 1.0;
  const char *unit = hfdea_sweep_key_unit(s, k, &si), *key = hfdea_sweep_key(s, k);
  const char *dot = strchr(key, '.');
  if (unit[0]) snprintf(buf, n, "%s (%s)", dot ? dot + 1 : key, unit);
  else snprintf(buf, n, "%s", dot ? dot + 1 : key);
  return 1.0 / si;
}

/* "wall_thickness held at 93 um; 12 points: 8 ok, 4 pullin" */
static void subtitle(const hfdea_scenario *s, const hfdea_sweep_outcome *o, int n, char *buf,
                     size_t size) {
  int count[HFDEA_POINT_STATUSES] = {0};
  for (int i = 0; i < n; i++) count[o[i].status]++;
  size_t used = 0;
  const char *h = s->sweep.hold;
  if (h[0]) {
    const double v = !strcmp(h, "geometry.inner_radius")   ? s->geometry.inner_radius
                     : !strcmp(h, "geometry.outer_radius") ? s->geometry.outer_radius
                                                           : s->geometry.wall_thickness;
    used += (size_t)snprintf(buf, size, "%s held at %.4g um; ", strchr(h, '.') + 1, v * 1e6);
  }
  used += (size_t)snprintf(buf + used, size - used, "%d points:", n);
  for (int st = 0, first = 1; st < HFDEA_POINT_STATUSES && used < size; st++) {
    if (!count[st]) continue;
    used += (size_t)snprintf(buf + used, size - used, "%s %d %s", first ? "" : ",", count[st],
                             hfdea_point_status_name((hfdea_point_status)st));
    first = 0;
  }
}

/* Sorted distinct values of key k over the points; their count, or -1 if a
 * value repeats where it should not (not a grid). */
static int axis_values(const hfdea_scenario *s, int k, int stride, int count, double *v) {
  for (int i = 0; i < count; i++) v[i] = hfdea_sweep_value(s, i * stride, k);
  for (int i = 1; i < count; i++)
    for (int j = i; j > 0 && v[j] < v[j - 1]; j--) {
      const double t = v[j];
      v[j] = v[j - 1];
      v[j - 1] = t;
    }
  for (int i = 1; i < count; i++)
    if (!(v[i] > v[i - 1])) return -1;
  return count;
}

static int position(const double *v, int n, double x) {
  for (int i = 0; i < n; i++)
    if (v[i] == x) return i;
  return -1;
}

static int wants_log(const double *v, int n) { return n > 2 && v[0] > 0.0 && v[n - 1] / v[0] > LOG_SPAN; }

/* The map of column c over the two keys of a grid. */
static int draw_map(const hfdea_scenario *s, const hfdea_sweep_outcome *o,
                    const hfdea_sweep_values *t, int c, const char *path) {
  const int n = t->n_points;
  /* the grid: key 0 varies slowest, so key 1's values are the first run */
  int ny = 1;
  while (ny < n && hfdea_sweep_value(s, ny, 0) == hfdea_sweep_value(s, 0, 0)) ny++;
  const int nx = n / ny;
  double *x = malloc(sizeof(double) * (size_t)nx), *y = malloc(sizeof(double) * (size_t)ny);
  double *z = malloc(sizeof(double) * (size_t)n);
  unsigned char *marked = malloc((size_t)n);
  int rc = x && y && z && marked ? HFDEA_OK
                                 : HFDEA_RECORD(HFDEA_ERR_MEMORY, "map plot");
  if (rc == HFDEA_OK && (nx * ny != n || axis_values(s, 0, ny, nx, x) < 0 ||
                         axis_values(s, 1, 1, ny, y) < 0))
    rc = HFDEA_RECORD(HFDEA_ERR_INTERNAL, "the grid's values repeat (the scenario refuses that): no map");
  char xl[LABEL_LEN], yl[LABEL_LEN], zl[LABEL_LEN], title[2 * LABEL_LEN], sub[2 * LABEL_LEN];
  if (rc == HFDEA_OK) {
    const double sx = key_label(s, 0, xl, sizeof xl), sy = key_label(s, 1, yl, sizeof yl);
    const double sz = column_label(s, &t->cols[c], zl, sizeof zl);
    for (int i = 0; i < n; i++) {
      const int ix = position(x, nx, hfdea_sweep_value(s, i, 0));
      const int iy = position(y, ny, hfdea_sweep_value(s, i, 1));
      z[iy * nx + ix] = t->v[(size_t)i * t->n_cols + c] * sz;
      marked[iy * nx + ix] = o[i].status == HFDEA_POINT_PULLIN;
    }
    for (int i = 0; i < nx; i++) x[i] *= sx;
    for (int j = 0; j < ny; j++) y[j] *= sy;
    snprintf(title, sizeof title, "%s: %s", s->name, zl);
    subtitle(s, o, n, sub, sizeof sub);
    const hfdea_plot_map_spec m = {title, sub, xl, yl, zl, nx, ny, x, y, z, marked,
                                   "×: pulled in (grey: no value)",
                                   wants_log(x, nx), wants_log(y, ny), 0, 0};
    rc = hfdea_plot_map(&m, path);
  }
  free(x);
  free(y);
  free(z);
  free(marked);
  return rc;
}

/* Column c against the one key, the pulled-in points ringed. */
static int draw_line(const hfdea_scenario *s, const hfdea_sweep_outcome *o,
                     const hfdea_sweep_values *t, int c, const char *path) {
  const int n = t->n_points;
  double *x = malloc(sizeof(double) * (size_t)n), *y = malloc(sizeof(double) * (size_t)n);
  double *yp = malloc(sizeof(double) * (size_t)n);
  int *order = malloc(sizeof(int) * (size_t)n);
  if (!x || !y || !yp || !order) {
    free(x);
    free(y);
    free(yp);
    free(order);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "sweep line plot");
  }
  for (int i = 0; i < n; i++) order[i] = i;
  for (int i = 1; i < n; i++) /* by the key's value */
    for (int j = i; j > 0 && hfdea_sweep_value(s, order[j], 0) <
                                 hfdea_sweep_value(s, order[j - 1], 0); j--) {
      const int tmp = order[j];
      order[j] = order[j - 1];
      order[j - 1] = tmp;
    }
  char xl[LABEL_LEN], yl[LABEL_LEN], title[2 * LABEL_LEN], sub[2 * LABEL_LEN];
  const double sx = key_label(s, 0, xl, sizeof xl), sy = column_label(s, &t->cols[c], yl, sizeof yl);
  for (int k = 0; k < n; k++) {
    const int i = order[k];
    x[k] = hfdea_sweep_value(s, i, 0) * sx;
    y[k] = t->v[(size_t)i * t->n_cols + c] * sy;
    yp[k] = o[i].status == HFDEA_POINT_PULLIN ? y[k] : NAN;
  }
  snprintf(title, sizeof title, "%s: %s", s->name, yl);
  subtitle(s, o, n, sub, sizeof sub);
  const hfdea_plot_series series[2] = {
      {n, x, y, "every point", HFDEA_PLOT_LINE_POINTS, HFDEA_PLOT_AXIS_LEFT,
       HFDEA_PLOT_COLOR_BLUE, 0, 0},
      {n, x, yp, "pulled in", HFDEA_PLOT_POINTS, HFDEA_PLOT_AXIS_LEFT, HFDEA_PLOT_COLOR_RED, 0,
       1}};
  hfdea_plot_spec spec = {0};
  spec.title = title;
  spec.subtitle = sub;
  spec.x_label = xl;
  spec.y_label = yl;
  spec.series = series;
  spec.n_series = 2;
  spec.log_x = wants_log(x, n);
  const int rc = hfdea_plot_lines(&spec, path);
  free(x);
  free(y);
  free(yp);
  free(order);
  return rc;
}

/* 1 if column c has a value at some point (pullin_voltage_V has none when
 * no point pulls in). */
static int column_has_value(const hfdea_sweep_values *t, int c) {
  for (int i = 0; i < t->n_points; i++)
    if (isfinite(t->v[(size_t)i * t->n_cols + c])) return 1;
  return 0;
}

int hfdea_sweep_plot_maps(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_sweep_outcome *o, const hfdea_sweep_values *t) {
  const int nk = hfdea_sweep_key_count(s);
  const int map = nk == 2 && hfdea_sweep_get_form(s) == HFDEA_SWEEP_GRID;
  if (!map && nk != 1) return HFDEA_OK; /* no figure for this space */
  int rc = HFDEA_OK;
  for (int m = 0; m < s->sweep.n_maps && rc == HFDEA_OK; m++) {
    int c = 0;
    while (c < t->n_cols && strcmp(t->cols[c].name, s->sweep.maps[m])) c++;
    if (c == t->n_cols) continue; /* the scenario check names only columns that are there */
    if (!column_has_value(t, c)) { /* an empty frame says nothing (review F17) */
      hfdea_console_warning(con, "sweep.map %s: no point has a value (%s), so no plot of it "
                            "is written", s->sweep.maps[m],
                            !strcmp(s->sweep.maps[m], "pullin_voltage_V")
                                ? "no point pulled in up to its protocol.max"
                                : "every point failed before it");
      continue;
    }
    char file[HFDEA_KEY_LEN + 16], path[HFDEA_PATH_LEN + 64];
    snprintf(file, sizeof file, map ? HFDEA_PLOT_SWEEP_MAP_FORMAT : HFDEA_PLOT_SWEEP_LINE_FORMAT,
             s->sweep.maps[m]);
    rc = hfdea_study_plot_begin(rd, file, path, sizeof path);
    if (rc == HFDEA_OK) rc = map ? draw_map(s, o, t, c, path) : draw_line(s, o, t, c, path);
    rc = hfdea_study_plot_commit(rd, file, rc);
  }
  return rc;
}
