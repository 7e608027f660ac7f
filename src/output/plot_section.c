/* The r-z section of the wall coloured by a nodal field (plot.h,
 * hfdea_plot_section): a whole-length panel with the radial scale stretched,
 * and zooms at true aspect where the section is not uniform.
 *
 * Why two kinds of panel: the wall of a hollow fiber is ~100 times longer
 * than thick (93 µm x 20 mm), so no single picture shows both the length
 * and the wall.  The whole-length panel stretches r to show where the ends
 * and the electrode edges are and how the wall changes along the fiber (it
 * says how much r is stretched); each zoom draws one end zone or electrode
 * edge with r and z to one scale, which is what the 2-D model is for.
 *
 * Drawing: plshades over the curvilinear grid of the nodes (pltr2) for the
 * field, the outlines of both states, the covered outer surface as a thick
 * line, clamps as grey blocks beyond the end faces.  PLplot clips all of it
 * to each panel's window. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/plot_impl.h"

/* Layout, pixels at text scale 1. */
static const double SECTION_HEAD_PX = 200.0;  /* title and three legend lines     */
static const double SECTION_WHOLE_PX = 300.0; /* whole-length panel box height     */
static const double SECTION_ZOOM_PX = 230.0;  /* zoom panel box height             */
static const double SECTION_GAP_PX = 115.0;   /* axis labels below a panel, caption above the next */
static const double SECTION_FOOT_PX = 88.0;   /* axis labels of the last panel      */
static const double SECTION_LEGEND_DISP = 3.3;/* legend lines above the first caption (char heights) */
static const double SECTION_LEGEND_STEP = 1.3;
static const double SECTION_TITLE_DISP = 7.3;
static const double SECTION_Z_MARGIN = 0.03;  /* whole panel: z margin each side (of the span) */
static const double SECTION_R_MARGIN = 0.15;  /* r margin each side (of the span)   */
static const double SECTION_CLAMP_WIDTH = 0.015; /* clamp block, fraction of the z window */
static const double SECTION_ELECTRODE_WIDTH = 6.0;
static const double SECTION_CLAMP_TEXT = 0.7; /* "clamped" text relative to labels  */

/* Fill a shade polygon and stroke its edge in the same colour: antialiased
 * neighbouring polygons otherwise leave faint light seams between them. */
static void fill_without_seams(PLINT n, PLFLT_VECTOR x, PLFLT_VECTOR y) {
  plfill(n, x, y);
  plline(n, x, y);
  if (n > 1) pljoin(x[n - 1], y[n - 1], x[0], y[0]);
}

/* One panel: its viewport, its window (m) and units, the shift of the shown
 * state's z, and the z shown as 0 (a zoom's axis is the distance from its
 * feature: absolute positions of ~20 mm in µm would need a power of ten). */
typedef struct panel_frame {
  double vx0, vx1, vy0, vy1; /* normalised page coordinates */
  double z_lo, z_hi, r_lo, r_hi;
  double lz, lr;             /* m -> displayed unit         */
  double shift;              /* m                            */
  double origin;             /* m                            */
} panel_frame;

/* Node k of the shown state (shifted) or of the reference, in displayed units. */
static void node_xy(const hfdea_plot_section_spec *sp, const panel_frame *f, int ref, int k,
                    PLFLT *x, PLFLT *y) {
  *x = ((ref ? sp->z_ref[k] : sp->z[k] + f->shift) - f->origin) * f->lz;
  *y = (ref ? sp->r_ref[k] : sp->r[k]) * f->lr;
}

/* Closed outline of the grid (bottom, outer side, top, inner side). */
static int draw_outline(const hfdea_plot_section_spec *sp, const panel_frame *f, int ref) {
  const int nr = sp->nodes_r, nz = sp->nodes_z, n = 2 * (nr - 1) + 2 * (nz - 1) + 1;
  PLFLT *x = malloc(2 * (size_t)n * sizeof *x);
  if (!x) HFDEA_ERROR(HFDEA_ERR_MEMORY, "section outline");
  PLFLT *y = x + n;
  int m = 0;
  for (int i = 0; i < nr - 1; i++) node_xy(sp, f, ref, i, &x[m], &y[m]), m++;
  for (int j = 0; j < nz - 1; j++) node_xy(sp, f, ref, nr - 1 + nr * j, &x[m], &y[m]), m++;
  for (int i = nr - 1; i > 0; i--) node_xy(sp, f, ref, i + nr * (nz - 1), &x[m], &y[m]), m++;
  for (int j = nz - 1; j >= 0; j--) node_xy(sp, f, ref, nr * j, &x[m], &y[m]), m++;
  plline(m, x, y);
  free(x);
  return HFDEA_OK;
}

