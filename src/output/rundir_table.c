/* A run's tables (rundir.h, "tables"): the one place where a table gets its
 * CSV file (claimed in the manifest, streamed or written whole) and/or its
 * place in the run's kept results, and where a table is read back from
 * either.  A kept table belongs to the run's store from the moment it is
 * opened, so the rows so far can be read while it grows; a table that is
 * not kept belongs to its writer until it is closed.
 *
 * A table a run with files opens (not one it resumes) keeps its rows in
 * memory even when the run keeps no results: once closed, it stays with the
 * run (hfdea_rundir_closed) and is read back from there.  Why: the main job
 * wrote history.csv (22 505 rows x 16 columns) and then parsed it again three
 * times (the summary's step response, two plots), 2.8 % of its run time; the
 * kept rows are the numbers the file reads back, exactly (out_table.h), so
 * what is read is the same to the last bit.  A resumed table's file holds
 * rows from before the resume that its kept rows lack: it is read from the
 * file. */
#include <stdio.h>

#include "hfdea/status.h"
#include "output/out_table.h"
#include "output/output.h"
#include "output/rundir.h"
#include "output/schema.h"

/* Longest path of a table's file or temporary. */
enum { TABLE_PATH = 4096 + 64 };

/* A new table for rd: kept in its store if it keeps (the store owns it),
 * else its rows kept for reading back after it is closed when `closed`. */
static int new_table(hfdea_rundir *rd, const char *rel, const hfdea_table_spec *spec,
                     int closed, hfdea_out_table **out) {
  hfdea_out_store *st = hfdea_rundir_store(rd);
  if (!st && closed) hfdea_rundir_forget_closed(rd, rel); /* the file is written again */
  HFDEA_CALL(hfdea_out_table_create(rel, spec, st != NULL || closed, out));
  if (st) HFDEA_CALL(hfdea_out_store_add_table(st, *out)); /* frees it on failure */
  return HFDEA_OK;
}

/* Undo new_table after a failure (a kept table stays, empty, in the store). */
static void drop_table(hfdea_rundir *rd, hfdea_out_table **t) {
  if (!hfdea_rundir_store(rd)) hfdea_out_table_free(t);
  *t = NULL;
}

int hfdea_rundir_table_open(hfdea_rundir *rd, const char *rel, const hfdea_table_spec *spec,
                            hfdea_table_mode mode, hfdea_out_table **out) {
  *out = NULL;
  hfdea_out_table *t = NULL;
  HFDEA_CALL(new_table(rd, rel, spec, hfdea_rundir_has_files(rd), &t));
  if (!hfdea_rundir_has_files(rd)) {
    *out = t;
    return HFDEA_OK;
  }
  char path[TABLE_PATH];
  hfdea_csv *csv = NULL;
  int rc = mode == HFDEA_TABLE_WHOLE ? hfdea_rundir_begin(rd, rel, path, sizeof path)
                                     : hfdea_rundir_claim(rd, rel, path, sizeof path);
  if (rc == HFDEA_OK) rc = hfdea_csv_open(path, spec->names, spec->n_columns, &csv);
  if (rc != HFDEA_OK) {
    drop_table(rd, &t);
    return rc; /* the trace says why */
  }
  hfdea_out_table_set_csv(t, csv, mode == HFDEA_TABLE_WHOLE);
  *out = t;
  return HFDEA_OK;
}

int hfdea_rundir_table_resume(hfdea_rundir *rd, const char *rel, const hfdea_table_spec *spec,
                              long keep_rows, hfdea_out_table **out) {
  *out = NULL;
  char path[TABLE_PATH];
  hfdea_csv *csv = NULL;
  HFDEA_CALL(hfdea_rundir_claim(rd, rel, path, sizeof path)); /* needs files */
  HFDEA_CALL(hfdea_csv_resume(path, spec->names, spec->n_columns, keep_rows, &csv));
  hfdea_out_table *t = NULL;
  hfdea_rundir_forget_closed(rd, rel); /* its file is written again */
  const int rc = new_table(rd, rel, spec, 0, &t);
  if (rc != HFDEA_OK) {
    hfdea_csv_close(&csv);
    return rc;
  }
  hfdea_out_table_set_csv(t, csv, 0);
  *out = t;
  return HFDEA_OK;
}

int hfdea_rundir_table_close(hfdea_rundir *rd, hfdea_out_table **t, int rc) {
  if (!t || !*t) return rc;
  const int whole = hfdea_out_table_whole(*t);
  char rel[TABLE_PATH];
  snprintf(rel, sizeof rel, "%s", hfdea_out_table_rel(*t));
  int crc = hfdea_out_table_close_csv(*t);
  if (whole) crc = hfdea_rundir_commit(rd, rel, rc == HFDEA_OK ? crc : rc);
  /* the rows are kept to be read back when its file is there, whole */
  const int file_there = crc == HFDEA_OK && (!whole || rc == HFDEA_OK);
  if (!hfdea_rundir_store(rd) && hfdea_out_table_keeps(*t) && file_there) {
    crc = hfdea_rundir_keep_closed(rd, *t);
    *t = NULL;
  } else {
    drop_table(rd, t);
  }
  return rc == HFDEA_OK ? crc : rc;
}

/* The kept table `rel`: the run's results, or a closed table's rows. */
static const hfdea_out_table *kept_table(const hfdea_rundir *rd, const char *rel) {
  const hfdea_out_table *t = hfdea_out_store_table(hfdea_rundir_store(rd), rel);
  return t ? t : hfdea_out_store_table(hfdea_rundir_closed(rd), rel);
}

int hfdea_rundir_has_table(const hfdea_rundir *rd, const char *rel) {
  if (kept_table(rd, rel)) return 1;
  char path[TABLE_PATH];
  if (!hfdea_rundir_has_files(rd) || hfdea_rundir_path(rd, rel, path, sizeof path) != HFDEA_OK) {
    hfdea_error_clear();
    return 0;
  }
  FILE *f = fopen(path, "rb");
  if (f) fclose(f);
  return f != NULL;
}

int hfdea_rundir_read_table(const hfdea_rundir *rd, const char *rel, hfdea_table *out) {
  const hfdea_out_table *t = kept_table(rd, rel);
  if (t) return hfdea_out_table_copy(t, out);
  if (!hfdea_rundir_has_files(rd))
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "%s: the run has no such table", rel);
  char path[TABLE_PATH];
  HFDEA_CALL(hfdea_rundir_path(rd, rel, path, sizeof path));
  HFDEA_CALL(hfdea_table_read(path, out));
  return HFDEA_OK;
}
