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
#include "output/vtk.h"
#include "study/study_impl.h"

enum { FIELD_NAME_LEN = 32 };

/* Rewrite fields-3d.pvd: the revolved twins of the first n snapshots. */
static int write_revolved_collection(const hfdea_fields *f, const char *dir) {
  char path[HFDEA_PATH_LEN + 64];
  char(*names)[FIELD_NAME_LEN + 8] = malloc(sizeof *names * (size_t)f->n);
  const char **list = malloc(sizeof *list * (size_t)f->n);
  int rc = names && list ? HFDEA_OK : HFDEA_ERR_MEMORY;
  for (int k = 0; k < f->n && rc == HFDEA_OK; k++) {
    snprintf(names[k], sizeof names[k], "fields/%04d-3d.vtu", k);
    list[k] = names[k];
  }
  if (rc == HFDEA_OK) rc = hfdea_output_path(path, sizeof path, dir, "fields-3d.pvd");
  if (rc == HFDEA_OK) rc = hfdea_pvd_write(path, f->stamps, list, f->n);
  free(names);
  free(list);
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "revolved field collection");
  return HFDEA_OK;
}

int hfdea_fields_snapshot(hfdea_fields *f, const hfdea_scenario *s, const char *dir,
                          hfdea_model *m, const double *x, double stamp) {
  if (s->output.fields == HFDEA_FIELDS_NONE || !m || s->model != HFDEA_MODEL_AXISYMMETRIC)
    return HFDEA_OK;
  char sub[HFDEA_PATH_LEN + 16], path[HFDEA_PATH_LEN + 64], name[FIELD_NAME_LEN];
  HFDEA_CALL(hfdea_output_path(sub, sizeof sub, dir, "fields"));
  HFDEA_CALL(hfdea_output_mkdir(sub));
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
  snprintf(name, sizeof name, "%04d.vtu", f->n);
  HFDEA_CALL(hfdea_output_path(path, sizeof path, sub, name));
  HFDEA_CALL(hfdea_vtk_write_section(path, s, m, x, stamp));
  char rel[FIELD_NAME_LEN + 8];
  snprintf(rel, sizeof rel, "fields/%s", name);
  f->files[f->n] = strdup(rel);
  if (!f->files[f->n]) HFDEA_ERROR(HFDEA_ERR_MEMORY, "field list");
  f->stamps[f->n++] = stamp;
  HFDEA_CALL(hfdea_output_path(path, sizeof path, dir, "fields.pvd"));
  HFDEA_CALL(hfdea_pvd_write(path, f->stamps, (const char *const *)f->files, f->n));
  if (s->output.revolve > 0) {
    snprintf(name, sizeof name, "%04d-3d.vtu", f->n - 1);
    HFDEA_CALL(hfdea_output_path(path, sizeof path, sub, name));
    HFDEA_CALL(hfdea_vtk_write_revolved(path, s, m, x, stamp, s->output.revolve));
    HFDEA_CALL(write_revolved_collection(f, dir));
  }
  return HFDEA_OK;
}

int hfdea_fields_restore(hfdea_fields *f, const hfdea_scenario *s, const char *dir, int n,
                         const double *stamps) {
  if (n == 0) return HFDEA_OK;
  f->stamps = malloc(sizeof(double) * (size_t)n);
  f->files = calloc((size_t)n, sizeof(char *));
  if (!f->stamps || !f->files) HFDEA_ERROR(HFDEA_ERR_MEMORY, "field list");
  f->cap = n;
  for (int k = 0; k < n; k++) {
    char rel[FIELD_NAME_LEN + 8];
    snprintf(rel, sizeof rel, "fields/%04d.vtu", k);
    f->files[k] = strdup(rel);
    if (!f->files[k]) HFDEA_ERROR(HFDEA_ERR_MEMORY, "field list");
    f->stamps[k] = stamps[k];
    f->n++;
  }
  char path[HFDEA_PATH_LEN + 32];
  HFDEA_CALL(hfdea_output_path(path, sizeof path, dir, "fields.pvd"));
  HFDEA_CALL(hfdea_pvd_write(path, f->stamps, (const char *const *)f->files, f->n));
  if (s->output.revolve > 0) HFDEA_CALL(write_revolved_collection(f, dir));
  return HFDEA_OK;
}

void hfdea_fields_release(hfdea_fields *f) {
  for (int k = 0; k < f->n; k++) free(f->files[k]);
  free(f->files);
  free(f->stamps);
  memset(f, 0, sizeof *f);
}
