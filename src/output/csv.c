/* CSV tables written a whole row at a time, so that a run killed at any
 * moment (SIGKILL, a batch queue's limit) leaves a table that ends with a
 * complete row.
 *
 * Why rows are placed with care: Linux copies a write() into the page cache
 * page by page and a SIGKILL can stop it between two pages, so a row that
 * straddles a 4 KiB boundary of the file can be left half written (a
 * truncated number still parses, silently wrong).  A write inside one page
 * is all or nothing.  So no row crosses a boundary: a row that does not fit
 * in what is left of the current block starts on the next boundary, and the
 * gap is filled by padding the *previous* row with spaces after its last
 * number (one write that overwrites its newline and ends on the boundary,
 * itself inside one block).  Readers see `1.5     ` at the end of about one
 * row per 4 KiB block; every CSV reader takes it as 1.5.  The padding is
 * only what the gap needs, half a row per block on average (3-4 % of a
 * history.csv), instead of reserving room for the longest possible row
 * after every row.
 *
 * The file is written with pwrite() at explicit offsets (no stdio buffer,
 * no O_APPEND: the padding rewrites the previous row's end).  A row longer
 * than a block (over ~160 numeric columns) cannot be placed whole and is
 * written as it comes.  The header goes into a temporary file renamed into
 * place; when the first row does not fit after a long header, header and row
 * are renamed into place together. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "hfdea/status.h"
#include "output/csv_number.h"
#include "output/output.h"
#include "output/schema.h"

enum { CSV_NUMBER_CHARS = HFDEA_CSV_NUMBER_MAX };
/* Rows never straddle a boundary of this many bytes of the file.  4096 is
 * the smallest page size, and every larger page boundary is also one of
 * these. */
enum { CSV_ATOMIC_BLOCK = 4096 };
enum { CSV_PATH_LEN = 1024 };

struct hfdea_csv {
  int fd;
  int n_columns;
  char path[CSV_PATH_LEN];
  char *row;           /* one row's text, written with a single pwrite   */
  size_t row_capacity;
  long offset;         /* bytes in the file                               */
  long rows;           /* rows after the header                           */
  char *header;        /* the header line (with its newline), for the
                          first row after a long header                  */
  size_t header_length;
  int blank_nan;       /* 1: a NaN is an empty cell, else "nan"           */
};

int hfdea_output_mkdir(const char *path) {
  char buf[4096];
  if (strlen(path) >= sizeof buf) HFDEA_ERROR(HFDEA_ERR_IO, "path too long: %s", path);
  strcpy(buf, path);
  for (char *p = buf + 1; *p; p++) {
    if (*p != '/') continue;
    *p = '\0';
    if (mkdir(buf, 0777) != 0 && errno != EEXIST)
      HFDEA_ERROR(HFDEA_ERR_IO, "cannot create directory %s: %s", buf, strerror(errno));
    *p = '/';
  }
  if (mkdir(buf, 0777) != 0 && errno != EEXIST)
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot create directory %s: %s", buf, strerror(errno));
  struct stat st;
  if (stat(buf, &st) != 0 || !S_ISDIR(st.st_mode))
    HFDEA_ERROR(HFDEA_ERR_IO, "%s exists and is not a directory", buf);
  return HFDEA_OK;
}

int hfdea_output_path(char *out, size_t n, const char *dir, const char *file) {
  int len = snprintf(out, n, "%s/%s", dir, file);
  if (len < 0 || (size_t)len >= n) HFDEA_ERROR(HFDEA_ERR_IO, "path too long: %s/%s", dir, file);
  return HFDEA_OK;
}

/* A fresh writer for `path` with `n_columns` columns and its header text
 * (owned copy), appending at `offset` after `rows` rows; NULL when out of
 * memory. */
static hfdea_csv *csv_new(const char *path, int n_columns, const char *header,
                          size_t header_length, long offset, long rows) {
  hfdea_csv *c = calloc(1, sizeof *c);
  if (!c) return NULL;
  c->fd = -1;
  c->n_columns = n_columns;
  snprintf(c->path, sizeof c->path, "%s", path);
  c->row_capacity = (size_t)n_columns * CSV_NUMBER_CHARS + CSV_ATOMIC_BLOCK;
  c->row = malloc(c->row_capacity);
  c->header = malloc(header_length + 1);
  if (!c->row || !c->header) {
    free(c->row);
    free(c->header);
    free(c);
    return NULL;
  }
  memcpy(c->header, header, header_length);
  c->header[header_length] = '\0';
  c->header_length = header_length;
  c->offset = offset;
  c->rows = rows;
  return c;
}

/* The header line of `columns`, with its newline, in a new string. */
static char *header_text(const char *const *columns, int n_columns, size_t *length) {
  size_t n = 2;
  for (int i = 0; i < n_columns; i++) n += strlen(columns[i]) + 1;
  char *h = malloc(n);
  if (!h) return NULL;
  size_t len = 0;
  for (int i = 0; i < n_columns; i++) {
    const size_t l = strlen(columns[i]);
    if (i) h[len++] = ',';
    memcpy(h + len, columns[i], l);
    len += l;
  }
  h[len++] = '\n';
  h[len] = '\0';
  *length = len;
  return h;
}

