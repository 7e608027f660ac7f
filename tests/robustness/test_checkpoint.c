/* Checkpoint and resume through the real command.
 *
 * A run with output.checkpoint_interval is killed (SIGKILL) after its first
 * checkpoints, then continued with --resume: history.csv and steady.csv
 * must be byte-identical to those of the same scenario run without
 * interruption, and summary.json too apart from wall-clock seconds.  The
 * same for the axisymmetric model with VTK snapshots (fields/ and
 * fields.pvd identical).  A checkpoint that was corrupted, truncated, of
 * another format version or written for another scenario is refused with
 * exit 2 and a message saying so, leaving the directory untouched. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "robustness/robust.h"
#include "workdir.h"

enum { HISTORY_COLUMNS = 16, STEADY_COLUMNS = 16 };
/* Longest a killed run is given to reach its kill point (s). */
#define KILL_WAIT_SECONDS 300.0

static char *hfdea, *src, *bin;

/* argv for `hfdea run FILE <mode> DIR --quiet [--set ...]`. */
static int args(char **av, const char *scenario, const char *mode, const char *dir,
                const char *const *sets, int n_sets) {
  static char file[ROBUST_PATH];
  return robust_run_args(av, file, hfdea, src, scenario, mode, dir, sets, n_sets);
}

static int run(const char *scenario, const char *mode, const char *dir, const char *const *sets,
               int n_sets, spawn_result *r) {
  char *av[32], scratch[2200];
  args(av, scenario, mode, dir, sets, n_sets);
  snprintf(scratch, sizeof scratch, "%s.spawn", dir);
  return spawn_run(av, scratch, r);
}

/* Start a run and SIGKILL it once its checkpoint exists and history.csv has
 * `rows` lines.  Returns 1 if it was killed while running. */
static int run_killed(const char *scenario, const char *dir, const char *const *sets, int n_sets,
                      long rows) {
  char *av[32], ck[2200], hist[2200];
  args(av, scenario, "-o", dir, sets, n_sets);
  snprintf(ck, sizeof ck, "%s/checkpoint", dir);
  snprintf(hist, sizeof hist, "%s/history.csv", dir);
  /* nothing of an earlier test run may count as this run's progress */
  remove(ck);
  remove(hist);
  const pid_t pid = robust_start(av);
  if (pid < 0) return 0;
  int status;
  for (double waited = 0.0; waited < KILL_WAIT_SECONDS; waited += ROBUST_POLL_SECONDS) {
    if (!robust_running(pid, &status)) return 0;
    if (robust_file_size(ck) > 0 && robust_count_lines(hist) >= rows) break;
    robust_sleep(ROBUST_POLL_SECONDS);
  }
  return robust_kill(pid);
}

static void path_in(char *out, size_t n, const char *dir, const char *file) {
  snprintf(out, n, "%s/%s", dir, file);
}

/* The outputs of two runs agree: tables byte for byte, summary up to timings. */
static int same_outputs(const char *a, const char *b, int n_fields) {
  static const char *const files[] = {"history.csv", "steady.csv"};
  char pa[2200], pb[2200];
  int same = 1;
  for (int i = 0; i < 2; i++) {
    path_in(pa, sizeof pa, a, files[i]);
    path_in(pb, sizeof pb, b, files[i]);
    same &= robust_same_file(pa, pb);
  }
  path_in(pa, sizeof pa, a, "summary.json");
  path_in(pb, sizeof pb, b, "summary.json");
  same &= robust_same_summary(pa, pb);
  if (n_fields > 0) {
    path_in(pa, sizeof pa, a, "fields.pvd");
    path_in(pb, sizeof pb, b, "fields.pvd");
    same &= robust_same_file(pa, pb);
    for (int k = 0; k < n_fields; k++) {
      char name[32];
      snprintf(name, sizeof name, "fields/%04d.vtu", k);
      path_in(pa, sizeof pa, a, name);
      path_in(pb, sizeof pb, b, name);
      same &= robust_same_file(pa, pb);
    }
  }
  return same;
}

