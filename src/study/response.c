/* Step response, hysteresis loop and phase lag of a transient run from its
 * own tables (response.h says what each quantity is and why it is read from
 * the charge rather than the current).  Reading the tables back, as the plots
 * do, means the summary describes exactly what history.csv holds. */
#include "study/response.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "hfdea/status.h"
#include "output/schema.h"

/* ln(100): the ringing's envelope exp(-c t / 2M) falls to 1 % (1). */
#define SETTLE_DECADES_LN 4.605170185988091
/* The settle time is capped at this fraction of a dwell (1). */
#define SETTLE_MAX_DWELL_FRACTION 0.5
/* A voltage path counts as closed when it ends within this fraction of its
 * range from where it started (1). */
#define CLOSED_PATH_TOL 1e-9
/* A step whose strain change is below this is not split into parts (1). */
#define MIN_STEP_STRAIN 1e-15

double hfdea_response_settle_time(const hfdea_scenario *s, double hanging_mass) {
  const double c = s->load.mass_damping;
  if (s->load.fixed_length || !(c > 0.0)) return 0.0;
  const hfdea_geometry *g = &s->geometry;
  const double wall = s->material.density * HFDEA_PI *
                      (g->outer_radius * g->outer_radius - g->inner_radius * g->inner_radius) *
                      g->length;
  return 2.0 * (hanging_mass + wall / 3.0) * SETTLE_DECADES_LN / c;
}

/* The history's columns used here. */
typedef struct hist_cols {
  const hfdea_table *t;
  int time, volt, strain, charge;
} hist_cols;

static double cell(const hist_cols *h, int row, int col) {
  return h->t->data[(size_t)row * h->t->n_columns + col];
}

/* Value of column `col` at time tq, linear between rows (clamped at the ends). */
static double at_time(const hist_cols *h, int col, double tq) {
  const int n = h->t->n_rows;
  if (tq <= cell(h, 0, h->time)) return cell(h, 0, col);
  if (tq >= cell(h, n - 1, h->time)) return cell(h, n - 1, col);
  int lo = 0, hi = n - 1; /* time(lo) < tq <= time(hi) */
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (cell(h, mid, h->time) < tq) lo = mid;
    else hi = mid;
  }
  const double t0 = cell(h, lo, h->time), t1 = cell(h, hi, h->time);
  const double w = t1 > t0 ? (tq - t0) / (t1 - t0) : 1.0;
  return cell(h, lo, col) + w * (cell(h, hi, col) - cell(h, lo, col));
}

/* Steps of a staircase: level k >= 1 rises until k (dwell + rise) and holds
 * for a dwell (scenario/source.c builds the same times). */
static int step_levels(const hfdea_scenario *s, const hist_cols *h, const hfdea_table *steady,
                       double settle, hfdea_response *out) {
  const hfdea_protocol *p = &s->protocol;
  if (p->type != HFDEA_PROTOCOL_STAIRCASE || s->load.fixed_length || !steady) return HFDEA_OK;
  const int cs = hfdea_table_column(steady, HFDEA_COL_AXIAL_STRAIN);
  const int cv = hfdea_table_column(steady, HFDEA_COL_VOLTAGE);
  if (cs < 0 || cv < 0) HFDEA_ERROR(HFDEA_ERR_IO, "steady.csv lacks axial_strain or voltage_V");
  const int n = steady->n_rows - 1;
  if (n < 1) return HFDEA_OK;
  out->level = calloc((size_t)n, sizeof *out->level);
  if (!out->level) HFDEA_ERROR(HFDEA_ERR_MEMORY, "step response");
  const double wait = fmin(settle, SETTLE_MAX_DWELL_FRACTION * p->dwell);
  const double t_last = cell(h, h->t->n_rows - 1, h->time);
  for (int k = 1; k <= n; k++) {
    hfdea_step_level *L = &out->level[out->n_levels];
    L->from_V = steady->data[(size_t)(k - 1) * steady->n_columns + cv];
    L->to_V = steady->data[(size_t)k * steady->n_columns + cv];
    L->t_rise_end = k * (p->dwell + p->rise_time);
    L->t_settled = L->t_rise_end + wait;
    L->t_end = L->t_rise_end + p->dwell;
    if (L->t_settled > t_last) break;
    L->strain_before = steady->data[(size_t)(k - 1) * steady->n_columns + cs];
    L->strain_end = steady->data[(size_t)k * steady->n_columns + cs];
    L->strain_settled = at_time(h, h->strain, L->t_settled);
    out->n_levels++;
  }
  return HFDEA_OK;
}

/* The window of the loop, if the source voltage comes back: the whole of a
 * staircase with `down` or of a closed table, the last cycle of a sine. */
