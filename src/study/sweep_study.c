/* Sweep study: the inner study (static or transient) at every point of the
 * sweep's space (one key's values, a grid, a list of points, a Latin
 * hypercube; src/scenario/sweep_space.h), each in its own folder
 * <dir>/sweep-NNN/ (a run directory of its own, listed in the sweep's
 * manifest before any point runs).  A point that pulls in, breaks down or
 * fails is an outcome like any other (sweep_impl.h): the sweep goes on, and
 * ends with
 *   points.csv    one row per point: swept values, status, design quantities
 *   sweep.csv     every steady row of every point
 *   summary.json  the sweep's definition, per-status counts, timings, the
 *                 resolved scenario
 *   plots/        the sweep's figures
 * Exit 0 when the sweep ran (whatever its points' statuses); exit 3 only when
 * no point reached a single level.
 *
 * The points run through study/points.h: here one after the other, in a
 * pool of --jobs worker processes, or on MPI ranks; this process (rank 0)
 * writes the sweep's own files from the gathered outcomes, in point order,
 * so they are the same bytes however the points ran.  --resume keeps the
 * points whose folder finished and runs the others. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "output/schema.h"
#include "study/points.h"
#include "study/sweep_impl.h"

enum { NAME_LEN = 32, TEXT_LEN = 512, FAILED_LISTED = 20 };

/* What the sweep knows while its points come in (progress) and after. */
typedef struct sweep_run {
  hfdea_sweep_ctx point;        /* first: the points' context              */
  hfdea_console *con;
  int n, done, ran_now;         /* points; arrived; of those, run (not kept) */
  double start;                 /* s, wall clock                            */
  int jobs, ranks;
  double wall_seconds;
  int count[HFDEA_POINT_STATUSES];
  int kept, not_located;
  hfdea_sweep_outcome *out;     /* n outcomes (after the gather)           */
  int status;                   /* exit status recorded in summary.json    */
} sweep_run;

/* One line per point as it arrives: its values, its outcome, the ETA. */
static void point_done(void *ctx, int i, const hfdea_point_result *r) {
  sweep_run *sw = ctx;
  hfdea_sweep_outcome o;
  hfdea_sweep_outcome_of(r, &o);
  sw->done++;
  if (!o.kept) sw->ran_now++;
  char values[TEXT_LEN], what[TEXT_LEN], eta[64] = "";
  hfdea_sweep_point_text(sw->point.s, i, 0, values, sizeof values);
  const double elapsed = hfdea_wall_clock() - sw->start;
  if (sw->ran_now > 0 && sw->done < sw->n)
    snprintf(eta, sizeof eta, "  ETA %.0f s", elapsed / sw->ran_now * (sw->n - sw->done));
  if (o.kept)
    snprintf(what, sizeof what, "%s (kept from the interrupted run)",
             hfdea_point_status_name(o.status));
  else if (o.status == HFDEA_POINT_PULLIN && o.value[HFDEA_PV_LOCATED] == 1.0)
    snprintf(what, sizeof what, "pullin at %.6g V", o.value[HFDEA_PV_VOLTAGE]);
  else if (o.status == HFDEA_POINT_FAILED && o.message[0])
    snprintf(what, sizeof what, "failed: %.300s", o.message);
  else if (o.status == HFDEA_POINT_PULLIN && strstr(o.message, HFDEA_SWEEP_NOT_LOCATED) == o.message)
    snprintf(what, sizeof what, "pullin, %.300s", o.message);
  else
    snprintf(what, sizeof what, "%s", hfdea_point_status_name(o.status));
  hfdea_console_line(sw->con, "point %d/%d (%d done)  %s: %s  [%.2f s]%s", i + 1, sw->n,
                     sw->done, values, what, o.value[HFDEA_PV_SECONDS], eta);
  hfdea_console_progress(sw->con, (double)sw->done / sw->n, 1, "point %d/%d", sw->done, sw->n);
}

/* The points engine's stop check: the caller's cancel flag or progress
 * callback (points.h: no point starts after it, busy workers are killed). */
static int sweep_stop(void *ctx) {
  const sweep_run *sw = ctx;
  return hfdea_console_cancelled(sw->con);
}

/* ---- summary.json ---------------------------------------------------------- */

