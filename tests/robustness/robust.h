/* Helpers of the robustness tests: start the hfdea command without waiting,
 * kill it, and check what a run left behind (tables that parse completely,
 * a valid ParaView collection, byte-identical files).  Header-only. */
#ifndef HFDEA_TESTS_ROBUST_H
#define HFDEA_TESTS_ROBUST_H

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "spawn.h"

enum { ROBUST_PATH = 2100, ROBUST_MAX_ARGS = 32 };

/* argv for `HFDEA run SRC/SCENARIO <mode> DIR --quiet [--set S]...` (mode
 * "-o" or "--resume"); `file` (ROBUST_PATH chars) holds the scenario path.
 * A set S without '=' is passed as `--unset S`.  Returns the argument count. */
static inline int robust_run_args(char **av, char *file, char *hfdea, const char *src,
                                  const char *scenario, const char *mode, const char *dir,
                                  const char *const *sets, int n_sets) {
  snprintf(file, ROBUST_PATH, "%s/%s", src, scenario);
  int k = 0;
  av[k++] = hfdea;
  av[k++] = "run";
  av[k++] = file;
  av[k++] = (char *)mode;
  av[k++] = (char *)dir;
  av[k++] = "--quiet";
  for (int i = 0; i < n_sets && k + 3 < ROBUST_MAX_ARGS; i++) {
    av[k++] = strchr(sets[i], '=') ? "--set" : "--unset";
    av[k++] = (char *)sets[i];
  }
  av[k] = NULL;
  return k;
}

/* The fixture every robustness test starts with.  argv after the work
 * directory: the hfdea command, the source folder of the scenarios, the
 * build folder; the test's own scratch folder BUILD/NAME is made.
 *   hfdea, src, bin  out  the command, the scenarios' folder, the scratch folder
 * Returns 0, or 2 (the test's usage exit) when arguments are missing. */
static inline int robust_setup(int argc, char **argv, const char *name, char **hfdea,
                               char **src, char **bin) {
  static char work[2048];
  if (argc < 4) return 2;
  *hfdea = argv[1];
  *src = argv[2];
  snprintf(work, sizeof work, "%s/%s", argv[3], name);
  mkdir(work, 0777);
  *bin = work;
  return 0;
}

/* Polling period while waiting for a child's output (s). */
#define ROBUST_POLL_SECONDS 0.002

static inline void robust_sleep(double seconds) {
  struct timespec ts = {(time_t)seconds, (long)((seconds - (double)(time_t)seconds) * 1e9)};
  nanosleep(&ts, NULL);
}

/* Start argv (NULL-terminated) with stdout and stderr to /dev/null; pid or -1. */
static inline pid_t robust_start(char *const argv[]) { return spawn_start(argv, NULL, NULL, 0); }

/* Status of a finished child: 1 if it is still running, else reap it and
 * return 0 with *status set. */
static inline int robust_running(pid_t pid, int *status) {
  return waitpid(pid, status, WNOHANG) == 0;
}

/* SIGKILL the child and reap it.  Returns 1 if the kill ended it (it was
 * still running), 0 if it had exited before. */
