/* Static study: the loaded equilibrium at 0 V, then every protocol level by
 * continuation (voltage or charge), with step cutting; a level that cannot be
 * reached is reported as the electromechanical instability (pull-in) with the
 * bracket of the last converged and the first failed value. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "hfdea/status.h"
#include "output/output.h"
#include "study/study_impl.h"

enum {
  MAX_STEP_CUTS = 12,   /* halvings of a continuation step before giving up */
  MAX_LEVELS = 100000
};
enum { EVENT_NONE, EVENT_PULL_IN, EVENT_SOLVER_FAILURE };

/* Charge/voltage probe for the capacitance at 0 V, relative to V_ref (1). */
#define CAPACITANCE_PROBE 1e-6

/* steady.csv columns (contract first, extras after). */
static const char *const steady_columns[] = {
    "voltage_V", "axial_strain", "inner_radial_strain", "outer_radial_strain",
    "thickness_strain", "length_m", "charge_C", "capacitance_F",
    "inner_charge_density_C_m2", "outer_charge_density_C_m2", "max_field_V_m",
    "clamp_force_N", "hold_force_N", "blocked_force_N", "lumen_pressure_Pa",
    "newton_iterations"};
enum { N_STEADY = sizeof steady_columns / sizeof steady_columns[0] };

/* A one-parameter family of controls: s = 0 is the start, s = 1 the target. */
typedef struct path {
  hfdea_control from, to;
} path;

static hfdea_control path_at(const path *p, double s) {
  hfdea_control c = p->to;
  c.voltage = p->from.voltage + s * (p->to.voltage - p->from.voltage);
  c.charge = p->from.charge + s * (p->to.charge - p->from.charge);
  c.hanging_mass = p->from.hanging_mass + s * (p->to.hanging_mass - p->from.hanging_mass);
  c.length = p->from.length + s * (p->to.length - p->from.length);
  return c;
}

/* Follow the path from s = 0 to 1, halving the step on failure.
 *   s_good out  last converged parameter (1 on success)
 *   s_bad  out  smallest failed parameter beyond s_good (on failure)
 * Returns HFDEA_OK or HFDEA_ERR_SOLVER. */
static int follow(hfdea_equilibrium *eq, const path *p, hfdea_observables *obs, double *s_good,
                  double *s_bad, char *why, size_t why_size) {
  double s = 0.0, ds = 1.0;
  int cuts = 0;
  *s_good = 0.0;
  *s_bad = 1.0;
  while (s < 1.0) {
    const double trial = fmin(1.0, s + ds);
    const hfdea_control c = path_at(p, trial);
    int rc = hfdea_equilibrium_solve(eq, &c, obs);
    if (rc == HFDEA_OK) {
      s = trial;
      *s_good = s;
      ds *= 2.0;
      continue;
    }
    if (rc != HFDEA_ERR_SOLVER) return rc;
    *s_bad = trial;
    if (why) snprintf(why, why_size, "%s", hfdea_error_message());
    if (++cuts > MAX_STEP_CUTS) return HFDEA_ERR_SOLVER;
    hfdea_error_clear();
    ds *= 0.5;
  }
  return HFDEA_OK;
}

typedef struct static_run {
  const hfdea_scenario *s;
  const char *dir;
  hfdea_equilibrium *eq;
  hfdea_observables ref;       /* loaded state at 0 V               */
  double hanging_mass;         /* kg (given or solved for)          */
  double hold_force_ref;       /* N  hold force at 0 V              */
  int n_levels, n_done;
  int *newton_per_level;
  int event;                   /* EVENT_*                           */
  char event_message[1024];
  char solver_message[512];   /* why the last failed solve failed */
  double bracket[2];
  double wall_seconds;
  int status;
} static_run;

static double now_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Capacitance q/V; at V = 0 from a tiny voltage probe about the same state
 * (mechanically unchanged to O(probe²)), so the column is defined everywhere. */
static int capacitance(static_run *r, const hfdea_control *c, const hfdea_observables *o,
                       double *C) {
  if (fabs(o->voltage) > 0.0) {
    *C = o->charge / o->voltage;
    return HFDEA_OK;
  }
  hfdea_control probe = *c;
  probe.charge_control = 0;
  probe.voltage = CAPACITANCE_PROBE * hfdea_equilibrium_voltage_scale(r->eq);
  hfdea_observables po;
  HFDEA_CALL(hfdea_equilibrium_solve(r->eq, &probe, &po));
  *C = po.charge / po.voltage;
  /* back to the state of `c` */
  HFDEA_CALL(hfdea_equilibrium_solve(r->eq, c, &po));
  return HFDEA_OK;
}

