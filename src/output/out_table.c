/* The table object and the store of a run (out_table.h).  Rows are kept in
 * one growing row-major array (doubling), each number as its CSV file
 * would read back (see the header: +0 for any zero, NaN for a non-finite
 * value or a text cell), and a text column's strings in an array beside. */
#include "output/out_table.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"

enum { FIRST_ROWS = 64 }; /* rows allocated for a table's first row */

struct hfdea_out_table {
  char *rel, *title;
  int n_columns, text_column, keep;
  int whole;         /* the file is a temporary renamed into place */
  char **names, **units;
  long n_rows, cap_rows;
  double *data;      /* n_rows x n_columns                 */
  char **texts;      /* n_rows text cells (text_column >= 0) */
  hfdea_csv *csv;    /* the file the rows go to, or NULL    */
};

int hfdea_out_table_create(const char *rel, const hfdea_table_spec *spec, int keep,
                           hfdea_out_table **out) {
  *out = NULL;
  hfdea_out_table *t = calloc(1, sizeof *t);
  if (!t) HFDEA_ERROR(HFDEA_ERR_MEMORY, "table %s", rel);
  t->n_columns = spec->n_columns;
  t->text_column = spec->text_column;
  t->keep = keep;
  t->rel = strdup(rel);
  t->title = strdup(rel);
  char *dot = t->title ? strrchr(t->title, '.') : NULL;
  if (dot && dot != t->title) *dot = '\0';
  t->names = calloc((size_t)spec->n_columns, sizeof *t->names);
  t->units = calloc((size_t)spec->n_columns, sizeof *t->units);
  int ok = t->rel && t->title && t->names && t->units;
  for (int c = 0; ok && c < spec->n_columns; c++) {
    const char *unit = c == spec->text_column ? "" : spec->units ? spec->units[c] : "1";
    t->names[c] = strdup(spec->names[c]);
    t->units[c] = strdup(unit);
    ok = t->names[c] && t->units[c];
  }
  if (!ok) {
    hfdea_out_table_free(&t);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "table %s", rel);
  }
  *out = t;
  return HFDEA_OK;
}

void hfdea_out_table_set_csv(hfdea_out_table *t, hfdea_csv *csv, int whole) {
  t->csv = csv;
  t->whole = whole;
}

int hfdea_out_table_whole(const hfdea_out_table *t) { return t->whole; }

int hfdea_out_table_keeps(const hfdea_out_table *t) { return t->keep; }

void hfdea_out_table_blank_nan(hfdea_out_table *t) {
  if (t->csv) hfdea_csv_blank_nan(t->csv);
}

/* Room for one more kept row. */
static int grow(hfdea_out_table *t) {
  if (t->n_rows < t->cap_rows) return HFDEA_OK;
  const long cap = t->cap_rows ? 2 * t->cap_rows : FIRST_ROWS;
  double *d = realloc(t->data, sizeof(double) * (size_t)cap * (size_t)t->n_columns);
  if (!d) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%ld rows of %s", cap, t->rel);
  t->data = d;
  if (t->text_column >= 0) {
    char **x = realloc(t->texts, sizeof *x * (size_t)cap);
    if (!x) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%ld rows of %s", cap, t->rel);
    t->texts = x;
  }
  t->cap_rows = cap;
  return HFDEA_OK;
}

int hfdea_out_table_row(hfdea_out_table *t, const double *values, const char *text) {
  if (t->csv) {
    if (t->text_column >= 0)
      HFDEA_CALL(hfdea_csv_row_text(t->csv, values, t->text_column, text ? text : ""));
    else HFDEA_CALL(hfdea_csv_row(t->csv, values));
  }
  if (!t->keep) return HFDEA_OK;
  HFDEA_CALL(grow(t));
  double *row = t->data + (size_t)t->n_rows * (size_t)t->n_columns;
  for (int c = 0; c < t->n_columns; c++) {
    const double v = values[c];
    /* what the file reads back: `0` for either zero, `nan` for any non-finite value */
    row[c] = c == t->text_column || !isfinite(v) ? NAN : v == 0.0 ? 0.0 : v;
  }
  if (t->text_column >= 0) {
    t->texts[t->n_rows] = strdup(text ? text : "");
    if (!t->texts[t->n_rows]) HFDEA_ERROR(HFDEA_ERR_MEMORY, "a text cell of %s", t->rel);
  }
  t->n_rows++;
  return HFDEA_OK;
}

