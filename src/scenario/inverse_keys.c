/* The calibrate: and optimize: blocks of a scenario (study calibrate, study
 * optimize): their structured keys read from YAML, written back (validate's
 * output, summary.json), and their rules against the resolved scenario.
 *
 *   calibrate:
 *     parameters: [{key: material.relative_permittivity, min: 1.5, max: 8},
 *                  {key: material.hyperelastic.C10, min: 10 kPa, max: 500 kPa, log: true}]
 *     data: [{file: staircase.csv},
 *            {file: creep.csv, set: {study: transient, protocol.max: 1.5 kV}, weight: 2}]
 *     inner_study: static
 *   optimize:
 *     objective: {quantity: axial_strain, at: 2 kV, goal: maximize}
 *     parameters: [{key: geometry.inner_radius, min: 50 um, max: 300 um}]
 *     constraints: [{quantity: pullin_voltage_V, min: 2.5 kV}]
 *
 * Why here and in this form: a parameter is a numeric key exactly as
 * sweep.parameter takes it, set through hfdea_scenario_set_number, so every
 * rule of a file's value holds for every value the search tries; its bounds
 * are read in the key's own dimension.  A data file's `set:` is kept as the
 * `--set KEY=VALUE` texts it amounts to, so the study layer builds each
 * file's scenario with the loader itself and reports its errors at the
 * value's line (src/study/calibrate_data.c).  Every item keeps its location
 * for those messages.  The scalar keys of both blocks are ordinary entries
 * of the key table (keys.c). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/format.h"
#include "core/units.h"
#include "core/words.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "scenario/loader.h"
#include "scenario/sweep_space.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

#define SET_LOC_LINE (-1) /* a location that came from --set, not the file */

static const hfdea_design_quantity_info quantities_[] = {
    {"axial_strain", HFDEA_DIM_FRACTION, "axial_strain",
     "axial strain relative to the loaded 0 V state"},
    {"inner_radial_strain", HFDEA_DIM_FRACTION, "inner_radial_strain", "inner radial strain"},
    {"outer_radial_strain", HFDEA_DIM_FRACTION, "outer_radial_strain", "outer radial strain"},
    {"thickness_strain", HFDEA_DIM_FRACTION, "thickness_strain", "wall thickness strain"},
    {"blocked_force_N", HFDEA_DIM_FORCE, "blocked_force_N",
     "drop of the holding force at fixed length (load.fixed_length: true)"},
    {"max_field_V_m", HFDEA_DIM_FIELD, "max_field_V_m", "largest true field in the wall"},
    {"capacitance_F", HFDEA_DIM_CAPACITANCE, "capacitance_F", "capacitance q/V"},
    {"charge_C", HFDEA_DIM_CHARGE, "charge_C", "charge of the inner electrode"},
    {"work_density_J_m3", HFDEA_DIM_PRESSURE, NULL,
     "work done on the weight per volume of the wall, m g (l - l0) / (pi (B^2 - A^2) L0) "
     "(a pressure unit: 1 kPa = 1 kJ/m^3)"},
    {"electrostatic_energy_density_J_m3", HFDEA_DIM_PRESSURE, NULL,
     "electrostatic energy Q V / 2 per volume of the wall, as points.csv's column of that "
     "name (a pressure unit)"},
    {"pullin_voltage_V", HFDEA_DIM_VOLTAGE, NULL,
     "the voltage where the static continuation ends (pull-in), the middle of its bracket; "
     "protocol.max when it is not reached (static inner study)"}};
enum { N_QUANTITIES = (int)(sizeof quantities_ / sizeof quantities_[0]) };

int hfdea_design_quantity_count(void) { return N_QUANTITIES; }
const hfdea_design_quantity_info *hfdea_design_quantity_get(int i) {
  return i >= 0 && i < N_QUANTITIES ? &quantities_[i] : NULL;
}
const char *hfdea_design_quantity_unit(const char *name) {
  const int i = hfdea_design_quantity_find(name);
  const hfdea_dimension d = i >= 0 ? quantities_[i].dim : HFDEA_DIM_NONE;
  return d == HFDEA_DIM_NONE || d == HFDEA_DIM_FRACTION ? "1" : hfdea_dimension_si_unit(d);
}