static int write_level(static_run *r, hfdea_csv *csv, const hfdea_control *c,
                       const hfdea_observables *o, int newton) {
  const hfdea_observables *z = &r->ref;
  double C = 0.0;
  HFDEA_CALL(capacitance(r, c, o, &C));
  const double row[N_STEADY] = {
      o->voltage,
      o->length / z->length - 1.0,
      o->inner_radius / z->inner_radius - 1.0,
      o->outer_radius / z->outer_radius - 1.0,
      (o->outer_radius - o->inner_radius) / (z->outer_radius - z->inner_radius) - 1.0,
      o->length,
      o->charge,
      C,
      o->inner_charge_density,
      o->outer_charge_density,
      o->max_field,
      o->clamp_force,
      o->hold_force,
      r->s->load.fixed_length ? r->hold_force_ref - o->hold_force : 0.0,
      o->lumen_pressure,
      (double)newton};
  return hfdea_csv_row(csv, row);
}

/* The protocol's levels (V, or C for charge control).  Caller frees. */
static int protocol_levels(const hfdea_scenario *s, double **levels, int *n) {
  const hfdea_protocol *p = &s->protocol;
  *levels = NULL;
  *n = 0;
  int count;
  if (p->type == HFDEA_PROTOCOL_STAIRCASE) {
    const int up = (int)floor((p->max - p->start) / p->step + 0.5);
    count = up + 1 + (p->down ? up : 0);
    if (up < 0 || count > MAX_LEVELS)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "protocol: %d levels is outside 1..%d", count, MAX_LEVELS);
    double *v = malloc(sizeof(double) * (size_t)count);
    if (!v) HFDEA_ERROR(HFDEA_ERR_MEMORY, "levels");
    for (int k = 0; k <= up; k++) v[k] = k == up ? p->max : p->start + k * p->step;
    for (int k = 1; p->down && k <= up; k++) v[up + k] = v[up - k];
    *levels = v;
    *n = count;
    return HFDEA_OK;
  }
  if (p->type == HFDEA_PROTOCOL_CHARGE) {
    count = p->points;
    if (count < 2 || count > MAX_LEVELS)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "protocol.points: %d is outside 2..%d", count, MAX_LEVELS);
    double *v = malloc(sizeof(double) * (size_t)count);
    if (!v) HFDEA_ERROR(HFDEA_ERR_MEMORY, "levels");
    for (int k = 0; k < count; k++) v[k] = p->max * k / (count - 1);
    *levels = v;
    *n = count;
    return HFDEA_OK;
  }
  HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
              "study 'static' steps through the levels of a 'staircase' or 'charge' protocol; "
              "protocol '%s' needs study 'transient'",
              hfdea_protocol_name(p->type));
}

/* ---- summary.json -------------------------------------------------------- */

