/* Static study: the loaded equilibrium at 0 V, then every protocol level by
 * continuation (voltage or charge), with step cutting; a level that cannot be
 * reached is reported as the electromechanical instability (pull-in) with the
 * bracket of the last converged and the first failed value.  Under charge
 * control the levels trace V(Q) past its peak, and the pull-in voltage is
 * that peak, interpolated between the levels (charge_peak); where the charge
 * path itself folds before V peaks (the axisymmetric wall under a hanging
 * mass snaps into a bulge just below the long tube's peak), the pull-in is
 * the last converged state before the fold (fold_point).  steady.csv is
 * written whole (a temporary renamed into place, also after a pull-in): a
 * static run is short, and its table is never seen half-written. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "output/out_table.h"
#include "output/output.h"
#include "output/schema.h"
#include "study_io/compare.h"
#include "study/study_impl.h"

enum { MAX_LEVELS = 100000 };
enum { EVENT_NONE, EVENT_PULL_IN, EVENT_SOLVER_FAILURE, EVENT_BREAKDOWN, EVENT_CANCELLED };
/* What summary.json calls each event (EVENT_NONE has none). */
static const char *const event_types[] = {"", HFDEA_EVENT_INSTABILITY, HFDEA_EVENT_SOLVER,
                                          HFDEA_EVENT_BREAKDOWN, HFDEA_EVENT_CANCELLED};
enum { PEAK_POINTS = 3 }; /* levels the peak's parabola goes through */

/* A converged level: what the peak and the console need. */
typedef struct level_point {
  double charge;    /* C */
  double voltage;   /* V */
  double strain[4]; /* axial, inner radial, outer radial, thickness */
} level_point;

/* The peak of V along the charge path. */
typedef struct charge_peak {
  int reached;      /* 1: V has an interior maximum over the converged levels */
  int level;        /* index of the level with the largest V                  */
  level_point at;   /* the interpolated peak (reached) or that level          */
} charge_peak;

static const char FOLD_METHOD[] =
    "the charge path folds before the voltage peaks: no equilibrium beyond the last "
    "converged charge (charge_bracket_C), whose voltage and strains are given";
static const char PEAK_METHOD[] =
    "parabola through the three charge levels around the largest voltage: its vertex "
    "gives the peak charge and voltage, the strains are interpolated quadratically in "
    "the charge through the same levels";

typedef struct static_run {
  const hfdea_scenario *s;
  hfdea_rundir *rd;
  hfdea_console *con;
  int first_warning;           /* the console's warnings of this run start here */
  hfdea_equilibrium *eq;
  hfdea_reference ref;         /* loaded state at 0 V               */
  int n_levels, n_done;
  int *newton_per_level;
  level_point *points;         /* n_done converged levels           */
  int event;                   /* EVENT_*                           */
  char event_message[1024];
  char solver_message[512];   /* why the last failed solve failed */
  double bracket[2];
  double wall_start, wall_seconds;
  int status;
  double *x_ref;               /* FEM state of the reference (plots)  */
  hfdea_fields fields;         /* VTK snapshots                        */
  double last_voltage;         /* V of the last converged level        */
  charge_peak peak;            /* charge protocol                      */
  int folded;                  /* 1: the charge path folded (fold_point) */
  level_point fold_point;      /* the last converged state before it   */
} static_run;

static const char *unit_of(const hfdea_scenario *s) {
  return s->protocol.type == HFDEA_PROTOCOL_CHARGE ? "C" : "V";
}

static int write_level(static_run *r, hfdea_out_table *csv, const hfdea_control *c,
                       const hfdea_observables *o, int k) {
  double C = 0.0, row[HFDEA_STEADY_COLUMNS];
  HFDEA_CALL(hfdea_capacitance(r->eq, c, o, &C));
  hfdea_steady_row(&r->ref, o, C, r->s->load.fixed_length, r->newton_per_level[k], 0.0, row);
  HFDEA_CALL(hfdea_out_table_row(csv, row, NULL));
  level_point *p = &r->points[k];
  *p = (level_point){.charge = o->charge, .voltage = row[0]};
  memcpy(p->strain, row + 1, sizeof p->strain);
  hfdea_console_final(r->con, NAN, p->voltage, p->strain);
  char e[32], wall[32];
  hfdea_console_percent(e, sizeof e, p->strain[0]);
  snprintf(wall, sizeof wall, "%.2f s", hfdea_wall_clock() - r->wall_start);
  if (c->charge_control)
    hfdea_console_line(r->con, "level %3d/%d  %12.6g C  %10.6g V  axial strain %s  wall %s",
                       k + 1, r->n_levels, c->charge, p->voltage, e, wall);
  else
    hfdea_console_line(r->con, "level %3d/%d  %10.6g V  axial strain %s  wall %s", k + 1,
                       r->n_levels, p->voltage, e, wall);
  return HFDEA_OK;
}