/* The covered outer surface of the shown state: a thick line. */
static int draw_electrode(const hfdea_plot_section_spec *sp, const panel_frame *f) {
  const int n = sp->electrode_j1 - sp->electrode_j0 + 1;
  if (n < 2) return HFDEA_OK;
  PLFLT *x = malloc(2 * (size_t)n * sizeof *x);
  if (!x) HFDEA_ERROR(HFDEA_ERR_MEMORY, "section electrode");
  for (int j = 0; j < n; j++)
    node_xy(sp, f, 0, sp->nodes_r - 1 + sp->nodes_r * (sp->electrode_j0 + j), &x[j], &x[n + j]);
  plcol0(hfdea_pl_color(HFDEA_PLOT_COLOR_ORANGE));
  plwidth(SECTION_ELECTRODE_WIDTH);
  plline(n, x, x + n);
  free(x);
  return HFDEA_OK;
}

/* A grey block beyond the end face of row j (the shown state's), on the
 * side away from the wall (`outward` -1 below, +1 above), labelled. */
static void draw_clamp(const hfdea_plot_section_spec *sp, const panel_frame *f, int j,
                       int outward, double text_scale) {
  double z_face = outward < 0 ? INFINITY : -INFINITY, r_lo = INFINITY, r_hi = -INFINITY;
  for (int i = 0; i < sp->nodes_r; i++) {
    PLFLT x, y;
    node_xy(sp, f, 0, i + sp->nodes_r * j, &x, &y);
    z_face = outward < 0 ? fmin(z_face, x) : fmax(z_face, x);
    r_lo = fmin(r_lo, y);
    r_hi = fmax(r_hi, y);
  }
  const double w = SECTION_CLAMP_WIDTH * (f->z_hi - f->z_lo) * f->lz * outward;
  PLFLT x[4] = {z_face, z_face + w, z_face + w, z_face}, y[4] = {r_lo, r_lo, r_hi, r_hi};
  plcol0(hfdea_pl_color(HFDEA_PLOT_COLOR_GREY));
  plfill(4, x, y);
  plschr(0.0, text_scale * SECTION_CLAMP_TEXT);
  plptex(z_face + 1.5 * w, 0.5 * (r_lo + r_hi), 0.0, 1.0, 0.5, "clamped");
  plschr(0.0, text_scale);
}

/* The axial node rows with a node of either state inside the window, plus
 * one each side; *j1 < *j0 if none. */
static void shown_rows(const hfdea_plot_section_spec *sp, const panel_frame *f, int *j0, int *j1) {
  *j0 = sp->nodes_z;
  *j1 = -1;
  for (int j = 0; j < sp->nodes_z; j++)
    for (int i = 0; i < sp->nodes_r; i++) {
      const int k = i + sp->nodes_r * j;
      const double zc = sp->z[k] + f->shift, zr = sp->z_ref[k];
      if ((zc >= f->z_lo && zc <= f->z_hi) || (zr >= f->z_lo && zr <= f->z_hi)) {
        if (j < *j0) *j0 = j;
        *j1 = j;
      }
    }
  if (*j1 < 0) return;
  if (*j0 > 0) (*j0)--;
  if (*j1 < sp->nodes_z - 1) (*j1)++;
}

/* The field over rows j0..j1 of the shown state. */
static int draw_field(const hfdea_plot_section_spec *sp, const panel_frame *f, int j0, int j1,
                      double vs, const PLFLT *levels) {
  const int nx = j1 - j0 + 1, ny = sp->nodes_r;
  const size_t cells = (size_t)nx * (size_t)ny;
  PLFLT **col = malloc(3 * (size_t)nx * sizeof *col), *data = malloc(3 * cells * sizeof *data);
  if (!col || !data) {
    free(col);
    free(data);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "section grid %d x %d", sp->nodes_r, sp->nodes_z);
  }
  PLFLT **xg = col, **yg = col + nx, **val = col + 2 * nx;
  for (int c = 0; c < nx; c++) {
    xg[c] = data + (size_t)c * ny;
    yg[c] = data + cells + (size_t)c * ny;
    val[c] = data + 2 * cells + (size_t)c * ny;
    for (int i = 0; i < ny; i++) {
      const int k = i + sp->nodes_r * (j0 + c);
      node_xy(sp, f, 0, k, &xg[c][i], &yg[c][i]);
      val[c][i] = sp->value[k] * vs;
    }
  }
  PLcGrid2 cg = {.xg = xg, .yg = yg, .zg = NULL, .nx = nx, .ny = ny};
  plwidth(PLOT_SEAM_WIDTH);
  plshades((PLFLT_MATRIX)val, nx, ny, NULL, 0.0, 0.0, 0.0, 0.0, levels, PLOT_SHADE_LEVELS, 1.0, 0,
           0.0, fill_without_seams, 0, pltr2, &cg);
  free(col);
  free(data);
  return HFDEA_OK;
}

