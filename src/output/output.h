/* Output files: the output directory, CSV tables written and flushed a whole
 * row at a time (a killed run leaves a valid file), and a small JSON writer
 * for summary.json (written to a temporary file and renamed into place). */
#ifndef HFDEA_OUTPUT_H
#define HFDEA_OUTPUT_H

#include <stdio.h>

/* Create `path` and its parents (like mkdir -p).  HFDEA_ERR_IO on failure. */
int hfdea_output_mkdir(const char *path);

/* Join directory and file name into `out` (size `n`). HFDEA_ERR_IO if too long. */
int hfdea_output_path(char *out, size_t n, const char *dir, const char *file);

/* ---- CSV --------------------------------------------------------------- */
typedef struct hfdea_csv hfdea_csv;

/* Create (truncate) `path` and write the header row.
 *   columns   in   n_columns column names
 *   out       out  writer (hfdea_csv_close) */
int hfdea_csv_open(const char *path, const char *const *columns, int n_columns, hfdea_csv **out);

/* Continue a table an interrupted run wrote: keep its header (which must be
 * `columns`) and its first `keep_rows` complete rows, drop the rest (written
 * to a temporary file and renamed into place), and append from there.
 * HFDEA_ERR_INPUT if the file is missing, has another header or fewer rows. */
int hfdea_csv_resume(const char *path, const char *const *columns, int n_columns, long keep_rows,
                     hfdea_csv **out);

/* Append one row of numbers (`%.17g`, C locale) and flush it. */
int hfdea_csv_row(hfdea_csv *c, const double *values);

/* Append one row whose `text_column` is a string and the others numbers. */
int hfdea_csv_row_text(hfdea_csv *c, const double *values, int text_column, const char *text);

/* From now on write a NaN as an empty cell instead of "nan" (a table where
 * empty means "not reached", such as a sweep's points.csv). */
void hfdea_csv_blank_nan(hfdea_csv *c);

/* Close and free `*c` (may be NULL); sets it to NULL. HFDEA_ERR_IO if the close fails. */
int hfdea_csv_close(hfdea_csv **c);

/* ---- reading tables back ---------------------------------------------- */
typedef struct hfdea_table {
  int n_columns, n_rows;
  char **names;   /* n_columns header names                   */
  double *data;   /* n_rows x n_columns, row-major; NaN if not a number */
} hfdea_table;

/* Read a CSV file with a header row.  HFDEA_ERR_IO if unreadable. */
int hfdea_table_read(const char *path, hfdea_table *t);
/* Index of the named column or -1. */
int hfdea_table_column(const hfdea_table *t, const char *name);
/* New array (free()) with a column times `scale`, or NULL if absent. */
double *hfdea_table_copy_column(const hfdea_table *t, const char *name, double scale);
void hfdea_table_free(hfdea_table *t);

/* ---- JSON -------------------------------------------------------------- */
/* The one writer of every JSON file (json.c says the style).  Call key()
 * then one value call (or object()/array() ... close) inside an object, and
 * value calls alone inside an array; separators and indentation come by
 * themselves. */
enum { HFDEA_JSON_MAX_DEPTH = 32 };
typedef struct hfdea_json {
  FILE *f;
  int depth;
  int after_key;                     /* a key was written: its value follows  */
  int first[HFDEA_JSON_MAX_DEPTH];   /* no member written yet at this depth   */
  int array[HFDEA_JSON_MAX_DEPTH];   /* the container at this depth is [ ]    */
  int nested[HFDEA_JSON_MAX_DEPTH];  /* ... and holds a container: one per line */
} hfdea_json;

void hfdea_json_begin(hfdea_json *j, FILE *f);           /* opens the top object */
/* Open an object that sits `depth` levels deep in an enclosing document
 * written by someone else (its members are indented depth + 1 levels);
 * close it with hfdea_json_close_object. */
void hfdea_json_begin_at(hfdea_json *j, FILE *f, int depth);
void hfdea_json_key(hfdea_json *j, const char *key);    /* then a value call     */
void hfdea_json_object(hfdea_json *j);                  /* opens a nested object */
void hfdea_json_array(hfdea_json *j);
void hfdea_json_close_object(hfdea_json *j);
void hfdea_json_close_array(hfdea_json *j);
void hfdea_json_number(hfdea_json *j, double v);        /* null for NaN/inf      */
void hfdea_json_integer(hfdea_json *j, long long v);
void hfdea_json_string(hfdea_json *j, const char *s);
void hfdea_json_bool(hfdea_json *j, int v);
void hfdea_json_null(hfdea_json *j);
void hfdea_json_end(hfdea_json *j);                     /* closes the top object */

/* Write `path` atomically: `write(f, ctx)` fills a temporary file that is then
 * renamed over `path`. */
int hfdea_output_write_atomic(const char *path, int (*write)(FILE *f, void *ctx), void *ctx);

#endif
