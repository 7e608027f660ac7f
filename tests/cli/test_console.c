/* What `hfdea run` prints and what it leaves in its output directory, through
 * the real command (issue 13):
 *   - two runs into one directory (the README's transient, then --set
 *     study=static): only the second run's files remain, a user's file
 *     survives, the manifest lists exactly the files there; the same after
 *     a sweep, whose point folders are sub-runs;
 *   - a non-empty directory that no hfdea run wrote: exit 2 naming what is
 *     there and --force, the directory unchanged; with --force the run goes
 *     and deletes nothing of it;
 *   - a batch log (stdout to a file): one line per level / per dwell, each
 *     strain the one of its steady.csv row to the printed digits, and the
 *     end-of-run summary (directory, prestretch, final strains = the last
 *     row, pull-in, warnings, wall time);
 *   - --quiet prints nothing on success;
 *   - bad input (exit 2) and a pull-in (exit 3) print the message without
 *     the internal trace, which --debug and HFDEA_DEBUG=1 add; an internal
 *     error says where it was found and how to report it;
 *   - every summary.json is valid JSON (Debian's python3, when installed)
 *     and indented two spaces per nesting level (tests/json_check.h);
 *   - on a terminal (a pseudo-terminal as stderr) static and frequency runs
 *     draw a progress bar, and no redraw leaves the tail of a longer line
 *     on the screen (the old "(200 Hz)z)");
 *   - the console's ETA.
 * usage: test_console HFDEA PROJECT_SOURCE_DIR */
#define _XOPEN_SOURCE 700

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "check.h"
#include "spawn.h"
#include "core/clock.h"
#include "hfdea/status.h"
#include "json_check.h"
#include "output/output.h"
#include "rundir_check.h"
#include "study_io/console.h"
#include "workdir.h"

#define PYTHON3 "/usr/bin/python3" /* optional: a second JSON parser */
enum { MAX_ARGS = 32 };
/* Half a unit of the last printed digit of a strain in % (4 decimals). */
#define PRINTED_HALF_UNIT 0.5e-4
/* A little more than round-off on top of it. */
#define PRINTED_SLACK 1e-12

static const char *hfdea_, *src_;
static char scen1_[2048], pullin_v_[2048], pullin_q_[2048], freq_[2048], sweep_[2048];

/* Run hfdea with the NULL-terminated arguments after "hfdea". */
static int run(spawn_result *r, const char *first, ...) {
  char *argv[MAX_ARGS];
  int n = 0;
  argv[n++] = (char *)hfdea_;
  va_list ap;
  va_start(ap, first);
  for (const char *a = first; a && n < MAX_ARGS - 1; a = va_arg(ap, const char *))
    argv[n++] = (char *)a;
  va_end(ap);
  argv[n] = NULL;
  return spawn_run(argv, "console_scratch", r);
}

/* The short version of the README's main job (3 dwells of 50 ms). */
#define SHORT_MESH                                                                      \
  "--set", "mesh.axial_elements=4", "--set", "mesh.radial_elements=2", "--set",       \
      "protocol.max=500 V"
#define SHORT_JOB SHORT_MESH, "--set", "protocol.dwell=0.05 s"
/* ... as static equilibria: without the dynamics' settings (the relaxing
 * branches among them) a static study refuses (the README's static command) */
#define SHORT_STATIC                                                                    \
  SHORT_MESH, "--set", "study=static", "--unset", "material.viscoelastic", "--unset",  \
      "load.mass_damping", "--unset", "protocol.dwell", "--unset", "protocol.rise_time", \
      "--unset", "solver", "--unset", "output.history_interval"

static int count_prefix(const char *text, const char *prefix) {
  int n = 0;
  const size_t len = strlen(prefix);
  for (const char *l = text; l && *l; l = strchr(l, '\n') ? strchr(l, '\n') + 1 : NULL)
    n += !strncmp(l, prefix, len);
  return n;
}

/* The number after `key` in the k-th line (from 0) starting with prefix. */
static double number_in_line(const char *text, const char *prefix, int k, const char *key) {
  const size_t len = strlen(prefix);
  for (const char *l = text; l && *l; l = strchr(l, '\n') ? strchr(l, '\n') + 1 : NULL) {
    if (strncmp(l, prefix, len) != 0 || k-- > 0) continue;
    const char *end = strchr(l, '\n'), *p = strstr(l, key);
    return p && (!end || p < end) ? strtod(p + strlen(key), NULL) : NAN;
  }
  return NAN;
}

