/* The default output.history_interval (scenario/history_interval.h) and the
 * warning for a history that would be too large.
 *
 * - Resolved when loaded, per protocol, against the rule computed by hand:
 *   the default 5 s staircase dwell gives 2 ms (2500 rows a level), a 100 s
 *   ramp 20 ms (5000 rows, not the 1e5 rows / 33 MB of the old fixed 1 ms),
 *   a 1 Hz sine 5 ms, the 0.15 s table of tests/study 50 us; a given value is
 *   kept.  Every derived interval gives 2500..6250 rows a segment (200..500 a
 *   period), at most 1e4.
 * - Through the real command: `hfdea validate` prints the resolved value, and
 *   the 100 s ramp run writes that many rows and records the value in
 *   summary.json.
 * - The warning: one line when the estimate passes 100 MB (a forced 1 us on
 *   the 100 s ramp), nothing at the default; through the command it comes
 *   before anything else happens (here a run refused at its initial voltage).
 *
 * argv: hfdea, tests/study (for table-protocol.csv). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spawn.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "scenario/history_interval.h"
#include "workdir.h"

#define RAMP_SECONDS 100.0
#define MAX_ROWS_PER_SEGMENT 1e4

/* transient-base.yaml without output.history_interval */
static const char *const SCENARIO =
    "hfdea: 1\n"
    "name: history-default\n"
    "geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
    "material:\n"
    "  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}\n"
    "  bulk_modulus: 163.6 MPa\n"
    "  relative_permittivity: 2.8\n"
    "load: {hanging_mass: 0.6 g, mass_damping: 0.015 N s/m}\n"
    "study: transient\n"
    "model: long-fiber\n"
    "mesh: {radial_elements: 4}\n"
    "output: {plots: false, fields: none}\n";

static char *hfdea;

static double resolved(const char *const *sets, int n, double *segment) {
  hfdea_override ov[8];
  char keys[8][128];
  for (int i = 0; i < n; i++) {
    const char *eq = strchr(sets[i], '=');
    snprintf(keys[i], sizeof keys[i], "%.*s", (int)(eq - sets[i]), sets[i]);
    ov[i] = (hfdea_override){keys[i], eq + 1};
  }
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  hfdea_scenario *s = NULL;
  const int rc = hfdea_scenario_load("history-default.yaml", ov, n, &s, d);
  if (rc != HFDEA_OK) hfdea_diagnostics_print(d, stderr);
  CHECK(rc == HFDEA_OK);
  double dt = NAN;
  if (s) {
    dt = s->output.history_interval;
    const hfdea_protocol *p = &s->protocol;
    *segment = p->type == HFDEA_PROTOCOL_STAIRCASE ? p->dwell
               : p->type == HFDEA_PROTOCOL_RAMP    ? (p->max - p->start) / p->rate
               : p->type == HFDEA_PROTOCOL_SINE    ? 1.0 / p->frequency
                                                   : 0.15; /* the table's duration */
  }
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
  return dt;
}

static void test_defaults(const char *table) {
  static const struct {
    const char *what;
    const char *sets[4];
    int n;
    double want, lo, hi; /* s, and the rows a segment allowed */
  } cases[] = {
      {"staircase, 5 s dwell", {""}, 0, 2e-3, 2500, 6250},
      {"100 s ramp", {"protocol.type=ramp", "protocol.rate=20 V/s", "protocol.max=2 kV"}, 3,
       20e-3, 2500, 6250},
      {"1 Hz sine", {"protocol.type=sine", "protocol.amplitude=1 kV", "protocol.frequency=1 Hz"},
       3, 5e-3, 200, 500},
      {"table", {"protocol.type=table", NULL}, 2, 50e-6, 2500, 6250},
      {"given", {"output.history_interval=7 ms"}, 1, 7e-3, 0, 1e300},
  };
  char table_set[2200];
  snprintf(table_set, sizeof table_set, "protocol.file=%s", table);
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const char *sets[4];
    for (int k = 0; k < cases[i].n; k++) sets[k] = cases[i].sets[k] ? cases[i].sets[k] : table_set;
    double segment = NAN;
    const double dt = resolved(sets, cases[i].n, &segment);
    const double rows = segment / dt;
    printf("%-22s history_interval %g s, %.0f rows a segment\n", cases[i].what, dt, rows);
    CHECK(dt == cases[i].want); /* the decimal itself: validate prints "0.002" */
    CHECK(rows >= cases[i].lo * (1.0 - 1e-9) && rows <= cases[i].hi * (1.0 + 1e-9));
    if (i + 1 < sizeof cases / sizeof cases[0]) CHECK(rows <= MAX_ROWS_PER_SEGMENT);
  }
}