/* Quadratic through (x[i], y[i]), i < 3, at x. */
static double quadratic_at(const double x[PEAK_POINTS], const double y[PEAK_POINTS], double at) {
  double sum = 0.0;
  for (int i = 0; i < PEAK_POINTS; i++) {
    double w = y[i];
    for (int j = 0; j < PEAK_POINTS; j++)
      if (j != i) w *= (at - x[j]) / (x[i] - x[j]);
    sum += w;
  }
  return sum;
}

/* The peak of V(Q) over the converged levels (PEAK_METHOD). */
static void find_peak(static_run *r) {
  charge_peak *p = &r->peak;
  memset(p, 0, sizeof *p);
  if (r->n_done == 0) return;
  int k = 0;
  for (int i = 1; i < r->n_done; i++)
    if (r->points[i].voltage > r->points[k].voltage) k = i;
  p->level = k;
  p->at = r->points[k];
  if (k == 0 || k == r->n_done - 1) return; /* V still rising: no peak yet */
  double q[PEAK_POINTS], v[PEAK_POINTS];
  for (int i = 0; i < PEAK_POINTS; i++) {
    q[i] = r->points[k - 1 + i].charge;
    v[i] = r->points[k - 1 + i].voltage;
  }
  /* Newton form: v = v0 + d1 (q - q0) + a (q - q0)(q - q1), vertex where v' = 0 */
  const double d1 = (v[1] - v[0]) / (q[1] - q[0]), d2 = (v[2] - v[1]) / (q[2] - q[1]);
  const double a = (d2 - d1) / (q[2] - q[0]);
  const double qm = a < 0.0 ? 0.5 * (q[0] + q[1]) - d1 / (2.0 * a) : q[1];
  p->reached = 1;
  p->at.charge = qm;
  p->at.voltage = quadratic_at(q, v, qm);
  for (int c = 0; c < 4; c++) {
    double e[PEAK_POINTS];
    for (int i = 0; i < PEAK_POINTS; i++) e[i] = r->points[k - 1 + i].strain[c];
    p->at.strain[c] = quadratic_at(q, e, qm);
  }
}

int hfdea_static_levels(const hfdea_scenario *s, double **levels, int *n) {
  const hfdea_protocol *p = &s->protocol;
  *levels = NULL;
  *n = 0;
  int count;
  if (p->type == HFDEA_PROTOCOL_STAIRCASE) {
    const int up = (int)floor((p->max - p->start) / p->step + 0.5);
    count = up + 1 + (p->down ? up : 0);
    if (up < 0 || count > MAX_LEVELS) /* exit2: static-levels */
      HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: protocol: too many static levels (found %d%s; expected "
                  "1 to %d: a larger protocol.step, or a transient study)", s->source_path,
                  count, p->down ? ", up and down" : "", MAX_LEVELS);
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
    if (count < 2 || count > MAX_LEVELS) /* exit2: static-charge-points */
      HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: protocol.points: out of range (found %d; expected 2 to "
                  "%d)", s->source_path, count, MAX_LEVELS);
    double *v = malloc(sizeof(double) * (size_t)count);
    if (!v) HFDEA_ERROR(HFDEA_ERR_MEMORY, "levels");
    for (int k = 0; k < count; k++) v[k] = p->max * k / (count - 1);
    *levels = v;
    *n = count;
    return HFDEA_OK;
  }
  /* exit2: static-protocol */
  HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "%s: protocol.type: study static steps through the levels "
              "of a staircase or charge protocol (found protocol %s; expected staircase or "
              "charge, or study transient)", s->source_path, hfdea_protocol_name(p->type));
}

/* ---- summary.json -------------------------------------------------------- */

static const char *const strain_keys[4] = {HFDEA_STRAIN_COLUMN_NAMES};

/* The voltage, charge and strains of a point of the charge path. */
static void write_point(hfdea_json *j, const level_point *p) {
  hfdea_json_key(j, "voltage_V");
  hfdea_json_number(j, p->voltage);
  hfdea_json_key(j, "charge_C");
  hfdea_json_number(j, p->charge);
  for (int c = 0; c < 4; c++) {
    hfdea_json_key(j, strain_keys[c]);
    hfdea_json_number(j, p->strain[c]);
  }
}

