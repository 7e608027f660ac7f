/* Transient study: the relaxed loaded equilibrium at V_s(0) from KINSOL, then
 * IDA through the protocol, breakpoint by breakpoint.  history.csv is written
 * and flushed row by row at history_interval; steady.csv gets the state at
 * the end of each dwell; summary.json the statistics and any event. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "core/constants.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "output/schema.h"
#include "output/vtk.h"
#include "solver/transient.h"
#include "study_io/checkpoint.h"
#include "scenario/history_interval.h"
#include "study/instability.h"
#include "study/settle.h"
#include "scenario/source.h"
#include "study_io/compare.h"
#include "study/response.h"
#include "study/study_impl.h"

/* A time within this fraction of an output interval counts as on it (1). */
#define OUTPUT_TIME_TOL 1e-9
/* A protocol without dwells (ramp, sine, table) prints a console line at a
 * breakpoint at most every 1/SEGMENT_LINES of its duration. */
enum { SEGMENT_LINES = 20 };

static const char *const history_columns[] = {HFDEA_HISTORY_COLUMN_NAMES,
                                              HFDEA_COL_FAR_VOLTAGE};
/* the far end's column only with resistive electrodes (history_count) */
enum { N_HISTORY = sizeof history_columns / sizeof history_columns[0] - 1 };
static const char *const history_units[N_HISTORY + 1] = {
    "s", "V", "V", "1", "1", "1", "1", "m", "m/s", "C", "A", "F", "V/m", "N", "N", "Pa", "V"};

/* history.csv's columns of scenario s. */
static int history_count(const hfdea_scenario *s) {
  return N_HISTORY + (s->electrodes.core_conductivity > 0.0 ||
                      s->electrodes.outer_sheet_resistance > 0.0);
}

typedef struct transient_run {
  const hfdea_scenario *s;
  const hfdea_run_options *opt;
  hfdea_rundir *rd;
  hfdea_console *con;
  int first_warning;         /* the console's warnings of this run start here */
  double line_t;             /* s, time of the last segment line          */
  hfdea_equilibrium *eq;
  hfdea_source *source;
  hfdea_transient *tr;
  hfdea_reference ref;
  hfdea_out_table *history, *steady;
  long history_rows, steady_rows;
  double history_t;          /* s, time of the last history row */
  int history_observed;      /* 1 when this process wrote a row: its strains */
  double history_strain[4];
  hfdea_tr_event event;      /* what stopped the run (event.code 0: nothing) */
  hfdea_tr_watch watch;      /* the states of the last history rows      */
  double wall_start;
  int status;
  double *x_ref;             /* static state at t = 0 (plots) */
  hfdea_fields fields;       /* VTK snapshots                 */
  /* position in the protocol: what a checkpoint saves */
  int b;                     /* breakpoint being approached             */
  long k_out;                /* next history time k_out * interval      */
  int k_field;               /* next output.fields time                 */
  long k_ck;                 /* next checkpoint time k_ck * interval    */
  double t;                  /* s, time reached                         */
  char *scenario_text;       /* resolved scenario (checkpoints)         */
  size_t scenario_length;
  hfdea_checkpoint resume;   /* the checkpoint resumed from (resumed)   */
  int resumed;
  int started;               /* the outputs are open and the run under way */
  long checkpoints_written;
  hfdea_settle settle;       /* the dwell being approached (settle.h)   */
  long unsettled;            /* steady rows not settled (settle_report) */
  double worst_settling, worst_level; /* the largest measure, its level (V) */
  double q_now, q_time;      /* settling quantity last observed, at s   */
} transient_run;


static double capacitance_of(const transient_run *r, const hfdea_observables *o) {
  return fabs(o->voltage) > 0.0 ? o->charge / o->voltage : r->ref.capacitance;
}

/* The quantity whose settling steady.csv reports: the axial strain, or the
 * holding force relative to its 0 V value when the length is held. */
