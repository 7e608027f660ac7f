/* `hfdea check` through the command: expectations that hold pass (exit 0),
 * one that is off fails (exit 1) with a FAIL line naming file:line, an unknown
 * column or summary key is an ERROR that lists the valid names, an invalid
 * file or a missing path is bad input (exit 2), a run that stops on pull-in
 * fails on its own while the outputs it wrote are still checked, directories
 * expand to their sorted *.yaml files, scenarios without expect: are skipped,
 * the closing "N passed, N failed" line counts right, and run directories are
 * removed unless --keep.
 * argv: the command (hfdea, or the stand-in driver), this folder, a scratch folder. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "spawn.h"
#include "output/output.h"
#include "workdir.h"

static char *command_;
static const char *src_;
static const char *scratch_;

/* Run `command check ARGS...` (NULL-terminated, at most 8). */
static int run(spawn_result *r, const char *a0, const char *a1, const char *a2,
               const char *a3, const char *a4) {
  char *argv[8] = {command_, "check", (char *)a0, (char *)a1, (char *)a2, (char *)a3,
                   (char *)a4, NULL};
  char scratch[4096];
  snprintf(scratch, sizeof scratch, "%s/spawn", scratch_);
  spawn_run(argv, scratch, r);
  printf("---- check %s %s %s %s %s: exit %d\n%s%s", a0 ? a0 : "", a1 ? a1 : "", a2 ? a2 : "",
         a3 ? a3 : "", a4 ? a4 : "", r->exit_code, r->out, r->err);
  return r->exit_code;
}

/* 1 if the last line of `text` is exactly `want`. */
static int last_line_is(const char *text, const char *want) {
  size_t n = strlen(text);
  if (n == 0 || text[n - 1] != '\n') return 0;
  size_t start = n - 1;
  while (start > 0 && text[start - 1] != '\n') start--;
  return strlen(want) == n - 1 - start && strncmp(text + start, want, n - 1 - start) == 0;
}

/* Number of lines of `text` starting with `prefix`. */
static int count_lines(const char *text, const char *prefix) {
  int n = 0;
  for (const char *p = text; p && *p; p = strchr(p, '\n'), p = p ? p + 1 : NULL)
    if (!strncmp(p, prefix, strlen(prefix))) n++;
  return n;
}

/* The line of `text` that contains `needle`, as a new string ("" if none). */
static const char *line_with(const char *text, const char *needle, char *buf, size_t size) {
  const char *p = strstr(text, needle);
  buf[0] = '\0';
  if (!p) return buf;
  while (p > text && p[-1] != '\n') p--;
  const char *e = strchr(p, '\n');
  size_t len = e ? (size_t)(e - p) : strlen(p);
  if (len >= size) len = size - 1;
  memcpy(buf, p, len);
  buf[len] = '\0';
  return buf;
}

static int dir_entries(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return -1;
  int n = 0;
  const struct dirent *e;
  while ((e = readdir(d)) != NULL)
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) n++;
  closedir(d);
  return n;
}

