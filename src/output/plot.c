/* PNG plots through PLplot's pngcairo device (see plot.h for the API).
 *
 * Why PLplot: it is a plain C library packaged by Debian (libplplot-dev,
 * plplot-driver-cairo), renders in-process to PNG with antialiased UTF-8
 * text through cairo/pango (µ, °, ² work), and has what the figures need
 * built in: log axes, a second y axis, legends, filled shading of a field on
 * a curvilinear grid (plshades + pltr2) and colour bars.  gnuplot would mean
 * spawning a process and writing data files; that was the fallback only.
 *
 * PLplot state: every plot opens a stream of its own (plmkstrm), sets the
 * device and file, draws, ends that stream with plend1 and makes the
 * caller's stream current again.  plend() is never called: it would end
 * every stream, and re-loading the drivers after it leaks a little on each
 * plot, while plend1 leaves only the (constant-size) font caches of
 * fontconfig and pango, which valgrind reports however often we plot.
 * Not thread-safe (PLplot's stream table is global).
 *
 * PLplot's failure modes are guarded before they can bite: plinit() would
 * prompt on stdin for an unknown device and plOpenFile() would prompt or
 * exit() for an unwritable file, so the device list is checked and the file
 * is opened once here first.  Normal plotting prints nothing. */
#include "output/plot.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "hfdea/status.h"

/* ---- layout and look: named constants ------------------------------------- */
enum {
  PLOT_MAX_SERIES = HFDEA_PLOT_MAX_SERIES,
  PLOT_MAX_PANELS = 8,
  PLOT_MAX_DEVICES = 128,      /* size of the device list asked from PLplot      */
  PLOT_PANEL_HEIGHT = 450,     /* default pixels per panel of hfdea_plot_panels  */
  PLOT_BODE_WIDTH = 1200,
  PLOT_BODE_HEIGHT = 1000,
  PLOT_LABEL_LEN = 256,        /* composed labels                                */
  PLOT_SHADE_LEVELS = 65,      /* level edges of the section shading (64 bands)  */
  PLOT_CMAP1_COLORS = 256,
  PLOT_LEGEND_SYMBOLS = 3,     /* markers in a legend sample                     */
  PLOT_LINE_DASHED = 2,        /* PLplot line style: short dashes                */
  PLOT_LINE_SOLID = 1,
  PLOT_SEGMENT_SAMPLES = 16,   /* samples per segment for the legend placement   */
  PLOT_N_MARKERS = 4
};

/* cmap0: background, foreground, grid, then the hfdea_plot_color palette. */
enum { CMAP0_BG = 0, CMAP0_FG = 1, CMAP0_GRID = 2, CMAP0_PALETTE = 3 };

/* Page margins hold text, so they are in pixels at text scale 1. */
static const double PLOT_MARGIN_LEFT_PX = 145.0;
static const double PLOT_MARGIN_RIGHT_PX = 45.0;
static const double PLOT_MARGIN_RIGHT_Y2_PX = 130.0;  /* right axis numbers and label */
static const double PLOT_MARGIN_RIGHT_CBAR_PX = 190.0; /* colour bar and its label    */
static const double PLOT_MARGIN_BOTTOM_PX = 88.0;
static const double PLOT_MARGIN_TOP_PX = 80.0;
static const double PLOT_PANEL_GAP_PX = 60.0;  /* between stacked panels          */
static const double PLOT_X_MARGIN_MARKERS = 0.02; /* x margin when markers are drawn */
static const double PLOT_Y_MARGIN = 0.05;      /* fraction of the y span each side */
static const double PLOT_FLAT_SPAN = 0.05;     /* relative widening of a flat range */
static const double PLOT_REF_WIDTH = 1200.0;   /* page size the text size is tuned for */
static const double PLOT_REF_HEIGHT = 800.0;
static const double PLOT_TEXT_SCALE_MIN = 0.7;
static const double PLOT_TEXT_SCALE_MAX = 2.0;
static const double PLOT_TITLE_SCALE = 1.2;    /* title text relative to labels   */
static const double PLOT_SUBTITLE_SCALE = 0.85;
static const double PLOT_MARKER_SCALE = 0.75;  /* marker glyph relative to text   */
static const double PLOT_LEGEND_TEXT_SCALE = 0.9; /* legend text relative to labels */
static const double PLOT_LINE_WIDTH = 2.5;
static const double PLOT_SEAM_WIDTH = 1.0;     /* stroke that hides shading seams */
static const double PLOT_GRID_WIDTH = 1.0;
static const double PLOT_OUTLINE_WIDTH = 1.5;
static const double PLOT_XLABEL_DISP = 3.0;    /* label offsets in character heights */
static const double PLOT_YLABEL_DISP = 5.3;
static const double PLOT_Y2LABEL_DISP = 4.6;
static const double PLOT_TITLE_DISP = 1.6;
static const double PLOT_TITLE_DISP_SUB = 2.2; /* title above a subtitle          */
static const double PLOT_SUBTITLE_DISP = 1.0;
static const double PLOT_LEGEND_OFFSET = 0.015;/* legend inset, viewport units    */
static const double PLOT_LEGEND_SAMPLE = 0.07; /* line sample length, viewport units */
static const double PLOT_LEGEND_EST_W = 0.30;  /* legend size estimate for placement */
static const double PLOT_LEGEND_EST_ROW = 0.07;
static const double PLOT_LEGEND_EST_PAD = 0.04;
static const double PLOT_LEGEND_TEXT_OFFSET = 0.8;
static const double PLOT_LEGEND_TEXT_SPACING = 2.2;
static const double PLOT_CBAR_OFFSET = 0.03;   /* colour bar: gap and thickness   */
static const double PLOT_CBAR_THICKNESS = 0.035;
static const double PLOT_ASPECT_TOLERANCE = 4.0; /* to scale if within this factor */
static const double PLOT_SECTION_R_MARGIN = 0.08;

