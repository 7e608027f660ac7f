/* hfdea check: run scenarios with an `expect:` list and compare their outputs
 * with the expected values (see check.h for the rules; the summary.json
 * lookup is check_json.c). */
#include "check/check.h"
#include "check/check_impl.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/units.h"
#include "hfdea/status.h"
#include "hfdea/study.h"
#include "output/output.h"
#include "output/schema.h"

/* ---- names and limits ------------------------------------------------------- */

static const char STEADY_FILE[] = HFDEA_FILE_STEADY;
static const char HISTORY_FILE[] = HFDEA_FILE_HISTORY;
static const char SUMMARY_FILE[] = HFDEA_FILE_SUMMARY;
static const char STEADY_AT_COLUMN[] = HFDEA_COL_VOLTAGE;
static const char HISTORY_AT_COLUMN[] = HFDEA_COL_TIME;
static const char STEADY_PREFIX[] = "steady.";
static const char HISTORY_PREFIX[] = "history.";
static const char SUMMARY_PREFIX[] = "summary.";
static const char SWEEP_PREFIX[] = "sweep.";
static const char SWEEP_FILE[] = HFDEA_FILE_SWEEP;
static const char EXIT_STATUS_QUANTITY[] = "summary.exit_status";
static const char RUN_DIR_STEM[] = "hfdea-check-";
static const char MKDTEMP_SUFFIX[] = "XXXXXX";
static const char DEFAULT_TEMP_DIR[] = "/tmp";

enum {
  PERCENT = 100,             /* rel_tol is shown in per cent                   */
  PART_LEN = HFDEA_CHECK_WHY_LEN / 2,    /* a list or inner reason inside a reason        */
  TREE_PATH_LEN = 2 * HFDEA_PATH_LEN,
  FILE_LIST_INITIAL = 16
};

/* An `at` in steady.csv matches a voltage_V within this many volts even at 0 V,
 * where a purely relative test would demand bit equality. */
#define STEADY_AT_ABS_FLOOR_V 1e-9

/* Exit status of a run that stopped on a physical event or a solver failure. */

/* ---- small text helpers ------------------------------------------------------ */

void hfdea_check_append(char *buf, size_t size, const char *fmt, ...) {
  size_t len = strlen(buf);
  if (len + 1 >= size) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf + len, size - len, fmt, ap);
  va_end(ap);
}

static int starts_with(const char *s, const char *prefix) {
  return strncmp(s, prefix, strlen(prefix)) == 0;
}

static int ends_with(const char *s, const char *suffix) {
  size_t n = strlen(s), m = strlen(suffix);
  return n >= m && strcmp(s + n - m, suffix) == 0;
}

/* ---- reading the outputs ------------------------------------------------------- */

/* The output files in `dir`, comma-separated, for "was not written" messages. */
static void list_outputs(const char *dir, char *buf, size_t size) {
  buf[0] = '\0';
  DIR *d = opendir(dir);
  if (!d) return;
  const struct dirent *e;
  int n = 0;
  while ((e = readdir(d)) != NULL) {
    if (e->d_name[0] == '.') continue;
    hfdea_check_append(buf, size, "%s%s", n++ ? ", " : "", e->d_name);
  }
  closedir(d);
}

static char *slurp(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = BUFSIZ, n = 0;
  char *buf = malloc(cap);
  while (buf) {
    size_t m = fread(buf + n, 1, cap - n - 1, f);
    n += m;
    if (m == 0) break;
    if (n + 1 == cap) {
      char *b = realloc(buf, 2 * cap);
      if (!b) free(buf);
      buf = b;
      cap *= 2;
    }
  }
  fclose(f);
  if (buf) buf[n] = '\0';
  return buf;
}

/* Read `file` of run_dir into t; on failure write why. */
static int read_table(const char *run_dir, const char *file, hfdea_table *t, char *why,
                      size_t size) {
  char path[TREE_PATH_LEN], present[PART_LEN];
  memset(t, 0, sizeof *t);
  snprintf(path, sizeof path, "%s/%s", run_dir, file);
  if (hfdea_table_read(path, t) == HFDEA_OK) return HFDEA_OK;
  hfdea_error_clear();
  list_outputs(run_dir, present, sizeof present);
  snprintf(why, size, "the run wrote no %s (its outputs: %s)", file,
           present[0] ? present : "none");
  return HFDEA_ERR_INPUT;
}

