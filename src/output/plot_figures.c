/* The figures of a run (plot.h: strain history, strain vs voltage, charge
 * density, sweep, curve families, Bode), built on the generic line plots
 * (plot.c) from SI arrays converted to the displayed units here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/plot_impl.h"

/* ---- the figures ------------------------------------------------------------ */
static const char *const STRAIN_NAMES[] = {"axial", "inner radial", "outer radial", "thickness"};
static const hfdea_plot_color STRAIN_COLORS[] = {HFDEA_PLOT_COLOR_BLUE, HFDEA_PLOT_COLOR_ORANGE,
                                                 HFDEA_PLOT_COLOR_GREEN, HFDEA_PLOT_COLOR_RED};
enum { N_STRAINS = 4 };
/* Amplitude ratio of -3 dB (half the power): 1/√2. */
static const double HALF_POWER_AMPLITUDE = 0.70710678118654752440;

static void scale_copy(double *dst, const double *src, int n, double k) {
  for (int i = 0; i < n; i++) dst[i] = src[i] * k;
}

/* Series of the given strains in %, against s->x * x_scale, in a block that
 * the caller frees.  `extra` more arrays of n doubles are reserved after them. */
static int strain_series(const hfdea_plot_strains *s, double x_scale, int extra,
                         hfdea_plot_series *out, int *n_out, double **block, double **extra_out) {
  if (!s || s->n < 1 || !s->x) HFDEA_ERROR(HFDEA_ERR_INPUT, "strain plot: no data");
  const double *src[N_STRAINS] = {s->axial, s->inner_radial, s->outer_radial, s->thickness};
  double *b = malloc((size_t)(1 + N_STRAINS + extra) * (size_t)s->n * sizeof *b);
  if (!b) HFDEA_ERROR(HFDEA_ERR_MEMORY, "strain plot of %d points", s->n);
  scale_copy(b, s->x, s->n, x_scale);
  int m = 0;
  for (int q = 0; q < N_STRAINS; q++) {
    if (!src[q]) continue;
    double *y = b + (size_t)(1 + m) * s->n;
    scale_copy(y, src[q], s->n, PERCENT);
    out[m] = (hfdea_plot_series){.n = s->n, .x = b, .y = y, .label = STRAIN_NAMES[q],
                                 .style = HFDEA_PLOT_LINE, .color = STRAIN_COLORS[q]};
    m++;
  }
  if (m == 0) {
    free(b);
    HFDEA_ERROR(HFDEA_ERR_INPUT, "strain plot: no strain given");
  }
  *n_out = m;
  *block = b;
  if (extra_out) *extra_out = b + (size_t)(1 + N_STRAINS) * s->n;
  return HFDEA_OK;
}

/* The mark of a run's event (SI abscissa times x_scale); 0 if there is none. */
static int event_mark(const hfdea_plot_event *ev, double x_scale, hfdea_plot_mark *m) {
  if (!ev || !ev->label || !ev->label[0] || !isfinite(ev->at)) return 0;
  *m = (hfdea_plot_mark){.at = ev->at * x_scale, .to = ev->to > ev->at ? ev->to * x_scale : 0.0,
                         .label = ev->label, .color = HFDEA_PLOT_COLOR_RED, .dashed = 1};
  return 1;
}

/* With few points a line does not show where the values are: mark each. */
static void few_points_markers(hfdea_plot_series *series, int m, int n) {
  if (n > PLOT_FEW_POINTS) return;
  for (int k = 0; k < m; k++) {
    series[k].style = HFDEA_PLOT_LINE_POINTS;
    series[k].marker = k % PLOT_N_MARKERS;
  }
}

static int finish(int rc, const char *png_path, double *block) {
  free(block);
  if (rc < 0) return HFDEA_RECORD(rc, "%s", png_path);
  return rc;
}

/* Append the measured sets to `series` (from index *m) as markers in their
 * quantity's colour, x scaled by x_scale and the strain shown in %.  The
 * points live in *block_out and the labels in `labels` (caller frees the block). */
