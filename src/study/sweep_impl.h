/* Private to the sweep study (sweep_study.c, sweep_point.c, sweep_table.c,
 * sweep_plots.c): one point's outcome, as it travels and as the tables read
 * it.
 *
 * A point's outcome is data, whatever happened: `ok` (every level reached),
 * `pullin` (the electromechanical instability ended its levels, or a charge
 * protocol passed the peak), `breakdown` (the true field reached the
 * breakdown field) or `failed` (a solver failure or an error), with the
 * levels it reached.  The point's folder keeps it: steady.csv (its levels)
 * and point.csv (one row: its status and located pull-in), so a resumed
 * sweep reads the points it keeps exactly as a new one reads the points it
 * runs -- the outcome always comes from those files, and the sweep's tables
 * are the same bytes however the points ran. */
#ifndef HFDEA_STUDY_SWEEP_IMPL_H
#define HFDEA_STUDY_SWEEP_IMPL_H

#include "hfdea/scenario.h"
#include "output/rundir.h"
#include "scenario/scenario.h"
#include "study/distribute.h"
#include "study/study_impl.h"

typedef enum {
  HFDEA_POINT_OK = 0,
  HFDEA_POINT_PULLIN = 1,
  HFDEA_POINT_BREAKDOWN = 2,
  HFDEA_POINT_FAILED = 3,
  HFDEA_POINT_STATUSES
} hfdea_point_status;

/* The name of a status in points.csv and summary.json ("pullin"). */
const char *hfdea_point_status_name(hfdea_point_status st);

/* How the message of a point whose pull-in was not located begins. */
#define HFDEA_SWEEP_NOT_LOCATED "pull-in not located: "

/* point.csv: its columns, in order. */
enum {
  HFDEA_PV_STATUS,     /* status code (hfdea_point_status)            */
  HFDEA_PV_LOCATED,    /* 1: the pull-in voltage was located          */
  HFDEA_PV_VOLTAGE,    /* V  located pull-in voltage (NaN: none)      */
  HFDEA_PV_BOUND,      /* V  its upper bound                          */
  HFDEA_PV_CHARGE,     /* C  its charge                               */
  HFDEA_PV_AXIAL,      /* the strains there: axial, inner, outer       */
  HFDEA_PV_INNER,
  HFDEA_PV_OUTER,
  HFDEA_PV_SECONDS,    /* s  wall time of the point                   */
  HFDEA_POINT_VALUES
};
extern const char *const hfdea_point_columns[HFDEA_POINT_VALUES];

enum { HFDEA_SWEEP_MAX_STEADY = 64 }; /* columns of a point's steady rows */

/* One point's outcome, unpacked (names and rows point into the bytes). */
typedef struct hfdea_sweep_outcome {
  hfdea_point_status status;
  int kept;                           /* 1: kept from an interrupted run     */
  double value[HFDEA_POINT_VALUES];   /* its point.csv row                   */
  int n_rows, n_columns;              /* its steady rows                     */
  const char *names[HFDEA_SWEEP_MAX_STEADY];
  const unsigned char *rows;          /* doubles, maybe unaligned: memcpy    */
  const char *message;                /* a failed point's reason, or ""      */
} hfdea_sweep_outcome;

/* What every point shares (a worker gets a copy at its fork). */
typedef struct hfdea_sweep_ctx {
  const hfdea_scenario *s;
  hfdea_rundir *view;           /* the sweep's directory, not as its writer:
                                   a point opens its own folder inside it   */
  int resume;                   /* 1: keep a point whose folder finished    */
  hfdea_run_options point_opt;  /* a point's study prints nothing           */
  hfdea_scenario *run;          /* work copy of the scenario                */
  hfdea_diagnostics *diag;
} hfdea_sweep_ctx;

/* The point function of the sweep (study/distribute.h: hfdea_point_fn):
 * point i's inner study in <dir>/sweep-NNN/ (or, resuming, the folder's
 * finished outcome kept), its pull-in located, its outcome packed.  The
 * status returned is the inner study's (a failed point's message is the
 * error's); no data means that not even its folder could be written. */
int hfdea_sweep_run_point(void *ctx, int i, void **data, size_t *size);

/* Unpack what hfdea_sweep_run_point packed.  HFDEA_ERR_INTERNAL if malformed. */
int hfdea_sweep_unpack(const void *data, size_t size, hfdea_sweep_outcome *o);

/* The outcome of result r (point i): unpacked, or a failed point without
 * levels when r has no data. */
void hfdea_sweep_outcome_of(const hfdea_point_result *r, hfdea_sweep_outcome *o);

/* A steady value of the outcome: row r, column c. */
double hfdea_sweep_cell(const hfdea_sweep_outcome *o, int r, int c);

/* "inner_radius = 25 um, prestretch = 1.2": point i's values in the units
 * the scenario wrote them in (buf, size n); the keys by their full path
 * (full = 1: for messages) or without their section (0: progress lines). */
void hfdea_sweep_point_text(const hfdea_scenario *s, int i, int full, char *buf, size_t n);

/* ---- the tables (sweep_table.c) ------------------------------------------ */

/* The result columns of points.csv and every point's values of them. */
typedef struct hfdea_sweep_values {
  hfdea_sweep_column *cols;   /* n_cols (hfdea_sweep_columns)               */
  int n_cols, n_points;
  double *v;                  /* n_points x n_cols; NaN: none (empty cell)  */
} hfdea_sweep_values;

/* Compute them from the n outcomes.  HFDEA_ERR_MEMORY, HFDEA_ERR_INPUT (a
 * point's scenario, which the load has checked). */
int hfdea_sweep_values_build(const hfdea_scenario *s, const hfdea_sweep_outcome *o, int n,
                             hfdea_sweep_values *out);
void hfdea_sweep_values_free(hfdea_sweep_values *t);

/* points.csv: one row per point: point, the keys, status, the columns.  Rank 0. */
int hfdea_sweep_write_points(const hfdea_scenario *s, hfdea_rundir *rd,
                             const hfdea_sweep_outcome *o, const hfdea_sweep_values *t);

/* sweep.csv: the swept keys, then every steady row of every point, in point
 * order.  No table when no point has a row.  Rank 0. */
int hfdea_sweep_write_levels(const hfdea_scenario *s, hfdea_rundir *rd,
                             const hfdea_sweep_outcome *o, int n);

/* ---- the plots (sweep_plots.c) -------------------------------------------- */

/* For each sweep.map column: over a grid of two keys a map (plots/map_<col>.png),
 * over one key its line (plots/sweep_<col>.png); points that pulled in marked.
 * Other spaces (more keys, points or a sample of two) get none, nor does a
 * column without a value at any point (a warning on con says so).  Rank 0. */
int hfdea_sweep_plot_maps(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_sweep_outcome *o, const hfdea_sweep_values *t);

#endif /* HFDEA_STUDY_SWEEP_IMPL_H */