static double settle_quantity(const transient_run *r, const hfdea_observables *o,
                              const double strain[4]) {
  if (!r->s->load.fixed_length) return strain[0];
  return r->ref.obs.hold_force != 0.0 ? o->hold_force / r->ref.obs.hold_force : o->hold_force;
}

/* Observe the state now and keep its settling quantity (q_now at q_time). */
static int observe(transient_run *r, hfdea_transient_observables *t, double e[4]) {
  HFDEA_CALL(hfdea_transient_observe(r->tr, t));
  hfdea_strains(&r->ref.obs, &t->o, e);
  r->q_now = settle_quantity(r, &t->o, e);
  r->q_time = t->time;
  return HFDEA_OK;
}

/* The settling quantity at the current time (observed once per time). */
static int quantity_now(transient_run *r, double *q) {
  if (r->q_time != r->t) {
    hfdea_transient_observables t;
    double e[4];
    HFDEA_CALL(observe(r, &t, e));
  }
  *q = r->q_now;
  return HFDEA_OK;
}

/* Start of the dwell that ends at breakpoint b (s). */
static double dwell_start(const hfdea_breakpoint *bp, int b) { return b > 0 ? bp[b - 1].t : 0.0; }

static int write_history(transient_run *r) {
  hfdea_transient_observables t;
  double e[4];
  HFDEA_CALL(observe(r, &t, e));
  /* (the last value is written only with resistive electrodes: history_count) */
  const double row[N_HISTORY + 1] = {t.time, t.source_voltage, t.o.voltage, e[0], e[1], e[2],
                                     e[3], t.o.length, t.mass_velocity, t.o.charge, t.current,
                                     capacitance_of(r, &t.o), t.o.max_field, t.o.clamp_force,
                                     t.o.hold_force, t.o.lumen_pressure, t.o.far_voltage};
  HFDEA_CALL(hfdea_out_table_row(r->history, row, NULL));
  r->history_rows++;
  r->history_t = t.time;
  memcpy(r->history_strain, e, sizeof r->history_strain);
  r->history_observed = 1;
  hfdea_console_final(r->con, t.time, t.source_voltage, e);
  hfdea_tr_watch_push(&r->watch, r->tr, t.time, t.source_voltage, t.o.voltage, e);
  return HFDEA_OK;
}

/* A console line: the state now (a dwell's end, with the dwell's level, or
 * a breakpoint, level NaN: the source voltage). */
static int state_line(transient_run *r, double level) {
  hfdea_transient_observables t;
  HFDEA_CALL(hfdea_transient_observe(r->tr, &t));
  double e[4];
  char axial[32];
  hfdea_strains(&r->ref.obs, &t.o, e);
  hfdea_console_line(r->con, "t = %10.6g s  %10.6g V  axial strain %s  wall %.1f s", t.time,
                     isfinite(level) ? level : t.source_voltage,
                     hfdea_console_percent(axial, sizeof axial, e[0]),
                     hfdea_wall_clock() - r->wall_start);
  r->line_t = t.time;
  return HFDEA_OK;
}

static int write_steady(transient_run *r, double level) {
  hfdea_transient_observables t;
  double e[4];
  HFDEA_CALL(observe(r, &t, e));
  double row[HFDEA_STEADY_COLUMNS];
  hfdea_steady_row(&r->ref, &t.o, capacitance_of(r, &t.o), r->s->load.fixed_length, 0,
                   hfdea_settle_measure(&r->settle, r->q_now), row);
  row[0] = level; /* the source level of the dwell */
  HFDEA_CALL(hfdea_out_table_row(r->steady, row, NULL));
  r->steady_rows++;
  return HFDEA_OK;
}

static void progress(transient_run *r, double t, double t_end) {
  if (!hfdea_console_shows_progress(r->con)) return;
  hfdea_transient_stats st;
  hfdea_transient_get_stats(r->tr, &st);
  hfdea_console_progress(r->con, t / t_end, 0, "t = %.4g / %.4g s  steps %ld", t, t_end,
                         st.steps);
}

