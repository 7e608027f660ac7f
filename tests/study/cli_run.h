/* Test helper of the calibrate and optimize tests: write a file, run the
 * hfdea command on a scenario, read a number of a run's summary.json. */
#ifndef HFDEA_TESTS_STUDY_CLI_RUN_H
#define HFDEA_TESTS_STUDY_CLI_RUN_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "check/check.h"
#include "spawn.h"
#include "hfdea/status.h"

static inline void cli_write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (f) fputs(text, f), fclose(f);
}

/* `hfdea validate FILE`, or `hfdea run FILE -o DIR --quiet [--jobs N]`
 * (jobs > 0): the exit code; r holds what it printed (spawn_free). */
static inline int cli_run_jobs(const char *hfdea, const char *cmd, const char *file,
                               const char *dir, int jobs, spawn_result *r) {
  char n[16];
  snprintf(n, sizeof n, "%d", jobs);
  char *av[] = {(char *)hfdea, (char *)cmd, (char *)file, "-o", (char *)dir, "--quiet",
                "--jobs", n, NULL};
  if (!strcmp(cmd, "validate")) av[3] = NULL;
  if (jobs <= 0) av[6] = NULL;
  char scratch[512];
  snprintf(scratch, sizeof scratch, "spawn-%s-%s-%s", cmd, file, dir[0] ? dir : "v");
  for (char *p = scratch; *p; p++)
    if (*p == '/') *p = '-';
  return spawn_run(av, scratch, r);
}

static inline int cli_run(const char *hfdea, const char *cmd, const char *file, const char *dir,
                          spawn_result *r) {
  return cli_run_jobs(hfdea, cmd, file, dir, 0, r);
}

/* 1 if the two files have the same bytes. */
static inline int cli_same_file(const char *a, const char *b) {
  char *x = spawn_slurp(a), *y = spawn_slurp(b);
  const int same = x && y && !strcmp(x, y);
  free(x), free(y);
  return same;
}

/* A number of DIR/summary.json by dotted path (NaN when absent). */
static inline double cli_summary_number(const char *dir, const char *path) {
  char file[512], why[512];
  snprintf(file, sizeof file, "%s/summary.json", dir);
  char *json = spawn_slurp(file);
  double v = NAN;
  if (!json || hfdea_check_json_number(json, path, &v, why, sizeof why) != HFDEA_OK) v = NAN;
  free(json);
  return v;
}

#endif /* HFDEA_TESTS_STUDY_CLI_RUN_H */
