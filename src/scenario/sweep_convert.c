/* A sweep's keys, from the YAML tree into the scenario: the points in one of
 * four forms (parameter + values, grid, points, sample) into the sweep's
 * table (sweep_space.h), the report_at voltages and the map columns; then,
 * once every key is converted, the rules that need the whole scenario (one
 * form, each swept key settable, the hold rule, the levels and columns
 * named) and every point applied to the scenario.
 *
 * Every problem is reported where it was written: a key of the grid at its
 * key, a value at its value, an invalid point (a combination no single value
 * shows) at the point (a points item) or at the form's key (grid, sample),
 * naming the point's values. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/format.h"
#include "core/words.h"
#include "hfdea/status.h"
#include "scenario/loader.h"
#include "scenario/sweep_space.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum {
  MAX_SAMPLE_SEED = 1000000000, /* sample.seed: 0 .. this                         */
  NUMERIC_CANDIDATES = 160      /* numeric key paths offered for "did you mean"  */
};

static hfdea_source_loc loc_of(const ynode *n) {
  return (hfdea_source_loc){n ? n->line : 1, n ? n->column : 1};
}

/* The closest numeric key path to `word`, for "did you mean". */
static const char *closest_numeric(const char *word) {
  const char *cand[NUMERIC_CANDIDATES];
  int n = 0;
  for (int k = 0; k < hfdea_key_count() && n < NUMERIC_CANDIDATES; k++)
    if (hfdea_scenario_key_is_numeric(hfdea_key_get(k)->path)) cand[n++] = hfdea_key_get(k)->path;
  return hfdea_closest_word(word, cand, n);
}

/* Key node kn of a sweep form: a sweepable key path.  Its dimension in *d. */
static int swept_key(loader *L, const key_src *o, const ynode *kn, const char *path,
                     hfdea_dimension *d) {
  sweep_key_ref ref;
  if (kn->type == YN_SCALAR && hfdea_sweep_key_parse(kn->text, &ref)) {
    *d = hfdea_sweep_key_dimension(L->s, kn->text);
    return HFDEA_OK;
  }
  const char *best = kn->type == YN_SCALAR ? closest_numeric(kn->text) : NULL;
  char hint[FULL_KEY + 32] = "";
  if (best) snprintf(hint, sizeof hint, "; did you mean '%s'?", best);
  hfdea_ld_error(L, o, kn, path, "not a sweepable key (found %s%s%s; expected a numeric key such "
                 "as geometry.inner_radius, or one number of a list key such as "
                 "electrodes.outer_coverage[1])%s", kn->type == YN_SCALAR ? "'" : "",
                 kn->type == YN_SCALAR ? kn->text : hfdea_ld_node_kind(kn),
                 kn->type == YN_SCALAR ? "'" : "", hint);
  return HFDEA_ERR_INPUT;
}

/* The sweep's table for the form of key k: a new one, or an error when
 * another form came first. */
static hfdea_sweep_space *begin_space(loader *L, int k, hfdea_sweep_form form) {
  hfdea_sweep *sw = &L->s->sweep;
  if (sw->space) {
    hfdea_check_report(&L->c, k, "a sweep gives its points one way (found %s besides an earlier "
                       "form; expected one of parameter with values, grid, points or sample)",
                       hfdea_key_get(k)->path);
    return NULL;
  }
  sw->space = hfdea_sweep_space_create();
  if (sw->space) sw->space->form = form;
  return sw->space;
}

/* A list of numbers in dimension d at node n (non-empty, at most max); each
 * into v[i], its text noted as key k's unit. */