static void column_names(const hfdea_table *t, char *buf, size_t size) {
  buf[0] = '\0';
  for (int c = 0; c < t->n_columns; c++) hfdea_check_append(buf, size, "%s%s", c ? ", " : "", t->names[c]);
}

/* Column `name` of t, or -1 with why naming the valid columns. */
static int find_column(const hfdea_table *t, const char *file, const char *name, char *why,
                       size_t size) {
  int c = hfdea_table_column(t, name);
  if (c < 0) {
    char names[HFDEA_CHECK_WHY_LEN];
    column_names(t, names, sizeof names);
    snprintf(why, size, "unknown column '%s' in %s (expected one of: %s)", name, file, names);
  }
  return c;
}

static double cell(const hfdea_table *t, int row, int col) {
  return t->data[(size_t)row * (size_t)t->n_columns + (size_t)col];
}

static int steady_value(const hfdea_expect *e, const char *run_dir, const char *col_name,
                        double *got, char *why, size_t size) {
  hfdea_table t;
  if (read_table(run_dir, STEADY_FILE, &t, why, size)) return HFDEA_ERR_INPUT;
  int rc = HFDEA_ERR_INPUT;
  const int c = find_column(&t, STEADY_FILE, col_name, why, size);
  const int cv = c < 0 ? -1 : find_column(&t, STEADY_FILE, STEADY_AT_COLUMN, why, size);
  if (c >= 0 && cv >= 0) {
    if (t.n_rows == 0) {
      snprintf(why, size, "%s has no rows (no level converged)", STEADY_FILE);
    } else if (!e->has_at) {
      *got = cell(&t, t.n_rows - 1, c);
      rc = HFDEA_OK;
    } else {
      int nearest = 0;
      double lo = cell(&t, 0, cv), hi = lo;
      for (int i = 0; i < t.n_rows && rc != HFDEA_OK; i++) {
        const double v = cell(&t, i, cv);
        lo = fmin(lo, v);
        hi = fmax(hi, v);
        const double tol = fmax(HFDEA_CHECK_AT_REL_TOL * fmax(fabs(v), fabs(e->at)),
                                STEADY_AT_ABS_FLOOR_V);
        if (fabs(v - e->at) <= tol) {
          *got = cell(&t, i, c);
          rc = HFDEA_OK;
        }
        if (fabs(v - e->at) < fabs(cell(&t, nearest, cv) - e->at)) nearest = i;
      }
      if (rc != HFDEA_OK)
        snprintf(why, size, "no row at %.10g V in %s (%d row%s from %.10g V to %.10g V; "
                 "nearest %.10g V)", e->at, STEADY_FILE, t.n_rows, t.n_rows == 1 ? "" : "s",
                 lo, hi, cell(&t, nearest, cv));
    }
  }
  hfdea_table_free(&t);
  return rc;
}

static int history_value(const hfdea_expect *e, const char *run_dir, const char *col_name,
                         double *got, char *why, size_t size) {
  hfdea_table t;
  if (read_table(run_dir, HISTORY_FILE, &t, why, size)) return HFDEA_ERR_INPUT;
  int rc = HFDEA_ERR_INPUT;
  const int c = find_column(&t, HISTORY_FILE, col_name, why, size);
  const int ct = c < 0 ? -1 : find_column(&t, HISTORY_FILE, HISTORY_AT_COLUMN, why, size);
  const int n = t.n_rows;
  if (c >= 0 && ct >= 0) {
    if (n == 0) {
      snprintf(why, size, "%s has no rows", HISTORY_FILE);
    } else if (!e->has_at) {
      *got = cell(&t, n - 1, c);
      rc = HFDEA_OK;
    } else {
      const double t0 = cell(&t, 0, ct), t1 = cell(&t, n - 1, ct), at = e->at;
      const double eps = HFDEA_CHECK_AT_REL_TOL * fmax(fabs(at), fmax(fabs(t0), fabs(t1)));
      if (!(at >= t0 - eps && at <= t1 + eps)) {
        snprintf(why, size, "time %.10g s is outside %s (%d row%s from %.10g s to %.10g s)", at,
                 HISTORY_FILE, n, n == 1 ? "" : "s", t0, t1);
      } else if (at <= t0) {
        *got = cell(&t, 0, c);
        rc = HFDEA_OK;
      } else if (at >= t1) {
        *got = cell(&t, n - 1, c);
        rc = HFDEA_OK;
      } else {
        /* t0 < at < t1: the first row pair with t_i <= at < t_{i+1} */
        for (int i = 0; i + 1 < n; i++) {
          const double ta = cell(&t, i, ct), tb = cell(&t, i + 1, ct);
          if (at >= ta && at < tb) {
            const double w = (at - ta) / (tb - ta);
            *got = (1.0 - w) * cell(&t, i, c) + w * cell(&t, i + 1, c);
            rc = HFDEA_OK;
            break;
          }
        }
        if (rc != HFDEA_OK)
          snprintf(why, size, "the times in %s are not increasing around %.10g s", HISTORY_FILE,
                   at);
      }
    }
  }
  hfdea_table_free(&t);
  return rc;
}

