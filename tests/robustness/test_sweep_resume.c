/* Resuming a sweep: a sweep killed with SIGKILL midway (its points in two
 * worker processes) is completed by `hfdea run FILE --resume DIR`, which
 * keeps the points whose folder finished and runs the others; points.csv and
 * sweep.csv then equal an uninterrupted run's byte for byte, summary.json
 * counts the kept points, and no worker outlived the killed sweep (it would
 * write a point folder beside the resumed run). */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "robustness/robust.h"
#include "workdir.h"

#define KILL_WAIT_SECONDS 600.0
enum { N_POINTS = 12, KILL_AFTER = 3 };

static char *hfdea;

static const char scenario_text[] =
    "hfdea: 1\nname: resume-grid\n"
    "geometry: {inner_radius: 142 um, wall_thickness: 93 um, length: 20 mm}\n"
    "material:\n  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}\n"
    "  density: 0\n  relative_permittivity: 2.8\n"
    "load: {prestretch: 1.2}\n"
    "protocol: {type: staircase, start: 0 V, step: 500 V, max: 6 kV}\n"
    "study: sweep\nmodel: analytic\n"
    "sweep:\n  grid:\n    geometry.inner_radius: [50 um, 100 um, 150 um, 200 um]\n"
    "    material.relative_permittivity: [2.8, 3.2, 3.6]\n"
    "  hold: geometry.wall_thickness\n  report_at: [2 kV]\n"
    "output: {plots: false, fields: none}\n";

/* Finished point folders of dir: those whose manifest says so. */
static int finished_points(const char *dir) {
  int n = 0;
  for (int i = 1; i <= N_POINTS; i++) {
    char path[ROBUST_PATH];
    snprintf(path, sizeof path, "%s/sweep-%03d/.hfdea-manifest", dir, i);
    char *m = spawn_slurp(path);
    n += m && strstr(m, "\nfinished ") != NULL;
    free(m);
  }
  return n;
}

static int run_to_end(const char *mode, const char *dir, const char *jobs) {
  char *av[] = {hfdea, "run", "resume.yaml", (char *)mode, (char *)dir, "--quiet", "--jobs",
                (char *)jobs, NULL};
  spawn_result r;
  const int code = spawn_run(av, dir, &r);
  if (code != 0) fprintf(stderr, "%s %s: exit %d: %s", mode, dir, code, r.err);
  spawn_free(&r);
  return code;
}

static int same_file(const char *a, const char *b) {
  char *x = spawn_slurp(a), *y = spawn_slurp(b);
  const int same = x && y && x[0] && !strcmp(x, y);
  free(x);
  free(y);
  return same;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc < 2) {
    fprintf(stderr, "usage: %s WORKDIR HFDEA\n", argv[0]);
    return 2;
  }
  hfdea = argv[1];
  /* a fresh start: the poll below must not count an earlier run's folders */
  CHECK(system("rm -rf whole killed") == 0);
  FILE *f = fopen("resume.yaml", "w");
  if (f) fputs(scenario_text, f);
  if (f) fclose(f);
  CHECK(run_to_end("-o", "whole", "1") == 0);

  /* the interrupted run: killed once KILL_AFTER points have finished */
  char *av[] = {hfdea, "run", "resume.yaml", "-o", "killed", "--quiet", "--force", "--jobs",
                "2", NULL};
  const pid_t pid = robust_start(av);
  CHECK(pid > 0);
  int status = 0, running = pid > 0;
  for (double waited = 0.0; running && waited < KILL_WAIT_SECONDS;
       waited += ROBUST_POLL_SECONDS) {
    running = robust_running(pid, &status);
    if (finished_points("killed") >= KILL_AFTER) break;
    robust_sleep(ROBUST_POLL_SECONDS);
  }
  CHECKF(running && robust_kill(pid), "the sweep ended before it was killed");
  /* no worker survives the sweep: the count stays what the kill left */
  const int kept = finished_points("killed");
  robust_sleep(1.0);
  CHECKF(finished_points("killed") == kept, "a worker went on after the kill (%d, then %d "
         "finished points)", kept, finished_points("killed"));
  printf("killed with %d of %d points finished\n", kept, N_POINTS);
  CHECK(kept >= KILL_AFTER && kept < N_POINTS);
  CHECK(robust_file_size("killed/points.csv") < 0); /* written at the end only */

  CHECK(run_to_end("--resume", "killed", "1") == 0);
  CHECK(same_file("whole/points.csv", "killed/points.csv"));
  CHECK(same_file("whole/sweep.csv", "killed/sweep.csv"));
  char *summary = spawn_slurp("killed/summary.json");
  char want[64];
  snprintf(want, sizeof want, "\"kept_from_interrupted_run\": %d", kept);
  CHECKF(summary && strstr(summary, want), "summary.json lacks %s", want);
  free(summary);
  CHECK_DONE();
}
