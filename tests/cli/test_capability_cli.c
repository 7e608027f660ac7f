/* Issue 13 through the real command: a setting the model cannot honour is
 * refused before anything is written, never answered with another model's
 * result.
 *   - the reproducer (fiber1-measured.yaml, --set model=analytic with a
 *     partial electrode and a clamped top) exits 2, names --set KEY: for both
 *     settings and the model that represents them, and creates no output;
 *   - long-fiber with clamped ends likewise;
 *   - with --unset of what analytic does not use, the same file runs the
 *     analytic tube and gives its exact 2 kV strain (0.0143345, the value
 *     tests/scenarios/fiber1-analytic.yaml pins);
 *   - `hfdea keys` prints the reference, refuses an unknown format;
 *   - validate --unset prints the resolved scenario without the key;
 *   - --drop-unused unsets exactly what the model does not use, names each
 *     key on stderr, and the run gives the same analytic strain.
 *
 * usage: test_capability_cli HFDEA_EXECUTABLE SCENARIOS_DIR */
#define _XOPEN_SOURCE 700

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "spawn.h"
#include "output/output.h"
#include "workdir.h"

#define ANALYTIC_STRAIN_2KV 0.01433452 /* 1: fiber I, analytic, 0.6 g (fiber1-analytic.yaml) */
#define STRAIN_REL_TOL 1e-6

static int exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0;
}

