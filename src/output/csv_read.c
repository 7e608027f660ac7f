/* Reading CSV files: hfdea's own tables back (plots, checks: a header row
 * of names and rows of numbers, a non-numeric cell reads as NaN), and the
 * measured-data files users give (csv_read.h: units from the header, every
 * cell checked, errors at file:line:col). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/types.h>

#include "hfdea/status.h"
#include "output/csv_read.h"
#include "output/output.h"
#include "core/units.h"
#include "core/words.h"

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
        rc = HFDEA_RECORD(HFDEA_ERR_MEMORY, "csv rows");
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

/* ==== measured-data files (csv_read.h) ======================================
 * Every error site below is tagged "exit2: ID": tests/study/test_inputs.c
 * finds the tags and runs one bad file per ID through validate and run. */

#define PERCENT 1e-2                /* a fraction per percent                 */
#define UTF8_BOM "\xef\xbb\xbf"
enum {
  DATA_NUMBER_LEN = 128,            /* longest numeric cell                   */
  DATA_MAX_EXPONENT_DIGITS = 6,     /* |exponent| < 10^6, beyond overflows    */
  DATA_MESSAGE = 1024,              /* one message                            */
  DATA_LIST = 512,                  /* a list of accepted names or units      */
  DATA_INITIAL_ROWS = 64
};

typedef struct data_reader {
  const char *path;
  const hfdea_data_spec *spec;
  hfdea_data_table *t;
  char *line;      /* the current line, NUL-terminated, BOM and line end removed */
  size_t n;        /* its length                                              */
  int lineno;
  int rows_cap;
} data_reader;

/* Character column (1-based, UTF-8 characters) of byte `off` of `line`. */
static int char_column(const char *line, size_t off) {
  int col = 1;
  for (size_t i = 0; i < off; i++) col += ((unsigned char)line[i] & 0xC0) != 0x80;
  return col;
}

/* Record "path:line:col: [column 'x': ]what" and return the input error. */
static int data_fail(const char *path, int line, int col, const char *column,
                     const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
static int data_fail(const char *path, int line, int col, const char *column,
                     const char *fmt, ...) {
  char what[DATA_MESSAGE];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (column) /* exit2: sink (each caller is tagged) */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s:%d:%d: column '%s': %s", path, line, col, column, what);
  HFDEA_ERROR(HFDEA_ERR_INPUT, "%s:%d:%d: %s", path, line, col, what); /* exit2: sink */
}

/* The units of dimension d as "V, mV, kV, MV" (from the unit table). */
static const char *unit_list(hfdea_dimension d, char *buf, size_t size) {
  const char *name;
  hfdea_dimension dim;
  double si;
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; hfdea_unit_entry(i, &name, &dim, &si) && used < size; i++) {
    if (dim != d) continue;
    const int w = snprintf(buf + used, size - used, "%s%s", used ? ", " : "", name);
    if (w < 0) break;
    used += (size_t)w;
  }
  return buf;
}

const char *hfdea_data_expected(const hfdea_data_spec *spec, int q, char *buf, size_t size) {
  const hfdea_data_quantity *dq = &spec->quantities[q];
  char units[DATA_LIST];
  if (dq->dim == HFDEA_DIM_NONE)
    snprintf(buf, size, "%s[_pct|_%%]", dq->name);
  else
    snprintf(buf, size, "%s_<unit> (a %s: %s)", dq->name, hfdea_dimension_name(dq->dim),
             unit_list(dq->dim, units, sizeof units));
  return buf;
}

/* Every accepted name, "; "-separated, into buf. */
static const char *expected_all(const hfdea_data_spec *spec, char *buf, size_t size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int q = 0; q < spec->n_quantities && used < size; q++) {
    char one[DATA_LIST];
    const int w = snprintf(buf + used, size - used, "%s%s", q ? "; " : "",
                           hfdea_data_expected(spec, q, one, sizeof one));
    if (w < 0) break;
    used += (size_t)w;
  }
  return buf;
}