static void write_pull_in(hfdea_json *j, const static_run *r) {
  const charge_peak *p = &r->peak;
  hfdea_json_key(j, "pull_in");
  hfdea_json_object(j);
  const int fold = !p->reached && r->folded;
  hfdea_json_key(j, "reached");
  hfdea_json_bool(j, p->reached || fold);
  hfdea_json_key(j, "method");
  hfdea_json_string(j, fold ? FOLD_METHOD : PEAK_METHOD);
  if (fold) {
    write_point(j, &r->fold_point);
    hfdea_json_key(j, "charge_bracket_C");
    hfdea_json_array(j);
    hfdea_json_number(j, r->bracket[0]);
    hfdea_json_number(j, r->bracket[1]);
    hfdea_json_close_array(j);
  } else if (p->reached) {
    write_point(j, &p->at);
    hfdea_json_key(j, "levels");
    hfdea_json_array(j);
    for (int i = 0; i < PEAK_POINTS; i++) hfdea_json_integer(j, p->level + i); /* 1-based */
    hfdea_json_close_array(j);
  } else {
    /* no interior maximum: the highest voltage reached, at a level */
    hfdea_json_key(j, "highest_voltage_V");
    hfdea_json_number(j, r->n_done ? p->at.voltage : NAN);
    hfdea_json_key(j, "at_level");
    hfdea_json_integer(j, r->n_done ? p->level + 1 : 0);
  }
  hfdea_json_close_object(j);
}

static void write_solver(hfdea_json *j, const static_run *r) {
  hfdea_equilibrium_stats st;
  hfdea_equilibrium_get_stats(r->eq, &st);
  hfdea_json_key(j, "solver");
  hfdea_json_object(j);
  hfdea_json_key(j, "unknowns");
  hfdea_json_integer(j, st.n_unknowns);
  hfdea_json_key(j, "jacobian_nonzeros");
  hfdea_json_integer(j, st.nnz);
  hfdea_json_key(j, "newton_iterations");
  hfdea_json_integer(j, st.newton_iterations);
  hfdea_json_key(j, "newton_iterations_per_level");
  hfdea_json_array(j);
  for (int k = 0; k < r->n_done; k++) hfdea_json_integer(j, r->newton_per_level[k]);
  hfdea_json_close_array(j);
  hfdea_json_key(j, "residual_evaluations");
  hfdea_json_integer(j, st.residual_evals);
  hfdea_json_key(j, "jacobian_evaluations");
  hfdea_json_integer(j, st.jacobian_evals);
  hfdea_json_key(j, "factorizations"); /* KLU's: the first, re-pivotings, refactorizations */
  hfdea_json_integer(j, st.klu.factorizations + st.klu.refactorizations);
  hfdea_json_key(j, "linear_solves");  /* KLU solves: Krylov iterations, corrections */
  hfdea_json_integer(j, st.klu.solves);
  hfdea_json_key(j, "residual_seconds");
  hfdea_json_number(j, st.residual_seconds);
  hfdea_json_key(j, "jacobian_seconds");
  hfdea_json_number(j, st.jacobian_seconds);
  hfdea_json_key(j, "wall_seconds");
  hfdea_json_number(j, r->wall_seconds);
  hfdea_json_close_object(j);
}

