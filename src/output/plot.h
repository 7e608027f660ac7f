/* PNG plots for the plots/ directory (output.plots: true), rendered in-process by
 * PLplot's memcairo device and written with libpng (plot_png.c).
 *
 * One generic function, hfdea_plot_lines (and hfdea_plot_panels, several
 * such panels stacked on one page), draws x-y series with a legend and an
 * optional right-hand axis; the hfdea_plot_* helpers below it build the
 * figures of the paper (strain vs voltage, charge density vs voltage, sweep,
 * Bode, strain history) from plain arrays.  hfdea_plot_section draws the
 * deformed r-z cross-section coloured by a nodal field.
 *
 * Units: the generic functions plot the numbers they are given (the caller
 * chooses units and writes them into the labels).  Every helper takes SI
 * input (s, V, Hz, m, C/m^2, strain as a fraction: 0.01 = 1 %) and converts
 * to the displayed unit itself (kV, %, µC/m^2, µm or mm, ...).  Labels are
 * UTF-8 and may use PLplot's text escapes ("#u" superscript, "#d"
 * subscript, "##" for a literal '#').
 *
 * Non-finite values (NaN, inf) break a line instead of being drawn; on a
 * logarithmic axis values <= 0 are skipped the same way.  A point left alone
 * between two breaks (or a one-point line) is drawn as a marker.
 *
 * Errors: HFDEA_OK; HFDEA_ERR_INPUT for a bad spec (NULL arrays, n < 1,
 * unknown enum); HFDEA_ERR_IO if `png_path` cannot be written or no complete
 * PNG came out; HFDEA_ERR_MEMORY; HFDEA_ERR_UNSUPPORTED if this PLplot has
 * no memcairo device.  Every error carries a message (HFDEA_ERROR).
 *
 * Thread safety: NONE.  PLplot keeps global state (its stream table, the
 * current stream, the loaded drivers); call these functions from one thread
 * at a time.  Each call uses a stream of its own, created and ended inside
 * the call, and restores the caller's current PLplot stream.
 *
 * Fonts: text goes through pango/fontconfig; without any installed font the
 * PNG is still written but every glyph is an empty box.  Debian package
 * fonts-dejavu-core provides the fonts (DejaVu Sans has µ, ², °, ×, σ). */
#ifndef HFDEA_OUTPUT_PLOT_H
#define HFDEA_OUTPUT_PLOT_H

enum {
  HFDEA_PLOT_DEFAULT_WIDTH = 1200,  /* pixels, used when width  <= 0 */
  HFDEA_PLOT_DEFAULT_HEIGHT = 800,  /* pixels, used when height <= 0 */
  HFDEA_PLOT_MAX_SIDE = 8000,       /* larger sizes are an input error */
  HFDEA_PLOT_MAX_SERIES = 32,       /* series per plot box              */
  HFDEA_PLOT_MAX_MARKS = 8          /* reference lines per plot box     */
};

typedef enum hfdea_plot_style {
  HFDEA_PLOT_LINE = 0,        /* solid line                         */
  HFDEA_PLOT_POINTS,          /* markers only (e.g. measured data)  */
  HFDEA_PLOT_LINE_POINTS      /* line with a marker at every point  */
} hfdea_plot_style;

typedef enum hfdea_plot_axis {
  HFDEA_PLOT_AXIS_LEFT = 0,   /* the y axis                          */
  HFDEA_PLOT_AXIS_RIGHT       /* the right-hand y2 axis (y2_label)   */
} hfdea_plot_axis;

/* Named colours of the palette (colour-blind-friendly "tab10" order). */
typedef enum hfdea_plot_color {
  HFDEA_PLOT_COLOR_AUTO = 0,  /* the next palette colour not yet used */
  HFDEA_PLOT_COLOR_BLUE,
  HFDEA_PLOT_COLOR_ORANGE,
  HFDEA_PLOT_COLOR_GREEN,
  HFDEA_PLOT_COLOR_RED,
  HFDEA_PLOT_COLOR_PURPLE,
  HFDEA_PLOT_COLOR_BROWN,
  HFDEA_PLOT_COLOR_PINK,
  HFDEA_PLOT_COLOR_OLIVE,
  HFDEA_PLOT_COLOR_CYAN,
  HFDEA_PLOT_COLOR_GREY,
  HFDEA_PLOT_COLOR_BLACK,
  HFDEA_PLOT_COLOR_COUNT
} hfdea_plot_color;

typedef enum hfdea_plot_legend {
  HFDEA_PLOT_LEGEND_AUTO = 0,      /* the inside corner covering the least data */
  HFDEA_PLOT_LEGEND_TOP_LEFT,      /* inside the plot box */
  HFDEA_PLOT_LEGEND_TOP_RIGHT,
  HFDEA_PLOT_LEGEND_BOTTOM_LEFT,
  HFDEA_PLOT_LEGEND_BOTTOM_RIGHT,
  HFDEA_PLOT_LEGEND_NONE,
  HFDEA_PLOT_LEGEND_OUTSIDE        /* right of the plot box: the data keep the whole box */
} hfdea_plot_legend;