static int summary_value(const char *run_dir, const char *key, double *got, char *why,
                         size_t size) {
  char path[TREE_PATH_LEN], present[PART_LEN], inner[PART_LEN];
  snprintf(path, sizeof path, "%s/%s", run_dir, SUMMARY_FILE);
  char *text = slurp(path);
  if (!text) {
    list_outputs(run_dir, present, sizeof present);
    snprintf(why, size, "the run wrote no %s (its outputs: %s)", SUMMARY_FILE,
             present[0] ? present : "none");
    return HFDEA_ERR_INPUT;
  }
  int rc = hfdea_check_json_number(text, key, got, inner, sizeof inner);
  free(text);
  if (rc != HFDEA_OK) snprintf(why, size, "%s: %s", SUMMARY_FILE, inner);
  return rc;
}

/* ---- trends ---------------------------------------------------------------------- */

/* The sequence a trend expectation runs over: a column of steady.csv or
 * history.csv (every row), or of sweep.csv (one value per run).  *values is
 * malloc'ed. */
static int trend_values(const hfdea_expect *e, const char *run_dir, double **values, int *n,
                        char *why, size_t size) {
  const int sweep = starts_with(e->quantity, SWEEP_PREFIX);
  const char *file = sweep ? SWEEP_FILE
                     : starts_with(e->quantity, STEADY_PREFIX) ? STEADY_FILE : HISTORY_FILE;
  const char *col_name = strchr(e->quantity, '.') + 1;
  hfdea_table t;
  *values = NULL;
  *n = 0;
  if (read_table(run_dir, file, &t, why, size)) return HFDEA_ERR_INPUT;
  int rc = HFDEA_ERR_INPUT;
  const int c = find_column(&t, file, col_name, why, size);
  const int cv = c < 0 || !sweep ? -1 : find_column(&t, file, STEADY_AT_COLUMN, why, size);
  double *v = t.n_rows > 0 ? malloc(sizeof(double) * (size_t)t.n_rows) : NULL;
  if (c < 0 || (sweep && cv < 0)) {
    /* why names the missing column */
  } else if (t.n_rows == 0 || !v) {
    snprintf(why, size, "%s has no rows", file);
  } else if (!sweep) {
    for (int r = 0; r < t.n_rows; r++) v[r] = cell(&t, r, c);
    *n = t.n_rows;
    rc = HFDEA_OK;
  } else {
    /* the runs: a new one starts where the swept value (column 0) changes */
    rc = HFDEA_OK;
    int run = -1, found = 0;
    for (int r = 0; r <= t.n_rows && rc == HFDEA_OK; r++) {
      const int new_run = r == t.n_rows || r == 0 || cell(&t, r, 0) != cell(&t, r - 1, 0);
      if (new_run && run >= 0 && !found) {
        snprintf(why, size, "run %d of the sweep (%s = %.6g) has no row at %.10g V in %s", run + 1,
                 t.names[0], cell(&t, r - 1, 0), e->at, file);
        rc = HFDEA_ERR_INPUT;
        break;
      }
      if (r == t.n_rows) break;
      if (new_run) {
        run++;
        found = 0;
      }
      const double volt = cell(&t, r, cv);
      const double tol = fmax(HFDEA_CHECK_AT_REL_TOL * fmax(fabs(volt), fabs(e->at)),
                              STEADY_AT_ABS_FLOOR_V);
      if (!e->has_at) {
        v[run] = cell(&t, r, c); /* the last row of the run wins */
        found = 1;
      } else if (!found && fabs(volt - e->at) <= tol) {
        v[run] = cell(&t, r, c);
        found = 1;
      }
    }
    *n = run + 1;
  }
  hfdea_table_free(&t);
  if (rc == HFDEA_OK && *n < 2) {
    snprintf(why, size, "a trend needs at least 2 values (%s has %d)", file, *n);
    rc = HFDEA_ERR_INPUT;
  }
  if (rc == HFDEA_OK)
    *values = v;
  else
    free(v);
  return rc;
}