static const char *unit_name(double l) { return l == MICRO ? "µm" : "mm"; }

/* One panel: field, outlines, electrode, clamps, box, labels and caption. */
static int draw_panel(const hfdea_plot_section_spec *sp, const panel_frame *f, double vs,
                      const PLFLT *levels, const char *caption, double text_scale) {
  plvpor(f->vx0, f->vx1, f->vy0, f->vy1);
  plwind((f->z_lo - f->origin) * f->lz, (f->z_hi - f->origin) * f->lz, f->r_lo * f->lr,
         f->r_hi * f->lr);
  int j0, j1;
  shown_rows(sp, f, &j0, &j1);
  int rc = j1 >= j0 ? draw_field(sp, f, j0, j1, vs, levels) : HFDEA_OK;
  if (rc == HFDEA_OK && sp->electrode_j0 <= sp->electrode_j1) rc = draw_electrode(sp, f);
  plcol0(CMAP0_FG);
  plwidth(PLOT_OUTLINE_WIDTH);
  if (rc == HFDEA_OK) rc = draw_outline(sp, f, 0);
  pllsty(PLOT_LINE_DASHED);
  if (rc == HFDEA_OK) rc = draw_outline(sp, f, 1);
  pllsty(PLOT_LINE_SOLID);
  if (sp->clamped_bottom) draw_clamp(sp, f, 0, -1, text_scale);
  if (sp->clamped_top) draw_clamp(sp, f, sp->nodes_z - 1, +1, text_scale);
  plcol0(CMAP0_FG);
  plwidth(PLOT_GRID_WIDTH);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  char xl[PLOT_LABEL_LEN], yl[PLOT_LABEL_LEN];
  if (f->origin != 0.0)
    snprintf(xl, sizeof xl, "z - z#d0#u (%s), z#d0#u = %.5g mm in the reference state",
             unit_name(f->lz), f->origin * MILLI);
  else
    snprintf(xl, sizeof xl, "axial position z (%s)", unit_name(f->lz));
  snprintf(yl, sizeof yl, "r (%s)", unit_name(f->lr));
  plmtex("b", PLOT_XLABEL_DISP, 0.5, 0.5, xl);
  plmtex("l", PLOT_YLABEL_DISP, 0.5, 0.5, yl);
  if (caption) {
    plschr(0.0, text_scale * PLOT_SUBTITLE_SCALE);
    plmtex("t", PLOT_SUBTITLE_DISP, 0.0, 0.0, caption);
    plschr(0.0, text_scale);
  }
  return rc;
}

/* The r range of both states' nodes within [z_lo, z_hi] (the shown one
 * shifted), with a margin; none: the whole section's. */
static void r_range(const hfdea_plot_section_spec *sp, double z_lo, double z_hi, double shift,
                    double *lo, double *hi) {
  range r = {0}, all = {0};
  for (int k = 0; k < sp->nodes_r * sp->nodes_z; k++) {
    hfdea_pl_range_add(&all, sp->r[k]);
    hfdea_pl_range_add(&all, sp->r_ref[k]);
    if (sp->z[k] + shift >= z_lo && sp->z[k] + shift <= z_hi) hfdea_pl_range_add(&r, sp->r[k]);
    if (sp->z_ref[k] >= z_lo && sp->z_ref[k] <= z_hi) hfdea_pl_range_add(&r, sp->r_ref[k]);
  }
  if (!r.any) r = all;
  const double m = SECTION_R_MARGIN * fmax(r.hi - r.lo, 1e-12 * fabs(r.hi));
  *lo = r.lo - m;
  *hi = r.hi + m;
}

/* A zoom's window at true aspect for a box of box_w x box_h pixels: the
 * requested z window, then z or r widened until one length is one length. */