typedef struct hfdea_plot_series {
  int n;                      /* number of points (>= 1)                       */
  const double *x, *y;        /* n values each, in displayed units             */
  const char *label;          /* legend text; NULL or "" = not in the legend   */
  hfdea_plot_style style;
  hfdea_plot_axis axis;
  hfdea_plot_color color;     /* AUTO = next unused palette colour             */
  int dashed;                 /* nonzero: dashed line                          */
  int marker;                 /* marker shape 0..3 (circle, square, triangle,
                                 diamond) for POINTS / LINE_POINTS             */
} hfdea_plot_series;

/* A reference line across a plot box (an event, a resonance, a level), or a
 * band between two values (a bracket), with a legend entry.  Drawn under the
 * data; the plotted ranges include it. */
typedef struct hfdea_plot_mark {
  int horizontal;             /* 0: at x (a vertical line); 1: at y of the left axis */
  double at;                  /* displayed units                                     */
  double to;                  /* > at: a shaded band from `at` to `to`; else a line  */
  const char *label;          /* legend text; NULL or "" = not in the legend         */
  hfdea_plot_color color;     /* AUTO = grey                                         */
  int dashed;                 /* nonzero: dashed line                                */
} hfdea_plot_mark;

/* One plot box.  Zero-initialise and fill what you need: a range with
 * min < max is used as given, otherwise it is fitted to the data (the x range
 * exactly, the y ranges with a small margin). */
typedef struct hfdea_plot_spec {
  const char *title;          /* NULL = none                                   */
  const char *subtitle;       /* smaller line under the title; NULL = none     */
  const char *x_label, *y_label;
  const char *y2_label;       /* right-hand axis; drawn only if a series uses it */
  int log_x, log_y, log_y2;   /* nonzero: logarithmic axis                      */
  const hfdea_plot_series *series;
  int n_series;               /* 1 .. HFDEA_PLOT_MAX_SERIES                    */
  hfdea_plot_legend legend;
  const hfdea_plot_mark *marks; /* 0 .. HFDEA_PLOT_MAX_MARKS reference lines    */
  int n_marks;
  int width, height;          /* pixels; <= 0 = HFDEA_PLOT_DEFAULT_*           */
  double x_min, x_max, y_min, y_max, y2_min, y2_max;
} hfdea_plot_spec;

/* Draw one plot box into `png_path` (created or truncated). */
int hfdea_plot_lines(const hfdea_plot_spec *spec, const char *png_path);

/* Draw `n_panels` plot boxes stacked top to bottom on one page of
 * width x height pixels (<= 0 = default width, and 450 px per panel).  The
 * panels' own width/height fields are ignored. */
int hfdea_plot_panels(const hfdea_plot_spec *panels, int n_panels, int width, int height,
                      const char *png_path);

/* ---- the figures --------------------------------------------------------- */

/* Strains against one abscissa (SI).  Any strain array may be NULL (not drawn);
 * at least one must be given.  Colours are fixed per quantity on every plot:
 * axial blue, inner radial orange, outer radial green, thickness red. */
typedef struct hfdea_plot_strains {
  int n;
  const double *x;            /* time (s), voltage (V) or the swept parameter (SI) */
  const double *axial;        /* fractions: 0.01 = 1 %                          */
  const double *inner_radial;
  const double *outer_radial;
  const double *thickness;
} hfdea_plot_strains;

typedef enum hfdea_plot_quantity {
  HFDEA_PLOT_AXIAL = 0,
  HFDEA_PLOT_INNER_RADIAL,
  HFDEA_PLOT_OUTER_RADIAL,
  HFDEA_PLOT_THICKNESS
} hfdea_plot_quantity;

/* Measured points to overlay (drawn as markers in the quantity's colour). */
typedef struct hfdea_plot_measured {
  int n;
  const double *x;            /* SI abscissa: voltage (V) on strain-voltage
                                 plots, time (s) on strain histories          */
  const double *strain;       /* fraction                                       */
  const char *label;          /* legend text, e.g. "measured, fiber I"          */
  hfdea_plot_quantity quantity;
} hfdea_plot_measured;

/* The event a run ended on (pull-in, dielectric breakdown, a collapse), drawn
 * as a red dashed line at `at`, or a band from `at` to `to` (a bracket), with
 * `label` in the legend.  SI abscissa: V on strain-voltage plots, s on
 * histories.  NULL, or no label: no event. */
typedef struct hfdea_plot_event {
  const char *label;
  double at, to;
} hfdea_plot_event;

