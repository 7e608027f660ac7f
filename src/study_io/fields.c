/* VTK snapshots of a run: fields/NNNN.vtu for ParaView, with fields.pvd
 * rewritten after every snapshot so an interrupted run leaves a valid
 * collection.  With output.revolve > 0 also fields/NNNN-3d.vtu, the body
 * revolved about the axis, and its own collection fields-3d.pvd.  The static
 * study stamps each snapshot with its voltage level, the transient study
 * with its time. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/output.h"
#include "output/schema.h"
#include "output/vtk.h"
#include "study_io/study_io.h"

enum { FIELD_NAME_LEN = 32, FIELD_PATH_LEN = HFDEA_PATH_LEN + 64 };

/* "fields/0003.vtu" (format: HFDEA_FIELD_FORMAT or its 3-d twin's). */
static void field_name(char *out, size_t n, const char *format, int k) {
  char name[FIELD_NAME_LEN];
  snprintf(name, sizeof name, format, k);
  snprintf(out, n, "%s/%s", HFDEA_DIR_FIELDS, name);
}

/* Rewrite fields-3d.pvd: the revolved twins of the first n snapshots. */
static int write_revolved_collection(const hfdea_fields *f, hfdea_rundir *rd) {
  char path[FIELD_PATH_LEN];
  char(*names)[FIELD_NAME_LEN + 8] = malloc(sizeof *names * (size_t)f->n);
  const char **list = malloc(sizeof *list * (size_t)f->n);
  int rc = names && list ? HFDEA_OK : HFDEA_ERR_MEMORY;
  for (int k = 0; k < f->n && rc == HFDEA_OK; k++) {
    field_name(names[k], sizeof names[k], HFDEA_FIELD_3D_FORMAT, k);
    list[k] = names[k];
  }
  if (rc == HFDEA_OK) rc = hfdea_rundir_claim(rd, HFDEA_FILE_FIELDS_3D_PVD, path, sizeof path);
  if (rc == HFDEA_OK) rc = hfdea_pvd_write(path, f->stamps, list, f->n);
  free(names);
  free(list);
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "revolved field collection");
  return HFDEA_OK;
}

int hfdea_fields_snapshot(hfdea_fields *f, const hfdea_scenario *s, hfdea_rundir *rd,
                          hfdea_model *m, const double *x, double stamp) {
  if (s->output.fields == HFDEA_FIELDS_NONE || !m || s->model != HFDEA_MODEL_AXISYMMETRIC ||
      !hfdea_rundir_has_files(rd)) /* a run without files has no snapshots */
    return HFDEA_OK;
  char path[FIELD_PATH_LEN], rel[FIELD_NAME_LEN + 8];
  if (f->n == f->cap) {
    const int cap = f->cap ? 2 * f->cap : 16;
    double *t = realloc(f->stamps, sizeof(double) * (size_t)cap);
    if (!t) HFDEA_ERROR(HFDEA_ERR_MEMORY, "field list");
    f->stamps = t;
    char **nm = realloc(f->files, sizeof(char *) * (size_t)cap);
    if (!nm) HFDEA_ERROR(HFDEA_ERR_MEMORY, "field list");
    f->files = nm;
    f->cap = cap;
  }
  field_name(rel, sizeof rel, HFDEA_FIELD_FORMAT, f->n);
  HFDEA_CALL(hfdea_rundir_claim(rd, rel, path, sizeof path));
  HFDEA_CALL(hfdea_vtk_write_section(path, s, m, x, stamp));
  f->files[f->n] = strdup(rel);
  if (!f->files[f->n]) HFDEA_ERROR(HFDEA_ERR_MEMORY, "field list");
  f->stamps[f->n++] = stamp;
  HFDEA_CALL(hfdea_rundir_claim(rd, HFDEA_FILE_FIELDS_PVD, path, sizeof path));
  HFDEA_CALL(hfdea_pvd_write(path, f->stamps, (const char *const *)f->files, f->n));
  if (s->output.revolve > 0) {
    field_name(rel, sizeof rel, HFDEA_FIELD_3D_FORMAT, f->n - 1);
    HFDEA_CALL(hfdea_rundir_claim(rd, rel, path, sizeof path));
    HFDEA_CALL(hfdea_vtk_write_revolved(path, s, m, x, stamp, s->output.revolve));
    HFDEA_CALL(write_revolved_collection(f, rd));
  }
  return HFDEA_OK;
}

int hfdea_fields_restore(hfdea_fields *f, const hfdea_scenario *s, hfdea_rundir *rd, int n,
                         const double *stamps) {
  if (n == 0) return HFDEA_OK;
  f->stamps = malloc(sizeof(double) * (size_t)n);
  f->files = calloc((size_t)n, sizeof(char *));
  if (!f->stamps || !f->files) HFDEA_ERROR(HFDEA_ERR_MEMORY, "field list");
  f->cap = n;
  for (int k = 0; k < n; k++) {
    char rel[FIELD_NAME_LEN + 8];
    field_name(rel, sizeof rel, HFDEA_FIELD_FORMAT, k);
    f->files[k] = strdup(rel);
    if (!f->files[k]) HFDEA_ERROR(HFDEA_ERR_MEMORY, "field list");
    f->stamps[k] = stamps[k];
    f->n++;
  }
  char path[FIELD_PATH_LEN];
  HFDEA_CALL(hfdea_rundir_claim(rd, HFDEA_FILE_FIELDS_PVD, path, sizeof path));
  HFDEA_CALL(hfdea_pvd_write(path, f->stamps, (const char *const *)f->files, f->n));
  if (s->output.revolve > 0) HFDEA_CALL(write_revolved_collection(f, rd));
  return HFDEA_OK;
}

void hfdea_fields_release(hfdea_fields *f) {
  for (int k = 0; k < f->n; k++) free(f->files[k]);
  free(f->files);
  free(f->stamps);
  memset(f, 0, sizeof *f);
}
