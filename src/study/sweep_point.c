/* One point of a sweep (sweep_impl.h): its scenario, its inner study in its
 * own folder, its status, its pull-in located (pullin.h), point.csv, and the
 * outcome packed from the folder's files for the process that gathers.
 *
 * The packed bytes: int32 [kept, n_rows, n_columns, names_bytes], the
 * HFDEA_POINT_VALUES doubles of point.csv, the steady column names (each
 * '\0'-terminated), then the steady rows as doubles -- all read back from
 * the files, so a point run now, run by a worker or another rank, or kept
 * from an interrupted run gives the same bytes.  A point run now is read
 * back through its run directory, so a sweep without an output directory
 * (a point's folder kept in memory only) packs the same bytes too. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "output/out_table.h"
#include "output/output.h"
#include "output/schema.h"
#include "study/pullin.h"
#include "study/sweep_impl.h"

enum { PACK_INTS = 4, NAME_LEN = 32, MESSAGE_LEN = 1024 };

const char *const hfdea_point_columns[HFDEA_POINT_VALUES] = {
    "status_code",      "pullin_located",      "pullin_voltage_V",
    "pullin_bound_V",   "pullin_charge_C",     "pullin_axial_strain",
    "pullin_inner_radial_strain", "pullin_outer_radial_strain", "wall_seconds"};

static const char *const status_names[HFDEA_POINT_STATUSES] = {"ok", "pullin", "breakdown",
                                                               "failed"};

const char *hfdea_point_status_name(hfdea_point_status st) {
  return st >= 0 && st < HFDEA_POINT_STATUSES ? status_names[st] : "failed";
}

int hfdea_sweep_point_scenario(const hfdea_scenario *s, int i, hfdea_scenario *run,
                               hfdea_diagnostics *diag) {
  *run = *s;
  const int nk = hfdea_sweep_key_count(s);
  const char *keys[HFDEA_MAX_SWEEP_KEYS];
  double values[HFDEA_MAX_SWEEP_KEYS];
  for (int k = 0; k < nk; k++) {
    keys[k] = hfdea_sweep_key(s, k);
    values[k] = hfdea_sweep_value(s, i, k);
  }
  const int before = hfdea_diagnostics_count(diag);
  if (hfdea_scenario_set_numbers(run, nk, keys, values, s->sweep.hold, diag) != HFDEA_OK) {
    hfdea_error_clear();
    char text[MESSAGE_LEN];
    hfdea_sweep_point_text(s, i, 1, text, sizeof text);
    /* exit2: sweep-value */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: sweep: point %d (%s) makes an invalid scenario (found: "
                "%s; expected every point to pass the scenario's checks)", s->source_path,
                i + 1, text, hfdea_diagnostics_count(diag) > before
                                 ? hfdea_diagnostics_message(diag, before) : "invalid");
  }
  run->study = s->sweep.inner_study;
  run->has_sweep = 0;
  return HFDEA_OK;
}

void hfdea_sweep_point_text(const hfdea_scenario *s, int i, int full, char *buf, size_t n) {
  size_t used = 0;
  buf[0] = '\0';
  for (int k = 0; k < hfdea_sweep_key_count(s) && used < n; k++) {
    const char *key = hfdea_sweep_key(s, k), *dot = strchr(key, '.');
    char v[64];
    hfdea_sweep_format_value(s, i, k, v, sizeof v);
    const int w = snprintf(buf + used, n - used, "%s%s = %s", k ? ", " : "",
                           dot && !full ? dot + 1 : key, v);
    if (w < 0) return;
    used += (size_t)w;
  }
}

/* The point's status from its study's return code and summary.  Both
 * studies word a breakdown "dielectric breakdown at"; a transient study
 * that stalls on a physical event other than that is the wall collapsing:
 * the dynamic pull-in. */
static hfdea_point_status classify(int rc, const hfdea_run_summary *m, hfdea_study_type study) {
  if (rc == HFDEA_OK) return m->pull_in == HFDEA_PULL_IN_PEAK ? HFDEA_POINT_PULLIN : HFDEA_POINT_OK;
  if (rc != HFDEA_ERR_PHYSICS) return HFDEA_POINT_FAILED;
  if (strstr(m->event, "dielectric breakdown at")) return HFDEA_POINT_BREAKDOWN;
  if (m->pull_in == HFDEA_PULL_IN_BRACKET || m->pull_in == HFDEA_PULL_IN_FOLD ||
      study == HFDEA_STUDY_TRANSIENT)
    return HFDEA_POINT_PULLIN;
  return HFDEA_POINT_FAILED;
}

/* A static point that pulled in: its peak located, into v; or why not, in
 * why (size n). */
