/* Every way a run can stop early, through the real command: the exit code,
 * the message (what, when, what to try) and the outputs kept up to that
 * moment (tables that parse completely, summary.json with the exit status
 * and the event).
 *   pull-in (static)               exit 3  "electromechanical instability (pull-in)"
 *   dielectric breakdown           exit 3  "dielectric breakdown at t = "
 *   wall collapse past pull-in     exit 3  "rate-dependent pull-in at t = "
 *     (long-fiber, axisymmetric: the stall where the wall collapses, named
 *     by the stability test; the dynamic pull-in's own verification is
 *     tests/study/test_dynamic_pullin.c)
 *   IDA: tolerances impossible     exit 3  "the tolerances cannot be met"
 *   KINSOL: no initial equilibrium exit 3  "no equilibrium under the hanging mass"
 *   a bare mass in grams (as kg)   exit 3  "stretches the fiber 414-fold"
 *   out of memory (address limit)  exit 4  "out of memory"
 * The messages are printed by the test for the record. */
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "check.h"
#include "robustness/robust.h"
#include "workdir.h"

/* history.csv's columns, and steady.csv's (16 + settling_measure, settled) */
enum { TABLE_COLUMNS = 16, STEADY_COLUMNS = 18 };
/* Address-space limit of the out-of-memory run (bytes): the program and its
 * libraries fit, a 64 x 4096 axisymmetric mesh does not. */
#define OOM_ADDRESS_LIMIT (400L << 20)

static char *hfdea, *src, *bin;

typedef struct outcome {
  int code;
  char dir[2100];
  char first_line[600]; /* the "error: ..." line */
  char *err;
} outcome;

/* Run `scenario` (relative to the test sources) into bin/tag with overrides;
 * a positive `address_limit` caps the child's address space. */
static void run(const char *tag, const char *scenario, const char *const *sets, int n_sets,
                long address_limit, outcome *o) {
  char file[ROBUST_PATH], errpath[2200], *av[ROBUST_MAX_ARGS];
  snprintf(o->dir, sizeof o->dir, "%s/%s", bin, tag);
  snprintf(errpath, sizeof errpath, "%s.stderr", o->dir);
  robust_run_args(av, file, hfdea, src, scenario, "-o", o->dir, sets, n_sets);
  o->code = spawn_wait(spawn_start(av, NULL, errpath, address_limit));
  o->err = spawn_slurp(errpath);
  const char *e = strstr(o->err, "error: ");
  const char *nl = e ? strchr(e, '\n') : NULL;
  snprintf(o->first_line, sizeof o->first_line, "%.*s", e ? (nl ? (int)(nl - e) : 500) : 0,
           e ? e : "");
  printf("%-22s exit %d  %s\n", tag, o->code, o->first_line);
}

/* summary.json of the run names the exit status and (if given) the event. */
static int summary_says(const outcome *o, int code, const char *event) {
  char path[2200], want[64];
  snprintf(path, sizeof path, "%s/summary.json", o->dir);
  char *js = spawn_slurp(path);
  snprintf(want, sizeof want, "\"exit_status\": %d", code);
  int ok = js && strstr(js, want) && (!event || strstr(js, event));
  if (!ok) fprintf(stderr, "%s: summary.json lacks %s / %s\n", path, want, event ? event : "");
  free(js);
  return ok;
}

