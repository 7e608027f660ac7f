/* PNG plots through PLplot's memcairo device (see plot.h for the API).
 *
 * Why PLplot: it is a plain C library packaged by Debian (libplplot-dev,
 * plplot-driver-cairo), renders in-process to PNG with antialiased UTF-8
 * text through cairo/pango (µ, °, ² work), and has what the figures need
 * built in: log axes, a second y axis, legends, filled shading of a field on
 * a curvilinear grid (plshades + pltr2) and colour bars.  gnuplot would mean
 * spawning a process and writing data files; that was the fallback only.
 *
 * PLplot state: every plot opens a stream of its own (plmkstrm), sets the
 * device and its memory (memcairo draws into our RGB pixels, which
 * plot_png.c writes: cheaper than pngcairo's PNG writing, same pixels),
 * draws, ends that stream with plend1 and makes the caller's stream current
 * again.  plend() is never called: it would end
 * every stream, and re-loading the drivers after it leaks a little on each
 * plot, while plend1 leaves only the (constant-size) font caches of
 * fontconfig and pango, which valgrind reports however often we plot.
 * Not thread-safe (PLplot's stream table is global).
 *
 * PLplot's failure modes are guarded before they can bite: plinit() would
 * prompt on stdin for an unknown device, so the device list is checked
 * first; the file is opened once before drawing, so that an unwritable path
 * fails at once.  Normal plotting prints nothing. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/plot_impl.h"

static const unsigned char PNG_SIGNATURE[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
static const unsigned char PNG_IEND[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};

/* Bytes of a pixel of the memcairo page (R, G, B), and the level of each
 * in the background colour (palette entry 0, white). */
enum { PLOT_RGB_BYTES = 3, PLOT_BACKGROUND_LEVEL = 255 };

static void set_palette(void) {
  /* white, black, light grey grid, then the order of hfdea_plot_color, then
   * the scratch entry (set where it is used) */
  static const PLINT r[] = {255, 0, 225, 31, 255, 44, 214, 148, 140, 227, 188, 23, 110, 0, 0};
  static const PLINT g[] = {255, 0, 225, 119, 127, 160, 39, 103, 86, 119, 189, 190, 110, 0, 0};
  static const PLINT b[] = {255, 0, 225, 180, 14, 44, 40, 189, 75, 194, 34, 207, 110, 0, 0};
  _Static_assert(sizeof r / sizeof r[0] == (size_t)CMAP0_SIZE, "palette size");
  plscmap0(r, g, b, (PLINT)(sizeof r / sizeof r[0]));
}


static int device_available(const char *name) {
  const char *menu[PLOT_MAX_DEVICES] = {0}, *devs[PLOT_MAX_DEVICES] = {0};
  const char **pm = menu, **pd = devs; /* PLplot fills (*pm)[i] and (*pd)[i] */
  int n = PLOT_MAX_DEVICES;
  plgDevs(&pm, &pd, &n);
  for (int i = 0; i < n; i++)
    if (devs[i] && strcmp(devs[i], name) == 0) return 1;
  return 0;
}

double hfdea_pl_text_scale(int width, int height) {
  return hfdea_pl_clamp(sqrt(width / PLOT_REF_WIDTH * (height / PLOT_REF_HEIGHT)), PLOT_TEXT_SCALE_MIN,
                PLOT_TEXT_SCALE_MAX);
}