int hfdea_out_table_close_csv(hfdea_out_table *t) { return hfdea_csv_close(&t->csv); }

const char *hfdea_out_table_rel(const hfdea_out_table *t) { return t->rel; }
const char *hfdea_out_table_title(const hfdea_out_table *t) { return t->title; }
int hfdea_out_table_columns(const hfdea_out_table *t) { return t->n_columns; }
long hfdea_out_table_rows(const hfdea_out_table *t) { return t->n_rows; }

const char *hfdea_out_table_name(const hfdea_out_table *t, int column) {
  return column >= 0 && column < t->n_columns ? t->names[column] : NULL;
}

const char *hfdea_out_table_unit(const hfdea_out_table *t, int column) {
  return column >= 0 && column < t->n_columns ? t->units[column] : NULL;
}

int hfdea_out_table_is_text(const hfdea_out_table *t, int column) {
  return column >= 0 && column == t->text_column;
}

const double *hfdea_out_table_data(const hfdea_out_table *t) {
  return t->n_rows > 0 ? t->data : NULL;
}

const char *hfdea_out_table_text(const hfdea_out_table *t, int column, long row) {
  if (column != t->text_column || column < 0 || row < 0 || row >= t->n_rows) return NULL;
  return t->texts[row];
}

int hfdea_out_table_copy(const hfdea_out_table *t, hfdea_table *out) {
  memset(out, 0, sizeof *out);
  out->names = calloc((size_t)t->n_columns, sizeof *out->names);
  const size_t values = (size_t)t->n_rows * (size_t)t->n_columns;
  out->data = values ? malloc(sizeof(double) * values) : NULL;
  int ok = out->names && (values == 0 || out->data);
  for (int c = 0; ok && c < t->n_columns; c++) {
    out->names[c] = strdup(t->names[c]);
    ok = out->names[c] != NULL;
    if (ok) out->n_columns = c + 1;
  }
  if (!ok) {
    hfdea_table_free(out);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "a copy of %s", t->rel);
  }
  if (values) memcpy(out->data, t->data, sizeof(double) * values);
  out->n_rows = (int)t->n_rows;
  return HFDEA_OK;
}

void hfdea_out_table_free(hfdea_out_table **pt) {
  if (!pt || !*pt) return;
  hfdea_out_table *t = *pt;
  hfdea_csv_close(&t->csv);
  for (int c = 0; c < t->n_columns; c++) {
    if (t->names) free(t->names[c]);
    if (t->units) free(t->units[c]);
  }
  for (long r = 0; t->texts && r < t->n_rows; r++) free(t->texts[r]);
  free(t->names);
  free(t->units);
  free(t->texts);
  free(t->data);
  free(t->rel);
  free(t->title);
  free(t);
  *pt = NULL;
}

/* ---- the store ------------------------------------------------------------ */

typedef struct kept_text {
  char *rel;
  char *text;
  size_t n;
} kept_text;

typedef struct kept_child {
  char *rel;
  hfdea_out_store *store;
} kept_child;

struct hfdea_out_store {
  hfdea_out_table **tables;
  int n_tables, cap_tables;
  kept_text *texts;
  int n_texts, cap_texts;
  kept_child *children;
  int n_children, cap_children;
};

hfdea_out_store *hfdea_out_store_create(void) { return calloc(1, sizeof(hfdea_out_store)); }

/* Room for one more item in an array of `size`-byte items. */
static int room(void **items, int n, int *cap, size_t size) {
  if (n < *cap) return HFDEA_OK;
  const int c = *cap ? 2 * *cap : 4;
  void *p = realloc(*items, size * (size_t)c);
  if (!p) HFDEA_ERROR(HFDEA_ERR_MEMORY, "the run's kept results");
  *items = p;
  *cap = c;
  return HFDEA_OK;
}

int hfdea_out_store_add_table(hfdea_out_store *st, hfdea_out_table *t) {
  for (int i = 0; i < st->n_tables; i++)
    if (!strcmp(st->tables[i]->rel, t->rel)) {
      hfdea_out_table_free(&st->tables[i]);
      st->tables[i] = t;
      return HFDEA_OK;
    }
  const int rc = room((void **)&st->tables, st->n_tables, &st->cap_tables, sizeof *st->tables);
  if (rc != HFDEA_OK) {
    hfdea_out_table_free(&t);
    return rc;
  }
  st->tables[st->n_tables++] = t;
  return HFDEA_OK;
}