static const double PERCENT = 100.0;
static const double KILO = 1e-3;               /* V -> kV                         */
static const double MILLI = 1e3;               /* s -> ms, m -> mm                */
static const double MICRO = 1e6;               /* m -> µm                         */
static const double READABLE_MAX = 1000.0;     /* displayed values kept below this */
static const double LOG_FIXED_MIN_DECADE = -3.0; /* log labels in fixed point (0.001 .. */
static const double LOG_FIXED_MAX_DECADE = 4.0;  /* .. 10000), else as 10 to a power   */

static const unsigned char PNG_SIGNATURE[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
static const unsigned char PNG_IEND[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};

/* Marker glyphs (UTF-8, in DejaVu Sans): circle, square, triangle, diamond. */
static const char *const PLOT_MARKERS[PLOT_N_MARKERS] = {"●", "■", "▲", "◆"};

static void set_palette(void) {
  /* white, black, light grey grid, then the order of hfdea_plot_color */
  static const PLINT r[] = {255, 0, 225, 31, 255, 44, 214, 148, 140, 227, 188, 23, 110, 0};
  static const PLINT g[] = {255, 0, 225, 119, 127, 160, 39, 103, 86, 119, 189, 190, 110, 0};
  static const PLINT b[] = {255, 0, 225, 180, 14, 44, 40, 189, 75, 194, 34, 207, 110, 0};
  _Static_assert(sizeof r / sizeof r[0] == (size_t)CMAP0_PALETTE + HFDEA_PLOT_COLOR_COUNT - 1,
                 "palette size");
  plscmap0(r, g, b, (PLINT)(sizeof r / sizeof r[0]));
}

/* A perceptually uniform map (viridis control points) for the section field. */
static void set_field_colormap(void) {
  static const PLFLT pos[] = {0.0, 0.25, 0.5, 0.75, 1.0};
  static const PLFLT red[] = {0.267, 0.231, 0.129, 0.369, 0.993};
  static const PLFLT green[] = {0.005, 0.322, 0.565, 0.788, 0.906};
  static const PLFLT blue[] = {0.329, 0.546, 0.551, 0.383, 0.144};
  plscmap1n(PLOT_CMAP1_COLORS);
  plscmap1l(1, (PLINT)(sizeof pos / sizeof pos[0]), pos, red, green, blue, NULL);
}

static PLINT color_index(hfdea_plot_color c) { return CMAP0_PALETTE + (PLINT)c - 1; }

static double clampd(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

/* ---- the PLplot session ----------------------------------------------------- */
typedef struct plot_session {
  PLINT previous;   /* caller's current stream, restored at the end */
  int width, height;
  double text_scale;
} plot_session;

static int device_available(const char *name) {
  const char *menu[PLOT_MAX_DEVICES] = {0}, *devs[PLOT_MAX_DEVICES] = {0};
  const char **pm = menu, **pd = devs; /* PLplot fills (*pm)[i] and (*pd)[i] */
  int n = PLOT_MAX_DEVICES;
  plgDevs(&pm, &pd, &n);
  for (int i = 0; i < n; i++)
    if (devs[i] && strcmp(devs[i], name) == 0) return 1;
  return 0;
}

/* Text grows with the page (geometric mean of the two sides' ratios). */
static double text_scale_of(int width, int height) {
  return clampd(sqrt(width / PLOT_REF_WIDTH * (height / PLOT_REF_HEIGHT)), PLOT_TEXT_SCALE_MIN,
                PLOT_TEXT_SCALE_MAX);
}

static int session_begin(plot_session *ps, const char *png_path, int width, int height) {
  if (!device_available("pngcairo"))
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "PLplot has no pngcairo device (install Debian package plplot-driver-cairo)");
  /* PLplot would prompt or exit() on a file it cannot open: find out here. */
  FILE *probe = fopen(png_path, "wb");
  if (!probe) HFDEA_ERROR(HFDEA_ERR_IO, "%s: cannot write plot: %s", png_path, strerror(errno));
  fclose(probe);

  ps->width = width;
  ps->height = height;
  ps->text_scale = text_scale_of(width, height);
  plgstrm(&ps->previous);
  PLINT stream = -1;
  plmkstrm(&stream);
  if (stream < 0) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "PLplot: no free stream for %s", png_path);
  plsdev("pngcairo");
  plsfnam(png_path);
  plspage(0.0, 0.0, width, height, 0, 0);
  set_palette();
  plinit();
  pladv(0);
  plschr(0.0, ps->text_scale);
  return HFDEA_OK;
}

/* End the stream (this writes the PNG), restore the caller's stream, and check
 * that a complete PNG came out (signature first, IEND chunk last). */
static int session_end(plot_session *ps, const char *png_path) {
  plend1();
  plsstrm(ps->previous);
  FILE *f = fopen(png_path, "rb");
  if (!f) HFDEA_ERROR(HFDEA_ERR_IO, "%s: plot not written: %s", png_path, strerror(errno));
  unsigned char head[sizeof PNG_SIGNATURE], tail[sizeof PNG_IEND];
  int ok = fread(head, 1, sizeof head, f) == sizeof head &&
           memcmp(head, PNG_SIGNATURE, sizeof head) == 0 &&
           fseek(f, -(long)sizeof tail, SEEK_END) == 0 &&
           fread(tail, 1, sizeof tail, f) == sizeof tail &&
           memcmp(tail, PNG_IEND, sizeof tail) == 0;
  fclose(f);
  if (!ok) HFDEA_ERROR(HFDEA_ERR_IO, "%s: PLplot did not write a complete PNG", png_path);
  return HFDEA_OK;
}

/* The plot box of the page in normalised coordinates, given the right margin. */
typedef struct page_box {
  double x0, x1, y0, y1;
} page_box;

static page_box page_box_of(const plot_session *ps, double right_px) {
  double sx = ps->text_scale / ps->width, sy = ps->text_scale / ps->height;
  return (page_box){PLOT_MARGIN_LEFT_PX * sx, 1.0 - right_px * sx, PLOT_MARGIN_BOTTOM_PX * sy,
                    1.0 - PLOT_MARGIN_TOP_PX * sy};
}

/* ---- ranges ---------------------------------------------------------------- */
typedef struct range {
  double lo, hi;
  int any;
} range;

