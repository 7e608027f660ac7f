/* Checkpoints of a transient study: everything needed to continue an
 * interrupted run exactly where it was, in one versioned binary file.
 *
 * Layout (native byte order, checked by a marker):
 *   "HFDEACKP"                  8 bytes  magic
 *   u32 format version          (HFDEA_CHECKPOINT_VERSION)
 *   u32 byte-order marker       0x01020304
 *   u64 n, then n bytes         the resolved scenario (JSON, output directory blanked)
 *   i64 state size N
 *   f64 t, f64 time of the last history row
 *   i64 x 7                     breakpoint, next history row, next field time,
 *                               next checkpoint, history rows, steady rows,
 *                               field snapshots written (n_fields)
 *   i64 x 6                     solver statistics so far (steps, residual and
 *                               Jacobian evaluations, nonlinear iterations,
 *                               nonlinear and error-test failures); no wall
 *                               times, so that a checkpoint is as
 *                               deterministic as the run
 *   f64 x 3                     the dwell being settled: its quantity at the
 *                               dwell's start, lowest and highest value in
 *                               its last part so far (study/settle.h)
 *   f64 x n_fields              stamps of the field snapshots
 *   f64 x N, f64 x N            y and y'
 *   u64 FNV-1a 64 of every byte above
 * The file is written to <path>.tmp, synced and renamed over <path>, so a
 * kill at any moment leaves the previous checkpoint or the new one whole. */
#ifndef HFDEA_STUDY_IO_CHECKPOINT_H
#define HFDEA_STUDY_IO_CHECKPOINT_H

#include <stddef.h>
#include <stdint.h>

#include "hfdea/scenario.h"
#include "solver/transient.h"

/* 2: the scenario text is written by the outputs' JSON writer (indented
 * like summary.json); a version-1 file would only ever differ in it. */
/* 3: the settling state of the dwell in progress (steady.csv's settled). */
enum { HFDEA_CHECKPOINT_VERSION = 3 };

/* Its file name in the output directory: HFDEA_FILE_CHECKPOINT (output/schema.h). */

typedef struct hfdea_checkpoint {
  char *scenario;          /* resolved scenario text (owned)                    */
  size_t scenario_length;  /* bytes                                             */
  long n_state;            /* DAE state size                                    */
  double t;                /* s, time of the state                              */
  double history_t;        /* s, time of the last history.csv row               */
  long breakpoint;         /* index of the protocol breakpoint being approached */
  long next_output;        /* index k of the next history time k * interval     */
  long next_field;         /* index of the next output.fields time              */
  long next_checkpoint;    /* index k of the next checkpoint time               */
  long history_rows;       /* rows of history.csv at t (header not counted)     */
  long steady_rows;        /* rows of steady.csv at t                           */
  long n_fields;           /* field snapshots written                           */
  double settle[3];        /* the dwell in progress: start value, low, high     */
  double *field_stamps;    /* n_fields stamps (owned)                           */
  hfdea_transient_stats stats; /* counters so far (the seconds are not saved)   */
  double *y, *yp;          /* n_state values each (owned)                       */
} hfdea_checkpoint;

/* FNV-1a 64-bit hash of `n` bytes, continuing from `h` (start with
 * HFDEA_FNV1A64_INIT). */
#define HFDEA_FNV1A64_INIT UINT64_C(0xcbf29ce484222325)
uint64_t hfdea_fnv1a64(uint64_t h, const void *data, size_t n);

/* The text a checkpoint identifies its scenario by: the resolved scenario as
 * JSON with output.directory blanked (the outputs may be moved or written
 * with -o).
 *   text    out  new NUL-terminated string (free())
 *   length  out  its length */
int hfdea_checkpoint_scenario_text(const hfdea_scenario *s, char **text, size_t *length);

/* Write `c` to `path` atomically (temporary file, fsync, rename). */
int hfdea_checkpoint_write(const char *path, const hfdea_checkpoint *c);

/* Read and verify a checkpoint.
 *   c   out  filled on HFDEA_OK (hfdea_checkpoint_release); zeroed on error
 * Returns HFDEA_ERR_IO if unreadable; HFDEA_ERR_INPUT, with a message saying
 * what is wrong, for a file that is not a checkpoint, of another format
 * version or byte order, truncated, or whose checksum does not match. */
int hfdea_checkpoint_read(const char *path, hfdea_checkpoint *c);

/* HFDEA_OK if the checkpoint was written for the scenario with this text;
 * HFDEA_ERR_INPUT naming the first line that differs otherwise. */
int hfdea_checkpoint_match(const hfdea_checkpoint *c, const char *path, const char *text,
                           size_t length);

/* Free what `c` owns and zero it (NULL-safe members). */
void hfdea_checkpoint_release(hfdea_checkpoint *c);

#endif
