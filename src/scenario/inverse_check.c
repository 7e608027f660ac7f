/* The calibrate: and optimize: blocks written back (validate's output and
 * summary.json: they load back to the identical struct) and checked against
 * the resolved scenario (hfdea_check_inverse, after the scenario's own
 * rules).  The rules need the whole scenario: whether a parameter's key is
 * used by the model and the inner study, whether the scenario's own value
 * (the start) is inside the bounds, whether a design quantity can be read
 * from the inner study's run.  Reading the blocks is inverse_keys.c. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/format.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "scenario/scenario_impl.h"
#include "scenario/sweep_space.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum { WHAT_LEN = 1024, TEXT_LEN = 256 };

/* ---- YAML ------------------------------------------------------------------- */

static void yaml_number(FILE *o, const char *name, double v) {
  char text[HFDEA_NUMBER_TEXT];
  fprintf(o, "%s: %s", name, hfdea_format_double(v, text, sizeof text));
}

static void yaml_parameters(FILE *o, const hfdea_inverse *inv) {
  fputc('[', o);
  for (int i = 0; i < inv->n_parameters; i++) {
    const hfdea_inverse_parameter *p = &inv->parameter[i];
    fputs(i ? ", {key: " : "{key: ", o);
    hfdea_yaml_write_string(o, p->key);
    yaml_number(o, ", min", p->min);
    yaml_number(o, ", max", p->max);
    if (p->log) fputs(", log: true", o);
    fputc('}', o);
  }
  fputc(']', o);
}

static void yaml_data(FILE *o, const hfdea_inverse *inv) {
  fputc('[', o);
  for (int i = 0; i < inv->n_data; i++) {
    const hfdea_calibrate_data *d = &inv->data[i];
    fputs(i ? ", {file: " : "{file: ", o);
    hfdea_yaml_write_string(o, d->file);
    if (d->weight != 1.0) yaml_number(o, ", weight", d->weight);
    if (d->n_set) fputs(", set: {", o);
    for (int j = 0; j < d->n_set; j++) {
      const char *eq = strchr(d->set[j], '=');
      fprintf(o, "%s%.*s: ", j ? ", " : "", (int)(eq - d->set[j]), d->set[j]);
      char *end = NULL;
      if (eq[1] != '\0') (void)strtod(eq + 1, &end);
      if (eq[1] == '[' || (end && *end == '\0')) /* a list, or an SI number (inverse_keys.c) */
        fputs(eq + 1, o);
      else
        hfdea_yaml_write_string(o, eq + 1);
    }
    if (d->n_set) fputc('}', o);
    fputc('}', o);
  }
  fputc(']', o);
}

static void yaml_quantity(FILE *o, const hfdea_design_quantity *q, int objective) {
  fputs("{quantity: ", o);
  hfdea_yaml_write_string(o, q->quantity);
  if (q->has_at) yaml_number(o, ", at", q->at);
  if (objective) fprintf(o, ", goal: %s", q->goal == HFDEA_GOAL_MAXIMIZE ? "maximize" : "minimize");
  if (!objective && q->has_min) yaml_number(o, ", min", q->min);
  if (!objective && q->has_max) yaml_number(o, ", max", q->max);
  fputc('}', o);
}

void hfdea_inverse_write_yaml(FILE *o, const hfdea_scenario *s, int k) {
  const char *path = hfdea_key_get(k)->path;
  const hfdea_inverse *inv = &s->inverse;
  if (strstr(path, ".parameters")) {
    yaml_parameters(o, inv);
  } else if (!strcmp(path, "calibrate.data")) {
    yaml_data(o, inv);
  } else if (!strcmp(path, "optimize.objective")) {
    yaml_quantity(o, &inv->objective, 1);
  } else {
    fputc('[', o);
    for (int i = 0; i < inv->n_constraints; i++) {
      if (i) fputs(", ", o);
      yaml_quantity(o, &inv->constraint[i], 0);
    }
    fputc(']', o);
  }
}

/* ---- JSON ------------------------------------------------------------------- */

static void json_member(hfdea_json *j, const char *name, double v) {
  hfdea_json_key(j, name);
  hfdea_json_number(j, v);
}

static void json_quantity(hfdea_json *j, const hfdea_design_quantity *q, int objective) {
  hfdea_json_object(j);
  hfdea_json_key(j, "quantity");
  hfdea_json_string(j, q->quantity);
  if (q->has_at) json_member(j, "at", q->at);
  if (objective) {
    hfdea_json_key(j, "goal");
    hfdea_json_string(j, q->goal == HFDEA_GOAL_MAXIMIZE ? "maximize" : "minimize");
  }
  if (!objective && q->has_min) json_member(j, "min", q->min);
  if (!objective && q->has_max) json_member(j, "max", q->max);
  hfdea_json_close_object(j);
}