static int locate(const hfdea_sweep_ctx *c, const hfdea_scenario *run, const hfdea_run_summary *m,
                  double v[HFDEA_POINT_VALUES], char *why, size_t n) {
  /* past the peak: the first failed level of a staircase, the peak of a
   * charge protocol (the march's step is set against it) */
  const double hint = m->pull_in == HFDEA_PULL_IN_BRACKET ? m->pull_in_voltage[1]
                                                          : m->pull_in_voltage[0];
  hfdea_pullin p;
  HFDEA_CALL(hfdea_locate_pullin(run, hint > 0.0 ? hint : run->protocol.max,
                                 c->s->sweep.pullin_tolerance, &p));
  if (!p.found) { /* located stays 0: the table leaves it empty */
    snprintf(why, n, "%s", p.message);
    return HFDEA_OK;
  }
  v[HFDEA_PV_LOCATED] = 1.0;
  v[HFDEA_PV_VOLTAGE] = p.voltage;
  v[HFDEA_PV_BOUND] = p.bound;
  v[HFDEA_PV_CHARGE] = p.charge;
  v[HFDEA_PV_AXIAL] = p.strain[0];
  v[HFDEA_PV_INNER] = p.strain[1];
  v[HFDEA_PV_OUTER] = p.strain[2];
  return HFDEA_OK;
}

/* point.csv's units (hfdea_point_columns order). */
static const char *const point_units[HFDEA_POINT_VALUES] = {"1", "1", "V", "V", "C",
                                                            "1", "1", "1", "s"};

/* point.csv in the point's folder. */
static int write_point_file(hfdea_rundir *child, const double v[HFDEA_POINT_VALUES]) {
  const hfdea_table_spec spec = {hfdea_point_columns, point_units, HFDEA_POINT_VALUES, -1};
  hfdea_out_table *csv = NULL;
  HFDEA_CALL(hfdea_rundir_table_open(child, HFDEA_FILE_POINT, &spec, HFDEA_TABLE_WHOLE, &csv));
  return hfdea_rundir_table_close(child, &csv, hfdea_out_table_row(csv, v, NULL));
}

/* point.csv's one row (t, read from `where`) into v.  HFDEA_ERR_IO if it is
 * not one row of the columns. */
static int point_values(const hfdea_table *t, const char *where, double v[HFDEA_POINT_VALUES]) {
  int ok = t->n_rows == 1 && t->n_columns == HFDEA_POINT_VALUES;
  for (int k = 0; ok && k < HFDEA_POINT_VALUES; k++)
    ok = !strcmp(t->names[k], hfdea_point_columns[k]);
  if (ok) memcpy(v, t->data, sizeof(double) * HFDEA_POINT_VALUES);
  if (!ok) HFDEA_ERROR(HFDEA_ERR_IO, "%s: not a point's record (expected the header %s,... and "
                       "one row)", where, hfdea_point_columns[0]);
  return HFDEA_OK;
}

/* Pack an outcome: point.csv's values v and the steady rows t (no columns:
 * no levels). */
static int pack(int kept, const double v[HFDEA_POINT_VALUES], const hfdea_table *t,
                void **data, size_t *size) {
  if (t->n_columns > HFDEA_SWEEP_MAX_STEADY)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "%s has %d columns", HFDEA_FILE_STEADY, t->n_columns);
  size_t names_bytes = 0;
  for (int k = 0; k < t->n_columns; k++) names_bytes += strlen(t->names[k]) + 1;
  const size_t cells = (size_t)t->n_rows * (size_t)t->n_columns;
  const size_t head = sizeof(int32_t) * PACK_INTS + sizeof(double) * HFDEA_POINT_VALUES;
  const size_t bytes = head + names_bytes + sizeof(double) * cells;
  unsigned char *p = malloc(bytes);
  if (!p) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%zu bytes of a point's outcome", bytes);
  const int32_t h[PACK_INTS] = {kept, t->n_rows, t->n_columns, (int32_t)names_bytes};
  memcpy(p, h, sizeof h);
  memcpy(p + sizeof h, v, sizeof(double) * HFDEA_POINT_VALUES);
  size_t off = head;
  for (int k = 0; k < t->n_columns; k++) {
    const size_t l = strlen(t->names[k]) + 1;
    memcpy(p + off, t->names[k], l);
    off += l;
  }
  if (cells) memcpy(p + off, t->data, sizeof(double) * cells);
  *data = p;
  *size = bytes;
  return HFDEA_OK;
}

/* Pack the outcome of a finished folder, read back through its run
 * directory (the rows it kept, else its files): point.csv and steady.csv
 * (none: no levels). */
