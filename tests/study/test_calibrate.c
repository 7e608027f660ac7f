/* study calibrate through the real command.
 *   1. exact recovery: axial strains and loaded lengths at 0.5..2 kV made
 *      here by the analytic long tube (src/analytic, called directly: not
 *      through the study) at eps_r 2.8, C10 64.5 kPa; the calibration starts
 *      from 4.0 and 90 kPa (43 % and 40 % off) and recovers both to 1e-6;
 *      residuals.csv, calibrated.yaml (which runs and reproduces the data)
 *      and the plot are written; with --jobs 2 (the Jacobian's columns in
 *      two worker processes) residuals.csv is the same to the byte;
 *   2. noise: the same data with Gaussian noise (sd 2e-4 strain) over 20
 *      seeds; the 95 % intervals of eps_r (Student t, 7 degrees of freedom)
 *      cover the truth at the expected rate (>= 16 of 20: binomial(20, 0.95)
 *      gives fewer with probability 1.6 %) and the mean estimate is within
 *      4 standard errors of the mean of the truth;
 *   3. a deliberately unidentifiable pair, C10 and C01 from one voltage
 *      level: flagged, naming both keys, and no std errors;
 *   4. a transient: the creep history of a long-fiber run at eps_r 2.8 and
 *      tau 0.2 s (the data), calibrations with inner_study transient of eps_r
 *      from 4.0 and of the branch's relaxation time (a list element,
 *      log: true) from 0.3 s: both to 1e-6;
 *   5. bad input -- unknown key, min >= max, missing data file, a unit-less
 *      column, a start outside its bounds -- is exit 2 at validate and at run
 *      with file:line:col, and run writes nothing.
 *
 * usage: test_calibrate WORKDIR HFDEA_EXECUTABLE */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "analytic/longtube.h"
#include "check.h"
#include "cli_run.h"
#include "core/constants.h"
#include "hfdea/status.h"
#include "workdir.h"

enum { CAL_LEVELS = 8, CAL_SEEDS = 20, CAL_TEXT = 8192 };
#define EPS_TRUE 2.8
#define C10_TRUE 64.5e3
#define C01_VALUE 17.3e3
#define CAL_MASS 0.6e-3     /* kg */
#define CAL_GRAVITY 9.81
#define CAL_LENGTH 20e-3    /* m  */
#define CAL_NOISE 2e-4      /* standard deviation of the noisy strains */
#define CAL_RECOVERY 1e-6   /* relative: exact data */

static const char *hfdea_;

static const char SCENARIO_HEAD[] =
    "hfdea: 1\nname: %s\n"
    "geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
    "material:\n  hyperelastic: {model: mooney-rivlin, C10: %s, C01: 17.3 kPa}\n"
    "  relative_permittivity: %s\n  density: 0\n"
    "load: {hanging_mass: 0.6 g}\n"
    "protocol: {type: staircase, step: 250 V, max: 2 kV}\n"
    "study: calibrate\nmodel: analytic\n";

/* The long tube's axial strain and loaded length at the levels (V). */
static void tube_data(double eps_r, double c10, const double *volts, int n, double *strain,
                      double *length) {
  hfdea_longtube_params p = {{0}, 142e-6, 235e-6, HFDEA_EPSILON0 * eps_r, 0, 0};
  p.hyper.model = HFDEA_HYPER_MOONEY_RIVLIN;
  p.hyper.C10 = c10;
  p.hyper.C01 = C01_VALUE;
  hfdea_longtube_state s0, s;
  CHECK(hfdea_longtube_solve_force(&p, 0.0, CAL_MASS * CAL_GRAVITY, NULL, &s0) == HFDEA_OK);
  s = s0;
  for (int i = 0; i < n; i++) {
    CHECK(hfdea_longtube_solve_force(&p, volts[i], CAL_MASS * CAL_GRAVITY, &s, &s) == HFDEA_OK);
    strain[i] = s.lambda_z / s0.lambda_z - 1.0;
    length[i] = s.lambda_z * CAL_LENGTH;
  }
}

typedef struct rng {
  unsigned long long s;
} rng;