static void json_data(hfdea_json *j, const hfdea_calibrate_data *d) {
  hfdea_json_object(j);
  hfdea_json_key(j, "file");
  hfdea_json_string(j, d->file);
  json_member(j, "weight", d->weight);
  hfdea_json_key(j, "set");
  hfdea_json_array(j);
  for (int k = 0; k < d->n_set; k++) hfdea_json_string(j, d->set[k]);
  hfdea_json_close_array(j);
  hfdea_json_close_object(j);
}

void hfdea_inverse_write_json(hfdea_json *j, const hfdea_scenario *s, int k) {
  const char *path = hfdea_key_get(k)->path;
  const hfdea_inverse *inv = &s->inverse;
  if (!strcmp(path, "optimize.objective")) {
    json_quantity(j, &inv->objective, 1);
    return;
  }
  hfdea_json_array(j);
  if (strstr(path, ".parameters"))
    for (int i = 0; i < inv->n_parameters; i++) {
      const hfdea_inverse_parameter *p = &inv->parameter[i];
      hfdea_json_object(j);
      hfdea_json_key(j, "key");
      hfdea_json_string(j, p->key);
      json_member(j, "min", p->min);
      json_member(j, "max", p->max);
      hfdea_json_key(j, "log");
      hfdea_json_bool(j, p->log);
      hfdea_json_close_object(j);
    }
  else if (!strcmp(path, "calibrate.data"))
    for (int i = 0; i < inv->n_data; i++) json_data(j, &inv->data[i]);
  else
    for (int i = 0; i < inv->n_constraints; i++) json_quantity(j, &inv->constraint[i], 0);
  hfdea_json_close_array(j);
}

/* ---- the rules ---------------------------------------------------------------- */

/* Report at an item's location: "file:line:col: path: what", or "--set KEY:
 * path: what" for an item given on the command line. */