/* The static state at V_s(0): the loaded reference, then the voltage. */
static int initial_state(transient_run *r) {
  HFDEA_CALL(hfdea_loaded_reference(r->eq, r->s, &r->ref));
  hfdea_console_reference(r->con, r->s, r->ref.obs.length, r->ref.hanging_mass);
  const double V0 = hfdea_source_voltage(r->source, 0.0);
  if (V0 == 0.0) return HFDEA_OK;
  hfdea_path p = {.from = r->ref.control, .to = r->ref.control};
  p.to.voltage = V0;
  hfdea_observables o;
  double s_good, s_bad;
  char why[512] = "";
  int rc = hfdea_follow(r->eq, &p, &o, &s_good, &s_bad, why, sizeof why);
  if (rc != HFDEA_OK)
    HFDEA_ERROR(rc, "no static equilibrium at the initial voltage %g V (last converged %g V): %s",
                V0, s_good * V0, why);
  return HFDEA_OK;
}

static int snapshot(transient_run *r, double t) {
  return hfdea_fields_snapshot(&r->fields, r->s, r->rd, hfdea_equilibrium_model(r->eq),
                               hfdea_transient_static_state(r->tr), t);
}

/* Sample the settling quantity if the time is in the window of the dwell
 * [t0, t1]. */
static int settle_sample(transient_run *r, double t0, double t1) {
  if (r->t < hfdea_settle_window(t0, t1) - OUTPUT_TIME_TOL * (t1 - t0)) return HFDEA_OK;
  double q = 0.0; /* set by quantity_now (gcc -O3 cannot see it through HFDEA_CALL) */
  HFDEA_CALL(quantity_now(r, &q));
  hfdea_settle_add(&r->settle, t0, t1, r->t, q);
  return HFDEA_OK;
}

/* Write <dir>/checkpoint: the state at the current time (just restarted)
 * and the position in the protocol and in the output files. */
static int write_checkpoint(transient_run *r) {
  /* a run without files restarts at the same times (the same results) and
   * saves nothing */
  if (!hfdea_rundir_has_files(r->rd)) return HFDEA_OK;
  char path[HFDEA_PATH_LEN + 32];
  HFDEA_CALL(hfdea_rundir_claim(r->rd, HFDEA_FILE_CHECKPOINT, path, sizeof path));
  double t;
  const double *y, *yp;
  HFDEA_CALL(hfdea_transient_get_state(r->tr, &t, &y, &yp));
  hfdea_checkpoint c = {
      .scenario = r->scenario_text,
      .scenario_length = r->scenario_length,
      .n_state = (long)hfdea_transient_size(r->tr),
      .t = t,
      .breakpoint = r->b,
      .next_output = r->k_out,
      .next_field = r->k_field,
      .next_checkpoint = r->k_ck,
      .history_rows = r->history_rows,
      .history_t = r->history_t,
      .steady_rows = r->steady_rows,
      .settle = {r->settle.start, r->settle.low, r->settle.high},
      .n_fields = r->fields.n,
      .field_stamps = r->fields.stamps,
      /* the writer only reads the arrays */
      .y = (double *)y,
      .yp = (double *)yp};
  hfdea_transient_get_stats(r->tr, &c.stats);
  HFDEA_CALL(hfdea_checkpoint_write(path, &c));
  r->checkpoints_written++;
  return HFDEA_OK;
}

/* Breakpoint B is reached: the dwell's steady row and snapshot, the console
 * line (every dwell; without dwells, segments SEGMENT_LINES apart), the jump.
 *   dwells  in  1 if the protocol has dwells */