static int measured_series(const hfdea_plot_measured *measured, int n_measured, double x_scale,
                           const char *png_path, hfdea_plot_series *series, int *m,
                           double **block_out, char (*labels)[PLOT_LABEL_LEN]) {
  *block_out = NULL;
  if (n_measured < 0 || n_measured > PLOT_MAX_SERIES - N_STRAINS - 1 ||
      (n_measured && !measured))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: %d measured sets", png_path ? png_path : "plot", n_measured);
  size_t n_meas_pts = 0;
  for (int k = 0; k < n_measured; k++) {
    const hfdea_plot_measured *me = &measured[k];
    if (me->n < 1 || !me->x || !me->strain || (unsigned)me->quantity >= N_STRAINS)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: measured set %d: no data or unknown quantity",
                  png_path ? png_path : "plot", k);
    n_meas_pts += (size_t)me->n;
  }
  if (!n_meas_pts) return HFDEA_OK;
  double *mb = malloc(2 * n_meas_pts * sizeof *mb);
  if (!mb) HFDEA_ERROR(HFDEA_ERR_MEMORY, "measured points");
  size_t off = 0;
  for (int k = 0; k < n_measured; k++) {
    const hfdea_plot_measured *me = &measured[k];
    double *x = mb + off, *y = mb + off + me->n;
    off += 2 * (size_t)me->n;
    scale_copy(x, me->x, me->n, x_scale);
    scale_copy(y, me->strain, me->n, PERCENT);
    if (me->label && me->label[0])
      snprintf(labels[k], PLOT_LABEL_LEN, "%s", me->label);
    else
      snprintf(labels[k], PLOT_LABEL_LEN, "%s, measured", STRAIN_NAMES[me->quantity]);
    series[(*m)++] = (hfdea_plot_series){.n = me->n, .x = x, .y = y, .label = labels[k],
                                         .style = HFDEA_PLOT_POINTS,
                                         .color = STRAIN_COLORS[me->quantity],
                                         .marker = k % PLOT_N_MARKERS};
  }
  *block_out = mb;
  return HFDEA_OK;
}

int hfdea_plot_strain_history(const char *title, const hfdea_plot_strains *s,
                              const double *voltage_V, const hfdea_plot_measured *measured,
                              int n_measured, const hfdea_plot_event *event,
                              const char *png_path) {
  hfdea_plot_series series[PLOT_MAX_SERIES];
  int m = 0;
  double *block = NULL, *volt = NULL, *mb = NULL;
  double t_max = 0.0;
  if (s && s->x)
    for (int i = 0; i < s->n; i++)
      if (isfinite(s->x[i])) t_max = fmax(t_max, fabs(s->x[i]));
  int ms = t_max > 0.0 && t_max < 1.0;
  HFDEA_CALL(strain_series(s, ms ? MILLI : 1.0, voltage_V ? 1 : 0, series, &m, &block, &volt));
  if (voltage_V) {
    scale_copy(volt, voltage_V, s->n, KILO);
    series[m++] = (hfdea_plot_series){.n = s->n, .x = block, .y = volt,
                                      .label = "source voltage", .style = HFDEA_PLOT_LINE,
                                      .axis = HFDEA_PLOT_AXIS_RIGHT, .dashed = 1,
                                      .color = HFDEA_PLOT_COLOR_GREY};
  }
  char labels[PLOT_MAX_SERIES][PLOT_LABEL_LEN];
  int rc = measured_series(measured, n_measured, ms ? MILLI : 1.0, png_path, series, &m, &mb,
                           labels);
  if (rc != HFDEA_OK) return finish(rc, png_path, block);
  hfdea_plot_mark mark;
  hfdea_plot_spec sp = {.title = title, .x_label = ms ? "time (ms)" : "time (s)",
                        .y_label = "strain (%)", .y2_label = "source voltage (kV)",
                        .series = series, .n_series = m, .marks = &mark,
                        .n_marks = event_mark(event, ms ? MILLI : 1.0, &mark)};
  rc = hfdea_plot_lines(&sp, png_path);
  free(mb);
  return finish(rc, png_path, block);
}

int hfdea_plot_strain_voltage(const char *title, const hfdea_plot_strains *s,
                              const hfdea_plot_measured *measured, int n_measured,
                              const hfdea_plot_event *event, const char *png_path) {
  hfdea_plot_series series[PLOT_MAX_SERIES];
  int m = 0;
  double *block = NULL, *mb = NULL;
  HFDEA_CALL(strain_series(s, KILO, 0, series, &m, &block, NULL));
  few_points_markers(series, m, s->n);
  char labels[PLOT_MAX_SERIES][PLOT_LABEL_LEN];
  int rc = measured_series(measured, n_measured, KILO, png_path, series, &m, &mb, labels);
  if (rc != HFDEA_OK) return finish(rc, png_path, block);
  hfdea_plot_mark mark;
  hfdea_plot_spec sp = {.title = title, .x_label = "voltage (kV)", .y_label = "strain (%)",
                        .series = series, .n_series = m, .marks = &mark,
                        .n_marks = event_mark(event, KILO, &mark)};
  rc = hfdea_plot_lines(&sp, png_path);
  free(mb);
  return finish(rc, png_path, block);
}

