/* libFuzzer target: the CSV readers -- the protocol table (t,V) of a
 * `protocol: {type: table}`, the uniaxial data of `hfdea fit`, and the
 * reader of hfdea's own tables (plots, check).  The first byte picks the
 * reader ('t', 'f', anything else: tables); the rest is the file.  Every
 * input must be read or refused with a message -- no crash, leak, undefined
 * behaviour or hang. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fit/fit.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "study/source.h"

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