static int at_breakpoint(transient_run *r, const hfdea_breakpoint *B, int dwells, int last,
                         double t_end) {
  if (B->dwell_end) {
    HFDEA_CALL(write_steady(r, B->level));
    if (r->s->output.fields == HFDEA_FIELDS_STEPS) HFDEA_CALL(snapshot(r, r->t));
    HFDEA_CALL(state_line(r, B->level));
  } else if (!dwells && (last || r->t - r->line_t >= t_end / SEGMENT_LINES)) {
    HFDEA_CALL(state_line(r, NAN));
  }
  if (B->jump) HFDEA_CALL(hfdea_transient_reinit_jump(r->tr));
  return HFDEA_OK;
}

/* Integrate the protocol from the current position (t = 0, or a checkpoint).
 * The segments end at breakpoints and, with output.checkpoint_interval, at
 * every checkpoint time, where the integrator is restarted and the
 * checkpoint written: a resumed run restarts at the same times from the same
 * state, so it repeats the uninterrupted run exactly. */
static int integrate(transient_run *r) {
  const hfdea_scenario *s = r->s;
  const hfdea_breakpoint *bp;
  const int nbp = hfdea_source_breakpoints(r->source, &bp);
  const double dt = s->output.history_interval, t_end = hfdea_source_end(r->source);
  const double ci = s->output.checkpoint_interval;
  const int timed = s->output.fields == HFDEA_FIELDS_TIMES;
  int dwells = 0;
  for (int i = 0; i < nbp; i++) dwells |= bp[i].dwell_end;
  hfdea_console_task(r->con);
  if (!r->resumed) {
    r->b = 0;
    r->k_out = 1;
    r->k_field = 0;
    r->k_ck = 1;
    r->t = 0.0;
    HFDEA_CALL(write_history(r));
    hfdea_settle_begin(&r->settle, r->q_now);
  }
  while (r->b < nbp) {
    const hfdea_breakpoint *B = &bp[r->b];
    const double t0 = dwell_start(bp, r->b);
    const double t_ck = ci > 0.0 ? (double)r->k_ck * ci : INFINITY;
    const double seg_end = fmin(B->t, t_ck);
    HFDEA_CALL(hfdea_transient_set_stop(r->tr, seg_end));
    while (r->t < seg_end) {
      const double next = (double)r->k_out * dt;
      double tout = fmin(next, seg_end);
      if (B->dwell_end) tout = fmin(tout, hfdea_settle_next_sample(t0, B->t, r->t));
      const int field_due = timed && r->k_field < s->output.n_field_times &&
                            s->output.field_times[r->k_field] <= tout;
      if (field_due) tout = s->output.field_times[r->k_field];
      int rc = hfdea_transient_advance(r->tr, tout, &r->t);
      if (rc != HFDEA_OK) {
        char message[sizeof r->event.message];
        snprintf(message, sizeof message, "%s", hfdea_error_message());
        hfdea_error_clear();
        hfdea_tr_event_record(&r->event, r->tr, &r->ref, rc, r->t, message);
        /* the state where it stopped, if it can still be evaluated (a
         * collapsed wall may not be); the event alone is reported */
        if (r->t > r->history_t) write_history(r);
        hfdea_error_clear();
        if (r->history_observed)
          hfdea_tr_event_strains(&r->event, r->history_t, r->history_strain);
        /* a collapse that ran on past the instability: the first row past
         * it is the event, the last stable row the final state (F18) */
        if (hfdea_tr_event_locate(&r->event, &r->watch, r->tr) && r->event.past.has_stable) {
          const hfdea_tr_watch_row *w = &r->event.past.last_stable;
          hfdea_console_final(r->con, w->t, w->source_V, w->strain);
        }
        return HFDEA_RECORD(r->event.code, "%s", r->event.message);
      }
      if (field_due && r->t >= tout) {
        HFDEA_CALL(snapshot(r, r->t));
        r->k_field++;
      }
      if (r->t >= next - OUTPUT_TIME_TOL * dt) {
        HFDEA_CALL(write_history(r));
        r->k_out++;
      }
      if (B->dwell_end) HFDEA_CALL(settle_sample(r, t0, B->t));
      progress(r, r->t, t_end);
      HFDEA_CALL(hfdea_console_check_cancel(r->con, "at t = %.6g s", r->t));
    }
    if (r->t >= B->t) {
      HFDEA_CALL(at_breakpoint(r, B, dwells, r->b == nbp - 1, t_end));
      r->b++;
      double q = 0.0;
      HFDEA_CALL(quantity_now(r, &q));
      hfdea_settle_begin(&r->settle, q); /* the next dwell starts here */
    }
    if (r->t >= t_ck) {
      r->k_ck++;
      HFDEA_CALL(hfdea_transient_restart(r->tr));
      HFDEA_CALL(write_checkpoint(r));
    }
  }
  hfdea_console_progress_end(r->con);
  if (s->output.fields == HFDEA_FIELDS_END || (timed && s->output.fields_end))
    HFDEA_CALL(snapshot(r, r->t));
  return HFDEA_OK;
}

