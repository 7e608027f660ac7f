/* CSV writer: the layout that makes a table kill safe, and what it costs.
 *
 * - No row after the header crosses a 4096-byte boundary of the file (the
 *   kernel may cut a write there when the process is killed), also when the
 *   rows vary in length, and the padding that keeps them off the boundaries
 *   stays below PADDING_MAX of the bytes (the rule before this test padded
 *   for the longest possible row after every row: 14 % of a history.csv).
 * - Every number reads back exactly (%.17g) and a negative zero is written
 *   as "0".
 * - A header so long that the first row does not fit after it: the table
 *   still reads back whole.
 * - A resumed table (the first rows kept, the rest written again) has the
 *   same bytes as the uninterrupted one. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "spawn.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "workdir.h"

enum { BLOCK = 4096, COLUMNS = 16, ROWS = 3000, WIDE_COLUMNS = 150, WIDE_NAME = 25 };
/* Padding bound: half a row per block on average (~290 of 4096 bytes for 16
 * columns of %.17g) is 3.5 %; the bound leaves room for the spread. */
#define PADDING_MAX 0.05

/* A value of row r, column k: magnitudes and lengths vary ("0", "-0",
 * short decimals, 17 digits with exponents). */
static double value_of(int r, int k) {
  switch ((r * 7 + k * 3) % 6) {
    case 0: return 0.0;
    case 1: return -0.0;
    case 2: return r * 0.5;
    case 3: return -1.0 / (r + k + 3.0);
    case 4: return exp(0.37 * (r % 40) - 7.0) * (k + 1);
    default: return 1e-300 * (r + 1) / 3.0;
  }
}

/* Number of rows that cross a block boundary (after the header), spaces in
 * the file and its size. */
static void layout(const char *text, long *straddling, long *spaces, long *bytes) {
  *straddling = *spaces = 0;
  const char *row = strchr(text, '\n');
  *bytes = (long)strlen(text);
  for (const char *c = text; *c; c++) *spaces += *c == ' ';
  for (row = row ? row + 1 : text; *row;) {
    const char *nl = strchr(row, '\n');
    if (!nl) break;
    *straddling += (row - text) / BLOCK != (nl - text) / BLOCK;
    row = nl + 1;
  }
}

/* Read the rows back: exactly the written values, "0" for both zeros.
 * Returns the rows read. */
static int check_values(const char *text, int n_columns) {
  const char *c = strchr(text, '\n');
  int r = 0, bad = 0;
  for (c = c ? c + 1 : text; *c; r++) {
    for (int k = 0; k < n_columns; k++) {
      char *end;
      const double v = strtod(c, &end), want = value_of(r, k);
      if (want == 0.0 && !(end == c + 1 && *c == '0')) bad++;
      if (v != want) bad++;
      while (*end == ' ') end++;
      if (*end != (k + 1 < n_columns ? ',' : '\n')) bad++;
      c = end + 1;
    }
  }
  if (bad) fprintf(stderr, "%d cells not read back exactly\n", bad);
  CHECK(bad == 0);
  return r;
}

static int write_table(const char *path, const char *const *names, int n_columns, int from,
                       int to, long keep) {
  hfdea_csv *c = NULL;
  int rc = keep < 0 ? hfdea_csv_open(path, names, n_columns, &c)
                    : hfdea_csv_resume(path, names, n_columns, keep, &c);
  double row[WIDE_COLUMNS];
  for (int r = from; r < to && rc == HFDEA_OK; r++) {
    for (int k = 0; k < n_columns; k++) row[k] = value_of(r, k);
    rc = hfdea_csv_row(c, row);
  }
  if (hfdea_csv_close(&c) != HFDEA_OK && rc == HFDEA_OK) rc = HFDEA_ERR_IO;
  return rc;
}

static void test_layout(void) {
  static const char *const names[COLUMNS] = {"time_s", "a", "b", "c", "d", "e", "f", "g",
                                             "h", "i", "j", "k", "l", "m", "n", "o"};
  CHECK(write_table("table.csv", names, COLUMNS, 0, ROWS, -1) == HFDEA_OK);
  char *text = spawn_slurp("table.csv");
  CHECK(text != NULL);
  if (!text) return;
  long straddling, spaces, bytes;
  layout(text, &straddling, &spaces, &bytes);
  printf("%d rows of %d columns: %ld bytes, padding %ld (%.2f %%), rows crossing a block "
         "boundary: %ld\n", ROWS, COLUMNS, bytes, spaces, 100.0 * spaces / bytes, straddling);
  CHECK(straddling == 0);
  CHECK((double)spaces / (double)bytes < PADDING_MAX);
  CHECK(check_values(text, COLUMNS) == ROWS);

  /* resume after 1234 rows: the same bytes as the uninterrupted table */
  CHECK(write_table("resumed.csv", names, COLUMNS, 0, 2000, -1) == HFDEA_OK);
  CHECK(write_table("resumed.csv", names, COLUMNS, 1234, ROWS, 1234) == HFDEA_OK);
  char *again = spawn_slurp("resumed.csv");
  CHECK(again && strcmp(again, text) == 0);
  free(again);
  free(text);
}

static void test_long_header(void) {
  static char name_text[WIDE_COLUMNS][WIDE_NAME + 1];
  const char *names[WIDE_COLUMNS];
  for (int k = 0; k < WIDE_COLUMNS; k++) {
    snprintf(name_text[k], sizeof name_text[k], "a_rather_long_name_%05d", k);
    names[k] = name_text[k];
  }
  CHECK(write_table("wide.csv", names, WIDE_COLUMNS, 0, 20, -1) == HFDEA_OK);
  char *text = spawn_slurp("wide.csv");
  CHECK(text != NULL);
  if (!text) return;
  const long header = (long)(strchr(text, '\n') - text) + 1;
  long straddling, spaces, bytes;
  layout(text, &straddling, &spaces, &bytes);
  printf("%d columns: header %ld bytes, %ld bytes in all, rows crossing a boundary: %ld\n",
         WIDE_COLUMNS, header, bytes, straddling);
  CHECK(header > BLOCK / 2);
  /* the first row went in with the header (renamed into place together),
   * the others are placed off the boundaries */
  CHECK(straddling <= 1);
  CHECK(check_values(text, WIDE_COLUMNS) == 20);
  free(text);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  test_layout();
  test_long_header();
  CHECK_DONE();
}