static int write_summary(FILE *f, void *ctx) {
  static_run *r = ctx;
  hfdea_json j;
  hfdea_json_begin(&j, f);
  hfdea_json_key(&j, "hfdea_version");
  hfdea_json_string(&j, hfdea_version());
  hfdea_json_key(&j, "study");
  hfdea_json_string(&j, hfdea_study_name(r->s->study));
  hfdea_json_key(&j, "model");
  hfdea_json_string(&j, hfdea_model_name(r->s->model));
  hfdea_json_key(&j, "exit_status");
  hfdea_json_integer(&j, r->status);
  hfdea_json_key(&j, "hanging_mass_kg");
  hfdea_json_number(&j, r->hanging_mass);
  hfdea_json_key(&j, "prestretch");
  hfdea_json_number(&j, r->ref.length / r->s->geometry.length);
  hfdea_json_key(&j, "reference");
  hfdea_json_object(&j);
  hfdea_json_key(&j, "length_m");
  hfdea_json_number(&j, r->ref.length);
  hfdea_json_key(&j, "inner_radius_m");
  hfdea_json_number(&j, r->ref.inner_radius);
  hfdea_json_key(&j, "outer_radius_m");
  hfdea_json_number(&j, r->ref.outer_radius);
  hfdea_json_key(&j, "clamp_force_N");
  hfdea_json_number(&j, r->ref.clamp_force);
  hfdea_json_close_object(&j);
  hfdea_json_key(&j, "levels");
  hfdea_json_object(&j);
  hfdea_json_key(&j, "requested");
  hfdea_json_integer(&j, r->n_levels);
  hfdea_json_key(&j, "converged");
  hfdea_json_integer(&j, r->n_done);
  hfdea_json_close_object(&j);
  hfdea_equilibrium_stats st;
  hfdea_equilibrium_get_stats(r->eq, &st);
  hfdea_json_key(&j, "solver");
  hfdea_json_object(&j);
  hfdea_json_key(&j, "unknowns");
  hfdea_json_integer(&j, st.n_unknowns);
  hfdea_json_key(&j, "jacobian_nonzeros");
  hfdea_json_integer(&j, st.nnz);
  hfdea_json_key(&j, "newton_iterations");
  hfdea_json_integer(&j, st.newton_iterations);
  hfdea_json_key(&j, "newton_iterations_per_level");
  hfdea_json_array(&j);
  for (int k = 0; k < r->n_done; k++) hfdea_json_integer(&j, r->newton_per_level[k]);
  hfdea_json_close_array(&j);
  hfdea_json_key(&j, "residual_evaluations");
  hfdea_json_integer(&j, st.residual_evals);
  hfdea_json_key(&j, "jacobian_evaluations");
  hfdea_json_integer(&j, st.jacobian_evals);
  hfdea_json_key(&j, "residual_seconds");
  hfdea_json_number(&j, st.residual_seconds);
  hfdea_json_key(&j, "jacobian_seconds");
  hfdea_json_number(&j, st.jacobian_seconds);
  hfdea_json_key(&j, "wall_seconds");
  hfdea_json_number(&j, r->wall_seconds);
  hfdea_json_close_object(&j);
  hfdea_json_key(&j, "events");
  hfdea_json_array(&j);
  if (r->event) {
    hfdea_json_object(&j);
    hfdea_json_key(&j, "type");
    hfdea_json_string(&j, r->event == EVENT_PULL_IN ? "electromechanical_instability"
                                                    : "solver_failure");
    hfdea_json_key(&j, "quantity");
    hfdea_json_string(&j, r->s->protocol.type == HFDEA_PROTOCOL_CHARGE ? "charge_C" : "voltage_V");
    hfdea_json_key(&j, "last_converged");
    hfdea_json_number(&j, r->bracket[0]);
    hfdea_json_key(&j, "first_failed");
    hfdea_json_number(&j, r->bracket[1]);
    hfdea_json_key(&j, "message");
    hfdea_json_string(&j, r->event_message);
    hfdea_json_close_object(&j);
  }
  hfdea_json_close_array(&j);
  hfdea_json_key(&j, "scenario");
  char *text = NULL;
  size_t len = 0;
  FILE *mem = open_memstream(&text, &len);
  if (!mem) return HFDEA_ERR_MEMORY;
  int rc = hfdea_scenario_write_json(r->s, mem, 1);
  fclose(mem);
  if (rc == HFDEA_OK) hfdea_json_raw(&j, text);
  free(text);
  hfdea_json_end(&j);
  return rc == HFDEA_OK && !ferror(f) ? HFDEA_OK : HFDEA_ERR_IO;
}

/* ---- the study ---------------------------------------------------------- */