/* Count the dwells of steady.csv that did not settle (all of them, also
 * those before a resume) and say so in one warning. */
static void settle_report(transient_run *r) {
  hfdea_table t;
  r->worst_settling = 0.0;
  if (hfdea_rundir_read_table(r->rd, HFDEA_FILE_STEADY, &t) != HFDEA_OK) {
    hfdea_error_clear(); /* the table was just written: nothing to add */
    return;
  }
  const int cm = hfdea_table_column(&t, HFDEA_COL_SETTLING_MEASURE), cv = hfdea_table_column(&t, "voltage_V");
  for (int i = 0; cm >= 0 && cv >= 0 && i < t.n_rows; i++) {
    const double m = t.data[(size_t)i * t.n_columns + cm];
    if (!(m <= HFDEA_SETTLE_THRESHOLD)) r->unsettled++;
    if (m > r->worst_settling) {
      r->worst_settling = m;
      r->worst_level = t.data[(size_t)i * t.n_columns + cv];
    }
  }
  if (r->unsettled > 0)
    hfdea_console_warning(r->con, "%ld of %d dwells ended before the response settled "
                          "(steady.csv: settled 0; worst settling_measure %.3g at %.6g V, "
                          "settled means <= %g): those rows are not equilibria; lengthen "
                          "protocol.dwell", r->unsettled, t.n_rows, r->worst_settling,
                          r->worst_level, HFDEA_SETTLE_THRESHOLD);
  hfdea_table_free(&t);
}

/* The event the run ended on, for the plots: at its time, and at the source
 * voltage then on the steady plots. */
static hfdea_study_event plot_event(const transient_run *r) {
  hfdea_study_event ev = {NULL, NAN, 0.0, NAN};
  if (!r->event.code || !r->started) return ev;
  ev.label = hfdea_tr_event_label(&r->event);
  ev.time_s = r->event.time_s;
  if (r->source) ev.voltage_V = hfdea_source_voltage(r->source, r->event.time_s);
  return ev;
}

