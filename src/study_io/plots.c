/* The plots of a run, drawn from its own output tables (so they show exactly
 * what the CSV files hold) into plots/ of the run directory, each written to
 * a temporary file and renamed into place (a killed run never leaves half a
 * PNG). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "model/section.h"
#include "output/output.h"
#include "output/plot.h"
#include "output/schema.h"
#include "scenario/scenario.h"
#include "study_io/compare.h"
#include "study_io/section_view.h"
#include "study_io/study_io.h"

int hfdea_study_plot_begin(hfdea_rundir *rd, const char *file, char *buf, size_t n) {
  char rel[HFDEA_PATH_LEN];
  snprintf(rel, sizeof rel, "%s/%s", HFDEA_DIR_PLOTS, file);
  HFDEA_CALL(hfdea_rundir_begin(rd, rel, buf, n));
  return HFDEA_OK;
}

int hfdea_study_plots_wanted(const hfdea_scenario *s, const hfdea_rundir *rd) {
  return s->output.plots && hfdea_rundir_has_files(rd);
}

int hfdea_study_plot_commit(hfdea_rundir *rd, const char *file, int rc) {
  char rel[HFDEA_PATH_LEN];
  snprintf(rel, sizeof rel, "%s/%s", HFDEA_DIR_PLOTS, file);
  return hfdea_rundir_commit(rd, rel, rc);
}

typedef struct strain_columns {
  double *x, *axial, *inner, *outer, *thickness;
} strain_columns;

static void strain_columns_free(strain_columns *c) {
  free(c->x);
  free(c->axial);
  free(c->inner);
  free(c->outer);
  free(c->thickness);
}

static int read_strains(const hfdea_table *t, const char *x_name, strain_columns *c,
                        hfdea_plot_strains *s) {
  *c = (strain_columns){hfdea_table_copy_column(t, x_name, 1.0),
                        hfdea_table_copy_column(t, HFDEA_COL_AXIAL_STRAIN, 1.0),
                        hfdea_table_copy_column(t, "inner_radial_strain", 1.0),
                        hfdea_table_copy_column(t, "outer_radial_strain", 1.0),
                        hfdea_table_copy_column(t, "thickness_strain", 1.0)};
  if (!c->x || !c->axial || !c->inner || !c->outer || !c->thickness) {
    strain_columns_free(c);
    HFDEA_ERROR(HFDEA_ERR_IO, "the table lacks the strain columns");
  }
  *s = (hfdea_plot_strains){t->n_rows, c->x, c->axial, c->inner, c->outer, c->thickness};
  return HFDEA_OK;
}

/* The scenario's measured points (compare:) when their abscissa is time
 * (`history`) or voltage, as plot overlays; n = 0 otherwise.  The sets point
 * into c (hfdea_compare_release). */