static void test_command(void) {
  spawn_result r;
  char *va[] = {hfdea, "validate", "history-default.yaml", "--set", "protocol.type=ramp", "--set",
                "protocol.rate=20 V/s", NULL};
  CHECK(spawn_run(va, "spawn-validate", &r) == 0);
  CHECK(strstr(r.out, "history_interval: 0.02\n") != NULL);
  spawn_free(&r);
  char *ra[] = {hfdea, "run", "history-default.yaml", "-o", "ramp", "--set",
                "protocol.type=ramp", "--set", "protocol.rate=20 V/s", NULL};
  CHECK(spawn_run(ra, "spawn-ramp", &r) == 0);
  CHECK(strstr(r.err, "warning") == NULL);
  spawn_free(&r);
  char *js = spawn_slurp("ramp/summary.json");
  CHECK(js && strstr(js, "\"history_interval\": 0.02") != NULL);
  free(js);
  hfdea_table t;
  CHECK(hfdea_table_read("ramp/history.csv", &t) == HFDEA_OK);
  FILE *h = fopen("ramp/history.csv", "rb");
  if (h) fseek(h, 0, SEEK_END);
  printf("100 s ramp run: %d history rows, %ld bytes\n", t.n_rows, h ? ftell(h) : -1L);
  if (h) fclose(h);
  CHECK(t.n_rows == (int)(RAMP_SECONDS / 0.02) + 1);
  hfdea_table_free(&t);

  /* a forced 1 us: warned, in one line, before the run starts (which stops
   * here at once: 20 kV is past pull-in) */
  char *wa[] = {hfdea, "run", "history-default.yaml", "-o", "forced", "--set",
                "protocol.type=ramp", "--set", "protocol.start=20 kV", "--set",
                "protocol.max=22 kV", "--set", "protocol.rate=20 V/s", "--set",
                "output.history_interval=1 us", NULL};
  CHECK(spawn_run(wa, "spawn-forced", &r) == 3);
  const char *w = strstr(r.err, "warning: history.csv will take about ");
  const char *e = strstr(r.err, "error: ");
  printf("forced 1 us: %.*s\n", w ? (int)(strchr(w, '\n') - w) : 0, w ? w : "");
  CHECK(w != NULL && (!e || w < e));
  spawn_free(&r);
}

static void test_warning(void) {
  char text[1024] = "";
  /* 1e8 rows of ~300 bytes: far over 100 MB; one line */
  CHECK(hfdea_history_warning(text, sizeof text, 1e-6, RAMP_SECONDS, 2) == 1);
  CHECK(strncmp(text, "history.csv will take about 30 GB", 33) == 0 && !strchr(text, '\n'));
  char none[64] = "";
  CHECK(hfdea_history_warning(none, sizeof none, 20e-3, RAMP_SECONDS, 2) == 0); /* 1.5 MB */
  CHECK(none[0] == '\0');
  /* the threshold: 100 MB is about 3.3e5 rows */
  CHECK(hfdea_history_bytes(RAMP_SECONDS / 3.4e5, RAMP_SECONDS, 0) > HFDEA_HISTORY_WARN_BYTES);
  CHECK(hfdea_history_bytes(RAMP_SECONDS / 3.2e5, RAMP_SECONDS, 0) < HFDEA_HISTORY_WARN_BYTES);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 3) return 2;
  hfdea = argv[1];
  char table[2100];
  snprintf(table, sizeof table, "%s/table-protocol.csv", argv[2]);
  FILE *f = fopen("history-default.yaml", "w");
  CHECK(f && fputs(SCENARIO, f) >= 0 && fclose(f) == 0);
  test_defaults(table);
  test_command();
  test_warning();
  CHECK_DONE();
}