static int write_summary(FILE *f, void *ctx) {
  transient_run *r = ctx;
  hfdea_json j;
  hfdea_json_begin(&j, f);
  hfdea_summary_common(&j, r->s, &r->ref, r->status);
  hfdea_json_key(&j, "rows");
  hfdea_json_object(&j);
  hfdea_json_key(&j, "history");
  hfdea_json_integer(&j, r->history_rows);
  hfdea_json_key(&j, "steady");
  hfdea_json_integer(&j, r->steady_rows);
  /* history.csv keeps what was computed; rows from here on are a collapse */
  hfdea_json_key(&j, "history_past_instability_from_s");
  hfdea_json_number(&j, r->event.has_past ? r->event.past.first.t : NAN);
  hfdea_json_close_object(&j);
  hfdea_json_key(&j, "settling");
  hfdea_json_object(&j);
  hfdea_json_key(&j, "threshold");
  hfdea_json_number(&j, HFDEA_SETTLE_THRESHOLD);
  hfdea_json_key(&j, "unsettled_dwells");
  hfdea_json_integer(&j, r->unsettled);
  hfdea_json_key(&j, "worst_measure");
  hfdea_json_number(&j, r->worst_settling);
  hfdea_json_close_object(&j);
  hfdea_json_key(&j, "solver");
  hfdea_json_object(&j);
  if (r->tr) {
    hfdea_transient_stats st;
    hfdea_transient_get_stats(r->tr, &st);
    hfdea_json_key(&j, "integrator");
    hfdea_json_string(&j, "IDA (variable-order BDF) with KLU");
    hfdea_json_key(&j, "state_size");
    hfdea_json_integer(&j, st.n_state);
    hfdea_json_key(&j, "jacobian_nonzeros");
    hfdea_json_integer(&j, st.nnz);
    hfdea_json_key(&j, "steps");
    hfdea_json_integer(&j, st.steps);
    hfdea_json_key(&j, "residual_evaluations");
    hfdea_json_integer(&j, st.residual_evals);
    hfdea_json_key(&j, "jacobian_evaluations");
    hfdea_json_integer(&j, st.jacobian_evals);
    hfdea_json_key(&j, "nonlinear_iterations");
    hfdea_json_integer(&j, st.nonlinear_iterations);
    hfdea_json_key(&j, "nonlinear_failures");
    hfdea_json_integer(&j, st.nonlinear_failures);
    hfdea_json_key(&j, "error_test_failures");
    hfdea_json_integer(&j, st.error_test_failures);
    hfdea_json_key(&j, "residual_seconds");
    hfdea_json_number(&j, st.residual_seconds);
    hfdea_json_key(&j, "jacobian_seconds");
    hfdea_json_number(&j, st.jacobian_seconds);
    hfdea_json_key(&j, "integration_seconds");
    hfdea_json_number(&j, st.wall_seconds);
  }
  hfdea_json_key(&j, "wall_seconds");
  hfdea_json_number(&j, hfdea_wall_clock() - r->wall_start);
  hfdea_json_close_object(&j);
  if (r->s->output.checkpoint_interval > 0.0) {
    hfdea_json_key(&j, "checkpoints");
    hfdea_json_object(&j);
    hfdea_json_key(&j, "interval_s");
    hfdea_json_number(&j, r->s->output.checkpoint_interval);
    hfdea_json_key(&j, "resumed_from_s");
    if (r->resumed) hfdea_json_number(&j, r->resume.t);
    else hfdea_json_null(&j);
    hfdea_json_close_object(&j);
  }
  hfdea_json_key(&j, "events");
  hfdea_json_array(&j);
  if (r->event.code) hfdea_tr_event_json(&j, &r->event);
  hfdea_json_close_array(&j);
  hfdea_console_json_warnings(&j, r->con, r->first_warning);
  hfdea_compare_summary(&j, r->s, r->rd);
  if (r->history_rows > 1) hfdea_response_summary(&j, r->s, r->rd, r->ref.hanging_mass);
  int rc = hfdea_summary_scenario(&j, r->s);
  hfdea_json_end(&j);
  return rc == HFDEA_OK && !ferror(f) ? HFDEA_OK : HFDEA_ERR_IO;
}

/* The field snapshots written before the checkpoint, and the collections
 * listing just those. */
static int resume_fields(transient_run *r) {
  return hfdea_fields_restore(&r->fields, r->s, r->rd, (int)r->resume.n_fields,
                              r->resume.field_stamps);
}