static double normal(rng *g) {
  double u[2];
  for (int k = 0; k < 2; k++) {
    g->s = g->s * 6364136223846793005ULL + 1442695040888963407ULL;
    u[k] = ((g->s >> 11) + 0.5) / 9007199254740992.0;
  }
  return sqrt(-2.0 * log(u[0])) * cos(2.0 * HFDEA_PI * u[1]);
}

/* 1. exact data, two parameters 40 % off. */
static void test_exact(void) {
  double v[CAL_LEVELS], e[CAL_LEVELS], l[CAL_LEVELS];
  for (int i = 0; i < CAL_LEVELS; i++) v[i] = 250.0 * (i + 1);
  tube_data(EPS_TRUE, C10_TRUE, v, CAL_LEVELS, e, l);
  char text[CAL_TEXT];
  size_t used = (size_t)snprintf(text, sizeof text, "voltage_kV,axial_strain,length_mm\n");
  for (int i = 0; i < CAL_LEVELS; i++)
    used += (size_t)snprintf(text + used, sizeof text - used, "%.17g,%.17g,%.17g\n",
                             v[i] / 1e3, e[i], l[i] * 1e3);
  cli_write_file("exact.csv", text);
  used = (size_t)snprintf(text, sizeof text, SCENARIO_HEAD, "exact", "90 kPa", "4.0");
  snprintf(text + used, sizeof text - used,
           "calibrate:\n  parameters:\n"
           "    - {key: material.relative_permittivity, min: 1.5, max: 8}\n"
           "    - {key: material.hyperelastic.C10, min: 10 kPa, max: 500 kPa, log: true}\n"
           "  data: [{file: exact.csv}]\n");
  cli_write_file("exact.yaml", text);
  spawn_result r;
  CHECK(cli_run(hfdea_, "run", "exact.yaml", "out-exact", &r) == 0);
  printf("exact: %s", r.err);
  spawn_free(&r);
  const double eps = cli_summary_number("out-exact", "calibration.parameters.0.value");
  const double c10 = cli_summary_number("out-exact", "calibration.parameters.1.value");
  printf("exact: eps_r %.15g (error %.2g), C10 %.15g Pa (error %.2g), %g iterations\n", eps,
         eps / EPS_TRUE - 1, c10, c10 / C10_TRUE - 1,
         cli_summary_number("out-exact", "calibration.iterations"));
  CHECK_REL(eps, EPS_TRUE, CAL_RECOVERY, 0);
  CHECK_REL(c10, C10_TRUE, CAL_RECOVERY, 0);
  CHECK(cli_summary_number("out-exact", "calibration.identifiability.identifiable") == 1);
  /* strains and lengths without sigma_ columns: compared in SI, and said so */
  char *exact_json = spawn_slurp("out-exact/summary.json");
  CHECK(exact_json && strstr(exact_json, "axial_strain [1] and length_mm [m] have no sigma_ "
                                         "columns"));
  free(exact_json);
  struct stat st;
  CHECK(stat("out-exact/residuals.csv", &st) == 0 && stat("out-exact/calibrated.yaml", &st) == 0);
  CHECK(stat("out-exact/plots/calibration-1.png", &st) == 0);
  /* residuals.csv says its units (review F13): the abscissa by name, each row's
   * quantity as steady.csv names it (a strain bare, the length in m), the
   * values in that quantity's unit; no sigma column: blank cells, not nan */
  char *res = spawn_slurp("out-exact/residuals.csv");
  CHECK(res && !strncmp(res, "data,quantity,voltage_V,measured,simulated,deviation,sigma,"
                             "residual\n", 68));
  CHECK(res && strstr(res, ",axial_strain,") && strstr(res, ",length_m,") && !strstr(res, "nan"));
  free(res);
  /* the Jacobians' columns in two worker processes: the same fit, bit for bit */
  CHECK(cli_run_jobs(hfdea_, "run", "exact.yaml", "out-exact-jobs2", 2, &r) == 0);
  spawn_free(&r);
  CHECK(cli_same_file("out-exact/residuals.csv", "out-exact-jobs2/residuals.csv"));
  CHECK(cli_summary_number("out-exact-jobs2", "calibration.parameters.1.value") == c10);
  CHECK(stat("out-exact-jobs2/data-1-2/steady.csv", &st) == 0); /* the second worker's folder */
  /* calibrated.yaml runs as it is and reproduces the data */
  CHECK(cli_run(hfdea_, "run", "out-exact/calibrated.yaml", "out-exact-rerun", &r) == 0);
  spawn_free(&r);
  char *steady = spawn_slurp("out-exact-rerun/steady.csv");
  CHECK(steady != NULL);
  double top = NAN; /* the 2 kV row is the last: its axial strain */
  for (char *save = NULL, *line = steady ? strtok_r(steady, "\n", &save) : NULL; line;
       line = strtok_r(NULL, "\n", &save))
    if (sscanf(line, "%*[^,],%lf", &top) != 1) top = NAN;
  CHECK_REL(top, e[CAL_LEVELS - 1], 1e-9, 0);
  free(steady);
}

