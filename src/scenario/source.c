/* The source voltage of a transient protocol as points and breakpoints
 * (see source.h); a protocol table is read by the shared data reader. */
#include "scenario/source.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "hfdea/status.h"
#include "output/csv_read.h"

struct hfdea_source {
  hfdea_protocol_type type;
  /* piecewise linear: (t_k, V_k); a jump is two rows at the same t */
  int n;
  double *t, *v;
  /* sine */
  double dc, amplitude, omega, end;
  int n_bp;
  hfdea_breakpoint *bp;
};

static int push_point(hfdea_source *s, int *cap, double t, double v) {
  if (s->n == *cap) {
    int c = *cap ? 2 * *cap : 64;
    double *nt = realloc(s->t, sizeof(double) * (size_t)c);
    if (!nt) HFDEA_ERROR(HFDEA_ERR_MEMORY, "protocol points");
    s->t = nt;
    double *nv = realloc(s->v, sizeof(double) * (size_t)c);
    if (!nv) HFDEA_ERROR(HFDEA_ERR_MEMORY, "protocol points");
    s->v = nv;
    *cap = c;
  }
  s->t[s->n] = t;
  s->v[s->n] = v;
  s->n++;
  return HFDEA_OK;
}

/* staircase: level 0 holds for one dwell; each next level rises in rise_time
 * and holds for a dwell; optionally the same way back down. */
static int build_staircase(hfdea_source *s, const hfdea_protocol *p, int *cap) {
  const int up = (int)floor((p->max - p->start) / p->step + 0.5);
  const int n_levels = up + 1 + (p->down ? up : 0);
  double t = 0.0;
  HFDEA_CALL(push_point(s, cap, 0.0, p->start));
  for (int k = 0; k < n_levels; k++) {
    const int idx = k <= up ? k : 2 * up - k;
    const double level = idx == up ? p->max : p->start + idx * p->step;
    if (k > 0) {
      t += p->rise_time;
      HFDEA_CALL(push_point(s, cap, t, level));
    }
    t += p->dwell;
    HFDEA_CALL(push_point(s, cap, t, level));
  }
  return HFDEA_OK;
}

/* The protocol table's columns (csv_read.h): `t_s,V` is the header earlier
 * versions documented, read as time_s,voltage_V. */
enum { TABLE_TIME, TABLE_VOLTAGE, TABLE_QUANTITIES };
static const hfdea_data_quantity table_quantities_[TABLE_QUANTITIES] = {
    [TABLE_TIME] = {"time", HFDEA_DIM_TIME, 0, "t_s"},
    [TABLE_VOLTAGE] = {"voltage", HFDEA_DIM_VOLTAGE, 0, "V"}};
static const hfdea_data_spec table_spec_ = {"time_s,voltage_V", table_quantities_,
                                            TABLE_QUANTITIES, 0};

/* The rows of a read table as (t, V) points: times from 0, never decreasing. */
static int table_points(hfdea_source *s, const hfdea_data_table *t, int *cap) {
  char how[256];
  const int ct = hfdea_data_find(t, TABLE_TIME, 0), cv = hfdea_data_find(t, TABLE_VOLTAGE, 0);
  if (ct < 0 || cv < 0) /* exit2: table-missing-column */
    return hfdea_data_error(t, -1, -1, "no %s column (found %d column%s; expected %s)",
                            ct < 0 ? "time" : "voltage", t->n_columns, t->n_columns == 1 ? "" : "s",
                            hfdea_data_expected(&table_spec_, ct < 0 ? TABLE_TIME : TABLE_VOLTAGE,
                                                how, sizeof how));
  for (int r = 0; r < t->n_rows; r++) {
    const double time = hfdea_data_value(t, r, ct);
    if ((s->n == 0 && time != 0.0) || (s->n > 0 && time < s->t[s->n - 1])) /* exit2: table-time-order */
      return hfdea_data_error(t, r, ct, "%s (found %g s%s; expected times that start at 0 and "
                              "never decrease)", s->n ? "the time decreases" : "the first time is "
                              "not 0", time, s->n ? " after a later one" : "");
    HFDEA_CALL(push_point(s, cap, time, hfdea_data_value(t, r, cv)));
  }
  if (s->n < 2 || s->t[s->n - 1] <= 0.0) /* exit2: table-too-short */
    return hfdea_data_error(t, -1, -1, "the table spans no time (found %d row%s up to %g s; "
                            "expected rows from 0 to a positive time)", t->n_rows,
                            t->n_rows == 1 ? "" : "s", s->n ? s->t[s->n - 1] : 0.0);
  return HFDEA_OK;
}