static long history_rows(const outcome *o, double *t_last) {
  char path[2200];
  snprintf(path, sizeof path, "%s/history.csv", o->dir);
  return robust_parse_table(path, TABLE_COLUMNS, NULL, t_last);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (robust_setup(argc, argv, "failures-work", &hfdea, &src, &bin)) return 2;
  outcome o;
  double t_last = 0.0;
  (void)spawn_run; /* the shared helpers this test does without */
  (void)spawn_free;

  /* pull-in in a static study: the converged levels are kept */
  run("pullin-static", "../study/pullin-voltage.yaml", NULL, 0, 0, &o);
  CHECK(o.code == 3);
  CHECK(strstr(o.first_line, "electromechanical instability (pull-in)") != NULL);
  CHECK(summary_says(&o, 3, NULL));
  char steady[2200];
  snprintf(steady, sizeof steady, "%s/steady.csv", o.dir);
  CHECK(robust_parse_table(steady, STEADY_COLUMNS, NULL, NULL) >= 5);
  free(o.err);

  /* dielectric breakdown in a transient: history up to the breakdown time */
  const char *bd[] = {"material.breakdown_field=12 V/um"};
  run("breakdown", "robust-long.yaml", bd, 1, 0, &o);
  CHECK(o.code == 3);
  CHECK(strstr(o.first_line, "dielectric breakdown at t = ") != NULL);
  CHECK(strstr(o.first_line, "breakdown_field") != NULL); /* what to try */
  const char *at = strstr(o.first_line, "t = ");
  const double t_bd = at ? strtod(at + 4, NULL) : -1.0;
  CHECK(history_rows(&o, &t_last) > 1000);
  CHECK_CLOSE(t_last, t_bd, 1e-8);
  CHECK(summary_says(&o, 3, "\"dielectric_breakdown\""));
  free(o.err);

  /* a jump far past pull-in: the wall collapses, the integration stalls there */
  const char *collapse[] = {"protocol.step=20 kV", "protocol.max=20 kV", "protocol.rise_time=0",
                            "protocol.dwell=0.1 s"};
  run("collapse-long-fiber", "robust-long.yaml", collapse, 4, 0, &o);
  CHECK(o.code == 3);
  /* the stability test names it: the wall lost its stability (its
   * tangent past the fold), the dynamic pull-in, not a failure */
  CHECK(strstr(o.first_line, "rate-dependent pull-in at t = ") != NULL);
  CHECK(strstr(o.first_line, "An elastic wall") != NULL);
  CHECK(history_rows(&o, &t_last) >= 100);
  CHECK(t_last >= 0.1 && t_last < 0.101);
  CHECK(summary_says(&o, 3, "\"electromechanical_instability\""));
  free(o.err);
#ifndef HFDEA_TEST_SANITIZE /* the same path as above, minutes under the sanitizers */
  run("collapse-axisymmetric", "robust-axi.yaml", collapse, 4, 0, &o);
  CHECK(o.code == 3);
  CHECK(strstr(o.first_line, "rate-dependent pull-in at t = ") != NULL);
  CHECK(history_rows(&o, &t_last) >= 100);
  CHECK(summary_says(&o, 3, "\"electromechanical_instability\""));
  free(o.err);
#endif

  /* IDA cannot meet the tolerances: the initial row is kept */
  const char *tol[] = {"solver.rtol=1e-300", "solver.atol=1e-300"};
  run("ida-tolerances", "robust-long.yaml", tol, 2, 0, &o);
  CHECK(o.code == 3);
  CHECK(strstr(o.first_line, "the tolerances cannot be met") != NULL);
  CHECK(strstr(o.first_line, "loosen solver.rtol") != NULL);
  CHECK(history_rows(&o, &t_last) >= 1);
  CHECK(summary_says(&o, 3, "\"solver_failure\""));
  free(o.err);

  /* KINSOL finds no loaded equilibrium: nothing to integrate from */
  const char *mass[] = {"load.hanging_mass=1 kg"};
  run("kinsol-initial", "robust-long.yaml", mass, 1, 0, &o);
  CHECK(o.code == 3);
  CHECK(strstr(o.first_line, "no equilibrium under the hanging mass 1 kg at 0 V") != NULL);
  CHECK(strstr(o.first_line, "KINSOL flag") != NULL);
  CHECK(strstr(o.first_line, "Try a smaller load.hanging_mass") != NULL);
  CHECK(summary_says(&o, 3, "\"solver_failure\""));
  free(o.err);

  /* a mass in grams written bare (0.6 read as 0.6 kg): the long tube finds
   * its equilibrium at a 414-fold stretch, which no elastomer holds -- a slip
   * of units, refused with what to write instead */
  const char *bare_mass[] = {"model=analytic", "study=static", "load.hanging_mass=0.6", "mesh",
                             "material.bulk_modulus", "load.mass_damping", "protocol.dwell",
                             "protocol.rise_time", "output.history_interval"};
  run("bare-mass", "robust-long.yaml", bare_mass, 9, 0, &o);
  CHECK(o.code == 3);
  CHECK(strstr(o.first_line, "stretches the fiber 414-fold at 0 V") != NULL);
  CHECK(strstr(o.first_line, "for grams write '0.6 g'") != NULL);
  CHECK(summary_says(&o, 3, NULL));
  free(o.err);

#ifndef HFDEA_TEST_SANITIZE /* AddressSanitizer needs far more address space */
  /* out of memory: a clean exit 4 that says so, no crash */
  const char *huge[] = {"mesh.radial_elements=64", "mesh.axial_elements=4096"};
  run("out-of-memory", "robust-axi.yaml", huge, 2, OOM_ADDRESS_LIMIT, &o);
  CHECK(o.code == 4);
  CHECK(strstr(o.err, "out of memory") != NULL);
  free(o.err);
#endif
  CHECK_DONE();
}