/* Write `a` then `b` into <path>.tmp (HFDEA_TEMP_SUFFIX) and rename it over `path`: the file is
 * replaced whole or not at all. */
static int replace_file(const char *path, const char *a, size_t na, const char *b, size_t nb) {
  char tmp[CSV_PATH_LEN + 8];
  if (snprintf(tmp, sizeof tmp, "%s" HFDEA_TEMP_SUFFIX, path) >= (int)sizeof tmp)
    HFDEA_ERROR(HFDEA_ERR_IO, "path too long: %s", path);
  FILE *f = fopen(tmp, "w");
  if (!f) HFDEA_ERROR(HFDEA_ERR_IO, "cannot write %s: %s", tmp, strerror(errno));
  int ok = fwrite(a, 1, na, f) == na && (nb == 0 || fwrite(b, 1, nb, f) == nb);
  ok = fclose(f) == 0 && ok;
  if (ok) ok = rename(tmp, path) == 0;
  if (!ok) {
    const int err = errno;
    remove(tmp);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot write %s: %s", path, strerror(err));
  }
  return HFDEA_OK;
}

static int csv_open_fd(hfdea_csv *c) {
  if (c->fd >= 0) close(c->fd);
  c->fd = open(c->path, O_WRONLY);
  if (c->fd < 0) HFDEA_ERROR(HFDEA_ERR_IO, "cannot write %s: %s", c->path, strerror(errno));
  return HFDEA_OK;
}

int hfdea_csv_open(const char *path, const char *const *columns, int n_columns, hfdea_csv **out) {
  *out = NULL;
  if (strlen(path) >= CSV_PATH_LEN) HFDEA_ERROR(HFDEA_ERR_IO, "path too long: %s", path);
  size_t hl = 0;
  char *h = header_text(columns, n_columns, &hl);
  hfdea_csv *c = h ? csv_new(path, n_columns, h, hl, (long)hl, 0) : NULL;
  free(h);
  if (!c) HFDEA_ERROR(HFDEA_ERR_MEMORY, "csv writer");
  /* the header goes into a temporary file renamed into place: a killed run
   * never leaves an empty or half-headed table, nor a table of an older run
   * cut short */
  int rc = replace_file(path, c->header, c->header_length, NULL, 0);
  if (rc == HFDEA_OK) rc = csv_open_fd(c);
  if (rc != HFDEA_OK) {
    hfdea_csv_close(&c);
    return HFDEA_RECORD(rc, "%s", path);
  }
  *out = c;
  return HFDEA_OK;
}

/* Copy the header and the first `keep_rows` complete rows of `in` to `out`;
 * *kept = their bytes, *rows = the rows copied, *header_ok = 0 if the
 * header is not `header`. */
static void copy_rows(FILE *in, FILE *out, const char *header, long keep_rows, long *kept,
                      long *rows, int *header_ok) {
  char *line = NULL;
  size_t cap = 0;
  ssize_t n;
  *rows = -1; /* the header is row -1 */
  *kept = 0;
  *header_ok = 1;
  while (*rows < keep_rows && (n = getline(&line, &cap, in)) > 0) {
    if (line[n - 1] != '\n') break; /* a partial last row: never kept */
    if (*rows < 0 && strcmp(line, header) != 0) {
      *header_ok = 0;
      break;
    }
    fwrite(line, 1, (size_t)n, out);
    *kept += n;
    (*rows)++;
  }
  free(line);
}