/* Evaluate a trend expectation into r (after set-up by the caller). */
static void trend_verdict(const hfdea_expect *e, const double *v, int n, hfdea_check_result *r) {
  const int up = e->trend == HFDEA_TREND_INCREASING;
  r->n_values = n;
  r->first = v[0];
  r->last = v[n - 1];
  r->got = v[n - 1];
  r->tolerance = 0.0;
  r->broken_at = -1;
  for (int i = 1; i < n && r->broken_at < 0; i++)
    if (!(up ? v[i] > v[i - 1] : v[i] < v[i - 1])) { /* NaN breaks it too */
      r->broken_at = i;
      r->before = v[i - 1];
      r->after = v[i];
    }
  r->verdict = r->broken_at < 0 ? HFDEA_CHECK_PASS : HFDEA_CHECK_FAIL;
}

/* ---- one expectation ------------------------------------------------------------ */

static void set_error(hfdea_check_result *r, const char *file, const hfdea_expect *e,
                      const char *why) {
  r->verdict = HFDEA_CHECK_ERROR;
  r->got = NAN;
  r->tolerance = NAN;
  snprintf(r->message, sizeof r->message, "%s:%d: %s: %s", file, e->loc.line, e->quantity,
           why);
}

hfdea_check_verdict hfdea_check_expectation(const hfdea_expect *e, const char *file,
                                            const char *run_dir, hfdea_check_result *r) {
  char why[HFDEA_CHECK_WHY_LEN];
  double got = NAN;
  int rc;
  memset(r, 0, sizeof *r);
  why[0] = '\0';
  if (e->trend != HFDEA_TREND_NONE) {
    if (starts_with(e->quantity, SUMMARY_PREFIX)) {
      set_error(r, file, e, "a summary value has no trend");
      return r->verdict;
    }
    double *v = NULL;
    int n = 0;
    if (trend_values(e, run_dir, &v, &n, why, sizeof why) != HFDEA_OK) {
      set_error(r, file, e, why);
      return r->verdict;
    }
    trend_verdict(e, v, n, r);
    free(v);
    return r->verdict;
  }
  if (starts_with(e->quantity, SWEEP_PREFIX)) {
    set_error(r, file, e, "sweep values take a trend (increasing or decreasing)");
    return r->verdict;
  }
  if (starts_with(e->quantity, STEADY_PREFIX)) {
    rc = steady_value(e, run_dir, e->quantity + strlen(STEADY_PREFIX), &got, why, sizeof why);
  } else if (starts_with(e->quantity, HISTORY_PREFIX)) {
    rc = history_value(e, run_dir, e->quantity + strlen(HISTORY_PREFIX), &got, why, sizeof why);
  } else if (starts_with(e->quantity, SUMMARY_PREFIX)) {
    if (e->has_at) {
      snprintf(why, sizeof why, "summary values take no 'at'");
      rc = HFDEA_ERR_INPUT;
    } else {
      rc = summary_value(run_dir, e->quantity + strlen(SUMMARY_PREFIX), &got, why, sizeof why);
    }
  } else {
    snprintf(why, sizeof why, "unknown quantity (expected steady.<column>, history.<column>, "
             "sweep.<column> or summary.<key>)");
    rc = HFDEA_ERR_INPUT;
  }
  if (rc != HFDEA_OK) {
    set_error(r, file, e, why);
    return r->verdict;
  }
  double tol = 0.0;
  if (e->abs_tol >= 0.0) tol = e->abs_tol;
  if (e->rel_tol >= 0.0) tol = fmax(tol, e->rel_tol * fabs(e->value));
  if (e->abs_tol < 0.0 && e->rel_tol < 0.0) tol = HFDEA_CHECK_DEFAULT_REL_TOL * fabs(e->value);
  r->got = got;
  r->tolerance = tol;
  r->verdict = fabs(got - e->value) <= tol ? HFDEA_CHECK_PASS : HFDEA_CHECK_FAIL;
  return r->verdict;
}

/* ---- printing ------------------------------------------------------------------- */

/* " N": the SI unit the quantity's name carries after a space, "" for a
 * fraction (a strain) or a name without one. */