static int collect_run(const hfdea_rundir *child, void **data, size_t *size) {
  hfdea_table pt = {0}, t = {0};
  double v[HFDEA_POINT_VALUES];
  HFDEA_CALL(hfdea_rundir_read_table(child, HFDEA_FILE_POINT, &pt));
  int rc = point_values(&pt, HFDEA_FILE_POINT, v);
  hfdea_table_free(&pt);
  if (rc == HFDEA_OK && hfdea_rundir_has_table(child, HFDEA_FILE_STEADY))
    rc = hfdea_rundir_read_table(child, HFDEA_FILE_STEADY, &t);
  if (rc == HFDEA_OK) rc = pack(0, v, &t, data, size);
  hfdea_table_free(&t);
  return rc;
}

/* The inner study of point i in its folder `name`, then point.csv, and the
 * outcome packed from the finished folder (data, size; none when the folder
 * could not be written or the run was cancelled: a cancelled point has no
 * record, so --resume runs it again).  Returns the study's status (its error
 * recorded), or the error that kept the folder from being written. */
static int run_fresh(hfdea_sweep_ctx *c, int i, const char *name, void **data, size_t *size) {
  const double t0 = hfdea_wall_clock();
  HFDEA_CALL(hfdea_sweep_point_scenario(c->s, i, c->run, c->diag));
  /* the point's plots and summary name their point */
  char text[64]; /* of the point's values, as much as the name holds */
  hfdea_sweep_point_text(c->s, i, 0, text, sizeof text);
  snprintf(c->run->name, sizeof c->run->name, "%.40s, point %d (%.60s)", c->s->name, i + 1, text);
  const hfdea_scenario *run = c->run;
  const hfdea_rundir_info info = {hfdea_version(), c->s->name, hfdea_study_name(run->study)};
  hfdea_rundir *child = NULL;
  HFDEA_CALL(hfdea_rundir_open_run(c->view, name, &info, &child));
  hfdea_console pc;
  hfdea_console_init(&pc, &c->point_opt, 1);
  const int rc = run->study == HFDEA_STUDY_STATIC
                     ? hfdea_study_static(run, child, &pc, &c->point_opt)
                     : hfdea_study_transient(run, child, &pc, &c->point_opt);
  /* the study's message, kept while the pull-in is located */
  char message[MESSAGE_LEN] = "";
  if (rc != HFDEA_OK) snprintf(message, sizeof message, "%s", hfdea_error_message());
  hfdea_error_clear();
  double v[HFDEA_POINT_VALUES];
  for (int k = 0; k < HFDEA_POINT_VALUES; k++) v[k] = NAN;
  const hfdea_point_status st = classify(rc, &pc.summary, run->study);
  v[HFDEA_PV_STATUS] = st;
  v[HFDEA_PV_LOCATED] = 0.0;
  int wrc = HFDEA_OK;
  char why[MESSAGE_LEN] = "";
  if (st == HFDEA_POINT_PULLIN && run->study == HFDEA_STUDY_STATIC) {
    wrc = locate(c, run, &pc.summary, v, why, sizeof why);
    if (wrc == HFDEA_ERR_SOLVER || wrc == HFDEA_ERR_PHYSICS) { /* its reference state */
      snprintf(why, sizeof why, "%s", hfdea_error_message());
      hfdea_error_clear();
      wrc = HFDEA_OK;
    }
  }
  /* why the pull-in was not located leads the point's message */
  if (why[0] && rc != HFDEA_OK) {
    char both[MESSAGE_LEN];
    snprintf(both, sizeof both, "%s%.400s; %.400s", HFDEA_SWEEP_NOT_LOCATED, why, message);
    memcpy(message, both, sizeof message);
  }
  v[HFDEA_PV_SECONDS] = hfdea_wall_clock() - t0;
  const int recorded = rc != HFDEA_ERR_CANCELLED;
  if (wrc == HFDEA_OK && recorded) wrc = write_point_file(child, v);
  const int frc = hfdea_rundir_finish(child, hfdea_status_exit_code(rc != HFDEA_OK ? rc : wrc));
  if (wrc == HFDEA_OK) wrc = frc;
  if (wrc == HFDEA_OK && recorded) wrc = collect_run(child, data, size);
  hfdea_rundir_free(&child);
  if (wrc != HFDEA_OK) return wrc; /* the folder is incomplete: no outcome */
  if (rc != HFDEA_OK) return HFDEA_RECORD(rc, "%s", message);
  return HFDEA_OK;
}

/* point.csv of folder `name` (kept from an interrupted run): its one row
 * into v.  HFDEA_ERR_IO if it is missing or not one row of the columns. */