/* Strain history: time (s, shown in ms when the run is shorter than 1 s)
 * against the strains (%), with `voltage_V` (n values, may be NULL) on the
 * right-hand axis in kV, `n_measured` measured sets (x = time, s; may be
 * 0 / NULL) overlaid as points, and the run's event (may be NULL). */
int hfdea_plot_strain_history(const char *title, const hfdea_plot_strains *s,
                              const double *voltage_V, const hfdea_plot_measured *measured,
                              int n_measured, const hfdea_plot_event *event,
                              const char *png_path);

/* Steady strains (%) against voltage (kV), as the paper's Fig. 4/5, with
 * `n_measured` measured sets (may be 0 / NULL) overlaid as points and the
 * run's event (may be NULL).  Up to 25 levels get a marker at each. */
int hfdea_plot_strain_voltage(const char *title, const hfdea_plot_strains *s,
                              const hfdea_plot_measured *measured, int n_measured,
                              const hfdea_plot_event *event, const char *png_path);

/* Surface charge density on the inner and outer electrode (C/m^2 in, shown in
 * nC/m², µC/m² or mC/m², whichever keeps the largest value in [1, 1000)) against
 * voltage (kV), as Fig. 7.  Either density array may be NULL, not both.
 * The sign is plotted as given. */
int hfdea_plot_charge_density(const char *title, int n, const double *voltage_V,
                              const double *inner_C_m2, const double *outer_C_m2,
                              const char *png_path);

/* Steady strains (%) against a swept parameter, as Fig. 8.  s->x is SI; it is
 * shown as x * param_scale in `param_unit`: e.g. the inner radius swept and
 * the inner diameter shown is ("inner diameter", "µm", 2e6).
 * param_scale <= 0 means 1. */
int hfdea_plot_sweep(const char *title, const char *param_name, const char *param_unit,
                     double param_scale, const hfdea_plot_strains *s, const char *png_path);

/* A family of curves on one abscissa, e.g. one curve per voltage level of a
 * sweep (strain against the swept value at 0.5, 1, 1.5, 2 kV) or the
 * force-stroke lines of a hanging-mass sweep.  Values are plotted as given
 * (displayed units); NaN breaks a curve.  Lines with a marker at every
 * point, palette colours in order, legend from `labels`. */
typedef struct hfdea_plot_family {
  int n_x;                    /* points per curve (>= 1)                        */
  int n_curves;               /* 1 .. HFDEA_PLOT_MAX_SERIES                     */
  const double *x;            /* n_x abscissae                                  */
  const double *y;            /* n_curves x n_x, row-major (curve c at y + c n_x) */
  const char *const *labels;  /* n_curves legend texts                          */
} hfdea_plot_family;

int hfdea_plot_family_lines(const char *title, const char *x_label, const char *y_label,
                            const hfdea_plot_family *f, const char *png_path);

/* One method's frequency response of the axial strain. */
typedef struct hfdea_plot_bode_series {
  int n;
  const double *frequency_Hz;
  const double *amplitude;    /* axial strain amplitude, fraction (> 0)         */
  const double *phase_deg;    /* phase of the strain relative to the voltage    */
  const char *label;          /* "small-signal", "time-domain", ...             */
  hfdea_plot_style style;     /* e.g. LINE for small-signal, POINTS for time-domain */
} hfdea_plot_bode_series;

/* What the study found, marked on the Bode plot (each <= 0 / NULL: not marked). */
typedef struct hfdea_plot_bode_features {
  double resonance_Hz;        /* a vertical line on both panels, named in the legend */
  double quality_factor;      /* named with the resonance                          */
  double bandwidth_Hz;        /* -3 dB bandwidth against the static gain: a dashed line */
  double static_amplitude;    /* quasi-static axial strain amplitude (fraction): the
                                 -3 dB level (/√2) as a horizontal dashed line      */
  const char *note;           /* a line under the title (e.g. what 2f is)          */
} hfdea_plot_bode_features;

/* Two panels on one 1500 x 1000 page: amplitude (%) log-log on top, phase (°)
 * lin-log below, against frequency (Hz), the legend right of them.
 * `features` may be NULL. */
int hfdea_plot_bode(const char *title, const hfdea_plot_bode_series *s, int n_series,
                    const hfdea_plot_bode_features *features, const char *png_path);

/* A quantity over a grid of two parameters (a sweep's map): each grid point
 * a cell coloured by its value (cmap1, viridis; a colour bar on the right),
 * the cell edges half way between neighbouring grid values (geometric half
 * way on a log axis), a cell without a value grey, a marked cell (e.g. a
 * point that pulled in) crossed in its corner; on grids of up to HFDEA_PLOT_MAP_LABELLED
 * cells per side each cell also shows its value.  Displayed units as given. */
