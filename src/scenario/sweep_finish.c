/* The rules of a sweep that need the whole scenario, once every key is
 * converted (sweep_convert.c converts them): exactly one form of points;
 * every swept key meaningful and used by the model and the inner study (and,
 * for a list element, one the scenario has); the hold rule and the pairs no
 * point can set together (three radii, the mass and the prestretch); the
 * report_at voltages are levels of the protocol; the map columns are columns
 * of points.csv; and every point, applied to the scenario, gives a valid one
 * -- all before anything runs, so `hfdea validate` refuses what the sweep
 * would trip over at its 400th point. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/format.h"
#include "core/words.h"
#include "hfdea/status.h"
#include "scenario/loader.h"
#include "scenario/sweep_space.h"

/* Messages are built in bounded buffers and truncated on purpose. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum {
  MAX_POINT_ERRORS = 10,  /* invalid points reported one by one, then a count */
  POINT_TEXT = 512        /* "geometry.inner_radius = 25 um, ..."             */
};
#define LEVEL_REL_TOL 1e-9 /* a report_at voltage is a level within this, relative */

static const char *const form_keys[] = {"sweep.values", "sweep.grid", "sweep.points",
                                        "sweep.sample"};

static int given(const loader *L, const char *path) {
  return L->src[hfdea_key_find(path)].origin != SRC_DEFAULT;
}

static int bad(const loader *L, const char *path) { return L->bad[hfdea_key_find(path)]; }

static ynode at_node(hfdea_source_loc at) {
  return (ynode){.type = YN_SCALAR, .line = at.line, .column = at.column};
}

/* The form's key path ("sweep.grid"), for messages about its keys. */
static const char *form_key(const hfdea_sweep_space *sp) { return form_keys[sp->form]; }

/* Exactly one way of giving the points.  0 if the sweep cannot be judged. */
static int check_form(loader *L) {
  const int kp = hfdea_key_find("sweep.parameter");
  int n_forms = 0, any_bad = bad(L, "sweep.parameter");
  for (int f = 0; f < 4; f++) {
    n_forms += given(L, form_keys[f]);
    any_bad |= bad(L, form_keys[f]);
  }
  if (any_bad) return 0;
  const int param = given(L, "sweep.parameter"), values = given(L, "sweep.values");
  if (param && !values && n_forms > 0) {
    hfdea_check_report(&L->c, kp, "only with sweep.values (found parameter besides %s; expected "
                       "parameter with values, or grid, points or sample alone)",
                       given(L, "sweep.grid") ? "grid" : given(L, "sweep.points") ? "points"
                                                                                   : "sample");
    return 0;
  }
  if (param && !values) {
    hfdea_check_report(&L->c, kp, "needs sweep.values (found a parameter without values; "
                       "expected values: [...] in its dimension)");
    return 0;
  }
  if (n_forms == 0) {
    hfdea_check_report_at(&L->c, &L->sec[hfdea_section_find("sweep")], "sweep",
                          "no points (found none of parameter + values, grid, points or "
                          "sample; expected e.g. grid: {geometry.inner_radius: [100 um, "
                          "200 um]})");
    return 0;
  }
  return L->s->sweep.space != NULL && n_forms == 1;
}

/* Report about key j of the sweep at its location. */
static void key_error(loader *L, int j, const char *what) {
  const hfdea_sweep_space *sp = L->s->sweep.space;
  if (sp->form == HFDEA_SWEEP_VALUES) {
    hfdea_check_report(&L->c, hfdea_key_find("sweep.parameter"), "%s", what);
    return;
  }
  char path[FULL_KEY];
  snprintf(path, sizeof path, "%s.%s", form_key(sp), sp->key[j]);
  const ynode at = at_node(sp->key_loc[j]);
  hfdea_ld_error(L, &L->src[hfdea_key_find(form_key(sp))], &at, path, "%s", what);
}

/* Every swept key can be set in the scenario. */
static int check_keys(loader *L) {
  const hfdea_scenario *s = L->s;
  const hfdea_sweep_space *sp = s->sweep.space;
  int ok = 1;
  for (int j = 0; j < sp->n_keys; j++) {
    sweep_key_ref ref;
    char why[MSG_LEN], what[MSG_LEN];
    if (!hfdea_sweep_key_parse(sp->key[j], &ref)) {
      ok = 0; /* the parameter's own check says so */
      continue;
    }
    const key_info *ki = hfdea_key_get(ref.k);
    if (hfdea_key_active(s, ref.k) && !hfdea_key_used(s, ref.k)) {
      char need[LIST_LEN], study[LIST_LEN];
      const int model_ok = (ki->use.models >> s->model) & 1u;
      hfdea_use_describe(&ki->use, !model_ok, need, sizeof need);
      hfdea_scenario_study_text(s, study, sizeof study);
      snprintf(what, sizeof what, "sweeps a key the run does not use (found '%s' with model %s "
               "and study %s; expected a key that %s uses)", sp->key[j],
               hfdea_model_name(s->model), study, need);
      key_error(L, j, what);
      ok = 0;
    } else if (!hfdea_sweep_key_settable(s, sp->key[j], &ref, why, sizeof why)) {
      snprintf(what, sizeof what, "cannot be swept here: %s", why);
      key_error(L, j, what);
      ok = 0;
    }
  }
  return ok;
}