static const char *unit_of(const hfdea_expect *e) {
  const char *u = "";
  hfdea_column_dimension(e->quantity, &u);
  return u[0] ? u : NULL;
}

static void format_tolerance(const hfdea_expect *e, char *buf, size_t size) {
  const char *u = unit_of(e);
  if (e->rel_tol >= 0.0 && e->abs_tol >= 0.0)
    snprintf(buf, size, "± max(%g%s%s, %g%%)", e->abs_tol, u ? " " : "", u ? u : "",
             e->rel_tol * PERCENT);
  else if (e->rel_tol >= 0.0)
    snprintf(buf, size, "± %g%%", e->rel_tol * PERCENT);
  else if (e->abs_tol >= 0.0)
    snprintf(buf, size, "± %g%s%s", e->abs_tol, u ? " " : "", u ? u : "");
  else
    snprintf(buf, size, "± %g%% (default)", HFDEA_CHECK_DEFAULT_REL_TOL * PERCENT);
}

static void print_result(FILE *out, const char *file, const hfdea_expect *e,
                         const hfdea_check_result *r) {
  if (r->verdict == HFDEA_CHECK_ERROR) {
    fprintf(out, "ERROR %s\n", r->message);
    return;
  }
  char at[64] = "", tol[96];
  /* every number in SI with its unit (review: bare SI numbers) */
  const char *u = unit_of(e), *sp = u ? " " : "";
  if (!u) u = "";
  if (e->has_at)
    snprintf(at, sizeof at, " at %.10g %s", e->at,
             starts_with(e->quantity, HISTORY_PREFIX) ? "s" : "V");
  if (e->trend != HFDEA_TREND_NONE) {
    const char *dir = e->trend == HFDEA_TREND_INCREASING ? "increasing" : "decreasing";
    const char *what = starts_with(e->quantity, SWEEP_PREFIX) ? "runs"
                       : starts_with(e->quantity, STEADY_PREFIX) ? "levels" : "rows";
    if (r->verdict == HFDEA_CHECK_PASS)
      fprintf(out, "PASS %s:%d %s%s %s over %d %s (%.8g%s%s ... %.8g%s%s)\n", file,
              e->loc.line, e->quantity, at, dir, r->n_values, what, r->first, sp, u, r->last, sp,
              u);
    else
      fprintf(out, "FAIL %s:%d %s%s not %s over %d %s: value %d is %.8g%s%s after %.8g%s%s "
              "(%.8g%s%s ... %.8g%s%s)\n", file, e->loc.line, e->quantity, at, dir,
              r->n_values, what, r->broken_at + 1, r->after, sp, u, r->before, sp, u, r->first,
              sp, u, r->last, sp, u);
    return;
  }
  format_tolerance(e, tol, sizeof tol);
  fprintf(out, "%s %s:%d %s%s = %.8g%s%s (expected %.8g%s%s %s", r->verdict == HFDEA_CHECK_PASS
          ? "PASS" : "FAIL", file, e->loc.line, e->quantity, at, r->got, sp, u, e->value, sp, u,
          tol);
  if (r->verdict == HFDEA_CHECK_FAIL)
    fprintf(out, "; off by %.3g%s%s", fabs(r->got - e->value), sp, u);
  fprintf(out, ")\n");
}

/* ---- file lists ------------------------------------------------------------------ */

typedef struct file_list {
  char **name;
  int n, cap;
} file_list;

static int list_add(file_list *l, const char *name) {
  if (l->n == l->cap) {
    int cap = l->cap ? 2 * l->cap : FILE_LIST_INITIAL;
    char **p = realloc(l->name, sizeof *p * (size_t)cap);
    if (!p) return HFDEA_ERR_MEMORY;
    l->name = p;
    l->cap = cap;
  }
  size_t len = strlen(name) + 1;
  l->name[l->n] = malloc(len);
  if (!l->name[l->n]) return HFDEA_ERR_MEMORY;
  memcpy(l->name[l->n], name, len);
  l->n++;
  return HFDEA_OK;
}

static void list_free(file_list *l) {
  for (int i = 0; i < l->n; i++) free(l->name[i]);
  free(l->name);
  memset(l, 0, sizeof *l);
}