static void two_runs(void) {
  const char *dir = "two-runs";
  spawn_result r;
  CHECK(run(&r, "run", scen1_, "-o", dir, "-q", SHORT_JOB, NULL) == 0);
  spawn_free(&r);
  CHECK(rc_exists(dir, "history.csv") && rc_exists(dir, "fields/0002.vtu") &&
        rc_exists(dir, "plots/strain_history.png"));
  CHECK(rc_manifest_consistent(dir, NULL, 0));
  rc_write(dir, "notes.txt", "my notes");
  CHECK(run(&r, "run", scen1_, "-o", dir, "-q", SHORT_STATIC, "--set",
            "output.fields=[end]", NULL) == 0);
  spawn_free(&r);
  /* the static run's files only (its one snapshot is fields/0000.vtu) */
  CHECK(!rc_exists(dir, "history.csv") && !rc_exists(dir, "fields/0001.vtu") &&
        !rc_exists(dir, "fields/0002.vtu") && !rc_exists(dir, "plots/strain_history.png"));
  CHECK(rc_exists(dir, "steady.csv") && rc_exists(dir, "summary.json") &&
        rc_exists(dir, "fields/0000.vtu") && rc_exists(dir, "plots/strain_voltage.png"));
  const char *const user[] = {"notes.txt", NULL};
  CHECK(rc_manifest_consistent(dir, user, 0));
  char *summary = spawn_slurp("two-runs/summary.json");
  CHECK(strstr(summary, "\"study\": \"static\"") != NULL);
  free(summary);
  printf("two runs into one directory: the second's files, notes.txt kept, manifest exact\n");
}

/* A sweep's point folders are sub-runs of its manifest: the next run into
 * the directory removes them with sweep.csv. */
static void sweep_then_static(void) {
  const char *dir = "sweep-then-static";
  spawn_result r;
  CHECK(run(&r, "run", sweep_, "-o", dir, "-q", NULL) == 0);
  spawn_free(&r);
  CHECK(rc_exists(dir, "sweep.csv") && rc_exists(dir, "sweep-006/steady.csv"));
  CHECK(rc_manifest_consistent(dir, NULL, 0));
  CHECK(run(&r, "run", pullin_q_, "-o", dir, "-q", NULL) == 0);
  spawn_free(&r);
  CHECK(!rc_exists(dir, "sweep.csv") && !rc_exists(dir, "sweep-001"));
  CHECK(rc_manifest_consistent(dir, NULL, 0));
  printf("a sweep, then a static run into its directory: the point folders are gone\n");
}

static void foreign(void) {
  const char *dir = "foreign";
  mkdir(dir, 0777);
  rc_write(dir, "measurements.csv", "mine");
  spawn_result r;
  CHECK(run(&r, "run", pullin_q_, "-o", dir, NULL) == 2);
  printf("foreign directory: %s", r.err);
  CHECK(strstr(r.err, "measurements.csv") && strstr(r.err, "--force") && strstr(r.err, "-o"));
  CHECK(r.out[0] == '\0');
  spawn_free(&r);
  rc_list files = {0}, folders = {0};
  rc_walk(dir, "", &files, &folders);
  CHECK(files.n == 1 && folders.n == 0); /* untouched */
  rc_list_free(&files);
  rc_list_free(&folders);
  CHECK(run(&r, "run", pullin_q_, "-o", dir, "-q", "--force", NULL) == 0);
  spawn_free(&r);
  const char *const user[] = {"measurements.csv", NULL};
  CHECK(rc_manifest_consistent(dir, user, 0));
}

/* One console line per steady.csv row, each strain the row's. */
static void lines_match_rows(const char *out, const char *prefix, const char *steady) {
  hfdea_table t;
  CHECK(hfdea_table_read(steady, &t) == 0);
  const int ca = hfdea_table_column(&t, "axial_strain");
  CHECK(count_prefix(out, prefix) == t.n_rows && t.n_rows > 0 && ca >= 0);
  for (int i = 0; i < t.n_rows && ca >= 0; i++)
    CHECK_CLOSE(number_in_line(out, prefix, i, "axial strain "),
                100.0 * t.data[(size_t)i * t.n_columns + ca], PRINTED_HALF_UNIT + PRINTED_SLACK);
  hfdea_table_free(&t);
}

