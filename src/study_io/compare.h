/* compare: measured points scored against a run (private to src/study).
 *
 * The measured file is a CSV table read by the data reader
 * (src/output/csv_read.h: units from the header, converted to SI):
 *   one abscissa column   a voltage, voltage_<unit> (compared with
 *                         steady.csv: static equilibria, or the end of each
 *                         dwell of a transient) or a time, time_<unit>
 *                         (compared with history.csv; needs study transient)
 *   one or more of        axial_strain, inner_radial_strain,
 *                         outer_radial_strain, thickness_strain (fractions,
 *                         or _pct / _% for percent; relative to the loaded
 *                         0 V state like the outputs)
 * Blank and comment lines are skipped; every row needs its abscissa; an
 * empty strain cell means "not measured" for that column.
 *
 * Scoring: the simulated curve (the rising branch of steady.csv -- the rows up
 * to the first drop in voltage --, or history.csv) is interpolated linearly at
 * every measured abscissa; deviation = simulated - measured.  Per column: n
 * points scored, RMS and largest |deviation| and where it is.  A measured
 * point outside the simulated abscissa range is not scored but counted as
 * skipped: a run that stops early (pull-in, breakdown) still scores the
 * points it reached.
 */
#ifndef HFDEA_STUDY_IO_COMPARE_H
#define HFDEA_STUDY_IO_COMPARE_H

#include <stddef.h>

#include "hfdea/scenario.h"
#include "output/csv_read.h"
#include "output/output.h"

enum { HFDEA_COMPARE_QUANTITIES = 4 }; /* axial, inner radial, outer radial, thickness */

/* Column names of the four strains, in hfdea_plot_quantity order. */
extern const char *const hfdea_compare_columns[HFDEA_COMPARE_QUANTITIES];

typedef struct hfdea_compare {
  int history;       /* 1: abscissa time vs history.csv; 0: voltage vs steady.csv */
  char abscissa[HFDEA_DATA_NAME_LEN]; /* its header as written ("voltage_kV") */
  int header_line, abscissa_column;        /* where it is, for messages   */
  int n;             /* measured rows                                     */
  double *x;         /* n abscissae, SI                                   */
  int has[HFDEA_COMPARE_QUANTITIES];       /* column present              */
  double *y[HFDEA_COMPARE_QUANTITIES];     /* n values or NaN (not measured); NULL if absent */
} hfdea_compare;

/* Score of one strain column. */
typedef struct hfdea_compare_score {
  int n;              /* points scored                                    */
  int skipped;        /* measured points outside the simulated range      */
  double rms;         /* sqrt(mean(d^2)), NaN when n = 0                   */
  double max_abs;     /* max |d|, NaN when n = 0                           */
  double max_at;      /* abscissa of max_abs (V or s)                      */
  double max_signed;  /* d there (simulated - measured)                   */
} hfdea_compare_score;

/* Read and validate a measured file.
 *   path   in   the CSV file
 *   c      out  the table (hfdea_compare_release), zeroed on error
 *   why    out  on error: "path:line:col: [column 'x': ]what (found ...;
 *               expected ...)"
 * Returns HFDEA_OK, HFDEA_ERR_INPUT (unreadable, any refusal of the data
 * reader, no abscissa column or two, no strain column, no measured number
 * at all) or HFDEA_ERR_MEMORY. */
int hfdea_compare_load(const char *path, hfdea_compare *c, char *why, size_t why_size);

/* Validate the scenario's compare: section against its study (before a run
 * writes anything; hfdea_study_check_inputs): the file, a time abscissa
 * only with study transient, no compare with a sweep or a frequency
 * response.  Returns HFDEA_OK, HFDEA_ERR_INPUT (recorded with HFDEA_ERROR)
 * or HFDEA_ERR_MEMORY. */
int hfdea_compare_check(const hfdea_scenario *s);

/* Score `c` against the simulated table (steady.csv or history.csv read back).
 *   sim    in   the table; needs the abscissa and the strain columns of c
 *   score  out  HFDEA_COMPARE_QUANTITIES scores (n = 0 for absent columns)
 * Returns HFDEA_OK or HFDEA_ERR_INPUT (a column missing from sim). */
int hfdea_compare_score_table(const hfdea_compare *c, const hfdea_table *sim,
                              hfdea_compare_score score[HFDEA_COMPARE_QUANTITIES]);

/* The rising branch of a simulated table: the number of rows up to the
 * first one whose abscissa (column cx) does not increase. */
int hfdea_compare_rising(const hfdea_table *sim, int cx);

/* Column cy of the first n rows of sim (rising in column cx), interpolated
 * linearly at x; NaN outside [first, last] abscissa.  One row: its value at
 * exactly its abscissa. */
double hfdea_compare_at(const hfdea_table *sim, int cx, int cy, int n, double x);

/* Write the member "compare" of summary.json for the run `rd` (its tables
 * read back through it; nothing when the scenario has no compare:).  Never
 * fails: a comparison that cannot be made is written as {"error": "..."} in
 * that object. */
struct hfdea_json;
struct hfdea_rundir;
void hfdea_compare_summary(struct hfdea_json *j, const hfdea_scenario *s,
                           const struct hfdea_rundir *rd);

void hfdea_compare_release(hfdea_compare *c);

#endif
