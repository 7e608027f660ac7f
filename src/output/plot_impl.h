/* Private to src/output: what the PLplot figure files share -- the layout
 * constants, one PLplot session per PNG, the page box, axis ranges and the
 * title.  plot.c holds these and the generic line plots, plot_figures.c the
 * figures of a run, plot_section.c the r-z section. */
#ifndef HFDEA_OUTPUT_PLOT_IMPL_H
#define HFDEA_OUTPUT_PLOT_IMPL_H

#include <plplot.h>

#include "output/plot.h"

/* ---- layout and look: named constants ------------------------------------- */
enum {
  PLOT_MAX_SERIES = HFDEA_PLOT_MAX_SERIES,
  PLOT_MAX_PANELS = 8,
  PLOT_MAX_DEVICES = 128,      /* size of the device list asked from PLplot      */
  PLOT_PANEL_HEIGHT = 450,     /* default pixels per panel of hfdea_plot_panels  */
  PLOT_BODE_WIDTH = 1500   /* room for the legend right of the panels */,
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
/* cmap0 size: the palette, then a scratch entry (a translucent band's colour). */
enum { CMAP0_SCRATCH = CMAP0_PALETTE + HFDEA_PLOT_COLOR_COUNT - 1, CMAP0_SIZE = CMAP0_SCRATCH + 1 };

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
static const double PLOT_REF_MEAN_SIDE = 1000.0; /* (width + height) / 2 of that page */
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
static const double PLOT_LEGEND_MAX_HEADROOM = 0.6; /* legend height raising a y range at most,
                                                      fraction of the box */
static const double PLOT_LEGEND_TEXT_OFFSET = 0.8;
static const double PLOT_LEGEND_TEXT_SPACING = 2.2;
static const double PLOT_LEGEND_BOX_SCALE = 1.0; /* colour box of a band in a legend */
static const double PLOT_LEGEND_OUTSIDE_GAP = 0.02; /* right of an outside legend, fraction
                                                      of the page width */
enum { PLOT_FEW_POINTS = 25 }; /* curves of at most this many points get markers */
static const double PLOT_CHAR_WIDTH = 0.58;    /* mean glyph width / height, DejaVu Sans */
static const double PLOT_BAND_ALPHA = 0.2;     /* opacity of a mark's band          */
static const double PLOT_MARK_WIDTH = 1.8;     /* line width of a mark              */
static const double PLOT_CBAR_OFFSET = 0.03;   /* colour bar: gap and thickness   */
static const double PLOT_CBAR_THICKNESS = 0.035;

static const double PERCENT = 100.0;
static const double KILO = 1e-3;               /* V -> kV                         */
static const double MILLI = 1e3;               /* s -> ms, m -> mm                */
static const double MICRO = 1e6;               /* m -> µm                         */
static const double READABLE_MAX = 1000.0;     /* displayed values kept below this */
static const double LOG_FIXED_MIN_DECADE = -3.0; /* log labels in fixed point (0.001 .. */
static const double LOG_FIXED_MAX_DECADE = 4.0;  /* .. 10000), else as 10 to a power   */


/* Marker glyphs (UTF-8, in DejaVu Sans): circle, square, triangle, diamond. */
static const char *const PLOT_MARKERS[PLOT_N_MARKERS] = {"●", "■", "▲", "◆"};

static inline PLINT hfdea_pl_color(hfdea_plot_color c) { return CMAP0_PALETTE + (PLINT)c - 1; }

static inline double hfdea_pl_clamp(double v, double lo, double hi) {
  return v < lo ? lo : v > hi ? hi : v;
}

/* ---- the PLplot session (plot.c) ------------------------------------------- */
/* ---- the PLplot session ----------------------------------------------------- */
typedef struct plot_session {
  PLINT previous;      /* caller's current stream, restored at the end          */
  int width, height;
  unsigned char *pixels; /* width x height RGB the memcairo device draws into,
                            top row first (owned; written out at the end)    */
  double layout_scale; /* the margins are pixels at scale 1 times this          */
  double text_scale;   /* plschr scale that gives characters of the same size:
                          PLplot sizes them by the page's mean side             */
} plot_session;

/* Text grows with the page (geometric mean of the two sides' ratios). */
double hfdea_pl_text_scale(int width, int height);

/* Open a stream of its own drawing width x height pixels into png_path
 * (checked to be writable first) and make it current. */
int hfdea_pl_session_begin(plot_session *ps, const char *png_path, int width, int height);

/* Set the layout scale (margins in pixels at scale 1 times it) and the
 * characters to match: text as large, in pixels, as on a 1200 x 800 page at
 * that scale. */
void hfdea_pl_session_scale(plot_session *ps, double layout_scale);

/* End the stream, restore the caller's stream and write the pixels it drew
 * to png_path (plot_png.c); the pixels are freed either way. */
int hfdea_pl_session_end(plot_session *ps, const char *png_path);

/* Write the RGB pixels rgb (width x height, top row first, 3 bytes a pixel)
 * to the PNG file `path` (plot_png.c).  HFDEA_ERR_IO, HFDEA_ERR_MEMORY. */
int hfdea_pl_png_write(const char *path, const unsigned char *rgb, int width, int height);

/* The plot box of the page in normalised coordinates, given the right margin. */
typedef struct page_box {
  double x0, x1, y0, y1;
} page_box;

/* The plot box of the page in normalised coordinates, given the right margin (px). */
page_box hfdea_pl_page_box(const plot_session *ps, double right_px);

/* ---- ranges (plot.c) -------------------------------------------------------- */
/* ---- ranges ---------------------------------------------------------------- */
typedef struct range {
  double lo, hi;
  int any;
} range;

/* The plotted coordinate of a data value: log10 on a log axis, NAN if it cannot be shown. */
double hfdea_pl_axis_value(double v, int log_axis);
void hfdea_pl_range_add(range *r, double v);
/* Fix the range from the caller's limits (if min < max) or the data, widening a
 * flat range and adding `margin` (fraction of the span) each side. */
void hfdea_pl_range_finish(range *r, double fixed_min, double fixed_max, int log_axis,
                           double margin);

/* Default a size <= 0 and refuse one above HFDEA_PLOT_MAX_SIDE. */
int hfdea_pl_check_size(int *w, int *h, int default_w, int default_h);

/* cmap1 as a perceptually uniform map (viridis control points): the section's
 * field and a sweep's map. */
void hfdea_pl_field_colormap(void);

/* PLOT_SHADE_LEVELS equal level edges from lo to hi (a flat range widened by
 * PLOT_FLAT_SPAN), for a shading and its colour bar. */
void hfdea_pl_shade_levels(double lo, double hi, PLFLT *levels);

/* A colour bar right of the current viewport for PLOT_SHADE_LEVELS level
 * edges (displayed units), labelled `label`. */
void hfdea_pl_colorbar(const char *label, const PLFLT *levels);

/* Title (and a smaller subtitle under it, may be NULL) above the current viewport. */
void hfdea_pl_draw_title(const char *title, const char *subtitle, double text_scale);

#endif