/* Cell [*b, *e) from *pos of a line of n bytes: up to the next comma outside
 * double quotes, trimmed of blanks and one pair of quotes.  0 past the end. */
static int next_cell(const char *s, size_t n, size_t *pos, size_t *b, size_t *e) {
  if (*pos > n) return 0;
  size_t p = *pos, q = p;
  while (q < n && (s[q] == ' ' || s[q] == '\t')) q++;
  if (q < n && s[q] == '"') {
    const char *close = memchr(s + q + 1, '"', n - q - 1);
    q = close ? (size_t)(close - s) + 1 : n;
  }
  const char *comma = q < n ? memchr(s + q, ',', n - q) : NULL;
  const size_t end = comma ? (size_t)(comma - s) : n;
  *pos = end + 1;
  size_t lo = p, hi = end;
  while (lo < hi && (s[lo] == ' ' || s[lo] == '\t')) lo++;
  while (hi > lo && (s[hi - 1] == ' ' || s[hi - 1] == '\t')) hi--;
  if (hi - lo >= 2 && s[lo] == '"' && s[hi - 1] == '"') {
    lo++;
    hi--;
    while (lo < hi && (s[lo] == ' ' || s[lo] == '\t')) lo++;
    while (hi > lo && (s[hi - 1] == ' ' || s[hi - 1] == '\t')) hi--;
  }
  *b = lo;
  *e = hi;
  return 1;
}

/* A line to skip: blank, only commas and blanks, or a '#' comment. */
static int data_skipped(const char *s, size_t n) {
  size_t i = 0;
  while (i < n && (s[i] == ' ' || s[i] == '\t')) i++;
  if (i < n && s[i] == '#') return 1;
  for (; i < n; i++)
    if (s[i] != ' ' && s[i] != '\t' && s[i] != ',') return 0;
  return 1;
}

/* Split a decimal number "[+-]digits[.digits][e[+-]digits]" into mantissa
 * text and exponent.  0 if the text is not such a number. */
static int split_decimal(const char *s, size_t n, char *mant, size_t mant_size, long *exp) {
  size_t i = 0, digits = 0;
  if (i < n && (s[i] == '+' || s[i] == '-')) i++;
  while (i < n && isdigit((unsigned char)s[i])) i++, digits++;
  if (i < n && s[i] == '.') {
    i++;
    while (i < n && isdigit((unsigned char)s[i])) i++, digits++;
  }
  if (digits == 0 || i + 1 > mant_size) return 0;
  memcpy(mant, s, i);
  mant[i] = '\0';
  *exp = 0;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    i++;
    const int neg = i < n && s[i] == '-';
    if (i < n && (s[i] == '+' || s[i] == '-')) i++;
    int nd = 0;
    long e = 0;
    while (i < n && isdigit((unsigned char)s[i])) {
      if (nd < DATA_MAX_EXPONENT_DIGITS) e = 10 * e + (s[i] - '0');
      nd++, i++;
    }
    if (nd == 0) return 0;
    if (nd > DATA_MAX_EXPONENT_DIGITS) e = 10L * 1000 * 1000; /* certainly out of range */
    *exp = neg ? -e : e;
  }
  return i == n;
}

/* The text a cell's number means, for messages: "the voltage in kV". */
static void cell_meaning(const hfdea_data_spec *spec, const hfdea_data_column *c, char *buf,
                         size_t size) {
  const char *q = spec->quantities[c->quantity].name;
  const char *u = c->unit[0] ? c->unit : "a fraction";
  if (!strcmp(c->unit, "pct") || !strcmp(c->unit, "%")) u = "percent";
  snprintf(buf, size, "%s%s%s %s%s", c->sigma ? "the uncertainty of " : "",
           c->sigma ? "" : "the ", q, c->unit[0] ? "in " : "as ", u);
  for (char *p = buf; *p; p++)
    if (*p == '_') *p = ' ';
}

