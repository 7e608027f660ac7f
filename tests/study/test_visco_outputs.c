/* The viscoelastic outputs keep the run directory's contract (issue 20 on
 * top of issue 13's src/output/rundir.h), through the real command:
 *   - a staircase up and down (tests/scenarios/fiber1-hysteresis.yaml) writes
 *     plots/step_response.png and plots/hysteresis.png, a small-signal sweep
 *     (fiber1-loss.yaml) plots/loss.png beside plots/bode.png; each is a
 *     PNG, the manifest lists exactly what is there, and summary.json holds
 *     step_response and hysteresis, or loss_peak, in the writer's indentation;
 *   - the next run into the same directory (a static study) deletes them:
 *     they were the run's own files;
 *   - a plot that cannot be written (its temporary is taken by a directory)
 *     is a warning of the console, counted in summary.json's "warnings",
 *     and the run still exits 0 with its tables and the other plots.
 * usage: test_visco_outputs HFDEA TESTS_SCENARIO_DIR */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "spawn.h"
#include "json_check.h"
#include "rundir_check.h"
#include "workdir.h"

enum { MAX_ARGS = 16 };

static const char *hfdea_, *scenarios_;

/* hfdea run SCENARIO -o DIR --quiet --set output.plots=true [extra...]
 * (extra: NULL-terminated); returns the exit code. */
static int run(const char *scenario, const char *dir, const char *const *extra) {
  char path[2048], scratch[2100];
  snprintf(path, sizeof path, "%s/%s", scenarios_, scenario);
  snprintf(scratch, sizeof scratch, "%s.spawn", dir);
  char *av[MAX_ARGS] = {(char *)hfdea_, "run", path, "-o", (char *)dir, "--quiet", "--set",
                        "output.plots=true"};
  int n = 8;
  for (int i = 0; extra && extra[i] && n < MAX_ARGS - 1; i++) av[n++] = (char *)extra[i];
  av[n] = NULL;
  spawn_result r;
  const int code = spawn_run(av, scratch, &r);
  if (code) fprintf(stderr, "%s", r.err);
  spawn_free(&r);
  return code;
}

/* 1 if dir/rel starts with the PNG signature. */
static int is_png(const char *dir, const char *rel) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  char path[RC_PATH];
  snprintf(path, sizeof path, "%s/%s", dir, rel);
  FILE *f = fopen(path, "rb");
  unsigned char head[8] = {0};
  const size_t n = f ? fread(head, 1, sizeof head, f) : 0;
  if (f) fclose(f);
  return n == sizeof head && !memcmp(head, sig, sizeof sig);
}

/* summary.json of dir, indented as the writer promises (free()). */
static char *summary(const char *dir) {
  char path[RC_PATH], why[256];
  snprintf(path, sizeof path, "%s/summary.json", dir);
  char *text = spawn_slurp(path);
  const int ok = json_indent_ok(text, why, sizeof why);
  if (!ok) fprintf(stderr, "%s: %s\n", path, why);
  CHECK(ok);
  return text;
}

/* The warnings of summary.json but the unsettled-dwell one (steady.csv's
 * settled: a staircase whose branches still creep at the end of its dwells
 * is told so, as these creep and hysteresis examples are meant to). */
static int other_warnings(const char *text) {
  const char *c = strstr(text, "\"warnings\": {\n    \"count\": ");
  if (!c) return -1;
  const int n = atoi(c + strlen("\"warnings\": {\n    \"count\": "));
  return n - (strstr(c, "dwells ended before the response settled") != NULL);
}

/* Run `scenario` into dir: exit 0, every one of `plots` (NULL-terminated,
 * inside plots/) a PNG, the manifest exact, summary.json with every one of
 * `members` (NULL-terminated "\"key\": {") and no warning (but the unsettled
 * dwells). */
