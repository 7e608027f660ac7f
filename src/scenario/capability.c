/* Capabilities: which model and study use which key, and the check that a
 * scenario gives no setting its model or study cannot honour.
 *
 * The facts live in the key table (keys.c: `use`, `value_use`, KEYF_OFF); this
 * file only evaluates them against a scenario and words the errors.  The rule
 * (scenario_impl.h, docs/scenario-reference.md): a key that is GIVEN must be
 * used by the model and the study; a default is never an error; a KEYF_OFF
 * key may be given at its off value anywhere; an enum value restricted
 * further (value_use: study transient needs a model with dynamics, protocol
 * ramp needs study transient, ...) must fit the other choices, given or
 * defaulted.  A block whose keys are all unused is reported once, at the
 * block, instead of once per key. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/format.h"
#include "scenario/scenario_impl.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum { TEXT_LEN = 256, MSG_LEN = 768, SECTION_KEYS_LEN = 256 };

/* ---- evaluating the table ------------------------------------------------------- */

static unsigned study_bit(hfdea_study_type st, hfdea_fr_method method) {
  switch (st) {
    case HFDEA_STUDY_STATIC: return KEY_S_STATIC;
    case HFDEA_STUDY_TRANSIENT: return KEY_S_TRANSIENT;
    case HFDEA_STUDY_FREQUENCY_RESPONSE:
      return method == HFDEA_FR_SMALL_SIGNAL  ? KEY_S_SMALL_SIGNAL
             : method == HFDEA_FR_TIME_DOMAIN ? KEY_S_TIME_DOMAIN
                                              : KEY_S_FREQUENCY;
    case HFDEA_STUDY_SWEEP: return KEY_S_SWEEP;
    case HFDEA_STUDY_CALIBRATE: return KEY_S_CALIBRATE;
    case HFDEA_STUDY_OPTIMIZE: return KEY_S_OPTIMIZE;
  }
  return 0;
}

static int models_cover(const hfdea_scenario *s, unsigned models) {
  return (models >> s->model) & 1u;
}

/* The study part of `use` covers s: inside a sweep, the sweep's own keys
 * (mask KEY_S_SWEEP alone) and the inner study's keys that a sweep repeats;
 * a calibration or optimization likewise, with its own bit. */
static int studies_cover(const hfdea_scenario *s, unsigned studies) {
  const int inverse = s->study == HFDEA_STUDY_CALIBRATE || s->study == HFDEA_STUDY_OPTIMIZE;
  if (s->study != HFDEA_STUDY_SWEEP && !inverse)
    return (studies & study_bit(s->study, s->frequency_response.method)) != 0;
  if (inverse && (studies & study_bit(s->study, s->frequency_response.method))) return 1;
  if (!(studies & KEY_S_SWEEP)) return 0;
  return (studies == KEY_S_SWEEP && !inverse) ||
         (studies & study_bit(hfdea_scenario_inner_study(s), s->frequency_response.method)) != 0;
}

int hfdea_use_covers(const hfdea_scenario *s, key_use use) {
  return models_cover(s, use.models) && studies_cover(s, use.studies);
}

int hfdea_key_used(const hfdea_scenario *s, int i) {
  return hfdea_use_covers(s, hfdea_key_get(i)->use) && !hfdea_key_idle(s, i, NULL, 0, NULL, 0);
}

int hfdea_key_is_off(const hfdea_scenario *s, int i) {
  const key_info *k = hfdea_key_get(i);
  if (!(k->flags & KEYF_OFF)) return 0;
  const char *p = (const char *)s + k->offset;
  double d;
  int v;
  switch (k->kind) {
    case KEY_NUMBER: memcpy(&d, p, sizeof d); return d == k->def;
    case KEY_INT:
    case KEY_BOOL:
    case KEY_ENUM: memcpy(&v, p, sizeof v); return v == (int)k->def;
    case KEY_COVERAGE:
      return s->electrodes.outer_coverage[0] == 0.0 && s->electrodes.outer_coverage[1] == 1.0;
    case KEY_BRANCHES: return s->material.n_branches == 0;
    case KEY_DEBYE: return s->material.n_debye == 0;
    case KEY_FIELDS: return s->output.fields == HFDEA_FIELDS_NONE;
    default: return 0;
  }
}