/* One cell [b, e) of column c as an SI number (NaN for a blank cell). */
static int data_number(const data_reader *r, const hfdea_data_column *c, size_t b, size_t e,
                       double *v) {
  const char *s = r->line + b;
  const size_t n = e - b;
  const int col = char_column(r->line, b);
  char meaning[DATA_LIST];
  cell_meaning(r->spec, c, meaning, sizeof meaning);
  if (n == 0) {
    *v = NAN;
    if (r->spec->quantities[c->quantity].flags & HFDEA_DATA_BLANK) return HFDEA_OK;
    /* exit2: csv-empty-cell */
    return data_fail(r->path, r->lineno, col, c->header,
                     "empty (found an empty cell; expected a number: %s)", meaning);
  }
  char mant[DATA_NUMBER_LEN], text[DATA_NUMBER_LEN + 32];
  long exp = 0;
  if (!split_decimal(s, n, mant, sizeof mant, &exp)) {
    if (memchr(s, ',', n)) /* exit2: csv-decimal-comma */
      return data_fail(r->path, r->lineno, col, c->header,
                       "decimal comma (found '%.*s'; expected '.' as the decimal point and "
                       "',' only between columns)", (int)(n > DATA_NUMBER_LEN ? DATA_NUMBER_LEN : n), s);
    /* exit2: csv-not-a-number */
    return data_fail(r->path, r->lineno, col, c->header,
                     "not a number (found '%.*s'; expected a number: %s)",
                     (int)(n > DATA_NUMBER_LEN ? DATA_NUMBER_LEN : n), s, meaning);
  }
  if (c->is_pow10) { /* the unit on the decimal text: correctly rounded SI */
    snprintf(text, sizeof text, "%se%ld", mant, exp + c->exp10);
    *v = strtod(text, NULL);
  } else {
    snprintf(text, sizeof text, "%se%ld", mant, exp);
    *v = c->scale * strtod(text, NULL);
  }
  int nonzero = 0; /* a non-zero number that underflows to 0 is out of range too */
  for (const char *d = mant; *d; d++) nonzero |= *d >= '1' && *d <= '9';
  if (!isfinite(*v) || (*v == 0.0 && nonzero)) /* exit2: csv-out-of-range */
    return data_fail(r->path, r->lineno, col, c->header,
                     "out of range (found '%.*s'; expected 0 or a magnitude from 1e-308 to "
                     "1e308 in SI: %s)", (int)n, s, meaning);
  return HFDEA_OK;
}

/* The quantity whose name begins `name` (the longest such name, followed by
 * '_' or the end), with `*rest` the text after it; -1 if none. */
static int match_quantity(const hfdea_data_spec *spec, const char *name, const char **rest) {
  int best = -1;
  size_t best_len = 0;
  for (int q = 0; q < spec->n_quantities; q++) {
    const size_t len = strlen(spec->quantities[q].name);
    if (len > best_len && !strncmp(name, spec->quantities[q].name, len) &&
        (name[len] == '\0' || name[len] == '_')) {
      best = q;
      best_len = len;
    }
  }
  *rest = best >= 0 ? name + best_len : NULL;
  return best;
}

/* The unit table's entry for `unit`: 1 and its dimension and SI value, or 0
 * (then `*hint` is a unit of dimension `want` equal but for case, or NULL). */
static int find_unit(const char *unit, hfdea_dimension want, hfdea_dimension *dim, double *si,
                     const char **hint) {
  const char *name;
  *hint = NULL;
  for (int i = 0; hfdea_unit_entry(i, &name, dim, si); i++) {
    if (!strcmp(name, unit)) return 1;
    if (*dim == want && !*hint && !strcasecmp(name, unit)) *hint = name;
  }
  return 0;
}

/* Set the column's scale, and its power of ten when it is one exactly. */
static void set_scale(hfdea_data_column *c, double si) {
  char one[16];
  c->scale = si;
  c->exp10 = (int)lround(log10(si));
  snprintf(one, sizeof one, "1e%d", c->exp10);
  c->is_pow10 = strtod(one, NULL) == si;
}