static int is_radius(const char *key) {
  return !strcmp(key, "geometry.inner_radius") || !strcmp(key, "geometry.outer_radius") ||
         !strcmp(key, "geometry.wall_thickness");
}

static int swept(const hfdea_sweep_space *sp, const char *key) {
  for (int j = 0; j < sp->n_keys; j++)
    if (!strcmp(sp->key[j], key)) return j;
  return -1;
}

/* hold keeps a radius fixed while another is swept; three radii, or the
 * mass with the prestretch, cannot be set together. */
static int check_pairs(loader *L) {
  const hfdea_sweep_space *sp = L->s->sweep.space;
  const char *h = L->s->sweep.hold;
  const int kh = hfdea_key_find("sweep.hold");
  int radii = 0, last = -1, ok = 1;
  for (int j = 0; j < sp->n_keys; j++)
    if (is_radius(sp->key[j])) radii++, last = j;
  if (radii == 3) {
    key_error(L, last, "sweeps all three of inner_radius, outer_radius and wall_thickness "
                       "(found three; expected at most two: they fix the third)");
    ok = 0;
  }
  const int jm = swept(sp, "load.hanging_mass"), jp = swept(sp, "load.prestretch");
  if (jm >= 0 && jp >= 0) {
    key_error(L, jm > jp ? jm : jp, "sweeps load.hanging_mass and load.prestretch together "
                                    "(found both; expected one: the prestretch solves for "
                                    "the mass)");
    ok = 0;
  }
  if (radii == 1 && !h[0]) {
    /* without a hold the outer radius stays (the inner one for the others):
     * if the file gave the third radius instead, it would silently change */
    const char *swept_key = sp->key[last];
    const char *kept = strcmp(swept_key, "geometry.inner_radius") ? "geometry.inner_radius"
                                                                  : "geometry.outer_radius";
    const char *third = NULL;
    static const char *const radii_keys[] = {"geometry.inner_radius", "geometry.outer_radius",
                                             "geometry.wall_thickness"};
    for (int r = 0; r < 3; r++)
      if (strcmp(radii_keys[r], swept_key) && strcmp(radii_keys[r], kept)) third = radii_keys[r];
    if (third && given(L, third) && !given(L, kept)) {
      char what[4 * HFDEA_KEY_LEN + 256];
      snprintf(what, sizeof what, "%s is swept while the file gives %s, which each point "
               "would change: without sweep.hold the sweep keeps %s (found no hold; expected "
               "sweep.hold: %s to keep the file's value, or sweep.hold: %s)", swept_key, third,
               kept, third, kept);
      key_error(L, last, what);
      ok = 0;
    }
  }
  if (!h[0] || L->bad[kh] || !hfdea_scenario_key_is_numeric(h)) return ok;
  const char *first = sp->key[0];
  if (swept(sp, h) >= 0) {
    hfdea_check_report(&L->c, kh, "cannot hold the swept parameter itself (found '%s'; expected "
                       "another key, e.g. geometry.wall_thickness)", h);
    ok = 0;
  } else if (!is_radius(h) || radii == 0) {
    hfdea_check_report(&L->c, kh, "holds a key only while a radius is swept (found hold '%s' "
                       "with parameter '%s'; expected parameter and hold among "
                       "geometry.inner_radius, geometry.outer_radius and "
                       "geometry.wall_thickness, or no hold)", h, first);
    ok = 0;
  } else if (radii == 2) {
    hfdea_check_report(&L->c, kh, "has nothing to hold (found hold '%s' while two radii are "
                       "swept; expected no hold: the two swept ones fix the third)", h);
    ok = 0;
  }
  return ok;
}

/* Each report_at voltage is a level of the (staircase) protocol. */
static void check_report_at(loader *L) {
  const hfdea_scenario *s = L->s;
  const hfdea_protocol *p = &s->protocol;
  const int k = hfdea_key_find("sweep.report_at");
  if (s->sweep.n_report_at == 0 || L->bad[k]) return;
  char a[64], b[64], c[64];
  if (p->type != HFDEA_PROTOCOL_STAIRCASE) {
    hfdea_check_report(&L->c, k, "needs voltage levels (found protocol %s; expected a staircase "
                       "protocol, whose levels these voltages must be)",
                       hfdea_protocol_name(p->type));
    return;
  }
  for (int i = 0; i < s->sweep.n_report_at; i++) {
    const double v = s->sweep.report_at[i], n = (v - p->start) / p->step;
    const double tol = LEVEL_REL_TOL * fmax(1.0, fabs(n));
    if (v >= p->start - tol * p->step && v <= p->max + tol * p->step &&
        fabs(n - floor(n + 0.5)) <= tol)
      continue;
    hfdea_format_quantity(v, HFDEA_DIM_VOLTAGE, a, sizeof a);
    hfdea_format_quantity(p->start, HFDEA_DIM_VOLTAGE, b, sizeof b);
    hfdea_format_quantity(p->max, HFDEA_DIM_VOLTAGE, c, sizeof c);
    char step[64];
    hfdea_format_quantity(p->step, HFDEA_DIM_VOLTAGE, step, sizeof step);
    hfdea_check_report(&L->c, k, "not a level of the protocol (found %s; expected %s + k x %s "
                       "up to %s)", a, b, step, c);
  }
}