/* Put the checkpointed state and position into the run. */
static int resume_state(transient_run *r) {
  const hfdea_checkpoint *c = &r->resume;
  const hfdea_breakpoint *bp;
  const int nbp = hfdea_source_breakpoints(r->source, &bp);
  if (c->n_state != (long)hfdea_transient_size(r->tr) || c->breakpoint > nbp ||
      c->next_field > r->s->output.n_field_times)
    /* exit2: resume-checkpoint (tests/robustness/test_checkpoint.c) */
    HFDEA_ERROR(HFDEA_ERR_INPUT,
                "%s/%s: the checkpoint does not fit this model (state of %ld values, the model "
                "has %ld; breakpoint %ld of %d)", hfdea_rundir_dir(r->rd), HFDEA_FILE_CHECKPOINT,
                c->n_state,
                (long)hfdea_transient_size(r->tr), c->breakpoint, nbp);
  HFDEA_CALL(hfdea_transient_set_state(r->tr, c->t, c->y, c->yp, &c->stats));
  r->t = c->t;
  r->b = (int)c->breakpoint;
  r->k_out = c->next_output;
  r->k_field = (int)c->next_field;
  r->k_ck = c->next_checkpoint;
  r->history_rows = c->history_rows;
  r->history_t = c->history_t;
  r->steady_rows = c->steady_rows;
  r->line_t = c->t;
  r->settle = (hfdea_settle){c->settle[0], c->settle[1], c->settle[2]};
  r->q_time = NAN;
  HFDEA_CALL(resume_fields(r));
  return HFDEA_OK;
}

/* Read <dir>/checkpoint and check it belongs to this scenario, before
 * anything is computed or written. */
static int load_checkpoint(transient_run *r) {
  char path[HFDEA_PATH_LEN + 32];
  HFDEA_CALL(hfdea_rundir_path(r->rd, HFDEA_FILE_CHECKPOINT, path, sizeof path));
  HFDEA_CALL(hfdea_checkpoint_read(path, &r->resume));
  HFDEA_CALL(hfdea_checkpoint_match(&r->resume, path, r->scenario_text, r->scenario_length));
  r->resumed = 1;
  return HFDEA_OK;
}

static int run(transient_run *r) {
  const hfdea_scenario *s = r->s;
  HFDEA_CALL(hfdea_study_can_run(s, HFDEA_STUDY_TRANSIENT));
  if (s->output.checkpoint_interval > 0.0 || r->opt->resume)
    HFDEA_CALL(hfdea_checkpoint_scenario_text(s, &r->scenario_text, &r->scenario_length));
  if (r->opt->resume) HFDEA_CALL(load_checkpoint(r));
  HFDEA_CALL(hfdea_source_create(&s->protocol, &r->source));
  const hfdea_breakpoint *bp;
  char too_big[HFDEA_CONSOLE_TEXT];
  if (hfdea_history_warning(too_big, sizeof too_big, s->output.history_interval,
                            hfdea_source_end(r->source), hfdea_source_breakpoints(r->source, &bp)))
    hfdea_console_warning(r->con, "%s", too_big);
  HFDEA_CALL(hfdea_equilibrium_create(s, &r->eq));
  HFDEA_CALL(initial_state(r));
  hfdea_model *m = hfdea_equilibrium_model(r->eq);
  const hfdea_transient_params prm = {
      .control = r->ref.control,
      .rtol = s->solver.rtol,
      .atol = s->solver.atol,
      .max_step = s->solver.max_step,
      .series_resistance = s->electrodes.series_resistance,
      .leakage_rate = s->electrodes.leakage_conductivity /
                      (HFDEA_EPSILON0 * s->material.relative_permittivity),
      .breakdown_field = s->material.breakdown_field,
      .source = hfdea_source_callback,
      .source_ctx = r->source};
  r->x_ref = malloc(sizeof(double) * (size_t)m->n);
  if (!r->x_ref) HFDEA_ERROR(HFDEA_ERR_MEMORY, "initial state");
  memcpy(r->x_ref, hfdea_equilibrium_state(r->eq), sizeof(double) * (size_t)m->n);
  HFDEA_CALL(hfdea_transient_create(m, r->x_ref, 0.0, &prm, &r->tr));
  HFDEA_CALL(hfdea_tr_watch_init(&r->watch, hfdea_transient_size(r->tr)));
  const hfdea_table_spec history_spec = {history_columns, history_units, history_count(s), -1};
  /* steady.csv has a row per dwell: a protocol without dwells (ramp, sine,
   * table) writes none, rather than a header alone (review F13) */
  int dwells = 0;
  for (int i = 0, nbp = hfdea_source_breakpoints(r->source, &bp); i < nbp; i++)
    dwells |= bp[i].dwell_end;
  if (r->resumed) {
    HFDEA_CALL(resume_state(r));
    HFDEA_CALL(hfdea_rundir_table_resume(r->rd, HFDEA_FILE_HISTORY, &history_spec,
                                         r->history_rows, &r->history));
    if (dwells)
      HFDEA_CALL(hfdea_rundir_table_resume(r->rd, HFDEA_FILE_STEADY, &hfdea_steady_spec,
                                           r->steady_rows, &r->steady));
  } else {
    HFDEA_CALL(hfdea_rundir_table_open(r->rd, HFDEA_FILE_HISTORY, &history_spec,
                                       HFDEA_TABLE_STREAM, &r->history));
    if (dwells)
      HFDEA_CALL(hfdea_rundir_table_open(r->rd, HFDEA_FILE_STEADY, &hfdea_steady_spec,
                                         HFDEA_TABLE_STREAM, &r->steady));
  }
  r->started = 1;
  HFDEA_CALL(integrate(r));
  return HFDEA_OK;
}

