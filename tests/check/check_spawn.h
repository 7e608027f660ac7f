/* Shared by the `hfdea check` command tests (test_trend.c, test_units.c):
 * run `hfdea check` on one file of a folder of tests/check and look for text
 * in what it printed.  Header-only (static functions): each test is one
 * program. */
#ifndef HFDEA_TESTS_CHECK_SPAWN_H
#define HFDEA_TESTS_CHECK_SPAWN_H

#include <stdio.h>
#include <string.h>

#include "spawn.h"

/* 1 if `needle` is in `text`; else 0, printed. */
static int has(const char *text, const char *needle) {
  const int ok = strstr(text, needle) != NULL;
  if (!ok) printf("missing: %s\n", needle);
  return ok;
}

/* `command check SRC/FOLDER/NAME --work SCRATCH/FOLDER-runs` into r (freed by
 * the caller with spawn_free); returns its exit code.
 *   command  in  the hfdea executable
 *   src      in  tests/check
 *   scratch  in  a folder the test may write
 *   folder   in  the folder of tests/check holding the file ("trend")
 *   name     in  the scenario file
 *   r        out what the command printed */
static int check_folder_file(const char *command, const char *src, const char *scratch,
                             const char *folder, const char *name, spawn_result *r) {
  char file[4096], work[4096], sp[4096];
  snprintf(file, sizeof file, "%s/%s/%s", src, folder, name);
  snprintf(work, sizeof work, "%s/%s-runs", scratch, folder);
  snprintf(sp, sizeof sp, "%s/spawn-%s", scratch, folder);
  char *argv[] = {(char *)command, "check", file, "--work", work, NULL};
  spawn_run(argv, sp, r);
  printf("---- check %s: exit %d\n%s%s", name, r->exit_code, r->out, r->err);
  return r->exit_code;
}

#endif
