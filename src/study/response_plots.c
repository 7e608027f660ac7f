/* Plots of a transient run's step response and hysteresis loop (response.h),
 * drawn from its own tables like the other plots of a run:
 *   plots/step_response.png  axial strain against time with, for every step,
 *                            the instantaneous part (a bar at the settle time
 *                            from the strain before the step to the strain
 *                            reached) and the delayed part (a bar at the end
 *                            of the dwell from there to the final strain);
 *   plots/hysteresis.png     axial strain against the source voltage over the
 *                            loop, the ends of the dwells marked rising and
 *                            falling, the loop area in the title.
 * Kept apart from plots.c so the two sets evolve independently. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/output.h"
#include "output/plot.h"
#include "output/schema.h"
#include "study/response.h"
#include "study/study_impl.h"

#define PERCENT 100.0
#define KILOVOLT 1e-3
/* Pixels: the strain panel over a lower voltage panel. */
enum { STEP_PLOT_HEIGHT = 1100 };
/* Strain axis of the step plot: margins below and above the data, in units
 * of its range, the upper one leaving room for the legend (1). */
#define LEGEND_MARGIN_LOW 0.05
#define LEGEND_HEADROOM 0.9

/* Columns of history.csv as new arrays (strain in %, voltage in kV). */
typedef struct hist_arrays {
  int n;
  double *t, *v, *e;
} hist_arrays;

static void hist_free(hist_arrays *a) {
  free(a->t);
  free(a->v);
  free(a->e);
}

static int hist_read(const hfdea_table *h, hist_arrays *a) {
  *a = (hist_arrays){h->n_rows, hfdea_table_copy_column(h, HFDEA_COL_TIME, 1.0),
                     hfdea_table_copy_column(h, "voltage_source_V", KILOVOLT),
                     hfdea_table_copy_column(h, HFDEA_COL_AXIAL_STRAIN, PERCENT)};
  if (!a->t || !a->v || !a->e) {
    hist_free(a);
    HFDEA_ERROR(HFDEA_ERR_IO, "history.csv lacks the time, voltage or strain column");
  }
  return HFDEA_OK;
}

/* The bars of the step response, 3 points per bar (two ends and a NaN
 * break), and a dashed guide at the settled strain through the dwell: the
 * gap between the guide and the curve is the creep. */
static int step_plot(const hfdea_scenario *s, const hist_arrays *a, const hfdea_response *r,
                     const char *path) {
  const int nl = r->n_levels;
  double *buf = malloc(sizeof(double) * 6 * 3 * (size_t)nl);
  if (!buf) HFDEA_ERROR(HFDEA_ERR_MEMORY, "step response plot");
  double *ix = buf, *iy = ix + 3 * nl, *dx = iy + 3 * nl, *dy = dx + 3 * nl;
  double *gx = dy + 3 * nl, *gy = gx + 3 * nl;
  for (int k = 0; k < nl; k++) {
    const hfdea_step_level *L = &r->level[k];
    double *bar[6] = {ix, iy, dx, dy, gx, gy};
    const double ends[6][2] = {{L->t_settled, L->t_settled},
                               {L->strain_before * PERCENT, L->strain_settled * PERCENT},
                               {L->t_end, L->t_end},
                               {L->strain_settled * PERCENT, L->strain_end * PERCENT},
                               {L->t_settled, L->t_end},
                               {L->strain_settled * PERCENT, L->strain_settled * PERCENT}};
    for (int b = 0; b < 6; b++) {
      bar[b][3 * k] = ends[b][0];
      bar[b][3 * k + 1] = ends[b][1];
      bar[b][3 * k + 2] = NAN;
    }
  }
  char title[256], inst[96];
  snprintf(title, sizeof title, "%s: step response", s->name);
  snprintf(inst, sizeof inst, "instantaneous part (%.3g s after the rise)", r->settle_time);
  const hfdea_plot_series strain[] = {
      {.n = a->n, .x = a->t, .y = a->e, .label = "axial strain", .color = HFDEA_PLOT_COLOR_BLUE},
      {.n = 3 * nl, .x = ix, .y = iy, .label = inst,
       .style = HFDEA_PLOT_LINE_POINTS, .color = HFDEA_PLOT_COLOR_ORANGE, .marker = 0},
      {.n = 3 * nl, .x = gx, .y = gy, .label = "strain reached after the ringing",
       .color = HFDEA_PLOT_COLOR_ORANGE, .dashed = 1},
      {.n = 3 * nl, .x = dx, .y = dy, .label = "delayed part (creep within the dwell)",
       .style = HFDEA_PLOT_LINE_POINTS, .color = HFDEA_PLOT_COLOR_RED, .marker = 1}};
  const hfdea_plot_series volt[] = {{.n = a->n, .x = a->t, .y = a->v, .label = "source voltage",
                                     .color = HFDEA_PLOT_COLOR_GREY}};
  /* headroom above the curve for the legend */
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < a->n; i++) {
    lo = fmin(lo, a->e[i]);
    hi = fmax(hi, a->e[i]);
  }
  const double span = hi > lo ? hi - lo : 1.0;
  const hfdea_plot_spec panels[2] = {
      {.title = title, .y_label = "axial strain (%)", .series = strain, .n_series = 4,
       .legend = HFDEA_PLOT_LEGEND_TOP_LEFT, .y_min = lo - LEGEND_MARGIN_LOW * span,
       .y_max = hi + LEGEND_HEADROOM * span},
      {.x_label = "time (s)", .y_label = "source voltage (kV)", .series = volt, .n_series = 1,
       .legend = HFDEA_PLOT_LEGEND_NONE}};
  const int rc = hfdea_plot_panels(panels, 2, 0, STEP_PLOT_HEIGHT, path);
  free(buf);
  return rc;
}

