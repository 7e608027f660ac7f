/* Loss peak of a frequency response and its plot (loss_peak.h says what the
 * peak is and why the lag is measured against V²). */
#include "study/loss_peak.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/constants.h"
#include "core/search1d.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "output/plot.h"
#include "output/schema.h"
#include "study/study_impl.h"

#define DEG_PER_RAD (180.0 / HFDEA_PI)
#define PERCENT 100.0
/* Golden-section search: stop at this width in ln f (1). */
#define LOSS_REFINE_TOL 1e-7
enum { LOSS_REFINE_MAX_ITER = 200 };
/* The lag axis spans this many loss-peak lags, so that the material's few
 * degrees show and the resonance's run to 180° leaves the top (1). */
#define LAG_AXIS_PEAKS 3.0

double hfdea_loss_lag_deg(double complex z, double forcing) {
  double lag = ((forcing < 0.0 ? HFDEA_PI : 0.0) - carg(z)) * DEG_PER_RAD;
  return lag - 360.0 * floor((lag + 180.0) / 360.0); /* [-180, 180) */
}

/* Lags along the grid, unwrapped (each within 180° of the one before). */
static void grid_lags(int n, const double complex *z, double forcing, double *lag) {
  for (int i = 0; i < n; i++) {
    lag[i] = hfdea_loss_lag_deg(z[i], forcing);
    if (i > 0) lag[i] += 360.0 * round((lag[i - 1] - lag[i]) / 360.0);
  }
}

/* The refined lag at ln f = x, unwrapped next to `near`. */
static int lag_at(hfdea_phasor_fn phasor, void *ctx, double x, double forcing, double near,
                  double *lag) {
  double complex z = 0.0;
  HFDEA_CALL(phasor(ctx, exp(x), &z));
  *lag = hfdea_loss_lag_deg(z, forcing);
  *lag += 360.0 * round((near - *lag) / 360.0);
  return HFDEA_OK;
}

/* The lag at ln f = x near a given one (search1d's callback). */
typedef struct lag_ctx {
  hfdea_phasor_fn phasor;
  void *ctx;
  double forcing, near;
} lag_ctx;

static int lag_of(void *ctx, double x, double *lag) {
  const lag_ctx *c = ctx;
  return lag_at(c->phasor, c->ctx, x, c->forcing, c->near, lag);
}

/* Golden section for the maximum of the lag on [lo, hi] (ln f). */
static int golden(hfdea_phasor_fn phasor, void *ctx, double lo, double hi, double forcing,
                  double near, double *x_best) {
  lag_ctx c = {phasor, ctx, forcing, near};
  return hfdea_golden_max(lag_of, &c, lo, hi, LOSS_REFINE_TOL, LOSS_REFINE_MAX_ITER, x_best);
}

/* Vertex of the parabola through (x_k, y_k), k = 0, 1, 2: abscissa and value. */
static void parabola(const double x[3], const double y[3], double *xv, double *yv) {
  const double d01 = (y[1] - y[0]) / (x[1] - x[0]), d12 = (y[2] - y[1]) / (x[2] - x[1]);
  const double curv = (d12 - d01) / (x[2] - x[0]);
  *xv = 0.5 * (x[0] + x[1]) - d01 / (2.0 * curv);
  *yv = y[0] + d01 * (*xv - x[0]) + curv * (*xv - x[0]) * (*xv - x[1]);
}

int hfdea_loss_peak_find(int n, const double *f, const double complex *z, double forcing,
                         double f_max, hfdea_phasor_fn phasor, void *ctx, hfdea_loss_peak *out) {
  *out = (hfdea_loss_peak){0};
  if (n < 3 || forcing == 0.0) return HFDEA_OK;
  double *lag = malloc(sizeof(double) * (size_t)n);
  if (!lag) HFDEA_ERROR(HFDEA_ERR_MEMORY, "loss peak");
  grid_lags(n, z, forcing, lag);
  int best = -1;
  for (int i = 1; i < n - 1; i++) {
    if (f_max > 0.0 && f[i] >= f_max) break;
    if (lag[i] > lag[i - 1] && lag[i] >= lag[i + 1] && (best < 0 || lag[i] > lag[best])) best = i;
  }
  int rc = HFDEA_OK;
  if (best >= 0) {
    const double x[3] = {log(f[best - 1]), log(f[best]), log(f[best + 1])};
    double xv = x[1], lv = lag[best];
    if (phasor) {
      out->refinement = "golden-section search of the small-signal lag";
      rc = golden(phasor, ctx, x[0], x[2], forcing, lag[best], &xv);
    } else {
      out->refinement = "parabola through the three grid points around the maximum (ln f, lag)";
      parabola(x, lag + best - 1, &xv, &lv);
    }
    double complex zp = z[best];
    if (rc == HFDEA_OK && phasor) rc = phasor(ctx, exp(xv), &zp);
    if (rc == HFDEA_OK) {
      if (phasor) lv = hfdea_loss_lag_deg(zp, forcing);
      out->found = 1;
      out->frequency = exp(xv);
      out->lag_deg = lv;
      out->amplitude = cabs(zp);
      out->storage = out->amplitude * cos(lv / DEG_PER_RAD);
      out->loss = out->amplitude * sin(lv / DEG_PER_RAD);
    }
  }
  free(lag);
  return rc;
}

