/* Locating the pull-in (pullin.h): a charge march to bracket the peak of
 * V(Q), then golden-section steps until the concavity bound says the
 * located voltage is within the tolerance of the peak.  Every charge level
 * is reached from the last one solved (hfdea_follow cuts the step when a
 * solve fails), so the equilibrium stays on the path from the loaded state:
 * the peak found is the first one along it, the pull-in. */
#include "study/pullin.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hfdea/status.h"
#include "study/study_impl.h"

enum {
  MAX_MARCH = 400,        /* charge steps before "no peak": the peak charge is a few
                             times C(0 V) v_hint, i.e. a few x HFDEA_PULLIN_STEPS   */
  MAX_SECTIONS = 200,     /* golden-section steps (each shrinks the bracket by 0.618) */
  WHY_LEN = 512
};
#define GOLDEN_STEP 0.3819660112501051 /* 1: (3 - sqrt 5) / 2 of the larger side */
#define BRACKET_ROUNDOFF 1e-13         /* 1: a bracket this small relative to Q is exhausted */

/* A solved charge level. */
typedef struct level {
  double q, v;
  double strain[4];
} level;

typedef struct search {
  hfdea_equilibrium *eq;
  hfdea_reference ref;
  hfdea_control at;      /* the control of the state the equilibrium holds */
  int solves;
  char why[WHY_LEN];
} search;

/* Solve the equilibrium at charge q from the current state, into *out.
 * HFDEA_ERR_SOLVER (why says it) when the path to q could not be followed. */
static int solve_at(search *sr, double q, level *out) {
  hfdea_path p = {.from = sr->at, .to = sr->at};
  p.to.charge = q;
  hfdea_observables o;
  double s_good, s_bad;
  const int rc = hfdea_follow(sr->eq, &p, &o, &s_good, &s_bad, sr->why, sizeof sr->why);
  if (rc != HFDEA_OK) return rc;
  sr->at = p.to;
  sr->solves++;
  out->q = q;
  out->v = o.voltage;
  hfdea_strains(&sr->ref.obs, &o, out->strain);
  return HFDEA_OK;
}

/* The concavity bound on the peak over the bracket a < c < b. */
static double peak_bound(const level *a, const level *c, const level *b) {
  const double s_ac = (c->v - a->v) / (c->q - a->q), s_cb = (b->v - c->v) / (b->q - c->q);
  return c->v + fmax(s_ac * (b->q - c->q), s_cb * (a->q - c->q));
}

/* March in steps of dq until V falls: the bracket in *a, *c, *b.  0 when
 * found, 1 when V kept rising over MAX_MARCH steps, else the solve's error. */
static int march(search *sr, double dq, level *a, level *c, level *b) {
  level prev = {0}, cur = {0}, next;
  cur.v = 0.0;
  for (int k = 1; k <= MAX_MARCH; k++) {
    const int rc = solve_at(sr, k * dq, &next);
    if (rc != HFDEA_OK) return rc;
    if (k >= 2 && next.v < cur.v) {
      *a = prev;
      *c = cur;
      *b = next;
      return 0;
    }
    prev = cur;
    cur = next;
  }
  return 1;
}

/* Shrink the bracket until the bound meets the tolerance. */
static int sections(search *sr, double rel_tol, level *a, level *c, level *b) {
  for (int k = 0; k < MAX_SECTIONS; k++) {
    if (peak_bound(a, c, b) - c->v <= rel_tol * fabs(c->v)) return HFDEA_OK;
    if (b->q - a->q <= BRACKET_ROUNDOFF * fabs(c->q)) return HFDEA_OK; /* as good as it gets */
    const int right = b->q - c->q > c->q - a->q;
    const double q = right ? c->q + GOLDEN_STEP * (b->q - c->q)
                           : c->q - GOLDEN_STEP * (c->q - a->q);
    level x;
    HFDEA_CALL(solve_at(sr, q, &x));
    if (x.v >= c->v) { /* the new point is the best: it becomes the middle */
      if (right) *a = *c;
      else *b = *c;
      *c = x;
    } else if (right) {
      *b = x;
    } else {
      *a = x;
    }
  }
  return HFDEA_OK;
}

int hfdea_locate_pullin(const hfdea_scenario *s, double v_hint, double rel_tol,
                        hfdea_pullin *out) {
  memset(out, 0, sizeof *out);
  out->voltage = out->bound = out->charge = NAN;
  for (int i = 0; i < 4; i++) out->strain[i] = NAN;
  if (!(v_hint > 0.0) || !(rel_tol > 0.0))
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "pull-in search: hint %g V, tolerance %g", v_hint, rel_tol);
  search sr = {0};
  HFDEA_CALL(hfdea_equilibrium_create(s, &sr.eq));
  /* the residual tolerance, as the static study solves: a polish to
   * round-off stalls near the peak, where the tangent is nearly singular */
  hfdea_equilibrium_set_polish(sr.eq, 0);
  int rc = hfdea_loaded_reference(sr.eq, s, &sr.ref);
  if (rc == HFDEA_OK) {
    sr.at = sr.ref.control;
    sr.at.charge_control = 1;
    sr.at.charge = 0.0;
    const double dq = sr.ref.capacitance * v_hint / HFDEA_PULLIN_STEPS;
    level a, c, b;
    const int m = march(&sr, dq, &a, &c, &b);
    if (m == 1) {
      snprintf(out->message, sizeof out->message, "no peak of the voltage: it still rose at "
               "%.6g C (%d charge steps)", MAX_MARCH * dq, MAX_MARCH);
    } else if (m == HFDEA_ERR_SOLVER) {
      hfdea_error_clear();
      snprintf(out->message, sizeof out->message, "the charge path could not be followed "
               "beyond %.6g C (step %.3g C): %.300s", sr.at.charge, dq, sr.why);
    } else if (m != 0) {
      rc = m;
    } else {
      const int g = sections(&sr, rel_tol, &a, &c, &b);
      if (g == HFDEA_ERR_SOLVER) {
        hfdea_error_clear();
        snprintf(out->message, sizeof out->message, "a charge level in the peak's bracket "
                 "[%.6g C, %.6g C] failed: %.300s", a.q, b.q, sr.why);
      } else if (g != HFDEA_OK) {
        rc = g;
      } else {
        out->found = 1;
        out->voltage = c.v;
        out->bound = peak_bound(&a, &c, &b);
        out->charge = c.q;
        memcpy(out->strain, c.strain, sizeof out->strain);
      }
    }
  }
  out->solves = sr.solves;
  hfdea_equilibrium_free(&sr.eq);
  return rc;
}
