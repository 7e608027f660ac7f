/* Sweep study: the inner study (static or transient) at every value of one
 * numeric key, optionally holding another key fixed (the paper's inner
 * diameter study holds geometry.wall_thickness).  Each run writes its full
 * outputs into <dir>/sweep-NNN/, a run directory of its own (its manifest
 * there, the folder listed in the sweep's); sweep.csv gathers the swept
 * value and the steady columns of every level of every run and is written
 * whole at the end.  Under mpirun the values are shared among the ranks
 * (study/distribute.h); each rank writes the sweep-NNN/ directories of its
 * own values (one shared output directory, as on one machine), rank 0 alone
 * sweep.csv, the plot and the sweep's manifest. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/output.h"
#include "output/plot.h"
#include "output/schema.h"
#include "study/distribute.h"
#include "study/study_impl.h"

enum { SWEEP_MAX_COLUMNS = 64 };

/* ---- one point: run the inner study, pack its steady rows ------------------
 *
 * A point's result travels as bytes (from another MPI rank or from this
 * process): a header of int32 [table_status, n_rows, n_columns, names_bytes],
 * the column names (each '\0'-terminated), then the rows as doubles.  The
 * doubles are those read back from the point's steady.csv, exactly as the
 * serial sweep always gathered them, so sweep.csv is the same byte for byte
 * however the points were distributed. */
enum { PACK_HEADER_INTS = 4 };

typedef struct sweep_ctx {
  const hfdea_scenario *s;
  hfdea_rundir *rd;
  hfdea_console *con;
  const hfdea_run_options *opt;
  hfdea_scenario *run;        /* work copy of the scenario */
  hfdea_diagnostics *diag;
} sweep_ctx;

static int pack_table(const hfdea_table *t, int table_status, void **data, size_t *size) {
  size_t names_bytes = 0;
  for (int c = 0; c < t->n_columns; c++) names_bytes += strlen(t->names[c]) + 1;
  const size_t values = (size_t)t->n_rows * (size_t)t->n_columns;
  const size_t head = sizeof(int32_t) * PACK_HEADER_INTS;
  const size_t bytes = head + names_bytes + sizeof(double) * values;
  unsigned char *p = malloc(bytes);
  if (!p) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%zu bytes of sweep results", bytes);
  const int32_t h[PACK_HEADER_INTS] = {table_status, t->n_rows, t->n_columns,
                                       (int32_t)names_bytes};
  memcpy(p, h, head);
  size_t off = head;
  for (int c = 0; c < t->n_columns; c++) {
    const size_t l = strlen(t->names[c]) + 1;
    memcpy(p + off, t->names[c], l);
    off += l;
  }
  if (values) memcpy(p + off, t->data, sizeof(double) * values);
  *data = p;
  *size = bytes;
  return HFDEA_OK;
}

/* The unpacked view of a point's bytes (names point into the bytes). */
typedef struct packed_rows {
  int table_status, n_rows, n_columns;
  const char *names[SWEEP_MAX_COLUMNS];
  const unsigned char *rows_bytes; /* doubles, maybe unaligned: read with memcpy */
} packed_rows;

static int unpack_table(const void *data, size_t size, packed_rows *u) {
  const size_t head = sizeof(int32_t) * PACK_HEADER_INTS;
  int32_t h[PACK_HEADER_INTS];
  if (!data || size < head) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "short sweep result (%zu bytes)", size);
  memcpy(h, data, head);
  if (h[1] < 0 || h[2] < 0 || h[2] + 1 > SWEEP_MAX_COLUMNS || h[3] < 0 ||
      head + (size_t)h[3] + sizeof(double) * (size_t)h[1] * (size_t)h[2] != size)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "malformed sweep result (%zu bytes)", size);
  u->table_status = h[0];
  u->n_rows = h[1];
  u->n_columns = h[2];
  const char *q = (const char *)data + head, *names_end = q + h[3];
  for (int c = 0; c < u->n_columns; c++) {
    if (q >= names_end) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "malformed sweep result names");
    u->names[c] = q;
    q += strlen(q) + 1;
  }
  u->rows_bytes = (const unsigned char *)names_end;
  return HFDEA_OK;
}