void hfdea_loss_peak_json(hfdea_json *j, const hfdea_loss_peak *p) {
  hfdea_json_key(j, "loss_peak");
  if (!p->found) {
    hfdea_json_null(j);
    return;
  }
  const char *const keys[] = {"frequency_Hz", "phase_lag_deg", "loss_tangent",
                               "amplitude_axial_strain", "storage_axial_strain",
                               "loss_axial_strain"};
  const double values[] = {p->frequency, p->lag_deg, tan(p->lag_deg / DEG_PER_RAD),
                           p->amplitude, p->storage, p->loss};
  hfdea_json_object(j);
  for (size_t k = 0; k < sizeof values / sizeof values[0]; k++) {
    hfdea_json_key(j, keys[k]);
    hfdea_json_number(j, values[k]);
  }
  hfdea_json_key(j, "refinement");
  hfdea_json_string(j, p->refinement);
  hfdea_json_close_object(j);
}

int hfdea_plot_loss(hfdea_rundir *rd, const char *title, int n, const double *f,
                    const double complex *z, double forcing, const hfdea_loss_peak *peak) {
  double *buf = malloc(sizeof(double) * 3 * (size_t)(n > 0 ? n : 1));
  if (!buf) HFDEA_ERROR(HFDEA_ERR_MEMORY, "loss plot");
  double *st = buf, *lo = buf + n, *lag = buf + 2 * n;
  grid_lags(n, z, forcing, lag);
  for (int i = 0; i < n; i++) {
    st[i] = cabs(z[i]) * cos(lag[i] / DEG_PER_RAD) * PERCENT;
    lo[i] = cabs(z[i]) * sin(lag[i] / DEG_PER_RAD) * PERCENT;
  }
  const double px = peak->frequency, pl = peak->lag_deg, pst = peak->storage * PERCENT,
               plo = peak->loss * PERCENT;
  const hfdea_plot_series parts[] = {
      {.n = n, .x = f, .y = st, .label = "storage part |ε| cos δ (in phase)",
       .color = HFDEA_PLOT_COLOR_BLUE},
      {.n = n, .x = f, .y = lo, .label = "loss part |ε| sin δ (in quadrature)",
       .color = HFDEA_PLOT_COLOR_RED},
      {.n = 1, .x = &px, .y = &plo, .label = "loss peak", .style = HFDEA_PLOT_POINTS,
       .color = HFDEA_PLOT_COLOR_BLACK, .marker = 3},
      {.n = 1, .x = &px, .y = &pst, .style = HFDEA_PLOT_POINTS, .color = HFDEA_PLOT_COLOR_BLACK,
       .marker = 3}};
  const hfdea_plot_series lags[] = {
      {.n = n, .x = f, .y = lag, .label = "lag δ of the axial strain",
       .color = HFDEA_PLOT_COLOR_GREEN},
      {.n = 1, .x = &px, .y = &pl, .label = "loss peak", .style = HFDEA_PLOT_POINTS,
       .color = HFDEA_PLOT_COLOR_BLACK, .marker = 3}};
  const int np = peak->found ? 4 : 2, nl = peak->found ? 2 : 1;
  const hfdea_plot_spec panels[2] = {
      {.title = title, .y_label = "axial strain amplitude (%)", .log_x = 1, .log_y = 1,
       .series = parts, .n_series = np},
      {.x_label = "frequency (Hz)", .y_label = "phase lag (°)", .log_x = 1, .series = lags,
       .n_series = nl, .y_min = 0.0,
       .y_max = peak->found ? LAG_AXIS_PEAKS * peak->lag_deg : 0.0}};
  char path[HFDEA_PATH_LEN + 32];
  int rc = hfdea_study_plot_begin(rd, HFDEA_PLOT_LOSS, path, sizeof path);
  if (rc == HFDEA_OK) rc = hfdea_plot_panels(panels, 2, 0, 0, path);
  rc = hfdea_study_plot_commit(rd, HFDEA_PLOT_LOSS, rc);
  free(buf);
  return rc;
}