/* The summary's final axial strain against the last row of a table. */
static void final_matches(const char *out, const char *table) {
  hfdea_table t;
  CHECK(hfdea_table_read(table, &t) == 0);
  const int ca = hfdea_table_column(&t, "axial_strain");
  CHECK(t.n_rows > 0 && ca >= 0);
  if (t.n_rows > 0 && ca >= 0) {
    const double last = 100.0 * t.data[(size_t)(t.n_rows - 1) * t.n_columns + ca];
    const double printed = number_in_line(out, "  final state", 0, "axial ");
    printf("  final axial strain printed %.4f %%, %s's last row %.8f %%\n", printed, table, last);
    CHECK_CLOSE(printed, last, PRINTED_HALF_UNIT + PRINTED_SLACK);
  }
  hfdea_table_free(&t);
}

/* `warnings`: the start of the summary's warnings line. */
static void summary_lines(const char *out, const char *dir, const char *warnings) {
  char want[256];
  snprintf(want, sizeof want, "  output directory  %s\n", dir);
  CHECK(strstr(out, want) != NULL);
  CHECK(count_prefix(out, "  prestretch        ") == 1);
  CHECK(count_prefix(out, "  final state       ") == 1);
  CHECK(count_prefix(out, warnings) == 1);
  CHECK(strstr(out, "finished (exit 0) after ") != NULL);
}

static void batch_log(void) {
  spawn_result r;
  /* static: a line per level */
  CHECK(run(&r, "run", scen1_, "-o", "batch-static", SHORT_STATIC, "--set",
            "output.plots=false", NULL) == 0);
  printf("batch log of a static run:\n%s", r.out);
  lines_match_rows(r.out, "level ", "batch-static/steady.csv");
  final_matches(r.out, "batch-static/steady.csv");
  summary_lines(r.out, "batch-static", "  warnings          none");
  CHECK(count_prefix(r.out, "  pull-in           none up to 500 V") == 1);
  CHECK(r.err[0] == '\0'); /* no terminal: no bar; no warning */
  spawn_free(&r);
  /* transient: a line per dwell, the final state is the last history row */
  CHECK(run(&r, "run", scen1_, "-o", "batch-transient", SHORT_JOB, "--set",
            "output.plots=false", NULL) == 0);
  printf("batch log of a transient run:\n%s", r.out);
  lines_match_rows(r.out, "t = ", "batch-transient/steady.csv");
  final_matches(r.out, "batch-transient/history.csv");
  /* 50 ms dwells are too short for the weight to settle (steady.csv's settled) */
  summary_lines(r.out, "batch-transient", "  warnings          1 ");
  CHECK(strstr(r.err, "warning: 2 of 3 dwells ended before the response settled") != NULL);
  spawn_free(&r);
  /* charge control: the pull-in peak */
  CHECK(run(&r, "run", pullin_q_, "-o", "batch-charge", NULL) == 0);
  CHECK(count_prefix(r.out, "level ") == 49);
  CHECK(count_prefix(r.out, "  pull-in           ") == 1 && strstr(r.out, "peak of V"));
  spawn_free(&r);
}

static void quiet(void) {
  spawn_result r;
  CHECK(run(&r, "run", pullin_q_, "-o", "quiet", "--quiet", NULL) == 0);
  CHECK(r.out[0] == '\0' && r.err[0] == '\0');
  spawn_free(&r);
  printf("--quiet: nothing printed\n");
}

static int has_trace(const char *err) { return strstr(err, "  [0] ") && strstr(err, ".c:"); }