int hfdea_sweep_point_scenario(const hfdea_scenario *s, int i, hfdea_scenario *run,
                               hfdea_diagnostics *diag) {
  *run = *s;
  const int before = hfdea_diagnostics_count(diag);
  if (hfdea_scenario_set_number(run, s->sweep.parameter, s->sweep.values[i], s->sweep.hold,
                                diag) != HFDEA_OK) {
    hfdea_error_clear();
    /* exit2: sweep-value */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: sweep.values: value %d (%s = %.17g) makes an invalid "
                "scenario (found: %s; expected every value to pass the scenario's checks)",
                s->source_path, i + 1, s->sweep.parameter, s->sweep.values[i],
                hfdea_diagnostics_count(diag) > before
                    ? hfdea_diagnostics_message(diag, before)
                    : "invalid");
  }
  run->study = s->sweep.inner_study;
  run->has_sweep = 0;
  return HFDEA_OK;
}

/* The inner study of point i in its own run directory (sweep-NNN/). */
static int point_run(sweep_ctx *c, int i, hfdea_rundir **child) {
  const hfdea_scenario *s = c->s;
  char name[32];
  snprintf(name, sizeof name, HFDEA_SWEEP_POINT_FORMAT, i + 1);
  const hfdea_rundir_info info = {hfdea_version(), s->name,
                                  hfdea_study_name(c->run->study)};
  HFDEA_CALL(hfdea_rundir_open_run(c->rd, name, &info, child));
  hfdea_console_line(c->con, "sweep point %d/%d: %s = %.6g", i + 1, s->sweep.n_values,
                     s->sweep.parameter, s->sweep.values[i]);
  const int rc = c->run->study == HFDEA_STUDY_STATIC
                     ? hfdea_study_static(c->run, *child, c->con, c->opt)
                     : hfdea_study_transient(c->run, *child, c->con, c->opt);
  const int frc = hfdea_rundir_finish(*child, hfdea_status_exit_code(rc));
  return rc != HFDEA_OK ? rc : frc;
}

/* Point i: the inner study at value i in <dir>/sweep-NNN/, then its steady
 * rows (also from a run that stopped on an event: what converged is kept). */
static int sweep_point(void *vctx, int i, void **data, size_t *size) {
  sweep_ctx *c = vctx;
  const hfdea_scenario *s = c->s;
  *data = NULL;
  *size = 0;
  /* no data on failure: the sweep ends here without rows of this point
   * (hfdea_study_check_inputs has tried every value before the run) */
  int rc = hfdea_sweep_point_scenario(s, i, c->run, c->diag);
  if (rc != HFDEA_OK) return rc;
  hfdea_rundir *child = NULL;
  rc = point_run(c, i, &child);
  hfdea_table t = {0};
  char path[HFDEA_PATH_LEN + 64];
  int trc = child ? hfdea_rundir_path(child, HFDEA_FILE_STEADY, path, sizeof path)
                  : HFDEA_RECORD(HFDEA_ERR_IO, "no run folder");
  if (trc == HFDEA_OK) trc = hfdea_table_read(path, &t);
  if (trc == HFDEA_OK && t.n_columns + 1 > SWEEP_MAX_COLUMNS)
    trc = HFDEA_RECORD(HFDEA_ERR_INTERNAL,
                           "steady.csv has %d columns", t.n_columns);
  hfdea_rundir_free(&child);
  const hfdea_table none = {0};
  int prc = pack_table(trc == HFDEA_OK ? &t : &none, trc, data, size);
  hfdea_table_free(&t);
  if (rc == HFDEA_OK) rc = trc;
  if (rc == HFDEA_OK) rc = prc;
  return rc;
}

/* Append the rows of one point to sweep.csv (written whole: its temporary),
 * with the value first (the header from the first point that has rows). */
static int gather_rows(hfdea_rundir *rd, hfdea_csv **csv, const char *parameter, double value,
                       const packed_rows *u) {
  int rc = HFDEA_OK;
  if (!*csv) {
    const char *names[SWEEP_MAX_COLUMNS];
    char tmp[HFDEA_PATH_LEN + 64];
    names[0] = parameter;
    for (int c = 0; c < u->n_columns; c++) names[c + 1] = u->names[c];
    rc = hfdea_rundir_begin(rd, HFDEA_FILE_SWEEP, tmp, sizeof tmp);
    if (rc == HFDEA_OK) rc = hfdea_csv_open(tmp, names, u->n_columns + 1, csv);
  }
  double row[SWEEP_MAX_COLUMNS];
  const size_t row_bytes = sizeof(double) * (size_t)u->n_columns;
  for (int r = 0; r < u->n_rows && rc == HFDEA_OK; r++) {
    row[0] = value;
    memcpy(row + 1, u->rows_bytes + (size_t)r * row_bytes, row_bytes);
    rc = hfdea_csv_row(*csv, row);
  }
  return rc;
}