static int measured_sets(const hfdea_scenario *s, int history, hfdea_compare *c,
                         hfdea_plot_measured sets[HFDEA_COMPARE_QUANTITIES], int *n) {
  *n = 0;
  memset(c, 0, sizeof *c);
  if (!s->has_compare) return HFDEA_OK;
  char why[1024];
  if (hfdea_compare_load(s->compare_file, c, why, sizeof why) != HFDEA_OK)
    /* exit2: after-run (the file was checked before the run) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s", why);
  if (c->history != history) return HFDEA_OK;
  for (int q = 0; q < HFDEA_COMPARE_QUANTITIES; q++)
    if (c->has[q])
      sets[(*n)++] = (hfdea_plot_measured){.n = c->n, .x = c->x, .strain = c->y[q],
                                           .quantity = (hfdea_plot_quantity)q};
  return HFDEA_OK;
}

/* The event on a plot's abscissa: steady plots in V, the history in s. */
static hfdea_plot_event plot_event(const hfdea_study_event *ev, int history, char *label,
                                   size_t n) {
  hfdea_plot_event pe = {NULL, NAN, 0.0};
  if (!ev || !ev->label) return pe;
  if (history && isfinite(ev->time_s)) {
    snprintf(label, n, "%s t = %.6g s", ev->label, ev->time_s);
    pe = (hfdea_plot_event){label, ev->time_s, 0.0};
  } else if (!history && isfinite(ev->voltage_V)) {
    if (ev->voltage_to_V > ev->voltage_V)
      snprintf(label, n, "%s %.5g and %.5g kV", ev->label, ev->voltage_V * 1e-3,
               ev->voltage_to_V * 1e-3);
    else
      snprintf(label, n, "%s %.5g kV", ev->label, ev->voltage_V * 1e-3);
    pe = (hfdea_plot_event){label, ev->voltage_V, ev->voltage_to_V};
  }
  return pe;
}

/* force_voltage.png: the blocked force on its own panel (it is a tenth of the
 * clamp force and would be flat under it), the clamp force below. */
static int plot_forces(const hfdea_scenario *s, hfdea_rundir *rd, const hfdea_table *t,
                       const double *voltage_V, const hfdea_plot_event *ev) {
  const int cb = hfdea_table_column(t, "blocked_force_N"), cc = hfdea_table_column(t, "clamp_force_N");
  if (cb < 0 || cc < 0) HFDEA_ERROR(HFDEA_ERR_IO, "steady.csv: no force columns");
  const int n = t->n_rows;
  double *buf = malloc(sizeof(double) * 3 * (size_t)n);
  if (!buf) HFDEA_ERROR(HFDEA_ERR_MEMORY, "force plot");
  for (int i = 0; i < n; i++) {
    buf[i] = voltage_V[i] * 1e-3;                                     /* kV */
    buf[n + i] = t->data[(size_t)i * t->n_columns + cb] * 1e3;       /* mN */
    buf[2 * n + i] = t->data[(size_t)i * t->n_columns + cc] * 1e3;   /* mN */
  }
  /* one curve a panel: the axis labels say what it is */
  const hfdea_plot_series blocked = {n, buf, buf + n, NULL, HFDEA_PLOT_LINE_POINTS,
                                     HFDEA_PLOT_AXIS_LEFT, HFDEA_PLOT_COLOR_BLUE, 0, 0};
  const hfdea_plot_series clamp = {n, buf, buf + 2 * n, NULL, HFDEA_PLOT_LINE_POINTS,
                                   HFDEA_PLOT_AXIS_LEFT, HFDEA_PLOT_COLOR_ORANGE, 0, 1};
  hfdea_plot_mark mark = {.at = ev->at * 1e-3, .to = ev->to > ev->at ? ev->to * 1e-3 : 0.0,
                          .label = ev->label, .color = HFDEA_PLOT_COLOR_RED, .dashed = 1};
  const int n_marks = ev->label ? 1 : 0;
  char title[256];
  snprintf(title, sizeof title, "%s: holding force at the fixed length", s->name);
  const hfdea_plot_spec panels[2] = {
      {.title = title,
       .subtitle = "blocked force: the drop of the holding force, what the fiber lifts at zero "
                   "stroke",
       .y_label = "blocked force (mN)", .series = &blocked, .n_series = 1, .marks = &mark,
       .n_marks = n_marks},
      {.x_label = "voltage (kV)", .y_label = "top clamp force (mN)", .series = &clamp,
       .n_series = 1, .marks = &mark, .n_marks = n_marks}};
  char path[HFDEA_PATH_LEN + 64];
  int rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_FORCE_VOLTAGE, path, sizeof path);
  if (rc == HFDEA_OK) rc = hfdea_plot_panels(panels, 2, 0, 0, path);
  rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_FORCE_VOLTAGE, rc);
  free(buf);
  return rc;
}