static int run_levels(static_run *r, hfdea_csv *csv) {
  const hfdea_scenario *s = r->s;
  const int charge = s->protocol.type == HFDEA_PROTOCOL_CHARGE;
  hfdea_observables obs;
  double s_good, s_bad;
  /* 1. hanging mass: given, or the one that holds the prescribed prestretch */
  hfdea_control c0 = {.length = s->geometry.length};
  r->hanging_mass = s->load.hanging_mass;
  if (s->load.prestretch_given) {
    path p = {.from = c0, .to = c0};
    p.from.length_control = p.to.length_control = 1;
    p.to.length = s->load.prestretch * s->geometry.length;
    int rc = follow(r->eq, &p, &obs, &s_good, &s_bad, r->solver_message, sizeof r->solver_message);
    if (rc != HFDEA_OK)
      HFDEA_ERROR(rc, "could not stretch the fiber to the prestretch %g", s->load.prestretch);
    r->hanging_mass = obs.hold_force / s->load.gravity;
  }
  /* 2. the loaded equilibrium at 0 V: the reference of every strain */
  path p = {.from = c0, .to = c0};
  p.from.hanging_mass = s->load.prestretch_given ? r->hanging_mass : 0.0;
  p.to.hanging_mass = r->hanging_mass;
  if (s->load.prestretch_given) p.from.length_control = 0;
  int rc = follow(r->eq, &p, &obs, &s_good, &s_bad, r->solver_message, sizeof r->solver_message);
  if (rc != HFDEA_OK)
    HFDEA_ERROR(rc, "no equilibrium under the hanging mass %g kg at 0 V", r->hanging_mass);
  r->ref = obs;
  r->hold_force_ref = obs.hold_force;
  hfdea_control cur = p.to;
  if (s->load.fixed_length) {
    cur.length_control = 1;
    cur.length = obs.length;
  }
  cur.charge_control = charge;
  /* 3. the levels */
  double *levels = NULL;
  HFDEA_CALL(protocol_levels(s, &levels, &r->n_levels));
  r->newton_per_level = calloc((size_t)r->n_levels, sizeof(int));
  if (!r->newton_per_level) {
    free(levels);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "level statistics");
  }
  double last = 0.0;
  for (int k = 0; k < r->n_levels; k++) {
    hfdea_equilibrium_stats before, after;
    hfdea_equilibrium_get_stats(r->eq, &before);
    path lp = {.from = cur, .to = cur};
    if (charge) lp.to.charge = levels[k];
    else lp.to.voltage = levels[k];
    rc = follow(r->eq, &lp, &obs, &s_good, &s_bad, r->solver_message, sizeof r->solver_message);
    if (rc == HFDEA_ERR_SOLVER && levels[k] == last) {
      /* nothing changed since the last converged state: not an instability */
      r->event = EVENT_SOLVER_FAILURE;
      r->bracket[0] = r->bracket[1] = last;
      snprintf(r->event_message, sizeof r->event_message,
               "the solver failed to re-converge level %d (%.6g %s): %s", k + 1, levels[k],
               charge ? "C" : "V", r->solver_message);
      free(levels);
      hfdea_error_clear();
      HFDEA_ERROR(HFDEA_ERR_SOLVER, "%s", r->event_message);
    }
    if (rc == HFDEA_ERR_SOLVER) {
      const double lo = last + s_good * (levels[k] - last);
      const double hi = last + s_bad * (levels[k] - last);
      r->event = EVENT_PULL_IN;
      r->bracket[0] = lo;
      r->bracket[1] = hi;
      snprintf(r->event_message, sizeof r->event_message,
               "electromechanical instability (pull-in): no static equilibrium beyond %.6g %s "
               "(last converged %.6g %s, first failed %.6g %s) on the way to level %d of %d "
               "(%.6g %s). Try protocol type 'charge' to trace the curve past its peak. "
               "Last solver message: %s",
               lo, charge ? "C" : "V", lo, charge ? "C" : "V", hi, charge ? "C" : "V", k + 1,
               r->n_levels, levels[k], charge ? "C" : "V", r->solver_message);
      free(levels);
      hfdea_error_clear();
      HFDEA_ERROR(HFDEA_ERR_PHYSICS, "%s", r->event_message);
    }
    if (rc != HFDEA_OK) {
      free(levels);
      HFDEA_CALL(rc);
    }
    cur = lp.to;
    last = levels[k];
    hfdea_equilibrium_get_stats(r->eq, &after);
    r->newton_per_level[k] = (int)(after.newton_iterations - before.newton_iterations);
    rc = write_level(r, csv, &cur, &obs, r->newton_per_level[k]);
    if (rc != HFDEA_OK) {
      free(levels);
      HFDEA_CALL(rc);
    }
    r->n_done = k + 1;
  }
  free(levels);
  return HFDEA_OK;
}

int hfdea_study_static(const hfdea_scenario *s, const char *dir, const hfdea_run_options *opt) {
  (void)opt;
  static_run r = {.s = s, .dir = dir};
  const double t0 = now_seconds();
  char path_buf[HFDEA_PATH_LEN + 32];
  HFDEA_CALL(hfdea_equilibrium_create(s, &r.eq));
  hfdea_csv *csv = NULL;
  int rc = hfdea_output_path(path_buf, sizeof path_buf, dir, "steady.csv");
  if (rc == HFDEA_OK) rc = hfdea_csv_open(path_buf, steady_columns, N_STEADY, &csv);
  if (rc == HFDEA_OK) rc = run_levels(&r, csv);
  int close_rc = hfdea_csv_close(&csv);
  if (rc == HFDEA_OK) rc = close_rc;
  r.status = hfdea_status_exit_code(rc);
  r.wall_seconds = now_seconds() - t0;
  int srk = hfdea_output_path(path_buf, sizeof path_buf, dir, "summary.json");
  if (srk == HFDEA_OK) srk = hfdea_output_write_atomic(path_buf, write_summary, &r);
  free(r.newton_per_level);
  hfdea_equilibrium_free(&r.eq);
  if (rc != HFDEA_OK) return rc; /* trace already recorded */
  HFDEA_CALL(srk);
  return HFDEA_OK;
}