static void traces(void) {
  spawn_result r;
  mkdir("trace-foreign", 0777);
  rc_write("trace-foreign", "x.txt", "x");
  /* bad input (exit 2) */
  CHECK(run(&r, "run", pullin_q_, "-o", "trace-foreign", NULL) == 2);
  CHECK(!strncmp(r.err, "error: ", 7) && !has_trace(r.err) && !strstr(r.err, "() at "));
  spawn_free(&r);
  CHECK(run(&r, "run", pullin_q_, "-o", "trace-foreign", "--debug", NULL) == 2);
  CHECK(has_trace(r.err));
  spawn_free(&r);
  char *env_argv[] = {"/usr/bin/env", "HFDEA_DEBUG=1", (char *)hfdea_, "run", pullin_q_, "-o",
                      "trace-foreign", NULL};
  CHECK(spawn_run(env_argv, "console_scratch", &r) == 2);
  CHECK(has_trace(r.err));
  spawn_free(&r);
  /* a physical event (exit 3): the message, the summary says it too */
  CHECK(run(&r, "run", pullin_v_, "-o", "trace-pullin", NULL) == 3);
  printf("pull-in, stderr:\n%s", r.err);
  CHECK(!strncmp(r.err, "error: electromechanical instability", 36) && !has_trace(r.err));
  CHECK(strstr(r.out, "stopped (exit 3)") && strstr(r.out, "  pull-in           between ") &&
        strstr(r.out, "  event             electromechanical instability"));
  spawn_free(&r);
  CHECK(run(&r, "run", pullin_v_, "-o", "trace-pullin", "--debug", NULL) == 3);
  CHECK(has_trace(r.err));
  spawn_free(&r);
  /* an internal error: where, and what to do */
  hfdea_error_push(HFDEA_ERR_INTERNAL, __FILE__, __LINE__, __func__, "an invariant failed");
  FILE *f = tmpfile();
  hfdea_error_report(f, 0);
  rewind(f);
  char text[1024] = "";
  const size_t n = fread(text, 1, sizeof text - 1, f);
  text[n] = '\0';
  fclose(f);
  printf("internal error report:\n%s", text);
  CHECK(strstr(text, "error: an invariant failed") && strstr(text, "bug") &&
        strstr(text, "--debug") && strstr(text, "test_console.c:"));
}

static void summaries_are_json(void) {
  static const char *const files[] = {"batch-static/summary.json", "batch-transient/summary.json",
                                      "batch-charge/summary.json", "two-runs/summary.json"};
  for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
    char *text = spawn_slurp(files[i]);
    char why[256] = "";
    const int ok = json_indent_ok(text, why, sizeof why);
    if (!ok) fprintf(stderr, "%s: %s\n", files[i], why);
    CHECK(ok);
    free(text);
    if (access(PYTHON3, X_OK) == 0) {
      char *av[] = {PYTHON3, "-m", "json.tool", (char *)files[i], NULL};
      spawn_result r;
      CHECK(spawn_run(av, "console_scratch", &r) == 0);
      spawn_free(&r);
    }
  }
  printf("summary.json: valid and indented two spaces per level\n");
}

/* ---- a terminal ------------------------------------------------------------ */

/* Run hfdea with stderr on a pseudo-terminal, stdout to a file; the bytes
 * the terminal got into *err (malloc). */