static inline int robust_kill(pid_t pid) {
  int status = 0;
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

static inline long robust_file_size(const char *path) {
  struct stat st;
  return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

/* Complete lines of a file (its '\n' count), -1 if unreadable. */
static inline long robust_count_lines(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  long n = 0;
  int c;
  while ((c = getc(f)) != EOF) n += c == '\n';
  fclose(f);
  return n;
}

/* Parse a CSV table strictly: a header of `n_columns` names, then rows of
 * exactly n_columns finite numbers (the last may be followed by the spaces
 * that keep rows off block boundaries), every line ended by '\n', the first
 * column strictly increasing.  Returns the number of rows, or -1 with a
 * reason on stderr. */
static inline long robust_parse_table(const char *path, int n_columns, double *first, double *last) {
  char *text = spawn_slurp(path);
  if (!text) return -1;
  long rows = -1;
  double prev = -INFINITY;
  const char *line = text;
  int ok = *text != '\0';
  while (ok && *line) {
    const char *nl = strchr(line, '\n');
    if (!nl) {
      fprintf(stderr, "%s: line %ld has no end of line (a partial row)\n", path, rows + 2);
      ok = 0;
      break;
    }
    if (rows < 0) {
      int commas = 0;
      for (const char *c = line; c < nl; c++) commas += *c == ',';
      if (commas + 1 != n_columns) {
        fprintf(stderr, "%s: header has %d columns, expected %d\n", path, commas + 1, n_columns);
        ok = 0;
      }
    } else {
      const char *c = line;
      for (int k = 0; k < n_columns && ok; k++) {
        char *end;
        const double v = strtod(c, &end);
        const char want = k + 1 < n_columns ? ',' : '\n';
        /* a row that ends near a 4 KiB boundary is padded with spaces */
        if (want == '\n')
          while (*end == ' ') end++;
        if (end == c || *end != want || !isfinite(v)) {
          fprintf(stderr, "%s: row %ld column %d is not a finite number\n", path, rows + 1, k + 1);
          ok = 0;
        } else if (k == 0) {
          if (!(v > prev)) {
            fprintf(stderr, "%s: row %ld: first column %.17g after %.17g\n", path, rows + 1, v,
                    prev);
            ok = 0;
          }
          if (rows == 0 && first) *first = v;
          prev = v;
        }
        c = end + 1;
      }
    }
    rows++;
    line = nl + 1;
  }
  free(text);
  if (last) *last = prev;
  return ok ? rows : -1;
}

/* 1 if no row of a table (after its header) crosses a 4096-byte boundary of
 * the file: what makes each row's write all or nothing under SIGKILL. */
static inline int robust_rows_in_blocks(const char *path) {
  enum { BLOCK = 4096 };
  char *text = spawn_slurp(path);
  if (!text || !*text) {
    free(text);
    return 0;
  }
  const char *header_end = strchr(text, '\n');
  int ok = header_end != NULL;
  for (const char *row = header_end ? header_end + 1 : text; ok && *row;) {
    const char *nl = strchr(row, '\n');
    if (!nl) break;
    const long start = (long)(row - text), end = (long)(nl - text); /* the '\n' */
    if (start / BLOCK != end / BLOCK) {
      fprintf(stderr, "%s: the row at byte %ld crosses a %d-byte boundary\n", path, start, BLOCK);
      ok = 0;
    }
    row = nl + 1;
  }
  free(text);
  return ok;
}

/* Fraction of a file's bytes that are spaces (the padding that keeps rows
 * off block boundaries; the numbers themselves hold none); -1 if unreadable. */
static inline double robust_padding_fraction(const char *path) {
  char *text = spawn_slurp(path);
  if (!text) return -1.0;
  long spaces = 0, n = 0;
  for (const char *c = text; *c; c++, n++) spaces += *c == ' ';
  free(text);
  return n > 0 ? (double)spaces / (double)n : 0.0;
}

/* A ParaView collection that parses: the XML declaration, one closed
 * VTKFile/Collection, DataSet entries with increasing timesteps whose files
 * exist next to it and are complete .vtu files.  Returns the number of
 * datasets, 0 if there is no fields.pvd, -1 if it is not valid. */
static inline int robust_check_pvd(const char *dir) {
  char path[4200];
  snprintf(path, sizeof path, "%s/fields.pvd", dir);
  if (robust_file_size(path) < 0) return 0; /* no snapshot yet */
  char *text = spawn_slurp(path);
  if (!text) return -1;
  int n = 0, ok = strncmp(text, "<?xml version=\"1.0\"?>\n", 22) == 0;
  const size_t len = strlen(text);
  const char *tail = "  </Collection>\n</VTKFile>\n";
  ok = ok && len > strlen(tail) && strcmp(text + len - strlen(tail), tail) == 0;
  ok = ok && strstr(text, "<VTKFile type=\"Collection\"") != NULL;
  double prev = -INFINITY;
  for (const char *d = strstr(text, "<DataSet "); ok && d; d = strstr(d + 1, "<DataSet ")) {
    const char *ts = strstr(d, "timestep=\""), *fl = strstr(d, "file=\"");
    const char *close = strstr(d, "/>");
    if (!ts || !fl || !close || fl > close) {
      ok = 0;
      break;
    }
    const double t = strtod(ts + 10, NULL);
    ok = t > prev;
    prev = t;
    char file[4400], name[256];
    const char *q = strchr(fl + 6, '"');
    if (!q || q - (fl + 6) >= (long)sizeof name) {
      ok = 0;
      break;
    }
    memcpy(name, fl + 6, (size_t)(q - (fl + 6)));
    name[q - (fl + 6)] = '\0';
    snprintf(file, sizeof file, "%s/%s", dir, name);
    char *vtu = spawn_slurp(file);
    const size_t vl = vtu ? strlen(vtu) : 0;
    const char *vtail = "</VTKFile>\n";
    if (!vtu || vl < strlen(vtail) || strcmp(vtu + vl - strlen(vtail), vtail) != 0 ||
        strncmp(vtu, "<?xml", 5) != 0) {
      fprintf(stderr, "%s: dataset %s is missing or incomplete\n", path, name);
      ok = 0;
    }
    free(vtu);
    n++;
  }
  free(text);
  return ok ? n : -1;
}

/* 1 if both files exist and have the same bytes. */
static inline int robust_same_file(const char *a, const char *b) {
  FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
  int same = fa && fb;
  while (same) {
    const int ca = getc(fa), cb = getc(fb);
    if (ca != cb) same = 0;
    if (ca == EOF || cb == EOF) break;
  }
  if (fa) fclose(fa);
  if (fb) fclose(fb);
  if (!same) fprintf(stderr, "files differ: %s %s\n", a, b);
  return same;
}

/* 1 if two summary.json files are the same except for the values of keys
 * ending in "seconds" (wall-clock timings) and "resumed_from_s". */
static inline int robust_same_summary(const char *a, const char *b) {
  char *ta = spawn_slurp(a), *tb = spawn_slurp(b);
  int same = ta && tb && *ta && *tb;
  const char *pa = ta, *pb = tb;
  while (same && *pa && *pb) {
    const char *ea = strchr(pa, '\n'), *eb = strchr(pb, '\n');
    const size_t la = ea ? (size_t)(ea - pa) : strlen(pa), lb = eb ? (size_t)(eb - pb) : strlen(pb);
    /* the wall clock, the resume time and the directory written (-o) may differ */
    const int masked_a = (strstr(pa, "seconds\":") && strstr(pa, "seconds\":") < pa + la) ||
                         (strstr(pa, "\"resumed_from_s\"") &&
                          strstr(pa, "\"resumed_from_s\"") < pa + la) ||
                         (strstr(pa, "\"directory\": ") && strstr(pa, "\"directory\": ") < pa + la);
    const int masked_b = (strstr(pb, "seconds\":") && strstr(pb, "seconds\":") < pb + lb) ||
                         (strstr(pb, "\"resumed_from_s\"") &&
                          strstr(pb, "\"resumed_from_s\"") < pb + lb) ||
                         (strstr(pb, "\"directory\": ") && strstr(pb, "\"directory\": ") < pb + lb);
    if (masked_a != masked_b || (!masked_a && (la != lb || memcmp(pa, pb, la) != 0))) {
      fprintf(stderr, "summaries differ: '%.*s' vs '%.*s'\n", (int)la, pa, (int)lb, pb);
      same = 0;
    }
    pa += la + (ea ? 1 : 0);
    pb += lb + (eb ? 1 : 0);
  }
  same = same && !*pa && !*pb;
  free(ta);
  free(tb);
  return same;
}

/* 1 if two run manifests (.hfdea-manifest) are the same but for their
 * times (the lines "started", "resumed" and "finished"). */
static inline int robust_same_manifest(const char *a, const char *b) {
  char *ta = spawn_slurp(a), *tb = spawn_slurp(b);
  int same = ta && tb && *ta && *tb;
  static const char *const timed[] = {"started ", "resumed ", "finished "};
  for (char *pa = ta, *pb = tb; same && (*pa || *pb);) {
    char *ea = strchr(pa, '\n'), *eb = strchr(pb, '\n');
    if (!ea || !eb) {
      same = !ea && !eb && !strcmp(pa, pb);
      break;
    }
    *ea = *eb = '\0';
    int masked = 0;
    for (size_t k = 0; k < sizeof timed / sizeof timed[0]; k++)
      masked |= !strncmp(pa, timed[k], strlen(timed[k])) && !strncmp(pb, timed[k], strlen(timed[k]));
    if (!masked && strcmp(pa, pb) != 0) {
      fprintf(stderr, "manifests differ: '%s' vs '%s'\n", pa, pb);
      same = 0;
    }
    pa = ea + 1;
    pb = eb + 1;
  }
  free(ta);
  free(tb);
  return same;
}

/* Copy a file byte for byte; 1 on success. */
static inline int robust_copy_file(const char *from, const char *to) {
  FILE *a = fopen(from, "rb"), *b = fopen(to, "wb");
  int ok = a && b, c;
  while (ok && (c = getc(a)) != EOF) ok = putc(c, b) != EOF;
  if (a) fclose(a);
  if (b && fclose(b) != 0) ok = 0;
  return ok;
}

#endif /* HFDEA_TESTS_ROBUST_H */