int hfdea_design_quantity_find(const char *name) {
  for (int i = 0; i < N_QUANTITIES; i++)
    if (!strcmp(quantities_[i].name, name)) return i;
  return -1;
}

int hfdea_scenario_get_number(const hfdea_scenario *s, const char *key, double *value) {
  sweep_key_ref ref;
  char why[LIST_LEN];
  if (!hfdea_sweep_key_parse(key, &ref) || ref.integer ||
      !hfdea_sweep_key_settable(s, key, &ref, why, sizeof why))
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "%s is not a numeric key of this scenario", key);
  *value = *hfdea_sweep_key_slot((hfdea_scenario *)s, &ref);
  return HFDEA_OK;
}

void hfdea_scenario_format_value(const hfdea_scenario *s, const char *key, double v, char *buf,
                                 size_t size) {
  hfdea_format_quantity(v, hfdea_sweep_key_dimension(s, key), buf, size);
}

hfdea_study_type hfdea_scenario_inner_study(const hfdea_scenario *s) {
  switch (s->study) {
    case HFDEA_STUDY_SWEEP: return s->sweep.inner_study;
    case HFDEA_STUDY_CALIBRATE:
    case HFDEA_STUDY_OPTIMIZE: return s->inverse.inner_study;
    default: return s->study;
  }
}

/* ---- reading ------------------------------------------------------------------- */

static hfdea_source_loc loc_of(const key_src *o, const ynode *n) {
  const hfdea_source_loc at = {n->line, n->column}, set = {SET_LOC_LINE, 0};
  return o->origin == SRC_SET ? set : at;
}

/* The scalar text of item member v, or NULL after reporting. */
static const char *member_text(loader *L, const key_src *o, const ynode *v, const char *path) {
  if (v->type == YN_SCALAR && v->text[0]) return v->text;
  hfdea_ld_error(L, o, v, path, "must be a single value (found %s; expected e.g. %s)",
                 v->type == YN_SCALAR ? "nothing" : hfdea_ld_node_kind(v), "2.5 kV");
  return NULL;
}

static int member_bool(loader *L, const key_src *o, const ynode *v, const char *path, int *b) {
  const char *t = member_text(L, o, v, path);
  if (!t) return HFDEA_ERR_INPUT;
  if (!strcmp(t, "true") || !strcmp(t, "false")) return *b = !strcmp(t, "true"), HFDEA_OK;
  hfdea_ld_error(L, o, v, path, "not a boolean (found '%s'; expected true or false)", t);
  return HFDEA_ERR_INPUT;
}

/* A list of at most `max` mappings (or one mapping when max == 0). */
static int list_of_maps(loader *L, const key_src *o, const ynode *n, const char *path, int max,
                        const char *example) {
  if (max == 0 && n->type == YN_MAP) return HFDEA_OK;
  if (max > 0 && n->type == YN_SEQ && n->n_kids >= 1 && n->n_kids <= max) {
    int rc = HFDEA_OK;
    for (int i = 0; i < n->n_kids; i++)
      if (n->kid[i]->type != YN_MAP) {
        char p[FULL_KEY];
        snprintf(p, sizeof p, "%s[%d]", path, i);
        hfdea_ld_error(L, o, n->kid[i], p, "must be a mapping (found %s; expected e.g. %s)",
                       hfdea_ld_node_kind(n->kid[i]), example);
        rc = HFDEA_ERR_INPUT;
      }
    return rc;
  }
  if (max > 0 && n->type == YN_SEQ)
    hfdea_ld_error(L, o, n, path, "%s (found %d items; expected 1 to %d)",
                   n->n_kids ? "too many items" : "empty", n->n_kids, max);
  else
    hfdea_ld_error(L, o, n, path, "must be %s (found %s; expected e.g. %s)",
                   max ? "a list of mappings" : "a mapping", hfdea_ld_node_kind(n), example);
  return HFDEA_ERR_INPUT;
}