static int compare_names(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Append the *.yaml / *.yml files directly inside `dir`, sorted.  Returns the
 * count added or a negative status. */
static int add_directory(file_list *l, const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return HFDEA_ERR_IO;
  const int first = l->n;
  int rc = HFDEA_OK;
  const struct dirent *e;
  while (rc == HFDEA_OK && (e = readdir(d)) != NULL) {
    if (!ends_with(e->d_name, ".yaml") && !ends_with(e->d_name, ".yml")) continue;
    char path[TREE_PATH_LEN];
    struct stat st;
    snprintf(path, sizeof path, "%s%s%s", dir, ends_with(dir, "/") ? "" : "/", e->d_name);
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode)) rc = list_add(l, path);
  }
  closedir(d);
  if (rc != HFDEA_OK) return rc;
  if (l->n > first) /* an empty directory may leave the list unallocated */
    qsort(l->name + first, (size_t)(l->n - first), sizeof *l->name, compare_names);
  return l->n - first;
}

/* ---- run directories --------------------------------------------------------------- */

static int remove_tree(const char *path) {
  struct stat st;
  if (lstat(path, &st) != 0) return -1;
  if (!S_ISDIR(st.st_mode)) return unlink(path);
  DIR *d = opendir(path);
  if (!d) return -1;
  int rc = 0;
  const struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
    char child[TREE_PATH_LEN];
    snprintf(child, sizeof child, "%s/%s", path, e->d_name);
    if (remove_tree(child) != 0) rc = -1;
  }
  closedir(d);
  return rmdir(path) != 0 ? -1 : rc;
}

static int make_run_dir(const hfdea_check_options *o, const char *name, char *dir,
                        size_t size) {
  const char *base = o->work_directory;
  if (!base || !base[0]) base = getenv("TMPDIR");
  if (!base || !base[0]) base = DEFAULT_TEMP_DIR;
  if (o->work_directory && o->work_directory[0]) HFDEA_CALL(hfdea_output_mkdir(base));
  int len = snprintf(dir, size, "%s/%s%s-%s", base, RUN_DIR_STEM, name, MKDTEMP_SUFFIX);
  if (len < 0 || (size_t)len >= size)
    HFDEA_ERROR(HFDEA_ERR_IO, "run directory path too long under %s", base);
  if (!mkdtemp(dir))
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot create a run directory under %s: %s", base,
                strerror(errno));
  return HFDEA_OK;
}

/* ---- one scenario -------------------------------------------------------------------- */

typedef struct check_counts {
  int passed, failed;
} check_counts;

static int expects_exit_status(const hfdea_scenario *s) {
  for (int i = 0; i < hfdea_scenario_expect_count(s); i++)
    if (!strcmp(hfdea_scenario_expect(s, i)->quantity, EXIT_STATUS_QUANTITY)) return 1;
  return 0;
}

/* Load, run and check one file.  Returns HFDEA_OK, HFDEA_ERR_INPUT (the file
 * could not be loaded), HFDEA_ERR_IO (no run directory) or HFDEA_ERR_MEMORY. */