/* Each map column is a column of points.csv. */
static void check_map(loader *L) {
  const hfdea_scenario *s = L->s;
  const int k = hfdea_key_find("sweep.map");
  if (L->bad[k]) return;
  hfdea_sweep_column cols[HFDEA_SWEEP_MAX_COLUMNS];
  const int n = hfdea_sweep_columns(s, cols, HFDEA_SWEEP_MAX_COLUMNS);
  const char *names[HFDEA_SWEEP_MAX_COLUMNS];
  for (int c = 0; c < n; c++) names[c] = cols[c].name;
  for (int i = 0; i < s->sweep.n_maps; i++) {
    int found = 0;
    for (int c = 0; c < n && !found; c++) found = !strcmp(names[c], s->sweep.maps[i]);
    if (found) continue;
    const char *best = hfdea_closest_word(s->sweep.maps[i], names, n);
    char hint[FULL_KEY] = "";
    if (best) snprintf(hint, sizeof hint, "; did you mean '%s'?", best);
    hfdea_check_report(&L->c, k, "not a column of points.csv (found '%s'; expected a design "
                       "quantity such as pullin_voltage_V, axial_strain_top or "
                       "axial_strain_at_<V>V of a report_at voltage)%s", s->sweep.maps[i], hint);
  }
}

/* "geometry.inner_radius = 25 um, load.prestretch = 1.2" of point i. */
static void point_text(const hfdea_scenario *s, int i, char *buf, size_t size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int j = 0; j < hfdea_sweep_key_count(s) && used < size; j++) {
    char v[64];
    hfdea_sweep_format_value(s, i, j, v, sizeof v);
    const int w = snprintf(buf + used, size - used, "%s%s = %s", j ? ", " : "",
                           hfdea_sweep_key(s, j), v);
    if (w < 0) return;
    used += (size_t)w;
  }
}

/* Every point applied to the scenario gives a valid one. */
static int check_points(loader *L) {
  hfdea_scenario *s = L->s;
  const hfdea_sweep_space *sp = s->sweep.space;
  hfdea_scenario *copy = malloc(sizeof *copy);
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  const char *keys[HFDEA_MAX_SWEEP_KEYS];
  for (int j = 0; j < sp->n_keys; j++) keys[j] = sp->key[j];
  int n_bad = 0, rc = copy && d ? HFDEA_OK : HFDEA_ERR_MEMORY;
  const key_src *o = &L->src[hfdea_key_find(form_key(sp))];
  for (int i = 0; rc == HFDEA_OK && i < sp->n_points; i++) {
    memcpy(copy, s, sizeof *copy);
    if (hfdea_scenario_set_numbers(copy, sp->n_keys, keys, sp->values + (size_t)i * sp->n_keys,
                                   s->sweep.hold, d) == HFDEA_OK)
      continue;
    hfdea_error_clear();
    if (++n_bad <= MAX_POINT_ERRORS) {
      char path[FULL_KEY], text[POINT_TEXT];
      point_text(s, i, text, sizeof text);
      if (sp->form == HFDEA_SWEEP_VALUES) snprintf(path, sizeof path, "sweep.values[%d]", i);
      else if (sp->form == HFDEA_SWEEP_POINTS) snprintf(path, sizeof path, "sweep.points[%d]", i);
      else snprintf(path, sizeof path, "%s (point %d)", form_key(sp), i + 1);
      const ynode at = at_node(sp->loc[i]);
      hfdea_ld_error(L, o, &at, path, "%s gives an invalid scenario: %s", text,
                     hfdea_diagnostics_count(d) ? hfdea_diagnostics_message(d, 0) : "?");
    }
    hfdea_diagnostics_free(&d);
    if (!(d = hfdea_diagnostics_create())) rc = HFDEA_ERR_MEMORY;
  }
  if (n_bad > MAX_POINT_ERRORS) {
    const ynode at = at_node(sp->loc[0]);
    hfdea_ld_error(L, o, &at, form_key(sp), "%d more points give invalid scenarios (found %d of "
                   "%d invalid; expected every point valid)", n_bad - MAX_POINT_ERRORS, n_bad,
                   sp->n_points);
  }
  hfdea_diagnostics_free(&d);
  free(copy);
  return rc;
}

int hfdea_ld_finish_sweep(loader *L) {
  if (!L->s->has_sweep || L->s->study != HFDEA_STUDY_SWEEP || L->selectors_bad) return HFDEA_OK;
  if (!check_form(L)) return HFDEA_OK;
  const int keys_ok = check_keys(L);
  const int pairs_ok = check_pairs(L);
  check_report_at(L);
  check_map(L);
  if (!keys_ok || !pairs_ok || L->c.n_errors > 0) return HFDEA_OK;
  return check_points(L);
}
