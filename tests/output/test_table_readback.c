/* A run's tables read back without their files (src/output/rundir_table.c):
 * a table a run with files wrote and closed is read from the rows it kept,
 * and those are, bit for bit, what the file reads back (hfdea_table_read),
 * over values chosen to break a careless copy: both zeros, subnormals, the
 * largest and smallest doubles, NaN and both infinities, random bit patterns,
 * a text column and a points-style blank NaN.
 *
 * - The read comes from memory: after the close the file is overwritten with
 *   other numbers and the run still reads the rows it wrote.
 * - A table the run opens again is read from its new rows (from the file
 *   while it is open, from memory once closed), never the old ones.
 * - A resumed table (--resume) is read from its file: its kept rows lack the
 *   rows before the resume, which the file has.
 * - A whole table whose write failed is not kept (no file, no table). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hfdea/status.h"
#include "output/out_table.h"
#include "output/output.h"
#include "output/rundir.h"
#include "rundir_check.h"
#include "workdir.h"

enum { COLUMNS = 6, ROWS = 2000, EDGE_VALUES = 14, RESUMED_KEEP = 700 };

static const hfdea_rundir_info info = {"test", "readback-test", "transient"};
static const char *const names[COLUMNS] = {"time_s", "a", "b", "c", "method", "d"};
static const char *const units[COLUMNS] = {"s", "V", "m", "1", "", "N"};

/* A reproducible stream of 64-bit numbers (xorshift64*). */
static uint64_t next_bits(uint64_t *state) {
  *state ^= *state >> 12;
  *state ^= *state << 25;
  *state ^= *state >> 27;
  return *state * 2685821657736338717ULL;
}

/* Value of row r, column k: an edge value, a random bit pattern (any
 * exponent, NaN and infinities among them) or a random double of the
 * magnitudes a history has. */
static double value_of(int r, int k, uint64_t *state) {
  const double edge[EDGE_VALUES] = {0.0, -0.0, 5e-324, -4.9406564584124654e-324,
                                    2.2250738585072009e-308, 2.2250738585072014e-308,
                                    1.7976931348623157e308, -1.7976931348623157e308,
                                    NAN, INFINITY, -INFINITY, 0.1, 1e16, 123456789012345678.0};
  const uint64_t bits = next_bits(state);
  if ((r + k) % 5 == 0) return edge[(size_t)(r * 3 + k) % EDGE_VALUES];
  if ((r + k) % 5 == 1) {
    double d;
    memcpy(&d, &bits, sizeof d);
    return d;
  }
  return ldexp((double)(bits >> 11), -53) * pow(10.0, (double)(r % 24) - 12.0) *
         ((bits & 1) ? -1.0 : 1.0);
}

/* Write rows [from, to) of the test table into t. */
static void fill(hfdea_out_table *t, int from, int to) {
  uint64_t state = 0x9e3779b97f4a7c15ULL;
  for (int r = 0; r < to; r++) {
    double row[COLUMNS];
    for (int k = 0; k < COLUMNS; k++) row[k] = value_of(r, k, &state);
    row[0] = r * 0.002;
    if (r >= from) CHECK(hfdea_out_table_row(t, row, r % 2 ? "fft" : "sine fit") == HFDEA_OK);
  }
}

/* 1 if a and b hold the same names and the same numbers bit for bit (any
 * NaN equals any NaN: the reader gives strtod's). */
static int same_table(const hfdea_table *a, const hfdea_table *b) {
  if (a->n_rows != b->n_rows || a->n_columns != b->n_columns) return 0;
  for (int c = 0; c < a->n_columns; c++)
    if (strcmp(a->names[c], b->names[c])) return 0;
  for (size_t i = 0; i < (size_t)a->n_rows * (size_t)a->n_columns; i++) {
    const double x = a->data[i], y = b->data[i];
    if (isnan(x) || isnan(y)) {
      if (!(isnan(x) && isnan(y))) return 0;
    } else if (memcmp(&x, &y, sizeof x)) {
      return 0;
    }
  }
  return 1;
}