int hfdea_pl_session_begin(plot_session *ps, const char *png_path, int width, int height) {
  ps->pixels = NULL;
  if (!device_available("memcairo"))
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "PLplot has no memcairo device (install Debian package plplot-driver-cairo)");
  /* find out before drawing that the file can be written */
  FILE *probe = fopen(png_path, "wb");
  if (!probe) HFDEA_ERROR(HFDEA_ERR_IO, "%s: cannot write plot: %s", png_path, strerror(errno));
  fclose(probe);
  /* memcairo draws over what the memory holds (it paints no background, as
   * pngcairo did): the page starts in the background colour */
  const size_t bytes = (size_t)width * (size_t)height * PLOT_RGB_BYTES;
  ps->pixels = malloc(bytes);
  if (!ps->pixels) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s: %d x %d pixels", png_path, width, height);
  memset(ps->pixels, PLOT_BACKGROUND_LEVEL, bytes);

  ps->width = width;
  ps->height = height;
  plgstrm(&ps->previous);
  PLINT stream = -1;
  plmkstrm(&stream);
  if (stream < 0) {
    free(ps->pixels);
    ps->pixels = NULL;
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "PLplot: no free stream for %s", png_path);
  }
  plsdev("memcairo");
  plsmem(width, height, ps->pixels);
  set_palette();
  plinit();
  pladv(0);
  hfdea_pl_session_scale(ps, hfdea_pl_text_scale(width, height));
  return HFDEA_OK;
}

void hfdea_pl_session_scale(plot_session *ps, double layout_scale) {
  ps->layout_scale = layout_scale;
  ps->text_scale = layout_scale * PLOT_REF_MEAN_SIDE / (0.5 * (ps->width + ps->height));
  plschr(0.0, ps->text_scale);
}

/* End the stream (memcairo copies its picture into ps->pixels), restore the
 * caller's stream, write the PNG and check that a complete one came out
 * (signature first, IEND chunk last). */
int hfdea_pl_session_end(plot_session *ps, const char *png_path) {
  plend1();
  plsstrm(ps->previous);
  const int rc = hfdea_pl_png_write(png_path, ps->pixels, ps->width, ps->height);
  free(ps->pixels);
  ps->pixels = NULL;
  HFDEA_CALL(rc);
  FILE *f = fopen(png_path, "rb");
  if (!f) HFDEA_ERROR(HFDEA_ERR_IO, "%s: plot not written: %s", png_path, strerror(errno));
  unsigned char head[sizeof PNG_SIGNATURE], tail[sizeof PNG_IEND];
  int ok = fread(head, 1, sizeof head, f) == sizeof head &&
           memcmp(head, PNG_SIGNATURE, sizeof head) == 0 &&
           fseek(f, -(long)sizeof tail, SEEK_END) == 0 &&
           fread(tail, 1, sizeof tail, f) == sizeof tail &&
           memcmp(tail, PNG_IEND, sizeof tail) == 0;
  fclose(f);
  if (!ok) HFDEA_ERROR(HFDEA_ERR_IO, "%s: an incomplete PNG was written", png_path);
  return HFDEA_OK;
}


page_box hfdea_pl_page_box(const plot_session *ps, double right_px) {
  double sx = ps->layout_scale / ps->width, sy = ps->layout_scale / ps->height;
  return (page_box){PLOT_MARGIN_LEFT_PX * sx, 1.0 - right_px * sx, PLOT_MARGIN_BOTTOM_PX * sy,
                    1.0 - PLOT_MARGIN_TOP_PX * sy};
}

double hfdea_pl_axis_value(double v, int log_axis) {
  if (!isfinite(v)) return NAN;
  if (log_axis) return v > 0.0 ? log10(v) : NAN;
  return v;
}

void hfdea_pl_range_add(range *r, double v) {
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
void hfdea_pl_range_finish(range *r, double fixed_min, double fixed_max, int log_axis,
                         double margin) {
  if (fixed_min < fixed_max) {
    double a = hfdea_pl_axis_value(fixed_min, log_axis), b = hfdea_pl_axis_value(fixed_max, log_axis);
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
int hfdea_pl_check_size(int *w, int *h, int default_w, int default_h) {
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
  if ((unsigned)sp->legend > HFDEA_PLOT_LEGEND_OUTSIDE)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "panel %d: unknown legend position %d", index, (int)sp->legend);
  if (sp->n_marks < 0 || sp->n_marks > HFDEA_PLOT_MAX_MARKS || (sp->n_marks && !sp->marks))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "panel %d: %d marks (want 0 to %d)", index, sp->n_marks,
                HFDEA_PLOT_MAX_MARKS);
  for (int k = 0; k < sp->n_marks; k++)
    if (!isfinite(sp->marks[k].at) || (unsigned)sp->marks[k].color >= HFDEA_PLOT_COLOR_COUNT)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "panel %d, mark %d: not finite or colour out of range", index,
                  k);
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
  double legend_w, legend_h; /* estimated legend size, fractions of the viewport */
} panel_ranges;

