/* study optimize through the real command, on the analytic long tube
 * (fiber I, outer radius fixed, 0 -> 2 kV), with optima known here:
 *   1. the axial strain at 2 kV grows as the wall thins: maximized over the
 *      inner radius in [50, 170] um it is at the upper bound, exactly;
 *   2. with the true field at 2 kV held to at most 60 V/um the optimum is
 *      where that constraint is active: the inner radius at which the long
 *      tube (src/analytic, called directly) has E(a) = 60 V/um at 2 kV,
 *      found here by bisection; the search finds it to its stated tolerance
 *      (1e-6 of the box, so 2 x 1e-6 x 170 um), reports the constraint
 *      active and writes path.csv, optimized.yaml (which runs) and the plot;
 *      with --jobs 2 (each poll in two worker processes) path.csv is the
 *      same to the byte;
 *   3. work_density_J_m3 and electrostatic_energy_density_J_m3 are the
 *      work on the weight and Q V / 2 per wall volume (from steady.csv);
 *   4. bad input (an unknown quantity, a pull-in at a level) is exit 2 at
 *      validate with file:line:col;
 *   5. a constraint no point can meet (the field at 2 kV at most 1 V/um,
 *      while the long tube's least field over the box is ~24 V/um) is no
 *      optimum: exit 3 naming the constraint and by how much, summary.json
 *      feasible false with the least violating point and its violation,
 *      no optimized.yaml (review F15: exit 0 and an "optimum").
 *
 * usage: test_optimize WORKDIR HFDEA_EXECUTABLE */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "analytic/longtube.h"
#include "check.h"
#include "cli_run.h"
#include "core/constants.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "workdir.h"

enum { OPT_TEXT = 4096, BISECTIONS = 200 };
#define OUTER 235e-6       /* m   */
#define FIELD_LIMIT 60e6   /* V/m */
#define BOX (220e-6 - 50e-6)
/* The energy densities against steady.csv's numbers (written %.17g; the
 * l - l0 difference loses ~1e-14 of l) */
#define ENERGY_RTOL 1e-9

static const char *hfdea_;

static const char HEAD[] =
    "hfdea: 1\nname: opt\n"
    "geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
    "material:\n  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}\n"
    "  relative_permittivity: 2.8\n  density: 0\n"
    "load: {hanging_mass: 0.6 g}\n"
    "protocol: {type: staircase, step: 250 V, max: 2 kV}\n"
    "study: optimize\nmodel: analytic\noptimize:\n";

/* E(a) of the long tube with inner radius A at 2 kV. */
static double field_at_2kV(double A) {
  hfdea_longtube_params p = {{0}, A, OUTER, HFDEA_EPSILON0 * 2.8, 0, 0};
  p.hyper.model = HFDEA_HYPER_MOONEY_RIVLIN;
  p.hyper.C10 = 64.5e3;
  p.hyper.C01 = 17.3e3;
  hfdea_longtube_state s;
  if (hfdea_longtube_solve_force(&p, 2000.0, 0.6e-3 * 9.81, NULL, &s) != HFDEA_OK) return NAN;
  return s.max_field;
}

static void test_bound(void) {
  char text[OPT_TEXT];
  snprintf(text, sizeof text, "%s  objective: {quantity: axial_strain, at: 2 kV, goal: "
           "maximize}\n  parameters: [{key: geometry.inner_radius, min: 50 um, max: 170 um}]\n",
           HEAD);
  cli_write_file("bound.yaml", text);
  spawn_result r;
  CHECK(cli_run(hfdea_, "run", "bound.yaml", "out-bound", &r) == 0);
  spawn_free(&r);
  const double a = cli_summary_number("out-bound", "optimization.parameters.0.value");
  printf("bound: inner radius %.17g m (the bound 170 um)\n", a);
  CHECK(a == 170e-6);
  char *json = spawn_slurp("out-bound/summary.json");
  CHECK(json && strstr(json, "\"at_bound\": \"max\""));
  free(json);
}

/* The two energy densities are what their names say: one evaluation of the
 * scenario's own fiber, its value against the run's steady.csv read here --
 * the work on the weight m g (l - l0) / V_wall and the electrostatic energy
 * Q V / 2 / V_wall (points.csv's column of that name) -- and not each other
 * (they differ ~7x for fiber I at 2 kV). */