int hfdea_out_store_add_text(hfdea_out_store *st, const char *rel, const char *text, size_t n) {
  char *copy = malloc(n + 1);
  if (!copy) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%zu bytes of %s", n, rel);
  memcpy(copy, text, n);
  copy[n] = '\0';
  for (int i = 0; i < st->n_texts; i++)
    if (!strcmp(st->texts[i].rel, rel)) {
      free(st->texts[i].text);
      st->texts[i].text = copy;
      st->texts[i].n = n;
      return HFDEA_OK;
    }
  char *name = strdup(rel);
  if (!name || room((void **)&st->texts, st->n_texts, &st->cap_texts, sizeof *st->texts)) {
    free(name);
    free(copy);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s", rel);
  }
  st->texts[st->n_texts++] = (kept_text){name, copy, n};
  return HFDEA_OK;
}

int hfdea_out_store_add_child(hfdea_out_store *st, const char *rel, hfdea_out_store **child) {
  for (int i = 0; i < st->n_children; i++)
    if (!strcmp(st->children[i].rel, rel)) { /* a folder run again (an evaluation's) */
      hfdea_out_store_free(&st->children[i].store);
      st->children[i].store = *child;
      *child = NULL;
      return HFDEA_OK;
    }
  char *name = strdup(rel);
  if (!name ||
      room((void **)&st->children, st->n_children, &st->cap_children, sizeof *st->children)) {
    free(name);
    hfdea_out_store_free(child);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "the results of %s", rel);
  }
  st->children[st->n_children++] = (kept_child){name, *child};
  *child = NULL;
  return HFDEA_OK;
}

int hfdea_out_store_take_children(hfdea_out_store *dst, hfdea_out_store *src) {
  int rc = HFDEA_OK;
  for (int i = 0; src && i < src->n_children && rc == HFDEA_OK; i++)
    rc = hfdea_out_store_add_child(dst, src->children[i].rel, &src->children[i].store);
  return rc;
}

void hfdea_out_store_remove_table(hfdea_out_store *st, const char *rel) {
  for (int i = 0; st && i < st->n_tables; i++)
    if (!strcmp(st->tables[i]->rel, rel)) {
      hfdea_out_table_free(&st->tables[i]);
      memmove(st->tables + i, st->tables + i + 1,
              sizeof *st->tables * (size_t)(st->n_tables - i - 1));
      st->n_tables--;
      return;
    }
}

const hfdea_out_table *hfdea_out_store_table(const hfdea_out_store *st, const char *rel) {
  for (int i = 0; st && i < st->n_tables; i++)
    if (!strcmp(st->tables[i]->rel, rel)) return st->tables[i];
  return NULL;
}

int hfdea_out_store_table_count(const hfdea_out_store *st) { return st ? st->n_tables : 0; }

const hfdea_out_table *hfdea_out_store_table_at(const hfdea_out_store *st, int i) {
  return st && i >= 0 && i < st->n_tables ? st->tables[i] : NULL;
}

const char *hfdea_out_store_text(const hfdea_out_store *st, const char *rel, size_t *n) {
  for (int i = 0; st && i < st->n_texts; i++)
    if (!strcmp(st->texts[i].rel, rel)) {
      if (n) *n = st->texts[i].n;
      return st->texts[i].text;
    }
  if (n) *n = 0;
  return NULL;
}

int hfdea_out_store_child_count(const hfdea_out_store *st) { return st ? st->n_children : 0; }

const char *hfdea_out_store_child_name(const hfdea_out_store *st, int i) {
  return st && i >= 0 && i < st->n_children ? st->children[i].rel : NULL;
}

const hfdea_out_store *hfdea_out_store_child(const hfdea_out_store *st, int i) {
  return st && i >= 0 && i < st->n_children ? st->children[i].store : NULL;
}

void hfdea_out_store_free(hfdea_out_store **pst) {
  if (!pst || !*pst) return;
  hfdea_out_store *st = *pst;
  for (int i = 0; i < st->n_tables; i++) hfdea_out_table_free(&st->tables[i]);
  for (int i = 0; i < st->n_texts; i++) {
    free(st->texts[i].rel);
    free(st->texts[i].text);
  }
  for (int i = 0; i < st->n_children; i++) {
    free(st->children[i].rel);
    hfdea_out_store_free(&st->children[i].store);
  }
  free(st->tables);
  free(st->texts);
  free(st->children);
  free(st);
  *pst = NULL;
}