static int read_point_file(const hfdea_sweep_ctx *c, const char *name,
                           double v[HFDEA_POINT_VALUES]) {
  char rel[NAME_LEN + 16], path[HFDEA_PATH_LEN + 64];
  snprintf(rel, sizeof rel, "%s/%s", name, HFDEA_FILE_POINT);
  HFDEA_CALL(hfdea_rundir_path(c->view, rel, path, sizeof path));
  hfdea_table t = {0};
  HFDEA_CALL(hfdea_table_read(path, &t));
  const int rc = point_values(&t, path, v);
  hfdea_table_free(&t);
  return rc;
}

/* Pack the outcome of folder `name` kept from an interrupted run, from its
 * files: point.csv and steady.csv (none: no rows). */
static int collect_kept(const hfdea_sweep_ctx *c, const char *name, void **data, size_t *size) {
  double v[HFDEA_POINT_VALUES];
  HFDEA_CALL(read_point_file(c, name, v));
  char rel[NAME_LEN + 16], path[HFDEA_PATH_LEN + 64];
  snprintf(rel, sizeof rel, "%s/%s", name, HFDEA_FILE_STEADY);
  HFDEA_CALL(hfdea_rundir_path(c->view, rel, path, sizeof path));
  hfdea_table t = {0};
  if (hfdea_table_read(path, &t) != HFDEA_OK) hfdea_error_clear(); /* no levels written */
  const int rc = pack(1, v, &t, data, size);
  hfdea_table_free(&t);
  return rc;
}

int hfdea_sweep_run_point(void *vctx, int i, void **data, size_t *size) {
  hfdea_sweep_ctx *c = vctx;
  char name[NAME_LEN];
  snprintf(name, sizeof name, HFDEA_SWEEP_POINT_FORMAT, i + 1);
  *data = NULL;
  *size = 0;
  int exit_status = 0;
  if (c->resume && hfdea_rundir_run_finished(c->view, name, &exit_status)) {
    double v[HFDEA_POINT_VALUES];
    if (read_point_file(c, name, v) == HFDEA_OK) return collect_kept(c, name, data, size);
    hfdea_error_clear(); /* finished without its record: run it again */
  }
  /* the outcome from the finished folder; one that could not be written
   * has none (the point fails without levels) */
  return run_fresh(c, i, name, data, size);
}

int hfdea_sweep_unpack(const void *data, size_t size, hfdea_sweep_outcome *o) {
  memset(o, 0, sizeof *o);
  o->message = "";
  const size_t head = sizeof(int32_t) * PACK_INTS + sizeof(double) * HFDEA_POINT_VALUES;
  int32_t h[PACK_INTS];
  if (!data || size < head) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "short point outcome (%zu bytes)", size);
  memcpy(h, data, sizeof h);
  if (h[1] < 0 || h[2] < 0 || h[2] > HFDEA_SWEEP_MAX_STEADY || h[3] < 0 ||
      head + (size_t)h[3] + sizeof(double) * (size_t)h[1] * (size_t)h[2] != size)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "malformed point outcome (%zu bytes)", size);
  o->kept = h[0];
  o->n_rows = h[1];
  o->n_columns = h[2];
  memcpy(o->value, (const unsigned char *)data + sizeof h, sizeof(double) * HFDEA_POINT_VALUES);
  const double code = o->value[HFDEA_PV_STATUS];
  o->status = code >= 0 && code < HFDEA_POINT_STATUSES ? (hfdea_point_status)code
                                                       : HFDEA_POINT_FAILED;
  const char *q = (const char *)data + head, *end = q + h[3];
  for (int k = 0; k < o->n_columns; k++) {
    if (q >= end) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "malformed point outcome names");
    o->names[k] = q;
    q += strnlen(q, (size_t)(end - q)) + 1;
  }
  o->rows = (const unsigned char *)end;
  return HFDEA_OK;
}

void hfdea_sweep_outcome_of(const hfdea_point_result *r, hfdea_sweep_outcome *o) {
  if (!r->data || hfdea_sweep_unpack(r->data, r->size, o) != HFDEA_OK) {
    hfdea_error_clear();
    memset(o, 0, sizeof *o);
    o->status = HFDEA_POINT_FAILED;
    o->value[HFDEA_PV_STATUS] = HFDEA_POINT_FAILED;
    for (int k = HFDEA_PV_VOLTAGE; k < HFDEA_POINT_VALUES; k++) o->value[k] = NAN;
  }
  o->message = r->status < 0 ? r->message : "";
}

double hfdea_sweep_cell(const hfdea_sweep_outcome *o, int r, int c) {
  double v;
  memcpy(&v, o->rows + sizeof(double) * ((size_t)r * (size_t)o->n_columns + (size_t)c), sizeof v);
  return v;
}