static void panel_ranges_compute(const hfdea_plot_spec *sp, panel_ranges *pr) {
  memset(pr, 0, sizeof *pr);
  for (int k = 0; k < sp->n_series; k++) {
    const hfdea_plot_series *s = &sp->series[k];
    int right = s->axis == HFDEA_PLOT_AXIS_RIGHT;
    int log_y = right ? sp->log_y2 : sp->log_y;
    if (right) pr->has_y2 = 1;
    for (int i = 0; i < s->n; i++) {
      double x = hfdea_pl_axis_value(s->x[i], sp->log_x), y = hfdea_pl_axis_value(s->y[i], log_y);
      if (isnan(x) || isnan(y)) continue;
      hfdea_pl_range_add(&pr->x, x);
      hfdea_pl_range_add(right ? &pr->y2 : &pr->y, y);
    }
  }
  for (int k = 0; k < sp->n_marks; k++) {
    const hfdea_plot_mark *m = &sp->marks[k];
    const int log_axis = m->horizontal ? sp->log_y : sp->log_x;
    range *r = m->horizontal ? &pr->y : &pr->x;
    hfdea_pl_range_add(r, hfdea_pl_axis_value(m->at, log_axis));
    if (m->to > m->at) hfdea_pl_range_add(r, hfdea_pl_axis_value(m->to, log_axis));
  }
  int markers = 0;
  for (int k = 0; k < sp->n_series; k++) markers |= sp->series[k].style != HFDEA_PLOT_LINE;
  hfdea_pl_range_finish(&pr->x, sp->x_min, sp->x_max, sp->log_x, markers ? PLOT_X_MARGIN_MARKERS : 0.0);
  hfdea_pl_range_finish(&pr->y, sp->y_min, sp->y_max, sp->log_y, PLOT_Y_MARGIN);
  hfdea_pl_range_finish(&pr->y2, sp->y2_min, sp->y2_max, sp->log_y2, PLOT_Y_MARGIN);
}