static void zoom_window(const hfdea_plot_section_spec *sp, const hfdea_plot_section_zoom *zm,
                        double box_w, double box_h, panel_frame *f) {
  double z_lo = zm->z_min, z_hi = zm->z_max, r_lo, r_hi;
  for (int pass = 0; pass < 2; pass++) {
    r_range(sp, z_lo, z_hi, zm->shift, &r_lo, &r_hi);
    const double need_z = (r_hi - r_lo) * box_w / box_h;
    if (need_z > z_hi - z_lo) {
      if (zm->anchor == HFDEA_PLOT_ZOOM_LOW) z_hi = z_lo + need_z;
      else if (zm->anchor == HFDEA_PLOT_ZOOM_HIGH) z_lo = z_hi - need_z;
      else {
        const double c = 0.5 * (z_lo + z_hi);
        z_lo = c - 0.5 * need_z;
        z_hi = c + 0.5 * need_z;
      }
    }
  }
  const double need_r = (z_hi - z_lo) * box_h / box_w, c = 0.5 * (r_lo + r_hi);
  f->z_lo = z_lo;
  f->z_hi = z_hi;
  f->r_lo = c - 0.5 * need_r;
  f->r_hi = c + 0.5 * need_r;
  f->lz = f->lr = z_hi - z_lo < 1.0 / MILLI ? MICRO : MILLI;
  f->shift = zm->shift;
  f->origin = zm->origin;
}

static int check_section(const hfdea_plot_section_spec *sp, const char *png_path) {
  if (!png_path || !png_path[0]) HFDEA_ERROR(HFDEA_ERR_INPUT, "plot: no file name");
  if (!sp || sp->nodes_r < 2 || sp->nodes_z < 2 || !sp->r || !sp->z || !sp->value || !sp->r_ref ||
      !sp->z_ref)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: section needs both states on a grid of at least 2 x 2 "
                "nodes", png_path);
  if (sp->n_zooms < 0 || sp->n_zooms > HFDEA_PLOT_SECTION_MAX_ZOOMS)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: %d zooms (want 0 to %d)", png_path, sp->n_zooms,
                HFDEA_PLOT_SECTION_MAX_ZOOMS);
  for (int q = 0; q < sp->n_zooms; q++)
    if (!(sp->zoom[q].z_min < sp->zoom[q].z_max) || !isfinite(sp->zoom[q].shift))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: zoom %d has an empty window", png_path, q);
  if (sp->electrode_j0 <= sp->electrode_j1 &&
      (sp->electrode_j0 < 0 || sp->electrode_j1 >= sp->nodes_z))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: electrode rows %d..%d outside 0..%d", png_path,
                sp->electrode_j0, sp->electrode_j1, sp->nodes_z - 1);
  for (int k = 0; k < sp->nodes_r * sp->nodes_z; k++)
    if (!isfinite(sp->r[k]) || !isfinite(sp->z[k]) || !isfinite(sp->value[k]) ||
        !isfinite(sp->r_ref[k]) || !isfinite(sp->z_ref[k]))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: section node %d is not finite", png_path, k);
  return HFDEA_OK;
}

/* Colour levels over the field's range (displayed units). */
static void field_levels(const hfdea_plot_section_spec *sp, double vs, PLFLT *levels) {
  range rv = {0};
  for (int k = 0; k < sp->nodes_r * sp->nodes_z; k++) hfdea_pl_range_add(&rv, sp->value[k] * vs);
  hfdea_pl_shade_levels(rv.lo, rv.hi, levels);
}

/* Title and the legend lines above the whole-length panel (drawn in its
 * viewport). */
static void draw_head(const hfdea_plot_section_spec *sp, double text_scale) {
  char line[3][2 * PLOT_LABEL_LEN];
  snprintf(line[0], sizeof line[0], "dashed: %s", sp->ref_text ? sp->ref_text : "reference");
  snprintf(line[1], sizeof line[1], "filled: %s", sp->state_text ? sp->state_text : "shown state");
  snprintf(line[2], sizeof line[2], "%s%s", sp->electrode_j0 <= sp->electrode_j1
           ? "orange: the outer electrode (the inner one wets the whole bore)" : "",
           sp->clamped_bottom || sp->clamped_top ? ";  grey block: a clamped end" : "");
  if (sp->title) {
    plschr(0.0, text_scale * PLOT_TITLE_SCALE);
    plmtex("t", SECTION_TITLE_DISP, 0.5, 0.5, sp->title);
  }
  plschr(0.0, text_scale * PLOT_SUBTITLE_SCALE);
  for (int k = 0; k < 3; k++)
    plmtex("t", SECTION_LEGEND_DISP + (2 - k) * SECTION_LEGEND_STEP, 0.5, 0.5, line[k]);
  plschr(0.0, text_scale);
}