static int number_list(loader *L, const key_src *o, const ynode *n, const char *path,
                       hfdea_dimension d, int max, double *v, hfdea_sweep_space *sp, int k) {
  if (n->type != YN_SEQ || n->n_kids == 0 || n->n_kids > max) {
    char found[64];
    if (n->type != YN_SEQ) snprintf(found, sizeof found, "%s", hfdea_ld_node_kind(n));
    else if (n->n_kids == 0) snprintf(found, sizeof found, "an empty list");
    else snprintf(found, sizeof found, "a list of %d", n->n_kids);
    hfdea_ld_error(L, o, n, path, "must be a list of 1 to %d values (found %s; expected e.g. "
                   "[100 um, 200 um])", max, found);
    return HFDEA_ERR_INPUT;
  }
  int rc = HFDEA_OK;
  for (int i = 0; i < n->n_kids; i++) {
    char p[FULL_KEY + 16];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (hfdea_ld_item_number(L, o, n->kid[i], p, d, &v[i])) rc = HFDEA_ERR_INPUT;
    else if (sp) hfdea_sweep_space_note_unit(sp, k, n->kid[i]->text);
  }
  return rc;
}

/* sweep.values: the one-key form, with sweep.parameter. */
static int convert_values(loader *L, int k) {
  const key_src *o = &L->src[k];
  const int kp = hfdea_key_find("sweep.parameter");
  if (L->src[kp].origin == SRC_DEFAULT) {
    hfdea_ld_error(L, o, o->node, "sweep.values", "needs sweep.parameter (found values without "
                   "a parameter; expected parameter: KEY, or grid: {KEY: [values]})");
    return HFDEA_ERR_INPUT;
  }
  const char *param = L->s->sweep.parameter;
  if (L->bad[kp] || !hfdea_scenario_key_is_numeric(param))
    return HFDEA_ERR_INPUT; /* the parameter's error says it all */
  hfdea_sweep_space *sp = begin_space(L, k, HFDEA_SWEEP_VALUES);
  if (!sp) return HFDEA_ERR_INPUT;
  hfdea_sweep_space_add_key(sp, param, (hfdea_source_loc){L->src[kp].line, L->src[kp].column});
  const ynode *n = o->node;
  const int count = n->type == YN_SEQ ? n->n_kids : 0;
  if (hfdea_sweep_space_alloc_points(sp, count) != HFDEA_OK) return HFDEA_ERR_MEMORY;
  const int rc = number_list(L, o, n, "sweep.values", hfdea_sweep_key_dimension(L->s, param),
                             HFDEA_MAX_SWEEP_POINTS, sp->values, sp, 0);
  for (int i = 0; i < count; i++) sp->loc[i] = loc_of(n->kid[i]);
  return rc;
}

/* 1 if `path` is already key of sp (a key given twice). */
static int has_key(const hfdea_sweep_space *sp, const char *path) {
  for (int k = 0; k < sp->n_keys; k++)
    if (!strcmp(sp->key[k], path)) return 1;
  return 0;
}

/* One key node of a form's mapping: sweepable, new, and room for it.
 * Returns its index in sp, or -1 (reported). */
static int form_key(loader *L, const key_src *o, hfdea_sweep_space *sp, const ynode *kn,
                    const char *form, hfdea_dimension *d) {
  char p[FULL_KEY];
  snprintf(p, sizeof p, "%s.%s", form, kn->type == YN_SCALAR ? kn->text : "?");
  if (swept_key(L, o, kn, p, d)) return -1;
  if (has_key(sp, kn->text)) {
    hfdea_ld_error(L, o, kn, p, "duplicate key (found '%s' twice; expected each key once)",
                   kn->text);
    return -1;
  }
  const int k = hfdea_sweep_space_add_key(sp, kn->text, loc_of(kn));
  if (k < 0)
    hfdea_ld_error(L, o, kn, p, "too many keys (found more than %d; expected at most %d)",
                   HFDEA_MAX_SWEEP_KEYS, HFDEA_MAX_SWEEP_KEYS);
  return k;
}

