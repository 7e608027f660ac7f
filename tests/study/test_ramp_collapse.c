/* An elastic wall ramped past its pull-in (review 3, F18): the inertial long
 * fiber runs away past its fold for tens of milliseconds before the
 * integration fails, and that used to be reported as a solver failure with
 * the runaway (16 000 % strain, 41 km/s) as the "final state".  Now:
 *   1. exit 3, the event electromechanical_instability (a rate-dependent
 *      pull-in) at the first history row past the fold, with the last
 *      stable row before it; summary.json rows.history_past_instability_from_s
 *      says from which time history.csv's rows are the collapse (they are
 *      kept: the last row is where the integration stopped, far past);
 *      the console's final state is the last stable row;
 *   2. the physics: the located voltage is above the static pull-in of the
 *      same fiber (a static staircase's bracket: the dynamic state lags the
 *      equilibrium, so it crosses the fold later) and falls toward it as the
 *      ramp slows (10 kV/s, 1 kV/s, 100 V/s), the slowest within 0.5 %.
 *
 * usage: test_ramp_collapse WORKDIR HFDEA_EXECUTABLE SCENARIO */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cli_run.h"
#include "hfdea/status.h"
#include "workdir.h"

#define SLOW_RTOL 5e-3 /* the slowest ramp's pull-in to the static one */

static const char *hfdea_, *scenario_;

/* 1 if DIR/summary.json contains `text`. */
static int summary_has(const char *dir, const char *text) {
  char file[512];
  snprintf(file, sizeof file, "%s/summary.json", dir);
  char *json = spawn_slurp(file);
  const int has = json && strstr(json, text) != NULL;
  free(json);
  return has;
}

/* history.csv's last row: its time and axial strain (column 4). */
static int last_row(const char *dir, double *t, double *axial) {
  char file[512];
  snprintf(file, sizeof file, "%s/history.csv", dir);
  char *csv = spawn_slurp(file);
  if (!csv) return 0;
  size_t n = strlen(csv);
  while (n > 0 && csv[n - 1] == '\n') csv[--n] = '\0';
  const char *line = strrchr(csv, '\n');
  const int ok = line && sscanf(line + 1, "%lf,%*f,%*f,%lf", t, axial) == 2;
  free(csv);
  return ok;
}

/* Run the scenario at `rate`; the located voltage (NaN when not one). */
static double run_rate(const char *rate, const char *dir, int full) {
  char set[64];
  snprintf(set, sizeof set, "protocol.rate=%s", rate);
  char *av[] = {(char *)hfdea_, "run", (char *)scenario_, "-o", (char *)dir, "--set", set, NULL};
  spawn_result r;
  const int code = spawn_run(av, dir, &r);
  const double v = cli_summary_number(dir, "events.0.voltage_V");
  const double t = cli_summary_number(dir, "events.0.time_s");
  printf("%s: exit %d, event at t = %.9g s, %.6g V\n", rate, code, t, v);
  CHECK(code == HFDEA_EXIT_STOPPED);
  CHECK(summary_has(dir, "\"type\": \"electromechanical_instability\""));
  if (full) {
    const double t_stable = cli_summary_number(dir, "events.0.last_stable_time_s");
    const double past = cli_summary_number(dir, "rows.history_past_instability_from_s");
    double t_end = NAN, axial_end = NAN;
    CHECK(last_row(dir, &t_end, &axial_end));
    printf("  last stable row t = %.9g s; rows past it from %.9g s; history.csv ends at "
           "t = %.9g s with axial strain %.6g\n", t_stable, past, t_end, axial_end);
    CHECK(t_stable < t && past == t);
    CHECK(t_end > t && axial_end > 1.0); /* the collapse is kept, and is one (> 100 %) */
    /* the console's final state is the last stable row, not the runaway */
    char want[96];
    snprintf(want, sizeof want, "final state       t = %.6g s, ", t_stable);
    CHECKF(strstr(r.out, want) != NULL, "console lacks '%s':\n%s", want, r.out);
    CHECK(strstr(r.err, "rate-dependent pull-in at t = ") &&
          strstr(r.err, "history.csv's rows from there on are the collapse"));
    CHECK(cli_summary_number(dir, "events.0.axial_strain") < 1.0);
  }
  spawn_free(&r);
  return v;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 3) return TEST_USAGE_EXIT;
  hfdea_ = argv[1];
  scenario_ = argv[2];
  /* the static pull-in of the same fiber: a staircase's bracket */
  char *av[] = {(char *)hfdea_, "run", (char *)scenario_, "-o", "static", "--set",
                "study=static", "--unset", "protocol", "--set", "protocol.step=500 V",
                "--set", "protocol.max=5500 V", "--unset", "load.mass_damping", NULL};
  spawn_result r;
  CHECK(spawn_run(av, "static", &r) == HFDEA_EXIT_STOPPED);
  const char *b = strstr(r.err, "no static equilibrium beyond ");
  const char *f = strstr(r.err, "first failed ");
  const double v_lo = b ? strtod(b + strlen("no static equilibrium beyond "), NULL) : NAN;
  const double v_hi = f ? strtod(f + strlen("first failed "), NULL) : NAN;
  spawn_free(&r);
  printf("static pull-in between %.6g V and %.6g V\n", v_lo, v_hi);
  CHECK(v_lo > 5000 && v_hi > v_lo);
  const double fast = run_rate("10 kV/s", "fast", 1);
  const double mid = run_rate("1 kV/s", "mid", 0);
  const double slow = run_rate("100 V/s", "slow", 0);
  CHECK(fast > mid && mid > slow && slow > v_lo);
  CHECKF(fabs(slow - v_hi) <= SLOW_RTOL * v_hi, "slow ramp %.6g V, static %.6g V", slow, v_hi);
  CHECK_DONE();
}