int hfdea_study_plot_steady(const hfdea_scenario *s, hfdea_rundir *rd,
                            const hfdea_study_event *ev) {
  char path[HFDEA_PATH_LEN + 64], title[256];
  hfdea_table t;
  HFDEA_CALL(hfdea_rundir_read_table(rd, HFDEA_FILE_STEADY, &t));
  if (t.n_rows == 0) {
    hfdea_table_free(&t);
    return HFDEA_OK;
  }
  strain_columns c;
  hfdea_plot_strains st;
  int rc = read_strains(&t, HFDEA_COL_VOLTAGE, &c, &st);
  snprintf(title, sizeof title, "%s: steady strains", s->name);
  if (rc == HFDEA_OK) rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_STRAIN_VOLTAGE, path, sizeof path);
  hfdea_compare cmp = {0};
  hfdea_plot_measured meas[HFDEA_COMPARE_QUANTITIES];
  int n_meas = 0;
  char ev_label[256];
  const hfdea_plot_event pe = plot_event(ev, 0, ev_label, sizeof ev_label);
  if (rc == HFDEA_OK) rc = measured_sets(s, 0, &cmp, meas, &n_meas);
  if (rc == HFDEA_OK) rc = hfdea_plot_strain_voltage(title, &st, meas, n_meas, &pe, path);
  rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_STRAIN_VOLTAGE, rc);
  hfdea_compare_release(&cmp);
  double *qin = hfdea_table_copy_column(&t, "inner_charge_density_C_m2", 1.0);
  double *qout = hfdea_table_copy_column(&t, "outer_charge_density_C_m2", 1.0);
  snprintf(title, sizeof title, "%s: surface charge density", s->name);
  if (rc == HFDEA_OK) rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_CHARGE_DENSITY, path, sizeof path);
  if (rc == HFDEA_OK) rc = hfdea_plot_charge_density(title, t.n_rows, c.x, qin, qout, path);
  rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_CHARGE_DENSITY, rc);
  free(qin);
  free(qout);
  /* held length: the blocked force and the force left in the top clamp */
  if (rc == HFDEA_OK && s->load.fixed_length) rc = plot_forces(s, rd, &t, c.x, &pe);
  strain_columns_free(&c);
  hfdea_table_free(&t);
  return rc;
}

int hfdea_study_plot_history(const hfdea_scenario *s, hfdea_rundir *rd,
                             const hfdea_study_event *ev) {
  char path[HFDEA_PATH_LEN + 64], title[256];
  hfdea_table t;
  HFDEA_CALL(hfdea_rundir_read_table(rd, HFDEA_FILE_HISTORY, &t));
  if (t.n_rows < 2) {
    hfdea_table_free(&t);
    return HFDEA_OK;
  }
  strain_columns c;
  hfdea_plot_strains st;
  int rc = read_strains(&t, HFDEA_COL_TIME, &c, &st);
  double *v = hfdea_table_copy_column(&t, "voltage_source_V", 1.0);
  snprintf(title, sizeof title, "%s: strain history", s->name);
  if (rc == HFDEA_OK) rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_STRAIN_HISTORY, path, sizeof path);
  hfdea_compare cmp = {0};
  hfdea_plot_measured meas[HFDEA_COMPARE_QUANTITIES];
  int n_meas = 0;
  char ev_label[256];
  const hfdea_plot_event pe = plot_event(ev, 1, ev_label, sizeof ev_label);
  if (rc == HFDEA_OK) rc = measured_sets(s, 1, &cmp, meas, &n_meas);
  if (rc == HFDEA_OK) rc = hfdea_plot_strain_history(title, &st, v, meas, n_meas, &pe, path);
  rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_STRAIN_HISTORY, rc);
  hfdea_compare_release(&cmp);
  free(v);
  strain_columns_free(&c);
  hfdea_table_free(&t);
  return rc;
}