/* 2. noisy data, one parameter: coverage of the 95 % intervals. */
static void test_noise(void) {
  double v[CAL_LEVELS], e[CAL_LEVELS], l[CAL_LEVELS];
  for (int i = 0; i < CAL_LEVELS; i++) v[i] = 250.0 * (i + 1);
  tube_data(EPS_TRUE, C10_TRUE, v, CAL_LEVELS, e, l);
  int covered = 0, runs = 0;
  double mean = 0.0, se = 0.0;
  for (int seed = 1; seed <= CAL_SEEDS; seed++) {
    rng g = {(unsigned long long)seed * 40503ULL};
    char text[CAL_TEXT], name[64], dir[64];
    size_t used = (size_t)snprintf(text, sizeof text, "voltage_V,axial_strain\n");
    for (int i = 0; i < CAL_LEVELS; i++)
      used += (size_t)snprintf(text + used, sizeof text - used, "%.17g,%.17g\n", v[i],
                               e[i] + CAL_NOISE * normal(&g));
    snprintf(name, sizeof name, "noise-%02d.csv", seed);
    cli_write_file(name, text);
    used = (size_t)snprintf(text, sizeof text, SCENARIO_HEAD, "noise", "64.5 kPa", "4.0");
    snprintf(text + used, sizeof text - used,
             "calibrate:\n  parameters: [{key: material.relative_permittivity, min: 1.5, max: "
             "8}]\n  data: [{file: %s}]\n", name);
    snprintf(name, sizeof name, "noise-%02d.yaml", seed);
    snprintf(dir, sizeof dir, "out-noise-%02d", seed);
    cli_write_file(name, text);
    spawn_result r;
    const int code = cli_run(hfdea_, "run", name, dir, &r);
    CHECK(code == 0);
    CHECK(!strstr(r.err, "no sigma_ columns")); /* one quantity: nothing to mix */
    spawn_free(&r);
    const double x = cli_summary_number(dir, "calibration.parameters.0.value");
    const double lo = cli_summary_number(dir, "calibration.parameters.0.ci95.0");
    const double hi = cli_summary_number(dir, "calibration.parameters.0.ci95.1");
    se = cli_summary_number(dir, "calibration.parameters.0.std_error");
    CHECK(cli_summary_number(dir, "calibration.degrees_of_freedom") == CAL_LEVELS - 1);
    covered += lo <= EPS_TRUE && EPS_TRUE <= hi;
    mean += x / CAL_SEEDS;
    runs += code == 0;
  }
  printf("noise: the 95 %% interval of eps_r covers the truth in %d of %d fits; mean estimate "
         "%.6g (truth %.6g, std error of one fit %.3g)\n", covered, runs, mean, EPS_TRUE, se);
  CHECK(covered >= 16);
  CHECK(fabs(mean - EPS_TRUE) <= 4.0 * se / sqrt(CAL_SEEDS));
}