int hfdea_study_transient(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                          const hfdea_run_options *opt) {
  transient_run r = {.s = s, .opt = opt, .rd = rd, .con = con,
                     .first_warning = con->n_warnings};
  r.wall_start = hfdea_wall_clock();
  int rc = run(&r);
  if ((rc == HFDEA_ERR_SOLVER || rc == HFDEA_ERR_PHYSICS || rc == HFDEA_ERR_CANCELLED) &&
      !r.event.code)
    /* stopped before the integration (the initial equilibrium): the
     * summary names the event all the same */
    hfdea_tr_event_record(&r.event, NULL, &r.ref, rc, r.t, hfdea_error_message());
  if (r.event.code) {
    hfdea_console_event(con, hfdea_tr_event_type(&r.event), r.event.message);
  }
  int crc = hfdea_rundir_table_close(rd, &r.history, HFDEA_OK);
  crc = hfdea_rundir_table_close(rd, &r.steady, crc);
  if (rc == HFDEA_OK) rc = crc;
  r.status = hfdea_status_exit_code(rc);
  /* a resume refused before it started leaves the directory as it was */
  const int report = !r.resumed || r.started;
  if (report && r.steady_rows > 0) settle_report(&r);
  if (report && hfdea_study_plots_wanted(s, rd) && r.history_rows > 1) {
    const hfdea_study_event ev = plot_event(&r);
    hfdea_study_plot_warn(con, hfdea_study_plot_history(s, rd, &ev));
    if (r.steady_rows > 0) hfdea_study_plot_warn(con, hfdea_study_plot_steady(s, rd, &ev));
    hfdea_study_plot_warn(con, hfdea_study_plot_response(s, rd, r.ref.hanging_mass));
    if (r.tr && r.x_ref) {
      hfdea_transient_observables o;
      if (hfdea_transient_observe(r.tr, &o) == HFDEA_OK)
        hfdea_study_plot_warn(con, hfdea_study_plot_section(
            s, rd, hfdea_equilibrium_model(r.eq), r.x_ref, hfdea_transient_static_state(r.tr),
            o.o.voltage));
    }
  }
  int src = HFDEA_OK;
  if (r.eq && report) src = hfdea_rundir_write(rd, HFDEA_FILE_SUMMARY, write_summary, &r);
  hfdea_transient_free(&r.tr);
  hfdea_tr_watch_free(&r.watch);
  free(r.x_ref);
  free(r.scenario_text);
  hfdea_checkpoint_release(&r.resume);
  hfdea_fields_release(&r.fields);
  hfdea_equilibrium_free(&r.eq);
  hfdea_source_free(&r.source);
  if (rc != HFDEA_OK) return rc;
  HFDEA_CALL(src);
  return HFDEA_OK;
}