static int loop_window(const hfdea_scenario *s, const hist_cols *h, double *t0, double *t1) {
  const hfdea_protocol *p = &s->protocol;
  const int n = h->t->n_rows;
  const double t_first = cell(h, 0, h->time), t_last = cell(h, n - 1, h->time);
  if (p->type == HFDEA_PROTOCOL_STAIRCASE) {
    if (!p->down || !(p->max > p->start)) return 0;
    const int up = (int)floor((p->max - p->start) / p->step + 0.5);
    *t0 = 0.0;
    *t1 = (2 * up + 1) * p->dwell + 2 * up * p->rise_time;
  } else if (p->type == HFDEA_PROTOCOL_SINE) {
    if (p->cycles < 1 || !(p->frequency > 0.0) || !(p->amplitude != 0.0)) return 0;
    *t1 = p->cycles / p->frequency;
    *t0 = *t1 - 1.0 / p->frequency;
  } else if (p->type == HFDEA_PROTOCOL_TABLE) {
    double vmin = INFINITY, vmax = -INFINITY;
    for (int i = 0; i < n; i++) {
      vmin = fmin(vmin, cell(h, i, h->volt));
      vmax = fmax(vmax, cell(h, i, h->volt));
    }
    const double gap = fabs(cell(h, n - 1, h->volt) - cell(h, 0, h->volt));
    if (!(vmax > vmin) || gap > CLOSED_PATH_TOL * (vmax - vmin)) return 0;
    *t0 = t_first;
    *t1 = t_last;
  } else {
    return 0;
  }
  /* the last row may fall up to one interval before the protocol's end; a
   * run that stopped before the loop closed has no loop */
  if (*t1 > t_last && *t1 - t_last <= (1.0 + CLOSED_PATH_TOL) * s->output.history_interval)
    *t1 = t_last;
  return *t0 >= t_first && *t1 <= t_last && *t1 > *t0;
}

/* Row values (t, V, ε, q) at the k-th point of the window's polyline: the
 * interpolated ends and the rows strictly inside. */
typedef struct loop_point {
  double t, v, e, q;
} loop_point;

static loop_point point_at(const hist_cols *h, double t) {
  return (loop_point){t, at_time(h, h->volt, t), at_time(h, h->strain, t),
                      at_time(h, h->charge, t)};
}

static loop_point row_point(const hist_cols *h, int i) {
  return (loop_point){cell(h, i, h->time), cell(h, i, h->volt), cell(h, i, h->strain),
                      cell(h, i, h->charge)};
}

/* Trapezoids over one segment a -> b into the loop's sums. */
typedef struct loop_sums {
  double area, work, c1, s1, span;
} loop_sums;

static void add_segment(loop_sums *S, const loop_point *a, const loop_point *b, double omega,
                        double t0) {
  const double dt = b->t - a->t;
  S->area -= 0.5 * (a->e + b->e) * (b->v - a->v);
  S->work += 0.5 * (a->v + b->v) * (b->q - a->q);
  if (omega > 0.0) {
    const double pa = omega * (a->t - t0), pb = omega * (b->t - t0);
    S->s1 += 0.5 * dt * (a->e * sin(pa) + b->e * sin(pb));
    S->c1 += 0.5 * dt * (a->e * cos(pa) + b->e * cos(pb));
  }
  S->span += dt;
}

static void loop_integrals(const hfdea_scenario *s, const hist_cols *h, double t0, double t1,
                           hfdea_response *out) {
  const int sine = s->protocol.type == HFDEA_PROTOCOL_SINE;
  const double omega = sine ? HFDEA_TWO_PI * s->protocol.frequency : 0.0;
  loop_sums S = {0};
  loop_point prev = point_at(h, t0);
  out->v_min = out->v_max = prev.v;
  out->e_min = out->e_max = prev.e;
  for (int i = 0; i < h->t->n_rows; i++) {
    const double t = cell(h, i, h->time);
    if (t <= t0 || t >= t1) continue;
    const loop_point cur = row_point(h, i);
    add_segment(&S, &prev, &cur, omega, t0);
    out->v_min = fmin(out->v_min, cur.v);
    out->v_max = fmax(out->v_max, cur.v);
    out->e_min = fmin(out->e_min, cur.e);
    out->e_max = fmax(out->e_max, cur.e);
    prev = cur;
  }
  const loop_point last = point_at(h, t1);
  add_segment(&S, &prev, &last, omega, t0);
  out->has_loop = 1;
  out->loop_from = t0;
  out->loop_to = t1;
  out->loop_area = S.area;
  out->source_work = S.work;
  if (!sine) return;
  /* ε ≈ ε0 + a sin(ωt) + b cos(ωt) = ε0 + A sin(ωt + φ); t0 is a whole
   * number of periods from the sine's start.  The Maxwell stress follows
   * V_s², whose first harmonic 2 dc amplitude sin(ωt) has phase 0 or π: the
   * lag is measured from it (none without a bias: the response is at 2f). */
  const double a = 2.0 * S.s1 / S.span, b = 2.0 * S.c1 / S.span;
  const double forcing = s->protocol.dc * s->protocol.amplitude;
  if (forcing == 0.0) return;
  double lag = (forcing > 0.0 ? 0.0 : HFDEA_PI) - atan2(b, a);
  lag -= HFDEA_TWO_PI * floor((lag + HFDEA_PI) / HFDEA_TWO_PI); /* to [-π, π) */
  out->has_phase = 1;
  out->frequency = s->protocol.frequency;
  out->strain_amplitude = hypot(a, b);
  out->phase_lag_deg = lag * 180.0 / HFDEA_PI;
}