/* The strain-voltage loop: the history rows in the loop's window and, for a
 * staircase, the ends of its dwells (steady.csv), rising up to the top level
 * and falling from it, which carry the loop area. */
static int loop_plot(const hfdea_scenario *s, const hist_arrays *a, const hfdea_table *st,
                     const hfdea_response *r, const char *path) {
  int i0 = 0, i1 = a->n;
  while (i0 < a->n && a->t[i0] < r->loop_from) i0++;
  while (i1 > i0 && a->t[i1 - 1] > r->loop_to) i1--;
  const int dwells = r->loop_from_dwells && st && st->n_rows > 0;
  hfdea_plot_series ser[3] = {{.n = i1 - i0, .x = a->v + i0, .y = a->e + i0,
                               .label = dwells ? "history (the weight rings at every step)"
                                               : "history over the loop",
                               .color = dwells ? HFDEA_PLOT_COLOR_GREY : HFDEA_PLOT_COLOR_BLUE}};
  int ns = 1;
  double *buf = NULL;
  if (dwells) {
    const int n = st->n_rows, cv = hfdea_table_column(st, HFDEA_COL_VOLTAGE),
              ce = hfdea_table_column(st, HFDEA_COL_AXIAL_STRAIN);
    buf = malloc(sizeof(double) * 2 * (size_t)n);
    if (!buf) HFDEA_ERROR(HFDEA_ERR_MEMORY, "hysteresis plot");
    int top = 0;
    for (int k = 0; k < n; k++) {
      buf[k] = st->data[(size_t)k * st->n_columns + cv] * KILOVOLT;
      buf[n + k] = st->data[(size_t)k * st->n_columns + ce] * PERCENT;
      if (buf[k] > buf[top]) top = k;
    }
    ser[ns++] = (hfdea_plot_series){.n = top + 1, .x = buf, .y = buf + n,
                                    .label = "end of dwell, rising",
                                    .style = HFDEA_PLOT_LINE_POINTS,
                                    .color = HFDEA_PLOT_COLOR_ORANGE, .marker = 0};
    ser[ns++] = (hfdea_plot_series){.n = n - top, .x = buf + top, .y = buf + n + top,
                                    .label = "end of dwell, falling",
                                    .style = HFDEA_PLOT_LINE_POINTS,
                                    .color = HFDEA_PLOT_COLOR_RED, .marker = 1};
  }
  char title[320];
  if (r->has_phase)
    snprintf(title, sizeof title, "%s: %.3g Hz, area %.3g V, lag %.2f°", s->name, r->frequency,
             r->loop_area, r->phase_lag_deg);
  else
    snprintf(title, sizeof title, "%s: %sloop area %.3g V", s->name,
             dwells ? "dwell-end " : "", r->loop_area);
  const hfdea_plot_spec spec = {.title = title, .x_label = "source voltage (kV)",
                                .y_label = "axial strain (%)", .series = ser, .n_series = ns};
  const int rc = ser[0].n > 0 ? hfdea_plot_lines(&spec, path) : HFDEA_OK;
  free(buf);
  return rc;
}

int hfdea_study_plot_response(const hfdea_scenario *s, hfdea_rundir *rd, double hanging_mass) {
  char path[HFDEA_PATH_LEN + 64];
  hfdea_table h, st;
  int has_st = 0;
  HFDEA_CALL(hfdea_response_read_tables(rd, &h, &st, &has_st));
  hfdea_response r;
  hist_arrays a = {0};
  int rc = hfdea_response_analyze(s, &h, has_st ? &st : NULL,
                                  hfdea_response_settle_time(s, hanging_mass), &r);
  if (rc == HFDEA_OK) rc = hist_read(&h, &a);
  if (rc == HFDEA_OK && r.n_levels > 0) {
    rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_STEP_RESPONSE, path, sizeof path);
    if (rc == HFDEA_OK) rc = step_plot(s, &a, &r, path);
    rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_STEP_RESPONSE, rc);
  }
  if (rc == HFDEA_OK && r.has_loop) {
    rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_HYSTERESIS, path, sizeof path);
    if (rc == HFDEA_OK) rc = loop_plot(s, &a, has_st ? &st : NULL, &r, path);
    rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_HYSTERESIS, rc);
  }
  hist_free(&a);
  hfdea_response_release(&r);
  hfdea_table_free(&h);
  if (has_st) hfdea_table_free(&st);
  return rc;
}