static void write_definition(hfdea_json *j, const hfdea_scenario *s) {
  static const char *const forms[] = {"values", "grid", "points", "sample"};
  hfdea_json_key(j, "sweep");
  hfdea_json_object(j);
  hfdea_json_key(j, "form");
  hfdea_json_string(j, forms[hfdea_sweep_get_form(s)]);
  hfdea_json_key(j, "keys");
  hfdea_json_array(j);
  for (int k = 0; k < hfdea_sweep_key_count(s); k++) hfdea_json_string(j, hfdea_sweep_key(s, k));
  hfdea_json_close_array(j);
  hfdea_json_key(j, "points");
  hfdea_json_integer(j, hfdea_sweep_point_count(s));
  hfdea_json_key(j, "inner_study");
  hfdea_json_string(j, hfdea_study_name(s->sweep.inner_study));
  hfdea_json_key(j, "pullin_tolerance");
  hfdea_json_number(j, s->sweep.pullin_tolerance);
  hfdea_json_close_object(j);
}

/* The points of status st with a message (the first FAILED_LISTED): a
 * failed point's reason, why a pull-in was not located. */
static void write_listed(hfdea_json *j, const sweep_run *sw, const char *key,
                         hfdea_point_status st) {
  hfdea_json_key(j, key);
  hfdea_json_array(j);
  for (int i = 0, listed = 0; i < sw->n && listed < FAILED_LISTED; i++) {
    const hfdea_sweep_outcome *o = &sw->out[i];
    if (o->status != st) continue;
    if (st == HFDEA_POINT_PULLIN && (o->value[HFDEA_PV_LOCATED] == 1.0 || !o->message[0]))
      continue;
    listed++;
    hfdea_json_object(j);
    hfdea_json_key(j, "point");
    hfdea_json_integer(j, i + 1);
    hfdea_json_key(j, "message");
    hfdea_json_string(j, sw->out[i].kept ? "(kept from the interrupted run: see its folder)"
                                         : sw->out[i].message);
    hfdea_json_close_object(j);
  }
  hfdea_json_close_array(j);
}

static void write_statuses(hfdea_json *j, const sweep_run *sw) {
  hfdea_json_key(j, "statuses");
  hfdea_json_object(j);
  for (int st = 0; st < HFDEA_POINT_STATUSES; st++) {
    hfdea_json_key(j, hfdea_point_status_name((hfdea_point_status)st));
    hfdea_json_integer(j, sw->count[st]);
  }
  hfdea_json_close_object(j);
  hfdea_json_key(j, "pullin_not_located");
  hfdea_json_integer(j, sw->not_located);
  hfdea_json_key(j, "kept_from_interrupted_run");
  hfdea_json_integer(j, sw->kept);
  write_listed(j, sw, "failed_points", HFDEA_POINT_FAILED);
  write_listed(j, sw, "pullin_not_located_points", HFDEA_POINT_PULLIN);
}

static void write_timings(hfdea_json *j, const sweep_run *sw) {
  double total = 0.0, longest = 0.0;
  for (int i = 0; i < sw->n; i++) {
    const double t = sw->out[i].value[HFDEA_PV_SECONDS];
    if (sw->out[i].kept || !isfinite(t)) continue;
    total += t;
    longest = fmax(longest, t);
  }
  hfdea_json_key(j, "timings");
  hfdea_json_object(j);
  hfdea_json_key(j, "wall_seconds");
  hfdea_json_number(j, sw->wall_seconds);
  hfdea_json_key(j, "point_seconds_total");
  hfdea_json_number(j, total);
  hfdea_json_key(j, "point_seconds_max");
  hfdea_json_number(j, longest);
  hfdea_json_key(j, "jobs");
  hfdea_json_integer(j, sw->jobs);
  hfdea_json_key(j, "mpi_ranks");
  hfdea_json_integer(j, sw->ranks);
  hfdea_json_close_object(j);
}

