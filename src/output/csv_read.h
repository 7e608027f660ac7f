/* Measured-data CSV files: the one reader of every table a user gives hfdea
 * (the protocol table, compare: data, `hfdea fit` data, and the data files of
 * later studies).  Private to the library.
 *
 * Why one reader: a file's header says what each column is and in which unit
 * (`time_ms`, `voltage_kV`, `axial_strain_pct`), and every consumer must read
 * it the same way -- issue 13 was a `time_s,voltage_kV` table run at 2 V.
 *
 * The format.  Comma-separated, C locale numbers ('.' as the decimal point).
 * Blank lines, lines of only commas and lines whose first non-blank
 * character is '#' are skipped anywhere; the first other line is the header.
 * CRLF line ends and a UTF-8 byte order mark are accepted; a cell may be
 * padded with blanks and wrapped in one pair of double quotes.  A header
 * cell names a column:
 *     <quantity>_<unit>          voltage_kV, time_ms, force_mN, length_um
 *     <quantity>                 a dimensionless quantity as a fraction
 *                                (axial_strain, stretch)
 *     <quantity>_pct, <q>_%      a dimensionless quantity in percent
 *     sigma_<column>             the standard uncertainty of <column>, in its
 *                                own unit (sigma_axial_strain_pct), where the
 *                                consumer accepts one
 * The units are those of the scenario unit table (src/core/units.c,
 * hfdea_unit_entry): the reader converts every number to SI, and a unit that
 * is a power of ten is applied on the decimal text, so 4.1 in a _pct column
 * is exactly the double 0.041 (a _pct file scores like the fraction file).
 *
 * Each consumer declares the quantities it accepts (name, dimension, whether
 * a blank cell means "not measured").  Refused, with
 * "file:line:col: column 'x': what (found ...; expected ...)": an unknown
 * column (unless the consumer ignores other columns), a dimensioned quantity
 * without a unit (`voltage`), a unit of another dimension or none known, a
 * column twice, an uncertainty column the consumer does not take or without
 * its value column, a cell that is not a finite number (a decimal comma says
 * so), an empty cell where a number is needed, more cells than columns.
 * The character column counts UTF-8 characters from 1, the byte order mark
 * not included, like an editor's.
 */
#ifndef HFDEA_OUTPUT_CSV_READ_H
#define HFDEA_OUTPUT_CSV_READ_H

#include "hfdea/scenario.h"

enum {
  HFDEA_DATA_NAME_LEN = 64,       /* a header name kept for messages (truncated)   */
  HFDEA_DATA_MAX_ROWS = 1000000   /* more rows is not a hand-made data file         */
};

/* Flags of a quantity. */
enum {
  HFDEA_DATA_BLANK = 1,  /* an empty cell is "not measured" (NaN), else an error */
  HFDEA_DATA_SIGMA = 2   /* a sigma_<column> uncertainty column is accepted      */
};

/* One quantity a consumer accepts. */
typedef struct hfdea_data_quantity {
  const char *name;     /* base name: "voltage" (headers voltage_V, voltage_kV, ...) */
  hfdea_dimension dim;  /* HFDEA_DIM_NONE: bare name (fraction), _pct or _%         */
  unsigned flags;       /* HFDEA_DATA_BLANK | HFDEA_DATA_SIGMA                       */
  const char *legacy;   /* NULL, or an exact older header read as this quantity in
                           SI ("V" for voltage_V: the protocol table's `t_s,V`)     */
} hfdea_data_quantity;

/* What a consumer reads. */
typedef struct hfdea_data_spec {
  const char *example;  /* a valid header for messages, e.g. "time_s,voltage_V"   */
  const hfdea_data_quantity *quantities;
  int n_quantities;
  int ignore_others;  /* 1: a column named like no quantity is skipped (hfdea fit);
                         0: it is an error listing the accepted names           */
} hfdea_data_spec;

/* One column of the file. */
typedef struct hfdea_data_column {
  int quantity;   /* index into the spec's quantities; -1: an ignored column   */
  int sigma;      /* 1: the uncertainty column of that quantity                 */
  double scale;   /* SI value of one written unit                               */
  int exp10;      /* scale is exactly 10^exp10 (is_pow10): applied on the text  */
  int is_pow10;
  int column;     /* character column of the header cell (1-based)              */
  char header[HFDEA_DATA_NAME_LEN];  /* the name as written                     */
  char unit[HFDEA_DATA_NAME_LEN];    /* the unit as written, "" for a fraction  */
} hfdea_data_column;

/* A file read and converted.  Owns its arrays (hfdea_data_free). */
typedef struct hfdea_data_table {
  char *path;           /* the file, as given (for messages)                    */
  int header_line;      /* 1-based                                              */
  int n_columns;
  hfdea_data_column *columns;
  int n_rows;           /* data rows (skipped lines not counted)                */
  double *values;       /* n_rows x n_columns, row-major, SI; NaN: blank cell or
                           an ignored column                                    */
  int *line;            /* n_rows: the 1-based line of each row                 */
  int *at;              /* n_rows x n_columns: character column of each cell
                           (one past the line's end for a missing cell)         */
} hfdea_data_table;

/* Read a data file.
 *   path  in   the file
 *   spec  in   the quantities the consumer accepts
 *   t     out  the table (hfdea_data_free); zeroed on error
 * Returns HFDEA_OK; HFDEA_ERR_IO when the file cannot be opened or read
 * ("path: cannot read: reason"); HFDEA_ERR_INPUT for a bad file, recorded
 * with HFDEA_ERROR as "path:line:col: column 'x': what (found ...;
 * expected ...)"; HFDEA_ERR_MEMORY. */
int hfdea_data_read(const char *path, const hfdea_data_spec *spec, hfdea_data_table *t);

/* Index of the column of `quantity` (its uncertainty column if `sigma`), or -1. */
int hfdea_data_find(const hfdea_data_table *t, int quantity, int sigma);

/* The SI value in row `row`, column `col` (NaN: blank). */
double hfdea_data_value(const hfdea_data_table *t, int row, int col);

/* Record a consumer's error about a cell as "path:line:col: column 'x': what",
 * or about the header row when row < 0 (col < 0 too: the header's start).
 * Returns HFDEA_ERR_INPUT, to be returned. */
int hfdea_data_error(const hfdea_data_table *t, int row, int col, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* The first blank cell of column `col` is an error ("empty (expected a
 * number)"); for consumers that use only some of the columns they accept.
 * Returns HFDEA_OK or HFDEA_ERR_INPUT. */
int hfdea_data_require(const hfdea_data_table *t, int col);

/* "voltage_<unit> (a voltage: V, mV, kV, MV)" or "axial_strain[_pct|_%]":
 * how the header names quantity q, for consumers' messages (into buf). */
const char *hfdea_data_expected(const hfdea_data_spec *spec, int q, char *buf, size_t size);

/* Free what hfdea_data_read allocated and zero `t` (NULL-safe). */
void hfdea_data_free(hfdea_data_table *t);

#endif /* HFDEA_OUTPUT_CSV_READ_H */