static int convert_grid(loader *L, int k) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  if (n->type != YN_MAP || n->n_kids == 0) {
    hfdea_ld_error(L, o, n, "sweep.grid", "must be a mapping of keys to lists (found %s; "
                   "expected e.g. {geometry.inner_radius: [100 um, 200 um]})",
                   n->type == YN_MAP ? "an empty mapping" : hfdea_ld_node_kind(n));
    return HFDEA_ERR_INPUT;
  }
  hfdea_sweep_space *sp = begin_space(L, k, HFDEA_SWEEP_GRID);
  if (!sp) return HFDEA_ERR_INPUT;
  int rc = HFDEA_OK;
  for (int i = 0; i + 1 < n->n_kids; i += 2) {
    hfdea_dimension d = HFDEA_DIM_NONE;
    const int j = form_key(L, o, sp, n->kid[i], "sweep.grid", &d);
    if (j < 0) {
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    const ynode *list = n->kid[i + 1];
    const int count = list->type == YN_SEQ ? list->n_kids : 0;
    sp->axis[j] = malloc(sizeof(double) * (size_t)(count > 0 ? count : 1));
    if (!sp->axis[j]) return HFDEA_ERR_MEMORY;
    sp->n_axis[j] = count;
    char p[FULL_KEY];
    snprintf(p, sizeof p, "sweep.grid.%s", sp->key[j]);
    if (number_list(L, o, list, p, d, HFDEA_MAX_SWEEP_POINTS, sp->axis[j], sp, j)) {
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    /* a value twice makes the same points twice */
    for (int a = 1; a < count; a++)
      for (int b = 0; b < a; b++)
        if (sp->axis[j][a] == sp->axis[j][b]) {
          char q[FULL_KEY + 16];
          snprintf(q, sizeof q, "%s[%d]", p, a);
          hfdea_ld_error(L, o, list->kid[a], q, "a value twice (found %s, also item %d; "
                         "expected each value once)", list->kid[a]->text, b);
          rc = HFDEA_ERR_INPUT;
          b = a; /* one message per value */
        }
  }
  if (rc != HFDEA_OK) return rc;
  rc = hfdea_sweep_space_expand_grid(sp, loc_of(n));
  if (rc == HFDEA_ERR_INPUT) {
    hfdea_ld_error(L, o, n, "sweep.grid", "too many points (found %s; expected at most %d)",
                   hfdea_error_message(), HFDEA_MAX_SWEEP_POINTS);
    hfdea_error_clear();
  }
  return rc;
}

/* The values of one points item (a mapping) in the order of sp's keys. */
static int point_item(loader *L, const key_src *o, hfdea_sweep_space *sp, const ynode *it,
                      int i, double *row) {
  char p[FULL_KEY];
  snprintf(p, sizeof p, "sweep.points[%d]", i);
  if (it->type != YN_MAP || it->n_kids == 0) {
    hfdea_ld_error(L, o, it, p, "must be a mapping of keys to values (found %s; expected e.g. "
                   "{geometry.inner_radius: 100 um, load.prestretch: 1.2})",
                   it->type == YN_MAP ? "an empty mapping" : hfdea_ld_node_kind(it));
    return HFDEA_ERR_INPUT;
  }
  int rc = HFDEA_OK, seen[HFDEA_MAX_SWEEP_KEYS] = {0};
  for (int m = 0; m + 1 < it->n_kids; m += 2) {
    const ynode *kn = it->kid[m];
    hfdea_dimension d = HFDEA_DIM_NONE;
    int j = -1;
    for (int q = 0; kn->type == YN_SCALAR && q < sp->n_keys; q++)
      if (!strcmp(sp->key[q], kn->text)) j = q;
    if (i == 0 && j < 0) {
      j = form_key(L, o, sp, kn, p, &d);
    } else if (j < 0 || seen[j]) {
      char q[FULL_KEY + 16];
      snprintf(q, sizeof q, "%s.%s", p, kn->type == YN_SCALAR ? kn->text : "?");
      hfdea_ld_error(L, o, kn, q, "%s (found '%s'; expected the keys of sweep.points[0], each "
                     "once)", j < 0 ? "not a key of the first point" : "duplicate key",
                     kn->type == YN_SCALAR ? kn->text : "?");
      j = -1;
    } else {
      d = hfdea_sweep_key_dimension(L->s, sp->key[j]);
    }
    if (j < 0) {
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    seen[j] = 1;
    char q[FULL_KEY + 16];
    snprintf(q, sizeof q, "%s.%s", p, sp->key[j]);
    if (hfdea_ld_item_number(L, o, it->kid[m + 1], q, d, &row[j])) rc = HFDEA_ERR_INPUT;
    else hfdea_sweep_space_note_unit(sp, j, it->kid[m + 1]->text);
  }
  for (int j = 0; rc == HFDEA_OK && j < sp->n_keys; j++)
    if (!seen[j]) {
      hfdea_ld_error(L, o, it, p, "missing key (found no %s; expected every point to give the "
                     "keys of sweep.points[0])", sp->key[j]);
      rc = HFDEA_ERR_INPUT;
    }
  return rc;
}

static int convert_points(loader *L, int k) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  if (n->type != YN_SEQ || n->n_kids == 0 || n->n_kids > HFDEA_MAX_SWEEP_POINTS) {
    hfdea_ld_error(L, o, n, "sweep.points", "must be a list of 1 to %d mappings (found %s; "
                   "expected e.g. [{geometry.inner_radius: 100 um}, {geometry.inner_radius: "
                   "200 um}])", HFDEA_MAX_SWEEP_POINTS,
                   n->type == YN_SEQ ? "another length" : hfdea_ld_node_kind(n));
    return HFDEA_ERR_INPUT;
  }
  hfdea_sweep_space *sp = begin_space(L, k, HFDEA_SWEEP_POINTS);
  if (!sp) return HFDEA_ERR_INPUT;
  double first[HFDEA_MAX_SWEEP_KEYS];
  int rc = point_item(L, o, sp, n->kid[0], 0, first);
  if (rc != HFDEA_OK) return rc;
  if (hfdea_sweep_space_alloc_points(sp, n->n_kids) != HFDEA_OK) return HFDEA_ERR_MEMORY;
  memcpy(sp->values, first, sizeof(double) * (size_t)sp->n_keys);
  for (int i = 0; i < n->n_kids; i++) {
    sp->loc[i] = loc_of(n->kid[i]);
    if (i > 0 && point_item(L, o, sp, n->kid[i], i, sp->values + (size_t)i * sp->n_keys))
      rc = HFDEA_ERR_INPUT;
  }
  return rc;
}

/* One key of sweep.sample: {min, max, log}. */
static int sample_key(loader *L, const key_src *o, hfdea_sweep_space *sp, const ynode *kn,
                      const ynode *vn) {
  static const char *const names[] = {"min", "max", "log"};
  hfdea_dimension d = HFDEA_DIM_NONE;
  const int j = form_key(L, o, sp, kn, "sweep.sample", &d);
  if (j < 0) return HFDEA_ERR_INPUT;
  char p[FULL_KEY], q[FULL_KEY + 8];
  snprintf(p, sizeof p, "sweep.sample.%s", sp->key[j]);
  sweep_key_ref ref;
  hfdea_sweep_key_parse(sp->key[j], &ref);
  if (ref.integer) {
    hfdea_ld_error(L, o, kn, p, "an integer key cannot be sampled (found %s; expected a "
                   "real-valued key, or a grid or points for this one)", sp->key[j]);
    return HFDEA_ERR_INPUT;
  }
  const ynode *val[3];
  if (vn->type != YN_MAP) {
    hfdea_ld_error(L, o, vn, p, "must be a mapping (found %s; expected {min: ..., max: ..., "
                   "log: false})", hfdea_ld_node_kind(vn));
    return HFDEA_ERR_INPUT;
  }
  if (hfdea_ld_item_members(L, o, vn, p, names, 3, val)) return HFDEA_ERR_INPUT;
  int rc = HFDEA_OK;
  double *bound[2] = {&sp->lo[j], &sp->hi[j]};
  for (int b = 0; b < 2; b++) {
    snprintf(q, sizeof q, "%s.%s", p, names[b]);
    if (!val[b]) {
      hfdea_ld_error(L, o, vn, q, "required key missing (found no %s; expected a %s)", names[b],
                     hfdea_dimension_name(d));
      rc = HFDEA_ERR_INPUT;
    } else if (hfdea_ld_item_number(L, o, val[b], q, d, bound[b])) {
      rc = HFDEA_ERR_INPUT;
    } else {
      hfdea_sweep_space_note_unit(sp, j, val[b]->text);
    }
  }
  snprintf(q, sizeof q, "%s.log", p);
  if (val[2]) {
    const char *t = val[2]->type == YN_SCALAR ? val[2]->text : "";
    sp->log_scale[j] = !strcmp(t, "true");
    if (strcmp(t, "true") && strcmp(t, "false")) {
      hfdea_ld_error(L, o, val[2], q, "not a boolean (found '%s'; expected true or false)", t);
      rc = HFDEA_ERR_INPUT;
    }
  }
  if (rc == HFDEA_OK && !(sp->lo[j] < sp->hi[j])) {
    hfdea_ld_error(L, o, vn, p, "min must be below max (found min %s, max %s)", val[0]->text,
                   val[1]->text);
    rc = HFDEA_ERR_INPUT;
  } else if (rc == HFDEA_OK && sp->log_scale[j] && !(sp->lo[j] > 0.0)) {
    hfdea_ld_error(L, o, vn, p, "a logarithmic range must be positive (found min %s; expected "
                   "0 < min, or log: false)", val[0]->text);
    rc = HFDEA_ERR_INPUT;
  }
  return rc;
}

/* An integer member (n, seed) of sweep.sample. */
static int sample_int(loader *L, const key_src *o, const ynode *vn, const char *path, long lo,
                      long hi, long *v) {
  char why[WHY_LEN];
  if (vn->type != YN_SCALAR || hfdea_parse_int(vn->text, lo, hi, v, why, sizeof why)) {
    if (vn->type != YN_SCALAR) snprintf(why, sizeof why, "must be an integer (found %s)",
                                        hfdea_ld_node_kind(vn));
    hfdea_ld_error(L, o, vn, path, "%s", why);
    return HFDEA_ERR_INPUT;
  }
  return HFDEA_OK;
}

static int convert_sample(loader *L, int k) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  if (n->type != YN_MAP) {
    hfdea_ld_error(L, o, n, "sweep.sample", "must be a mapping (found %s; expected e.g. {n: 20, "
                   "seed: 1, geometry.inner_radius: {min: 50 um, max: 200 um}})",
                   hfdea_ld_node_kind(n));
    return HFDEA_ERR_INPUT;
  }
  hfdea_sweep_space *sp = begin_space(L, k, HFDEA_SWEEP_SAMPLE);
  if (!sp) return HFDEA_ERR_INPUT;
  int rc = HFDEA_OK, have_n = 0;
  for (int i = 0; i + 1 < n->n_kids; i += 2) {
    const ynode *kn = n->kid[i], *vn = n->kid[i + 1];
    long v = 0;
    if (kn->type == YN_SCALAR && !strcmp(kn->text, "n")) {
      if (sample_int(L, o, vn, "sweep.sample.n", 1, HFDEA_MAX_SWEEP_POINTS, &v)) rc = HFDEA_ERR_INPUT;
      sp->sample_n = (int)v;
      have_n = 1;
    } else if (kn->type == YN_SCALAR && !strcmp(kn->text, "seed")) {
      if (sample_int(L, o, vn, "sweep.sample.seed", 0, MAX_SAMPLE_SEED, &v)) rc = HFDEA_ERR_INPUT;
      sp->sample_seed = v;
    } else if (sample_key(L, o, sp, kn, vn)) {
      rc = HFDEA_ERR_INPUT;
    }
  }
  if (!have_n || sp->n_keys == 0) {
    hfdea_ld_error(L, o, n, "sweep.sample", "%s (found %s; expected n: POINTS and at least one "
                   "key: {min, max})", !have_n ? "required key missing" : "no key to sample",
                   !have_n ? "no n" : "only n and seed");
    rc = HFDEA_ERR_INPUT;
  }
  if (rc != HFDEA_OK) return rc;
  return hfdea_sweep_space_draw_sample(sp, loc_of(n));
}

