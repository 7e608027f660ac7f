/* libFuzzer target: the CSV readers -- the protocol table of a
 * `protocol: {type: table}`, the uniaxial data of `hfdea fit`, the measured
 * points of `compare:`, the shared measured-data reader itself with a
 * consumer of every dimension, uncertainty columns and blank cells
 * (src/output/csv_read.h), and the reader of hfdea's own tables (plots,
 * check).  The first byte picks the reader ('t', 'f', 'c', 'd', 'i' -- the
 * same consumer ignoring unknown columns --, anything
 * else: tables); the rest is the file.  Every input must be read or refused
 * with a message -- no crash, leak, undefined behaviour or hang -- and what
 * is read keeps the reader's promises (finite SI numbers where no blank is
 * allowed, positions within the file). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <math.h>

#include "fit/fit.h"
#include "hfdea/status.h"
#include "output/csv_read.h"
#include "output/output.h"
#include "study_io/compare.h"
#include "scenario/source.h"

static char path_[64];

static void remove_input(void) { remove(path_); }

/* The readers take a path: the input goes to a per-process file, in memory
 * (/dev/shm) where there is one. */
static int write_input(const uint8_t *data, size_t size) {
  if (!path_[0]) {
    snprintf(path_, sizeof path_, "%s/hfdea-fuzz-csv-%ld.csv",
             access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp", (long)getpid());
    atexit(remove_input);
  }
  FILE *f = fopen(path_, "wb");
  if (!f) return 0;
  const int ok = fwrite(data, 1, size, f) == size;
  return fclose(f) == 0 && ok;
}

/* A consumer of every dimension, with uncertainties and blank cells. */
static const hfdea_data_quantity quantities_[] = {
    {"voltage", HFDEA_DIM_VOLTAGE, HFDEA_DATA_SIGMA, "V"},
    {"time", HFDEA_DIM_TIME, 0, "t_s"},
    {"axial_strain", HFDEA_DIM_NONE, HFDEA_DATA_BLANK | HFDEA_DATA_SIGMA, NULL},
    {"strain", HFDEA_DIM_NONE, HFDEA_DATA_BLANK, NULL},
    {"length", HFDEA_DIM_LENGTH, HFDEA_DATA_BLANK, NULL},
    {"force", HFDEA_DIM_FORCE, HFDEA_DATA_BLANK | HFDEA_DATA_SIGMA, NULL},
    {"charge", HFDEA_DIM_CHARGE, 0, NULL},
    {"current", HFDEA_DIM_CURRENT, HFDEA_DATA_BLANK, NULL},
    {"capacitance", HFDEA_DIM_CAPACITANCE, HFDEA_DATA_BLANK, NULL},
    {"stress", HFDEA_DIM_PRESSURE, 0, NULL}};

static void fuzz_data(int ignore_others) {
  const hfdea_data_spec spec = {"voltage_V,axial_strain", quantities_,
                                (int)(sizeof quantities_ / sizeof quantities_[0]), ignore_others};
  hfdea_data_table t;
  if (hfdea_data_read(path_, &spec, &t) != HFDEA_OK) {
    if (!*hfdea_error_message() || t.values || t.n_rows) abort();
    return;
  }
  for (int r = 0; r < t.n_rows; r++) {
    if (t.line[r] <= t.header_line || (r && t.line[r] <= t.line[r - 1])) abort();
    for (int c = 0; c < t.n_columns; c++) {
      const double v = hfdea_data_value(&t, r, c);
      const int q = t.columns[c].quantity;
      if (q >= 0 && !(quantities_[q].flags & HFDEA_DATA_BLANK) && !isfinite(v)) abort();
      if (q >= 0 && !isnan(v) && !isfinite(v)) abort();
      if (t.at[(size_t)r * (size_t)t.n_columns + (size_t)c] < 1) abort();
    }
  }
  for (int q = 0; q < (int)(sizeof quantities_ / sizeof quantities_[0]); q++)
    (void)hfdea_data_find(&t, q, q % 2);
  if (t.n_rows && hfdea_data_require(&t, 0) != HFDEA_OK && !*hfdea_error_message()) abort();
  hfdea_data_free(&t);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 1 || !write_input(data + 1, size - 1)) return 0;
  if (data[0] == 't') {
    hfdea_protocol p;
    memset(&p, 0, sizeof p);
    p.type = HFDEA_PROTOCOL_TABLE;
    snprintf(p.table_file, sizeof p.table_file, "%s", path_);
    hfdea_source *src = NULL;
    if (hfdea_source_create(&p, &src) == HFDEA_OK) {
      /* the voltage anywhere in (and past) the table */
      const double t_end = hfdea_source_end(src);
      for (int k = 0; k <= 8; k++) (void)hfdea_source_voltage(src, t_end * k / 7.0);
      const hfdea_breakpoint *bp;
      const int n = hfdea_source_breakpoints(src, &bp);
      for (int k = 1; k < n; k++)
        if (bp[k].t <= bp[k - 1].t) abort(); /* the integrator's stop times go forward */
    } else if (!*hfdea_error_message()) {
      abort();
    }
    hfdea_source_free(&src);
  } else if (data[0] == 'f') {
    hfdea_uniaxial_data d;
    memset(&d, 0, sizeof d);
    if (hfdea_uniaxial_read(path_, &d) == HFDEA_OK) {
      for (int i = 0; i < d.n; i++)
        if (!(d.stretch[i] > 0.0)) abort(); /* documented: every stretch > 0 */
    } else if (!*hfdea_error_message()) {
      abort();
    }
    hfdea_uniaxial_free(&d);
  } else if (data[0] == 'c') {
    hfdea_compare c;
    char why[1024];
    if (hfdea_compare_load(path_, &c, why, sizeof why) == HFDEA_OK) {
      for (int i = 0; i < c.n; i++)
        if (!isfinite(c.x[i])) abort(); /* every measured point has its abscissa */
      hfdea_compare_release(&c);
    } else if (!why[0]) {
      abort();
    }
  } else if (data[0] == 'd' || data[0] == 'i') {
    fuzz_data(data[0] == 'i');
  } else {
    hfdea_table t;
    if (hfdea_table_read(path_, &t) == HFDEA_OK) {
      for (int c = 0; c < t.n_columns; c++) (void)hfdea_table_column(&t, t.names[c]);
      hfdea_table_free(&t);
    }
  }
  hfdea_error_clear();
  return 0;
}
