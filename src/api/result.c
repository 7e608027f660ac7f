/* The result handle of a run (include/hfdea/run.h): a thin read-only face
 * over the store the run directory kept (output/out_table.h), so the
 * numbers a caller reads are the very rows the studies wrote, not a copy
 * made afterwards.  A sweep's points are results too, each a view of its
 * child store; only the top result owns the store. */
#include <stdlib.h>
#include <string.h>

#include "api/result_impl.h"
#include "hfdea/status.h"
#include "output/schema.h"

/* The file name suffix a table's name drops ("history.csv" -> "history"). */
static const char TABLE_SUFFIX[] = ".csv";
enum { TABLE_NAME = 256 };

struct hfdea_result {
  int status;
  char *message;
  hfdea_out_store *store;      /* owned (top result) or NULL (a sub-run)   */
  const hfdea_out_store *view; /* what this result reads                   */
  char *scenario_yaml;         /* the resolved scenario, or NULL (sub-run) */
  char *event_type, *event_message; /* NULL: no event                       */
  int n_runs;
  hfdea_result **runs;
};

static char *copy_or_null(const char *text) { return text ? strdup(text) : NULL; }

/* A view of one store and, recursively, of its children. */
static hfdea_result *view_of(const hfdea_out_store *st) {
  hfdea_result *r = calloc(1, sizeof *r);
  if (!r) return NULL;
  r->view = st;
  r->message = strdup("");
  const int n = hfdea_out_store_child_count(st);
  r->runs = n ? calloc((size_t)n, sizeof *r->runs) : NULL;
  int ok = r->message && (n == 0 || r->runs);
  for (int i = 0; ok && i < n; i++) {
    r->runs[i] = view_of(hfdea_out_store_child(st, i));
    ok = r->runs[i] != NULL;
    r->n_runs = i + 1;
  }
  if (!ok) hfdea_result_free(&r);
  return r;
}

int hfdea_result_create(hfdea_out_store **store, const hfdea_result_info *info,
                        hfdea_result **out) {
  *out = NULL;
  hfdea_result *r = view_of(*store);
  if (!r) {
    hfdea_out_store_free(store);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "run result");
  }
  r->store = *store;
  *store = NULL;
  r->status = info->status;
  free(r->message);
  r->message = strdup(info->message ? info->message : "");
  r->scenario_yaml = copy_or_null(info->scenario_yaml);
  const int event = info->event_type && info->event_type[0];
  if (event) {
    r->event_type = strdup(info->event_type);
    r->event_message = strdup(info->event_message ? info->event_message : "");
  }
  if (!r->message || (info->scenario_yaml && !r->scenario_yaml) ||
      (event && (!r->event_type || !r->event_message))) {
    hfdea_result_free(&r);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "run result");
  }
  *out = r;
  return HFDEA_OK;
}

int hfdea_result_status(const hfdea_result *r) { return r->status; }
const char *hfdea_result_message(const hfdea_result *r) { return r->message; }

int hfdea_result_table_count(const hfdea_result *r) {
  return hfdea_out_store_table_count(r->view);
}

const hfdea_result_table *hfdea_result_table_at(const hfdea_result *r, int i) {
  return hfdea_out_store_table_at(r->view, i);
}

const hfdea_result_table *hfdea_result_table_find(const hfdea_result *r, const char *name) {
  char rel[TABLE_NAME];
  const size_t n = strlen(name), ns = sizeof TABLE_SUFFIX - 1;
  const int has_suffix = n > ns && !strcmp(name + n - ns, TABLE_SUFFIX);
  if (snprintf(rel, sizeof rel, "%s%s", name, has_suffix ? "" : TABLE_SUFFIX) >= (int)sizeof rel)
    return NULL;
  return hfdea_out_store_table(r->view, rel);
}

const char *hfdea_result_table_name(const hfdea_result_table *t) {
  /* the file name without its suffix, kept beside it by the table */
  return hfdea_out_table_title(t);
}

int hfdea_result_table_columns(const hfdea_result_table *t) { return hfdea_out_table_columns(t); }
long hfdea_result_table_rows(const hfdea_result_table *t) { return hfdea_out_table_rows(t); }

const char *hfdea_result_table_column(const hfdea_result_table *t, int c) {
  return hfdea_out_table_name(t, c);
}

const char *hfdea_result_table_unit(const hfdea_result_table *t, int c) {
  return hfdea_out_table_unit(t, c);
}

int hfdea_result_table_column_index(const hfdea_result_table *t, const char *name) {
  for (int c = 0; c < hfdea_out_table_columns(t); c++)
    if (!strcmp(hfdea_out_table_name(t, c), name)) return c;
  return -1;
}

const double *hfdea_result_table_data(const hfdea_result_table *t) {
  return hfdea_out_table_data(t);
}

const char *hfdea_result_table_text(const hfdea_result_table *t, int c, long row) {
  return hfdea_out_table_text(t, c, row);
}

const char *hfdea_result_summary_json(const hfdea_result *r) {
  return hfdea_out_store_text(r->view, HFDEA_FILE_SUMMARY, NULL);
}

int hfdea_result_event_count(const hfdea_result *r) { return r->event_type ? 1 : 0; }

const char *hfdea_result_event_type(const hfdea_result *r, int i) {
  return i == 0 ? r->event_type : NULL;
}

const char *hfdea_result_event_message(const hfdea_result *r, int i) {
  return i == 0 ? r->event_message : NULL;
}

const char *hfdea_result_scenario_yaml(const hfdea_result *r) { return r->scenario_yaml; }

int hfdea_result_run_count(const hfdea_result *r) { return r->n_runs; }

const char *hfdea_result_run_name(const hfdea_result *r, int i) {
  return hfdea_out_store_child_name(r->view, i);
}

const hfdea_result *hfdea_result_run(const hfdea_result *r, int i) {
  return i >= 0 && i < r->n_runs ? r->runs[i] : NULL;
}

void hfdea_result_free(hfdea_result **pr) {
  if (!pr || !*pr) return;
  hfdea_result *r = *pr;
  for (int i = 0; i < r->n_runs; i++) hfdea_result_free(&r->runs[i]);
  free(r->runs);
  free(r->message);
  free(r->scenario_yaml);
  free(r->event_type);
  free(r->event_message);
  hfdea_out_store_free(&r->store);
  free(r);
  *pr = NULL;
}