/* The plotted coordinate of a data value: log10 on a log axis, NAN if it cannot be shown. */
static double axis_value(double v, int log_axis) {
  if (!isfinite(v)) return NAN;
  if (log_axis) return v > 0.0 ? log10(v) : NAN;
  return v;
}

static void range_add(range *r, double v) {
  if (isnan(v)) return;
  if (!r->any) {
    r->lo = r->hi = v;
    r->any = 1;
  } else {
    r->lo = fmin(r->lo, v);
    r->hi = fmax(r->hi, v);
  }
}

/* Fix the range from the caller's limits (if min < max) or the data, widening a
 * flat range and adding `margin` (fraction of the span) each side. */
static void range_finish(range *r, double fixed_min, double fixed_max, int log_axis,
                         double margin) {
  if (fixed_min < fixed_max) {
    double a = axis_value(fixed_min, log_axis), b = axis_value(fixed_max, log_axis);
    if (!isnan(a) && !isnan(b)) {
      r->lo = a;
      r->hi = b;
      r->any = 1;
      return;
    }
  }
  if (!r->any) {
    r->lo = 0.0;
    r->hi = 1.0;
    r->any = 1;
    return;
  }
  if (r->hi - r->lo <= PLOT_FLAT_SPAN * 1e-6 * fmax(fabs(r->lo), fabs(r->hi))) {
    double w = fabs(r->lo) > 0.0 ? PLOT_FLAT_SPAN * fabs(r->lo) : 1.0;
    if (log_axis) w = 1.0; /* one decade */
    r->lo -= w;
    r->hi += w;
    return;
  }
  double span = r->hi - r->lo;
  r->lo -= margin * span;
  r->hi += margin * span;
}

/* ---- validation ------------------------------------------------------------ */
static int check_size(int *w, int *h, int default_w, int default_h) {
  if (*w <= 0) *w = default_w;
  if (*h <= 0) *h = default_h;
  if (*w > HFDEA_PLOT_MAX_SIDE || *h > HFDEA_PLOT_MAX_SIDE)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "plot size %d x %d above the limit %d", *w, *h,
                HFDEA_PLOT_MAX_SIDE);
  return HFDEA_OK;
}

static int check_spec(const hfdea_plot_spec *sp, int index) {
  if (!sp) HFDEA_ERROR(HFDEA_ERR_INPUT, "panel %d: no spec", index);
  if (sp->n_series < 1 || sp->n_series > PLOT_MAX_SERIES || !sp->series)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "panel %d: %d series (want 1 to %d)", index, sp->n_series,
                PLOT_MAX_SERIES);
  if ((unsigned)sp->legend > HFDEA_PLOT_LEGEND_NONE)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "panel %d: unknown legend position %d", index, (int)sp->legend);
  for (int k = 0; k < sp->n_series; k++) {
    const hfdea_plot_series *s = &sp->series[k];
    if (s->n < 1 || !s->x || !s->y)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "panel %d, series %d (%s): no data", index, k,
                  s->label ? s->label : "unlabelled");
    if ((unsigned)s->style > HFDEA_PLOT_LINE_POINTS || (unsigned)s->axis > HFDEA_PLOT_AXIS_RIGHT ||
        (unsigned)s->color >= HFDEA_PLOT_COLOR_COUNT || s->marker < 0 ||
        s->marker >= PLOT_N_MARKERS)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "panel %d, series %d: style, axis, colour or marker out of range",
                  index, k);
  }
  return HFDEA_OK;
}

/* ---- one panel ------------------------------------------------------------- */
typedef struct panel_ranges {
  range x, y, y2;
  int has_y2;
} panel_ranges;

static void panel_ranges_compute(const hfdea_plot_spec *sp, panel_ranges *pr) {
  memset(pr, 0, sizeof *pr);
  for (int k = 0; k < sp->n_series; k++) {
    const hfdea_plot_series *s = &sp->series[k];
    int right = s->axis == HFDEA_PLOT_AXIS_RIGHT;
    int log_y = right ? sp->log_y2 : sp->log_y;
    if (right) pr->has_y2 = 1;
    for (int i = 0; i < s->n; i++) {
      double x = axis_value(s->x[i], sp->log_x), y = axis_value(s->y[i], log_y);
      if (isnan(x) || isnan(y)) continue;
      range_add(&pr->x, x);
      range_add(right ? &pr->y2 : &pr->y, y);
    }
  }
  int markers = 0;
  for (int k = 0; k < sp->n_series; k++) markers |= sp->series[k].style != HFDEA_PLOT_LINE;
  range_finish(&pr->x, sp->x_min, sp->x_max, sp->log_x, markers ? PLOT_X_MARGIN_MARKERS : 0.0);
  range_finish(&pr->y, sp->y_min, sp->y_max, sp->log_y, PLOT_Y_MARGIN);
  range_finish(&pr->y2, sp->y2_min, sp->y2_max, sp->log_y2, PLOT_Y_MARGIN);
}