/* "; did you mean 'x'?" for an unknown numeric key (into hint). */
static void key_hint(const char *word, char *hint, size_t size) {
  const char *cand[MAX_CANDIDATES];
  int n = 0;
  for (int i = 0; i < hfdea_key_count() && n < MAX_CANDIDATES; i++)
    if (hfdea_key_get(i)->kind == KEY_NUMBER) cand[n++] = hfdea_key_get(i)->path;
  const char *best = hfdea_closest_word(word, cand, n);
  hint[0] = '\0';
  if (best) snprintf(hint, size, "; did you mean '%s'?", best);
}

/* One parameter item {key, min, max, log} into *par. */
static int one_parameter(loader *L, const key_src *o, const ynode *it, const char *p,
                         hfdea_inverse_parameter *par) {
  static const char *const names[] = {"key", "min", "max", "log"};
  const ynode *val[4];
  int rc = hfdea_ld_item_members(L, o, it, p, names, 4, val);
  char q[FULL_KEY];
  par->loc = loc_of(o, it);
  for (int j = 0; j < 3; j++)
    if (!val[j]) {
      snprintf(q, sizeof q, "%s.%s", p, names[j]);
      hfdea_ld_error(L, o, it, q, "required key missing (found no %s; expected e.g. {key: "
                     "material.relative_permittivity, min: 1.5, max: 8})", names[j]);
      rc = HFDEA_ERR_INPUT;
    }
  if (!val[0]) return HFDEA_ERR_INPUT;
  snprintf(q, sizeof q, "%s.key", p);
  const char *key = member_text(L, o, val[0], q);
  if (!key) return HFDEA_ERR_INPUT;
  sweep_key_ref ref;
  if (!hfdea_sweep_key_parse(key, &ref) || ref.integer) {
    char hint[FULL_KEY + 32];
    key_hint(key, hint, sizeof hint);
    hfdea_ld_error(L, o, val[0], q, "not a numeric scenario key%s (found '%s'; expected a key "
                   "with a number value, as a sweep takes it, e.g. "
                   "material.relative_permittivity or material.viscoelastic[0].relaxation_time)",
                   hint, key);
    return HFDEA_ERR_INPUT;
  }
  snprintf(par->key, sizeof par->key, "%s", key);
  const hfdea_dimension d = hfdea_sweep_key_dimension(L->s, key);
  double *bound[2] = {&par->min, &par->max};
  for (int j = 1; j < 3; j++) {
    snprintf(q, sizeof q, "%s.%s", p, names[j]);
    if (val[j] && hfdea_ld_item_number(L, o, val[j], q, d, bound[j - 1])) rc = HFDEA_ERR_INPUT;
  }
  snprintf(q, sizeof q, "%s.log", p);
  if (val[3] && member_bool(L, o, val[3], q, &par->log)) rc = HFDEA_ERR_INPUT;
  if (rc == HFDEA_OK && !(par->min < par->max)) {
    snprintf(q, sizeof q, "%s.max", p);
    hfdea_ld_error(L, o, val[2], q, "not above min (found min %s, max %s; expected min < max)",
                   val[1]->text, val[2]->text);
    rc = HFDEA_ERR_INPUT;
  }
  if (rc == HFDEA_OK && par->log && !(par->min > 0)) {
    snprintf(q, sizeof q, "%s.min", p);
    hfdea_ld_error(L, o, val[1], q, "must be positive with log: true (found %s; expected "
                   "min > 0: the search runs in ln of the value)", val[1]->text);
    rc = HFDEA_ERR_INPUT;
  }
  return rc;
}