/* An unknown name: the error, with the accepted names and the closest one. */
static int unknown_column(const data_reader *r, int col, const char *name) {
  enum { MAX_CANDIDATES = 32, CANDIDATE_LEN = 80 };
  char cand[MAX_CANDIDATES][CANDIDATE_LEN], list[2 * DATA_LIST];
  const char *ptr[MAX_CANDIDATES];
  int n = 0;
  for (int q = 0; q < r->spec->n_quantities && n < MAX_CANDIDATES; q++, n++) {
    const hfdea_data_quantity *dq = &r->spec->quantities[q];
    snprintf(cand[n], CANDIDATE_LEN, "%s%s%s", dq->name, dq->dim ? "_" : "",
             dq->dim ? hfdea_dimension_si_unit(dq->dim) : "");
    ptr[n] = cand[n];
  }
  const char *best = hfdea_closest_word(name, ptr, n);
  /* exit2: csv-unknown-column */
  return data_fail(r->path, r->lineno, col, name, "unknown column (found '%s'; expected %s%s%s%s)",
                   name, expected_all(r->spec, list, sizeof list), best ? "; did you mean '" : "",
                   best ? best : "", best ? "'?" : "");
}

/* The unit of a dimensioned quantity's column. */
static int column_unit(const data_reader *r, hfdea_data_column *c, const hfdea_data_quantity *dq) {
  char units[DATA_LIST];
  hfdea_dimension dim;
  double si;
  const char *hint;
  if (!find_unit(c->unit, dq->dim, &dim, &si, &hint))
    /* exit2: csv-unknown-unit */
    return data_fail(r->path, r->lineno, c->column, c->header,
                     "unknown unit (found '%s'; expected a %s unit: %s%s%s%s)", c->unit,
                     hfdea_dimension_name(dq->dim), unit_list(dq->dim, units, sizeof units),
                     hint ? "; did you mean '" : "", hint ? hint : "", hint ? "'?" : "");
  if (dim != dq->dim)
    /* exit2: csv-wrong-unit */
    return data_fail(r->path, r->lineno, c->column, c->header,
                     "wrong unit (found '%s', a %s unit; expected a %s unit for the %s: %s)",
                     c->unit, hfdea_dimension_name(dim), hfdea_dimension_name(dq->dim),
                     dq->name, unit_list(dq->dim, units, sizeof units));
  set_scale(c, si);
  return HFDEA_OK;
}