/* The legend corner that covers the fewest data samples (ties: TL, TR, BL, BR). */
static hfdea_plot_legend legend_auto(const hfdea_plot_spec *sp, const panel_ranges *pr,
                                     int n_entries, long *covered) {
  const double w = PLOT_LEGEND_EST_W;
  const double h = fmin(1.0, PLOT_LEGEND_EST_PAD + PLOT_LEGEND_EST_ROW * n_entries);
  long count[HFDEA_PLOT_LEGEND_NONE] = {0}; /* indexed by corner */
  for (int k = 0; k < sp->n_series; k++) {
    const hfdea_plot_series *s = &sp->series[k];
    int right = s->axis == HFDEA_PLOT_AXIS_RIGHT;
    const range *ry = right ? &pr->y2 : &pr->y;
    int log_y = right ? sp->log_y2 : sp->log_y;
    double px = NAN, py = NAN;
    for (int i = 0; i < s->n; i++) {
      double x = (axis_value(s->x[i], sp->log_x) - pr->x.lo) / (pr->x.hi - pr->x.lo);
      double y = (axis_value(s->y[i], log_y) - ry->lo) / (ry->hi - ry->lo);
      if (isnan(x) || isnan(y)) {
        px = py = NAN;
        continue;
      }
      int samples = (s->style != HFDEA_PLOT_POINTS && !isnan(px)) ? PLOT_SEGMENT_SAMPLES : 1;
      for (int q = 1; q <= samples; q++) {
        double t = (double)q / samples;
        double sx = samples > 1 ? px + t * (x - px) : x, sy = samples > 1 ? py + t * (y - py) : y;
        int left = sx <= w, rgt = sx >= 1.0 - w, top = sy >= 1.0 - h, bot = sy <= h;
        count[HFDEA_PLOT_LEGEND_TOP_LEFT] += left && top;
        count[HFDEA_PLOT_LEGEND_TOP_RIGHT] += rgt && top;
        count[HFDEA_PLOT_LEGEND_BOTTOM_LEFT] += left && bot;
        count[HFDEA_PLOT_LEGEND_BOTTOM_RIGHT] += rgt && bot;
      }
      px = x;
      py = y;
    }
  }
  hfdea_plot_legend best = HFDEA_PLOT_LEGEND_TOP_LEFT;
  for (int c = HFDEA_PLOT_LEGEND_TOP_RIGHT; c < HFDEA_PLOT_LEGEND_NONE; c++)
    if (count[c] < count[best]) best = (hfdea_plot_legend)c;
  if (covered) *covered = count[best];
  return best;
}

static int legend_entries(const hfdea_plot_spec *sp) {
  int n = 0;
  for (int k = 0; k < sp->n_series; k++) n += sp->series[k].label && sp->series[k].label[0];
  return n;
}

/* When every corner of a fitted y range would hide data under the legend,
 * raise the top of the range by the legend's height so that it sits above
 * the curves (the range stays as given when the caller fixed it). */
static void legend_headroom(const hfdea_plot_spec *sp, panel_ranges *pr) {
  const int n = legend_entries(sp);
  if (n == 0 || sp->legend != HFDEA_PLOT_LEGEND_AUTO || sp->log_y || sp->y_min < sp->y_max)
    return;
  long covered = 0;
  legend_auto(sp, pr, n, &covered);
  if (covered == 0) return;
  const double h = fmin(0.6, PLOT_LEGEND_EST_PAD + PLOT_LEGEND_EST_ROW * n);
  const double span = pr->y.hi - pr->y.lo;
  pr->y.hi += span * h / (1.0 - h);
  if (pr->has_y2 && !sp->log_y2 && !(sp->y2_min < sp->y2_max))
    pr->y2.hi += (pr->y2.hi - pr->y2.lo) * h / (1.0 - h);
}

/* Draw one series in the current window; `col` is its cmap0 index. */
static int draw_series(const hfdea_plot_series *s, int log_x, int log_y, PLINT col,
                       double text_scale) {
  PLFLT *bx = malloc(2 * (size_t)s->n * sizeof *bx);
  if (!bx) HFDEA_ERROR(HFDEA_ERR_MEMORY, "plot series of %d points", s->n);
  PLFLT *by = bx + s->n;
  plcol0(col);
  plwidth(PLOT_LINE_WIDTH);
  pllsty(s->dashed ? PLOT_LINE_DASHED : PLOT_LINE_SOLID);
  if (s->style != HFDEA_PLOT_POINTS) {
    int run = 0;
    for (int i = 0; i <= s->n; i++) {
      double x = i < s->n ? axis_value(s->x[i], log_x) : NAN;
      double y = i < s->n ? axis_value(s->y[i], log_y) : NAN;
      if (!isnan(x) && !isnan(y)) {
        bx[run] = x;
        by[run] = y;
        run++;
        continue;
      }
      if (run >= 2) plline(run, bx, by);
      if (run == 1 && s->style == HFDEA_PLOT_LINE) { /* a lone point: show it */
        plschr(0.0, text_scale * PLOT_MARKER_SCALE);
        plstring(1, bx, by, PLOT_MARKERS[s->marker]);
        plschr(0.0, text_scale);
      }
      run = 0;
    }
  }
  pllsty(PLOT_LINE_SOLID);
  if (s->style != HFDEA_PLOT_LINE) {
    int m = 0;
    for (int i = 0; i < s->n; i++) {
      double x = axis_value(s->x[i], log_x), y = axis_value(s->y[i], log_y);
      if (isnan(x) || isnan(y)) continue;
      bx[m] = x;
      by[m] = y;
      m++;
    }
    plschr(0.0, text_scale * PLOT_MARKER_SCALE);
    if (m > 0) plstring(m, bx, by, PLOT_MARKERS[s->marker]);
    plschr(0.0, text_scale);
  }
  free(bx);
  return HFDEA_OK;
}