/* 3. C10 and C01 from one level: not identifiable. */
static void test_unidentifiable(void) {
  double v = 2000.0, e, l;
  tube_data(EPS_TRUE, C10_TRUE, &v, 1, &e, &l);
  char text[CAL_TEXT];
  snprintf(text, sizeof text, "voltage_V,axial_strain\n2000,%.17g\n", e);
  cli_write_file("one-level.csv", text);
  const size_t used = (size_t)snprintf(text, sizeof text, SCENARIO_HEAD, "pair", "90 kPa", "2.8");
  snprintf(text + used, sizeof text - used,
           "calibrate:\n  parameters:\n"
           "    - {key: material.hyperelastic.C10, min: 10 kPa, max: 500 kPa}\n"
           "    - {key: material.hyperelastic.C01, min: 1 kPa, max: 100 kPa}\n"
           "  data: [{file: one-level.csv}]\n");
  cli_write_file("pair.yaml", text);
  spawn_result r;
  CHECK(cli_run(hfdea_, "run", "pair.yaml", "out-pair", &r) == 0);
  spawn_free(&r);
  CHECK(cli_summary_number("out-pair", "calibration.identifiability.identifiable") == 0);
  CHECK(isnan(cli_summary_number("out-pair", "calibration.parameters.0.std_error")));
  char *json = spawn_slurp("out-pair/summary.json");
  CHECK(json && strstr(json, "a combination of material.hyperelastic.C10, "
                             "material.hyperelastic.C01") != NULL);
  CHECK(json && strstr(json, "not determined by the data") != NULL); /* the run's warning */
  free(json);
}

/* 4. creep of a long-fiber transient: the data from a run at the truth. */
static void test_transient(void) {
  static const char base[] =
      "hfdea: 1\nname: creep\n"
      "geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
      "material:\n  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}\n"
      "  relative_permittivity: %s\n"
      "  viscoelastic: [{shear_modulus: 24.5 kPa, relaxation_time: %s}]\n"
      "load: {hanging_mass: 0.6 g, mass_damping: 0.01 N s/m}\n"
      "protocol: {type: staircase, step: 2 kV, max: 2 kV, dwell: 1 s}\n"
      "model: long-fiber\nmesh: {radial_elements: 2}\nsolver: {rtol: 1e-9}\n"
      "output: {history_interval: 50 ms}\n%s";
  char text[CAL_TEXT];
  snprintf(text, sizeof text, base, "2.8", "0.2 s", "study: transient\n");
  cli_write_file("creep-truth.yaml", text);
  spawn_result r;
  CHECK(cli_run(hfdea_, "run", "creep-truth.yaml", "out-creep-truth", &r) == 0);
  spawn_free(&r);
  /* every 4th history row (time, axial strain) is a measured point */
  char *h = spawn_slurp("out-creep-truth/history.csv");
  CHECK(h != NULL);
  size_t used = (size_t)snprintf(text, sizeof text, "time_s,axial_strain\n");
  int row = 0;
  for (char *save = NULL, *line = h ? strtok_r(h, "\n", &save) : NULL; line;
       line = strtok_r(NULL, "\n", &save), row++) {
    double t, vs, ve, ax;
    if (row % 4 != 1 || sscanf(line, "%lf,%lf,%lf,%lf", &t, &vs, &ve, &ax) != 4 || t <= 0)
      continue;
    used += (size_t)snprintf(text + used, sizeof text - used, "%.17g,%.17g\n", t, ax);
  }
  free(h);
  cli_write_file("creep.csv", text);
  snprintf(text, sizeof text, base, "4.0", "0.2 s",
           "study: calibrate\ncalibrate:\n  parameters: [{key: material.relative_permittivity, "
           "min: 1.5, max: 8}]\n  data: [{file: creep.csv}]\n  inner_study: transient\n"
           "  fd_step: 1e-6\n");
  cli_write_file("creep-fit.yaml", text);
  CHECK(cli_run(hfdea_, "run", "creep-fit.yaml", "out-creep-fit", &r) == 0);
  spawn_free(&r);
  const double eps = cli_summary_number("out-creep-fit", "calibration.parameters.0.value");
  printf("transient: eps_r %.15g (error %.2g) from the creep history\n", eps, eps / EPS_TRUE - 1);
  CHECK_REL(eps, EPS_TRUE, CAL_RECOVERY, 0);
  /* the branch's relaxation time, a list element, searched in ln tau from 50 % off */
  snprintf(text, sizeof text, base, "2.8", "0.3 s",
           "study: calibrate\ncalibrate:\n  parameters: [{key: "
           "\"material.viscoelastic[0].relaxation_time\", min: 10 ms, max: 100 s, log: true}]\n"
           "  data: [{file: creep.csv}]\n  inner_study: transient\n  fd_step: 1e-6\n");
  cli_write_file("creep-tau.yaml", text);
  CHECK(cli_run(hfdea_, "run", "creep-tau.yaml", "out-creep-tau", &r) == 0);
  spawn_free(&r);
  const double tau = cli_summary_number("out-creep-tau", "calibration.parameters.0.value");
  printf("transient: relaxation time %.15g s (error %.2g) from the creep history\n", tau,
         tau / 0.2 - 1);
  CHECK_REL(tau, 0.2, CAL_RECOVERY, 0);
}