int hfdea_plot_charge_density(const char *title, int n, const double *voltage_V,
                              const double *inner_C_m2, const double *outer_C_m2,
                              const char *png_path) {
  if (n < 1 || !voltage_V || (!inner_C_m2 && !outer_C_m2))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: charge density plot: no data", png_path ? png_path : "plot");
  static const struct { double scale; const char *unit; } units[] = {
      {1e9, "nC/m²"}, {1e6, "µC/m²"}, {1e3, "mC/m²"}, {1.0, "C/m²"}};
  const int n_units = (int)(sizeof units / sizeof units[0]);
  double peak = 0.0;
  for (int i = 0; i < n; i++) {
    if (inner_C_m2 && isfinite(inner_C_m2[i])) peak = fmax(peak, fabs(inner_C_m2[i]));
    if (outer_C_m2 && isfinite(outer_C_m2[i])) peak = fmax(peak, fabs(outer_C_m2[i]));
  }
  int u = 1; /* µC/m² when everything is zero */
  if (peak > 0.0)
    for (u = 0; u < n_units - 1 && peak * units[u].scale >= READABLE_MAX; u++) {
    }
  double *b = malloc(3 * (size_t)n * sizeof *b);
  if (!b) HFDEA_ERROR(HFDEA_ERR_MEMORY, "charge density plot of %d points", n);
  hfdea_plot_series series[2];
  int m = 0;
  scale_copy(b, voltage_V, n, KILO);
  if (inner_C_m2) {
    scale_copy(b + n, inner_C_m2, n, units[u].scale);
    series[m++] = (hfdea_plot_series){.n = n, .x = b, .y = b + n, .label = "inner electrode",
                                      .style = HFDEA_PLOT_LINE_POINTS,
                                      .color = HFDEA_PLOT_COLOR_ORANGE, .marker = 0};
  }
  if (outer_C_m2) {
    scale_copy(b + 2 * (size_t)n, outer_C_m2, n, units[u].scale);
    series[m++] = (hfdea_plot_series){.n = n, .x = b, .y = b + 2 * (size_t)n,
                                      .label = "outer electrode", .style = HFDEA_PLOT_LINE_POINTS,
                                      .color = HFDEA_PLOT_COLOR_GREEN, .marker = 1};
  }
  char ylabel[PLOT_LABEL_LEN];
  snprintf(ylabel, sizeof ylabel, "surface charge density (%s)", units[u].unit);
  hfdea_plot_spec sp = {.title = title, .x_label = "voltage (kV)", .y_label = ylabel,
                        .series = series, .n_series = m};
  return finish(hfdea_plot_lines(&sp, png_path), png_path, b);
}

int hfdea_plot_sweep(const char *title, const char *param_name, const char *param_unit,
                     double param_scale, const hfdea_plot_strains *s, const char *png_path) {
  hfdea_plot_series series[N_STRAINS];
  int m = 0;
  double *block = NULL;
  HFDEA_CALL(strain_series(s, param_scale > 0.0 ? param_scale : 1.0, 0, series, &m, &block, NULL));
  for (int k = 0; k < m; k++) series[k].style = HFDEA_PLOT_LINE_POINTS;
  for (int k = 0; k < m; k++) series[k].marker = k % PLOT_N_MARKERS;
  char xlabel[PLOT_LABEL_LEN];
  const char *name = param_name && param_name[0] ? param_name : "parameter";
  if (param_unit && param_unit[0])
    snprintf(xlabel, sizeof xlabel, "%s (%s)", name, param_unit);
  else
    snprintf(xlabel, sizeof xlabel, "%s", name);
  hfdea_plot_spec sp = {.title = title, .x_label = xlabel, .y_label = "strain (%)",
                        .series = series, .n_series = m};
  return finish(hfdea_plot_lines(&sp, png_path), png_path, block);
}

int hfdea_plot_family_lines(const char *title, const char *x_label, const char *y_label,
                            const hfdea_plot_family *f, const char *png_path) {
  if (!f || f->n_x < 1 || f->n_curves < 1 || f->n_curves > PLOT_MAX_SERIES || !f->x || !f->y ||
      !f->labels)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: family plot: no data or %d curves",
                png_path ? png_path : "plot", f ? f->n_curves : 0);
  hfdea_plot_series series[PLOT_MAX_SERIES];
  for (int c = 0; c < f->n_curves; c++)
    series[c] = (hfdea_plot_series){.n = f->n_x, .x = f->x, .y = f->y + (size_t)c * f->n_x,
                                    .label = f->labels[c], .style = HFDEA_PLOT_LINE_POINTS,
                                    .marker = c % PLOT_N_MARKERS};
  /* outside: a legend of one row per curve would otherwise need headroom
   * that leaves the data in part of the box */
  hfdea_plot_spec sp = {.title = title, .x_label = x_label, .y_label = y_label,
                        .series = series, .n_series = f->n_curves,
                        .legend = HFDEA_PLOT_LEGEND_OUTSIDE};
  HFDEA_CALL(hfdea_plot_lines(&sp, png_path));
  return HFDEA_OK;
}