static void test_energy_quantities(void) {
  const char *const names[] = {"work_density_J_m3", "electrostatic_energy_density_J_m3"};
  double value[2];
  for (int k = 0; k < 2; k++) {
    char text[OPT_TEXT], file[64], dir[64], steady[96];
    snprintf(text, sizeof text, "%s  objective: {quantity: %s, at: 2 kV, goal: maximize}\n"
             "  parameters: [{key: geometry.inner_radius, min: 141 um, max: 142 um}]\n"
             "  max_evaluations: 1\n", HEAD, names[k]);
    snprintf(file, sizeof file, "energy-%d.yaml", k);
    snprintf(dir, sizeof dir, "out-energy-%d", k);
    cli_write_file(file, text);
    spawn_result r;
    CHECK(cli_run(hfdea_, "run", file, dir, &r) == 0);
    spawn_free(&r);
    value[k] = cli_summary_number(dir, "optimization.objective.value");
    snprintf(steady, sizeof steady, "%s/optimum/steady.csv", dir);
    hfdea_table t;
    CHECK(hfdea_table_read(steady, &t) == HFDEA_OK);
    const int cv = hfdea_table_column(&t, "voltage_V"), cl = hfdea_table_column(&t, "length_m"),
              cq = hfdea_table_column(&t, "charge_C");
    CHECK(cv >= 0 && cl >= 0 && cq >= 0 && t.n_rows >= 2);
    if (cv < 0 || cl < 0 || cq < 0 || t.n_rows < 2) continue;
    const double *first = t.data, *last = &t.data[(size_t)(t.n_rows - 1) * t.n_columns];
    CHECK(first[cv] == 0.0 && last[cv] == 2000.0);
    const double volume = HFDEA_PI * (OUTER * OUTER - 142e-6 * 142e-6) * 20e-3;
    const double expected = k == 0 ? 0.6e-3 * 9.81 * (last[cl] - first[cl]) / volume
                                   : 0.5 * last[cq] * last[cv] / volume;
    printf("%s at 2 kV: %.17g J/m^3 (from steady.csv %.17g)\n", names[k], value[k], expected);
    CHECK_CLOSE(value[k], expected, ENERGY_RTOL * expected);
    hfdea_table_free(&t);
  }
  CHECK(value[1] > 2.0 * value[0]);
}

static void test_active_constraint(void) {
  double lo = 100e-6, hi = 220e-6; /* E(lo) < limit < E(hi) or no equilibrium */
  for (int k = 0; k < BISECTIONS && hi - lo > 1e-18; k++) {
    const double mid = 0.5 * (lo + hi), e = field_at_2kV(mid);
    if (!isnan(e) && e < FIELD_LIMIT) lo = mid;
    else hi = mid;
  }
  const double want = 0.5 * (lo + hi);
  char text[OPT_TEXT];
  snprintf(text, sizeof text, "%s  objective: {quantity: axial_strain, at: 2 kV, goal: "
           "maximize}\n  parameters: [{key: geometry.inner_radius, min: 50 um, max: 220 um}]\n"
           "  constraints: [{quantity: max_field_V_m, at: 2 kV, max: 60 V/um}]\n", HEAD);
  cli_write_file("field.yaml", text);
  spawn_result r;
  CHECK(cli_run(hfdea_, "run", "field.yaml", "out-field", &r) == 0);
  spawn_free(&r);
  const double a = cli_summary_number("out-field", "optimization.parameters.0.value");
  const double tol = cli_summary_number("out-field", "scenario.optimize.tolerance");
  printf("field: inner radius %.12g um, the long tube's E(a) = 60 V/um at %.12g um (difference "
         "%.3g of the box, tolerance %g); E there %.9g V/m\n", a * 1e6, want * 1e6,
         (a - want) / BOX, tol, cli_summary_number("out-field", "optimization.constraints.0.value"));
  CHECK(fabs(a - want) <= 2.0 * tol * BOX);
  CHECK(a <= want); /* feasible */
  CHECK(cli_summary_number("out-field", "optimization.constraints.0.active") == 1);
  CHECK(cli_summary_number("out-field", "optimization.feasible") == 1);
  struct stat st;
  CHECK(stat("out-field/path.csv", &st) == 0 && stat("out-field/plots/objective.png", &st) == 0);
  CHECK(cli_run(hfdea_, "run", "out-field/optimized.yaml", "out-field-rerun", &r) == 0);
  spawn_free(&r);
  /* each poll in two worker processes: the same search, point for point */
  CHECK(cli_run_jobs(hfdea_, "run", "field.yaml", "out-field-jobs2", 2, &r) == 0);
  spawn_free(&r);
  CHECK(cli_same_file("out-field/path.csv", "out-field-jobs2/path.csv"));
}

