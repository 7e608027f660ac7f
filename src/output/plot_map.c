/* A quantity over a two-parameter grid (plot.h: hfdea_plot_map), the map of
 * a design study.
 *
 * Why cells and not contours: a sweep's grid is coarse (a few values per
 * key) and may be uneven or logarithmic, and some points have no value (a
 * level they did not reach); a filled contour would invent values between
 * the points and across the holes.  Each grid point is a rectangle from half
 * way to its neighbours, filled with the colour of its own value, so what
 * is drawn is exactly what was computed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/plot_impl.h"

static const double MAP_CROSS_SCALE = 0.8;   /* the cross of a marked cell, relative to text */
static const double MAP_CROSS_AT = 0.8;      /* ... at this fraction of the cell from its left
                                                and bottom edges (out of the value's way) */
static const double MAP_VALUE_SCALE = 0.75;  /* a cell's printed value, relative to text     */
static const double MAP_DARK_LEVEL = 0.55;   /* on cells darker than this (cmap1 position) the
                                                value is printed in white                     */
enum { MAP_VALUE_DIGITS = 4 };

static int check_map(const hfdea_plot_map_spec *m, const char *png_path) {
  if (!m || !png_path || !m->x || !m->y || !m->z || m->nx < 1 || m->ny < 1)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "map plot: missing grid or values");
  for (int i = 0; i < m->nx; i++)
    if ((i && !(m->x[i] > m->x[i - 1])) || (m->log_x && !(m->x[i] > 0.0)))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "map plot: x values not increasing (and positive on a log axis)");
  for (int j = 0; j < m->ny; j++)
    if ((j && !(m->y[j] > m->y[j - 1])) || (m->log_y && !(m->y[j] > 0.0)))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "map plot: y values not increasing (and positive on a log axis)");
  return HFDEA_OK;
}

/* Cell edges of n grid values v (plotted coordinates: log10 on a log axis):
 * n + 1 values, half way between neighbours; a lone value gets a unit cell. */
static void cell_edges(const double *v, int n, int log_axis, double *edge) {
#define AT(i) (log_axis ? log10(v[i]) : v[i])
  if (n == 1) {
    const double c = AT(0), h = c != 0.0 ? PLOT_FLAT_SPAN * fabs(c) : 0.5;
    edge[0] = c - h;
    edge[1] = c + h;
    return;
  }
  for (int i = 1; i < n; i++) edge[i] = 0.5 * (AT(i - 1) + AT(i));
  edge[0] = AT(0) - (edge[1] - AT(0));
  edge[n] = AT(n - 1) + (AT(n - 1) - edge[n - 1]);
#undef AT
}

/* The colour bar's levels over the finite values of z. */
static int value_range(const hfdea_plot_map_spec *m, PLFLT *levels) {
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < m->nx * m->ny; k++)
    if (isfinite(m->z[k])) lo = fmin(lo, m->z[k]), hi = fmax(hi, m->z[k]);
  if (!(lo <= hi)) return 0;
  hfdea_pl_shade_levels(lo, hi, levels);
  return 1;
}

