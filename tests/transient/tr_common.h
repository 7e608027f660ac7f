/* Shared pieces of the transient verification tests: static equilibria of a
 * scenario (KINSOL), the tangent axial stiffness, a voltage-step integration
 * that records the history, and small signal-processing helpers. */
#ifndef HFDEA_TESTS_TRANSIENT_COMMON_H
#define HFDEA_TESTS_TRANSIENT_COMMON_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "solver/transient.h"
#include "equilibrium/equilibrium.h"

#ifndef TR_PI
#define TR_PI 3.14159265358979323846
#endif

/* ---- statics ---------------------------------------------------------------- */

/* A static equilibrium of scenario s: the loaded 0 V reference, then the
 * voltage V (continuation).  *eq is created here and left at that state. */
static inline int tr_static(const hfdea_scenario *s, double V, hfdea_equilibrium **eq,
                     hfdea_reference *ref, hfdea_observables *o) {
  HFDEA_CALL(hfdea_equilibrium_create(s, eq));
  HFDEA_CALL(hfdea_loaded_reference(*eq, s, ref));
  *o = ref->obs;
  if (V == 0.0) return HFDEA_OK;
  hfdea_path p = {.from = ref->control, .to = ref->control};
  p.to.voltage = V;
  double s_good, s_bad;
  char why[512] = "";
  int rc = hfdea_follow(*eq, &p, o, &s_good, &s_bad, why, sizeof why);
  if (rc != HFDEA_OK) fprintf(stderr, "tr_static: %s\n", why);
  return rc;
}

/* Move a converged equilibrium to voltage V (same load). */
static inline int tr_static_to(hfdea_equilibrium *eq, const hfdea_control *from, double V,
                        hfdea_observables *o) {
  hfdea_path p = {.from = *from, .to = *from};
  p.to.voltage = V;
  double s_good, s_bad;
  char why[512] = "";
  int rc = hfdea_follow(eq, &p, o, &s_good, &s_bad, why, sizeof why);
  if (rc != HFDEA_OK) fprintf(stderr, "tr_static_to: %s\n", why);
  return rc;
}

/* Tangent axial stiffness k = dF_hold/dl (N/m) at voltage V about the length
 * l by central differences of two length-controlled static solves (relative
 * step h).  The equilibrium is left length-controlled at l (1 + h). */
static inline int tr_axial_stiffness(hfdea_equilibrium *eq, double mass, double V, double l, double h,
                              double *k) {
  hfdea_control c = {.voltage = V, .hanging_mass = mass, .length_control = 1};
  hfdea_observables om, op;
  c.length = l * (1.0 - h);
  HFDEA_CALL(hfdea_equilibrium_solve(eq, &c, &om));
  c.length = l * (1.0 + h);
  HFDEA_CALL(hfdea_equilibrium_solve(eq, &c, &op));
  *k = (op.hold_force - om.hold_force) / (2.0 * h * l);
  return HFDEA_OK;
}

/* Wall mass (kg) of the scenario. */
static inline double tr_wall_mass(const hfdea_scenario *s) {
  const hfdea_geometry *g = &s->geometry;
  return s->material.density * TR_PI *
         (g->outer_radius * g->outer_radius - g->inner_radius * g->inner_radius) * g->length;
}

/* ---- a voltage step --------------------------------------------------------- */

/* V_s(t) = V1 for t >= 0 (the static start is at V0; the jump is at t = 0),
 * or a linear rise from V0 to V1 over `rise` seconds. */
typedef struct tr_step {
  double V0, V1, rise;
} tr_step;

static inline double tr_step_voltage(void *ctx, double t) {
  const tr_step *st = ctx;
  if (st->rise <= 0.0 || t >= st->rise) return st->V1;
  if (t <= 0.0) return st->V0;
  return st->V0 + (st->V1 - st->V0) * t / st->rise;
}

/* The recorded history of one run. */
typedef struct tr_history {
  int n, cap;
  double *t, *length, *ve, *vs, *charge;
  double wall_seconds;
  hfdea_transient_stats stats;
} tr_history;

static inline void tr_history_free(tr_history *h) {
  free(h->t);
  free(h->length);
  free(h->ve);
  free(h->vs);
  free(h->charge);
  memset(h, 0, sizeof *h);
}

static inline int tr_history_add(tr_history *h, const hfdea_transient_observables *o) {
  if (h->n == h->cap) {
    h->cap = h->cap ? 2 * h->cap : 1024;
    double **arr[] = {&h->t, &h->length, &h->ve, &h->vs, &h->charge};
    for (size_t i = 0; i < sizeof arr / sizeof arr[0]; i++) {
      double *p = realloc(*arr[i], sizeof(double) * (size_t)h->cap);
      if (!p) return HFDEA_ERR_MEMORY;
      *arr[i] = p;
    }
  }
  h->t[h->n] = o->time;
  h->length[h->n] = o->o.length;
  h->ve[h->n] = o->o.voltage;
  h->vs[h->n] = o->source_voltage;
  h->charge[h->n] = o->o.charge;
  h->n++;
  return HFDEA_OK;
}