static int build_table(hfdea_source *s, const hfdea_protocol *p, int *cap) {
  hfdea_data_table t;
  HFDEA_CALL(hfdea_data_read(p->table_file, &table_spec_, &t));
  const int rc = table_points(s, &t, cap);
  hfdea_data_free(&t);
  return rc;
}

static int build_breakpoints(hfdea_source *s, const hfdea_protocol *p) {
  s->bp = calloc((size_t)(s->n > 0 ? s->n : 1), sizeof *s->bp);
  if (!s->bp) HFDEA_ERROR(HFDEA_ERR_MEMORY, "breakpoints");
  s->n_bp = 0;
  for (int k = 1; k < s->n; k++) {
    if (s->t[k] == s->t[k - 1]) { /* the second row of a jump */
      if (s->n_bp > 0) s->bp[s->n_bp - 1].jump = 1; /* (none at t = 0: dropped above) */
      continue;
    }
    hfdea_breakpoint *b = &s->bp[s->n_bp++];
    b->t = s->t[k];
    /* a dwell ends where a constant segment ends (staircase levels) */
    b->dwell_end = p->type == HFDEA_PROTOCOL_STAIRCASE && s->v[k] == s->v[k - 1];
    b->level = s->v[k];
  }
  return HFDEA_OK;
}

int hfdea_source_create(const hfdea_protocol *p, hfdea_source **out) {
  *out = NULL;
  hfdea_source *s = calloc(1, sizeof *s);
  if (!s) HFDEA_ERROR(HFDEA_ERR_MEMORY, "source");
  s->type = p->type;
  int cap = 0, rc = HFDEA_OK;
  switch (p->type) {
    case HFDEA_PROTOCOL_STAIRCASE:
      /* a true jump (rise_time 0) is two points at the same time */
      rc = build_staircase(s, p, &cap);
      break;
    case HFDEA_PROTOCOL_RAMP:
      rc = push_point(s, &cap, 0.0, p->start);
      if (rc == HFDEA_OK) rc = push_point(s, &cap, (p->max - p->start) / p->rate, p->max);
      break;
    case HFDEA_PROTOCOL_SINE:
      s->dc = p->dc;
      s->amplitude = p->amplitude;
      s->omega = HFDEA_TWO_PI * p->frequency;
      s->end = p->cycles / p->frequency;
      rc = push_point(s, &cap, 0.0, p->dc);
      if (rc == HFDEA_OK) rc = push_point(s, &cap, s->end, p->dc);
      break;
    case HFDEA_PROTOCOL_TABLE: rc = build_table(s, p, &cap); break;
    case HFDEA_PROTOCOL_CHARGE: /* exit2: transient-charge-protocol */
      rc = HFDEA_RECORD(HFDEA_ERR_UNSUPPORTED,
                            "a charge protocol prescribes static levels: use study 'static'");
      break;
  }
  /* a jump at t = 0 (rows at the same start time): the run starts after it */
  while (rc == HFDEA_OK && s->n >= 2 && s->t[1] == s->t[0]) {
    memmove(s->t, s->t + 1, sizeof(double) * (size_t)(s->n - 1));
    memmove(s->v, s->v + 1, sizeof(double) * (size_t)(s->n - 1));
    s->n--;
  }
  if (rc == HFDEA_OK) rc = build_breakpoints(s, p);
  if (rc != HFDEA_OK) {
    hfdea_source_free(&s);
    return rc;
  }
  *out = s;
  return HFDEA_OK;
}

double hfdea_source_callback(void *ctx, double t) {
  return hfdea_source_voltage((const hfdea_source *)ctx, t);
}

double hfdea_source_voltage(const hfdea_source *s, double t) {
  if (s->type == HFDEA_PROTOCOL_SINE) return s->dc + s->amplitude * sin(s->omega * t);
  if (t <= s->t[0]) return s->v[0];
  /* last point with t_k <= t: right-continuous at jumps */
  int lo = 0, hi = s->n - 1;
  if (t >= s->t[hi]) return s->v[hi];
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (s->t[mid] <= t) lo = mid;
    else hi = mid;
  }
  while (lo + 1 < s->n && s->t[lo + 1] <= t) lo++;
  const double dt = s->t[lo + 1] - s->t[lo];
  const double a = dt > 0 ? (t - s->t[lo]) / dt : 1.0;
  return s->v[lo] + a * (s->v[lo + 1] - s->v[lo]);
}

double hfdea_source_end(const hfdea_source *s) { return s->t[s->n - 1]; }

int hfdea_source_breakpoints(const hfdea_source *s, const hfdea_breakpoint **bp) {
  *bp = s->bp;
  return s->n_bp;
}

void hfdea_source_free(hfdea_source **ps) {
  if (!ps || !*ps) return;
  free((*ps)->t);
  free((*ps)->v);
  free((*ps)->bp);
  free(*ps);
  *ps = NULL;
}
