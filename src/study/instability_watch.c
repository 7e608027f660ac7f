/* Where did the wall lose its stability?  The transient's stability test
 * (solver/dae_stability.c) runs where the integration stops; an inertial
 * wall runs away past its fold for a while before that (review F18: an
 * elastic long fiber ramped at 10 kV/s became unstable at 5.36 kV and ran
 * 36 ms further, to 16 000 % strain, before Newton failed).  So the study
 * keeps the DAE states of its recent history rows and, after a stop, finds
 * the first row past the fold: det K_V flipped against the start, walking
 * back from the newest rows through the block of flipped ones (a wall past
 * its fold does not come back before the integration stops; near the stop
 * a second eigenvalue may cross and flip det back, so the block is looked
 * for among the newest few rows).  A wall that stalls at the fold without
 * passing it (a quasi-static one) has no flipped row: the transient's own
 * test at the stall stands.  The ring is bounded in bytes, so a large mesh
 * keeps fewer rows: the instability is then placed "at or before" the
 * oldest row kept.  Nothing is computed while the run goes well but a copy
 * of the state per history row, as the row's output left it (the observed
 * entries at the row's time; a viscoelastic wall's branch variables, which
 * the rows do not interpolate, as of the integrator's step, at most one
 * step later: slow variables, and a test near the fold is no finer). */
#include "study/instability.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"

#define WATCH_BYTES (16.0 * 1024 * 1024) /* at most this much of saved states */
enum { WATCH_MAX_ROWS = 4096,            /* and at most this many rows        */
       WATCH_TAIL_ROWS = 16 };           /* the newest rows searched for a flip */

int hfdea_tr_watch_init(hfdea_tr_watch *w, hfdea_index size) {
  memset(w, 0, sizeof *w);
  const double per_row = (double)size * sizeof(double);
  const double fit = floor(WATCH_BYTES / (per_row > 0 ? per_row : 1.0));
  w->cap = fit < 2 ? 2 : fit > WATCH_MAX_ROWS ? WATCH_MAX_ROWS : (int)fit;
  w->size = size;
  w->y = malloc(sizeof(double) * (size_t)size * (size_t)w->cap);
  w->row = malloc(sizeof *w->row * (size_t)w->cap);
  if (!w->y || !w->row) {
    hfdea_tr_watch_free(w);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "the stability watch of %d rows", w->cap);
  }
  return HFDEA_OK;
}

void hfdea_tr_watch_free(hfdea_tr_watch *w) {
  free(w->y);
  free(w->row);
  memset(w, 0, sizeof *w);
}

void hfdea_tr_watch_push(hfdea_tr_watch *w, const hfdea_transient *tr, double t,
                         double source_V, double electrode_V, const double strain[4]) {
  if (!w->cap) return;
  /* the row's state as the output left it: no interpolation of the whole
   * state per row (the branch variables are those of IDA's step end) */
  const double *y = hfdea_transient_row_state(tr);
  const int k = (w->first + w->n) % w->cap;
  memcpy(w->y + (size_t)k * (size_t)w->size, y, sizeof(double) * (size_t)w->size);
  w->row[k] = (hfdea_tr_watch_row){t, source_V, electrode_V,
                                   {strain[0], strain[1], strain[2], strain[3]}};
  if (w->n < w->cap)
    w->n++;
  else
    w->first = (w->first + 1) % w->cap;
}

/* 1 if the i-th kept row (0 the oldest) is past the fold: det K_V has
 * changed sign since the start (an inverted element counts too).  Not the
 * σ_min ratio: away from the stall it falls well before the fold (a
 * quasi-static viscoelastic tube: below 1e-2 at 384 V of a 596 V fold). */
static int flipped(const hfdea_tr_watch *w, hfdea_transient *tr, int i,
                   hfdea_transient_instability *in) {
  const int k = (w->first + i) % w->cap;
  const int u = hfdea_transient_stability_at(tr, w->row[k].t, w->y + (size_t)k * (size_t)w->size,
                                             in);
  return u < 0 || in->det_flipped;
}

int hfdea_tr_watch_locate(const hfdea_tr_watch *w, hfdea_transient *tr, hfdea_tr_past *out) {
  memset(out, 0, sizeof *out);
  hfdea_transient_instability in;
  /* the last rows may be past a second eigenvalue's crossing (det back to
   * its sign) or at the stall itself: look for the flipped block a few
   * rows back at most, then for its start */
  int i = w->n - 1;
  while (i >= 0 && i >= w->n - WATCH_TAIL_ROWS && !flipped(w, tr, i, &in)) i--;
  if (i < 0 || i < w->n - WATCH_TAIL_ROWS) return 0; /* no row past the fold */
  hfdea_transient_instability first = in;
  for (i--; i >= 0 && flipped(w, tr, i, &in); i--) first = in;
  const int k0 = i + 1; /* the first flipped row */
  if (k0 == w->n - 1) return 0; /* only where it stopped: the transient's own test says it */
  out->first = w->row[(w->first + k0) % w->cap];
  out->test = first;
  out->has_stable = i >= 0;
  out->before_kept = !out->has_stable;
  if (out->has_stable) out->last_stable = w->row[(w->first + i) % w->cap];
  return 1;
}

int hfdea_tr_event_locate(hfdea_tr_event *ev, const hfdea_tr_watch *w, hfdea_transient *tr) {
  hfdea_tr_past p;
  if (!ev->code || ev->kind == HFDEA_TR_EVENT_BREAKDOWN || !hfdea_tr_watch_locate(w, tr, &p))
    return 0;
  const double stop_t = ev->time_s;
  char stop[sizeof ev->message];
  snprintf(stop, sizeof stop, "%s", ev->message);
  ev->code = HFDEA_ERR_PHYSICS;
  ev->kind = HFDEA_TR_EVENT_INSTABILITY;
  ev->time_s = p.first.t;
  ev->source_V = p.first.source_V;
  ev->electrode_V = p.first.electrode_V;
  memcpy(ev->strain, p.first.strain, sizeof ev->strain);
  ev->strain_time_s = p.first.t;
  ev->has_strain = 1;
  ev->test = p.test;
  ev->has_past = 1;
  ev->past = p;
  /* what the transient's test adds (the viscoelastic, Debye, resistive or
   * elastic case): its message after "(IDA: ...). " */
  const char *hint = strstr(stop, "). ");
  hint = hint ? hint + 3 : "";
  char stable[160];
  if (p.has_stable)
    snprintf(stable, sizeof stable, "the last stable history row t = %.9g s, %.6g V",
             p.last_stable.t, p.last_stable.source_V);
  else
    snprintf(stable, sizeof stable, "at or before this row, the oldest one kept");
  /* the trace keeps 512 characters: the essentials come first */
  snprintf(ev->message, sizeof ev->message, "rate-dependent pull-in at t = %.9g s, %.6g V: past "
           "the fold of the wall's instantaneous tangent stiffness (det K_V flipped; %s); "
           "history.csv's rows from there on are the collapse, the integration stopped at t = "
           "%.9g s. %s", p.first.t, p.first.source_V, stable, stop_t, hint);
  return 1;
}