static int write_summary(FILE *f, void *ctx) {
  const sweep_run *sw = ctx;
  const hfdea_scenario *s = sw->point.s;
  hfdea_json j;
  hfdea_json_begin(&j, f);
  hfdea_json_key(&j, "hfdea_version");
  hfdea_json_string(&j, hfdea_version());
  hfdea_json_key(&j, "study");
  hfdea_json_string(&j, hfdea_study_name(s->study));
  hfdea_json_key(&j, "model");
  hfdea_json_string(&j, hfdea_model_name(s->model));
  hfdea_json_key(&j, "exit_status");
  hfdea_json_integer(&j, sw->status);
  write_definition(&j, s);
  write_statuses(&j, sw);
  write_timings(&j, sw);
  hfdea_json_key(&j, "tables");
  hfdea_json_object(&j);
  hfdea_json_key(&j, "points");
  hfdea_json_string(&j, HFDEA_FILE_POINTS);
  hfdea_json_key(&j, "levels");
  hfdea_json_string(&j, HFDEA_FILE_SWEEP);
  hfdea_json_close_object(&j);
  hfdea_console_json_warnings(&j, sw->con, 0);
  const int rc = hfdea_summary_scenario(&j, s);
  hfdea_json_end(&j);
  return rc == HFDEA_OK && !ferror(f) ? HFDEA_OK : HFDEA_ERR_IO;
}

/* ---- the study --------------------------------------------------------------- */

/* Every point's folder listed in the manifest before any is made. */
static int list_folders(hfdea_rundir *rd, int n) {
  if (!hfdea_rundir_writes(rd)) return HFDEA_OK;
  char(*names)[NAME_LEN] = malloc(sizeof *names * (size_t)n);
  const char **ptr = malloc(sizeof *ptr * (size_t)n);
  if (!names || !ptr) {
    free(names);
    free(ptr);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "%d point folders", n);
  }
  for (int i = 0; i < n; i++) {
    snprintf(names[i], sizeof names[i], HFDEA_SWEEP_POINT_FORMAT, i + 1);
    ptr[i] = names[i];
  }
  const int rc = hfdea_rundir_add_runs(rd, ptr, n);
  free(names);
  free(ptr);
  return rc;
}

/* Rank 0: the outcomes counted, the tables, the plots, the summary.  The
 * sweep's status: HFDEA_OK when some point reached a level. */
static int finish(sweep_run *sw, hfdea_rundir *rd, const hfdea_point_result *res) {
  const hfdea_scenario *s = sw->point.s;
  int with_rows = 0, first_failed = -1;
  for (int i = 0; i < sw->n; i++) {
    hfdea_sweep_outcome_of(&res[i], &sw->out[i]);
    const hfdea_sweep_outcome *o = &sw->out[i];
    sw->count[o->status]++;
    sw->kept += o->kept;
    sw->not_located += o->status == HFDEA_POINT_PULLIN && o->value[HFDEA_PV_LOCATED] != 1.0 &&
                       s->sweep.inner_study == HFDEA_STUDY_STATIC;
    with_rows += o->n_rows > 0;
    if (first_failed < 0 && o->n_rows == 0) first_failed = i;
  }
  hfdea_sweep_values t;
  int rc = hfdea_sweep_values_build(s, sw->out, sw->n, &t);
  if (rc == HFDEA_OK) rc = hfdea_sweep_write_points(s, rd, sw->out, &t);
  if (rc == HFDEA_OK) rc = hfdea_sweep_write_levels(s, rd, sw->out, sw->n);
  if (rc == HFDEA_OK && hfdea_study_plots_wanted(s, rd) && with_rows > 1) {
    /* the one-key form's figures from sweep.csv (Fig. 8), the maps of any form */
    if (s->sweep.parameter[0]) hfdea_study_plot_warn(sw->con, hfdea_study_plot_sweep(s, rd));
    hfdea_study_plot_warn(sw->con, hfdea_sweep_plot_maps(s, rd, sw->con, sw->out, &t));
  }
  hfdea_sweep_values_free(&t);
  if (rc == HFDEA_OK && hfdea_console_cancelled(sw->con)) { /* the points so far */
    rc = HFDEA_RECORD(HFDEA_ERR_CANCELLED, "cancelled by the caller after %d of %d points",
                      sw->done, sw->n);
    hfdea_console_event(sw->con, HFDEA_EVENT_CANCELLED, hfdea_error_message());
  } else if (rc == HFDEA_OK && with_rows == 0) /* not one level anywhere */
    rc = HFDEA_RECORD(HFDEA_ERR_SOLVER, "no point of the sweep reached a level (point %d: %s)",
                          first_failed + 1, sw->out[first_failed].message[0]
                                                ? sw->out[first_failed].message : "no levels");
  sw->wall_seconds = hfdea_wall_clock() - sw->start;
  sw->status = hfdea_status_exit_code(rc);
  const int src = hfdea_rundir_write(rd, HFDEA_FILE_SUMMARY, write_summary, sw);
  hfdea_run_summary *m = &sw->con->summary;
  m->has_reference = m->has_final = 0;
  m->pull_in = HFDEA_PULL_IN_UNKNOWN;
  snprintf(m->note, sizeof m->note, "points            %d: %d ok, %d pullin, %d breakdown, "
           "%d failed (%s)", sw->n, sw->count[HFDEA_POINT_OK], sw->count[HFDEA_POINT_PULLIN],
           sw->count[HFDEA_POINT_BREAKDOWN], sw->count[HFDEA_POINT_FAILED], HFDEA_FILE_POINTS);
  return rc == HFDEA_OK ? src : rc;
}