int hfdea_study_plot_section(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_model *m,
                             const double *x_ref, const double *x, double voltage) {
  if (s->model != HFDEA_MODEL_AXISYMMETRIC) return HFDEA_OK;
  const int n = hfdea_model_axisymmetric_node_count(m);
  const int nodes_r = 2 * s->mesh.radial_elements + 1, nodes_z = 2 * s->mesh.axial_elements + 1;
  if (n != nodes_r * nodes_z) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "node count %d", n);
  double *buf = malloc(sizeof(double) * 7 * (size_t)n);
  if (!buf) HFDEA_ERROR(HFDEA_ERR_MEMORY, "section plot");
  const hfdea_section_nodes nodes = {nodes_r, nodes_z, buf, buf + n, buf + 2 * n, buf + 3 * n,
                                     buf + 4 * n, buf + 5 * n, buf + 6 * n};
  int rc = HFDEA_OK;
  for (int k = 0; k < n && rc == HFDEA_OK; k++) {
    hfdea_nodal_values a, b;
    rc = hfdea_model_axisymmetric_nodal(m, x_ref, k, &a);
    if (rc == HFDEA_OK) rc = hfdea_model_axisymmetric_nodal(m, x, k, &b);
    buf[k] = a.R;
    buf[n + k] = a.Z;
    buf[2 * n + k] = a.ur;
    buf[3 * n + k] = a.uz;
    buf[4 * n + k] = b.ur;
    buf[5 * n + k] = b.uz;
    buf[6 * n + k] = b.phi;
  }
  char path[HFDEA_PATH_LEN + 64], title[256];
  snprintf(title, sizeof title, "%s: potential over the section at %.4g V", s->name, voltage);
  const hfdea_section_setup setup = {
      .length = s->geometry.length, .wall = s->geometry.wall_thickness,
      .coverage = {s->electrodes.outer_coverage[0], s->electrodes.outer_coverage[1]},
      .clamped_bottom = s->ends.bottom == HFDEA_END_CLAMPED,
      .clamped_top = s->ends.top == HFDEA_END_CLAMPED, .scale = s->output.section_scale,
      .voltage = voltage, .title = title};
  hfdea_section_view view;
  if (rc == HFDEA_OK) rc = hfdea_section_view_build(&nodes, &setup, &view);
  free(buf);
  if (rc != HFDEA_OK) return rc;
  rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_SECTION, path, sizeof path);
  if (rc == HFDEA_OK) rc = hfdea_plot_section(&view.spec, path);
  rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_SECTION, rc);
  hfdea_section_view_release(&view);
  return rc;
}

/* ---- sweeps: drawn from sweep.csv ------------------------------------------ */

/* How the swept parameter is shown: lengths in µm, masses in g, else SI. */
static void sweep_axis(const hfdea_scenario *s, char *label, size_t n, double *scale) {
  const char *p = s->sweep.parameter;
  if (!strncmp(p, "geometry.", 9)) {
    *scale = 1e6;
    snprintf(label, n, "%s (µm)", p);
  } else if (!strcmp(p, "load.hanging_mass")) {
    *scale = 1e3;
    snprintf(label, n, "%s (g)", p);
  } else {
    *scale = 1.0;
    snprintf(label, n, "%s (SI)", p);
  }
}

/* The runs (distinct swept values, in order) and levels (distinct
 * voltage_V, in order of first appearance) of sweep.csv, and the row of
 * (run, level) or -1. */
typedef struct sweep_grid {
  int n_runs, n_levels;
  double *value, *level; /* n_runs, n_levels                  */
  int *row;              /* n_runs x n_levels                  */
  int *last;             /* n_runs: the run's last row (top level or where it stopped) */
} sweep_grid;

static void sweep_grid_free(sweep_grid *g) {
  free(g->value);
  free(g->level);
  free(g->row);
  free(g->last);
  memset(g, 0, sizeof *g);
}