static int write_summary(FILE *f, void *ctx) {
  static_run *r = ctx;
  hfdea_json j;
  hfdea_json_begin(&j, f);
  hfdea_summary_common(&j, r->s, &r->ref, r->status);
  hfdea_json_key(&j, "levels");
  hfdea_json_object(&j);
  hfdea_json_key(&j, "requested");
  hfdea_json_integer(&j, r->n_levels);
  hfdea_json_key(&j, "converged");
  hfdea_json_integer(&j, r->n_done);
  hfdea_json_close_object(&j);
  if (r->s->protocol.type == HFDEA_PROTOCOL_CHARGE) write_pull_in(&j, r);
  write_solver(&j, r);
  hfdea_json_key(&j, "events");
  hfdea_json_array(&j);
  if (r->event) {
    hfdea_json_object(&j);
    hfdea_json_key(&j, "type");
    hfdea_json_string(&j, event_types[r->event]);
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
  hfdea_console_json_warnings(&j, r->con, r->first_warning);
  hfdea_compare_summary(&j, r->s, r->rd);
  int rc = hfdea_summary_scenario(&j, r->s);
  hfdea_json_end(&j);
  return rc == HFDEA_OK && !ferror(f) ? HFDEA_OK : HFDEA_ERR_IO;
}

/* ---- the study ---------------------------------------------------------- */

/* The run stops on an event: record it (summary.json, the console) and
 * return `code` with the message as the error. */
static int stop(static_run *r, int event, int code, double lo, double hi, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;
static int stop(static_run *r, int event, int code, double lo, double hi, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->event_message, sizeof r->event_message, fmt, ap);
  va_end(ap);
  r->event = event;
  r->bracket[0] = lo;
  r->bracket[1] = hi;
  hfdea_console_event(r->con, event_types[event], r->event_message);
  hfdea_error_clear(); /* the solver's frames are summed up in the message */
  return HFDEA_RECORD(code, "%s", r->event_message);
}

/* Under charge control the path folded between lo and hi (C): the wall
 * snaps, and the last converged state, o, is the pull-in (FOLD_METHOD). */
static int charge_fold(static_run *r, int k, double level, double lo, double hi,
                       const hfdea_observables *o) {
  level_point *p = &r->fold_point;
  *p = (level_point){.charge = o->charge, .voltage = o->voltage};
  hfdea_strains(&r->ref.obs, o, p->strain);
  r->folded = 1;
  return stop(r, EVENT_PULL_IN, HFDEA_ERR_PHYSICS, lo, hi,
              "electromechanical instability (pull-in) under charge control: no static "
              "equilibrium beyond %.6g C (last converged %.6g C at %.6g V, first failed %.6g C) "
              "on the way to level %d of %d (%.6g C). The charge path folds there: the wall "
              "snaps, which no charge level can hold, and %.6g V is this path's pull-in "
              "voltage. Last solver message: %s",
              lo, lo, p->voltage, hi, k + 1, r->n_levels, level, p->voltage, r->solver_message);
}

/* Level k could not be reached from `last`: a solver failure or the pull-in.
 * o: the observables of the last converged state (level k - 1 or a partial
 * step towards level k). */
static int level_failed(static_run *r, int k, double last, double level, double s_good,
                        double s_bad, const hfdea_observables *o) {
  const char *u = unit_of(r->s);
  if (level == last) /* nothing changed since the last converged state: not an instability */
    return stop(r, EVENT_SOLVER_FAILURE, HFDEA_ERR_SOLVER, last, last,
                "the solver failed to re-converge level %d (%.6g %s): %s", k + 1, level, u,
                r->solver_message);
  const double lo = last + s_good * (level - last), hi = last + s_bad * (level - last);
  if (r->s->protocol.type == HFDEA_PROTOCOL_CHARGE) return charge_fold(r, k, level, lo, hi, o);
  r->con->summary.pull_in = HFDEA_PULL_IN_BRACKET;
  r->con->summary.pull_in_voltage[0] = lo;
  r->con->summary.pull_in_voltage[1] = hi;
  return stop(r, EVENT_PULL_IN, HFDEA_ERR_PHYSICS, lo, hi,
              "electromechanical instability (pull-in): no static equilibrium beyond %.6g V "
              "(last converged %.6g V, first failed %.6g V) on the way to level %d of %d "
              "(%.6g V). Try protocol type 'charge' to trace the curve past its peak. "
              "Last solver message: %s",
              lo, lo, hi, k + 1, r->n_levels, level, r->solver_message);
}

/* Level k converged under `c` with observables o: its row, snapshot and the
 * breakdown check. */
static int level_done(static_run *r, hfdea_out_table *csv, const hfdea_control *c,
                      hfdea_observables *o, const double *levels, int k) {
  const hfdea_scenario *s = r->s;
  hfdea_model *m = hfdea_equilibrium_model(r->eq);
  if (!c->charge_control) o->voltage = levels[k]; /* the level exactly, not V_ref x round-off */
  HFDEA_CALL(write_level(r, csv, c, o, k));
  r->n_done = k + 1;
  r->last_voltage = o->voltage;
  hfdea_console_progress(r->con, (double)(k + 1) / r->n_levels, 0, "level %d/%d", k + 1,
                         r->n_levels);
  if (s->output.fields == HFDEA_FIELDS_STEPS && m)
    HFDEA_CALL(hfdea_fields_snapshot(&r->fields, s, r->rd, m, hfdea_equilibrium_state(r->eq),
                                     o->voltage));
  /* the level is kept (it is an equilibrium), but the wall has broken down */
  if (s->material.breakdown_field > 0.0 && o->max_field >= s->material.breakdown_field)
    return stop(r, EVENT_BREAKDOWN, HFDEA_ERR_PHYSICS, k ? levels[k - 1] : levels[k], levels[k],
                "dielectric breakdown at level %d (%.6g %s): the true field %.4g V/m reaches "
                "the breakdown field %.4g V/m", k + 1, levels[k], unit_of(s), o->max_field,
                s->material.breakdown_field);
  return HFDEA_OK;
}

static int run_levels(static_run *r, hfdea_out_table *csv, const double *levels) {
  const hfdea_scenario *s = r->s;
  const int charge = s->protocol.type == HFDEA_PROTOCOL_CHARGE;
  hfdea_observables obs;
  double s_good, s_bad;
  HFDEA_CALL(hfdea_loaded_reference(r->eq, s, &r->ref));
  hfdea_console_reference(r->con, s, r->ref.obs.length, r->ref.hanging_mass);
  hfdea_model *m = hfdea_equilibrium_model(r->eq);
  if (m) {
    r->x_ref = malloc(sizeof(double) * (size_t)m->n);
    if (!r->x_ref) HFDEA_ERROR(HFDEA_ERR_MEMORY, "reference state");
    memcpy(r->x_ref, hfdea_equilibrium_state(r->eq), sizeof(double) * (size_t)m->n);
  }
  hfdea_control cur = r->ref.control;
  cur.charge_control = charge;
  double last = 0.0;
  hfdea_console_task(r->con);
  for (int k = 0; k < r->n_levels; k++) {
    hfdea_equilibrium_stats before, after;
    hfdea_equilibrium_get_stats(r->eq, &before);
    hfdea_path lp = {.from = cur, .to = cur};
    if (charge) lp.to.charge = levels[k];
    else lp.to.voltage = levels[k];
    const int rc = hfdea_follow(r->eq, &lp, &obs, &s_good, &s_bad, r->solver_message,
                                sizeof r->solver_message);
    if (rc == HFDEA_ERR_SOLVER) return level_failed(r, k, last, levels[k], s_good, s_bad, &obs);
    HFDEA_CALL(rc);
    cur = lp.to;
    last = levels[k];
    hfdea_equilibrium_get_stats(r->eq, &after);
    r->newton_per_level[k] = (int)(after.newton_iterations - before.newton_iterations);
    HFDEA_CALL(level_done(r, csv, &cur, &obs, levels, k));
    if (k + 1 < r->n_levels && hfdea_console_check_cancel(r->con, "after level %d", k + 1) != HFDEA_OK)
      return stop(r, EVENT_CANCELLED, HFDEA_ERR_CANCELLED, last, levels[k + 1],
                  "cancelled by the caller after level %d of %d (%.6g %s)", k + 1, r->n_levels,
                  last, unit_of(s));
  }
  return HFDEA_OK;
}

/* steady.csv (whole) and the levels: the run up to its end or its event. */
static int solve_levels(static_run *r) {
  double *levels = NULL;
  HFDEA_CALL(hfdea_static_levels(r->s, &levels, &r->n_levels));
  r->newton_per_level = calloc((size_t)r->n_levels, sizeof(int));
  r->points = calloc((size_t)r->n_levels, sizeof *r->points);
  hfdea_out_table *csv = NULL;
  int rc = r->newton_per_level && r->points
               ? hfdea_rundir_table_open(r->rd, HFDEA_FILE_STEADY, &hfdea_steady_spec,
                                         HFDEA_TABLE_WHOLE, &csv)
               : HFDEA_RECORD(HFDEA_ERR_MEMORY, "levels");
  if (rc == HFDEA_OK) rc = run_levels(r, csv, levels);
  hfdea_console_progress_end(r->con);
  free(levels);
  /* the converged levels are the table, also after a pull-in */
  const int table_rc = hfdea_rundir_table_close(r->rd, &csv, HFDEA_OK);
  return rc == HFDEA_OK ? table_rc : rc;
}

/* What the console's summary says about the pull-in. */
static void summary_pull_in(static_run *r) {
  hfdea_run_summary *m = &r->con->summary;
  m->highest_voltage = r->n_done ? r->points[r->n_done - 1].voltage : 0.0;
  if (r->s->protocol.type == HFDEA_PROTOCOL_CHARGE) {
    find_peak(r);
    const int fold = !r->peak.reached && r->folded;
    const level_point *p = fold ? &r->fold_point : &r->peak.at;
    m->pull_in = r->peak.reached ? HFDEA_PULL_IN_PEAK : fold ? HFDEA_PULL_IN_FOLD
                                                             : HFDEA_PULL_IN_NONE;
    m->pull_in_voltage[0] = m->pull_in_voltage[1] = p->voltage;
    m->pull_in_charge = p->charge;
    if (!r->peak.reached) m->highest_voltage = fmax(r->peak.at.voltage, p->voltage);
  } else if (m->pull_in != HFDEA_PULL_IN_BRACKET) {
    m->pull_in = HFDEA_PULL_IN_NONE;
  }
}

/* The voltage of the state the equilibrium holds at the end: the last level,
 * or after a pull-in the last converged point on the way to the next one. */
static double shown_voltage(const static_run *r) {
  if (r->folded) return r->fold_point.voltage;
  if (r->event == EVENT_PULL_IN) return r->bracket[0];
  return r->last_voltage;
}

/* A bracket narrower than this fraction of its voltage is drawn as a line (1). */
#define EVENT_BAND_MIN 0.01

/* The event the levels ended on, for the plots (voltage levels only: a
 * charge-controlled run's bracket is in coulombs). */
static hfdea_study_event plot_event(const static_run *r) {
  hfdea_study_event ev = {NULL, NAN, 0.0, NAN};
  if (!r->event || r->s->protocol.type == HFDEA_PROTOCOL_CHARGE) return ev;
  const double lo = r->bracket[0], hi = r->bracket[1];
  switch (r->event) {
    case EVENT_PULL_IN:
      ev.label = "pull-in: no equilibrium beyond";
      ev.voltage_V = lo;
      if (hi - lo > EVENT_BAND_MIN * fabs(hi)) {
        ev.label = "pull-in between";
        ev.voltage_to_V = hi;
      }
      break;
    case EVENT_BREAKDOWN:
      ev.label = "dielectric breakdown at";
      ev.voltage_V = hi;
      break;
    case EVENT_CANCELLED:
      ev.label = "cancelled after";
      ev.voltage_V = lo;
      break;
    default:
      ev.label = "solver failure after";
      ev.voltage_V = lo;
      break;
  }
  return ev;
}

int hfdea_study_static(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                       const hfdea_run_options *opt) {
  (void)opt;
  static_run r = {.s = s, .rd = rd, .con = con, .first_warning = con->n_warnings};
  r.wall_start = hfdea_wall_clock();
  HFDEA_CALL(hfdea_study_can_run(s, HFDEA_STUDY_STATIC)); /* before anything is written */
  HFDEA_CALL(hfdea_equilibrium_create(s, &r.eq));
  /* static results need the residual tolerance, not round-off */
  hfdea_equilibrium_set_polish(r.eq, 0);
  int rc = solve_levels(&r);
  hfdea_model *m = hfdea_equilibrium_model(r.eq);
  /* the last converged state, also after a pull-in */
  if ((s->output.fields == HFDEA_FIELDS_END || s->output.fields == HFDEA_FIELDS_TIMES) &&
      r.n_done > 0 && m) {
    int frc = hfdea_fields_snapshot(&r.fields, s, rd, m, hfdea_equilibrium_state(r.eq),
                                    r.last_voltage);
    if (rc == HFDEA_OK) rc = frc;
  }
  r.status = hfdea_status_exit_code(rc);
  summary_pull_in(&r);
  if (hfdea_study_plots_wanted(s, rd) && r.n_done > 0) {
    const hfdea_study_event ev = plot_event(&r);
    hfdea_study_plot_warn(con, hfdea_study_plot_steady(s, rd, &ev));
    if (m && r.x_ref)
      hfdea_study_plot_warn(con, hfdea_study_plot_section(s, rd, m, r.x_ref,
                                                          hfdea_equilibrium_state(r.eq),
                                                          shown_voltage(&r)));
  }
  r.wall_seconds = hfdea_wall_clock() - r.wall_start;
  int srk = hfdea_rundir_write(rd, HFDEA_FILE_SUMMARY, write_summary, &r);
  free(r.newton_per_level);
  free(r.points);
  free(r.x_ref);
  hfdea_fields_release(&r.fields);
  hfdea_equilibrium_free(&r.eq);
  if (rc != HFDEA_OK) return rc; /* trace already recorded */
  HFDEA_CALL(srk);
  return HFDEA_OK;
}
