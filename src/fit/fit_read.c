/* Uniaxial tension data for `hfdea fit`, read by the shared data reader
 * (src/output/csv_read.h): the stretch (or the strain, as a fraction or in
 * percent) and a stress in any pressure unit, converted to λ and the nominal
 * stress in Pa.  Any other column is refused, as every data file's is
 * (README "Data files"), and so is a second stretch or stress column: the
 * fit would take one and leave the other unread without a word (review F17:
 * a nominal stress fitted next to a disagreeing true stress). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit/fit.h"
#include "hfdea/status.h"
#include "output/csv_read.h"

/* The columns, in order of preference within each group. */
enum { FIT_STRETCH, FIT_STRAIN, FIT_NOMINAL, FIT_STRESS, FIT_TRUE, FIT_QUANTITIES };
static const hfdea_data_quantity fit_quantities_[FIT_QUANTITIES] = {
    [FIT_STRETCH] = {"stretch", HFDEA_DIM_NONE, HFDEA_DATA_BLANK, NULL},
    [FIT_STRAIN] = {"strain", HFDEA_DIM_NONE, HFDEA_DATA_BLANK, NULL},
    [FIT_NOMINAL] = {"nominal_stress", HFDEA_DIM_PRESSURE, HFDEA_DATA_BLANK, NULL},
    [FIT_STRESS] = {"stress", HFDEA_DIM_PRESSURE, HFDEA_DATA_BLANK, NULL},
    [FIT_TRUE] = {"true_stress", HFDEA_DIM_PRESSURE, HFDEA_DATA_BLANK, NULL}};
static const hfdea_data_spec fit_spec_ = {"stretch,nominal_stress_Pa", fit_quantities_,
                                          FIT_QUANTITIES, 0};

void hfdea_uniaxial_free(hfdea_uniaxial_data *d) {
  if (!d) return;
  free(d->stretch);
  free(d->stress);
  free(d->line);
  free(d->source);
  memset(d, 0, sizeof *d);
}

/* The first column present of quantities [from, to), or -1. */
static int first_of(const hfdea_data_table *t, int from, int to, int *quantity) {
  for (int q = from; q < to; q++) {
    const int c = hfdea_data_find(t, q, 0);
    if (c >= 0) {
      *quantity = q;
      return c;
    }
  }
  return -1;
}

/* The points of a read table into d. */
static int uniaxial_points(const hfdea_data_table *t, hfdea_uniaxial_data *d) {
  char a[256], b[256];
  int qs = -1, qp = -1;
  const int cs = first_of(t, FIT_STRETCH, FIT_NOMINAL, &qs);
  const int cp = first_of(t, FIT_NOMINAL, FIT_QUANTITIES, &qp);
  if (cs < 0) /* exit2: fit-no-stretch */
    return hfdea_data_error(t, -1, -1, "no stretch column (found %d column%s; expected %s, or "
                            "%s)", t->n_columns, t->n_columns == 1 ? "" : "s",
                            hfdea_data_expected(&fit_spec_, FIT_STRETCH, a, sizeof a),
                            hfdea_data_expected(&fit_spec_, FIT_STRAIN, b, sizeof b));
  if (cp < 0) /* exit2: fit-no-stress */
    return hfdea_data_error(t, -1, -1, "no stress column (found %d column%s; expected %s; or "
                            "stress_<unit>, true_stress_<unit>; see 'hfdea fit --help')",
                            t->n_columns, t->n_columns == 1 ? "" : "s",
                            hfdea_data_expected(&fit_spec_, FIT_NOMINAL, a, sizeof a));
  /* one of each: a second would be read by nothing */
  for (int q = FIT_STRETCH; q < FIT_QUANTITIES; q++) {
    const int c = hfdea_data_find(t, q, 0);
    const int stress = q >= FIT_NOMINAL;
    if (c >= 0 && c != (stress ? cp : cs)) /* exit2: fit-two-columns */
      return hfdea_data_error(t, -1, c, "a second %s column (found '%s' and '%s'; expected "
                              "one: the fit reads one %s, remove the other)",
                              stress ? "stress" : "stretch", t->columns[stress ? cp : cs].header,
                              t->columns[c].header, stress ? "stress" : "stretch or strain");
  }
  HFDEA_CALL(hfdea_data_require(t, cs));
  HFDEA_CALL(hfdea_data_require(t, cp));
  snprintf(d->stretch_column, sizeof d->stretch_column, "%s", t->columns[cs].header);
  snprintf(d->stress_column, sizeof d->stress_column, "%s", t->columns[cp].header);
  const size_t n = (size_t)(t->n_rows ? t->n_rows : 1);
  d->stretch = malloc(sizeof(double) * n);
  d->stress = malloc(sizeof(double) * n);
  d->line = malloc(sizeof(int) * n);
  if (!d->stretch || !d->stress || !d->line)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s: %d points", t->path, t->n_rows);
  for (int r = 0; r < t->n_rows; r++) {
    const double v = hfdea_data_value(t, r, cs);
    const double lambda = qs == FIT_STRAIN ? 1.0 + v : v;
    if (!(lambda > 0.0) && qs == FIT_STRAIN) /* exit2: fit-stretch-range */
      return hfdea_data_error(t, r, cs, "not a strain (found %g, the stretch %g; expected a "
                              "strain > -1: stretch = 1 + strain > 0)", v, lambda);
    if (!(lambda > 0.0)) /* exit2: fit-stretch-range */
      return hfdea_data_error(t, r, cs, "not a stretch (found %g; expected a stretch > 0)", v);
    const double p = hfdea_data_value(t, r, cp);
    d->stretch[r] = lambda;
    d->stress[r] = qp == FIT_TRUE ? p / lambda : p; /* P = σ/λ, incompressible */
    d->line[r] = t->line[r];
    d->n++;
  }
  return HFDEA_OK;
}

int hfdea_uniaxial_read(const char *path, hfdea_uniaxial_data *d) {
  memset(d, 0, sizeof *d);
  hfdea_data_table t;
  HFDEA_CALL(hfdea_data_read(path, &fit_spec_, &t));
  d->header_line = t.header_line;
  d->source = strdup(path);
  int rc = d->source ? uniaxial_points(&t, d)
                     : HFDEA_RECORD(HFDEA_ERR_MEMORY, "%s", path);
  hfdea_data_free(&t);
  if (rc != HFDEA_OK) hfdea_uniaxial_free(d);
  return rc;
}