/* Header cell [b, e): which quantity, in which unit. */
static int header_cell(const data_reader *r, size_t b, size_t e, hfdea_data_column *c) {
  const hfdea_data_spec *spec = r->spec;
  memset(c, 0, sizeof *c);
  c->quantity = -1;
  c->column = char_column(r->line, b);
  set_scale(c, 1.0);
  snprintf(c->header, sizeof c->header, "%.*s", (int)(e - b), r->line + b);
  if (e == b) /* exit2: csv-empty-name */
    return data_fail(r->path, r->lineno, c->column, NULL, "a column without a name (found an "
                     "empty header cell; expected a name such as %s)", spec->example);
  for (int q = 0; q < spec->n_quantities; q++)
    if (spec->quantities[q].legacy && !strcmp(c->header, spec->quantities[q].legacy)) {
      c->quantity = q;
      snprintf(c->unit, sizeof c->unit, "%s", hfdea_dimension_si_unit(spec->quantities[q].dim));
      return HFDEA_OK; /* in SI */
    }
  const char *base = c->header, *rest;
  c->sigma = !strncmp(base, "sigma_", strlen("sigma_"));
  if (c->sigma) base += strlen("sigma_");
  /* a name longer than kept is no quantity's (its truncation might be) */
  const int q = e - b < HFDEA_DATA_NAME_LEN ? match_quantity(spec, base, &rest) : -1;
  if (q < 0) return spec->ignore_others ? HFDEA_OK : unknown_column(r, c->column, c->header);
  const hfdea_data_quantity *dq = &spec->quantities[q];
  char how[DATA_LIST];
  hfdea_data_expected(spec, q, how, sizeof how);
  if (c->sigma && !(dq->flags & HFDEA_DATA_SIGMA)) /* exit2: csv-sigma-refused */
    return data_fail(r->path, r->lineno, c->column, c->header, "no uncertainty column is read "
                     "for the %s here (found '%s'; expected %s without sigma_)", dq->name,
                     c->header, how);
  c->quantity = q;
  if (*rest == '\0') {
    if (dq->dim == HFDEA_DIM_NONE) return HFDEA_OK; /* a fraction */
    /* exit2: csv-no-unit */
    return data_fail(r->path, r->lineno, c->column, c->header, "no unit (found '%s'; expected "
                     "%s)", c->header, how);
  }
  snprintf(c->unit, sizeof c->unit, "%s", rest + 1);
  if (dq->dim != HFDEA_DIM_NONE) return column_unit(r, c, dq);
  if (!strcmp(c->unit, "pct") || !strcmp(c->unit, "%")) {
    set_scale(c, PERCENT);
    return HFDEA_OK;
  }
  /* exit2: csv-unit-on-fraction */
  return data_fail(r->path, r->lineno, c->column, c->header, "the %s is dimensionless (found "
                   "the unit '%s'; expected %s: a fraction, or _pct or _%% for percent)",
                   dq->name, c->unit, how);
}

/* Across the header: each quantity once, an uncertainty beside its value. */
static int check_columns(const data_reader *r) {
  const hfdea_data_table *t = r->t;
  for (int i = 0; i < t->n_columns; i++) {
    const hfdea_data_column *c = &t->columns[i];
    if (c->quantity < 0) continue;
    int value = -1;
    for (int j = 0; j < t->n_columns; j++) {
      const hfdea_data_column *o = &t->columns[j];
      if (o->quantity != c->quantity) continue;
      if (j < i && o->sigma == c->sigma) /* exit2: csv-duplicate-column */
        return data_fail(r->path, r->lineno, c->column, c->header, "a second %s%s column (found "
                         "'%s' at column %d and '%s'; expected one)", c->sigma ? "uncertainty "
                         "of the " : "", r->spec->quantities[c->quantity].name, o->header,
                         o->column, c->header);
      if (!o->sigma) value = j;
    }
    if (c->sigma && value < 0) /* exit2: csv-sigma-alone */
      return data_fail(r->path, r->lineno, c->column, c->header, "an uncertainty without its "
                       "values (found no %s column; expected one beside '%s')",
                       r->spec->quantities[c->quantity].name, c->header);
  }
  return HFDEA_OK;
}

/* The header row: its columns into r->t. */
static int read_header(data_reader *r) {
  hfdea_data_table *t = r->t;
  const char *s = r->line;
  const size_t n = r->n;
  t->header_line = r->lineno;
  if (!memchr(s, ',', n) && (memchr(s, ';', n) || memchr(s, '\t', n)))
    /* exit2: csv-separator */
    return data_fail(r->path, r->lineno, 1, NULL, "columns not separated by commas (found "
                     "'%s' between the names; expected a comma-separated header such as %s, "
                     "with '.' as the decimal point)", memchr(s, ';', n) ? ";" : "a tab",
                     r->spec->example);
  size_t pos = 0, b, e;
  int cells = 0, numbers = 0;
  while (next_cell(s, n, &pos, &b, &e)) {
    char mant[DATA_NUMBER_LEN];
    long exp;
    cells++;
    numbers += split_decimal(s + b, e - b, mant, sizeof mant, &exp);
  }
  if (numbers == cells) /* exit2: csv-no-header */
    return data_fail(r->path, r->lineno, 1, NULL, "no header row (found numbers on the first "
                     "line; expected a header naming each column and its unit, such as %s)",
                     r->spec->example);
  t->columns = calloc((size_t)cells, sizeof *t->columns);
  if (!t->columns) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s: %d columns", r->path, cells);
  pos = 0;
  while (next_cell(s, n, &pos, &b, &e)) {
    HFDEA_CALL(header_cell(r, b, e, &t->columns[t->n_columns]));
    t->n_columns++;
  }
  return check_columns(r);
}