static void draw_legend(const hfdea_plot_spec *sp, const PLINT *colors, const panel_ranges *pr,
                        double text_scale) {
  PLINT opt[PLOT_MAX_SERIES], text_col[PLOT_MAX_SERIES], line_col[PLOT_MAX_SERIES];
  PLINT line_sty[PLOT_MAX_SERIES], sym_col[PLOT_MAX_SERIES], sym_num[PLOT_MAX_SERIES];
  PLFLT line_w[PLOT_MAX_SERIES], sym_scale[PLOT_MAX_SERIES];
  const char *text[PLOT_MAX_SERIES], *sym[PLOT_MAX_SERIES];
  int n = 0;
  for (int k = 0; k < sp->n_series; k++) {
    const hfdea_plot_series *s = &sp->series[k];
    if (!s->label || !s->label[0]) continue;
    opt[n] = (s->style != HFDEA_PLOT_POINTS ? PL_LEGEND_LINE : 0) |
             (s->style != HFDEA_PLOT_LINE ? PL_LEGEND_SYMBOL : 0);
    text_col[n] = CMAP0_FG;
    text[n] = s->label;
    line_col[n] = colors[k];
    line_sty[n] = s->dashed ? PLOT_LINE_DASHED : PLOT_LINE_SOLID;
    line_w[n] = PLOT_LINE_WIDTH;
    sym_col[n] = colors[k];
    sym_scale[n] = PLOT_MARKER_SCALE / PLOT_LEGEND_TEXT_SCALE; /* relative to the text */
    sym_num[n] = PLOT_LEGEND_SYMBOLS;
    sym[n] = PLOT_MARKERS[s->marker];
    n++;
  }
  if (n == 0 || sp->legend == HFDEA_PLOT_LEGEND_NONE) return;
  hfdea_plot_legend where = sp->legend;
  if (where == HFDEA_PLOT_LEGEND_AUTO) where = legend_auto(sp, pr, n, NULL);
  PLINT pos = PL_POSITION_INSIDE | PL_POSITION_VIEWPORT;
  pos |= (where == HFDEA_PLOT_LEGEND_TOP_LEFT || where == HFDEA_PLOT_LEGEND_TOP_RIGHT)
             ? PL_POSITION_TOP : PL_POSITION_BOTTOM;
  pos |= (where == HFDEA_PLOT_LEGEND_TOP_LEFT || where == HFDEA_PLOT_LEGEND_BOTTOM_LEFT)
             ? PL_POSITION_LEFT : PL_POSITION_RIGHT;
  PLFLT lw = 0.0, lh = 0.0;
  plwidth(PLOT_GRID_WIDTH);
  pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, pos, PLOT_LEGEND_OFFSET,
           PLOT_LEGEND_OFFSET, PLOT_LEGEND_SAMPLE, CMAP0_BG, CMAP0_FG, PLOT_LINE_SOLID, 0, 0, n,
           opt, PLOT_LEGEND_TEXT_OFFSET, text_scale * PLOT_LEGEND_TEXT_SCALE,
           PLOT_LEGEND_TEXT_SPACING, 0.0, text_col, text,
           NULL, NULL, NULL, NULL, line_col, line_sty, line_w, sym_col, sym_scale, sym_num, sym);
}

/* Box options for an axis: base letters, plus "l" on a log axis and "f" (0.01,
 * 0.1, 1, ...) when its decades are few enough to write out. */
static void axis_opts(char *out, size_t n, const char *base, int log_axis, const range *r) {
  int fixed = r->lo >= LOG_FIXED_MIN_DECADE - 1.0 && r->hi <= LOG_FIXED_MAX_DECADE + 1.0;
  snprintf(out, n, "%s%s", base, log_axis ? (fixed ? "lf" : "l") : "");
}

static void draw_title(const char *title, const char *subtitle, double text_scale) {
  if (title && title[0]) {
    plschr(0.0, text_scale * PLOT_TITLE_SCALE);
    plmtex("t", subtitle ? PLOT_TITLE_DISP_SUB : PLOT_TITLE_DISP, 0.5, 0.5, title);
  }
  if (subtitle && subtitle[0]) {
    plschr(0.0, text_scale * PLOT_SUBTITLE_SCALE);
    plmtex("t", PLOT_SUBTITLE_DISP, 0.5, 0.5, subtitle);
  }
  plschr(0.0, text_scale);
}

static int draw_panel(const hfdea_plot_spec *sp, double vx0, double vx1, double vy0, double vy1,
                      double text_scale) {
  panel_ranges pr;
  panel_ranges_compute(sp, &pr);
  legend_headroom(sp, &pr);
  PLINT colors[PLOT_MAX_SERIES];
  int used[HFDEA_PLOT_COLOR_COUNT] = {0};
  for (int k = 0; k < sp->n_series; k++)
    if (sp->series[k].color != HFDEA_PLOT_COLOR_AUTO) used[sp->series[k].color] = 1;
  for (int k = 0, next = HFDEA_PLOT_COLOR_BLUE; k < sp->n_series; k++) {
    hfdea_plot_color c = sp->series[k].color;
    if (c == HFDEA_PLOT_COLOR_AUTO) {
      int tries = 0;
      while (used[next] && tries++ < HFDEA_PLOT_COLOR_COUNT)
        next = next + 1 < HFDEA_PLOT_COLOR_COUNT ? next + 1 : HFDEA_PLOT_COLOR_BLUE;
      c = (hfdea_plot_color)next;
      used[next] = 1;
    }
    colors[k] = color_index(c);
  }
  char xo[16], yo[16];
  plvpor(vx0, vx1, vy0, vy1);
  plwind(pr.x.lo, pr.x.hi, pr.y.lo, pr.y.hi);
  /* grid, then the box over it */
  plcol0(CMAP0_GRID);
  plwidth(PLOT_GRID_WIDTH);
  axis_opts(xo, sizeof xo, "g", sp->log_x, &pr.x);
  axis_opts(yo, sizeof yo, "g", sp->log_y, &pr.y);
  plbox(xo, 0.0, 0, yo, 0.0, 0);
  plcol0(CMAP0_FG);
  axis_opts(xo, sizeof xo, "bcnst", sp->log_x, &pr.x);
  axis_opts(yo, sizeof yo, pr.has_y2 ? "bnstv" : "bcnstv", sp->log_y, &pr.y);
  plbox(xo, 0.0, 0, yo, 0.0, 0);
  if (sp->x_label) plmtex("b", PLOT_XLABEL_DISP, 0.5, 0.5, sp->x_label);
  if (sp->y_label) plmtex("l", PLOT_YLABEL_DISP, 0.5, 0.5, sp->y_label);
  draw_title(sp->title, NULL, text_scale);
  int rc = HFDEA_OK;
  for (int k = 0; k < sp->n_series && rc == HFDEA_OK; k++)
    if (sp->series[k].axis == HFDEA_PLOT_AXIS_LEFT)
      rc = draw_series(&sp->series[k], sp->log_x, sp->log_y, colors[k], text_scale);
  if (pr.has_y2 && rc == HFDEA_OK) {
    plwind(pr.x.lo, pr.x.hi, pr.y2.lo, pr.y2.hi);
    plcol0(CMAP0_FG);
    plwidth(PLOT_GRID_WIDTH);
    axis_opts(yo, sizeof yo, "cmstv", sp->log_y2, &pr.y2);
    plbox("", 0.0, 0, yo, 0.0, 0);
    if (sp->y2_label) plmtex("r", PLOT_Y2LABEL_DISP, 0.5, 0.5, sp->y2_label);
    for (int k = 0; k < sp->n_series && rc == HFDEA_OK; k++)
      if (sp->series[k].axis == HFDEA_PLOT_AXIS_RIGHT)
        rc = draw_series(&sp->series[k], sp->log_x, sp->log_y2, colors[k], text_scale);
  }
  if (rc == HFDEA_OK) draw_legend(sp, colors, &pr, text_scale);
  plwidth(PLOT_GRID_WIDTH);
  return rc;
}