/* A staircase's loop through the ends of its dwells (steady.csv, up and back
 * down): in the history every step is a near-rectangle, the ringing of the
 * weight lagging the voltage, which an elastic fiber shows as well; what is
 * left at the ends of the dwells is the material's hysteresis. */
static int dwell_loop(const hfdea_table *steady, hfdea_response *out) {
  const int cv = steady ? hfdea_table_column(steady, HFDEA_COL_VOLTAGE) : -1;
  const int ce = steady ? hfdea_table_column(steady, HFDEA_COL_AXIAL_STRAIN) : -1;
  if (cv < 0 || ce < 0) HFDEA_ERROR(HFDEA_ERR_IO, "steady.csv lacks axial_strain or voltage_V");
  out->loop_from_dwells = 1;
  out->loop_area = 0.0;
  for (int k = 0; k < steady->n_rows; k++) {
    const double v = steady->data[(size_t)k * steady->n_columns + cv];
    const double e = steady->data[(size_t)k * steady->n_columns + ce];
    if (k == 0) {
      out->v_min = out->v_max = v;
      out->e_min = out->e_max = e;
      continue;
    }
    const double vp = steady->data[(size_t)(k - 1) * steady->n_columns + cv];
    const double ep = steady->data[(size_t)(k - 1) * steady->n_columns + ce];
    out->loop_area -= 0.5 * (e + ep) * (v - vp);
    out->v_min = fmin(out->v_min, v);
    out->v_max = fmax(out->v_max, v);
    out->e_min = fmin(out->e_min, e);
    out->e_max = fmax(out->e_max, e);
  }
  return HFDEA_OK;
}

int hfdea_response_analyze(const hfdea_scenario *s, const hfdea_table *history,
                           const hfdea_table *steady, double settle, hfdea_response *out) {
  memset(out, 0, sizeof *out);
  out->settle_time = settle;
  const hist_cols h = {history, hfdea_table_column(history, HFDEA_COL_TIME),
                       hfdea_table_column(history, "voltage_source_V"),
                       hfdea_table_column(history, HFDEA_COL_AXIAL_STRAIN),
                       hfdea_table_column(history, "charge_C")};
  if (h.time < 0 || h.volt < 0 || h.strain < 0 || h.charge < 0)
    HFDEA_ERROR(HFDEA_ERR_IO, "history.csv lacks time_s, voltage_source_V, axial_strain or "
                              "charge_C");
  if (history->n_rows < 2) return HFDEA_OK;
  HFDEA_CALL(step_levels(s, &h, steady, settle, out));
  double t0 = 0.0, t1 = 0.0;
  if (loop_window(s, &h, &t0, &t1)) loop_integrals(s, &h, t0, t1, out);
  if (out->has_loop && s->protocol.type == HFDEA_PROTOCOL_STAIRCASE)
    HFDEA_CALL(dwell_loop(steady, out));
  return HFDEA_OK;
}

void hfdea_response_release(hfdea_response *r) {
  free(r->level);
  memset(r, 0, sizeof *r);
}

/* ---- summary.json ------------------------------------------------------- */

static void json_num(hfdea_json *j, const char *key, double v) {
  hfdea_json_key(j, key);
  hfdea_json_number(j, v);
}

/* Members key: value of an object, in order. */
typedef struct json_member {
  const char *key;
  double value;
} json_member;

static void json_nums(hfdea_json *j, const json_member *m, int n) {
  for (int i = 0; i < n; i++) json_num(j, m[i].key, m[i].value);
}

