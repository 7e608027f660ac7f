/* The one table object every table of a run goes through (history, steady,
 * bode, sweep), and the store that keeps a run's tables and documents in
 * memory.
 *
 * Why one object: a run's tables used to exist only as CSV files, and
 * everything that needed them again (the settle report, the step response
 * in summary.json, a sweep gathering its points, the plots) read the files
 * back.  A caller of the library (Python, a thread pool) wants the numbers
 * without files.  So a table is named columns with units and rows of
 * doubles; the run directory (rundir.h) streams each row to its CSV file
 * when the run has files, and/or appends it to the table's rows when the
 * run keeps its results in memory (or, with files, to read the table back
 * without parsing it: rundir_table.c), and reads a table back from the rows
 * when it has them, else from the file.
 *
 * The kept rows are the numbers the CSV file holds, exactly: the file
 * writes every number with %.17g (which reads back to the same double), a
 * zero as `0` (so -0 is kept as +0) and a non-finite value as `nan` (kept
 * as NaN); a text column (bode.csv's method) reads back as NaN and its
 * strings are kept beside the rows.  So whatever reads a kept table sees
 * what it would have read from the file, and the in-memory results of a
 * run equal its files to the last digit.
 *
 * The store holds the tables by name ("history.csv"), whole documents by
 * name ("summary.json": its JSON text) and the stores of sub-runs (a
 * sweep's points, by folder name), in the order they were made.  Not
 * thread-safe: one run, one thread (different runs have different stores). */
#ifndef HFDEA_OUTPUT_OUT_TABLE_H
#define HFDEA_OUTPUT_OUT_TABLE_H

#include <stddef.h>

#include "output/output.h"

/* The columns of a table: names (the CSV header) and their units.
 * units[c] is the SI unit of column c as text ("s", "V", "m/s", "C/m^2"),
 * "1" for a dimensionless number, "" for text (text_column). */
typedef struct hfdea_table_spec {
  const char *const *names;  /* n_columns names                        */
  const char *const *units;  /* n_columns units (NULL: all "1")       */
  int n_columns;
  int text_column;           /* index of the text column, or -1        */
} hfdea_table_spec;

typedef struct hfdea_out_table hfdea_out_table;

/* A new table with the columns of `spec` (copied) and no rows.
 *   rel   in   its file name in the run directory ("history.csv"; copied)
 *   keep  in   1: keep the rows in memory; 0: only the columns
 *   out   out  the table (hfdea_out_table_free) */
int hfdea_out_table_create(const char *rel, const hfdea_table_spec *spec, int keep,
                           hfdea_out_table **out);

/* Attach the CSV writer the rows are streamed to (ownership passes to the
 * table, which closes it in hfdea_out_table_close_csv).
 *   csv    in  the writer, NULL: no file
 *   whole  in  1: it writes a temporary that the run directory renames into
 *              place when the table is closed (rundir.h); 0: the file itself */
void hfdea_out_table_set_csv(hfdea_out_table *t, hfdea_csv *csv, int whole);
/* 1 if the table's file is written whole (set_csv). */
int hfdea_out_table_whole(const hfdea_out_table *t);
/* 1 if the table keeps its rows (create's keep). */
int hfdea_out_table_keeps(const hfdea_out_table *t);

/* Its file writes a NaN as an empty cell (points.csv: "no value") instead
 * of `nan`; both read back as NaN, which is what the kept rows hold. */
void hfdea_out_table_blank_nan(hfdea_out_table *t);

/* Append one row: written to the CSV file (if any) and kept (if keeping).
 *   values  in  n_columns numbers (the text column's entry is ignored)
 *   text    in  the text column's cell (NULL if the table has none) */
int hfdea_out_table_row(hfdea_out_table *t, const double *values, const char *text);

/* Close the CSV writer (if any); the kept rows stay.  HFDEA_ERR_IO if the
 * close fails. */
int hfdea_out_table_close_csv(hfdea_out_table *t);

/* Its file name ("history.csv"), its name ("history": the file name without
 * its last suffix), size, columns and rows (owned by t). */
const char *hfdea_out_table_rel(const hfdea_out_table *t);
const char *hfdea_out_table_title(const hfdea_out_table *t);
int hfdea_out_table_columns(const hfdea_out_table *t);
long hfdea_out_table_rows(const hfdea_out_table *t);
const char *hfdea_out_table_name(const hfdea_out_table *t, int column);
const char *hfdea_out_table_unit(const hfdea_out_table *t, int column);
/* 1 if column c is the text column. */
int hfdea_out_table_is_text(const hfdea_out_table *t, int column);
/* The kept rows, row-major (rows x columns; NaN in the text column), or
 * NULL when there are none. */
const double *hfdea_out_table_data(const hfdea_out_table *t);
/* The text cell of a kept row (NULL: not the text column or no such row). */
const char *hfdea_out_table_text(const hfdea_out_table *t, int column, long row);

/* A copy of the kept table as the reader of its CSV file would give it
 * (hfdea_table_read): names and rows.  HFDEA_ERR_MEMORY. */
int hfdea_out_table_copy(const hfdea_out_table *t, hfdea_table *out);

/* Free the table (closing a CSV writer still attached); *t = NULL. NULL-safe. */
void hfdea_out_table_free(hfdea_out_table **t);

/* ---- the store of a run ------------------------------------------------- */

typedef struct hfdea_out_store hfdea_out_store;

/* A new empty store (NULL when out of memory). */
hfdea_out_store *hfdea_out_store_create(void);

/* Keep table t (ownership passes to the store; a table of the same name
 * kept before is replaced: a run that rewrites a table). */
int hfdea_out_store_add_table(hfdea_out_store *st, hfdea_out_table *t);

/* Keep the document `rel` (its text, n bytes, copied; replaces one of the
 * same name). */
int hfdea_out_store_add_text(hfdea_out_store *st, const char *rel, const char *text, size_t n);

/* Keep the store of sub-run `rel` (ownership passes; *child = NULL; one of
 * the same name kept before is replaced: a folder run again). */
int hfdea_out_store_add_child(hfdea_out_store *st, const char *rel, hfdea_out_store **child);

/* Move every sub-run's store of src (NULL-safe) into dst (a sweep's points
 * run under another view of its directory).  HFDEA_ERR_MEMORY. */
int hfdea_out_store_take_children(hfdea_out_store *dst, hfdea_out_store *src);

/* Drop and free the kept table named `rel`, if any (st NULL-safe). */
void hfdea_out_store_remove_table(hfdea_out_store *st, const char *rel);

/* The kept table named `rel` ("history.csv"), or NULL. */
const hfdea_out_table *hfdea_out_store_table(const hfdea_out_store *st, const char *rel);
/* The number of kept tables and the i-th (in the order they were made). */
int hfdea_out_store_table_count(const hfdea_out_store *st);
const hfdea_out_table *hfdea_out_store_table_at(const hfdea_out_store *st, int i);

/* The kept document `rel` and its length, or NULL. */
const char *hfdea_out_store_text(const hfdea_out_store *st, const char *rel, size_t *n);

/* The number of sub-runs, the i-th one's name and store. */
int hfdea_out_store_child_count(const hfdea_out_store *st);
const char *hfdea_out_store_child_name(const hfdea_out_store *st, int i);
const hfdea_out_store *hfdea_out_store_child(const hfdea_out_store *st, int i);

/* Free the store and everything in it; *st = NULL.  NULL-safe. */
void hfdea_out_store_free(hfdea_out_store **st);

#endif /* HFDEA_OUTPUT_OUT_TABLE_H */
