/* Shared pieces of the in-memory API tests (include/hfdea/run.h): load a
 * scenario of tests/api/scenarios, compare a result's table with the CSV
 * file the same run wrote (every double bit for bit), check each column's
 * unit against the unit its name ends with. */
#ifndef HFDEA_TESTS_API_COMMON_H
#define HFDEA_TESTS_API_COMMON_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hfdea/run.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "output/output.h"

/* Load `dir/name` with n overrides; NULL (and the errors printed) if it fails. */
static inline hfdea_scenario *api_load(const char *dir, const char *name,
                                       const hfdea_override *ov, int n) {
  char path[2048];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  hfdea_scenario *s = NULL;
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  if (hfdea_scenario_load(path, ov, n, &s, d) != HFDEA_OK) {
    fprintf(stderr, "cannot load %s:\n", path);
    hfdea_diagnostics_print(d, stderr);
  }
  hfdea_diagnostics_free(&d);
  return s;
}

/* 1 if a and b are the same double, bit for bit (any NaN equals any NaN:
 * the file says `nan`). */
static inline int api_same_double(double a, double b) {
  if (isnan(a) || isnan(b)) return isnan(a) && isnan(b);
  return memcmp(&a, &b, sizeof a) == 0;
}

/* The unit a column's name ends with: the CSV contract names every column
 * with its unit (time_s, mass_velocity_m_s, inner_charge_density_C_m2),
 * and a name without one is a dimensionless number.  points.csv names
 * where along a point's levels a value was taken after its unit
 * (capacitance_F_top, max_field_V_m_at_2000V): that part is not the unit. */
static inline const char *api_unit_of_name(const char *full) {
  static const char *const suffix[][2] = {
      {"_C_m2", "C/m^2"}, {"_m_s", "m/s"}, {"_V_m", "V/m"}, {"_J_m3", "J/m^3"}, {"_Hz", "Hz"},
      {"_deg", "deg"},    {"_Pa", "Pa"},   {"_s", "s"},     {"_V", "V"},         {"_m", "m"},
      {"_C", "C"},        {"_A", "A"},     {"_F", "F"},     {"_N", "N"},         {"_S", "S"}};
  char name[256];
  snprintf(name, sizeof name, "%s", full);
  char *at = strstr(name, "_at_");
  if (at) *at = '\0';
  size_t n = strlen(name);
  if (n > 4 && !strcmp(name + n - 4, "_top")) name[n -= 4] = '\0';
  for (size_t i = 0; i < sizeof suffix / sizeof suffix[0]; i++) {
    const size_t k = strlen(suffix[i][0]);
    if (n > k && !strcmp(name + n - k, suffix[i][0])) return suffix[i][1];
  }
  return "1";
}

/* Compare table `name` of r with the file dir/<name>.csv the same run wrote:
 * the header, the row count, every double bit for bit, and each unit with
 * its name's.  `key_unit` is the expected unit of a column named by a
 * scenario key (a sweep's "geometry.inner_radius_m": a name with a dot) when
 * not NULL; `units`, when not NULL, every column's expected unit (a table
 * whose names do not carry them: residuals.csv).  Returns the number of
 * rows compared. */
static inline long api_compare_table(const hfdea_result *r, const char *name, const char *dir,
                                     const char *key_unit, const char *const *units) {
  char path[2048];
  snprintf(path, sizeof path, "%s/%s.csv", dir, name);
  hfdea_table f;
  const hfdea_result_table *t = hfdea_result_table_find(r, name);
  CHECKF(t != NULL, "the result has no table %s", name);
  if (!t) return 0;
  CHECKF(!strcmp(hfdea_result_table_name(t), name), "table name %s", hfdea_result_table_name(t));
  if (hfdea_table_read(path, &f) != HFDEA_OK) {
    CHECKF(0, "cannot read %s", path);
    hfdea_error_clear();
    return 0;
  }
  const int nc = hfdea_result_table_columns(t);
  const long nr = hfdea_result_table_rows(t);
  CHECKF(nc == f.n_columns && nr == f.n_rows, "%s: %d x %ld in memory, %d x %d in the file",
         name, nc, nr, f.n_columns, f.n_rows);
  const double *d = hfdea_result_table_data(t);
  long differ = 0;
  for (int c = 0; c < nc && c < f.n_columns; c++) {
    CHECKF(!strcmp(hfdea_result_table_column(t, c), f.names[c]), "%s column %d: %s / %s", name,
           c, hfdea_result_table_column(t, c), f.names[c]);
    const char *want = units                                ? units[c]
                       : strchr(f.names[c], '.') && key_unit ? key_unit
                                                             : api_unit_of_name(f.names[c]);
    const char *unit = hfdea_result_table_unit(t, c);
    if (hfdea_result_table_text(t, c, 0)) want = ""; /* a text column */
    CHECKF(!strcmp(unit, want), "%s column %s: unit '%s', its name says '%s'", name, f.names[c],
           unit, want);
    for (long i = 0; i < nr && i < f.n_rows; i++)
      differ += !api_same_double(d[i * nc + c], f.data[(size_t)i * (size_t)f.n_columns + c]);
  }
  CHECKF(differ == 0, "%s: %ld numbers differ from %s", name, differ, path);
  hfdea_table_free(&f);
  return nr;
}

/* The whole file dir/name into a new string (NULL if unreadable). */
static inline char *api_read_file(const char *dir, const char *name) {
  char path[2048];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *text = malloc((size_t)n + 1);
  if (text && fread(text, 1, (size_t)n, f) != (size_t)n) {
    free(text);
    text = NULL;
  }
  if (text) text[n] = '\0';
  fclose(f);
  return text;
}

#endif /* HFDEA_TESTS_API_COMMON_H */
