/* The data of section.png (see section_view.h for what is drawn where). */
#include "study_io/section_view.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"

/* Zoom windows in wall thicknesses H: half the width around an electrode
 * edge (or mid-length), the span beyond an end face, the room outside it
 * (for the clamp block). */
#define ZOOM_WALLS 3.0
#define ZOOM_END_SPAN 5.0
#define ZOOM_OUTSIDE 0.6
/* A mesh position within this fraction of L0 of a coverage bound is on it
 * (the model's own rule, src/model/axisymmetric.c). */
#define COVERAGE_TOL 1e-9
#define MICRONS 1e6
/* The drawn wall keeps at least this fraction of its reference thickness,
 * and each element this fraction of its reference length: a larger scale
 * would turn the picture inside out (1). */
#define SECTION_MIN_SHAPE 0.25

/* The largest scale <= s for which h_ref + s dh >= SECTION_MIN_SHAPE h_ref
 * (h_ref > 0: a reference thickness or length, dh its voltage-induced change). */
static double keep_shape(double s, double h_ref, double dh) {
  if (!(h_ref > 0.0) || dh >= 0.0) return s;
  return fmin(s, (1.0 - SECTION_MIN_SHAPE) * h_ref / -dh);
}

/* The scale the section is drawn at: the requested one, lowered where it
 * would make the drawn wall thinner than SECTION_MIN_SHAPE of the reference
 * or an element shorter than that along z. */
static double drawn_scale(const hfdea_section_nodes *n, double s) {
  const int nr = n->nodes_r, last = nr - 1;
  for (int j = 0; j < n->nodes_z; j++) {
    const int in = nr * j, out = last + nr * j;
    const double t_ref = (n->R[out] + n->ur_ref[out]) - (n->R[in] + n->ur_ref[in]);
    const double dt = (n->ur[out] - n->ur_ref[out]) - (n->ur[in] - n->ur_ref[in]);
    s = keep_shape(s, t_ref, dt);
    if (j == 0) continue;
    for (int i = 0; i < nr; i++) {
      const int a = i + nr * (j - 1), b = i + nr * j;
      const double l_ref = (n->Z[b] + n->uz_ref[b]) - (n->Z[a] + n->uz_ref[a]);
      s = keep_shape(s, l_ref, (n->uz[b] - n->uz_ref[b]) - (n->uz[a] - n->uz_ref[a]));
    }
  }
  return s;
}

/* The reference and shown positions of every node (m). */
static void positions(const hfdea_section_nodes *n, double s, double *r, double *z, double *r_ref,
                      double *z_ref, double *value) {
  for (int k = 0; k < n->nodes_r * n->nodes_z; k++) {
    r_ref[k] = n->R[k] + n->ur_ref[k];
    z_ref[k] = n->Z[k] + n->uz_ref[k];
    r[k] = r_ref[k] + s * (n->ur[k] - n->ur_ref[k]);
    z[k] = z_ref[k] + s * (n->uz[k] - n->uz_ref[k]);
    value[k] = n->phi[k];
  }
}

/* The outer-surface rows the outer electrode covers: *j0..*j1 (j0 > j1: none). */
static void electrode_rows(const hfdea_section_nodes *n, const hfdea_section_setup *su, int *j0,
                           int *j1) {
  const double lo = su->coverage[0] * su->length, hi = su->coverage[1] * su->length;
  const double tol = COVERAGE_TOL * su->length;
  *j0 = n->nodes_z;
  *j1 = -1;
  for (int j = 0; j < n->nodes_z; j++) {
    const double Z = n->Z[n->nodes_r - 1 + n->nodes_r * j];
    if (Z < lo - tol || Z > hi + tol) continue;
    if (j < *j0) *j0 = j;
    *j1 = j;
  }
}

/* A feature of the section: a node row and how its zoom is anchored. */
typedef struct feature {
  int row;
  hfdea_plot_zoom_anchor anchor;
  const char *what;
} feature;

/* Add a zoom around the outer node of `f.row`, or widen the previous one when
 * the two windows overlap (it keeps its alignment); what each shows goes
 * into `what` (one list per zoom). */
static void add_zoom(hfdea_section_view *v, const hfdea_section_setup *su, const feature *f,
                     char (*what)[128]) {
  hfdea_plot_section_spec *sp = &v->spec;
  const int k = sp->nodes_r - 1 + sp->nodes_r * f->row;
  const double zr = sp->z_ref[k], H = su->wall;
  hfdea_plot_section_zoom zm = {.anchor = f->anchor, .shift = zr - sp->z[k], .origin = zr};
  if (f->anchor == HFDEA_PLOT_ZOOM_LOW) {
    zm.z_min = zr - ZOOM_OUTSIDE * H;
    zm.z_max = zr + ZOOM_END_SPAN * H;
  } else if (f->anchor == HFDEA_PLOT_ZOOM_HIGH) {
    zm.z_min = zr - ZOOM_END_SPAN * H;
    zm.z_max = zr + ZOOM_OUTSIDE * H;
  } else {
    zm.z_min = zr - ZOOM_WALLS * H;
    zm.z_max = zr + ZOOM_WALLS * H;
  }
  if (sp->n_zooms > 0 && zm.z_min < sp->zoom[sp->n_zooms - 1].z_max) {
    hfdea_plot_section_zoom *prev = &sp->zoom[sp->n_zooms - 1];
    prev->z_max = fmax(prev->z_max, zm.z_max);
    if (f->anchor == HFDEA_PLOT_ZOOM_HIGH) prev->anchor = HFDEA_PLOT_ZOOM_HIGH;
    char *w = what[sp->n_zooms - 1];
    const size_t len = strlen(w);
    snprintf(w + len, 128 - len, " and %s", f->what);
    return;
  }
  if (sp->n_zooms >= HFDEA_PLOT_SECTION_MAX_ZOOMS) return;
  snprintf(what[sp->n_zooms], 128, "%s", f->what);
  sp->zoom[sp->n_zooms++] = zm;
}