static int convert_parameters(loader *L, int k) {
  const key_src *o = &L->src[k];
  const char *path = hfdea_key_get(k)->path;
  hfdea_inverse *inv = &L->s->inverse;
  if (list_of_maps(L, o, o->node, path, HFDEA_MAX_INVERSE_PARAMETERS,
                   "[{key: material.relative_permittivity, min: 1.5, max: 8}]"))
    return HFDEA_ERR_INPUT;
  int rc = HFDEA_OK;
  for (int i = 0; i < o->node->n_kids; i++) {
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (one_parameter(L, o, o->node->kid[i], p, &inv->parameter[i])) {
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    for (int j = 0; j < i; j++)
      if (!strcmp(inv->parameter[j].key, inv->parameter[i].key)) {
        hfdea_ld_error(L, o, o->node->kid[i], p, "the key twice (found %s in items %d and %d; "
                       "expected each key once)", inv->parameter[i].key, j, i);
        rc = HFDEA_ERR_INPUT;
      }
  }
  inv->n_parameters = o->node->n_kids;
  return rc;
}

/* A scalar of key k as the --set text: a number in the key's dimension in
 * SI (so `validate` shows "1 g" as 0.001, as every other value), anything
 * else as written (an enum's word; a value the key refuses, which the
 * file's own scenario then reports). */
static int set_scalar_text(int k, const ynode *v, char *out, size_t size) {
  const key_info *ki = hfdea_key_get(k);
  const hfdea_dimension d = ki->kind == KEY_COVERAGE ? HFDEA_DIM_FRACTION : ki->dim;
  double x;
  char why[8], num[HFDEA_NUMBER_TEXT];
  if ((ki->kind == KEY_NUMBER || ki->kind == KEY_COVERAGE) &&
      hfdea_parse_quantity_for(v->text, d, NULL, &x, why, sizeof why) == HFDEA_OK)
    return snprintf(out, size, "%s", hfdea_format_double(x, num, sizeof num)) < (int)size;
  return snprintf(out, size, "%s", v->text) < (int)size;
}

/* The --set text of one `set:` value of key k: a scalar, or a list of
 * scalars. */
static int set_value_text(int k, const ynode *v, char *out, size_t size) {
  if (v->type == YN_SCALAR) return set_scalar_text(k, v, out, size);
  if (v->type != YN_SEQ) return 0;
  size_t used = (size_t)snprintf(out, size, "[");
  for (int i = 0; i < v->n_kids && used < size; i++) {
    char item[HFDEA_SET_TEXT_LEN];
    if (v->kid[i]->type != YN_SCALAR || !set_scalar_text(k, v->kid[i], item, sizeof item))
      return 0;
    used += (size_t)snprintf(out + used, size - used, "%s%s", i ? ", " : "", item);
  }
  return used + 1 < size && snprintf(out + used, size - used, "]") == 1;
}

/* A data file's set: mapping into d->set. */
static int data_sets(loader *L, const key_src *o, const ynode *map, const char *p,
                     hfdea_calibrate_data *d) {
  static const char *const own[] = {"calibrate", "optimize", "sweep", "compare", "expect",
                                    "output"};
  if (list_of_maps(L, o, map, p, 0, "{study: transient, protocol.max: 1.5 kV}"))
    return HFDEA_ERR_INPUT;
  int rc = HFDEA_OK;
  for (int i = 0; i + 1 < map->n_kids; i += 2) {
    const ynode *kn = map->kid[i], *vn = map->kid[i + 1];
    char q[FULL_KEY], value[HFDEA_SET_TEXT_LEN];
    snprintf(q, sizeof q, "%s.%s", p, kn->type == YN_SCALAR ? kn->text : "?");
    int refused = kn->type != YN_SCALAR || hfdea_key_find(kn->text) < 0;
    for (size_t j = 0; !refused && j < sizeof own / sizeof own[0]; j++)
      refused = !strncmp(kn->text, own[j], strlen(own[j]));
    if (refused) {
      hfdea_ld_error(L, o, kn, q, "not a key a data file can set (found '%s'; expected a "
                     "scenario key such as study or protocol.max, not of calibrate:, sweep:, "
                     "compare:, expect or output:)",
                     kn->type == YN_SCALAR ? kn->text : hfdea_ld_node_kind(kn));
      rc = HFDEA_ERR_INPUT;
    } else if (d->n_set >= HFDEA_MAX_DATA_SETS) {
      hfdea_ld_error(L, o, kn, q, "too many keys (found more than %d; expected at most %d)",
                     HFDEA_MAX_DATA_SETS, HFDEA_MAX_DATA_SETS);
      return HFDEA_ERR_INPUT;
    } else if (!set_value_text(hfdea_key_find(kn->text), vn, value, sizeof value) ||
               strlen(kn->text) + strlen(value) + 2 > HFDEA_SET_TEXT_LEN) {
      hfdea_ld_error(L, o, vn, q, "must be a single value or a list of values, at most %d "
                     "characters (found %s)", HFDEA_SET_TEXT_LEN - 2, hfdea_ld_node_kind(vn));
      rc = HFDEA_ERR_INPUT;
    } else {
      snprintf(d->set[d->n_set], HFDEA_SET_TEXT_LEN, "%s=%s", kn->text, value);
      d->set_loc[d->n_set++] = loc_of(o, vn);
    }
  }
  return rc;
}

/* One data item {file, set, weight} into *d. */
static int one_data(loader *L, const key_src *o, const ynode *it, const char *p,
                    hfdea_calibrate_data *d) {
  static const char *const names[] = {"file", "set", "weight"};
  const ynode *val[3];
  int rc = hfdea_ld_item_members(L, o, it, p, names, 3, val);
  char q[FULL_KEY];
  d->loc = loc_of(o, it);
  d->weight = 1.0;
  snprintf(q, sizeof q, "%s.file", p);
  const char *file = val[0] ? member_text(L, o, val[0], q) : NULL;
  if (!val[0]) {
    hfdea_ld_error(L, o, it, q, "required key missing (found no file; expected e.g. {file: "
                   "measured.csv})");
    rc = HFDEA_ERR_INPUT;
  } else if (!file) {
    rc = HFDEA_ERR_INPUT;
  } else if (!hfdea_ld_resolve_file(L, file, d->file, sizeof d->file)) {
    hfdea_ld_error(L, o, val[0], q, "file not found (found '%s'; expected an existing file, "
                   "relative to the scenario's folder)", file);
    rc = HFDEA_ERR_INPUT;
  }
  snprintf(q, sizeof q, "%s.set", p);
  if (val[1] && data_sets(L, o, val[1], q, d)) rc = HFDEA_ERR_INPUT;
  snprintf(q, sizeof q, "%s.weight", p);
  if (val[2] && hfdea_ld_item_number(L, o, val[2], q, HFDEA_DIM_NONE, &d->weight) == HFDEA_OK &&
      !(d->weight > 0)) {
    hfdea_ld_error(L, o, val[2], q, "must be positive (found %s; expected weight > 0: the "
                   "file's residuals are multiplied by its square root)", val[2]->text);
    rc = HFDEA_ERR_INPUT;
  }
  return rc;
}

static int convert_data(loader *L, int k) {
  const key_src *o = &L->src[k];
  const char *path = hfdea_key_get(k)->path;
  if (list_of_maps(L, o, o->node, path, HFDEA_MAX_CALIBRATE_DATA, "[{file: measured.csv}]"))
    return HFDEA_ERR_INPUT;
  int rc = HFDEA_OK;
  for (int i = 0; i < o->node->n_kids; i++) {
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (one_data(L, o, o->node->kid[i], p, &L->s->inverse.data[i])) rc = HFDEA_ERR_INPUT;
  }
  L->s->inverse.n_data = o->node->n_kids;
  return rc;
}

/* One design quantity {quantity, at, goal | min, max} into *q. */
static int one_quantity(loader *L, const key_src *o, const ynode *it, const char *p,
                        int objective, hfdea_design_quantity *q) {
  static const char *const names[] = {"quantity", "at", "goal", "min", "max"};
  const ynode *val[5];
  int rc = hfdea_ld_item_members(L, o, it, p, names, 5, val);
  char m[FULL_KEY], list[LIST_LEN];
  q->loc = loc_of(o, it);
  snprintf(m, sizeof m, "%s.%s", p, objective ? "min" : "goal");
  if (objective ? (val[3] || val[4]) : val[2] != NULL) {
    hfdea_ld_error(L, o, it, m, "not part of %s (found it; expected %s)",
                   objective ? "the objective" : "a constraint",
                   objective ? "quantity, at and goal" : "quantity, at, min and max");
    rc = HFDEA_ERR_INPUT;
  }
  const char *w[N_QUANTITIES];
  for (int i = 0; i < N_QUANTITIES; i++) w[i] = quantities_[i].name;
  hfdea_ld_list_words(w, N_QUANTITIES, list, sizeof list);
  snprintf(m, sizeof m, "%s.quantity", p);
  const char *name = val[0] ? member_text(L, o, val[0], m) : NULL;
  const int qi = name ? hfdea_design_quantity_find(name) : -1;
  if (qi < 0) {
    const char *best = name ? hfdea_closest_word(name, w, N_QUANTITIES) : NULL;
    hfdea_ld_error(L, o, val[0] ? val[0] : it, m, "%s%s%s%s (found %s%s%s; expected one of %s)",
                   val[0] ? "unknown quantity" : "required key missing",
                   best ? "; did you mean '" : "", best ? best : "", best ? "'?" : "",
                   name ? "'" : "", name ? name : "nothing", name ? "'" : "", list);
    return HFDEA_ERR_INPUT;
  }
  snprintf(q->quantity, sizeof q->quantity, "%s", name);
  snprintf(m, sizeof m, "%s.at", p);
  if (val[1]) {
    q->has_at = 1;
    if (hfdea_ld_item_number(L, o, val[1], m, HFDEA_DIM_VOLTAGE, &q->at)) rc = HFDEA_ERR_INPUT;
  }
  if (objective) {
    snprintf(m, sizeof m, "%s.goal", p);
    const char *g = val[2] ? member_text(L, o, val[2], m) : NULL;
    if (!g || (strcmp(g, "maximize") && strcmp(g, "minimize"))) {
      hfdea_ld_error(L, o, val[2] ? val[2] : it, m, "%s (found %s; expected maximize or "
                     "minimize)", val[2] ? "unknown goal" : "required key missing",
                     g ? g : "nothing");
      return HFDEA_ERR_INPUT;
    }
    q->goal = !strcmp(g, "maximize") ? HFDEA_GOAL_MAXIMIZE : HFDEA_GOAL_MINIMIZE;
    return rc;
  }
  const hfdea_dimension d = quantities_[qi].dim;
  for (int j = 3; j < 5; j++) {
    snprintf(m, sizeof m, "%s.%s", p, names[j]);
    if (val[j] && hfdea_ld_item_number(L, o, val[j], m, d, j == 3 ? &q->min : &q->max))
      rc = HFDEA_ERR_INPUT;
  }
  q->has_min = val[3] != NULL;
  q->has_max = val[4] != NULL;
  snprintf(m, sizeof m, "%s.max", p);
  if (!q->has_min && !q->has_max)
    hfdea_ld_error(L, o, it, m, "a constraint without a limit (found neither min nor max; "
                   "expected e.g. {quantity: %s, min: ...})", name), rc = HFDEA_ERR_INPUT;
  else if (rc == HFDEA_OK && q->has_min && q->has_max && !(q->min <= q->max))
    hfdea_ld_error(L, o, val[4], m, "below min (found min %s, max %s; expected min <= max)",
                   val[3]->text, val[4]->text), rc = HFDEA_ERR_INPUT;
  return rc;
}

static int convert_quantities(loader *L, int k, int objective) {
  const key_src *o = &L->src[k];
  const char *path = hfdea_key_get(k)->path;
  hfdea_inverse *inv = &L->s->inverse;
  if (objective) {
    if (list_of_maps(L, o, o->node, path, 0, "{quantity: axial_strain, at: 2 kV, goal: "
                     "maximize}"))
      return HFDEA_ERR_INPUT;
    return one_quantity(L, o, o->node, path, 1, &inv->objective);
  }
  if (o->node->type == YN_SEQ && o->node->n_kids == 0) return HFDEA_OK; /* [] */
  if (list_of_maps(L, o, o->node, path, HFDEA_MAX_CONSTRAINTS, "[{quantity: pullin_voltage_V, "
                   "min: 2.5 kV}]"))
    return HFDEA_ERR_INPUT;
  int rc = HFDEA_OK;
  for (int i = 0; i < o->node->n_kids; i++) {
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (one_quantity(L, o, o->node->kid[i], p, 0, &inv->constraint[i])) rc = HFDEA_ERR_INPUT;
  }
  inv->n_constraints = o->node->n_kids;
  return rc;
}

int hfdea_ld_convert_inverse(loader *L, int k) {
  const char *path = hfdea_key_get(k)->path;
  if (strstr(path, ".parameters")) return convert_parameters(L, k);
  if (!strcmp(path, "calibrate.data")) return convert_data(L, k);
  return convert_quantities(L, k, !strcmp(path, "optimize.objective"));
}