int hfdea_plot_section(const hfdea_plot_section_spec *sp, const char *png_path) {
  HFDEA_CALL(check_section(sp, png_path));
  int width = sp->width, height = 0;
  const double ts0 = hfdea_pl_text_scale(width > 0 ? width : HFDEA_PLOT_DEFAULT_WIDTH,
                                         HFDEA_PLOT_DEFAULT_HEIGHT);
  const double px = SECTION_HEAD_PX + SECTION_WHOLE_PX +
                    sp->n_zooms * (SECTION_GAP_PX + SECTION_ZOOM_PX) + SECTION_FOOT_PX;
  height = (int)ceil(px * ts0);
  HFDEA_CALL(hfdea_pl_check_size(&width, &height, HFDEA_PLOT_DEFAULT_WIDTH, height));
  plot_session ps;
  HFDEA_CALL(hfdea_pl_session_begin(&ps, png_path, width, height));
  /* the layout above is in pixels at the text scale of a default page */
  hfdea_pl_session_scale(&ps, ts0);
  const double ts = ts0, sy = ts / height, chr = ps.text_scale;
  const page_box box = hfdea_pl_page_box(&ps, PLOT_MARGIN_RIGHT_CBAR_PX);
  const double box_w = (box.x1 - box.x0) * width;
  const double vs = sp->value_scale > 0.0 ? sp->value_scale : KILO;
  PLFLT levels[PLOT_SHADE_LEVELS];
  field_levels(sp, vs, levels);
  hfdea_pl_field_colormap();

  /* the whole length: z with a margin for the clamps, r stretched */
  range rz = {0};
  for (int k = 0; k < sp->nodes_r * sp->nodes_z; k++) {
    hfdea_pl_range_add(&rz, sp->z[k]);
    hfdea_pl_range_add(&rz, sp->z_ref[k]);
  }
  const double zm = SECTION_Z_MARGIN * (rz.hi - rz.lo);
  panel_frame whole = {.vx0 = box.x0, .vx1 = box.x1, .vy1 = 1.0 - SECTION_HEAD_PX * sy,
                       .z_lo = rz.lo - zm, .z_hi = rz.hi + zm};
  whole.vy0 = whole.vy1 - SECTION_WHOLE_PX * sy;
  r_range(sp, -INFINITY, INFINITY, 0.0, &whole.r_lo, &whole.r_hi);
  whole.lz = whole.z_hi - whole.z_lo < 1.0 / MILLI ? MICRO : MILLI;
  whole.lr = whole.r_hi - whole.r_lo < 1.0 / MILLI ? MICRO : MILLI;
  const double stretch = (SECTION_WHOLE_PX * ts / (whole.r_hi - whole.r_lo)) /
                         (box_w / (whole.z_hi - whole.z_lo));
  char caption[PLOT_LABEL_LEN];
  snprintf(caption, sizeof caption, "%s; r stretched %.3g times against z",
           sp->whole_caption ? sp->whole_caption : "whole length", stretch);
  int rc = draw_panel(sp, &whole, vs, levels, caption, chr);
  draw_head(sp, chr);
  hfdea_pl_colorbar(sp->value_label ? sp->value_label : "potential (kV)", levels);

  double y1 = whole.vy0 - SECTION_GAP_PX * sy;
  for (int q = 0; q < sp->n_zooms && rc == HFDEA_OK; q++) {
    panel_frame f = {.vx0 = box.x0, .vx1 = box.x1, .vy1 = y1, .vy0 = y1 - SECTION_ZOOM_PX * sy};
    zoom_window(sp, &sp->zoom[q], box_w, SECTION_ZOOM_PX * ts, &f);
    rc = draw_panel(sp, &f, vs, levels, sp->zoom[q].caption, chr);
    y1 = f.vy0 - SECTION_GAP_PX * sy;
  }
  const int rc_end = hfdea_pl_session_end(&ps, png_path);
  if (rc < 0) return HFDEA_RECORD(rc, "%s", png_path);
  return rc_end;
}
