/* A control's replaced rows stay replaced when internal variables add their
 * terms: a held fiber (load.fixed_length) with a Maxwell branch and a Debye
 * term keeps its length exactly through a voltage step, and under voltage
 * control the electrode potential is the source's (the polarization's charge
 * goes to the free rows only).  With the internal terms added to the
 * replaced rows (as the branches' were before), this example's held length
 * drifts by 3.6e-5 of itself and V_e is 1.8 kV off the source.  Both FEM
 * models. */
#include <string.h>

#include "check.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "hfdea/study.h"
#include "output/output.h"
#include "workdir.h"

static const char HELD[] =
    "hfdea: 1\nname: held\n"
    "geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 2 mm}\n"
    "material:\n"
    "  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}\n"
    "  viscoelastic: [{shear_modulus: 24.5 kPa, relaxation_time: 0.5 s}]\n"
    "  dielectric_relaxation: [{delta_permittivity: 0.8, relaxation_time: 0.1 s}]\n"
    "  bulk_modulus: 163.6 MPa\n  density: 1000 kg/m^3\n  relative_permittivity: 2.8\n"
    "load: {hanging_mass: 0.6 g, fixed_length: true}\n"
    "protocol: {type: staircase, start: 0 V, step: 2 kV, max: 2 kV, dwell: 1 s}\n"
    "study: transient\n"
    "mesh: {radial_elements: 2, axial_elements: 2}\n"
    "output: {history_interval: 10 ms, plots: false, fields: none}\n";

static void held(const char *model) {
  hfdea_override ov[2] = {{.key = "model", .value = model}};
  int n = 1;
  if (!strcmp(model, "long-fiber")) ov[n++] = (hfdea_override){"mesh.axial_elements", HFDEA_UNSET};
  hfdea_scenario *s = NULL;
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  CHECK(hfdea_scenario_load_string(HELD, strlen(HELD), "held.yaml", ov, n, &s, d) == HFDEA_OK);
  hfdea_diagnostics_print(d, stderr);
  hfdea_diagnostics_free(&d);
  if (!s) return;
  hfdea_run_options opt = {.output_directory = model, .quiet = 1};
  CHECK(hfdea_study_run(s, &opt) == HFDEA_OK);
  hfdea_scenario_free(&s);
  char path[128];
  snprintf(path, sizeof path, "%s/history.csv", model);
  hfdea_table t;
  CHECK(hfdea_table_read(path, &t) == HFDEA_OK);
  const int cl = hfdea_table_column(&t, "length_m"), cs = hfdea_table_column(&t, "voltage_source_V"),
            ce = hfdea_table_column(&t, "voltage_electrode_V");
  CHECK(cl >= 0 && cs >= 0 && ce >= 0 && t.n_rows > 100);
  double drift = 0.0, dv = 0.0;
  for (int r = 0; r < t.n_rows && cl >= 0 && cs >= 0 && ce >= 0; r++) {
    const double *row = &t.data[(size_t)r * t.n_columns];
    drift = fmax(drift, fabs(row[cl] / t.data[cl] - 1.0));
    dv = fmax(dv, fabs(row[ce] - row[cs]));
  }
  printf("%-12s held length drifts by %.2e of itself; |V_e - V_s| <= %.2e V\n", model, drift, dv);
  CHECK(drift < 1e-14);
  CHECK(dv < 1e-9);
  hfdea_table_free(&t);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  held("long-fiber");
  held("axisymmetric");
  CHECK_DONE();
}