/* The zooms: each clamped end and each electrode edge inside the length,
 * bottom to top; a uniform fiber gets one at mid-length. */
static void zooms(hfdea_section_view *v, const hfdea_section_setup *su, const char *state) {
  hfdea_plot_section_spec *sp = &v->spec;
  const int partial = sp->electrode_j0 <= sp->electrode_j1;
  feature f[4];
  int n = 0;
  if (su->clamped_bottom) f[n++] = (feature){0, HFDEA_PLOT_ZOOM_LOW, "bottom end (clamped)"};
  if (partial && sp->electrode_j0 > 0)
    f[n++] = (feature){sp->electrode_j0, HFDEA_PLOT_ZOOM_CENTER, "lower electrode edge"};
  if (partial && sp->electrode_j1 < sp->nodes_z - 1)
    f[n++] = (feature){sp->electrode_j1, HFDEA_PLOT_ZOOM_CENTER, "upper electrode edge"};
  if (su->clamped_top)
    f[n++] = (feature){sp->nodes_z - 1, HFDEA_PLOT_ZOOM_HIGH, "top end (clamped)"};
  if (n == 0)
    f[n++] = (feature){sp->nodes_z / 2, HFDEA_PLOT_ZOOM_CENTER,
                       "mid-length (uniform)"};
  char what[HFDEA_PLOT_SECTION_MAX_ZOOMS][128];
  for (int q = 0; q < n; q++) add_zoom(v, su, &f[q], what);
  for (int q = 0; q < sp->n_zooms; q++) {
    snprintf(v->captions[q], sizeof v->captions[q], "%s, true aspect; %s shifted %+.1f µm in z "
             "to line it up", what[q], state, sp->zoom[q].shift * MICRONS);
    sp->zoom[q].caption = v->captions[q];
  }
}

int hfdea_section_view_build(const hfdea_section_nodes *n, const hfdea_section_setup *su,
                             hfdea_section_view *v) {
  memset(v, 0, sizeof *v);
  if (n->nodes_r < 2 || n->nodes_z < 2)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "section: a grid of %d x %d nodes (want at least 2 x 2)",
                n->nodes_r, n->nodes_z);
  if (!(su->scale > 0.0) || !(su->wall > 0.0) || !(su->length > 0.0))
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "section: scale %g, wall %g m, length %g m (want > 0)",
                su->scale, su->wall, su->length);
  const size_t nn = (size_t)n->nodes_r * (size_t)n->nodes_z;
  v->block = malloc(5 * nn * sizeof *v->block);
  if (!v->block) HFDEA_ERROR(HFDEA_ERR_MEMORY, "section of %zu nodes", nn);
  double *r = v->block, *z = r + nn, *r_ref = z + nn, *z_ref = r_ref + nn, *value = z_ref + nn;
  v->scale = drawn_scale(n, su->scale);
  positions(n, v->scale, r, z, r_ref, z_ref, value);
  hfdea_plot_section_spec *sp = &v->spec;
  *sp = (hfdea_plot_section_spec){.title = su->title, .nodes_r = n->nodes_r,
                                  .nodes_z = n->nodes_z, .r = r, .z = z, .r_ref = r_ref,
                                  .z_ref = z_ref, .value = value,
                                  .clamped_bottom = su->clamped_bottom,
                                  .clamped_top = su->clamped_top};
  electrode_rows(n, su, &sp->electrode_j0, &sp->electrode_j1);
  char state[64];
  snprintf(state, sizeof state, "%.4g kV", su->voltage * 1e-3);
  snprintf(v->ref_text, sizeof v->ref_text, "loaded at 0 V, true position");
  if (v->scale == 1.0)
    snprintf(v->state_text, sizeof v->state_text, "%s, true position", state);
  else if (v->scale == su->scale)
    snprintf(v->state_text, sizeof v->state_text,
             "%s = 0 V + %g × the voltage-induced displacement", state, v->scale);
  else
    snprintf(v->state_text, sizeof v->state_text,
             "%s = 0 V + %.3g × the voltage-induced displacement (%g × would invert the wall)",
             state, v->scale, su->scale);
  sp->ref_text = v->ref_text;
  sp->state_text = v->state_text;
  sp->whole_caption = "whole length, the bottom end on the left";
  zooms(v, su, state);
  return HFDEA_OK;
}

void hfdea_section_view_release(hfdea_section_view *v) {
  free(v->block);
  memset(v, 0, sizeof *v);
}