/* Kill a run at `rows`, check what it left, resume it, compare with `full`. */
static void kill_and_resume(const char *scenario, const char *tag, const char *full,
                            const char *const *sets, int n_sets, long rows, int n_fields) {
  char dir[2100], hist[2200];
  snprintf(dir, sizeof dir, "%s/%s", bin, tag);
  const int killed = run_killed(scenario, dir, sets, n_sets, rows);
  CHECK(killed);
  path_in(hist, sizeof hist, dir, "history.csv");
  double t0 = 0, t_kill = 0;
  const long left = robust_parse_table(hist, HISTORY_COLUMNS, &t0, &t_kill);
  printf("%s: killed with %ld history rows (t = %.6g s)\n", tag, left, t_kill);
  CHECK(left >= rows - 1);
  spawn_result r;
  CHECK(run(scenario, "--resume", dir, sets, n_sets, &r) == 0);
  if (r.exit_code != 0) fprintf(stderr, "%s", r.err);
  spawn_free(&r);
  const int same = same_outputs(full, dir, n_fields);
  printf("%s: resumed run identical to the uninterrupted one: %s\n", tag, same ? "yes" : "NO");
  CHECK(same);
}

/* Expect --resume on `dir` to be refused with exit 2 and `message`, and the
 * directory's history.csv to be left as it was. */
static void refused(const char *what, const char *dir, const char *const *sets, int n_sets,
                    const char *message) {
  char hist[2200], before[2200];
  path_in(hist, sizeof hist, dir, "history.csv");
  snprintf(before, sizeof before, "%s/history.before", bin);
  CHECK(robust_copy_file(hist, before));
  spawn_result r;
  const int code = run("robust-long.yaml", "--resume", dir, sets, n_sets, &r);
  const char *nl = strchr(r.err, '\n');
  printf("%s: exit %d: %.*s\n", what, code, nl ? (int)(nl - r.err) : 300, r.err);
  CHECK(code == 2);
  CHECK(strstr(r.err, message) != NULL);
  CHECK(robust_same_file(hist, before));
  spawn_free(&r);
}