static int sweep_grid_build(const hfdea_table *t, int c_par, int c_v, sweep_grid *g) {
  memset(g, 0, sizeof *g);
  const size_t n = (size_t)(t->n_rows ? t->n_rows : 1);
  g->value = malloc(sizeof(double) * n);
  g->level = malloc(sizeof(double) * n);
  g->last = malloc(sizeof(int) * n);
  int *run_of = malloc(sizeof(int) * n), *level_of = malloc(sizeof(int) * n);
  int rc = g->value && g->level && g->last && run_of && level_of ? HFDEA_OK : HFDEA_ERR_MEMORY;
  /* pass 1: a new run starts where the swept value changes; levels in order */
  for (int r = 0; r < t->n_rows && rc == HFDEA_OK; r++) {
    const double par = t->data[(size_t)r * t->n_columns + c_par];
    const double v = t->data[(size_t)r * t->n_columns + c_v];
    if (g->n_runs == 0 || par != g->value[g->n_runs - 1]) g->value[g->n_runs++] = par;
    int l = 0;
    while (l < g->n_levels && g->level[l] != v) l++;
    if (l == g->n_levels) g->level[g->n_levels++] = v;
    run_of[r] = g->n_runs - 1;
    level_of[r] = l;
    g->last[g->n_runs - 1] = r;
  }
  /* pass 2: the first row of every (run, level) */
  if (rc == HFDEA_OK) {
    g->row = malloc(sizeof(int) * (size_t)(g->n_runs * g->n_levels + 1));
    if (!g->row) rc = HFDEA_ERR_MEMORY;
  }
  for (int k = 0; rc == HFDEA_OK && k < g->n_runs * g->n_levels; k++) g->row[k] = -1;
  for (int r = 0; r < t->n_rows && rc == HFDEA_OK; r++) {
    int *slot = &g->row[run_of[r] * g->n_levels + level_of[r]];
    if (*slot < 0) *slot = r;
  }
  free(run_of);
  free(level_of);
  if (rc != HFDEA_OK) {
    sweep_grid_free(g);
    HFDEA_ERROR(rc, "sweep plot");
  }
  return HFDEA_OK;
}

static double grid_value(const hfdea_table *t, const sweep_grid *g, int run, int level, int col) {
  const int r = g->row[run * g->n_levels + level];
  return r < 0 ? NAN : t->data[(size_t)r * t->n_columns + col];
}

/* One curve per level (at most the plot's series limit, evenly picked)
 * of y(col) * y_scale + y_offset against x. */
static int plot_levels(const hfdea_table *t, const sweep_grid *g, const double *x, int col,
                       double y_scale, double y_offset, int skip_zero, const char *title,
                       const char *x_label, const char *y_label, const char *path) {
  int pick[HFDEA_PLOT_MAX_SERIES], n_pick = 0, candidates = 0;
  for (int l = 0; l < g->n_levels; l++) candidates += !(skip_zero && g->level[l] == 0.0);
  if (candidates == 0) return HFDEA_OK;
  const int stride = (candidates + HFDEA_PLOT_MAX_SERIES - 1) / HFDEA_PLOT_MAX_SERIES;
  for (int l = 0, k = 0; l < g->n_levels; l++) {
    if (skip_zero && g->level[l] == 0.0) continue;
    if (k++ % stride == 0 && n_pick < HFDEA_PLOT_MAX_SERIES) pick[n_pick++] = l;
  }
  double *y = malloc(sizeof(double) * (size_t)n_pick * (size_t)g->n_runs);
  char(*labels)[32] = malloc(sizeof *labels * (size_t)n_pick);
  const char *names[HFDEA_PLOT_MAX_SERIES];
  if (!y || !labels) {
    free(y);
    free(labels);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "sweep plot");
  }
  for (int c = 0; c < n_pick; c++) {
    snprintf(labels[c], sizeof labels[c], "%.4g kV", g->level[pick[c]] * 1e-3);
    names[c] = labels[c];
    for (int i = 0; i < g->n_runs; i++)
      y[(size_t)c * g->n_runs + i] = grid_value(t, g, i, pick[c], col) * y_scale + y_offset;
  }
  const hfdea_plot_family f = {g->n_runs, n_pick, x, y, names};
  int rc = hfdea_plot_family_lines(title, x_label, y_label, &f, path);
  free(y);
  free(labels);
  return rc;
}