/* Room for one more row. */
static int grow_rows(data_reader *r) {
  hfdea_data_table *t = r->t;
  if (t->n_rows >= HFDEA_DATA_MAX_ROWS) /* exit2: csv-too-many-rows */
    return data_fail(r->path, r->lineno, 1, NULL, "too many rows (found more than %d; expected "
                     "at most %d data rows)", HFDEA_DATA_MAX_ROWS, HFDEA_DATA_MAX_ROWS);
  if (t->n_rows < r->rows_cap) return HFDEA_OK;
  const int cap = r->rows_cap ? 2 * r->rows_cap : DATA_INITIAL_ROWS;
  const size_t cells = (size_t)cap * (size_t)(t->n_columns ? t->n_columns : 1);
  double *v = realloc(t->values, sizeof(double) * cells);
  if (v) t->values = v;
  int *at = v ? realloc(t->at, sizeof(int) * cells) : NULL;
  if (at) t->at = at;
  int *line = at ? realloc(t->line, sizeof(int) * (size_t)cap) : NULL;
  if (!line) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s: %d rows", r->path, cap);
  t->line = line;
  r->rows_cap = cap;
  return HFDEA_OK;
}

/* A data row: each cell as an SI number. */
static int read_row(data_reader *r) {
  hfdea_data_table *t = r->t;
  const char *s = r->line;
  size_t pos = 0, b, e;
  int k = 0, any = 0;
  while (next_cell(s, r->n, &pos, &b, &e)) any |= e > b;
  if (!any) return HFDEA_OK; /* only empty cells ("", "") */
  HFDEA_CALL(grow_rows(r));
  double *row = t->values + (size_t)t->n_rows * (size_t)t->n_columns;
  int *at = t->at + (size_t)t->n_rows * (size_t)t->n_columns;
  pos = 0;
  for (; next_cell(s, r->n, &pos, &b, &e); k++) {
    if (k >= t->n_columns) {
      if (e == b) continue; /* a trailing comma */
      /* exit2: csv-extra-cells */
      return data_fail(r->path, r->lineno, char_column(s, b), NULL, "more cells than columns "
                       "(found '%.*s' in cell %d, the header has %d columns; expected %d cells "
                       "-- a decimal comma? the decimal point is '.')",
                       (int)(e - b > DATA_NUMBER_LEN ? DATA_NUMBER_LEN : e - b), s + b, k + 1,
                       t->n_columns, t->n_columns);
    }
    const hfdea_data_column *c = &t->columns[k];
    at[k] = char_column(s, b);
    row[k] = NAN;
    if (c->quantity >= 0) HFDEA_CALL(data_number(r, c, b, e, &row[k]));
  }
  for (; k < t->n_columns; k++) { /* missing cells: blank */
    const hfdea_data_column *c = &t->columns[k];
    at[k] = char_column(s, r->n);
    row[k] = NAN;
    if (c->quantity >= 0) HFDEA_CALL(data_number(r, c, r->n, r->n, &row[k]));
  }
  t->line[t->n_rows++] = r->lineno;
  return HFDEA_OK;
}