/* The legend corner that covers the fewest data samples (ties: TL, TR, BL, BR). */
static hfdea_plot_legend legend_auto(const hfdea_plot_spec *sp, const panel_ranges *pr,
                                     int n_entries, long *covered) {
  (void)n_entries;
  const double w = fmin(1.0, pr->legend_w), h = fmin(1.0, pr->legend_h);
  long count[HFDEA_PLOT_LEGEND_NONE] = {0}; /* indexed by corner */
  for (int k = 0; k < sp->n_series; k++) {
    const hfdea_plot_series *s = &sp->series[k];
    int right = s->axis == HFDEA_PLOT_AXIS_RIGHT;
    const range *ry = right ? &pr->y2 : &pr->y;
    int log_y = right ? sp->log_y2 : sp->log_y;
    double px = NAN, py = NAN;
    for (int i = 0; i < s->n; i++) {
      double x = (hfdea_pl_axis_value(s->x[i], sp->log_x) - pr->x.lo) / (pr->x.hi - pr->x.lo);
      double y = (hfdea_pl_axis_value(s->y[i], log_y) - ry->lo) / (ry->hi - ry->lo);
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

static int has_text(const char *s) { return s && s[0]; }
static int imax(int a, int b) { return a > b ? a : b; }

static int legend_entries(const hfdea_plot_spec *sp) {
  int n = 0;
  for (int k = 0; k < sp->n_series; k++) n += has_text(sp->series[k].label);
  for (int k = 0; k < sp->n_marks; k++) n += has_text(sp->marks[k].label);
  return n;
}

/* When every corner of a fitted y range would hide data under the legend,
 * raise the top of the range by the legend's height so that it sits above
 * the curves (the range stays as given when the caller fixed it). */
static void legend_headroom(const hfdea_plot_spec *sp, panel_ranges *pr) {
  const int n = legend_entries(sp);
  /* (an outside legend covers nothing) */
  if (n == 0 || sp->legend != HFDEA_PLOT_LEGEND_AUTO || sp->log_y || sp->y_min < sp->y_max)
    return;
  long covered = 0;
  legend_auto(sp, pr, n, &covered);
  if (covered == 0) return;
  const double h = fmin(PLOT_LEGEND_MAX_HEADROOM, pr->legend_h);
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
      double x = i < s->n ? hfdea_pl_axis_value(s->x[i], log_x) : NAN;
      double y = i < s->n ? hfdea_pl_axis_value(s->y[i], log_y) : NAN;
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
      double x = hfdea_pl_axis_value(s->x[i], log_x), y = hfdea_pl_axis_value(s->y[i], log_y);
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

enum { LEGEND_MAX = PLOT_MAX_SERIES + HFDEA_PLOT_MAX_MARKS };

/* The legend entries of a panel: its labelled series, then its labelled marks. */
typedef struct legend_rows {
  int n;
  PLINT opt[LEGEND_MAX], text_col[LEGEND_MAX], line_col[LEGEND_MAX], line_sty[LEGEND_MAX];
  PLINT sym_col[LEGEND_MAX], sym_num[LEGEND_MAX], box_col[LEGEND_MAX], box_pat[LEGEND_MAX];
  PLFLT line_w[LEGEND_MAX], sym_scale[LEGEND_MAX], box_scale[LEGEND_MAX], box_w[LEGEND_MAX];
  const char *text[LEGEND_MAX], *sym[LEGEND_MAX];
} legend_rows;

static void legend_row(legend_rows *L, PLINT opt, const char *text, PLINT col, int dashed,
                       int marker) {
  const int n = L->n++;
  L->opt[n] = opt;
  L->text_col[n] = CMAP0_FG;
  L->text[n] = text;
  L->line_col[n] = L->sym_col[n] = L->box_col[n] = col;
  L->line_sty[n] = dashed ? PLOT_LINE_DASHED : PLOT_LINE_SOLID;
  L->line_w[n] = PLOT_LINE_WIDTH;
  L->sym_scale[n] = PLOT_MARKER_SCALE / PLOT_LEGEND_TEXT_SCALE; /* relative to the text */
  L->sym_num[n] = PLOT_LEGEND_SYMBOLS;
  L->sym[n] = PLOT_MARKERS[marker];
  L->box_pat[n] = 0;
  L->box_scale[n] = PLOT_LEGEND_BOX_SCALE;
  L->box_w[n] = PLOT_GRID_WIDTH;
}

static PLINT mark_color(const hfdea_plot_mark *m) {
  return hfdea_pl_color(m->color == HFDEA_PLOT_COLOR_AUTO ? HFDEA_PLOT_COLOR_GREY : m->color);
}

static void legend_rows_of(const hfdea_plot_spec *sp, const PLINT *colors, legend_rows *L) {
  L->n = 0;
  for (int k = 0; k < sp->n_series; k++) {
    const hfdea_plot_series *s = &sp->series[k];
    if (!has_text(s->label)) continue;
    legend_row(L, (s->style != HFDEA_PLOT_POINTS ? PL_LEGEND_LINE : 0) |
                      (s->style != HFDEA_PLOT_LINE ? PL_LEGEND_SYMBOL : 0),
               s->label, colors[k], s->dashed, s->marker);
  }
  for (int k = 0; k < sp->n_marks; k++) {
    const hfdea_plot_mark *m = &sp->marks[k];
    if (!has_text(m->label)) continue;
    legend_row(L, m->to > m->at ? PL_LEGEND_COLOR_BOX : PL_LEGEND_LINE, m->label,
               mark_color(m), m->dashed, 0);
    if (m->to > m->at) L->box_col[L->n - 1] = CMAP0_SCRATCH;
  }
}

/* Characters of a UTF-8 label as drawn: a PLplot escape ("#u", "#d": up,
 * down) takes no room, "##" is one '#'. */
static int label_chars(const char *s) {
  int n = 0;
  for (; *s; s++) {
    if (s[0] == '#' && s[1] && s[1] != '#') {
      s++;
      continue;
    }
    if (s[0] == '#' && s[1] == '#') s++;
    n += ((unsigned char)*s & 0xC0) != 0x80;
  }
  return n;
}

/* Size of the legend of `sp` in mm, estimated from its longest label and its
 * rows at the current stream's character size (PLplot 5.15 cannot measure a
 * string before drawing it).  `sample_mm`: the length of a line sample. */
static void legend_mm(const hfdea_plot_spec *sp, double sample_mm, double *w, double *h) {
  PLFLT def_ht, ht;
  plgchr(&def_ht, &ht);
  int longest = 0;
  for (int k = 0; k < sp->n_series; k++)
    if (has_text(sp->series[k].label)) longest = imax(longest, label_chars(sp->series[k].label));
  for (int k = 0; k < sp->n_marks; k++)
    if (has_text(sp->marks[k].label)) longest = imax(longest, label_chars(sp->marks[k].label));
  const double chr = ht * PLOT_LEGEND_TEXT_SCALE;
  *w = longest * PLOT_CHAR_WIDTH * chr + sample_mm + (PLOT_LEGEND_TEXT_OFFSET + 2.0) * chr;
  *h = (legend_entries(sp) * PLOT_LEGEND_TEXT_SPACING + 1.0) * chr;
}

/* The page size in mm. */
static void page_mm(double *w, double *h) {
  PLFLT xmin, xmax, ymin, ymax;
  plgspa(&xmin, &xmax, &ymin, &ymax);
  *w = xmax - xmin;
  *h = ymax - ymin;
}

/* Width of the legend of `sp` outside a box of `box_frac` of the page width,
 * as a fraction of the page width; 0 without an outside legend. */
static double legend_outside_width(const hfdea_plot_spec *sp, double box_frac) {
  if (sp->legend != HFDEA_PLOT_LEGEND_OUTSIDE || legend_entries(sp) == 0) return 0.0;
  double pw, ph, w, h;
  page_mm(&pw, &ph);
  legend_mm(sp, PLOT_LEGEND_SAMPLE * box_frac * pw, &w, &h);
  return w / pw + PLOT_LEGEND_OFFSET * box_frac + PLOT_LEGEND_OUTSIDE_GAP;
}

/* The legend's size as fractions of the viewport (for its placement). */
static void legend_size(const hfdea_plot_spec *sp, double vx0, double vx1, double vy0, double vy1,
                        panel_ranges *pr) {
  double pw, ph, w, h;
  page_mm(&pw, &ph);
  legend_mm(sp, PLOT_LEGEND_SAMPLE * (vx1 - vx0) * pw, &w, &h);
  pr->legend_w = w / ((vx1 - vx0) * pw) + PLOT_LEGEND_OFFSET;
  pr->legend_h = h / ((vy1 - vy0) * ph) + PLOT_LEGEND_OFFSET;
}

static void draw_legend(const hfdea_plot_spec *sp, const PLINT *colors, const panel_ranges *pr,
                        double text_scale) {
  legend_rows L;
  legend_rows_of(sp, colors, &L);
  if (L.n == 0 || sp->legend == HFDEA_PLOT_LEGEND_NONE) return;
  hfdea_plot_legend where = sp->legend;
  if (where == HFDEA_PLOT_LEGEND_AUTO) where = legend_auto(sp, pr, L.n, NULL);
  PLINT pos = PL_POSITION_INSIDE | PL_POSITION_VIEWPORT;
  if (where == HFDEA_PLOT_LEGEND_OUTSIDE) {
    pos = PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT | PL_POSITION_RIGHT;
  } else {
    pos |= (where == HFDEA_PLOT_LEGEND_TOP_LEFT || where == HFDEA_PLOT_LEGEND_TOP_RIGHT)
               ? PL_POSITION_TOP : PL_POSITION_BOTTOM;
    pos |= (where == HFDEA_PLOT_LEGEND_TOP_LEFT || where == HFDEA_PLOT_LEGEND_BOTTOM_LEFT)
               ? PL_POSITION_LEFT : PL_POSITION_RIGHT;
  }
  PLFLT lw = 0.0, lh = 0.0;
  plwidth(PLOT_GRID_WIDTH);
  pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, pos, PLOT_LEGEND_OFFSET,
           where == HFDEA_PLOT_LEGEND_OUTSIDE ? 0.0 : PLOT_LEGEND_OFFSET, PLOT_LEGEND_SAMPLE,
           CMAP0_BG, CMAP0_FG, PLOT_LINE_SOLID, 0, 0, L.n, L.opt, PLOT_LEGEND_TEXT_OFFSET,
           text_scale * PLOT_LEGEND_TEXT_SCALE, PLOT_LEGEND_TEXT_SPACING, 0.0, L.text_col, L.text,
           L.box_col, L.box_pat, L.box_scale, L.box_w, L.line_col, L.line_sty, L.line_w,
           L.sym_col, L.sym_scale, L.sym_num, L.sym);
}

/* The marks of a panel in the left window: bands in their colour made
 * translucent, then the lines. */
static void draw_marks(const hfdea_plot_spec *sp, const panel_ranges *pr) {
  for (int pass = 0; pass < 2; pass++)
    for (int k = 0; k < sp->n_marks; k++) {
      const hfdea_plot_mark *m = &sp->marks[k];
      const int band = m->to > m->at;
      if (band != (pass == 0)) continue;
      const int log_axis = m->horizontal ? sp->log_y : sp->log_x;
      const double a = hfdea_pl_axis_value(m->at, log_axis);
      const double b = band ? hfdea_pl_axis_value(m->to, log_axis) : a;
      if (isnan(a) || isnan(b)) continue;
      PLFLT x[4], y[4];
      if (m->horizontal) {
        x[0] = x[3] = pr->x.lo; x[1] = x[2] = pr->x.hi;
        y[0] = y[1] = a; y[2] = y[3] = b;
      } else {
        y[0] = y[3] = pr->y.lo; y[1] = y[2] = pr->y.hi;
        x[0] = x[1] = a; x[2] = x[3] = b;
      }
      PLINT r, g, bl;
      plgcol0(mark_color(m), &r, &g, &bl);
      if (band) {
        plscol0a(CMAP0_SCRATCH, r, g, bl, PLOT_BAND_ALPHA);
        plcol0(CMAP0_SCRATCH);
        plfill(4, x, y);
        continue;
      }
      plcol0(mark_color(m));
      plwidth(PLOT_MARK_WIDTH);
      pllsty(m->dashed ? PLOT_LINE_DASHED : PLOT_LINE_SOLID);
      plline(2, x, y);
      pllsty(PLOT_LINE_SOLID);
    }
}

/* Box options for an axis: base letters, plus "l" on a log axis and "f" (0.01,
 * 0.1, 1, ...) when its decades are few enough to write out. */
static void axis_opts(char *out, size_t n, const char *base, int log_axis, const range *r) {
  int fixed = r->lo >= LOG_FIXED_MIN_DECADE - 1.0 && r->hi <= LOG_FIXED_MAX_DECADE + 1.0;
  snprintf(out, n, "%s%s", base, log_axis ? (fixed ? "lf" : "l") : "");
}

void hfdea_pl_draw_title(const char *title, const char *subtitle, double text_scale) {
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
  legend_size(sp, vx0, vx1, vy0, vy1, &pr);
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
    colors[k] = hfdea_pl_color(c);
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
  hfdea_pl_draw_title(sp->title, sp->subtitle, text_scale);
  draw_marks(sp, &pr);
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
  HFDEA_CALL(hfdea_pl_check_size(&width, &height, HFDEA_PLOT_DEFAULT_WIDTH, PLOT_PANEL_HEIGHT * n_panels));
  int any_y2 = 0;
  for (int p = 0; p < n_panels; p++)
    for (int k = 0; k < panels[p].n_series; k++)
      any_y2 |= panels[p].series[k].axis == HFDEA_PLOT_AXIS_RIGHT;

  plot_session ps;
  HFDEA_CALL(hfdea_pl_session_begin(&ps, png_path, width, height));
  page_box box = hfdea_pl_page_box(&ps, any_y2 ? PLOT_MARGIN_RIGHT_Y2_PX : PLOT_MARGIN_RIGHT_PX);
  /* outside legends: the same room on every panel, so that the x axes align */
  double legend_w = 0.0;
  for (int p = 0; p < n_panels; p++)
    legend_w = fmax(legend_w, legend_outside_width(&panels[p], box.x1 - box.x0));
  box.x1 -= legend_w;
  double gap = PLOT_PANEL_GAP_PX * ps.layout_scale / height;
  double h = (box.y1 - box.y0 - gap * (n_panels - 1)) / n_panels;
  int rc = HFDEA_OK;
  for (int p = 0; p < n_panels && rc == HFDEA_OK; p++) {
    double y1 = box.y1 - p * (h + gap);
    rc = draw_panel(&panels[p], box.x0, box.x1, y1 - h, y1, ps.text_scale);
  }
  int rc_end = hfdea_pl_session_end(&ps, png_path);
  if (rc < 0) return HFDEA_RECORD(rc, "%s", png_path);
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

void hfdea_pl_field_colormap(void) {
  static const PLFLT pos[] = {0.0, 0.25, 0.5, 0.75, 1.0};
  static const PLFLT red[] = {0.267, 0.231, 0.129, 0.369, 0.993};
  static const PLFLT green[] = {0.005, 0.322, 0.565, 0.788, 0.906};
  static const PLFLT blue[] = {0.329, 0.546, 0.551, 0.383, 0.144};
  plscmap1n(PLOT_CMAP1_COLORS);
  plscmap1l(1, (PLINT)(sizeof pos / sizeof pos[0]), pos, red, green, blue, NULL);
}

void hfdea_pl_shade_levels(double lo, double hi, PLFLT *levels) {
  if (hi - lo <= 0.0) {
    const double w = fabs(lo) > 0.0 ? PLOT_FLAT_SPAN * fabs(lo) : 1.0;
    lo -= w;
    hi += w;
  }
  for (int q = 0; q < PLOT_SHADE_LEVELS; q++)
    levels[q] = lo + (hi - lo) * q / (PLOT_SHADE_LEVELS - 1);
}

void hfdea_pl_colorbar(const char *label, const PLFLT *levels) {
  const PLINT label_opts[] = {PL_COLORBAR_LABEL_RIGHT};
  const char *labels[] = {label};
  const char *axis[] = {"bcvtm"};
  const PLFLT ticks[] = {0.0};
  const PLINT sub_ticks[] = {0};
  const PLINT n_values[] = {PLOT_SHADE_LEVELS};
  const PLFLT *values[] = {levels};
  PLFLT cbw = 0.0, cbh = 0.0;
  plcol0(CMAP0_FG);
  plcolorbar(&cbw, &cbh, PL_COLORBAR_SHADE, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE |
             PL_POSITION_VIEWPORT, PLOT_CBAR_OFFSET, 0.0, PLOT_CBAR_THICKNESS, 1.0, CMAP0_BG,
             CMAP0_FG, PLOT_LINE_SOLID, 0.0, 0.0, 0, 0.0, 1, label_opts, labels, 1, axis, ticks,
             sub_ticks, n_values, values);
}