/* The points' context: the run's options for a point's own study, which
 * prints nothing and reports no progress (the sweep does, per point). */
static void point_context(hfdea_sweep_ctx *c, const hfdea_scenario *s,
                          const hfdea_run_options *opt) {
  c->s = s;
  c->resume = opt->resume;
  c->point_opt = *opt;
  c->point_opt.quiet = 1; /* the sweep prints one line per point */
  c->point_opt.progress = 0;
  c->point_opt.progress_fn = NULL;
  c->point_opt.progress_ctx = NULL;
  c->point_opt.output_directory = NULL;
  c->run = malloc(sizeof *c->run);
  c->diag = hfdea_diagnostics_create();
}

int hfdea_study_sweep(const hfdea_scenario *s, hfdea_rundir *rd, hfdea_console *con,
                      const hfdea_run_options *opt) {
  const int n = hfdea_sweep_point_count(s);
  sweep_run sw = {.con = con, .n = n, .start = hfdea_wall_clock(),
                  .ranks = hfdea_distribute_size()};
  sw.jobs = sw.ranks > 1 ? 1 : opt->jobs > 0 ? opt->jobs : hfdea_points_default_jobs();
  hfdea_sweep_ctx *c = &sw.point;
  point_context(c, s, opt);
  hfdea_point_result *res = calloc((size_t)n, sizeof *res);
  sw.out = calloc((size_t)n, sizeof *sw.out);
  int rc = c->run && c->diag && res && sw.out ? hfdea_study_open_view(rd, s, opt, &c->view)
                                              : HFDEA_RECORD(HFDEA_ERR_MEMORY, "sweep");
  if (rc == HFDEA_OK) rc = list_folders(rd, n);
  /* no rank runs a point before rank 0 has listed the folders */
  const int shared = hfdea_distribute_share_status(rc);
  if (rc == HFDEA_OK && shared != HFDEA_OK)
    rc = HFDEA_RECORD(shared, "rank 0 could not list the "
                          "point folders");
  if (rc == HFDEA_OK) {
    hfdea_console_line(con, "sweep: %d points, %s inner study, %d %s", n,
                       hfdea_study_name(s->sweep.inner_study), sw.ranks > 1 ? sw.ranks : sw.jobs,
                       sw.ranks > 1 ? "MPI ranks" : sw.jobs == 1 ? "process" : "processes");
    hfdea_console_task(con);
    const hfdea_points_plan plan = {n, hfdea_sweep_run_point, &sw, sw.jobs, point_done,
                                    sweep_stop};
    rc = hfdea_points_run(&plan, res);
    hfdea_console_progress_end(con);
  }
  /* the points' own results (run here; a worker's stay in the worker) */
  const int vrc = hfdea_study_close_view(rd, &c->view);
  if (rc == HFDEA_OK) rc = vrc;
  if (rc == HFDEA_OK && hfdea_rundir_writes(rd)) rc = finish(&sw, rd, res);
  hfdea_point_results_free(res, n);
  free(res);
  free(sw.out);
  hfdea_rundir_free(&c->view);
  hfdea_diagnostics_free(&c->diag);
  free(c->run);
  return rc;
}