/* The value_use entry of enum key i's current value, or NULL. */
static const key_use *value_use_of(const hfdea_scenario *s, int i) {
  const key_info *k = hfdea_key_get(i);
  if (k->kind != KEY_ENUM || !k->value_use) return NULL;
  int v;
  memcpy(&v, (const char *)s + k->offset, sizeof v);
  for (int j = 0; k->names[j]; j++)
    if (j == v) return &k->value_use[j];
  return NULL;
}

/* ---- keys that act only under other choices (KEYF_IF) ----------------------------- */

/* Text into buf (size bytes) when buf is not NULL. */
static void say(char *buf, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static void say(char *buf, size_t size, const char *fmt, ...) {
  if (!buf || !size) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, size, fmt, ap);
  va_end(ap);
}

/* The masks say which model and study read a key; these are the cases where
 * a key they read still changes nothing, because another choice of the
 * scenario leaves it nothing to act on.  Each is refused like an unused key
 * (issue 13), and left out of the resolved scenario (write.c). */
int hfdea_key_idle(const hfdea_scenario *s, int i, char *why, size_t why_size, char *expected,
                   size_t expected_size) {
  const key_info *k = hfdea_key_get(i);
  if (!(k->flags & KEYF_IF)) return 0;
  const hfdea_study_type run = hfdea_scenario_inner_study(s);
  if (!strcmp(k->path, "output.section_scale") && !s->output.plots) {
    say(why, why_size, "section.png, which it scales, is not drawn with output.plots false");
    say(expected, expected_size, "output.plots true");
    return 1;
  }
  if (!strcmp(k->path, "sweep.pullin_tolerance") && s->study == HFDEA_STUDY_SWEEP &&
      s->sweep.inner_study == HFDEA_STUDY_TRANSIENT) {
    say(why, why_size, "a transient inner study records the pull-in it meets without "
        "locating it");
    say(expected, expected_size, "sweep.inner_study static");
    return 1;
  }
  if (!strcmp(k->path, "output.fields") && s->output.fields == HFDEA_FIELDS_TIMES &&
      run == HFDEA_STUDY_STATIC) {
    say(why, why_size, "a static study's levels are voltages, not times");
    say(expected, expected_size, "end, steps (a snapshot per level) or none; times need a "
        "transient study");
    return 1;
  }
  if (!strcmp(k->path, "output.fields") && s->output.fields == HFDEA_FIELDS_STEPS &&
      run == HFDEA_STUDY_TRANSIENT && s->protocol.type != HFDEA_PROTOCOL_STAIRCASE) {
    say(why, why_size, "steps snapshots the end of every dwell, and protocol %s has none",
        hfdea_protocol_name(s->protocol.type));
    say(expected, expected_size, "end, a list of times or none; steps needs a staircase");
    return 1;
  }
  return 0;
}

/* ---- words ------------------------------------------------------------------------ */

/* Append "a, b or c"-style items: `n` items so far, `last` the final one. */
static void append_item(char *buf, size_t size, int n, int last, const char *item) {
  size_t used = strlen(buf);
  if (used >= size) return;
  snprintf(buf + used, size - used, "%s%s", n == 0 ? "" : (last ? " or " : ", "), item);
}

/* Names of the study bits in `studies`, for messages and the reference. */
static void study_list(unsigned studies, char *buf, size_t size) {
  const char *item[8];
  int n = 0;
  if (studies & KEY_S_STATIC) item[n++] = "static";
  if (studies & KEY_S_TRANSIENT) item[n++] = "transient";
  if ((studies & KEY_S_FREQUENCY) == KEY_S_FREQUENCY) item[n++] = "frequency-response";
  else if (studies & KEY_S_SMALL_SIGNAL) item[n++] = "frequency-response (small-signal)";
  else if (studies & KEY_S_TIME_DOMAIN) item[n++] = "frequency-response (time-domain)";
  if (studies == KEY_S_SWEEP) item[n++] = "sweep";
  if (studies & KEY_S_CALIBRATE) item[n++] = "calibrate";
  if (studies & KEY_S_OPTIMIZE) item[n++] = "optimize";
  buf[0] = '\0';
  for (int i = 0; i < n; i++) append_item(buf, size, i, i == n - 1, item[i]);
  const unsigned levels = KEY_S_STATIC | KEY_S_TRANSIENT;
  size_t used = strlen(buf);
  if (studies != KEY_S_SWEEP && (studies & levels) && !(studies & KEY_S_SWEEP))
    snprintf(buf + used, size - used, " (not inside a sweep, calibrate or optimize)");
}