/* 5. bad input: exit 2 at validate and run, with the place, nothing written. */
static void test_bad_input(void) {
  cli_write_file("ok.csv", "voltage_V,axial_strain\n2000,0.04\n");
  cli_write_file("unitless.csv", "voltage,axial_strain\n2000,0.04\n");
  static const struct {
    const char *block, *want;
  } cases[] = {
      {"  parameters: [{key: material.relative_permitivity, min: 1.5, max: 8}]\n"
       "  data: [{file: ok.csv}]\n",
       "bad.yaml:13:22: calibrate.parameters[0].key: not a numeric scenario key; did you mean "
       "'material.relative_permittivity'?"},
      {"  parameters: [{key: material.relative_permittivity, min: 8, max: 1.5}]\n"
       "  data: [{file: ok.csv}]\n",
       "bad.yaml:13:67: calibrate.parameters[0].max: not above min (found min 8, max 1.5"},
      {"  parameters: [{key: material.relative_permittivity, min: 1.5, max: 8}]\n"
       "  data: [{file: missing.csv}]\n",
       "bad.yaml:14:17: calibrate.data[0].file: file not found (found 'missing.csv'"},
      {"  parameters: [{key: material.relative_permittivity, min: 1.5, max: 8}]\n"
       "  data: [{file: unitless.csv}]\n",
       "unitless.csv:1:1: column 'voltage': no unit (found 'voltage'; expected voltage_<unit>"},
      {"  parameters: [{key: material.relative_permittivity, min: 3, max: 8}]\n"
       "  data: [{file: ok.csv}]\n",
       "bad.yaml:13:16: calibrate.parameters[0].key: the scenario's "
       "material.relative_permittivity (the start) is outside the bounds (found 2.8"}};
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    char text[CAL_TEXT];
    const size_t used = (size_t)snprintf(text, sizeof text, SCENARIO_HEAD, "bad", "64.5 kPa",
                                         "2.8");
    snprintf(text + used, sizeof text - used, "calibrate:\n%s", cases[k].block);
    cli_write_file("bad.yaml", text);
    spawn_result v, r;
    const int cv = cli_run(hfdea_, "validate", "bad.yaml", "", &v), cr = cli_run(hfdea_, "run", "bad.yaml", "out-bad", &r);
    struct stat st;
    const int wrote = stat("out-bad", &st) == 0;
    printf("bad %zu: validate %d, run %d: %s", k, cv, cr, v.err);
    CHECKF(cv == 2 && cr == 2 && !wrote, "case %zu", k);
    CHECKF(strstr(v.err, cases[k].want) && strstr(r.err, cases[k].want), "case %zu wants %s",
           k, cases[k].want);
    spawn_free(&v);
    spawn_free(&r);
  }
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 2) return TEST_USAGE_EXIT;
  hfdea_ = argv[1];
  test_exact();
  test_noise();
  test_unidentifiable();
  test_transient();
  test_bad_input();
  CHECK_DONE();
}