static int contains(const char *text, const char *what) {
  const int ok = text && strstr(text, what) != NULL;
  if (!ok) fprintf(stderr, "missing: %s\n", what);
  return ok;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc != 3) return 2;
  char *hfdea = argv[1], file[4096];
  snprintf(file, sizeof file, "%s/fiber1-measured.yaml", argv[2]);
  spawn_result r;

  /* the reproducer: exit 2, both settings named with the model that has them */
  char *repro[] = {hfdea, "run", file, "-o", "out-repro", "--quiet",
                   "--set", "model=analytic",
                   "--set", "electrodes.outer_coverage=[0.4,0.6]",
                   "--set", "ends.top=clamped", NULL};
  spawn_run(repro, "spawn-repro", &r);
  printf("reproducer: exit %d\n%s", r.exit_code, r.err);
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "--set electrodes.outer_coverage: electrodes.outer_coverage: not used by "
                        "model analytic (found [0.4, 0.6]; expected model axisymmetric"));
  CHECK(contains(r.err, "--set ends.top: ends.top: not used by model analytic (found clamped; "
                        "expected model axisymmetric"));
  /* what else analytic cannot use is named too, at its line in the file */
  CHECK(contains(r.err, "fiber1-measured.yaml:18:17: material.bulk_modulus: not used by model "
                        "analytic"));
  CHECK(contains(r.err, "fiber1-measured.yaml:26:1: mesh: this block is not used by model "
                        "analytic"));
  CHECK(!exists("out-repro"));
  spawn_free(&r);

  /* long-fiber used to treat clamped ends as sliding */
  char *lf[] = {hfdea, "run", file, "-o", "out-lf", "--quiet", "--set", "model=long-fiber",
                "--set", "ends.bottom=clamped", "--unset", "mesh.axial_elements", NULL};
  spawn_run(lf, "spawn-lf", &r);
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "--set ends.bottom: ends.bottom: not used by model long-fiber"));
  CHECK(contains(r.err, ": 1 error"));
  CHECK(!exists("out-lf"));
  spawn_free(&r);

  /* --unset what analytic does not use: the analytic tube's exact answer */
  char *ok[] = {hfdea, "run", file, "-o", "out-analytic", "--quiet", "--set", "model=analytic",
                "--unset", "mesh", "--unset", "material.bulk_modulus", "--set",
                "output.plots=false", NULL};
  spawn_run(ok, "spawn-analytic", &r);
  CHECK(r.exit_code == 0);
  if (r.exit_code) fprintf(stderr, "%s", r.err);
  spawn_free(&r);
  hfdea_table t = {0};
  double strain = NAN;
  if (hfdea_table_read("out-analytic/steady.csv", &t) == 0) {
    const int cv = hfdea_table_column(&t, "voltage_V"), ca = hfdea_table_column(&t, "axial_strain");
    for (int i = 0; cv >= 0 && ca >= 0 && i < t.n_rows; i++)
      if (t.data[i * t.n_columns + cv] == 2000.0) strain = t.data[i * t.n_columns + ca];
  }
  hfdea_table_free(&t);
  printf("analytic axial strain at 2 kV: %.9g (expected %.9g)\n", strain, ANALYTIC_STRAIN_2KV);
  CHECK(fabs(strain / ANALYTIC_STRAIN_2KV - 1.0) < STRAIN_REL_TOL);

  /* --drop-unused: the same run in one step, every removed key named */
  char *drop[] = {hfdea, "run", file, "-o", "out-drop", "--quiet", "--set", "model=analytic",
                  "--drop-unused", "--set", "output.plots=false", NULL};
  spawn_run(drop, "spawn-drop", &r);
  CHECK(r.exit_code == 0);
  CHECK(contains(r.err, "--drop-unused removes mesh (a block not used by model analytic)"));
  CHECK(contains(r.err, "--drop-unused removes material.bulk_modulus (not used by model "
                        "analytic)"));
  CHECK(!strstr(r.err, "removes geometry") && !strstr(r.err, "removes protocol"));
  spawn_free(&r);
  double dropped = NAN;
  if (hfdea_table_read("out-drop/steady.csv", &t) == 0) {
    const int cv = hfdea_table_column(&t, "voltage_V"), ca = hfdea_table_column(&t, "axial_strain");
    for (int i = 0; cv >= 0 && ca >= 0 && i < t.n_rows; i++)
      if (t.data[i * t.n_columns + cv] == 2000.0) dropped = t.data[i * t.n_columns + ca];
  }
  hfdea_table_free(&t);
  CHECK(dropped == strain);
  /* nothing to drop: the file is used as written */
  char *none[] = {hfdea, "validate", file, "--drop-unused", NULL};
  spawn_run(none, "spawn-drop-none", &r);
  CHECK(r.exit_code == 0 && !strstr(r.err, "--drop-unused removes") && strstr(r.out, "mesh:"));
  spawn_free(&r);

  /* validate --unset: the key is gone from the resolved scenario */
  char *val[] = {hfdea, "validate", file, "--unset", "compare", NULL};
  spawn_run(val, "spawn-validate", &r);
  CHECK(r.exit_code == 0 && !strstr(r.out, "compare:") && strstr(r.out, "mesh:"));
  spawn_free(&r);
  char *bad_unset[] = {hfdea, "validate", file, "--unset", "mesh.axial_element", NULL};
  spawn_run(bad_unset, "spawn-bad-unset", &r);
  CHECK(r.exit_code == 2 && contains(r.err, "--unset mesh.axial_element: mesh.axial_element: "
                                            "unknown key; did you mean 'mesh.axial_elements'?"));
  spawn_free(&r);

  /* hfdea keys: the reference, Markdown */
  char *keys[] = {hfdea, "keys", "--format", "md", NULL};
  spawn_run(keys, "spawn-keys", &r);
  CHECK(r.exit_code == 0 && contains(r.out, "# Scenario reference") &&
        contains(r.out, "| `electrodes.outer_coverage` |") && contains(r.out, "## Units"));
  spawn_free(&r);
  char *keys_bad[] = {hfdea, "keys", "--format", "html", NULL};
  spawn_run(keys_bad, "spawn-keys-bad", &r);
  CHECK(r.exit_code == 2 && contains(r.err, "expected --format md"));
  spawn_free(&r);
  return check_failures_ ? 1 : 0;
}