/* sweep.report_at: distinct voltages. */
static int convert_report_at(loader *L, int k) {
  const key_src *o = &L->src[k];
  hfdea_sweep *sw = &L->s->sweep;
  const ynode *n = o->node;
  sw->n_report_at = 0;
  if (n->type == YN_SEQ && n->n_kids == 0) return HFDEA_OK; /* [] : the default, none */
  int rc = number_list(L, o, n, "sweep.report_at", HFDEA_DIM_VOLTAGE, HFDEA_MAX_REPORT_AT,
                       sw->report_at, NULL, 0);
  if (rc != HFDEA_OK) return rc;
  sw->n_report_at = n->n_kids;
  for (int i = 0; i < n->n_kids; i++)
    for (int j = 0; j < i; j++)
      if (sw->report_at[i] == sw->report_at[j]) {
        char p[FULL_KEY];
        snprintf(p, sizeof p, "sweep.report_at[%d]", i);
        hfdea_ld_error(L, o, n->kid[i], p, "a voltage twice (found %s, also item %d; expected "
                       "each voltage once)", n->kid[i]->text, j);
        rc = HFDEA_ERR_INPUT;
      }
  return rc;
}

/* sweep.map: one column name or a list of them (checked once report_at is known). */
static int convert_map(loader *L, int k) {
  const key_src *o = &L->src[k];
  hfdea_sweep *sw = &L->s->sweep;
  const ynode *n = o->node;
  const ynode *one[1] = {n};
  const ynode *const *items = n->type == YN_SEQ ? (const ynode *const *)n->kid : one;
  const int count = n->type == YN_SEQ ? n->n_kids : 1;
  if (n->type == YN_MAP || count < 1 || count > HFDEA_MAX_SWEEP_MAPS) {
    hfdea_ld_error(L, o, n, "sweep.map", "must be a column of points.csv or a list of 1 to %d "
                   "(found %s; expected e.g. [pullin_voltage_V, axial_strain_top])",
                   HFDEA_MAX_SWEEP_MAPS, n->type == YN_SEQ ? "another length"
                                                           : hfdea_ld_node_kind(n));
    return HFDEA_ERR_INPUT;
  }
  int rc = HFDEA_OK;
  sw->n_maps = 0;
  for (int i = 0; i < count; i++) {
    char p[FULL_KEY];
    snprintf(p, sizeof p, "sweep.map[%d]", i);
    const ynode *it = items[i];
    if (it->type != YN_SCALAR || !it->text[0] || strlen(it->text) >= HFDEA_KEY_LEN) {
      hfdea_ld_error(L, o, it, p, "must be a column name (found %s; expected e.g. "
                     "pullin_voltage_V)", it->type == YN_SCALAR ? "an empty or overlong name"
                                                                : hfdea_ld_node_kind(it));
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    snprintf(sw->maps[sw->n_maps++], HFDEA_KEY_LEN, "%s", it->text);
  }
  return rc;
}

int hfdea_ld_convert_sweep(loader *L, int k) {
  switch (hfdea_key_get(k)->kind) {
    case KEY_VALUES: return convert_values(L, k);
    case KEY_GRID: return convert_grid(L, k);
    case KEY_POINTS: return convert_points(L, k);
    case KEY_SAMPLE: return convert_sample(L, k);
    case KEY_VOLTAGES: return convert_report_at(L, k);
    case KEY_COLUMNS: return convert_map(L, k);
    default: return HFDEA_ERR_INTERNAL;
  }
}