static int run_on_terminal(char *const argv[], char **err) {
  *err = NULL;
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) return -1;
  const char *slave_name = ptsname(master);
  fflush(NULL);
  const pid_t pid = fork();
  if (pid == 0) {
    const int slave = open(slave_name, O_RDWR | O_NOCTTY);
    const int out = open("terminal.stdout", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (slave < 0 || out < 0) _exit(127);
    dup2(out, 1);
    dup2(slave, 2);
    execv(argv[0], argv);
    _exit(127);
  }
  size_t cap = 1 << 16, len = 0;
  char *buf = malloc(cap);
  int status = 0;
  fcntl(master, F_SETFL, O_NONBLOCK);
  for (;;) {
    char chunk[4096];
    const ssize_t got = read(master, chunk, sizeof chunk);
    if (got > 0) {
      if (len + (size_t)got + 1 > cap) buf = realloc(buf, cap *= 2);
      memcpy(buf + len, chunk, (size_t)got);
      len += (size_t)got;
      continue;
    }
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    nanosleep(&(struct timespec){0, 1000000}, NULL);
  }
  for (ssize_t got; (got = read(master, buf + len, cap - len - 1)) > 0;) len += (size_t)got;
  close(master);
  buf[len] = '\0';
  *err = buf;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* Replay what a terminal shows: every redraw after '\r' must leave exactly
 * its own text on the line (trailing blanks aside).  Returns the number of
 * redraws, -1 on one that left the tail of an earlier, longer line. */
static int redraws_clean(const char *bytes) {
  char screen[1024] = "";
  int col = 0, redraws = 0;
  for (const char *p = bytes; *p; p++) {
    if (*p == '\r' || *p == '\n') {
      /* the text drawn since the last return must be all that is left */
      int end = (int)strlen(screen);
      while (end > 0 && screen[end - 1] == ' ') end--;
      if (end > col) {
        fprintf(stderr, "a redraw left '%s' (drawn up to column %d)\n", screen, col);
        return -1;
      }
      if (*p == '\n') screen[0] = '\0';
      col = 0;
      redraws++;
      continue;
    }
    if (col < (int)sizeof screen - 1) {
      const int was = (int)strlen(screen);
      screen[col++] = *p;
      if (col > was) screen[col] = '\0';
    }
  }
  return redraws;
}

static void terminal(void) {
  char *err = NULL;
  char *st[] = {(char *)hfdea_, "run", pullin_q_, "-o", "terminal-static", NULL};
  CHECK(run_on_terminal(st, &err) == 0);
  CHECK(err && strstr(err, "\r[") && strstr(err, "level "));
  CHECK(err && redraws_clean(err) > 0);
  free(err);
  char *fr[] = {(char *)hfdea_, "run", freq_, "-o", "terminal-frequency", "--set",
                "frequency_response.frequencies.points=12", "--set", "output.plots=false", NULL};
  CHECK(run_on_terminal(fr, &err) == 0);
  const int n = err ? redraws_clean(err) : -1;
  printf("terminal: %d redraws of the frequency bar, none leaves a tail\n", n);
  CHECK(n >= 12 && strstr(err, "frequencies (") && !strstr(err, "Hz)z"));
  free(err);
  char *out = spawn_slurp("terminal.stdout");
  CHECK(count_prefix(out, "small-signal ") == 12); /* the lines still go to stdout */
  free(out);
}

/* The ETA: a task half done after 20 s has about 20 s left. */
static void eta(void) {
  hfdea_run_options opt = {.progress = 1};
  hfdea_console c;
  hfdea_console_init(&c, &opt, 1);
  fflush(stderr);
  const int saved = dup(2), file = open("eta.stderr", O_WRONLY | O_CREAT | O_TRUNC, 0644);
  dup2(file, 2);
  c.bar_start = hfdea_wall_clock() - 20.0;
  hfdea_console_progress(&c, 0.5, 1, "a long description of the task, level 1/2");
  hfdea_console_progress(&c, 0.5, 1, "short");
  hfdea_console_progress_end(&c);
  fflush(stderr);
  dup2(saved, 2);
  close(file);
  close(saved);
  char *text = spawn_slurp("eta.stderr");
  const char *e = strstr(text, "ETA ");
  const double left = e ? strtod(e + 4, NULL) : NAN;
  printf("ETA of a half-done 20 s task: %.0f s\n", left);
  CHECK(left >= 19.0 && left <= 21.0);
  CHECK(redraws_clean(text) >= 3); /* two draws and the erase, each clean */
  free(text);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (argc != 3) return 2;
  hfdea_ = argv[1];
  src_ = argv[2];
  snprintf(scen1_, sizeof scen1_, "%s/scenarios/fiber1-staircase.yaml", src_);
  snprintf(pullin_v_, sizeof pullin_v_, "%s/tests/study/pullin-voltage.yaml", src_);
  snprintf(pullin_q_, sizeof pullin_q_, "%s/tests/study/pullin-charge.yaml", src_);
  snprintf(freq_, sizeof freq_, "%s/tests/scenarios/fiber1-frequency.yaml", src_);
  snprintf(sweep_, sizeof sweep_, "%s/tests/mpi/sweep.yaml", src_);
  /* a fresh start: every directory below is this test's */
  if (system("rm -rf two-runs sweep-then-static foreign batch-static batch-transient batch-charge quiet "
             "trace-foreign trace-pullin terminal-static terminal-frequency") != 0)
    return 2;
  two_runs();
  sweep_then_static();
  foreign();
  batch_log();
  quiet();
  traces();
  summaries_are_json();
  terminal();
  eta();
  CHECK_DONE();
}