/* The next line into r (BOM, LF or CRLF removed); 0 at the end of the file. */
static int next_line(data_reader *r, FILE *f, size_t *cap, int *rc) {
  const ssize_t len = getline(&r->line, cap, f);
  if (len < 0) return 0;
  r->lineno++;
  r->n = (size_t)len;
  char *s = r->line;
  if (r->lineno == 1 && r->n >= 3 && !memcmp(s, UTF8_BOM, 3)) {
    memmove(s, s + 3, r->n - 2); /* with the NUL */
    r->n -= 3;
  }
  if (r->n && s[r->n - 1] == '\n') s[--r->n] = '\0';
  if (r->n && s[r->n - 1] == '\r') s[--r->n] = '\0';
  if (strlen(s) != r->n) /* exit2: csv-nul-byte */
    *rc = data_fail(r->path, r->lineno, char_column(s, strlen(s)), NULL, "a NUL byte (found "
                    "a zero byte in the line; expected a text file)");
  else if (memchr(s, '\r', r->n)) /* exit2: csv-stray-cr */
    *rc = data_fail(r->path, r->lineno, char_column(s, (size_t)((char *)memchr(s, '\r', r->n) - s)),
                    NULL, "a carriage return inside the line (found CR not followed by LF; "
                    "expected lines that end in LF or CRLF)");
  return 1;
}

int hfdea_data_read(const char *path, const hfdea_data_spec *spec, hfdea_data_table *t) {
  memset(t, 0, sizeof *t);
  FILE *f = fopen(path, "rb");
  if (!f) /* exit2: csv-unreadable */
    HFDEA_ERROR(HFDEA_ERR_IO, "%s: cannot read the file: %s", path, strerror(errno));
  data_reader r = {path, spec, t, NULL, 0, 0, 0};
  size_t cap = 0;
  int rc = HFDEA_OK;
  t->path = strdup(path);
  if (!t->path) rc = HFDEA_RECORD(HFDEA_ERR_MEMORY, "%s", path);
  while (rc == HFDEA_OK && next_line(&r, f, &cap, &rc)) {
    if (rc != HFDEA_OK || data_skipped(r.line, r.n)) continue;
    rc = t->header_line ? read_row(&r) : read_header(&r);
  }
  if (rc == HFDEA_OK && ferror(f)) /* exit2: csv-unreadable */
    rc = HFDEA_RECORD(HFDEA_ERR_IO, "%s: read error after "
                          "line %d: %s", path, r.lineno, strerror(errno));
  if (rc == HFDEA_OK && !t->header_line) /* exit2: csv-no-header */
    rc = data_fail(path, r.lineno, 1, NULL, "no header row (found an empty file or only "
                   "comments; expected a header such as %s)", spec->example);
  free(r.line);
  fclose(f);
  if (rc != HFDEA_OK) hfdea_data_free(t);
  return rc;
}

int hfdea_data_find(const hfdea_data_table *t, int quantity, int sigma) {
  for (int c = 0; c < t->n_columns; c++)
    if (t->columns[c].quantity == quantity && t->columns[c].sigma == (sigma != 0)) return c;
  return -1;
}

double hfdea_data_value(const hfdea_data_table *t, int row, int col) {
  return t->values[(size_t)row * (size_t)t->n_columns + (size_t)col];
}

int hfdea_data_error(const hfdea_data_table *t, int row, int col, const char *fmt, ...) {
  char what[DATA_MESSAGE];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  const int line = row >= 0 ? t->line[row] : t->header_line;
  const int at = col < 0 ? 1 : row >= 0 ? t->at[(size_t)row * (size_t)t->n_columns + (size_t)col]
                                        : t->columns[col].column;
  /* exit2: sink (each caller is tagged) */
  return data_fail(t->path, line, at, col >= 0 ? t->columns[col].header : NULL, "%s", what);
}

int hfdea_data_require(const hfdea_data_table *t, int col) {
  for (int r = 0; r < t->n_rows; r++)
    if (isnan(hfdea_data_value(t, r, col))) /* exit2: csv-empty-cell */
      return hfdea_data_error(t, r, col, "empty (found an empty cell; expected a number)");
  return HFDEA_OK;
}

void hfdea_data_free(hfdea_data_table *t) {
  if (!t) return;
  free(t->path);
  free(t->columns);
  free(t->values);
  free(t->at);
  free(t->line);
  memset(t, 0, sizeof *t);
}