void hfdea_use_describe(const key_use *use, int models, char *buf, size_t size) {
  buf[0] = '\0';
  if (models) {
    const char *const *names = hfdea_model_names();
    int total = 0, n = 0;
    for (int b = 0; names[b]; b++) total += (use->models >> b) & 1u;
    snprintf(buf, size, "model ");
    for (int b = 0; names[b]; b++)
      if ((use->models >> b) & 1u) {
        append_item(buf, size, n, n == total - 1, names[b]);
        n++;
      }
    return;
  }
  char list[TEXT_LEN];
  study_list(use->studies, list, sizeof list);
  snprintf(buf, size, "study %s", list);
}

void hfdea_scenario_study_text(const hfdea_scenario *s, char *buf, size_t size) {
  static const char *const methods[] = {"small-signal", "time-domain", "both"};
  if (s->study == HFDEA_STUDY_FREQUENCY_RESPONSE)
    snprintf(buf, size, "frequency-response (method %s)",
             methods[s->frequency_response.method]);
  else if (s->study == HFDEA_STUDY_SWEEP || s->study == HFDEA_STUDY_CALIBRATE ||
           s->study == HFDEA_STUDY_OPTIMIZE)
    snprintf(buf, size, "%s (inner_study %s)", hfdea_study_name(s->study),
             hfdea_study_name(hfdea_scenario_inner_study(s)));
  else
    snprintf(buf, size, "%s", hfdea_study_name(s->study));
}

/* Compact text of a value node ("40", "[0.4, 0.6]", "a mapping"). */
static void node_text(const ynode *n, char *buf, size_t size) {
  buf[0] = '\0';
  if (!n) return;
  if (n->type == YN_SCALAR) {
    snprintf(buf, size, "%s", n->text);
    return;
  }
  if (n->type == YN_MAP) {
    snprintf(buf, size, "a mapping");
    return;
  }
  snprintf(buf, size, "[");
  for (int i = 0; i < n->n_kids; i++) {
    size_t used = strlen(buf);
    const ynode *it = n->kid[i];
    snprintf(buf + used, size - used, "%s%s", i ? ", " : "",
             it->type == YN_SCALAR ? it->text : "...");
  }
  size_t used = strlen(buf);
  snprintf(buf + used, size - used, "]");
}

/* "model analytic" / "study static" of s, with "(the default)" when so. */
static void choice_text(const hfdea_scenario *s, const check_ctx *c, int models, char *buf,
                        size_t size) {
  char st[TEXT_LEN];
  int k = hfdea_key_find(models ? "model" : "study");
  const int dflt = c->src && c->src[k].origin == SRC_DEFAULT;
  if (models) {
    snprintf(buf, size, "model %s%s", hfdea_model_name(s->model), dflt ? " (the default)" : "");
    return;
  }
  hfdea_scenario_study_text(s, st, sizeof st);
  snprintf(buf, size, "study %s%s", st, dflt ? " (the default)" : "");
}

/* ---- reporting --------------------------------------------------------------------- */

static int given(const check_ctx *c, int k) {
  return c->src && c->src[k].origin != SRC_DEFAULT;
}