static void write_steps(hfdea_json *j, const hfdea_response *r) {
  hfdea_json_key(j, "step_response");
  hfdea_json_object(j);
  json_num(j, "settle_time_s", r->settle_time);
  hfdea_json_key(j, "definition");
  hfdea_json_string(j, "strain_settled: axial strain settle_time_s after the end of the rise "
                       "(the hanging mass's ringing decayed to 1 %); strain_end: at the end of "
                       "the dwell; instantaneous_fraction = (strain_settled - strain_before) / "
                       "(strain_end - strain_before), delayed_fraction = 1 - that");
  hfdea_json_key(j, "levels");
  hfdea_json_array(j);
  for (int k = 0; k < r->n_levels; k++) {
    const hfdea_step_level *L = &r->level[k];
    const double d = L->strain_end - L->strain_before;
    const double inst = fabs(d) > MIN_STEP_STRAIN ? (L->strain_settled - L->strain_before) / d
                                                  : NAN;
    const json_member m[] = {{"from_V", L->from_V},
                             {"to_V", L->to_V},
                             {"t_settled_s", L->t_settled},
                             {"t_end_s", L->t_end},
                             {"strain_before", L->strain_before},
                             {"strain_settled", L->strain_settled},
                             {"strain_end", L->strain_end},
                             {"instantaneous_fraction", inst},
                             {"delayed_fraction", 1.0 - inst}};
    hfdea_json_object(j);
    json_nums(j, m, (int)(sizeof m / sizeof m[0]));
    hfdea_json_close_object(j);
  }
  hfdea_json_close_array(j);
  hfdea_json_close_object(j);
}

static void write_loop(hfdea_json *j, const hfdea_response *r) {
  hfdea_json_key(j, "hysteresis");
  hfdea_json_object(j);
  hfdea_json_key(j, "definition");
  hfdea_json_string(j, "loop_area_strain_V = minus the loop integral of axial_strain dV_s "
                       "along loop_through (> 0 when the strain lags the voltage); "
                       "source_work_J = the integral of V_s dq over history.csv from from_s "
                       "to to_s, the energy dissipated when the state comes back");
  hfdea_json_key(j, "loop_through");
  hfdea_json_string(j, r->loop_from_dwells ? "the ends of the dwells (" HFDEA_FILE_STEADY ")"
                                           : HFDEA_FILE_HISTORY);
  const double box = (r->v_max - r->v_min) * (r->e_max - r->e_min);
  const json_member m[] = {{"from_s", r->loop_from},
                           {"to_s", r->loop_to},
                           {"voltage_min_V", r->v_min},
                           {"voltage_max_V", r->v_max},
                           {"strain_min", r->e_min},
                           {"strain_max", r->e_max},
                           {"loop_area_strain_V", r->loop_area},
                           {"loop_area_fraction", box > 0.0 ? r->loop_area / box : NAN},
                           {"source_work_J", r->source_work},
                           {"frequency_Hz", r->frequency},
                           {"strain_amplitude", r->strain_amplitude},
                           {"phase_lag_deg", r->phase_lag_deg}};
  const int n_sine = 3; /* the last members, for a sine only */
  json_nums(j, m, (int)(sizeof m / sizeof m[0]) - (r->has_phase ? 0 : n_sine));
  hfdea_json_close_object(j);
}

int hfdea_response_read_tables(const hfdea_rundir *rd, hfdea_table *history,
                               hfdea_table *steady, int *has_steady) {
  memset(steady, 0, sizeof *steady);
  *has_steady = 0;
  HFDEA_CALL(hfdea_rundir_read_table(rd, HFDEA_FILE_HISTORY, history));
  *has_steady = hfdea_rundir_read_table(rd, HFDEA_FILE_STEADY, steady) == HFDEA_OK;
  return HFDEA_OK;
}

void hfdea_response_summary(hfdea_json *j, const hfdea_scenario *s, const hfdea_rundir *rd,
                            double hanging_mass) {
  hfdea_table h, st;
  int has_steady = 0;
  hfdea_response r;
  int rc = hfdea_response_read_tables(rd, &h, &st, &has_steady);
  if (rc == HFDEA_OK) {
    rc = hfdea_response_analyze(s, &h, has_steady ? &st : NULL,
                                hfdea_response_settle_time(s, hanging_mass), &r);
    hfdea_table_free(&h);
    if (has_steady) hfdea_table_free(&st);
  }
  if (rc != HFDEA_OK) {
    hfdea_json_key(j, "step_response");
    hfdea_json_object(j);
    hfdea_json_key(j, "error");
    hfdea_json_string(j, hfdea_error_message());
    hfdea_json_close_object(j);
    hfdea_error_clear();
    return;
  }
  if (r.n_levels > 0) write_steps(j, &r);
  if (r.has_loop) write_loop(j, &r);
  hfdea_response_release(&r);
}