static void test_infeasible(void) {
  char text[OPT_TEXT];
  snprintf(text, sizeof text, "%s  objective: {quantity: axial_strain, at: 2 kV, goal: "
           "maximize}\n  parameters: [{key: geometry.inner_radius, min: 50 um, max: 220 um}]\n"
           "  constraints: [{quantity: max_field_V_m, at: 2 kV, max: 1 V/um}]\n"
           "  max_evaluations: 40\n", HEAD);
  cli_write_file("infeasible.yaml", text);
  spawn_result r;
  const int code = cli_run(hfdea_, "run", "infeasible.yaml", "out-infeasible", &r);
  printf("infeasible: exit %d\n%s", code, r.err);
  CHECK(code == HFDEA_EXIT_STOPPED);
  CHECK(strstr(r.err, "no feasible design: constraint max_field_V_m <= 1e+06 violated by ") !=
        NULL);
  spawn_free(&r);
  /* the console (not --quiet) says so, and does not call the constraint active */
  char *av[] = {(char *)hfdea_, "run", "infeasible.yaml", "-o", "out-infeasible", "--force",
                NULL};
  CHECK(spawn_run(av, "spawn-infeasible-console", &r) == HFDEA_EXIT_STOPPED);
  CHECK(strstr(r.out, "no feasible design; the least violating point: axial_strain = ") &&
        strstr(r.out, "(violated by ") != NULL && strstr(r.out, "(active)") == NULL);
  spawn_free(&r);
  struct stat st;
  CHECK(stat("out-infeasible/optimized.yaml", &st) != 0);
  CHECK(stat("out-infeasible/path.csv", &st) == 0);
  CHECK(cli_summary_number("out-infeasible", "exit_status") == HFDEA_EXIT_STOPPED);
  CHECK(cli_summary_number("out-infeasible", "optimization.feasible") == 0);
  const double e = cli_summary_number("out-infeasible", "optimization.constraints.0.value");
  const double by = cli_summary_number("out-infeasible", "optimization.constraints.0.violated_by");
  const double a = cli_summary_number("out-infeasible", "optimization.parameters.0.value");
  printf("infeasible: least violating inner radius %.6g um, field %.6g V/m, violated by %.6g\n",
         a * 1e6, e, by);
  CHECK(fabs(by - (e - 1e6)) <= 1e-9 * e && by > 0);
  CHECK(a >= 50e-6 && a <= 220e-6);
  /* the least violating point: no point of the box has a smaller field */
  for (int k = 0; k <= 20; k++)
    CHECK(field_at_2kV(50e-6 + k * 0.05 * BOX) >= e * (1 - 1e-3) ||
          isnan(field_at_2kV(50e-6 + k * 0.05 * BOX)));
}

static void test_bad_input(void) {
  static const struct {
    const char *block, *want;
  } cases[] = {
      {"  objective: {quantity: axial_stain, at: 2 kV, goal: maximize}\n"
       "  parameters: [{key: geometry.inner_radius, min: 50 um, max: 170 um}]\n",
       "bad.yaml:13:25: optimize.objective.quantity: unknown quantity; did you mean "
       "'axial_strain'?"},
      {"  objective: {quantity: axial_strain, at: 2 kV, goal: maximize}\n"
       "  parameters: [{key: geometry.inner_radius, min: 50 um, max: 170 um}]\n"
       "  constraints: [{quantity: pullin_voltage_V, at: 1 kV, min: 2.5 kV}]\n",
       "bad.yaml:15:17: optimize.constraints[0]: pullin_voltage_V is not read at a level"}};
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    char text[OPT_TEXT];
    snprintf(text, sizeof text, "%s%s", HEAD, cases[k].block);
    cli_write_file("bad.yaml", text);
    spawn_result v;
    const int cv = cli_run(hfdea_, "validate", "bad.yaml", "", &v);
    printf("bad %zu: validate %d: %s", k, cv, v.err);
    CHECKF(cv == 2 && strstr(v.err, cases[k].want), "case %zu wants %s", k, cases[k].want);
    spawn_free(&v);
  }
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 2) return TEST_USAGE_EXIT;
  hfdea_ = argv[1];
  test_bound();
  test_energy_quantities();
  test_active_constraint();
  test_infeasible();
  test_bad_input();
  CHECK_DONE();
}
