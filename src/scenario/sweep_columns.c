/* The result columns of a sweep's points.csv, named once here: the study
 * that writes the table (src/study/sweep_table.c) and the scenario check of
 * sweep.map (a column to draw must be one that will be there) both walk this
 * list.  A column's name says its quantity, its unit and where along the
 * point's levels it was taken: `pullin_voltage_V`, `axial_strain_top` (the
 * highest level the point reached), `capacitance_F_at_2000V` (the level
 * sweep.report_at names). */
#include <stdio.h>
#include <string.h>

#include "core/format.h"
#include "scenario/scenario.h"

static const char *const quantity_names[HFDEA_SWEEP_Q_COUNT] = {
    "axial_strain",  "inner_radial_strain", "outer_radial_strain", "blocked_force_N",
    "capacitance_F", "max_field_V_m",       "electrostatic_energy_density_J_m3"};

/* Their SI units (the suffixes of the names; "1": a strain). */
static const char *const quantity_units[HFDEA_SWEEP_Q_COUNT] = {"1", "1", "1", "N",
                                                                "F", "V/m", "J/m^3"};

const char *hfdea_sweep_quantity_name(hfdea_sweep_quantity q) {
  return q >= 0 && q < HFDEA_SWEEP_Q_COUNT ? quantity_names[q] : "?";
}

const char *hfdea_sweep_column_unit(const hfdea_sweep_column *c) {
  switch (c->kind) {
    case HFDEA_SWEEP_COL_PULLIN_VOLTAGE:
    case HFDEA_SWEEP_COL_TOP_VOLTAGE: return "V";
    case HFDEA_SWEEP_COL_PULLIN_STRAIN: return "1";
    case HFDEA_SWEEP_COL_LEVEL:
      return c->quantity >= 0 && c->quantity < HFDEA_SWEEP_Q_COUNT ? quantity_units[c->quantity]
                                                                   : "1";
  }
  return "1";
}

static int add(hfdea_sweep_column *cols, int n, int max, hfdea_sweep_column c) {
  if (n < max) cols[n] = c;
  return n + 1;
}

int hfdea_sweep_columns(const hfdea_scenario *s, hfdea_sweep_column *cols, int max) {
  int n = 0;
  hfdea_sweep_column c = {.kind = HFDEA_SWEEP_COL_PULLIN_VOLTAGE};
  snprintf(c.name, sizeof c.name, "pullin_voltage_V");
  n = add(cols, n, max, c);
  for (int q = HFDEA_SWEEP_Q_AXIAL; q <= HFDEA_SWEEP_Q_OUTER; q++) {
    c = (hfdea_sweep_column){.kind = HFDEA_SWEEP_COL_PULLIN_STRAIN, .quantity = q};
    snprintf(c.name, sizeof c.name, "pullin_%s", quantity_names[q]);
    n = add(cols, n, max, c);
  }
  c = (hfdea_sweep_column){.kind = HFDEA_SWEEP_COL_TOP_VOLTAGE};
  snprintf(c.name, sizeof c.name, "top_voltage_V");
  n = add(cols, n, max, c);
  for (int level = -1; level < s->sweep.n_report_at; level++) {
    char where[HFDEA_NUMBER_TEXT + 8];
    if (level < 0) {
      snprintf(where, sizeof where, "top");
    } else {
      char v[HFDEA_NUMBER_TEXT];
      snprintf(where, sizeof where, "at_%sV",
               hfdea_format_double(s->sweep.report_at[level], v, sizeof v));
    }
    for (int q = 0; q < HFDEA_SWEEP_Q_COUNT; q++) {
      if (q == HFDEA_SWEEP_Q_BLOCKED && !s->load.fixed_length) continue;
      c = (hfdea_sweep_column){.kind = HFDEA_SWEEP_COL_LEVEL, .level = level, .quantity = q};
      snprintf(c.name, sizeof c.name, "%s_%s", quantity_names[q], where);
      n = add(cols, n, max, c);
    }
  }
  return n < max ? n : max;
}