static int check_file(const char *file, const hfdea_check_options *o, FILE *out,
                      check_counts *k) {
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  if (!diag) return HFDEA_ERR_MEMORY;
  hfdea_scenario *s = NULL;
  int rc = hfdea_scenario_load(file, NULL, 0, &s, diag);
  if (rc != HFDEA_OK) {
    const int nd = hfdea_diagnostics_count(diag);
    if (nd > 0) {
      fprintf(out, "ERROR %s: invalid scenario (%d error%s):\n", file, nd, nd == 1 ? "" : "s");
      for (int i = 0; i < nd; i++) fprintf(out, "  %s\n", hfdea_diagnostics_message(diag, i));
    } else {
      fprintf(out, "ERROR %s: cannot load: %s\n", file, hfdea_error_message());
    }
    hfdea_error_clear();
    hfdea_diagnostics_free(&diag);
    k->failed++;
    return rc == HFDEA_ERR_MEMORY ? rc : HFDEA_ERR_INPUT;
  }
  hfdea_diagnostics_free(&diag);
  if (hfdea_scenario_expect_count(s) == 0) {
    fprintf(out, "SKIP %s: no expect: list\n", file);
    hfdea_scenario_free(&s);
    return HFDEA_OK;
  }
  char dir[TREE_PATH_LEN];
  rc = make_run_dir(o, s->name, dir, sizeof dir);
  if (rc != HFDEA_OK) {
    fprintf(out, "ERROR %s: %s\n", file, hfdea_error_message());
    hfdea_error_clear();
    hfdea_scenario_free(&s);
    k->failed++;
    return rc;
  }
  fprintf(out, "RUN  %s: %s (%s, %s)%s%s\n", file, s->name, hfdea_study_name(s->study),
          hfdea_model_name(s->model), o->keep ? " -> " : "", o->keep ? dir : "");
  fflush(out);
  if (!o->plots) s->output.plots = 0;
  hfdea_run_options ro;
  memset(&ro, 0, sizeof ro);
  ro.output_directory = dir;
  ro.quiet = !o->verbose;
  ro.progress = 0;
  const int st = hfdea_study_run(s, &ro);
  int evaluate = 1;
  if (st != HFDEA_OK) {
    const int code = hfdea_status_exit_code(st);
    char message[HFDEA_CHECK_WHY_LEN];
    snprintf(message, sizeof message, "%s", hfdea_error_message());
    if (o->verbose) hfdea_error_print(out);
    hfdea_error_clear();
    if (code == HFDEA_EXIT_STOPPED && expects_exit_status(s)) {
      fprintf(out, "STOP %s: the run stopped (exit %d): %s; checking the outputs written so "
              "far\n", file, code, message);
    } else if (code == HFDEA_EXIT_STOPPED) {
      fprintf(out, "FAIL %s: the run stopped (exit %d): %s; checking the outputs written so "
              "far (expect summary.exit_status to make the stop part of the test)\n", file,
              code, message);
      k->failed++;
    } else {
      fprintf(out, "ERROR %s: the run failed (exit %d, %s): %s\n", file, code,
              hfdea_status_name(st), message);
      k->failed++;
      evaluate = 0;
    }
  }
  for (int i = 0; evaluate && i < hfdea_scenario_expect_count(s); i++) {
    const hfdea_expect *e = hfdea_scenario_expect(s, i);
    hfdea_check_result r;
    hfdea_check_expectation(e, file, dir, &r);
    print_result(out, file, e, &r);
    if (r.verdict == HFDEA_CHECK_PASS)
      k->passed++;
    else
      k->failed++;
  }
  if (!o->keep && remove_tree(dir) != 0)
    fprintf(out, "note: could not remove the run directory %s\n", dir);
  fflush(out);
  hfdea_scenario_free(&s);
  return HFDEA_OK;
}

/* ---- all paths --------------------------------------------------------------------------- */

int hfdea_check_run(const char *const *paths, int n, const hfdea_check_options *options,
                    FILE *out, int *passed, int *failed) {
  hfdea_check_options defaults;
  memset(&defaults, 0, sizeof defaults);
  const hfdea_check_options *o = options ? options : &defaults;
  check_counts k = {0, 0};
  file_list files = {NULL, 0, 0};
  int status = HFDEA_OK;
  for (int i = 0; i < n && status != HFDEA_ERR_MEMORY; i++) {
    struct stat st;
    if (stat(paths[i], &st) != 0) {
      fprintf(out, "ERROR %s: cannot read: %s\n", paths[i], strerror(errno));
      k.failed++;
      status = HFDEA_ERR_INPUT;
    } else if (S_ISDIR(st.st_mode)) {
      int added = add_directory(&files, paths[i]);
      if (added == HFDEA_ERR_MEMORY) {
        status = HFDEA_ERR_MEMORY;
      } else if (added <= 0) {
        fprintf(out, "ERROR %s: %s\n", paths[i], added < 0 ? "cannot read the directory"
                : "no scenario files (*.yaml, *.yml) in this directory");
        k.failed++;
        status = HFDEA_ERR_INPUT;
      }
    } else if (list_add(&files, paths[i]) != HFDEA_OK) {
      status = HFDEA_ERR_MEMORY;
    }
  }
  if (n <= 0) {
    fprintf(out, "ERROR no scenario file or directory given\n");
    k.failed++;
    status = HFDEA_ERR_INPUT;
  }
  for (int i = 0; i < files.n && status != HFDEA_ERR_MEMORY; i++) {
    int rc = check_file(files.name[i], o, out, &k);
    if (rc == HFDEA_ERR_MEMORY || (rc != HFDEA_OK && status == HFDEA_OK)) status = rc;
  }
  list_free(&files);
  fprintf(out, "%d passed, %d failed\n", k.passed, k.failed);
  fflush(out);
  if (passed) *passed = k.passed;
  if (failed) *failed = k.failed;
  return status;
}
