/* Pieces every study shares: the steady-state row and the first members of
 * summary.json (the equilibria themselves are equilibrium/continuation.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/output.h"
#include "scenario/scenario.h"
#include "study/settle.h"
#include "study/study_impl.h"

const char *const hfdea_steady_columns[HFDEA_STEADY_COLUMNS] = {HFDEA_STEADY_COLUMN_NAMES};
/* Their SI units: the suffix of each name, "1" for the strains and counts. */
static const char *const steady_units[HFDEA_STEADY_COLUMNS] = {
    "V", "1", "1", "1", "1", "m", "C", "F", "C/m^2", "C/m^2", "V/m", "N", "N", "N", "Pa",
    "1", "1", "1"};
const hfdea_table_spec hfdea_steady_spec = {hfdea_steady_columns, steady_units,
                                            HFDEA_STEADY_COLUMNS, -1};

const char *hfdea_steady_unit(const char *name) {
  for (int c = 0; c < HFDEA_STEADY_COLUMNS; c++)
    if (!strcmp(hfdea_steady_columns[c], name)) return steady_units[c];
  return "";
}

void hfdea_steady_row(const hfdea_reference *ref, const hfdea_observables *o, double C,
                      int fixed_length, int newton, double settling,
                      double row[HFDEA_STEADY_COLUMNS]) {
  double e[4];
  hfdea_strains(&ref->obs, o, e);
  const double values[HFDEA_STEADY_COLUMNS] = {
      o->voltage, e[0], e[1], e[2], e[3], o->length, o->charge, C,
      o->inner_charge_density, o->outer_charge_density, o->max_field, o->clamp_force,
      o->hold_force, fixed_length ? ref->obs.hold_force - o->hold_force : 0.0,
      o->lumen_pressure, (double)newton, settling,
      settling <= HFDEA_SETTLE_THRESHOLD ? 1.0 : 0.0};
  memcpy(row, values, sizeof values);
}

void hfdea_summary_head(hfdea_json *j, const hfdea_scenario *s, int exit_status) {
  hfdea_json_key(j, "hfdea_version");
  hfdea_json_string(j, hfdea_version());
  hfdea_json_key(j, "study");
  hfdea_json_string(j, hfdea_study_name(s->study));
  hfdea_json_key(j, "model");
  hfdea_json_string(j, hfdea_model_name(s->model));
  hfdea_json_key(j, "exit_status");
  hfdea_json_integer(j, exit_status);
}

void hfdea_summary_common(hfdea_json *j, const hfdea_scenario *s, const hfdea_reference *ref,
                          int exit_status) {
  hfdea_summary_head(j, s, exit_status);
  hfdea_json_key(j, "hanging_mass_kg");
  hfdea_json_number(j, ref->hanging_mass);
  hfdea_json_key(j, "prestretch");
  hfdea_json_number(j, ref->obs.length / s->geometry.length);
  hfdea_json_key(j, "reference");
  hfdea_json_object(j);
  hfdea_json_key(j, "length_m");
  hfdea_json_number(j, ref->obs.length);
  hfdea_json_key(j, "inner_radius_m");
  hfdea_json_number(j, ref->obs.inner_radius);
  hfdea_json_key(j, "outer_radius_m");
  hfdea_json_number(j, ref->obs.outer_radius);
  hfdea_json_key(j, "clamp_force_N");
  hfdea_json_number(j, ref->obs.clamp_force);
  hfdea_json_key(j, "capacitance_F");
  hfdea_json_number(j, ref->capacitance);
  hfdea_json_close_object(j);
}

int hfdea_summary_scenario(hfdea_json *j, const hfdea_scenario *s) {
  hfdea_json_key(j, "scenario");
  HFDEA_CALL(hfdea_scenario_json(s, j));
  return HFDEA_OK;
}

int hfdea_study_open_view(hfdea_rundir *rd, const hfdea_scenario *s,
                          const hfdea_run_options *opt, hfdea_rundir **view) {
  *view = NULL;
  const hfdea_rundir_info info = {hfdea_version(), s->name, hfdea_study_name(s->study)};
  if (hfdea_rundir_writes(rd) && !hfdea_rundir_has_files(rd))
    return hfdea_rundir_open_memory(&info, view); /* nothing on disk to share */
  const hfdea_rundir_mode mode = opt->force ? HFDEA_RUNDIR_FORCE : HFDEA_RUNDIR_NEW;
  HFDEA_CALL(hfdea_rundir_open(hfdea_rundir_dir(rd), mode, &info, 0, view));
  const int rc = hfdea_rundir_store(rd) ? hfdea_rundir_keep(*view) : HFDEA_OK;
  if (rc != HFDEA_OK) hfdea_rundir_free(view);
  return rc;
}

int hfdea_study_close_view(hfdea_rundir *rd, hfdea_rundir **view) {
  int rc = HFDEA_OK;
  if (*view && hfdea_rundir_store(rd))
    rc = hfdea_out_store_take_children(hfdea_rundir_store(rd), hfdea_rundir_store(*view));
  hfdea_rundir_free(view);
  return rc;
}