int hfdea_study_plot_sweep(const hfdea_scenario *s, hfdea_rundir *rd) {
  char path[HFDEA_PATH_LEN + 64], title[256], x_label[HFDEA_KEY_LEN + 16];
  hfdea_table t;
  HFDEA_CALL(hfdea_rundir_read_table(rd, HFDEA_FILE_SWEEP, &t));
  char key_col[HFDEA_KEY_COLUMN_LEN]; /* the swept key's column, its unit in the name */
  hfdea_key_column(s, s->sweep.parameter, key_col, sizeof key_col);
  const int c_par = hfdea_table_column(&t, key_col);
  const int c_v = hfdea_table_column(&t, HFDEA_COL_VOLTAGE);
  const int c_len = hfdea_table_column(&t, "length_m");
  const int c_ax = hfdea_table_column(&t, HFDEA_COL_AXIAL_STRAIN);
  int cq[4];
  for (int q = 0; q < 4; q++) cq[q] = hfdea_table_column(&t, hfdea_compare_columns[q]);
  if (c_par < 0 || c_v < 0 || c_len < 0 || c_ax < 0 || cq[1] < 0 || cq[2] < 0 || cq[3] < 0) {
    hfdea_table_free(&t);
    HFDEA_ERROR(HFDEA_ERR_IO, "%s lacks the swept value or the steady columns", HFDEA_FILE_SWEEP);
  }
  sweep_grid g;
  int rc = sweep_grid_build(&t, c_par, c_v, &g);
  double *buf = rc == HFDEA_OK ? malloc(sizeof(double) * 6 * (size_t)(g.n_runs + 1)) : NULL;
  if (rc == HFDEA_OK && !buf) rc = HFDEA_RECORD(HFDEA_ERR_MEMORY,
                                                    "sweep plot");
  double scale = 1.0;
  sweep_axis(s, x_label, sizeof x_label, &scale);
  if (rc == HFDEA_OK && g.n_runs > 1) {
    /* the four strains at the top level of every run (the paper's Fig. 8) */
    double *x = buf, *top = buf + g.n_runs, *xs = buf + 5 * (size_t)g.n_runs;
    for (int i = 0; i < g.n_runs; i++) {
      x[i] = g.value[i];
      xs[i] = g.value[i] * scale;
      for (int q = 0; q < 4; q++)
        top[(size_t)q * g.n_runs + i] = t.data[(size_t)g.last[i] * t.n_columns + cq[q]];
    }
    const hfdea_plot_strains st = {g.n_runs, x, top, top + g.n_runs, top + 2 * g.n_runs,
                                   top + 3 * g.n_runs};
    snprintf(title, sizeof title, "%s: steady strains at the top level", s->name);
    rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_SWEEP, path, sizeof path);
    const char *unit = scale == 1e6 ? "µm" : scale == 1e3 ? "g" : "SI";
    if (rc == HFDEA_OK)
      rc = hfdea_plot_sweep(title, s->sweep.parameter, unit, scale, &st, path);
    rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_SWEEP, rc);
    /* the axial strain at every level: one curve per voltage */
    const int voltage_levels = s->protocol.type == HFDEA_PROTOCOL_STAIRCASE;
    snprintf(title, sizeof title, "%s: axial strain at each voltage", s->name);
    if (rc == HFDEA_OK && voltage_levels)
      rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_SWEEP_LEVELS, path, sizeof path);
    if (rc == HFDEA_OK && voltage_levels)
      rc = plot_levels(&t, &g, xs, c_ax, 100.0, 0.0, 1, title, x_label, "axial strain (%)",
                       path);
    if (voltage_levels) rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_SWEEP_LEVELS, rc);
    /* a hanging-mass sweep: the force-stroke lines, elongation from the
     * unstretched length against the weight, one per voltage; the
     * horizontal gap between two lines at one length is the blocked force */
    if (rc == HFDEA_OK && voltage_levels && !strcmp(s->sweep.parameter, "load.hanging_mass")) {
      for (int i = 0; i < g.n_runs; i++) xs[i] = g.value[i] * s->load.gravity * 1e3;
      snprintf(title, sizeof title, "%s: force-stroke at each voltage", s->name);
      rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_FORCE_STROKE, path, sizeof path);
      if (rc == HFDEA_OK)
        rc = plot_levels(&t, &g, xs, c_len, 100.0 / s->geometry.length, -100.0, 0, title,
                         "hanging weight m g (mN)", "elongation (l - L0)/L0 (%)", path);
      rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_FORCE_STROKE, rc);
    }
  }
  free(buf);
  sweep_grid_free(&g);
  hfdea_table_free(&t);
  return rc;
}

void hfdea_study_plot_warn(hfdea_console *con, int rc) {
  if (rc == HFDEA_OK) return;
  hfdea_console_warn_error(con, "a plot could not be drawn (the data files are complete)");
}