/* ---- public: lines and panels ------------------------------------------------ */
int hfdea_plot_panels(const hfdea_plot_spec *panels, int n_panels, int width, int height,
                      const char *png_path) {
  if (!png_path || !png_path[0]) HFDEA_ERROR(HFDEA_ERR_INPUT, "plot: no file name");
  if (!panels || n_panels < 1 || n_panels > PLOT_MAX_PANELS)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: %d panels (want 1 to %d)", png_path, n_panels,
                PLOT_MAX_PANELS);
  for (int p = 0; p < n_panels; p++) HFDEA_CALL(check_spec(&panels[p], p));
  HFDEA_CALL(check_size(&width, &height, HFDEA_PLOT_DEFAULT_WIDTH, PLOT_PANEL_HEIGHT * n_panels));
  int any_y2 = 0;
  for (int p = 0; p < n_panels; p++)
    for (int k = 0; k < panels[p].n_series; k++)
      any_y2 |= panels[p].series[k].axis == HFDEA_PLOT_AXIS_RIGHT;

  plot_session ps;
  HFDEA_CALL(session_begin(&ps, png_path, width, height));
  page_box box = page_box_of(&ps, any_y2 ? PLOT_MARGIN_RIGHT_Y2_PX : PLOT_MARGIN_RIGHT_PX);
  double gap = PLOT_PANEL_GAP_PX * ps.text_scale / height;
  double h = (box.y1 - box.y0 - gap * (n_panels - 1)) / n_panels;
  int rc = HFDEA_OK;
  for (int p = 0; p < n_panels && rc == HFDEA_OK; p++) {
    double y1 = box.y1 - p * (h + gap);
    rc = draw_panel(&panels[p], box.x0, box.x1, y1 - h, y1, ps.text_scale);
  }
  int rc_end = session_end(&ps, png_path);
  if (rc < 0) return hfdea_error_push(rc, __FILE__, __LINE__, __func__, "%s", png_path);
  return rc_end;
}

int hfdea_plot_lines(const hfdea_plot_spec *spec, const char *png_path) {
  if (!spec) HFDEA_ERROR(HFDEA_ERR_INPUT, "plot: no spec");
  int w = spec->width, h = spec->height;
  if (w <= 0) w = HFDEA_PLOT_DEFAULT_WIDTH;
  if (h <= 0) h = HFDEA_PLOT_DEFAULT_HEIGHT;
  HFDEA_CALL(hfdea_plot_panels(spec, 1, w, h, png_path));
  return HFDEA_OK;
}

/* ---- the figures ------------------------------------------------------------ */
static const char *const STRAIN_NAMES[] = {"axial", "inner radial", "outer radial", "thickness"};
static const hfdea_plot_color STRAIN_COLORS[] = {HFDEA_PLOT_COLOR_BLUE, HFDEA_PLOT_COLOR_ORANGE,
                                                 HFDEA_PLOT_COLOR_GREEN, HFDEA_PLOT_COLOR_RED};
enum { N_STRAINS = 4 };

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

static int finish(int rc, const char *png_path, double *block) {
  free(block);
  if (rc < 0) return hfdea_error_push(rc, __FILE__, __LINE__, "hfdea_plot", "%s", png_path);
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
                              int n_measured, const char *png_path) {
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
  hfdea_plot_spec sp = {.title = title, .x_label = ms ? "time (ms)" : "time (s)",
                        .y_label = "strain (%)", .y2_label = "source voltage (kV)",
                        .series = series, .n_series = m};
  rc = hfdea_plot_lines(&sp, png_path);
  free(mb);
  return finish(rc, png_path, block);
}

int hfdea_plot_strain_voltage(const char *title, const hfdea_plot_strains *s,
                              const hfdea_plot_measured *measured, int n_measured,
                              const char *png_path) {
  hfdea_plot_series series[PLOT_MAX_SERIES];
  int m = 0;
  double *block = NULL, *mb = NULL;
  HFDEA_CALL(strain_series(s, KILO, 0, series, &m, &block, NULL));
  char labels[PLOT_MAX_SERIES][PLOT_LABEL_LEN];
  int rc = measured_series(measured, n_measured, KILO, png_path, series, &m, &mb, labels);
  if (rc != HFDEA_OK) return finish(rc, png_path, block);
  hfdea_plot_spec sp = {.title = title, .x_label = "voltage (kV)", .y_label = "strain (%)",
                        .series = series, .n_series = m};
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
  hfdea_plot_spec sp = {.title = title, .x_label = x_label, .y_label = y_label,
                        .series = series, .n_series = f->n_curves};
  HFDEA_CALL(hfdea_plot_lines(&sp, png_path));
  return HFDEA_OK;
}

int hfdea_plot_bode(const char *title, const hfdea_plot_bode_series *s, int n_series,
                    const char *png_path) {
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
  hfdea_plot_spec panels[2] = {
      {.title = title, .y_label = "axial strain amplitude (%)", .log_x = 1, .log_y = 1,
       .series = amp, .n_series = n_series, .legend = HFDEA_PLOT_LEGEND_AUTO},
      {.x_label = "frequency (Hz)", .y_label = "phase (°)", .log_x = 1, .series = ph,
       .n_series = n_series, .legend = HFDEA_PLOT_LEGEND_NONE}};
  return finish(hfdea_plot_panels(panels, 2, PLOT_BODE_WIDTH, PLOT_BODE_HEIGHT, png_path),
                png_path, b);
}

/* ---- the section ------------------------------------------------------------- */