static void report(check_ctx *c, hfdea_source_loc loc, const char *path, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static void report(check_ctx *c, hfdea_source_loc loc, const char *path, const char *fmt, ...) {
  char what[WHAT_LEN], base[HFDEA_KEY_LEN];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  snprintf(base, sizeof base, "%.*s", (int)strcspn(path, "["), path);
  if (!c->file)
    hfdea_diag_addf(c->diag, "%s: %s", path, what);
  else if (loc.line > 0)
    hfdea_diag_addf(c->diag, "%s:%d:%d: %s: %s", c->file, loc.line, loc.column, path, what);
  else
    hfdea_diag_addf(c->diag, "--set %s: %s: %s", base, path, what);
  c->n_errors++;
}

/* Parameter i: a key the model and inner study use, its value in the box. */
static void check_parameter(const hfdea_scenario *s, hfdea_scenario *t, check_ctx *c, int i,
                            const char *block) {
  const hfdea_inverse_parameter *p = &s->inverse.parameter[i];
  const int calibrate = s->study == HFDEA_STUDY_CALIBRATE;
  char path[2 * HFDEA_KEY_LEN], why[TEXT_LEN], v[TEXT_LEN], lo[TEXT_LEN], hi[TEXT_LEN];
  snprintf(path, sizeof path, "%s.parameters[%d].key", block, i);
  sweep_key_ref ref;
  hfdea_sweep_key_parse(p->key, &ref); /* (the loader took only numeric keys) */
  if (!hfdea_sweep_key_settable(t, p->key, &ref, why, sizeof why)) {
    report(c, p->loc, path, "%s: %s", p->key, why);
    return;
  }
  const double x = *hfdea_sweep_key_slot(t, &ref);
  const hfdea_dimension d = hfdea_sweep_key_dimension(t, p->key);
  hfdea_format_quantity(x, d, v, sizeof v);
  hfdea_format_quantity(p->min, d, lo, sizeof lo);
  hfdea_format_quantity(p->max, d, hi, sizeof hi);
  const int inside = calibrate ? x > p->min && x < p->max : x >= p->min && x <= p->max;
  if (!inside)
    report(c, p->loc, path, "the scenario's %s (the start) is outside the bounds (found %s; "
           "expected %s%s < value <%s %s: set the key inside them)", p->key, v, lo,
           calibrate ? "" : " =", calibrate ? "" : "=", hi);
}

/* A data file's set: must not give a key the calibration fits (or the list
 * holding one): the fit would override it for that file without a word. */
static void check_sets(const hfdea_scenario *s, check_ctx *c) {
  const hfdea_inverse *inv = &s->inverse;
  for (int i = 0; i < inv->n_data; i++)
    for (int j = 0; j < inv->data[i].n_set; j++) {
      const char *set = inv->data[i].set[j];
      const size_t n = strcspn(set, "=");
      for (int p = 0; p < inv->n_parameters; p++) {
        const char *key = inv->parameter[p].key;
        if (strncmp(key, set, n) || (key[n] && key[n] != '[' && key[n] != '.')) continue;
        char path[2 * HFDEA_KEY_LEN];
        snprintf(path, sizeof path, "calibrate.data[%d].set.%.*s", i, (int)n, set);
        report(c, inv->data[i].set_loc[j], path, "%s is fitted (calibrate.parameters[%d]), so "
               "this value would be replaced by the fit (found %s; expected a key the "
               "calibration does not fit: remove it from set:, or the parameter from "
               "calibrate.parameters)", key, p, set + n + 1);
      }
    }
}

/* Design quantity q (objective or constraint) can be read from the run. */
static void check_quantity(const hfdea_scenario *s, check_ctx *c, const hfdea_design_quantity *q,
                           const char *path) {
  const int pullin = !strcmp(q->quantity, "pullin_voltage_V");
  const hfdea_protocol *pr = &s->protocol;
  if (!strcmp(q->quantity, "blocked_force_N") && !s->load.fixed_length)
    report(c, q->loc, path, "blocked_force_N is the drop of the holding force at a held length "
           "(found load.fixed_length false; expected load.fixed_length: true)");
  if (pullin && (s->inverse.inner_study != HFDEA_STUDY_STATIC ||
                 pr->type != HFDEA_PROTOCOL_STAIRCASE))
    report(c, q->loc, path, "pullin_voltage_V is where a static staircase stops (found study "
           "%s, protocol %s; expected inner_study static and a staircase protocol)",
           hfdea_study_name(s->inverse.inner_study), hfdea_protocol_name(pr->type));
  if (pullin && q->has_at)
    report(c, q->loc, path, "pullin_voltage_V is not read at a level (found at; expected no "
           "at)");
  if (q->has_at && pr->type == HFDEA_PROTOCOL_STAIRCASE && !(q->at >= pr->start && q->at <= pr->max))
    report(c, q->loc, path, "at %.6g V is outside the protocol's levels (found it; expected "
           "protocol.start <= at <= protocol.max, %.6g V to %.6g V)", q->at, pr->start,
           pr->max);
}

/* The block the study needs, and the inner study's kind. */
static int check_block(const hfdea_scenario *s, check_ctx *c, const char *block, int given) {
  if (!given) {
    hfdea_check_report(c, hfdea_key_find("study"), "a %s study needs a %s: section (found "
                       "none; expected %s: {parameters: [...], %s})", block, block, block,
                       !strcmp(block, "calibrate") ? "data: [...]" : "objective: {...}");
    return 0;
  }
  const hfdea_study_type in = s->inverse.inner_study;
  if (in != HFDEA_STUDY_STATIC && in != HFDEA_STUDY_TRANSIENT) {
    char key[64];
    snprintf(key, sizeof key, "%s.inner_study", block);
    hfdea_check_report(c, hfdea_key_find(key), "not a study %s can repeat (found %s; expected "
                       "static or transient)", block, hfdea_study_name(in));
    return 0;
  }
  return 1;
}

int hfdea_check_inverse(const hfdea_scenario *s, check_ctx *c) {
  const int before = c->n_errors;
  const int calibrate = s->study == HFDEA_STUDY_CALIBRATE;
  if (!calibrate && s->study != HFDEA_STUDY_OPTIMIZE) return 0; /* blocks: capabilities */
  const char *block = calibrate ? "calibrate" : "optimize";
  if (!check_block(s, c, block, calibrate ? s->inverse.has_calibrate : s->inverse.has_optimize))
    return c->n_errors - before;
  hfdea_scenario *t = malloc(sizeof *t);
  if (!t) {
    hfdea_diag_addf(c->diag, "%s: out of memory", block);
    return ++c->n_errors - before;
  }
  *t = *s; /* the scenario of one evaluation */
  t->study = s->inverse.inner_study;
  for (int i = 0; i < s->inverse.n_parameters; i++) check_parameter(s, t, c, i, block);
  free(t);
  if (calibrate) check_sets(s, c);
  if (!calibrate) {
    check_quantity(s, c, &s->inverse.objective, "optimize.objective");
    for (int i = 0; i < s->inverse.n_constraints; i++) {
      char path[64];
      snprintf(path, sizeof path, "optimize.constraints[%d]", i);
      check_quantity(s, c, &s->inverse.constraint[i], path);
    }
  }
  return c->n_errors - before;
}