static int exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 4) return 2;
  command_ = argv[1];
  src_ = argv[2];
  scratch_ = argv[3];
  char pass_dir[4096], off[4096], unknown[4096], bad[4096], stopped[4096], missing[4096];
  char empty[4096], work[4096], work2[4096], line[4096], pass_file[4096];
  snprintf(pass_dir, sizeof pass_dir, "%s/pass", src_);
  snprintf(pass_file, sizeof pass_file, "%s/pass/fiber-analytic.yaml", src_);
  snprintf(off, sizeof off, "%s/cases/off.yaml", src_);
  snprintf(unknown, sizeof unknown, "%s/cases/unknown.yaml", src_);
  snprintf(bad, sizeof bad, "%s/cases/bad-prefix.yaml", src_);
  snprintf(stopped, sizeof stopped, "%s/cases/stopped.yaml", src_);
  snprintf(missing, sizeof missing, "%s/cases/no-such-file.yaml", src_);
  snprintf(empty, sizeof empty, "%s/empty-dir", scratch_);
  snprintf(work, sizeof work, "%s/work-keep", scratch_);
  snprintf(work2, sizeof work2, "%s/work-clean", scratch_);
  CHECK(hfdea_output_mkdir(empty) == 0);
  spawn_result r;

  /* a directory: sorted *.yaml files; every expectation holds; no expect: is skipped */
  CHECK(run(&r, pass_dir, NULL, NULL, NULL, NULL) == 0);
  CHECK(count_lines(r.out, "PASS ") == 3);
  CHECK(count_lines(r.out, "FAIL ") == 0 && count_lines(r.out, "ERROR ") == 0);
  CHECK(count_lines(r.out, "SKIP ") == 1 && strstr(r.out, "no-expect.yaml: no expect:"));
  CHECK(count_lines(r.out, "RUN  ") == 1);
  {
    const char *a = strstr(r.out, "fiber-analytic.yaml"), *b = strstr(r.out, "no-expect.yaml");
    CHECK(a && b && a < b); /* sorted by name */
  }
  CHECK(strstr(r.out, "fiber-analytic.yaml:16 steady.axial_strain at 2000 V = 0.014334523 "
                      "(expected 0.01433452 ± 0.001%)") != NULL);
  CHECK(strstr(r.out, "fiber-analytic.yaml:17 summary.prestretch = 1.1250992 (expected "
                      "1.1250992 ± 0.0001% (default))") != NULL);
  CHECK(strstr(r.out, "fiber-analytic.yaml:18 summary.reference.length_m = ") != NULL);
  /* a quantity with a unit: every number with it, the tolerance too (SI bare before) */
  line_with(r.out, "fiber-analytic.yaml:18", line, sizeof line);
  CHECKF(strstr(line, " m (expected 0.02250198 m ± 1e-06 m)") != NULL, "%s", line);
  CHECK(last_line_is(r.out, "3 passed, 0 failed"));
  spawn_free(&r);

  /* one off, one holding */
  CHECK(run(&r, off, NULL, NULL, NULL, NULL) == 1);
  line_with(r.out, "FAIL ", line, sizeof line);
  CHECK(strstr(line, "off.yaml:17 steady.axial_strain at 2000 V = 0.014334523 (expected 0.015 "
                     "± 2%; off by 0.000665)") != NULL);
  CHECK(strstr(r.out, "PASS ") && strstr(line_with(r.out, "PASS ", line, sizeof line),
                                         "off.yaml:16 steady.axial_strain at 1000 V"));
  CHECK(last_line_is(r.out, "1 passed, 1 failed"));
  spawn_free(&r);

  /* unknown names and missing data are ERRORs naming file:line and the valid names */
  CHECK(run(&r, unknown, NULL, NULL, NULL, NULL) == 1);
  CHECK(count_lines(r.out, "ERROR ") == 4 && count_lines(r.out, "PASS ") == 1);
  line_with(r.out, "axial_stain", line, sizeof line);
  CHECK(strstr(line, "ERROR ") == line && strstr(line, "unknown.yaml:16: steady.axial_stain: "
        "unknown column 'axial_stain' in steady.csv (expected one of: voltage_V, axial_strain, "
        "inner_radial_strain") != NULL);
  line_with(r.out, "lenght_m", line, sizeof line);
  CHECK(strstr(line, "unknown.yaml:17: summary.reference.lenght_m: summary.json: unknown key "
                     "'lenght_m' at 'reference' (expected one of: length_m, inner_radius_m") !=
        NULL);
  line_with(r.out, "unknown.yaml:18", line, sizeof line);
  CHECK(strstr(line, "the run wrote no history.csv (its outputs: ") != NULL);
  line_with(r.out, "unknown.yaml:19", line, sizeof line);
  CHECK(strstr(line, "no row at 2100 V in steady.csv (5 rows from 0 V to 2000 V; nearest "
                     "2000 V)") != NULL);
  CHECK(last_line_is(r.out, "1 passed, 4 failed"));
  spawn_free(&r);

  /* an invalid file is bad input, with the loader's diagnostics */
  CHECK(run(&r, bad, NULL, NULL, NULL, NULL) == 2);
  CHECK(strstr(r.out, "ERROR ") && strstr(r.out, "bad-prefix.yaml: invalid scenario (1 error)"));
  CHECK(strstr(r.out, "not a quantity") != NULL);
  CHECK(last_line_is(r.out, "0 passed, 1 failed"));
  spawn_free(&r);

  /* pull-in without summary.exit_status: the stop fails; the written levels are checked */
  CHECK(run(&r, stopped, NULL, NULL, NULL, NULL) == 1);
  line_with(r.out, "FAIL ", line, sizeof line);
  CHECK(strstr(line, "stopped.yaml: the run stopped (exit 3): electromechanical instability") !=
        NULL);
  CHECK(strstr(r.out, "PASS ") && strstr(line_with(r.out, "PASS ", line, sizeof line),
                                         "stopped.yaml:19 steady.axial_strain at 5000 V"));
  CHECK(last_line_is(r.out, "1 passed, 1 failed"));
  spawn_free(&r);

  /* several paths; a missing one is bad input but the others are still checked */
  CHECK(run(&r, missing, pass_dir, off, NULL, NULL) == 2);
  CHECK(strstr(r.out, "no-such-file.yaml: cannot read") != NULL);
  CHECK(last_line_is(r.out, "4 passed, 2 failed"));
  spawn_free(&r);
  CHECK(run(&r, pass_dir, off, NULL, NULL, NULL) == 1);
  CHECK(last_line_is(r.out, "4 passed, 1 failed"));
  spawn_free(&r);

  /* no scenario found, no argument, a bad option, --help */
  CHECK(run(&r, empty, NULL, NULL, NULL, NULL) == 2);
  CHECK(strstr(r.out, "no scenario files") != NULL && last_line_is(r.out, "0 passed, 1 failed"));
  spawn_free(&r);
  CHECK(run(&r, NULL, NULL, NULL, NULL, NULL) == 2);
  CHECK(strstr(r.err, "no scenario file") != NULL);
  spawn_free(&r);
  CHECK(run(&r, "--kep", pass_dir, NULL, NULL, NULL) == 2);
  CHECK(strstr(r.err, "unknown option '--kep'; did you mean '--keep'?") != NULL);
  spawn_free(&r);
  CHECK(run(&r, "--work", NULL, NULL, NULL, NULL) == 2);
  spawn_free(&r);
  CHECK(run(&r, "--help", NULL, NULL, NULL, NULL) == 0);
  CHECK(strstr(r.out, "Usage:") && strstr(r.out, "hfdea check FILE|DIR..."));
  spawn_free(&r);

  /* --keep --work: the run directory stays (without plots); otherwise it is removed */
  CHECK(run(&r, "--keep", "--work", work, pass_file, NULL) == 0);
  {
    line_with(r.out, "RUN  ", line, sizeof line);
    const char *arrow = strstr(line, " -> ");
    CHECK(arrow != NULL);
    if (arrow) {
      char kept[4096], path[4200];
      snprintf(kept, sizeof kept, "%s", arrow + 4);
      CHECK(strncmp(kept, work, strlen(work)) == 0 && strstr(kept, "hfdea-check-check-pass-"));
      snprintf(path, sizeof path, "%s/steady.csv", kept);
      CHECK(exists(path));
      snprintf(path, sizeof path, "%s/summary.json", kept);
      CHECK(exists(path));
      snprintf(path, sizeof path, "%s/plots", kept);
      CHECK(!exists(path)); /* plots are off unless --plots */
    }
  }
  spawn_free(&r);
  CHECK(run(&r, "--work", work2, pass_file, NULL, NULL) == 0);
  CHECK(dir_entries(work2) == 0);
  spawn_free(&r);
  CHECK_DONE();
}
