/* Determinism: the same scenario run twice gives byte-identical outputs --
 * history.csv, steady.csv, fields/NNNN.vtu, fields.pvd, the plots -- and the
 * same summary.json except for wall-clock seconds, the same manifest
 * (.hfdea-manifest) except for its times.  For a transient with VTK
 * snapshots and plots (axisymmetric), a transient with checkpoints
 * (long-fiber) and a static study. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "robustness/robust.h"
#include "workdir.h"

static char *hfdea, *src, *bin;

static int run(const char *scenario, const char *dir, const char *const *sets, int n_sets) {
  char file[ROBUST_PATH], scratch[2200], *av[ROBUST_MAX_ARGS];
  snprintf(scratch, sizeof scratch, "%s.spawn", dir);
  robust_run_args(av, file, hfdea, src, scenario, "-o", dir, sets, n_sets);
  spawn_result r;
  const int code = spawn_run(av, scratch, &r);
  if (code) fprintf(stderr, "%s", r.err);
  spawn_free(&r);
  return code;
}

/* Compare every regular file of sub-directory `sub` ("" for the top) of
 * two output directories; returns the number compared, -1 on a difference. */
static int same_dir(const char *a, const char *b, const char *sub) {
  char da[2200], db[2200];
  snprintf(da, sizeof da, "%s/%s", a, sub);
  snprintf(db, sizeof db, "%s/%s", b, sub);
  DIR *d = opendir(da);
  if (!d) return 0;
  int n = 0, same = 1;
  for (struct dirent *e; (e = readdir(d));) {
    char pa[2500], pb[2500];
    snprintf(pa, sizeof pa, "%s/%s", da, e->d_name);
    snprintf(pb, sizeof pb, "%s/%s", db, e->d_name);
    struct stat st;
    if (stat(pa, &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (!strcmp(e->d_name, "summary.json")) same &= robust_same_summary(pa, pb);
    else if (!strcmp(e->d_name, ".hfdea-manifest")) same &= robust_same_manifest(pa, pb);
    else same &= robust_same_file(pa, pb);
    n++;
  }
  closedir(d);
  return same ? n : -1;
}

static void twice(const char *tag, const char *scenario, const char *const *sets, int n_sets,
                  int want_files) {
  char a[2100], b[2100];
  snprintf(a, sizeof a, "%s/%s-1", bin, tag);
  snprintf(b, sizeof b, "%s/%s-2", bin, tag);
  CHECK(run(scenario, a, sets, n_sets) == 0);
  CHECK(run(scenario, b, sets, n_sets) == 0);
  const int top = same_dir(a, b, ""), fields = same_dir(a, b, "fields"),
            plots = same_dir(a, b, "plots");
  printf("%s: identical files: %d top-level, %d fields, %d plots\n", tag, top, fields, plots);
  CHECK(top >= 0 && fields >= 0 && plots >= 0);
  CHECK(top + fields + plots == want_files);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (robust_setup(argc, argv, "determinism-work", &hfdea, &src, &bin)) return 2;
  /* manifest, history, steady, summary, fields.pvd; 5 snapshots; 3 plots + section +
   * step response */
  const char *axi[] = {"output.plots=true"};
  twice("axi", "robust-axi.yaml", axi, 1, 5 + 5 + 5);
  /* manifest, history, steady, summary, checkpoint */
  const char *ck[] = {"output.checkpoint_interval=0.7 s"};
  twice("long-checkpoints", "robust-long.yaml", ck, 1, 5);
  /* manifest, steady, summary; the static study does not use the dynamics'
   * keys: removed */
  const char *st[] = {"study=static", "load.mass_damping", "protocol.dwell",
                      "protocol.rise_time", "output.history_interval"};
  twice("static", "robust-long.yaml", st, 5, 3);
  CHECK_DONE();
}