/* The status of point i as this rank's trace (rank 0, gathering). */
static int point_status(const hfdea_point_result *r, int i) {
  if (r->status == HFDEA_OK || r->rank == 0) return r->status; /* its trace is ours */
  /* a failure on another rank: its innermost message on this trace */
  hfdea_error_clear();
  return HFDEA_RECORD(r->status, "sweep point %d (rank %d): %s",
                          i + 1, r->rank, r->message);
}

/* Rank 0: sweep.csv from the gathered points, in point order up to the
 * first failed point, as the serial loop did.  *done: runs with rows. */
static int write_sweep(sweep_ctx *c, hfdea_point_result *res, int *done, long *rows) {
  const hfdea_scenario *s = c->s;
  char name[32];
  hfdea_csv *csv = NULL;
  int rc = HFDEA_OK;
  for (int i = 0; i < s->sweep.n_values && rc == HFDEA_OK; i++) {
    const hfdea_point_result *r = &res[i];
    if (!r->ran) {
      rc = HFDEA_RECORD(HFDEA_ERR_INTERNAL,
                            "sweep point %d was not run", i + 1); /* cannot happen */
      break;
    }
    snprintf(name, sizeof name, HFDEA_SWEEP_POINT_FORMAT, i + 1);
    /* a point of another rank: its folder is the sweep's too */
    int grc = r->rank != 0 ? hfdea_rundir_add_run(c->rd, name) : HFDEA_OK;
    packed_rows u = {0};
    if (grc == HFDEA_OK && r->data) grc = unpack_table(r->data, r->size, &u);
    if (grc == HFDEA_OK && r->data && u.table_status == HFDEA_OK) {
      grc = gather_rows(c->rd, &csv, s->sweep.parameter, s->sweep.values[i], &u);
      if (grc == HFDEA_OK && u.n_rows > 0) (*done)++; /* a run with rows to plot */
      *rows += u.n_rows;
    }
    rc = r->status == HFDEA_OK ? grc : point_status(r, i);
  }
  /* no point with rows: no table */
  const int opened = csv != NULL;
  int crc = hfdea_csv_close(&csv);
  if (opened) crc = hfdea_rundir_commit(c->rd, HFDEA_FILE_SWEEP, crc);
  return rc == HFDEA_OK ? crc : rc;
}

int hfdea_study_sweep(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                      const hfdea_run_options *opt) {
  const int n = s->sweep.n_values;
  sweep_ctx ctx = {s, rd, con, opt, malloc(sizeof *ctx.run), hfdea_diagnostics_create()};
  hfdea_point_result *res = calloc((size_t)n, sizeof *res);
  if (!ctx.run || !ctx.diag || !res) {
    free(ctx.run);
    free(res);
    hfdea_diagnostics_free(&ctx.diag);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "sweep");
  }
  /* Every rank runs its share of the points (all of them when serial); rank
   * 0 alone writes sweep.csv and the plot, from the gathered results. */
  int rc = hfdea_distribute_points(n, sweep_point, &ctx, res);
  int done = 0;
  long rows = 0;
  if (rc == HFDEA_OK && hfdea_rundir_writes(rd)) {
    rc = write_sweep(&ctx, res, &done, &rows);
    if (s->output.plots && done > 1) hfdea_study_plot_warn(con, hfdea_study_plot_sweep(s, rd));
    /* the sweep's summary: its points, not the last point's state */
    hfdea_run_summary *m = &con->summary;
    m->has_reference = m->has_final = 0;
    m->pull_in = HFDEA_PULL_IN_UNKNOWN;
    snprintf(m->note, sizeof m->note, "points            %d of %d with rows; %s: %ld rows",
             done, n, HFDEA_FILE_SWEEP, rows);
  }
  hfdea_point_results_free(res, n);
  free(res);
  hfdea_diagnostics_free(&ctx.diag);
  free(ctx.run);
  return rc;
}
