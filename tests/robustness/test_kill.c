/* Kill safety: a transient run killed with SIGKILL at any moment leaves a
 * history.csv that parses completely (a header, whole rows of finite
 * numbers, time strictly increasing, nothing after the last newline), a
 * fields.pvd that is a complete collection of complete .vtu files, and a
 * manifest (.hfdea-manifest) that lists every file it wrote (so the next
 * run can clean them up; tests/rundir_check.h says what a killed run may
 * leave besides); after a resume the manifest lists exactly what is there.  The
 * axisymmetric run is killed mid-dwell at several points, and a long-fiber
 * run with checkpoints is killed while its checkpoint is being rewritten
 * often; its checkpoint must still be whole (it resumes).  No row of a
 * table crosses a 4096-byte boundary of the file (the kernel may cut a write
 * there when the process is killed), and the padding that keeps them off the
 * boundaries costs less than PADDING_MAX of the history's bytes. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "robustness/robust.h"
#include "rundir_check.h"
#include "workdir.h"

enum { HISTORY_COLUMNS = 16 };
#define PYTHON3 "/usr/bin/python3" /* optional: the XML check of fields.pvd */
#define KILL_WAIT_SECONDS 300.0
/* Half a row per 4 KiB block on average is ~3.5 % (14 % with the padding
 * for the longest possible row after every row that this replaced). */
#define PADDING_MAX 0.05
/* robust-axi.yaml's dwells: 0.2 s each, 1 ms rises between them */
#define AXI_DWELL_S 0.2
#define AXI_RISE_S 0.001
#define AXI_DWELL_END(k) ((k) * (AXI_DWELL_S + AXI_RISE_S) + AXI_DWELL_S)
#define TIME_TOL 1e-9 /* s: history times are multiples of the interval */

static char *hfdea, *src, *bin;

/* Run `scenario` into dir and SIGKILL it when history.csv has `rows` lines.
 * Returns 1 if the kill ended it while running. */