/* Integrate the model of `eq` (which must sit at the static state of the
 * start, voltage st->V0, under control c0) through the step st, recording the
 * state every dt until t_end.  With a jump (rise 0) the state is
 * re-initialized at t = 0 (IDACalcIC), as the transient study does. */
static inline int tr_run_step(hfdea_equilibrium *eq, const hfdea_control *c0, const tr_step *st,
                       double rtol, double atol, double series_resistance, double t_end,
                       double dt, tr_history *h) {
  memset(h, 0, sizeof *h);
  hfdea_model *m = hfdea_equilibrium_model(eq);
  hfdea_transient_params prm = {.control = *c0, .rtol = rtol, .atol = atol,
                                .series_resistance = series_resistance,
                                .source = tr_step_voltage, .source_ctx = (void *)st};
  hfdea_transient *tr = NULL;
  const double w0 = hfdea_wall_clock();
  HFDEA_CALL(hfdea_transient_create(m, hfdea_equilibrium_state(eq), 0.0, &prm, &tr));
  int rc = HFDEA_OK;
  hfdea_transient_observables o;
  if (st->rise <= 0.0) {
    /* record the pre-jump state, then jump */
    rc = hfdea_transient_observe(tr, &o);
    if (rc == HFDEA_OK) {
      o.source_voltage = st->V0;
      rc = tr_history_add(h, &o);
    }
    if (rc == HFDEA_OK) rc = hfdea_transient_reinit_jump(tr);
  } else {
    rc = hfdea_transient_set_stop(tr, st->rise);
  }
  if (rc == HFDEA_OK) rc = hfdea_transient_observe(tr, &o);
  if (rc == HFDEA_OK) rc = tr_history_add(h, &o);
  long k = 1;
  int stop_cleared = st->rise <= 0.0;
  while (rc == HFDEA_OK) {
    double tout = k * dt;
    if (tout > t_end * (1.0 + 1e-12)) break;
    if (!stop_cleared && tout >= st->rise) {
      double tr_ = 0.0;
      rc = hfdea_transient_advance(tr, st->rise, &tr_);
      if (rc == HFDEA_OK) rc = hfdea_transient_set_stop(tr, t_end * 2.0);
      stop_cleared = 1;
      if (rc != HFDEA_OK) break;
    }
    double tr_ = 0.0;
    rc = hfdea_transient_advance(tr, tout, &tr_);
    if (rc == HFDEA_OK) rc = hfdea_transient_observe(tr, &o);
    if (rc == HFDEA_OK) rc = tr_history_add(h, &o);
    k++;
  }
  hfdea_transient_get_stats(tr, &h->stats);
  hfdea_transient_free(&tr);
  h->wall_seconds = hfdea_wall_clock() - w0;
  if (rc != HFDEA_OK) hfdea_error_print(stderr);
  return rc;
}

/* ---- signal helpers --------------------------------------------------------- */

/* Crossings of y(t) through `level` (linear interpolation, which is exact to
 * O(dt^3) at the crossing of a sinusoid) after t_from; returns their count. */
static inline int tr_crossings(const double *t, const double *y, int n, double level, double t_from,
                        double *tc, int max_c) {
  int nc = 0;
  for (int i = 1; i < n && nc < max_c; i++) {
    if (t[i - 1] < t_from) continue;
    const double a = y[i - 1] - level, b = y[i] - level;
    if ((a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0)) {
      const double s = a / (a - b);
      tc[nc++] = t[i - 1] + s * (t[i] - t[i - 1]);
    }
  }
  return nc;
}

/* Parabolic refinement of the sample extremum of y over [i0, i1): the
 * extreme value (max if sign > 0, min if sign < 0). */
static inline double tr_extremum(const double *y, int i0, int i1, double sign, int *at) {
  int best = i0;
  for (int i = i0; i < i1; i++)
    if (sign * y[i] > sign * y[best]) best = i;
  if (at) *at = best;
  if (best <= i0 || best >= i1 - 1) return y[best];
  const double ym = y[best - 1], y0 = y[best], yp = y[best + 1];
  const double den = ym - 2.0 * y0 + yp;
  if (den == 0.0) return y0;
  const double s = 0.5 * (ym - yp) / den;
  return y0 - 0.25 * (ym - yp) * s;
}

/* Linear interpolation of the samples (t increasing) at time tq. */
static inline double tr_interp(const double *t, const double *y, int n, double tq) {
  if (tq <= t[0]) return y[0];
  for (int i = 1; i < n; i++)
    if (t[i] >= tq) {
      const double s = (tq - t[i - 1]) / (t[i] - t[i - 1]);
      return y[i - 1] + s * (y[i] - y[i - 1]);
    }
  return y[n - 1];
}

#endif