/* Fill, cross and label every cell. */
static void draw_cells(const hfdea_plot_map_spec *m, const double *ex, const double *ey,
                       const PLFLT *levels, int any, double text_scale) {
  const int labelled = m->nx <= HFDEA_PLOT_MAP_LABELLED && m->ny <= HFDEA_PLOT_MAP_LABELLED;
  const double lo = levels[0], hi = levels[PLOT_SHADE_LEVELS - 1];
  for (int j = 0; j < m->ny; j++)
    for (int i = 0; i < m->nx; i++) {
      const double z = m->z[j * m->nx + i];
      PLFLT px[4] = {ex[i], ex[i + 1], ex[i + 1], ex[i]};
      PLFLT py[4] = {ey[j], ey[j], ey[j + 1], ey[j + 1]};
      const double f = any && isfinite(z) ? hfdea_pl_clamp((z - lo) / (hi - lo), 0.0, 1.0) : 0.0;
      if (any && isfinite(z)) plcol1(f);
      else plcol0(CMAP0_GRID);
      plfill(4, px, py);
      plline(4, px, py); /* no light seam between antialiased neighbours */
      const double cx = 0.5 * (ex[i] + ex[i + 1]), cy = 0.5 * (ey[j] + ey[j + 1]);
      const int dark = isfinite(z) && f < MAP_DARK_LEVEL;
      plcol0(dark ? CMAP0_BG : CMAP0_FG);
      if (m->marked && m->marked[j * m->nx + i]) {
        plschr(0.0, text_scale * MAP_CROSS_SCALE);
        plptex(ex[i] + MAP_CROSS_AT * (ex[i + 1] - ex[i]), ey[j] + MAP_CROSS_AT * (ey[j + 1] - ey[j]),
               1.0, 0.0, 0.5, "×");
      }
      if (labelled && isfinite(z)) {
        char text[32];
        snprintf(text, sizeof text, "%.*g", MAP_VALUE_DIGITS, z);
        plschr(0.0, text_scale * MAP_VALUE_SCALE);
        plptex(cx, cy, 1.0, 0.0, 0.5, text);
      }
    }
  plschr(0.0, text_scale);
}

int hfdea_plot_map(const hfdea_plot_map_spec *m, const char *png_path) {
  HFDEA_CALL(check_map(m, png_path));
  if (m->nx > HFDEA_PLOT_MAX_SIDE - 1 || m->ny > HFDEA_PLOT_MAX_SIDE - 1)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "map plot: %d x %d cells (expected fewer than %d a side)",
                m->nx, m->ny, HFDEA_PLOT_MAX_SIDE);
  int width = m->width, height = m->height;
  HFDEA_CALL(hfdea_pl_check_size(&width, &height, HFDEA_PLOT_DEFAULT_WIDTH,
                                 HFDEA_PLOT_DEFAULT_HEIGHT));
  double *ex = malloc(sizeof(double) * (size_t)(m->nx + 1));
  double *ey = malloc(sizeof(double) * (size_t)(m->ny + 1));
  if (!ex || !ey) {
    free(ex);
    free(ey);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "map plot");
  }
  cell_edges(m->x, m->nx, m->log_x, ex);
  cell_edges(m->y, m->ny, m->log_y, ey);
  PLFLT levels[PLOT_SHADE_LEVELS];
  const int any = value_range(m, levels);
  plot_session ps;
  int rc = hfdea_pl_session_begin(&ps, png_path, width, height);
  if (rc == HFDEA_OK) {
    const page_box b = hfdea_pl_page_box(&ps, PLOT_MARGIN_RIGHT_CBAR_PX);
    plvpor(b.x0, b.x1, b.y0, b.y1);
    plwind(ex[0], ex[m->nx], ey[0], ey[m->ny]);
    hfdea_pl_field_colormap();
    draw_cells(m, ex, ey, levels, any, ps.text_scale);
    plcol0(CMAP0_FG);
    plbox(m->log_x ? "bcnstl" : "bcnst", 0.0, 0, m->log_y ? "bcnstvl" : "bcnstv", 0.0, 0);
    if (m->x_label) plmtex("b", PLOT_XLABEL_DISP, 0.5, 0.5, m->x_label);
    if (m->y_label) plmtex("l", PLOT_YLABEL_DISP, 0.5, 0.5, m->y_label);
    if (any) hfdea_pl_colorbar(m->z_label ? m->z_label : "", levels);
    char sub[2 * PLOT_LABEL_LEN];
    snprintf(sub, sizeof sub, "%s%s%s", m->subtitle ? m->subtitle : "",
             m->subtitle && m->marked_text ? ";  " : "", m->marked_text ? m->marked_text : "");
    hfdea_pl_draw_title(m->title, sub[0] ? sub : NULL, ps.text_scale);
    rc = hfdea_pl_session_end(&ps, png_path);
  }
  free(ex);
  free(ey);
  return rc;
}