static int run_killed(const char *scenario, const char *dir, const char *const *sets, int n_sets,
                      long rows) {
  char file[ROBUST_PATH], hist[2200], *av[ROBUST_MAX_ARGS];
  snprintf(hist, sizeof hist, "%s/history.csv", dir);
  remove(hist);
  robust_run_args(av, file, hfdea, src, scenario, "-o", dir, sets, n_sets);
  const pid_t pid = robust_start(av);
  if (pid < 0) return 0;
  int status;
  for (double waited = 0.0; waited < KILL_WAIT_SECONDS; waited += ROBUST_POLL_SECONDS) {
    if (!robust_running(pid, &status)) return 0;
    if (robust_count_lines(hist) >= rows) break;
    robust_sleep(ROBUST_POLL_SECONDS);
  }
  return robust_kill(pid);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (robust_setup(argc, argv, "kill-work", &hfdea, &src, &bin)) return 2;
  char dir[2100], hist[2200];
  /* robust-axi: dwells of 0.2 s from t = 0, 0.201, 0.402, ... (1 ms rises):
   * rows at 100, 300, 500 and 750 are inside dwells 0 to 3 */
  const long kill_rows[] = {100, 300, 500, 750};
  for (size_t i = 0; i < sizeof kill_rows / sizeof kill_rows[0]; i++) {
    snprintf(dir, sizeof dir, "%s/axi-%zu", bin, i);
    CHECK(run_killed("robust-axi.yaml", dir, NULL, 0, kill_rows[i]));
    snprintf(hist, sizeof hist, "%s/history.csv", dir);
    double t0 = -1.0, t_last = -1.0;
    const long rows = robust_parse_table(hist, HISTORY_COLUMNS, &t0, &t_last);
    const int datasets = robust_check_pvd(dir);
    printf("killed at %ld rows: history.csv parses with %ld rows, t = %.6g .. %.6g s; "
           "fields.pvd %d complete datasets\n", kill_rows[i], rows, t0, t_last, datasets);
    CHECK(rows >= kill_rows[i] - 1);
    CHECK(t0 == 0.0);
    CHECK(rc_manifest_consistent(dir, NULL, 1));
    /* one snapshot per finished dwell, none of a later one: dwell k ends
     * at t_k, its row is written before its snapshot and the next rows
     * after it, so a kill leaves every snapshot of t_k < t_last and may
     * leave the one of t_k = t_last (a late kill may land past a dwell
     * end, even at 100 rows on a loaded machine) */
    int before = 0, upto = 0;
    for (int k = 0; AXI_DWELL_END(k) <= t_last + TIME_TOL; k++) {
      upto++;
      if (AXI_DWELL_END(k) < t_last - TIME_TOL) before++;
    }
    CHECK(datasets >= before && datasets <= upto);
    if (datasets > 0 && access(PYTHON3, X_OK) == 0) {
      /* and a real XML parser agrees */
      char script[2100], scratch[2200];
      snprintf(script, sizeof script, "%s/check_pvd.py", src);
      snprintf(scratch, sizeof scratch, "%s.xml", dir);
      char *pv[] = {PYTHON3, script, dir, NULL};
      spawn_result x;
      CHECK(spawn_run(pv, scratch, &x) == 0);
      CHECK(atoi(x.out) == datasets);
      printf("  XML parser: %s", x.out);
      spawn_free(&x);
    }
  }

  /* checkpoints every 50 ms (100 in the run): a kill may land while one is
   * being rewritten; whatever the moment, the checkpoint on disk is whole
   * and the resumed run ends as the uninterrupted one */
  const char *ci[] = {"output.checkpoint_interval=50 ms"};
  char file[2100], full[2100], scratch[2200], a[2200], b[2200];
  snprintf(file, sizeof file, "%s/robust-long.yaml", src);
  snprintf(full, sizeof full, "%s/long-full", bin);
  snprintf(scratch, sizeof scratch, "%s.spawn", full);
  char *fv[] = {hfdea, "run", file, "-o", full, "--quiet", "--set", (char *)ci[0], NULL};
  spawn_result r;
  CHECK(spawn_run(fv, scratch, &r) == 0);
  spawn_free(&r);
  snprintf(a, sizeof a, "%s/history.csv", full);
  const int in_blocks = robust_rows_in_blocks(a);
  printf("long-fiber history.csv: no row crosses a 4096-byte boundary: %s\n",
         in_blocks ? "yes" : "NO");
  CHECK(in_blocks);
  const double padding = robust_padding_fraction(a);
  printf("long-fiber history.csv: padding %.2f %% of its bytes\n", 100.0 * padding);
  CHECK(padding >= 0.0 && padding < PADDING_MAX);
  const long ck_rows[] = {900, 3100};
  for (size_t i = 0; i < sizeof ck_rows / sizeof ck_rows[0]; i++) {
    snprintf(dir, sizeof dir, "%s/long-%zu", bin, i);
    snprintf(a, sizeof a, "%s/checkpoint", dir);
    remove(a);
    CHECK(run_killed("robust-long.yaml", dir, ci, 1, ck_rows[i]));
    snprintf(hist, sizeof hist, "%s/history.csv", dir);
    double t_last = -1.0;
    const long rows = robust_parse_table(hist, HISTORY_COLUMNS, NULL, &t_last);
    CHECK(rows >= ck_rows[i] - 1);
    CHECK(rc_manifest_consistent(dir, NULL, 1));
    snprintf(scratch, sizeof scratch, "%s.spawn", dir);
    char *av[] = {hfdea, "run", file, "--resume", dir, "--quiet", "--set", (char *)ci[0], NULL};
    const int code = spawn_run(av, scratch, &r);
    if (code) fprintf(stderr, "%s", r.err);
    spawn_free(&r);
    int same = 1;
    static const char *const tables[] = {"history.csv", "steady.csv"};
    for (int k = 0; k < 2; k++) {
      snprintf(a, sizeof a, "%s/%s", full, tables[k]);
      snprintf(b, sizeof b, "%s/%s", dir, tables[k]);
      same &= robust_same_file(a, b);
    }
    printf("long-fiber killed at t = %.6g s (%ld rows): resume exit %d, tables identical to "
           "the uninterrupted run: %s\n", t_last, rows, code, same ? "yes" : "NO");
    CHECK(code == 0 && same);
    CHECK(rc_manifest_consistent(dir, NULL, 0));
  }
  CHECK_DONE();
}