static void outputs_listed(const char *scenario, const char *dir, const char *const *plots,
                           const char *const *members) {
  CHECK(run(scenario, dir, NULL) == 0);
  for (int k = 0; plots[k]; k++) {
    char rel[256];
    snprintf(rel, sizeof rel, "plots/%s", plots[k]);
    if (!is_png(dir, rel)) fprintf(stderr, "%s: %s is not a PNG\n", dir, rel);
    CHECK(is_png(dir, rel));
  }
  CHECK(rc_manifest_consistent(dir, NULL, 0));
  char *text = summary(dir);
  for (int k = 0; members[k]; k++) CHECK(strstr(text, members[k]) != NULL);
  CHECK(other_warnings(text) == 0);
  free(text);
  printf("%s: %s ... listed, summary has %s ...\n", dir, plots[0], members[0]);
}

static void hysteresis_run(void) {
  const char *dir = "hysteresis";
  const char *const plots[] = {"step_response.png", "hysteresis.png", NULL};
  const char *const members[] = {"\"step_response\": {", "\"hysteresis\": {",
                                 "\"loop_area_strain_V\": ", NULL};
  outputs_listed("fiber1-hysteresis.yaml", dir, plots, members);
  /* the next run deletes what the manifest lists: the response plots too */
  const char *const stat[] = {"--set", "study=static", "--drop-unused", NULL};
  CHECK(run("fiber1-hysteresis.yaml", dir, stat) == 0);
  CHECK(!rc_exists(dir, "plots/step_response.png") && !rc_exists(dir, "plots/hysteresis.png"));
  CHECK(rc_exists(dir, "plots/strain_voltage.png"));
  CHECK(rc_manifest_consistent(dir, NULL, 0));
  printf("%s: the next (static) run deleted the response plots\n", dir);
}

static void loss_run(void) {
  const char *const plots[] = {"loss.png", "bode.png", NULL};
  const char *const members[] = {"\"loss_peak\": {", "\"loss_tangent\": ", NULL};
  outputs_listed("fiber1-loss.yaml", "loss", plots, members);
}

/* A fresh directory holding only plots/<file>.tmp/keep: the plot cannot be
 * drawn there (run with --force, the directory is not an hfdea run's). */
static void blocked_plot(const char *scenario, const char *dir, const char *file) {
  char path[RC_PATH], rel[256];
  snprintf(path, sizeof path, "rm -rf %s", dir);
  CHECK(system(path) == 0);
  snprintf(rel, sizeof rel, "plots/%s.tmp/keep", file);
  snprintf(path, sizeof path, "mkdir -p %s/plots/%s.tmp", dir, file);
  CHECK(system(path) == 0);
  rc_write(dir, rel, "the user's");
  const char *const force[] = {"--force", NULL};
  CHECK(run(scenario, dir, force) == 0);
  snprintf(rel, sizeof rel, "plots/%s", file);
  CHECK(!rc_exists(dir, rel));
  char *text = summary(dir);
  CHECK(other_warnings(text) == 1 && strstr(text, "a plot could not be drawn"));
  CHECK(strstr(text, file) != NULL);
  free(text);
  printf("%s: a blocked %s is one warning in summary.json, exit 0\n", dir, file);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc != 3) return 2;
  hfdea_ = argv[1];
  scenarios_ = argv[2];
  if (system("rm -rf hysteresis loss") != 0) return 2; /* this test's own directories */
  hysteresis_run();
  loss_run();
  blocked_plot("fiber1-hysteresis.yaml", "blocked-hysteresis", "hysteresis.png");
  CHECK(rc_exists("blocked-hysteresis", "steady.csv") &&
        is_png("blocked-hysteresis", "plots/step_response.png"));
  blocked_plot("fiber1-loss.yaml", "blocked-loss", "loss.png");
  CHECK(rc_exists("blocked-loss", "bode.csv") && is_png("blocked-loss", "plots/bode.png"));
  CHECK_DONE();
}