/* Why key k (given) is not honoured: "not used by model analytic (...)". */
static void report_unused(const hfdea_scenario *s, check_ctx *c, int k) {
  const key_info *ki = hfdea_key_get(k);
  const int model_ok = models_cover(s, ki->use.models);
  char found[TEXT_LEN], choice[TEXT_LEN], need[TEXT_LEN], off[TEXT_LEN] = "";
  node_text(c->src[k].node, found, sizeof found);
  if (hfdea_use_covers(s, ki->use)) { /* used by both, idle under the other choices */
    hfdea_key_idle(s, k, choice, sizeof choice, need, sizeof need);
    if (c->unused)
      hfdea_diag_addf(c->unused, "%s (no effect: %s)", ki->path, choice);
    else
      hfdea_check_report(c, k, "has no effect here: %s (found %s; expected %s, or no %s: "
                         "remove it or --unset %s)", choice, found, need, ki->path, ki->path);
    return;
  }
  choice_text(s, c, !model_ok, choice, sizeof choice);
  if (c->unused) {
    hfdea_diag_addf(c->unused, "%s (not used by %s)", ki->path, choice);
    return;
  }
  hfdea_use_describe(&ki->use, !model_ok, need, sizeof need);
  if (ki->flags & KEYF_OFF) {
    char d[TEXT_LEN];
    hfdea_key_off_text(k, d, sizeof d);
    snprintf(off, sizeof off, " the value that means off, %s, or", d);
  }
  hfdea_check_report(c, k, "not used by %s (found %s; expected %s, which uses it, or%s no %s: "
                     "remove it or --unset %s)", choice, found, need, off, ki->path, ki->path);
}

/* Report the block `sec` (given, every key unused) once. */
static void report_block(const hfdea_scenario *s, check_ctx *c, int si, const char *keys,
                         int first_key) {
  const char *sec = hfdea_section_get(si);
  const key_info *ki = hfdea_key_get(first_key);
  const int model_ok = models_cover(s, ki->use.models);
  char choice[TEXT_LEN], need[TEXT_LEN];
  choice_text(s, c, !model_ok, choice, sizeof choice);
  if (c->unused) {
    hfdea_diag_addf(c->unused, "%s (a block not used by %s)", sec, choice);
    return;
  }
  hfdea_use_describe(&ki->use, !model_ok, need, sizeof need);
  hfdea_check_report_at(c, &c->sec[si], sec, "this block is not used by %s (found %s: with %s; "
                        "expected %s, or no %s: block: remove it or --unset %s)", choice, sec,
                        keys, need, sec, sec);
}

/* 1 if key k is under section `sec` (at any depth). */
static int under(int k, const char *sec) {
  size_t n = strlen(sec);
  const char *p = hfdea_key_get(k)->path;
  return !strncmp(p, sec, n) && p[n] == '.';
}

/* Blocks of the file all of whose keys are unused (none of them on/off keys)
 * and all of whose given keys offend: one message per block; clears offend[]
 * of those keys and marks them bad. */
static void report_blocks(const hfdea_scenario *s, check_ctx *c, unsigned char *offend,
                          unsigned char *bad) {
  char done[SECTION_KEYS_LEN] = ""; /* the last reported block: skip its sub-blocks */
  for (int si = 1; si < hfdea_section_count(); si++) {
    const char *sec = hfdea_section_get(si);
    /* a block the file wrote; not one that only --set made, nor one of on/off
     * keys (their messages name the off value) */
    if (!c->sec || c->sec[si].origin != SRC_FILE) continue;
    size_t dl = strlen(done);
    if (dl && !strncmp(sec, done, dl) && sec[dl] == '.') continue;
    int all_unused = 1, any = 0, all_offend = 1, first = -1;
    char keys[SECTION_KEYS_LEN] = "";
    for (int k = 0; k < hfdea_key_count(); k++) {
      if (!under(k, sec)) continue;
      if (hfdea_key_used(s, k) || (hfdea_key_get(k)->flags & KEYF_OFF)) all_unused = 0;
      if (!given(c, k) || bad[k]) continue;
      if (!offend[k]) {
        all_offend = 0;
        continue;
      }
      if (first < 0) first = k;
      append_item(keys, sizeof keys, any, 0, hfdea_key_get(k)->path + strlen(sec) + 1);
      any = 1;
    }
    if (!all_unused || !any || !all_offend) continue;
    report_block(s, c, si, keys, first);
    for (int k = 0; k < hfdea_key_count(); k++)
      if (under(k, sec) && offend[k]) offend[k] = 0, bad[k] = 1;
    snprintf(done, sizeof done, "%s", sec);
  }
}

/* The values of enum key k that s could use, "staircase or charge". */
static void usable_values(const hfdea_scenario *s, int k, char *buf, size_t size) {
  const key_info *ki = hfdea_key_get(k);
  int total = 0, n = 0;
  buf[0] = '\0';
  for (int j = 0; ki->names[j]; j++) total += hfdea_use_covers(s, ki->value_use[j]);
  for (int j = 0; ki->names[j]; j++) {
    if (!hfdea_use_covers(s, ki->value_use[j])) continue;
    append_item(buf, size, n, n == total - 1, ki->names[j]);
    n++;
  }
}