/* The run's read of `rel` equals the file's parse; the table's rows. */
static int read_equals_file(hfdea_rundir *rd, const char *rel) {
  char path[RC_PATH];
  hfdea_table kept, file;
  CHECK(hfdea_rundir_path(rd, rel, path, sizeof path) == HFDEA_OK);
  CHECK(hfdea_rundir_read_table(rd, rel, &kept) == HFDEA_OK);
  CHECK(hfdea_table_read(path, &file) == HFDEA_OK);
  CHECKF(same_table(&kept, &file), "%s: %d rows kept, %d in the file", rel, kept.n_rows,
         file.n_rows);
  const int rows = kept.n_rows;
  hfdea_table_free(&kept);
  hfdea_table_free(&file);
  return rows;
}

static void open_fill_close(hfdea_rundir *rd, const char *rel, hfdea_table_mode mode, int blank) {
  const hfdea_table_spec spec = {names, units, COLUMNS, 4};
  hfdea_out_table *t = NULL;
  CHECK(hfdea_rundir_table_open(rd, rel, &spec, mode, &t) == HFDEA_OK);
  if (blank) hfdea_out_table_blank_nan(t);
  fill(t, 0, ROWS);
  CHECK(hfdea_rundir_table_close(rd, &t, HFDEA_OK) == HFDEA_OK);
}

static void closed_tables(const char *dir) {
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  open_fill_close(rd, "history.csv", HFDEA_TABLE_STREAM, 0);
  open_fill_close(rd, "points.csv", HFDEA_TABLE_WHOLE, 1);
  CHECK(read_equals_file(rd, "history.csv") == ROWS);
  CHECK(read_equals_file(rd, "points.csv") == ROWS);
  /* from memory: the file now says otherwise, the run still reads its rows */
  rc_write(dir, "history.csv", "time_s,a,b,c,method,d\n1,2,3,4,5,6\n");
  hfdea_table t;
  CHECK(hfdea_rundir_read_table(rd, "history.csv", &t) == HFDEA_OK);
  CHECK(t.n_rows == ROWS && t.data[COLUMNS] == 0.002);
  hfdea_table_free(&t);
  /* opened again: its new rows, from the file while open, from memory after */
  const hfdea_table_spec spec = {names, units, COLUMNS, 4};
  hfdea_out_table *again = NULL;
  CHECK(hfdea_rundir_table_open(rd, "history.csv", &spec, HFDEA_TABLE_STREAM, &again) == HFDEA_OK);
  fill(again, ROWS - 3, ROWS);
  CHECK(read_equals_file(rd, "history.csv") == 3);
  CHECK(hfdea_rundir_table_close(rd, &again, HFDEA_OK) == HFDEA_OK);
  CHECK(read_equals_file(rd, "history.csv") == 3);
  /* a whole table that failed: neither file nor table */
  CHECK(hfdea_rundir_table_open(rd, "sweep.csv", &spec, HFDEA_TABLE_WHOLE, &again) == HFDEA_OK);
  fill(again, 0, 2);
  CHECK(hfdea_rundir_table_close(rd, &again, HFDEA_ERR_SOLVER) == HFDEA_ERR_SOLVER);
  CHECK(!hfdea_rundir_has_table(rd, "sweep.csv"));
  CHECK(hfdea_rundir_finish(rd, 0) == HFDEA_OK);
  hfdea_rundir_free(&rd);
}

static void resumed_table(const char *dir) {
  hfdea_rundir *rd = NULL;
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_NEW, &info, 1, &rd) == HFDEA_OK);
  open_fill_close(rd, "history.csv", HFDEA_TABLE_STREAM, 0);
  hfdea_rundir_free(&rd);
  CHECK(hfdea_rundir_open(dir, HFDEA_RUNDIR_RESUME, &info, 1, &rd) == HFDEA_OK);
  const hfdea_table_spec spec = {names, units, COLUMNS, 4};
  hfdea_out_table *t = NULL;
  CHECK(hfdea_rundir_table_resume(rd, "history.csv", &spec, RESUMED_KEEP, &t) == HFDEA_OK);
  fill(t, RESUMED_KEEP, ROWS);
  CHECK(hfdea_rundir_table_close(rd, &t, HFDEA_OK) == HFDEA_OK);
  /* every row, the ones before the resume included */
  CHECK(read_equals_file(rd, "history.csv") == ROWS);
  hfdea_rundir_free(&rd);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  if (system("rm -rf rb-closed rb-resumed") != 0) return 2;
  closed_tables("rb-closed");
  resumed_table("rb-resumed");
  CHECK_DONE();
}
