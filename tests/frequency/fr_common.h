/* Shared pieces of the frequency-response tests: run a scenario given as YAML
 * text with `--set`-style overrides, read bode.csv back and look up numbers
 * in summary.json. */
#ifndef HFDEA_TESTS_FREQUENCY_COMMON_H
#define HFDEA_TESTS_FREQUENCY_COMMON_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check/check.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "hfdea/study.h"

/* A long-fiber fiber I hung with 0.6 g: fast enough for time-domain runs. */
static const char FR_BASE[] =
    "hfdea: 1\n"
    "name: fr-base\n"
    "geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
    "material:\n"
    "  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}\n"
    "  bulk_modulus: 163.6 MPa\n"
    "  density: 1000 kg/m^3\n"
    "  relative_permittivity: 2.8\n"
    "load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}\n"
    "study: frequency-response\n"
    "model: long-fiber\n"
    "mesh: {radial_elements: 4}\n"
    "solver: {rtol: 1.0e-8}\n"
    "frequency_response:\n"
    "  method: both\n"
    "  dc: 1 kV\n"
    "  amplitude: 10 V\n"
    "  frequencies: {from: 2 Hz, to: 30 Hz, points: 6, spacing: log}\n"
    "  cycles: 300\n"
    "  tolerance: 1.0e-6\n"
    "output: {plots: false, fields: none}\n";

enum { FR_MAX_ROWS = 4096, FR_QUANTITIES = 6 };
/* bode.csv quantity order: axial, inner radial, outer radial, charge, hold
 * force, current */
enum { FR_AXIAL, FR_INNER, FR_OUTER, FR_CHARGE, FR_HOLD, FR_CURRENT };

typedef struct fr_row {
  double f;
  int time_domain; /* 0 small-signal, 1 time-domain */
  int harmonic;
  double amp[FR_QUANTITIES], phase[FR_QUANTITIES];
  double admittance, distortion;
  int cycles, converged;
} fr_row;

typedef struct fr_table {
  int n;
  fr_row row[FR_MAX_ROWS];
} fr_table;

/* Load FR_BASE-like text with overrides, run it into `dir`.  Returns the
 * study's status (HFDEA_OK ...), -100 if the scenario did not load. */
static inline int fr_run(const char *text, const hfdea_override *ov, int n_ov, const char *dir,
                         hfdea_scenario **keep) {
  hfdea_scenario *s = NULL;
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  if (hfdea_scenario_load_string(text, strlen(text), "fr.yaml", ov, n_ov, &s, d) != HFDEA_OK) {
    hfdea_diagnostics_print(d, stderr);
    hfdea_diagnostics_free(&d);
    return -100;
  }
  hfdea_diagnostics_free(&d);
  hfdea_run_options opt = {.output_directory = dir, .quiet = 1};
  const int rc = hfdea_study_run(s, &opt);
  if (rc != HFDEA_OK) hfdea_error_print(stderr);
  if (keep) *keep = s;
  else hfdea_scenario_free(&s);
  return rc;
}

/* Read <dir>/bode.csv; returns 0 on success. */
static inline int fr_read_bode(const char *dir, fr_table *t) {
  char path[4096], line[8192];
  snprintf(path, sizeof path, "%s/bode.csv", dir);
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  t->n = 0;
  if (!fgets(line, sizeof line, f)) {
    fclose(f);
    return -1;
  }
  while (fgets(line, sizeof line, f) && t->n < FR_MAX_ROWS) {
    fr_row *r = &t->row[t->n];
    char *save = NULL, *tok = strtok_r(line, ",\n", &save);
    double v[32];
    int k = 0, td = -1;
    while (tok && k < 32) {
      if (k == 1) {
        td = strcmp(tok, "time-domain") == 0 ? 1 : strcmp(tok, "small-signal") == 0 ? 0 : -1;
        v[k++] = 0.0;
      } else {
        v[k++] = strtod(tok, NULL);
      }
      tok = strtok_r(NULL, ",\n", &save);
    }
    if (k != 19 || td < 0) {
      fclose(f);
      return -2;
    }
    r->f = v[0];
    r->time_domain = td;
    r->harmonic = (int)v[2];
    for (int q = 0; q < FR_QUANTITIES; q++) {
      r->amp[q] = v[3 + 2 * q];
      r->phase[q] = v[4 + 2 * q];
    }
    r->admittance = v[15];
    r->distortion = v[16];
    r->cycles = (int)v[17];
    r->converged = (int)v[18];
    t->n++;
  }
  fclose(f);
  return 0;
}

/* The row of (method, harmonic) at the i-th frequency of that series, or NULL. */
static inline const fr_row *fr_find(const fr_table *t, int time_domain, int harmonic, int i) {
  int seen = 0;
  for (int k = 0; k < t->n; k++)
    if (t->row[k].time_domain == time_domain && t->row[k].harmonic == harmonic &&
        seen++ == i)
      return &t->row[k];
  return NULL;
}

/* A number of <dir>/summary.json by dotted path; NAN when missing. */
static inline double fr_summary(const char *dir, const char *key) {
  char path[4096];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  FILE *f = fopen(path, "rb");
  if (!f) return NAN;
  static char text[1 << 20];
  const size_t n = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[n] = '\0';
  double v = NAN;
  char why[256];
  if (hfdea_check_json_number(text, key, &v, why, sizeof why) != HFDEA_OK) {
    fprintf(stderr, "summary.json: %s: %s\n", key, why);
    return NAN;
  }
  return v;
}

/* Phase difference in degrees, wrapped to (-180, 180]. */
static inline double fr_phase_diff(double a, double b) {
  double d = fmod(a - b, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

#endif