/* Enum key k's value needs other models or studies: report it at k, or at the
 * choice (model, study) that came later when k is a default. */
static void report_value(const hfdea_scenario *s, check_ctx *c, int k, const key_use *u) {
  const key_info *ki = hfdea_key_get(k);
  const int by_model = !models_cover(s, u->models);
  int other = hfdea_key_find(by_model ? "model" : "study");
  if (!by_model && s->study == HFDEA_STUDY_SWEEP) other = hfdea_key_find("sweep.inner_study");
  if (!by_model && s->study == HFDEA_STUDY_CALIBRATE)
    other = hfdea_key_find("calibrate.inner_study");
  if (!by_model && s->study == HFDEA_STUDY_OPTIMIZE)
    other = hfdea_key_find("optimize.inner_study");
  int v;
  memcpy(&v, (const char *)s + ki->offset, sizeof v);
  char choice[TEXT_LEN], need[TEXT_LEN], alt[TEXT_LEN];
  choice_text(s, c, by_model, choice, sizeof choice);
  hfdea_use_describe(u, by_model, need, sizeof need);
  usable_values(s, k, alt, sizeof alt);
  const char *why = ki->value_why && ki->value_why[v] ? ki->value_why[v] : NULL;
  const int at_k = !c->src || c->src[k].origin >= c->src[other].origin;
  if (at_k)
    hfdea_check_report(c, k, "%s is not available with %s%s%s (found %s %s; expected "
                       "%s%s%s%s%s)", ki->names[v], choice, why ? ": " : "", why ? why : "",
                       ki->path, ki->names[v], need, alt[0] ? ", or " : "",
                       alt[0] ? ki->path : "", alt[0] ? " " : "", alt);
  else
    hfdea_check_report(c, other, "cannot be combined with %s %s%s%s%s (found %s; expected %s, "
                       "or %s %s)", ki->path, ki->names[v], given(c, k) ? "" : " (the default)",
                       why ? ": " : "", why ? why : "", choice, need, ki->path,
                       alt[0] ? alt : "changed");
}

/* Check the restricted values of the enum keys (study vs model, protocol vs
 * study, ...); returns the keys that clash: bit 0 a model or study value
 * (the model/study pair itself is impossible), bit 1 protocol.type. */
static unsigned check_values(const hfdea_scenario *s, check_ctx *c, unsigned char *bad) {
  unsigned clash = 0;
  const int kproto = hfdea_key_find("protocol.type");
  for (int pass = 0; pass < 2; pass++)
    for (int k = 0; k < hfdea_key_count(); k++) {
      const key_use *u = value_use_of(s, k);
      /* pass 0: the values that restrict the model; pass 1: the rest */
      if (!u || bad[k] || (pass == 0) != (u->models != KEY_M_ALL)) continue;
      if (!hfdea_key_active(s, k) || !hfdea_key_used(s, k) || hfdea_use_covers(s, *u)) continue;
      report_value(s, c, k, u);
      bad[k] = 1;
      clash |= k == kproto ? 2u : 1u;
    }
  return clash;
}

int hfdea_check_capabilities(const hfdea_scenario *s, check_ctx *c, unsigned char *bad) {
  const int before = c->n_errors, n = hfdea_key_count();
  unsigned char offend[256];
  if (n > (int)sizeof offend) return 0; /* cannot happen: the table is static */
  /* an impossible model/study pair uses nothing in particular: say only that */
  const unsigned clash = check_values(s, c, bad);
  if (clash & 1u) return c->n_errors - before;
  for (int k = 0; k < n; k++) {
    const key_info *ki = hfdea_key_get(k);
    offend[k] = given(c, k) && !bad[k] && hfdea_key_active(s, k) && !hfdea_key_used(s, k) &&
                !hfdea_key_is_off(s, k) && !((clash & 2u) && ki->when == WHEN_PROTOCOL);
  }
  report_blocks(s, c, offend, bad);
  for (int k = 0; k < n; k++)
    if (offend[k]) {
      report_unused(s, c, k);
      bad[k] = 1;
    }
  return c->n_errors - before;
}