/* The resonance and the -3 dB bandwidth as marks of the Bode panels: in
 * `amp` (also the -3 dB level) and `phase`; labels written into `text`. */
static void bode_marks(const hfdea_plot_bode_features *ft, hfdea_plot_mark *amp, int *n_amp,
                       hfdea_plot_mark *phase, int *n_phase, char (*text)[PLOT_LABEL_LEN]) {
  *n_amp = *n_phase = 0;
  if (!ft) return;
  if (ft->resonance_Hz > 0.0) {
    if (ft->quality_factor > 0.0)
      snprintf(text[0], PLOT_LABEL_LEN, "resonance %.3g Hz, Q %.2g", ft->resonance_Hz,
               ft->quality_factor);
    else
      snprintf(text[0], PLOT_LABEL_LEN, "resonance %.3g Hz", ft->resonance_Hz);
    amp[(*n_amp)++] = (hfdea_plot_mark){.at = ft->resonance_Hz, .label = text[0],
                                        .color = HFDEA_PLOT_COLOR_RED};
    phase[(*n_phase)++] = (hfdea_plot_mark){.at = ft->resonance_Hz, .color = HFDEA_PLOT_COLOR_RED};
  }
  if (ft->bandwidth_Hz > 0.0) {
    snprintf(text[1], PLOT_LABEL_LEN, "-3 dB bandwidth %.3g Hz", ft->bandwidth_Hz);
    amp[(*n_amp)++] = (hfdea_plot_mark){.at = ft->bandwidth_Hz, .label = text[1],
                                        .color = HFDEA_PLOT_COLOR_PURPLE, .dashed = 1};
    phase[(*n_phase)++] = (hfdea_plot_mark){.at = ft->bandwidth_Hz,
                                            .color = HFDEA_PLOT_COLOR_PURPLE, .dashed = 1};
  }
  if (ft->static_amplitude > 0.0) {
    snprintf(text[2], PLOT_LABEL_LEN, "static / √2");
    amp[(*n_amp)++] = (hfdea_plot_mark){.horizontal = 1,
                                        .at = ft->static_amplitude * PERCENT * HALF_POWER_AMPLITUDE,
                                        .label = text[2], .color = HFDEA_PLOT_COLOR_GREY,
                                        .dashed = 1};
  }
}

int hfdea_plot_bode(const char *title, const hfdea_plot_bode_series *s, int n_series,
                    const hfdea_plot_bode_features *features, const char *png_path) {
  if (!s || n_series < 1 || n_series > PLOT_MAX_SERIES)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: %d Bode series", png_path ? png_path : "plot", n_series);
  size_t total = 0;
  for (int k = 0; k < n_series; k++) {
    if (s[k].n < 1 || !s[k].frequency_Hz || !s[k].amplitude || !s[k].phase_deg)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: Bode series %d: no data", png_path ? png_path : "plot", k);
    total += (size_t)s[k].n;
  }
  double *b = malloc(total * sizeof *b);
  if (!b) HFDEA_ERROR(HFDEA_ERR_MEMORY, "Bode plot");
  hfdea_plot_series amp[PLOT_MAX_SERIES], ph[PLOT_MAX_SERIES];
  size_t off = 0;
  for (int k = 0; k < n_series; k++) {
    scale_copy(b + off, s[k].amplitude, s[k].n, PERCENT);
    amp[k] = (hfdea_plot_series){.n = s[k].n, .x = s[k].frequency_Hz, .y = b + off,
                                 .label = s[k].label, .style = s[k].style,
                                 .marker = k % PLOT_N_MARKERS};
    ph[k] = amp[k];
    ph[k].y = s[k].phase_deg;
    off += (size_t)s[k].n;
  }
  hfdea_plot_mark amp_marks[3], phase_marks[2];
  int n_amp = 0, n_phase = 0;
  char text[3][PLOT_LABEL_LEN];
  bode_marks(features, amp_marks, &n_amp, phase_marks, &n_phase, text);
  hfdea_plot_spec panels[2] = {
      {.title = title, .subtitle = features ? features->note : NULL,
       .y_label = "axial strain amplitude (%)", .log_x = 1, .log_y = 1, .series = amp,
       .n_series = n_series, .legend = HFDEA_PLOT_LEGEND_OUTSIDE, .marks = amp_marks,
       .n_marks = n_amp},
      {.x_label = "frequency (Hz)", .y_label = "phase (°)", .log_x = 1, .series = ph,
       .n_series = n_series, .legend = HFDEA_PLOT_LEGEND_NONE, .marks = phase_marks,
       .n_marks = n_phase}};
  return finish(hfdea_plot_panels(panels, 2, PLOT_BODE_WIDTH, PLOT_BODE_HEIGHT, png_path),
                png_path, b);
}
