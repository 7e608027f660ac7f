/* The hfdea command line: --help / COMMAND --help teach (usage, options,
 * examples, exit codes), --version, `validate` exit codes and its resolved
 * YAML (which validates again), `--set`, errors for unknown commands and
 * options with a hint, and every example in scenarios/ (the README's table and
 * its walkthrough, scenarios/walkthrough.yaml) validating cleanly.
 *
 * usage: test_cli HFDEA_EXECUTABLE SCENARIOS_DIR */
#define _XOPEN_SOURCE 700

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "spawn.h"
#include "workdir.h"

static const char *hfdea_;


/* Run hfdea with up to 8 arguments (NULL-terminated list). */
static int run(spawn_result *r, const char *a1, const char *a2, const char *a3,
               const char *a4, const char *a5) {
  char *argv[8] = {(char *)hfdea_, (char *)a1, (char *)a2, (char *)a3, (char *)a4, (char *)a5,
                   NULL, NULL};
  return spawn_run(argv, "cli_scratch", r);
}

static void write_text(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

enum { MIN_EXAMPLES = 13 }; /* the README's table: 12 examples and the walkthrough */

/* Every .yaml file in scenarios/ validates with exit 0 and nothing on stderr (a
 * warning there would greet a user following the README); the walkthrough is
 * among them.  dir: in, the scenarios folder. */
static void validate_every_example(const char *dir) {
  DIR *d = opendir(dir);
  CHECKF(d != NULL, "cannot open %s", dir);
  if (!d) return;
  int n = 0, walkthrough = 0;
  struct dirent *e;
  while ((e = readdir(d))) {
    size_t l = strlen(e->d_name);
    if (l <= 5 || strcmp(e->d_name + l - 5, ".yaml")) continue;
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    spawn_result r;
    run(&r, "validate", path, NULL, NULL, NULL);
    CHECKF(r.exit_code == 0 && r.err[0] == '\0', "validate %s: exit %d\n%s", e->d_name,
          r.exit_code, r.err);
    spawn_free(&r);
    n++;
    walkthrough += !strcmp(e->d_name, "walkthrough.yaml");
  }
  closedir(d);
  CHECKF(n >= MIN_EXAMPLES && walkthrough == 1, "%d examples validated (expected at least %d, "
        "walkthrough.yaml among them: %d)", n, MIN_EXAMPLES, walkthrough);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc != 3) return 2;
  hfdea_ = argv[1];
  char good[4096], good2[4096];
  snprintf(good, sizeof good, "%s/fiber1-staircase.yaml", argv[2]);
  snprintf(good2, sizeof good2, "%s/fiber2-staircase.yaml", argv[2]);
  spawn_result r;

  run(&r, "--help", NULL, NULL, NULL, NULL);
  CHECKF(r.exit_code == 0, "--help exit %d", r.exit_code);
  CHECKF(strstr(r.out, "Usage:") && strstr(r.out, "hfdea run FILE") &&
            strstr(r.out, "hfdea validate FILE") && strstr(r.out, "Exit codes:") &&
            strstr(r.out, "Examples:") && strstr(r.out, "--version"),
        "--help text:\n%s", r.out);
  CHECKF(strstr(r.out, "hfdea check FILE|DIR") && strstr(r.out, "hfdea fit DATA.csv"),
        "check and fit are listed");
  for (int code = 0; code <= 4; code++) {
    char line[16];
    snprintf(line, sizeof line, "  %d  ", code);
    CHECKF(strstr(r.out, line) != NULL, "--help lacks exit code %d", code);
  }
  spawn_free(&r);

  static const char *const cmds[] = {"run", "validate"};
  for (int i = 0; i < 2; i++) {
    run(&r, cmds[i], "--help", NULL, NULL, NULL);
    CHECKF(r.exit_code == 0 && strstr(r.out, "Usage:") && strstr(r.out, "Options:") &&
              strstr(r.out, "Examples:") && strstr(r.out, "Exit codes:") &&
              strstr(r.out, "--set KEY=VALUE"),
          "%s --help (exit %d):\n%s", cmds[i], r.exit_code, r.out);
    spawn_free(&r);
  }
  run(&r, "run", "--help", NULL, NULL, NULL);
  CHECKF(strstr(r.out, "-o, --output DIR") && strstr(r.out, "--quiet"), "run options");
  spawn_free(&r);

  run(&r, "--version", NULL, NULL, NULL, NULL);
  CHECKF(r.exit_code == 0 && !strncmp(r.out, "hfdea ", 6) &&
            strstr(r.out, HFDEA_EXPECTED_VERSION), "--version: '%s'", r.out);
  spawn_free(&r);

  /* validate: valid file -> 0 and the resolved YAML, which validates again */
  run(&r, "validate", good, NULL, NULL, NULL);
  CHECKF(r.exit_code == 0, "validate good: exit %d\n%s", r.exit_code, r.err);
  CHECKF(strstr(r.out, "hfdea: 1") && strstr(r.out, "inner_radius: 0.000142\n") &&
            strstr(r.out, "bulk_modulus: 163600000") && strstr(r.out, "C10: 64500"),
        "resolved YAML:\n%s", r.out);
  CHECKF(r.err[0] == '\0', "validate good printed to stderr: %s", r.err);
  write_text("cli_resolved.yaml", r.out);
  spawn_free(&r);
  run(&r, "validate", "cli_resolved.yaml", NULL, NULL, NULL);
  CHECKF(r.exit_code == 0, "resolved YAML does not validate: %s", r.err);
  spawn_free(&r);

  /* two valid files */
  run(&r, "validate", good, good2, NULL, NULL);
  CHECKF(r.exit_code == 0 && strstr(r.out, "name: \"fiber1-staircase\"") &&
            strstr(r.out, "name: \"fiber2-staircase\"") && strstr(r.out, "\n---\n"),
        "two files: exit %d", r.exit_code);
  spawn_free(&r);

  /* an invalid file among valid ones -> 2, all its errors on stderr, the valid one printed */
  write_text("cli_bad.yaml",
             "hfdea: 1\nname: b\ngeometry: {inner_radius: 300 um, outer_radius: 235 um, "
             "length: 2 kg}\nmaterial: {hyperelastic: {model: neo-hookean, mu: 1e5}, "
             "relative_permittivity: 3}\nload: {hanging_mass: 1 g}\n");
  run(&r, "validate", "cli_bad.yaml", good, NULL, NULL);
  CHECKF(r.exit_code == 2, "validate bad: exit %d", r.exit_code);
  CHECKF(strstr(r.err, "cli_bad.yaml:3:") && strstr(r.err, "geometry.length") &&
            strstr(r.err, "geometry.inner_radius: must be smaller than outer_radius"),
        "validate bad stderr:\n%s", r.err);
  CHECKF(strstr(r.out, "fiber1-staircase") != NULL, "the valid file is still printed");
  spawn_free(&r);

  /* --set */
  run(&r, "validate", good, "--set", "geometry.inner_radius=150 um", NULL);
  CHECKF(r.exit_code == 0 && strstr(r.out, "inner_radius: 0.00015\n"),
        "--set good: exit %d\n%s", r.exit_code, r.err);
  spawn_free(&r);
  run(&r, "validate", good, "--set", "geometry.inner_radus=150 um", NULL);
  CHECKF(r.exit_code == 2 && strstr(r.err, "--set geometry.inner_radus:") &&
            strstr(r.err, "did you mean 'geometry.inner_radius'"), "--set bad key:\n%s", r.err);
  spawn_free(&r);
  run(&r, "validate", good, "--set", "material.relative_permittivity=0.3", NULL);
  CHECKF(r.exit_code == 2 && strstr(r.err, "--set material.relative_permittivity: "),
        "--set bad value:\n%s", r.err);
  spawn_free(&r);
  run(&r, "validate", good, "--set", "novalue", NULL);
  CHECKF(r.exit_code == 2 && strstr(r.err, "KEY=VALUE"), "--set without '='");
  spawn_free(&r);

  /* a missing file, no file */
  run(&r, "validate", "no-such-file.yaml", NULL, NULL, NULL);
  CHECKF(r.exit_code == 2 && strstr(r.err, "no-such-file.yaml"), "missing file: %d", r.exit_code);
  spawn_free(&r);
  run(&r, "validate", NULL, NULL, NULL, NULL);
  CHECKF(r.exit_code == 2, "validate without files: %d", r.exit_code);
  spawn_free(&r);

  /* unknown commands and options */
  run(&r, "rn", good, NULL, NULL, NULL);
  CHECKF(r.exit_code == 2 && strstr(r.err, "did you mean 'run'"), "unknown command:\n%s", r.err);
  spawn_free(&r);
  run(&r, "validte", good, NULL, NULL, NULL);
  CHECKF(r.exit_code == 2 && strstr(r.err, "did you mean 'validate'"), "unknown command 2");
  spawn_free(&r);
  run(&r, "run", good, "--qiet", NULL, NULL);
  CHECKF(r.exit_code == 2 && strstr(r.err, "did you mean '--quiet'"), "unknown option:\n%s",
        r.err);
  spawn_free(&r);
  run(&r, "--hlep", NULL, NULL, NULL, NULL);
  CHECKF(r.exit_code == 2 && strstr(r.err, "did you mean '--help'"), "unknown top option");
  spawn_free(&r);
  run(&r, NULL, NULL, NULL, NULL, NULL);
  CHECKF(r.exit_code == 2, "no arguments: %d", r.exit_code);
  spawn_free(&r);
  run(&r, "run", NULL, NULL, NULL, NULL);
  CHECKF(r.exit_code == 2, "run without a file: %d", r.exit_code);
  spawn_free(&r);
  run(&r, "run", good, "-o", NULL, NULL);
  CHECKF(r.exit_code == 2, "-o without a directory: %d", r.exit_code);
  spawn_free(&r);

  /* run with a bad --set writes nothing */
  run(&r, "run", good, "-o", "cli_out_bad", "--set=protocol.max=2.1 kV");
  struct stat st;
  CHECKF(r.exit_code == 2 && strstr(r.err, "--set protocol.max: protocol.max:") &&
            stat("cli_out_bad", &st) != 0, "run with a bad --set: exit %d\n%s", r.exit_code,
        r.err);
  spawn_free(&r);

  validate_every_example(argv[2]);

  remove("cli_resolved.yaml");
  remove("cli_bad.yaml");
  CHECK_DONE();
}