/* Flip the bits of one byte of a file at `offset` (from the end if < 0). */
static int flip_byte(const char *path, long offset) {
  FILE *f = fopen(path, "r+b");
  if (!f) return 0;
  fseek(f, offset, offset < 0 ? SEEK_END : SEEK_SET);
  const long at = ftell(f);
  const int c = getc(f);
  fseek(f, at, SEEK_SET);
  putc(c ^ 0xff, f);
  return fclose(f) == 0 && c != EOF;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (robust_setup(argc, argv, "checkpoint-work", &hfdea, &src, &bin)) return 2;
  spawn_result r;
  char full[2100], dir[2100], ck[2200], path[2200];
  const char *ci[] = {"output.checkpoint_interval=0.5 s"};

  /* the uninterrupted runs */
  snprintf(full, sizeof full, "%s/long-full", bin);
  CHECK(run("robust-long.yaml", "-o", full, ci, 1, &r) == 0);
  spawn_free(&r);
  path_in(ck, sizeof ck, full, "checkpoint");
  CHECK(robust_file_size(ck) > 0);

  /* killed after the first checkpoints, mid-dwell, and later; resumed */
  kill_and_resume("robust-long.yaml", "long-kill-early", full, ci, 1, 700, 0);
  kill_and_resume("robust-long.yaml", "long-kill-late", full, ci, 1, 3300, 0);

  /* resuming a finished run from its last checkpoint repeats its tail */
  snprintf(dir, sizeof dir, "%s/long-again", bin);
  CHECK(run("robust-long.yaml", "-o", dir, ci, 1, &r) == 0);
  spawn_free(&r);
  CHECK(run("robust-long.yaml", "--resume", dir, ci, 1, &r) == 0);
  spawn_free(&r);
  CHECK(same_outputs(full, dir, 0));

  /* axisymmetric model with a VTK snapshot at every dwell end */
  const char *ci_axi[] = {"output.checkpoint_interval=0.15 s"};
  char axi[2100];
  snprintf(axi, sizeof axi, "%s/axi-full", bin);
  CHECK(run("robust-axi.yaml", "-o", axi, ci_axi, 1, &r) == 0);
  spawn_free(&r);
  CHECK(robust_check_pvd(axi) == 5);
  kill_and_resume("robust-axi.yaml", "axi-kill", axi, ci_axi, 1, 500, 5);

  /* refusals: each on a fresh copy of a killed run's directory */
  snprintf(dir, sizeof dir, "%s/long-kill-early", bin);
  path_in(ck, sizeof ck, dir, "checkpoint");
  snprintf(path, sizeof path, "%s/checkpoint.good", bin);
  CHECK(robust_copy_file(ck, path));

  CHECK(flip_byte(ck, 200));
  refused("corrupted checkpoint", dir, ci, 1, "the checkpoint is corrupted");
  CHECK(robust_copy_file(path, ck));

  CHECK(flip_byte(ck, -3));
  refused("corrupted checksum", dir, ci, 1, "the checkpoint is corrupted");
  CHECK(robust_copy_file(path, ck));

  CHECK(truncate(ck, robust_file_size(ck) / 2) == 0);
  refused("truncated checkpoint", dir, ci, 1, "the checkpoint is corrupted");
  CHECK(robust_copy_file(path, ck));

  CHECK(flip_byte(ck, 8)); /* the format version */
  refused("other format version", dir, ci, 1, "checkpoint format version");
  CHECK(robust_copy_file(path, ck));

  CHECK(flip_byte(ck, 0));
  refused("not a checkpoint", dir, ci, 1, "not an hfdea checkpoint");
  CHECK(robust_copy_file(path, ck));

  const char *other[] = {"output.checkpoint_interval=0.5 s", "material.relative_permittivity=3"};
  refused("another scenario", dir, other, 2, "the checkpoint was written for another scenario");
  CHECK(run("robust-long.yaml", "--resume", dir, other, 2, &r) == 2);
  CHECK(strstr(r.err, "relative_permittivity") != NULL);
  spawn_free(&r);

  /* the refusals left a checkpoint that still resumes to the same result */
  CHECK(run("robust-long.yaml", "--resume", dir, ci, 1, &r) == 0);
  spawn_free(&r);
  CHECK(same_outputs(full, dir, 0));

  /* no checkpoint at all; checkpoints of a static study; -o and --resume */
  snprintf(dir, sizeof dir, "%s/no-checkpoint", bin);
  CHECK(run("robust-long.yaml", "--resume", dir, ci, 1, &r) == 2);
  CHECK(strstr(r.err, "cannot read the checkpoint") != NULL);
  spawn_free(&r);
  /* a static study writes no checkpoints: refused at validation, alone */
  const char *stat[] = {"output.checkpoint_interval=0.5 s", "study=static", "load.mass_damping",
                        "protocol.dwell", "protocol.rise_time", "output.history_interval"};
  snprintf(dir, sizeof dir, "%s/static-checkpoint", bin);
  CHECK(run("robust-long.yaml", "-o", dir, stat, 6, &r) == 2);
  CHECK(strstr(r.err, "--set output.checkpoint_interval: output.checkpoint_interval: not used "
                      "by study static") != NULL);
  CHECK(strstr(r.err, ": 1 error\n") != NULL);
  spawn_free(&r);
  char file[2100];
  snprintf(file, sizeof file, "%s/robust-long.yaml", src);
  char *av[] = {hfdea, "run", file, "--resume", full, "-o", dir, NULL};
  snprintf(path, sizeof path, "%s/both.spawn", bin);
  CHECK(spawn_run(av, path, &r) == 2);
  CHECK(strstr(r.err, "names another") != NULL);
  spawn_free(&r);
  CHECK_DONE();
}