int hfdea_csv_resume(const char *path, const char *const *columns, int n_columns, long keep_rows,
                     hfdea_csv **out) {
  *out = NULL;
  char tmp[CSV_PATH_LEN + 8];
  if (strlen(path) >= CSV_PATH_LEN || snprintf(tmp, sizeof tmp, "%s" HFDEA_TEMP_SUFFIX, path) >= (int)sizeof tmp)
    HFDEA_ERROR(HFDEA_ERR_IO, "path too long: %s", path);
  size_t hl = 0;
  char *header = header_text(columns, n_columns, &hl);
  if (!header) HFDEA_ERROR(HFDEA_ERR_MEMORY, "csv writer");
  FILE *in = fopen(path, "r");
  if (!in) {
    const int err = errno;
    free(header);
    HFDEA_ERROR(HFDEA_ERR_INPUT, "cannot resume %s: %s", path, strerror(err));
  }
  FILE *f = fopen(tmp, "w");
  if (!f) {
    const int err = errno;
    fclose(in);
    free(header);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot write %s: %s", tmp, strerror(err));
  }
  long rows = -1, kept = 0;
  int header_ok = 1;
  copy_rows(in, f, header, keep_rows, &kept, &rows, &header_ok);
  fclose(in);
  const int write_ok = fflush(f) == 0 && !ferror(f);
  if (fclose(f) != 0 || !write_ok || !header_ok || rows < keep_rows) {
    remove(tmp);
    free(header);
    if (!header_ok) HFDEA_ERROR(HFDEA_ERR_INPUT, "cannot resume %s: its header is not the one "
                                "this run writes", path);
    if (rows < keep_rows)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "cannot resume %s: it has %ld complete rows, the checkpoint "
                  "needs %ld", path, rows < 0 ? 0 : rows, keep_rows);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot write %s", tmp);
  }
  if (rename(tmp, path) != 0) {
    free(header);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot rename %s to %s: %s", tmp, path, strerror(errno));
  }
  /* the rows kept end where the uninterrupted run's did: the next row is
   * placed by the same rule */
  hfdea_csv *c = csv_new(path, n_columns, header, hl, kept, keep_rows);
  free(header);
  if (!c) HFDEA_ERROR(HFDEA_ERR_MEMORY, "csv writer");
  if (csv_open_fd(c) != HFDEA_OK) {
    hfdea_csv_close(&c);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot append to %s", path);
  }
  *out = c;
  return HFDEA_OK;
}

/* pwrite all of buf at `at`, or fail. */
static int write_at(hfdea_csv *c, const char *buf, size_t n, long at) {
  if (pwrite(c->fd, buf, n, (off_t)at) != (ssize_t)n)
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot write %s: %s", c->path, strerror(errno));
  return HFDEA_OK;
}

/* Put the row text c->row[0 .. len) (newline included) into the file so
 * that it crosses no block boundary (see the top of this file). */
static int place_row(hfdea_csv *c, size_t len) {
  const size_t room = CSV_ATOMIC_BLOCK - (size_t)(c->offset % CSV_ATOMIC_BLOCK);
  if (len > room && len <= CSV_ATOMIC_BLOCK) {
    if (c->rows == 0) {
      /* the previous line is the header, which spaces would change: header
       * and row replace the file together */
      HFDEA_CALL(replace_file(c->path, c->header, c->header_length, c->row, len));
      HFDEA_CALL(csv_open_fd(c));
      c->offset += (long)len;
      return HFDEA_OK;
    }
    /* pad the previous row to the boundary: from its newline to the block's
     * end, inside one block */
    char pad[CSV_ATOMIC_BLOCK + 1];
    memset(pad, ' ', room);
    pad[room] = '\n';
    HFDEA_CALL(write_at(c, pad, room + 1, c->offset - 1));
    c->offset += (long)room;
  }
  HFDEA_CALL(write_at(c, c->row, len, c->offset));
  c->offset += (long)len;
  return HFDEA_OK;
}

static int csv_emit(hfdea_csv *c, const double *v, int text_column, const char *text) {
  size_t len = 0;
  const size_t text_len = text ? strlen(text) : 0;
  const size_t need = (size_t)c->n_columns * CSV_NUMBER_CHARS + text_len + 8;
  if (c->row_capacity < need) {
    char *r = realloc(c->row, need);
    if (!r) HFDEA_ERROR(HFDEA_ERR_MEMORY, "csv row");
    c->row = r;
    c->row_capacity = need;
  }
  for (int i = 0; i < c->n_columns; i++) {
    if (i) c->row[len++] = ',';
    if (i == text_column) {
      memcpy(c->row + len, text, text_len);
      len += text_len;
    } else if (v[i] == 0.0) {
      c->row[len++] = '0'; /* also -0: a sign on zero is round-off, not data */
    } else if (isfinite(v[i])) {
      len += hfdea_csv_number(c->row + len, v[i]); /* as %.17g, faster */
    } else if (!(c->blank_nan && isnan(v[i]))) {
      len += (size_t)snprintf(c->row + len, c->row_capacity - len, "nan");
    }
  }
  c->row[len++] = '\n';
  HFDEA_CALL(place_row(c, len));
  c->rows++;
  return HFDEA_OK;
}

int hfdea_csv_row(hfdea_csv *c, const double *values) { return csv_emit(c, values, -1, NULL); }

int hfdea_csv_row_text(hfdea_csv *c, const double *values, int text_column, const char *text) {
  return csv_emit(c, values, text_column, text);
}

void hfdea_csv_blank_nan(hfdea_csv *c) { c->blank_nan = 1; }

int hfdea_csv_close(hfdea_csv **pc) {
  if (!pc || !*pc) return HFDEA_OK;
  hfdea_csv *c = *pc;
  int bad = c->fd >= 0 && close(c->fd) != 0;
  char path[sizeof c->path];
  memcpy(path, c->path, sizeof path);
  free(c->row);
  free(c->header);
  free(c);
  *pc = NULL;
  if (bad) HFDEA_ERROR(HFDEA_ERR_IO, "cannot close %s", path);
  return HFDEA_OK;
}