enum { HFDEA_PLOT_MAP_LABELLED = 12 };
typedef struct hfdea_plot_map_spec {
  const char *title, *subtitle;   /* subtitle: a smaller line (NULL = none)        */
  const char *x_label, *y_label, *z_label;
  int nx, ny;                     /* grid values per axis (>= 1 each)              */
  const double *x, *y;            /* nx, ny strictly increasing values             */
  const double *z;                /* nx x ny, z[j nx + i] at (x[i], y[j]); NaN: none */
  const unsigned char *marked;    /* nx x ny like z, 1 = crossed; or NULL          */
  const char *marked_text;        /* what a cross means, after the subtitle; or NULL */
  int log_x, log_y;               /* nonzero: logarithmic axis (values > 0)        */
  int width, height;              /* pixels; <= 0 = HFDEA_PLOT_DEFAULT_*           */
} hfdea_plot_map_spec;

int hfdea_plot_map(const hfdea_plot_map_spec *m, const char *png_path);

/* The r-z section of the wall coloured by a nodal scalar, in two kinds of
 * panel on one page:
 *
 *  - the whole length, z (mm) across and r (µm) up: the wall is ~100 times
 *    longer than thick, so r is stretched to fill the panel and the panel
 *    says by how much;
 *  - up to HFDEA_PLOT_SECTION_MAX_ZOOMS zooms below it, each at true aspect
 *    (r and z to one scale, one unit) around a place where the section is
 *    not uniform: a clamped end, an edge of the outer electrode.
 *
 * Every panel draws the reference state at its true position (dashed
 * outline) and the shown state filled with the scalar.  The shown state's
 * positions are the caller's: hfdea's studies pass reference + s times the
 * voltage-induced displacement, and name s in `scale_text`.  The outer
 * electrode is a thick orange line over the outer surface nodes it covers,
 * a clamped end a grey block beyond its end face.  Lengths in m, the value
 * in SI (value_scale converts). */
enum { HFDEA_PLOT_SECTION_MAX_ZOOMS = 4 };

/* Which side of a zoom window stays put when it is widened to true aspect. */
typedef enum hfdea_plot_zoom_anchor {
  HFDEA_PLOT_ZOOM_CENTER = 0, /* around the middle of [z_min, z_max]           */
  HFDEA_PLOT_ZOOM_LOW,        /* z_min kept (a bottom end face: the wall above) */
  HFDEA_PLOT_ZOOM_HIGH        /* z_max kept (a top end face)                    */
} hfdea_plot_zoom_anchor;

typedef struct hfdea_plot_section_zoom {
  double z_min, z_max;        /* m, reference positions: the least window to show */
  hfdea_plot_zoom_anchor anchor;
  double shift;               /* m, added to the shown state's z in this zoom (to
                                 line up a feature's material point with its
                                 reference position; 0 = true positions)          */
  double origin;              /* m: the z shown as 0 (the feature's reference
                                 position; the axis is the distance from it)      */
  const char *caption;        /* the panel's title                                */
} hfdea_plot_section_zoom;

typedef struct hfdea_plot_section_spec {
  const char *title;
  int nodes_r, nodes_z;       /* structured grid, >= 2 each; node (i, j) at
                                 i + nodes_r * j, i radial (inner to outer), j axial */
  const double *r, *z;        /* the shown state's drawn positions, m            */
  const double *r_ref, *z_ref;/* the reference state's positions, m              */
  const double *value;        /* nodal scalar, SI (e.g. potential, V)            */
  const char *value_label;    /* colour-bar label with unit; NULL = "potential (kV)" */
  double value_scale;         /* SI -> displayed; <= 0 = 1e-3 (V -> kV)          */
  const char *ref_text;       /* legend of the dashed outline, e.g. "loaded, 0 V:
                                 true position"; NULL = "reference"              */
  const char *state_text;     /* legend of the filled section, e.g. "2 kV, drawn as
                                 0 V + 5 x the voltage-induced displacement"      */
  int electrode_j0, electrode_j1; /* the outer electrode covers the outer-surface
                                 nodes j0..j1; j0 > j1: not drawn                 */
  int clamped_bottom, clamped_top; /* end rows j = 0, nodes_z - 1 held: drawn    */
  const char *whole_caption;  /* title of the whole-length panel; NULL = composed */
  int n_zooms;                /* 0 .. HFDEA_PLOT_SECTION_MAX_ZOOMS                 */
  hfdea_plot_section_zoom zoom[HFDEA_PLOT_SECTION_MAX_ZOOMS];
  int width;                  /* pixels; <= 0 = HFDEA_PLOT_DEFAULT_WIDTH; the height
                                 follows from the panels                          */
} hfdea_plot_section_spec;

int hfdea_plot_section(const hfdea_plot_section_spec *spec, const char *png_path);

#endif