/* Fill a shade polygon and stroke its edge in the same colour: antialiased
 * neighbouring polygons otherwise leave faint light seams between them. */
static void fill_without_seams(PLINT n, PLFLT_VECTOR x, PLFLT_VECTOR y) {
  plfill(n, x, y);
  plline(n, x, y);
  if (n > 1) pljoin(x[n - 1], y[n - 1], x[0], y[0]);
}

/* Closed outline of a structured grid (bottom, outer side, top, inner side). */
static int draw_outline(const double *r, const double *z, int nr, int nz, double lr, double lz) {
  int n = 2 * (nr - 1) + 2 * (nz - 1) + 1;
  PLFLT *x = malloc(2 * (size_t)n * sizeof *x);
  if (!x) HFDEA_ERROR(HFDEA_ERR_MEMORY, "section outline");
  PLFLT *y = x + n;
  int m = 0;
  for (int i = 0; i < nr - 1; i++, m++) { x[m] = z[i] * lz; y[m] = r[i] * lr; }
  for (int j = 0; j < nz - 1; j++, m++) {
    int k = nr - 1 + nr * j;
    x[m] = z[k] * lz; y[m] = r[k] * lr;
  }
  for (int i = nr - 1; i > 0; i--, m++) {
    int k = i + nr * (nz - 1);
    x[m] = z[k] * lz; y[m] = r[k] * lr;
  }
  for (int j = nz - 1; j >= 0; j--, m++) {
    int k = nr * j;
    x[m] = z[k] * lz; y[m] = r[k] * lr;
  }
  plline(m, x, y);
  free(x);
  return HFDEA_OK;
}

typedef struct section_grid {
  PLFLT **xg, **yg, **val;  /* [column j][node i], over the shown columns */
  PLFLT *data;
  int nx, ny;
} section_grid;

static void section_grid_free(section_grid *g) {
  free(g->xg);
  free(g->data);
  memset(g, 0, sizeof *g);
}

static int section_grid_build(const hfdea_plot_section_spec *sp, int j0, int j1, double lr,
                              double lz, double vs, section_grid *g) {
  g->nx = j1 - j0 + 1;
  g->ny = sp->nodes_r;
  size_t cells = (size_t)g->nx * (size_t)g->ny;
  g->xg = malloc(3 * (size_t)g->nx * sizeof *g->xg);
  g->data = malloc(3 * cells * sizeof *g->data);
  if (!g->xg || !g->data) {
    section_grid_free(g);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "section grid %d x %d", sp->nodes_r, sp->nodes_z);
  }
  g->yg = g->xg + g->nx;
  g->val = g->yg + g->nx;
  for (int c = 0; c < g->nx; c++) {
    g->xg[c] = g->data + (size_t)c * g->ny;
    g->yg[c] = g->data + cells + (size_t)c * g->ny;
    g->val[c] = g->data + 2 * cells + (size_t)c * g->ny;
    for (int i = 0; i < g->ny; i++) {
      int k = i + sp->nodes_r * (j0 + c);
      g->xg[c][i] = sp->z[k] * lz;
      g->yg[c][i] = sp->r[k] * lr;
      g->val[c][i] = sp->value[k] * vs;
    }
  }
  return HFDEA_OK;
}

