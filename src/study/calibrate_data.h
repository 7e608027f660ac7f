/* The measured files of a calibration (private to src/study): each read by
 * the one data reader (src/output/csv_read.h, units from the header), its
 * own scenario built, and its residuals against a run.
 *
 * A file has one abscissa column -- a voltage (compared with steady.csv:
 * static levels or the ends of the dwells) or a time (history.csv, a
 * transient) -- and one or more measured columns, each optionally with its
 * standard uncertainty `sigma_<column>` in the column's unit:
 *   axial_strain, inner_radial_strain, outer_radial_strain, thickness_strain
 *     (fractions, or _pct / _%), length_<unit>, charge_<unit>,
 *   capacitance_<unit>, current_<unit> (history only), blocked_force_<unit>
 *     (steady only), clamp_force_<unit>, hold_force_<unit>, max_field_<unit>.
 * A blank cell is "not measured".  The simulated curve is interpolated
 * linearly at each measured abscissa as compare: does (study/compare.h);
 * the residual of a point is sqrt(weight) (simulated - measured) / sigma,
 * sigma its uncertainty or 1 (then in SI units).
 *
 * The file's scenario is the calibration's own, with the file's `set:`
 * applied as --set overrides would be (study/inverse_run.h), so an error in
 * it is reported at the value of `set:` that caused it. */
#ifndef HFDEA_STUDY_CALIBRATE_DATA_H
#define HFDEA_STUDY_CALIBRATE_DATA_H

#include "hfdea/scenario.h"
#include "output/output.h"

enum { HFDEA_CALIBRATE_MAX_COLUMNS = 12, HFDEA_CALIBRATE_HEADER = 64 };

typedef struct hfdea_calibrate_set {
  int index;                       /* its item in calibrate.data (0-based)      */
  hfdea_scenario *scenario;        /* its scenario (owned)                      */
  int history;                     /* 1: time abscissa, history.csv             */
  char abscissa[HFDEA_CALIBRATE_HEADER];  /* its header as written             */
  double weight;
  int n_rows;
  double *x;                       /* n_rows abscissae (V or s)                 */
  int n_columns;
  int quantity[HFDEA_CALIBRATE_MAX_COLUMNS];        /* hfdea_calibrate_quantity_name */
  char header[HFDEA_CALIBRATE_MAX_COLUMNS][HFDEA_CALIBRATE_HEADER];
  double *y[HFDEA_CALIBRATE_MAX_COLUMNS];     /* n_rows SI values, NaN: not measured */
  double *sigma[HFDEA_CALIBRATE_MAX_COLUMNS]; /* n_rows, or NULL: no uncertainty     */
  int n_residuals;                 /* measured cells                            */
  int measured_sigma;              /* 1: every measured cell has its sigma       */
} hfdea_calibrate_set;

/* Read data file i of s and build its scenario.
 *   d  out  the set (hfdea_calibrate_set_release, also on error)
 * Returns HFDEA_OK; HFDEA_ERR_INPUT with "file:line:col: ..." recorded (the
 * file, its columns, its scenario); HFDEA_ERR_UNSUPPORTED (a study its
 * scenario cannot run); HFDEA_ERR_MEMORY. */
int hfdea_calibrate_set_load(const hfdea_scenario *s, int i, hfdea_calibrate_set *d);

void hfdea_calibrate_set_release(hfdea_calibrate_set *d);

/* The name of measured quantity q and the column of the simulated table it
 * is compared with (NULL: that table has none). */
const char *hfdea_calibrate_quantity_name(int q);
/* Its SI unit ("1": a strain), and that of a file's abscissa (a history's
 * time "s", else the voltage "V"). */
const char *hfdea_calibrate_quantity_unit(int q);
const char *hfdea_calibrate_abscissa_unit(int history);
const char *hfdea_calibrate_simulated_column(int q, int history);

/* The residuals of d against a run's table (steady.csv or history.csv).
 *   r          out  d->n_residuals weighted residuals, in the order file
 *                   column by column, row by row
 *   simulated  out  the interpolated simulated values (may be NULL)
 * Returns HFDEA_OK, or HFDEA_INVERSE_INVALID when a measured abscissa lies
 * outside the simulated curve (a run that stopped early: the point fails),
 * or HFDEA_ERR_INTERNAL for a table without the columns. */
int hfdea_calibrate_residuals(const hfdea_calibrate_set *d, const hfdea_table *sim, double *r,
                              double *simulated);

#endif /* HFDEA_STUDY_CALIBRATE_DATA_H */
