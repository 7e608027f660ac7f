/* Reading hfdea's own CSV tables back (plots, comparisons): a header row of
 * names and rows of numbers; a non-numeric cell reads as NaN. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/output.h"

enum { CSV_LINE_MAX = 1 << 16 };

void hfdea_table_free(hfdea_table *t) {
  for (int c = 0; c < t->n_columns; c++) free(t->names[c]);
  free(t->names);
  free(t->data);
  memset(t, 0, sizeof *t);
}

static int split_header(hfdea_table *t, char *line) {
  /* at most one name more than separators: count every character the
   * tokenizer splits at, not only the commas (a '\r' inside the header) */
  int n = 1;
  for (char *c = line; *c; c++) n += *c == ',' || *c == '\r' || *c == '\n';
  t->names = calloc((size_t)n, sizeof(char *));
  if (!t->names) HFDEA_ERROR(HFDEA_ERR_MEMORY, "csv header");
  char *save = NULL;
  for (char *tok = strtok_r(line, ",\r\n", &save); tok; tok = strtok_r(NULL, ",\r\n", &save)) {
    while (*tok == ' ') tok++;
    t->names[t->n_columns] = strdup(tok);
    if (!t->names[t->n_columns]) HFDEA_ERROR(HFDEA_ERR_MEMORY, "csv header");
    t->n_columns++;
  }
  return HFDEA_OK;
}

int hfdea_table_read(const char *path, hfdea_table *t) {
  memset(t, 0, sizeof *t);
  FILE *f = fopen(path, "r");
  if (!f) HFDEA_ERROR(HFDEA_ERR_IO, "cannot read %s: %s", path, strerror(errno));
  char *line = malloc(CSV_LINE_MAX);
  int rc = line ? HFDEA_OK : HFDEA_ERR_MEMORY;
  if (rc == HFDEA_OK && fgets(line, CSV_LINE_MAX, f)) rc = split_header(t, line);
  size_t cap = 0;
  while (rc == HFDEA_OK && t->n_columns > 0 && fgets(line, CSV_LINE_MAX, f)) {
    if ((size_t)(t->n_rows + 1) * (size_t)t->n_columns > cap) {
      cap = cap ? 2 * cap : (size_t)t->n_columns * 256;
      double *d = realloc(t->data, sizeof(double) * cap);
      if (!d) {
        rc = hfdea_error_push(HFDEA_ERR_MEMORY, __FILE__, __LINE__, __func__, "csv rows");
        break;
      }
      t->data = d;
    }
    double *row = t->data + (size_t)t->n_rows * (size_t)t->n_columns;
    char *c = line;
    for (int k = 0; k < t->n_columns; k++) {
      char *end;
      row[k] = strtod(c, &end);
      if (end == c) row[k] = NAN;
      c = strchr(end, ',');
      if (!c) {
        for (int j = k + 1; j < t->n_columns; j++) row[j] = NAN;
        break;
      }
      c++;
    }
    t->n_rows++;
  }
  free(line);
  fclose(f);
  if (rc != HFDEA_OK) {
    hfdea_table_free(t);
    return rc;
  }
  return HFDEA_OK;
}

int hfdea_table_column(const hfdea_table *t, const char *name) {
  for (int c = 0; c < t->n_columns; c++)
    if (strcmp(t->names[c], name) == 0) return c;
  return -1;
}

double *hfdea_table_copy_column(const hfdea_table *t, const char *name, double scale) {
  const int c = hfdea_table_column(t, name);
  if (c < 0 || t->n_rows == 0) return NULL;
  double *v = malloc(sizeof(double) * (size_t)t->n_rows);
  if (!v) return NULL;
  for (int r = 0; r < t->n_rows; r++) v[r] = scale * t->data[(size_t)r * t->n_columns + c];
  return v;
}