int hfdea_plot_section(const hfdea_plot_section_spec *sp, const char *png_path) {
  if (!png_path || !png_path[0]) HFDEA_ERROR(HFDEA_ERR_INPUT, "plot: no file name");
  if (!sp || sp->nodes_r < 2 || sp->nodes_z < 2 || !sp->r || !sp->z || !sp->value)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: section needs a grid of at least 2 x 2 nodes", png_path);
  if (!sp->r_ref != !sp->z_ref)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: give both r_ref and z_ref, or neither", png_path);
  int n_nodes = sp->nodes_r * sp->nodes_z;
  for (int k = 0; k < n_nodes; k++)
    if (!isfinite(sp->r[k]) || !isfinite(sp->z[k]) || !isfinite(sp->value[k]) ||
        (sp->r_ref && (!isfinite(sp->r_ref[k]) || !isfinite(sp->z_ref[k]))))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: section node %d is not finite", png_path, k);
  int width = sp->width, height = sp->height;
  HFDEA_CALL(check_size(&width, &height, HFDEA_PLOT_DEFAULT_WIDTH, HFDEA_PLOT_DEFAULT_HEIGHT));

  /* the shown columns: those reaching into the window, plus one each side */
  int windowed = sp->z_min < sp->z_max;
  int j0 = sp->nodes_z, j1 = -1;
  for (int j = 0; j < sp->nodes_z; j++) {
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < sp->nodes_r; i++) {
      lo = fmin(lo, sp->z[i + sp->nodes_r * j]);
      hi = fmax(hi, sp->z[i + sp->nodes_r * j]);
    }
    if (!windowed || (hi >= sp->z_min && lo <= sp->z_max)) {
      if (j < j0) j0 = j;
      j1 = j;
    }
  }
  if (j1 < 0) HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: no part of the section in the z window", png_path);
  if (j0 > 0) j0--;
  if (j1 < sp->nodes_z - 1) j1++;

  range rz = {0}, rr = {0}, rv = {0};
  for (int j = j0; j <= j1; j++)
    for (int i = 0; i < sp->nodes_r; i++) {
      int k = i + sp->nodes_r * j;
      range_add(&rz, sp->z[k]);
      range_add(&rr, sp->r[k]);
      if (sp->r_ref) range_add(&rr, sp->r_ref[k]);
      range_add(&rv, sp->value[k]);
    }
  if (windowed) {
    rz.lo = fmax(rz.lo, sp->z_min);
    rz.hi = fmin(rz.hi, sp->z_max);
  }
  double span_r = rr.hi - rr.lo;
  rr.lo -= PLOT_SECTION_R_MARGIN * span_r;
  rr.hi += PLOT_SECTION_R_MARGIN * span_r;
  /* viewport: to scale if the window's aspect is within tolerance of the box */
  plot_session geometry = {.width = width, .height = height,
                           .text_scale = text_scale_of(width, height)};
  page_box box = page_box_of(&geometry, PLOT_MARGIN_RIGHT_CBAR_PX);
  double box_w = (box.x1 - box.x0) * width, box_h = (box.y1 - box.y0) * height;
  double aspect = (rr.hi - rr.lo) / (rz.hi - rz.lo);
  double ratio = aspect / (box_h / box_w);
  int to_scale = ratio <= PLOT_ASPECT_TOLERANCE && ratio >= 1.0 / PLOT_ASPECT_TOLERANCE;
  /* lengths in µm below 1 mm, else mm: one unit for both axes when to scale */
  int micro_z = rz.hi - rz.lo < 1.0 / MILLI, micro_r = rr.hi - rr.lo < 1.0 / MILLI;
  if (to_scale) micro_z = micro_r = micro_z && micro_r;
  double lz = micro_z ? MICRO : MILLI, lr = micro_r ? MICRO : MILLI;
  double vs = sp->value_scale > 0.0 ? sp->value_scale : KILO;
  const char *vlabel = sp->value_label ? sp->value_label : "potential (kV)";
  double vlo = rv.lo * vs, vhi = rv.hi * vs;
  if (vlo > vhi) { double t = vlo; vlo = vhi; vhi = t; }
  if (vhi - vlo <= 0.0) {
    double w = fabs(vlo) > 0.0 ? PLOT_FLAT_SPAN * fabs(vlo) : 1.0;
    vlo -= w;
    vhi += w;
  }

  section_grid g = {0};
  HFDEA_CALL(section_grid_build(sp, j0, j1, lr, lz, vs, &g));
  PLFLT levels[PLOT_SHADE_LEVELS];
  for (int q = 0; q < PLOT_SHADE_LEVELS; q++)
    levels[q] = vlo + (vhi - vlo) * q / (PLOT_SHADE_LEVELS - 1);

  char exag[PLOT_LABEL_LEN] = "";
  if (sp->exaggeration > 0.0) snprintf(exag, sizeof exag, "deformation ×%g", sp->exaggeration);
  char outline[PLOT_LABEL_LEN] = "";
  if (sp->r_ref)
    snprintf(outline, sizeof outline, "dashed: %s", sp->ref_label ? sp->ref_label : "undeformed");
  const char *parts[] = {exag, outline,
                         to_scale ? "" : "r and z not to scale"};
  char subtitle[PLOT_LABEL_LEN] = "";
  for (size_t q = 0, len = 0; q < sizeof parts / sizeof parts[0]; q++)
    if (parts[q][0] && len < sizeof subtitle)
      len += (size_t)snprintf(subtitle + len, sizeof subtitle - len, "%s%s", len ? "; " : "",
                              parts[q]);

  plot_session ps;
  int rc = session_begin(&ps, png_path, width, height);
  if (rc < 0) {
    section_grid_free(&g);
    return hfdea_error_push(rc, __FILE__, __LINE__, __func__, "%s", png_path);
  }
  set_field_colormap();
  plwidth(PLOT_SEAM_WIDTH);
  if (to_scale)
    plvpas(box.x0, box.x1, box.y0, box.y1, aspect);
  else
    plvpor(box.x0, box.x1, box.y0, box.y1);
  plwind(rz.lo * lz, rz.hi * lz, rr.lo * lr, rr.hi * lr);
  PLcGrid2 cg = {.xg = g.xg, .yg = g.yg, .zg = NULL, .nx = g.nx, .ny = g.ny};
  plshades((PLFLT_MATRIX)g.val, g.nx, g.ny, NULL, 0.0, 0.0, 0.0, 0.0, levels, PLOT_SHADE_LEVELS,
           1.0, 0, 0.0, fill_without_seams, 0, pltr2, &cg);
  plcol0(CMAP0_FG);
  plwidth(PLOT_OUTLINE_WIDTH);
  rc = draw_outline(sp->r, sp->z, sp->nodes_r, sp->nodes_z, lr, lz);
  if (rc == HFDEA_OK && sp->r_ref) {
    pllsty(PLOT_LINE_DASHED);
    rc = draw_outline(sp->r_ref, sp->z_ref, sp->nodes_r, sp->nodes_z, lr, lz);
    pllsty(PLOT_LINE_SOLID);
  }
  plwidth(PLOT_GRID_WIDTH);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  char xl[PLOT_LABEL_LEN], yl[PLOT_LABEL_LEN];
  snprintf(xl, sizeof xl, "axial position z (%s)", micro_z ? "µm" : "mm");
  snprintf(yl, sizeof yl, "radial position r (%s)", micro_r ? "µm" : "mm");
  plmtex("b", PLOT_XLABEL_DISP, 0.5, 0.5, xl);
  plmtex("l", PLOT_YLABEL_DISP, 0.5, 0.5, yl);
  draw_title(sp->title, subtitle[0] ? subtitle : NULL, ps.text_scale);

  /* colour bar on the right of the box, the full box height */
  const PLINT label_opts[] = {PL_COLORBAR_LABEL_RIGHT};
  const char *labels[] = {vlabel};
  const char *axis[] = {"bcvtm"};
  const PLFLT ticks[] = {0.0};
  const PLINT sub_ticks[] = {0};
  const PLINT n_values[] = {PLOT_SHADE_LEVELS};
  const PLFLT *values[] = {levels};
  PLFLT cbw = 0.0, cbh = 0.0;
  plcolorbar(&cbw, &cbh, PL_COLORBAR_SHADE, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE |
             PL_POSITION_VIEWPORT, PLOT_CBAR_OFFSET, 0.0, PLOT_CBAR_THICKNESS, 1.0, CMAP0_BG,
             CMAP0_FG, PLOT_LINE_SOLID, 0.0, 0.0, 0, 0.0, 1, label_opts, labels, 1, axis, ticks,
             sub_ticks, n_values, values);
  int rc_end = session_end(&ps, png_path);
  section_grid_free(&g);
  if (rc < 0) return hfdea_error_push(rc, __FILE__, __LINE__, __func__, "%s", png_path);
  return rc_end;
}
