/* Loading a scenario: YAML file -> node tree -> per-key sources (file values,
 * then `--set` overrides) -> typed SI values with defaults -> checks.
 *
 * Phases (every phase reports all of its errors; a key that failed is marked
 * "bad" so later rules that depend on it stay quiet instead of cascading):
 *   1. read the file (size cap) and parse it (hfdea_yn_parse);
 *   2. walk the mappings: every key must be known (else "did you mean"), no
 *      duplicates, sections must be mappings;
 *   3. apply the overrides at their keys, as if written there;
 *   4. convert the keys that decide which others are meaningful (model and
 *      protocol types, core type, which sections exist), then every other key:
 *      given and meaningful -> converted; given and not meaningful -> error;
 *      not given -> default or "required";
 *   5. geometry (two of three radii), derived defaults (bulk modulus, output
 *      directory), then hfdea_check_scenario (ranges, cross-field rules), then
 *      the sweep values against the resolved scenario. */
#define _XOPEN_SOURCE 700

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hfdea/status.h"
#include "scenario/scenario_impl.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum { MSG_LEN = 768, WHY_LEN = 512, FULL_KEY = 2 * HFDEA_KEY_LEN, LIST_LEN = 512,
       MAX_CANDIDATES = 128 };

#define BULK_FACTOR 1000.0        /* default bulk modulus = 1000 mu0                 */
#define RADII_REL_TOL 1e-9        /* three radii given: B - A = t within this        */
#define MAX_BRANCH_MODULUS 1e10   /* Pa                                              */
#define MAX_BRANCH_TIME 1e9       /* s                                               */
#define WIDE_INT 1000000000L      /* parse bound of integers; ranges come from table */

typedef struct loader {
  check_ctx c;
  char folder[HFDEA_PATH_LEN];
  key_src *src;
  key_src *sec;
  unsigned char *bad;
  ynode **trees;
  int n_trees, cap_trees;
  hfdea_scenario *s;
  hfdea_source_loc value_loc[HFDEA_MAX_SWEEP_VALUES];
} loader;

/* ---- messages ---------------------------------------------------------------- */

/* Report an error about node n (from origin o) under `path`. */
static void node_error(loader *L, const key_src *o, const ynode *n, const char *path,
                       const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

static void node_error(loader *L, const key_src *o, const ynode *n, const char *path,
                       const char *fmt, ...) {
  char what[MSG_LEN];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  if (o && o->origin == SRC_SET)
    hfdea_diag_addf(L->c.diag, "--set %s: %s: %s", o->set, path, what);
  else
    hfdea_diag_addf(L->c.diag, "%s:%d:%d: %s: %s", L->c.file, n ? n->line : 1,
                    n ? n->column : 1, path, what);
  L->c.n_errors++;
}

static void file_error(loader *L, const char *what) {
  hfdea_diag_addf(L->c.diag, "%s:1:1: file: %s", L->c.file, what);
  L->c.n_errors++;
}

static const char *node_kind(const ynode *n) {
  return n->type == YN_MAP ? "a mapping" : n->type == YN_SEQ ? "a list" : "a single value";
}

/* Join "a" and "b" into "a.b" (or "b" when a is ""). */
static void join(char *out, size_t size, const char *a, const char *b) {
  if (a[0])
    snprintf(out, size, "%s.%s", a, b);
  else
    snprintf(out, size, "%s", b);
}

/* Parent path of a dotted path ("" for top-level keys). */
static void parent_of(const char *path, char *out, size_t size) {
  const char *dot = strrchr(path, '.');
  size_t n = dot ? (size_t)(dot - path) : 0;
  if (n >= size) n = size - 1;
  memcpy(out, path, n);
  out[n] = '\0';
}

static const char *last_part(const char *path) {
  const char *dot = strrchr(path, '.');
  return dot ? dot + 1 : path;
}

/* The member names of section `sec` (last path parts) into cand. */
static int section_members(const char *sec, const char **cand, int max) {
  int n = 0;
  char parent[FULL_KEY];
  for (int k = 0; k < hfdea_key_count() && n < max; k++) {
    parent_of(hfdea_key_get(k)->path, parent, sizeof parent);
    if (!strcmp(parent, sec)) cand[n++] = last_part(hfdea_key_get(k)->path);
  }
  for (int i = 1; i < hfdea_section_count() && n < max; i++) {
    parent_of(hfdea_section_get(i), parent, sizeof parent);
    if (!strcmp(parent, sec)) cand[n++] = last_part(hfdea_section_get(i));
  }
  return n;
}

static void list_words(const char **w, int n, char *buf, size_t size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; i < n && used < size; i++) {
    int m = snprintf(buf + used, size - used, "%s%s", i ? ", " : "", w[i]);
    if (m < 0) return;
    used += (size_t)m;
  }
}

/* ---- phase 2: walking the file's mappings ---------------------------------------- */

static void unknown_key(loader *L, const ynode *kn, const char *sec, const char *full) {
  const char *cand[MAX_CANDIDATES];
  int n = section_members(sec, cand, MAX_CANDIDATES);
  char list[LIST_LEN], hint[FULL_KEY + 64] = "";
  list_words(cand, n, list, sizeof list);
  const char *best = hfdea_closest_word(kn->text, cand, n);
  if (best) {
    snprintf(hint, sizeof hint, "; did you mean '%s'?", best);
  } else {
    /* the right key in the wrong section? */
    for (int k = 0; k < hfdea_key_count(); k++)
      if (!strcmp(last_part(hfdea_key_get(k)->path), kn->text)) {
        snprintf(hint, sizeof hint, "; did you mean '%s'?", hfdea_key_get(k)->path);
        break;
      }
  }
  node_error(L, NULL, kn, full, "unknown key%s (found '%s'; expected one of %s%s%s)", hint,
             kn->text, sec[0] ? sec : "the top-level keys", sec[0] ? ": " : ": ", list);
}

static void walk_map(loader *L, const ynode *map, const char *sec) {
  for (int i = 0; i + 1 < map->n_kids; i += 2) {
    if (L->c.n_errors > HFDEA_MAX_DIAGNOSTICS) return;
    const ynode *kn = map->kid[i], *vn = map->kid[i + 1];
    if (kn->type != YN_SCALAR || !kn->text[0]) {
      node_error(L, NULL, kn, sec[0] ? sec : "file",
                 "keys must be plain words (found %s as a key; expected e.g. length)",
                 kn->type == YN_SCALAR ? "an empty string" : node_kind(kn));
      continue;
    }
    char full[FULL_KEY];
    join(full, sizeof full, sec, kn->text);
    int si = hfdea_section_find(full);
    if (si > 0) {
      if (L->sec[si].origin != SRC_DEFAULT) {
        node_error(L, NULL, kn, full, "duplicate key (first at line %d; expected each key "
                   "once)", L->sec[si].line);
        continue;
      }
      L->sec[si].origin = SRC_FILE;
      L->sec[si].line = kn->line;
      L->sec[si].column = kn->column;
      L->sec[si].node = vn;
      if (vn->type != YN_MAP) {
        const char *cand[MAX_CANDIDATES];
        char list[LIST_LEN];
        list_words(cand, section_members(full, cand, MAX_CANDIDATES), list, sizeof list);
        node_error(L, NULL, vn, full, "must be a mapping (found %s; expected keys: %s)",
                   node_kind(vn), list);
        continue;
      }
      walk_map(L, vn, full);
      continue;
    }
    int k = hfdea_key_find(full);
    if (k < 0) {
      unknown_key(L, kn, sec, full);
      continue;
    }
    if (L->src[k].origin != SRC_DEFAULT) {
      node_error(L, NULL, kn, full, "duplicate key (first at line %d; expected each key once)",
                 L->src[k].line);
      L->bad[k] = 1;
      continue;
    }
    L->src[k].origin = SRC_FILE;
    L->src[k].line = vn->line;
    L->src[k].column = vn->column;
    L->src[k].node = vn;
  }
}

/* ---- phase 3: overrides ------------------------------------------------------------ */

static int keep_tree(loader *L, ynode *t) {
  if (L->n_trees == L->cap_trees) {
    int cap = L->cap_trees ? 2 * L->cap_trees : 8;
    ynode **p = realloc(L->trees, (size_t)cap * sizeof *p);
    if (!p) return HFDEA_ERR_MEMORY;
    L->trees = p;
    L->cap_trees = cap;
  }
  L->trees[L->n_trees++] = t;
  return HFDEA_OK;
}

static int apply_override(loader *L, const hfdea_override *o) {
  const char *key = o->key ? o->key : "";
  if (!key[0]) {
    hfdea_diag_addf(L->c.diag, "--set: empty key (found '=%s'; expected KEY=VALUE, e.g. "
                    "geometry.length=\"30 mm\")", o->value ? o->value : "");
    L->c.n_errors++;
    return HFDEA_OK;
  }
  key_src origin = {SRC_SET, 0, 0, NULL, key};
  int k = hfdea_key_find(key);
  if (k < 0) {
    int si = hfdea_section_find(key);
    if (si >= 0) {
      const char *cand[MAX_CANDIDATES];
      char list[LIST_LEN];
      list_words(cand, section_members(key, cand, MAX_CANDIDATES), list, sizeof list);
      node_error(L, &origin, NULL, key, "a section, not a value (found '%s'; expected one of "
                 "its keys: %s)", key, list);
      return HFDEA_OK;
    }
    const char *cand[MAX_CANDIDATES];
    int n = 0;
    for (int i = 0; i < hfdea_key_count() && n < MAX_CANDIDATES; i++)
      cand[n++] = hfdea_key_get(i)->path;
    const char *best = hfdea_closest_word(key, cand, n);
    char hint[FULL_KEY + 32] = "";
    if (best) snprintf(hint, sizeof hint, "; did you mean '%s'?", best);
    node_error(L, &origin, NULL, key, "unknown key%s (found '%s'; expected a key path such as "
               "geometry.inner_radius)", hint, key);
    return HFDEA_OK;
  }
  const char *value = o->value ? o->value : "";
  char where[FULL_KEY + 8];
  snprintf(where, sizeof where, "--set %s", key);
  ynode *tree = NULL;
  int rc = hfdea_yn_parse(value, strlen(value), where, 0, &tree, L->c.diag);
  if (rc == HFDEA_ERR_MEMORY) return rc;
  if (rc) {
    L->c.n_errors++;
    L->bad[k] = 1;
    L->src[k] = origin;
    return HFDEA_OK;
  }
  if (!tree) {
    node_error(L, &origin, NULL, key, "empty value (found '%s='; expected %s=VALUE, e.g. "
               "%s=%s)", key, key, key, hfdea_key_get(k)->example);
    L->bad[k] = 1;
    L->src[k] = origin;
    return HFDEA_OK;
  }
  if (keep_tree(L, tree)) {
    hfdea_yn_free(&tree);
    return HFDEA_ERR_MEMORY;
  }
  L->src[k] = origin;
  L->src[k].node = tree;
  L->bad[k] = 0;
  /* the sections on the way exist now */
  char parent[FULL_KEY];
  parent_of(key, parent, sizeof parent);
  while (parent[0]) {
    int si = hfdea_section_find(parent);
    if (si > 0 && L->sec[si].origin == SRC_DEFAULT) L->sec[si] = origin;
    char up[FULL_KEY];
    parent_of(parent, up, sizeof up);
    memcpy(parent, up, sizeof parent);
  }
  /* `--set load.prestretch` replaces the file's hanging_mass and vice versa */
  int km = hfdea_key_find("load.hanging_mass"), kp = hfdea_key_find("load.prestretch");
  if (k == km && L->src[kp].origin == SRC_FILE) memset(&L->src[kp], 0, sizeof L->src[kp]);
  if (k == kp && L->src[km].origin == SRC_FILE) memset(&L->src[km], 0, sizeof L->src[km]);
  return HFDEA_OK;
}

/* ---- phase 4: conversion ----------------------------------------------------------- */

/* What key k expects, for messages. */
static void expected_text(const hfdea_scenario *s, int k, char *buf, size_t size) {
  const key_info *ki = hfdea_key_get(k);
  switch (ki->kind) {
    case KEY_NUMBER: {
      hfdea_dimension d = hfdea_key_dimension(s, k);
      if (d == HFDEA_DIM_NONE)
        snprintf(buf, size, "a number, e.g. %s", ki->example);
      else if (d == ki->dim)
        snprintf(buf, size, "a %s, e.g. %s", hfdea_dimension_name(d), ki->example);
      else
        snprintf(buf, size, "a %s in %s", hfdea_dimension_name(d), hfdea_dimension_si_unit(d));
      return;
    }
    case KEY_INT: snprintf(buf, size, "an integer, e.g. %s", ki->example); return;
    case KEY_BOOL: snprintf(buf, size, "true or false"); return;
    case KEY_ENUM: {
      const char *w[16];
      int n = 0;
      while (ki->names[n] && n < 16) w[n] = ki->names[n], n++;
      char list[LIST_LEN];
      list_words(w, n, list, sizeof list);
      snprintf(buf, size, "one of %s", list);
      return;
    }
    default: snprintf(buf, size, "e.g. %s", ki->example); return;
  }
}

static int is_null_text(const ynode *n) {
  if (n->quoted) return 0;
  return !n->text[0] || !strcmp(n->text, "~") || !strcmp(n->text, "null") ||
         !strcmp(n->text, "Null") || !strcmp(n->text, "NULL");
}

/* The text of a single-valued key, or NULL after reporting why not. */
static const char *scalar_of(loader *L, int k) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  char exp[LIST_LEN];
  expected_text(L->s, k, exp, sizeof exp);
  if (n->type != YN_SCALAR) {
    node_error(L, o, n, hfdea_key_get(k)->path, "must be a single value (found %s; expected "
               "%s)", node_kind(n), exp);
    return NULL;
  }
  if (is_null_text(n)) {
    node_error(L, o, n, hfdea_key_get(k)->path, "missing value (found nothing; expected %s)",
               exp);
    return NULL;
  }
  return n->text;
}

static int set_string(loader *L, int k, const char *text) {
  const key_info *ki = hfdea_key_get(k);
  size_t len = strlen(text);
  if (len + 1 > ki->size) {
    node_error(L, &L->src[k], L->src[k].node, ki->path, "too long (found %zu characters; "
               "expected at most %zu)", len, ki->size - 1);
    return HFDEA_ERR_INPUT;
  }
  char *dst = hfdea_key_string(L->s, k);
  memset(dst, 0, ki->size);
  memcpy(dst, text, len);
  return HFDEA_OK;
}

static int convert_path(loader *L, int k, const char *text) {
  const key_info *ki = hfdea_key_get(k);
  char joined[2 * HFDEA_PATH_LEN], resolved[PATH_MAX];
  if (text[0] == '/')
    snprintf(joined, sizeof joined, "%s", text);
  else
    snprintf(joined, sizeof joined, "%s/%s", L->folder, text);
  struct stat st;
  if (!realpath(joined, resolved) || stat(resolved, &st) != 0 || !S_ISREG(st.st_mode)) {
    node_error(L, &L->src[k], L->src[k].node, ki->path, "file not found (found '%s', looked "
               "for '%s'; expected an existing file, relative to the scenario's folder)", text,
               joined);
    return HFDEA_ERR_INPUT;
  }
  return set_string(L, k, resolved);
}

/* One number item of a list (coverage, fields, values, ...). */
static int item_number(loader *L, const key_src *o, const ynode *n, const char *path,
                       hfdea_dimension d, double *v) {
  char why[WHY_LEN];
  if (n->type != YN_SCALAR) {
    node_error(L, o, n, path, "must be a single value (found %s; expected a %s)", node_kind(n),
               hfdea_dimension_name(d));
    return HFDEA_ERR_INPUT;
  }
  if (hfdea_parse_quantity(n->text, d, v, why, sizeof why)) {
    node_error(L, o, n, path, "%s", why);
    return HFDEA_ERR_INPUT;
  }
  return HFDEA_OK;
}

static int convert_coverage(loader *L, int k) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  const char *path = hfdea_key_get(k)->path;
  if (n->type != YN_SEQ || n->n_kids != 2) {
    node_error(L, o, n, path, "must be a list of two fractions (found %s%s; expected e.g. "
               "[0.0, 1.0])", node_kind(n), n->type == YN_SEQ ? " of another length" : "");
    return HFDEA_ERR_INPUT;
  }
  double c[2];
  for (int i = 0; i < 2; i++) {
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (item_number(L, o, n->kid[i], p, HFDEA_DIM_NONE, &c[i])) return HFDEA_ERR_INPUT;
  }
  L->s->electrodes.outer_coverage[0] = c[0];
  L->s->electrodes.outer_coverage[1] = c[1];
  return HFDEA_OK;
}

static int convert_fields(loader *L, int k) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  const char *path = hfdea_key_get(k)->path;
  hfdea_output *out = &L->s->output;
  if (n->type == YN_MAP) {
    node_error(L, o, n, path, "must be end, steps, none or a list (found a mapping; expected "
               "e.g. [end] or [1 s, 2 s, end])");
    return HFDEA_ERR_INPUT;
  }
  const ynode *one[1] = {n};
  const ynode *const *items = n->type == YN_SEQ ? (const ynode *const *)n->kid : one;
  int count = n->type == YN_SEQ ? n->n_kids : 1;
  int steps = 0, end = 0, none = 0, nt = 0, rc = HFDEA_OK;
  for (int i = 0; i < count; i++) {
    const ynode *it = items[i];
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (it->type == YN_SCALAR && !strcmp(it->text, "end")) {
      end = 1;
    } else if (it->type == YN_SCALAR && !strcmp(it->text, "steps")) {
      steps = 1;
    } else if (it->type == YN_SCALAR && !strcmp(it->text, "none")) {
      none = 1;
    } else {
      double t;
      if (item_number(L, o, it, p, HFDEA_DIM_TIME, &t)) {
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      if (nt >= HFDEA_MAX_FIELD_TIMES) {
        node_error(L, o, it, path, "too many snapshot times (found more than %d; expected at "
                   "most %d)", HFDEA_MAX_FIELD_TIMES, HFDEA_MAX_FIELD_TIMES);
        return HFDEA_ERR_INPUT;
      }
      if (t < 0 || (nt > 0 && !(t > out->field_times[nt - 1]))) {
        node_error(L, o, it, p, "snapshot times must be non-negative and increasing (found "
                   "%s; expected a time after the previous one)", it->text);
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      out->field_times[nt++] = t;
    }
  }
  if (rc) return rc;
  if ((none && (count > 1)) || (steps && nt > 0)) {
    node_error(L, o, n, path, "cannot combine these (found %s%s%s; expected none alone, steps "
               "[+ end], or times [+ end])", none ? "none " : "", steps ? "steps " : "",
               nt ? "times" : "");
    return HFDEA_ERR_INPUT;
  }
  out->n_field_times = nt;
  out->fields_end = end;
  if (none || count == 0)
    out->fields = HFDEA_FIELDS_NONE;
  else if (steps)
    out->fields = HFDEA_FIELDS_STEPS;
  else if (nt)
    out->fields = HFDEA_FIELDS_TIMES;
  else
    out->fields = HFDEA_FIELDS_END;
  return HFDEA_OK;
}

static int convert_values(loader *L, int k) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  const char *path = hfdea_key_get(k)->path;
  int kp = hfdea_key_find("sweep.parameter");
  if (L->bad[kp] || !hfdea_scenario_key_is_numeric(L->s->sweep.parameter))
    return HFDEA_ERR_INPUT; /* the parameter's error says it all */
  hfdea_dimension d = hfdea_key_dimension(L->s, hfdea_key_find(L->s->sweep.parameter));
  if (n->type != YN_SEQ || n->n_kids == 0) {
    node_error(L, o, n, path, "must be a non-empty list (found %s; expected e.g. [50 um, "
               "100 um])", n->type == YN_SEQ ? "an empty list" : node_kind(n));
    return HFDEA_ERR_INPUT;
  }
  if (n->n_kids > HFDEA_MAX_SWEEP_VALUES) {
    node_error(L, o, n, path, "too many values (found %d; expected at most %d)", n->n_kids,
               HFDEA_MAX_SWEEP_VALUES);
    return HFDEA_ERR_INPUT;
  }
  int rc = HFDEA_OK;
  for (int i = 0; i < n->n_kids; i++) {
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (item_number(L, o, n->kid[i], p, d, &L->s->sweep.values[i])) rc = HFDEA_ERR_INPUT;
    L->value_loc[i].line = n->kid[i]->line;
    L->value_loc[i].column = n->kid[i]->column;
  }
  L->s->sweep.n_values = n->n_kids;
  return rc;
}

/* Check the members of one list-item mapping against `names`; returns -1 and
 * reports on an unknown or duplicate member, else fills idx[] per pair. */
static int item_members(loader *L, const key_src *o, const ynode *map, const char *path,
                        const char *const *names, int n_names, const ynode **val) {
  int rc = HFDEA_OK;
  for (int j = 0; j < n_names; j++) val[j] = NULL;
  for (int i = 0; i + 1 < map->n_kids; i += 2) {
    const ynode *kn = map->kid[i];
    char p[FULL_KEY];
    int j = -1;
    if (kn->type == YN_SCALAR)
      for (int m = 0; m < n_names; m++)
        if (!strcmp(kn->text, names[m])) j = m;
    snprintf(p, sizeof p, "%s.%s", path, kn->type == YN_SCALAR ? kn->text : "?");
    if (j < 0) {
      const char *best = kn->type == YN_SCALAR ? hfdea_closest_word(kn->text, names, n_names)
                                               : NULL;
      char list[LIST_LEN], hint[HFDEA_KEY_LEN + 32] = "";
      list_words((const char **)names, n_names, list, sizeof list);
      if (best) snprintf(hint, sizeof hint, "; did you mean '%s'?", best);
      node_error(L, o, kn, p, "unknown key%s (found '%s'; expected one of %s)", hint,
                 kn->type == YN_SCALAR ? kn->text : node_kind(kn), list);
      rc = HFDEA_ERR_INPUT;
    } else if (val[j]) {
      node_error(L, o, kn, p, "duplicate key (first at line %d; expected each key once)",
                 val[j]->line);
      rc = HFDEA_ERR_INPUT;
    } else {
      val[j] = map->kid[i + 1];
    }
  }
  return rc;
}

static int convert_branches(loader *L, int k) {
  static const char *const names[] = {"shear_modulus", "relaxation_time"};
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  const char *path = hfdea_key_get(k)->path;
  if (n->type != YN_SEQ) {
    node_error(L, o, n, path, "must be a list of branches (found %s; expected e.g. "
               "[{shear_modulus: 20 kPa, relaxation_time: 0.5 s}])", node_kind(n));
    return HFDEA_ERR_INPUT;
  }
  if (n->n_kids > HFDEA_MAX_BRANCHES) {
    node_error(L, o, n, path, "too many branches (found %d; expected at most %d)", n->n_kids,
               HFDEA_MAX_BRANCHES);
    return HFDEA_ERR_INPUT;
  }
  int rc = HFDEA_OK;
  for (int i = 0; i < n->n_kids; i++) {
    const ynode *it = n->kid[i];
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (it->type != YN_MAP) {
      node_error(L, o, it, p, "must be a mapping (found %s; expected {shear_modulus: ..., "
                 "relaxation_time: ...})", node_kind(it));
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    const ynode *val[2];
    if (item_members(L, o, it, p, names, 2, val)) rc = HFDEA_ERR_INPUT;
    static const hfdea_dimension dims[2] = {HFDEA_DIM_PRESSURE, HFDEA_DIM_TIME};
    static const double maxima[2] = {MAX_BRANCH_MODULUS, MAX_BRANCH_TIME};
    double v[2] = {0, 0};
    for (int j = 0; j < 2; j++) {
      char q[FULL_KEY];
      snprintf(q, sizeof q, "%s.%s", p, names[j]);
      if (!val[j]) {
        node_error(L, o, it, q, "required key missing (found no %s; expected a positive %s)",
                   names[j], hfdea_dimension_name(dims[j]));
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      if (item_number(L, o, val[j], q, dims[j], &v[j])) {
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      if (!(v[j] > 0 && v[j] <= maxima[j])) {
        char a[64];
        hfdea_format_quantity(maxima[j], dims[j], a, sizeof a);
        node_error(L, o, val[j], q, "out of range (found %s; expected 0 < value <= %s)",
                   val[j]->text, a);
        rc = HFDEA_ERR_INPUT;
      }
    }
    L->s->material.branch[i].shear_modulus = v[0];
    L->s->material.branch[i].relaxation_time = v[1];
  }
  L->s->material.n_branches = n->n_kids;
  return rc;
}

static int convert_expect(loader *L, int k) {
  static const char *const names[] = {"quantity", "at", "value", "rel_tol", "abs_tol",
                                      "trend"};
  enum { E_QUANTITY, E_AT, E_VALUE, E_REL, E_ABS, E_TREND, E_COUNT };
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  const char *path = hfdea_key_get(k)->path;
  if (n->type != YN_SEQ) {
    node_error(L, o, n, path, "must be a list (found %s; expected e.g. - {quantity: "
               "steady.axial_strain, at: 2 kV, value: 0.015, rel_tol: 0.02})", node_kind(n));
    return HFDEA_ERR_INPUT;
  }
  if (n->n_kids > HFDEA_MAX_EXPECT) {
    node_error(L, o, n, path, "too many expectations (found %d; expected at most %d)",
               n->n_kids, HFDEA_MAX_EXPECT);
    return HFDEA_ERR_INPUT;
  }
  int rc = HFDEA_OK;
  for (int i = 0; i < n->n_kids; i++) {
    const ynode *it = n->kid[i];
    hfdea_expect *e = &L->s->expect[i];
    char p[FULL_KEY], q[FULL_KEY + 16];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (it->type != YN_MAP) {
      node_error(L, o, it, p, "must be a mapping (found %s; expected {quantity: ..., value: "
                 "...})", node_kind(it));
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    const ynode *val[E_COUNT];
    if (item_members(L, o, it, p, names, E_COUNT, val)) rc = HFDEA_ERR_INPUT;
    e->loc.line = it->line;
    e->loc.column = it->column;
    e->rel_tol = -1;
    e->abs_tol = -1;
    snprintf(q, sizeof q, "%s.quantity", p);
    if (!val[E_QUANTITY] || val[E_QUANTITY]->type != YN_SCALAR) {
      node_error(L, o, val[E_QUANTITY] ? val[E_QUANTITY] : it, q, "required (found %s; "
                 "expected steady.<column>, history.<column> or summary.<key>)",
                 val[E_QUANTITY] ? node_kind(val[E_QUANTITY]) : "nothing");
      rc = HFDEA_ERR_INPUT;
    } else {
      const char *t = val[E_QUANTITY]->text;
      int kind_ok = !strncmp(t, "steady.", 7) || !strncmp(t, "history.", 8) ||
                    !strncmp(t, "summary.", 8) || !strncmp(t, "sweep.", 6);
      const char *dot = strchr(t, '.');
      if (!kind_ok || !dot[1] || strlen(t) >= sizeof e->quantity) {
        node_error(L, o, val[E_QUANTITY], q, "not a quantity (found '%s'; expected "
                   "steady.<column>, history.<column>, sweep.<column> or summary.<key>)", t);
        rc = HFDEA_ERR_INPUT;
      } else {
        memset(e->quantity, 0, sizeof e->quantity);
        memcpy(e->quantity, t, strlen(t));
      }
    }
    /* trend: increasing | decreasing, instead of a value */
    if (val[E_TREND]) {
      snprintf(q, sizeof q, "%s.trend", p);
      const char *tt = val[E_TREND]->type == YN_SCALAR ? val[E_TREND]->text : NULL;
      if (tt && !strcmp(tt, "increasing")) {
        e->trend = HFDEA_TREND_INCREASING;
      } else if (tt && !strcmp(tt, "decreasing")) {
        e->trend = HFDEA_TREND_DECREASING;
      } else {
        node_error(L, o, val[E_TREND], q, "not a trend (found %s%s%s; expected increasing or "
                   "decreasing)", tt ? "'" : "", tt ? tt : node_kind(val[E_TREND]), tt ? "'" : "");
        rc = HFDEA_ERR_INPUT;
      }
      if (!strncmp(e->quantity, "summary.", 8)) {
        node_error(L, o, val[E_TREND], q, "a summary value has no trend (found %s; expected a "
                   "steady.<column>, history.<column> or sweep.<column> quantity)",
                   e->quantity);
        rc = HFDEA_ERR_INPUT;
      }
      for (int j = E_VALUE; j <= E_ABS; j++)
        if (val[j]) {
          snprintf(q, sizeof q, "%s.%s", p, names[j]);
          node_error(L, o, val[j], q, "not used with a trend (found %s with trend %s; expected "
                     "either value (and its tolerances) or trend)", names[j], tt ? tt : "?");
          rc = HFDEA_ERR_INPUT;
        }
    } else if (!strncmp(e->quantity, "sweep.", 6)) {
      snprintf(q, sizeof q, "%s.trend", p);
      node_error(L, o, it, q, "required for a sweep quantity (found no trend; expected trend: "
                 "increasing or decreasing over the swept values)");
      rc = HFDEA_ERR_INPUT;
    }
    snprintf(q, sizeof q, "%s.value", p);
    if (val[E_TREND]) {
      /* the trend replaces the value */
    } else if (!val[E_VALUE]) {
      node_error(L, o, it, q, "required key missing (found no value; expected the expected "
                 "number)");
      rc = HFDEA_ERR_INPUT;
    } else if (val[E_VALUE]->type != YN_SCALAR) {
      node_error(L, o, val[E_VALUE], q, "must be a single value (found %s; expected a number)",
                 node_kind(val[E_VALUE]));
      rc = HFDEA_ERR_INPUT;
    } else {
      char why[WHY_LEN];
      hfdea_dimension d;
      if (hfdea_parse_quantity_any(val[E_VALUE]->text, &e->value, &d, why, sizeof why)) {
        node_error(L, o, val[E_VALUE], q, "%s", why);
        rc = HFDEA_ERR_INPUT;
      }
    }
    if (val[E_AT]) {
      snprintf(q, sizeof q, "%s.at", p);
      char why[WHY_LEN];
      hfdea_dimension d = HFDEA_DIM_NONE;
      if (val[E_AT]->type != YN_SCALAR ||
          hfdea_parse_quantity_any(val[E_AT]->text, &e->at, &d, why, sizeof why)) {
        node_error(L, o, val[E_AT], q, "%s", val[E_AT]->type != YN_SCALAR
                                                ? "must be a single value (found a collection; "
                                                  "expected e.g. 2 kV or 5 s)"
                                                : why);
        rc = HFDEA_ERR_INPUT;
      } else {
        int steady = !strncmp(e->quantity, "steady.", 7);
        int history = !strncmp(e->quantity, "history.", 8);
        int sweep = !strncmp(e->quantity, "sweep.", 6);
        if (((steady || sweep) && d != HFDEA_DIM_NONE && d != HFDEA_DIM_VOLTAGE) ||
            (history && d != HFDEA_DIM_NONE && d != HFDEA_DIM_TIME) ||
            (!steady && !history && !sweep && e->quantity[0])) {
          node_error(L, o, val[E_AT], q, "wrong kind of 'at' (found %s, a %s; expected %s)",
                     val[E_AT]->text, hfdea_dimension_name(d),
                     steady || sweep ? "a voltage" : history ? "a time"
                                                    : "no 'at' for summary values");
          rc = HFDEA_ERR_INPUT;
        } else if ((steady || history) && e->trend != HFDEA_TREND_NONE) {
          node_error(L, o, val[E_AT], q, "not used with a %s trend (found at: %s; expected "
                     "no 'at': the trend runs over every row of %s)", steady ? "steady" :
                     "history", val[E_AT]->text, steady ? "steady.csv" : "history.csv");
          rc = HFDEA_ERR_INPUT;
        }
        e->has_at = 1;
        snprintf(e->at_unit_dimension, sizeof e->at_unit_dimension, "%s",
                 d == HFDEA_DIM_VOLTAGE ? "voltage" : d == HFDEA_DIM_TIME ? "time" : "");
      }
    }
    for (int j = E_REL; j <= E_ABS; j++) {
      if (!val[j]) continue;
      snprintf(q, sizeof q, "%s.%s", p, names[j]);
      double t;
      if (item_number(L, o, val[j], q, HFDEA_DIM_NONE, &t)) {
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      if (t < 0) {
        node_error(L, o, val[j], q, "must not be negative (found %s; expected >= 0)",
                   val[j]->text);
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      if (j == E_REL)
        e->rel_tol = t;
      else
        e->abs_tol = t;
    }
  }
  L->s->n_expect = n->n_kids;
  return rc;
}

/* Convert the given value of key k into the scenario. */
static int convert_key(loader *L, int k) {
  const key_info *ki = hfdea_key_get(k);
  const key_src *o = &L->src[k];
  char why[WHY_LEN];
  switch (ki->kind) {
    case KEY_COVERAGE: return convert_coverage(L, k);
    case KEY_FIELDS: return convert_fields(L, k);
    case KEY_VALUES: return convert_values(L, k);
    case KEY_BRANCHES: return convert_branches(L, k);
    case KEY_EXPECT: return convert_expect(L, k);
    default: break;
  }
  const char *text = scalar_of(L, k);
  if (!text) return HFDEA_ERR_INPUT;
  switch (ki->kind) {
    case KEY_NUMBER: {
      double v;
      if (hfdea_parse_quantity(text, hfdea_key_dimension(L->s, k), &v, why, sizeof why)) {
        node_error(L, o, o->node, ki->path, "%s", why);
        return HFDEA_ERR_INPUT;
      }
      *hfdea_key_number(L->s, k) = v;
      return HFDEA_OK;
    }
    case KEY_INT: {
      long v;
      if (hfdea_parse_int(text, -WIDE_INT, WIDE_INT, &v, why, sizeof why)) {
        node_error(L, o, o->node, ki->path, "%s", why);
        return HFDEA_ERR_INPUT;
      }
      if (!strcmp(ki->path, "hfdea") && v != 1) {
        node_error(L, o, o->node, ki->path, "unsupported schema version (found %ld; expected "
                   "1)", v);
        return HFDEA_ERR_INPUT;
      }
      *hfdea_key_int(L->s, k) = (int)v;
      return HFDEA_OK;
    }
    case KEY_BOOL: {
      static const char *const t[] = {"true", "True", "TRUE"}, *const f[] = {"false", "False",
                                                                             "FALSE"};
      for (int i = 0; i < 3; i++) {
        if (!strcmp(text, t[i])) return *hfdea_key_int(L->s, k) = 1, HFDEA_OK;
        if (!strcmp(text, f[i])) return *hfdea_key_int(L->s, k) = 0, HFDEA_OK;
      }
      node_error(L, o, o->node, ki->path, "not a boolean (found '%s'; expected true or false)",
                 text);
      return HFDEA_ERR_INPUT;
    }
    case KEY_ENUM: {
      int n = 0;
      for (; ki->names[n]; n++)
        if (!strcmp(text, ki->names[n])) return *hfdea_key_int(L->s, k) = n, HFDEA_OK;
      const char *best = hfdea_closest_word(text, ki->names, n);
      char exp[LIST_LEN], hint[HFDEA_KEY_LEN + 32] = "";
      expected_text(L->s, k, exp, sizeof exp);
      if (best) snprintf(hint, sizeof hint, "; did you mean '%s'?", best);
      node_error(L, o, o->node, ki->path, "unknown value%s (found '%s'; expected %s)", hint,
                 text, exp);
      return HFDEA_ERR_INPUT;
    }
    case KEY_STRING:
    case KEY_KEYNAME: return set_string(L, k, text);
    case KEY_PATH: return convert_path(L, k, text);
    default: return HFDEA_ERR_INTERNAL;
  }
}

/* Default of key k (those without custom rules). */
static void set_default(loader *L, int k) {
  const key_info *ki = hfdea_key_get(k);
  hfdea_scenario *s = L->s;
  switch (ki->kind) {
    case KEY_NUMBER: *hfdea_key_number(s, k) = ki->def; return;
    case KEY_INT:
    case KEY_BOOL:
    case KEY_ENUM: *hfdea_key_int(s, k) = (int)ki->def; return;
    case KEY_COVERAGE:
      s->electrodes.outer_coverage[0] = 0.0;
      s->electrodes.outer_coverage[1] = 1.0;
      return;
    case KEY_FIELDS:
      s->output.fields = HFDEA_FIELDS_END;
      s->output.fields_end = 1;
      return;
    default: return; /* strings "", lists empty */
  }
}

static int given(const loader *L, int k) { return L->src[k].origin != SRC_DEFAULT; }

static void required_missing(loader *L, int k) {
  char exp[LIST_LEN];
  expected_text(L->s, k, exp, sizeof exp);
  hfdea_check_report(&L->c, k, "required key missing (found nothing; expected %s)", exp);
  L->bad[k] = 1;
}

/* Convert key k if given (and meaningful), else default it. */
static void resolve_key(loader *L, int k) {
  const key_info *ki = hfdea_key_get(k);
  if (L->bad[k]) return;
  int active = hfdea_key_active(L->s, k);
  if (given(L, k)) {
    if (!active) {
      char why[LIST_LEN];
      hfdea_key_inactive_reason(L->s, k, why, sizeof why);
      node_error(L, &L->src[k], L->src[k].node, ki->path, "%s", why);
      L->bad[k] = 1;
      return;
    }
    if (convert_key(L, k)) L->bad[k] = 1;
    return;
  }
  if (!active) return;
  if (ki->flags & KEYF_CUSTOM) return;
  if ((ki->flags & KEYF_REQUIRED) || ki->kind == KEY_VALUES) {
    required_missing(L, k);
    return;
  }
  set_default(L, k);
}

/* ---- phase 5: the custom rules ------------------------------------------------------ */

static void resolve_geometry(loader *L) {
  hfdea_geometry *g = &L->s->geometry;
  int ka = hfdea_key_find("geometry.inner_radius"), kb = hfdea_key_find("geometry.outer_radius");
  int kt = hfdea_key_find("geometry.wall_thickness");
  if (L->bad[ka] || L->bad[kb] || L->bad[kt]) {
    L->bad[ka] = L->bad[kb] = L->bad[kt] = 1;
    return;
  }
  int ga = given(L, ka), gb = given(L, kb), gt = given(L, kt);
  if (ga + gb + gt < 2) {
    int k = ga ? (gb ? kt : kb) : ka;
    hfdea_check_report(&L->c, k, "give two of inner_radius, outer_radius and wall_thickness "
                       "(found %d; expected two)", ga + gb + gt);
    L->bad[ka] = L->bad[kb] = L->bad[kt] = 1;
    return;
  }
  if (ga + gb + gt == 3) {
    double d = g->outer_radius - g->inner_radius;
    if (fabs(d - g->wall_thickness) > RADII_REL_TOL * fabs(g->outer_radius)) {
      char a[64], b[64];
      hfdea_format_quantity(g->wall_thickness, HFDEA_DIM_LENGTH, a, sizeof a);
      hfdea_format_quantity(d, HFDEA_DIM_LENGTH, b, sizeof b);
      hfdea_check_report(&L->c, kt, "inconsistent with the radii (found %s, but outer_radius - "
                         "inner_radius = %s; expected two of the three, or three that agree)",
                         a, b);
      L->bad[ka] = L->bad[kb] = L->bad[kt] = 1;
      return;
    }
  } else if (!gb) {
    g->outer_radius = g->inner_radius + g->wall_thickness;
  } else if (!ga) {
    g->inner_radius = g->outer_radius - g->wall_thickness;
    if (!(g->inner_radius > 0) && g->outer_radius > 0 && g->wall_thickness > 0) {
      char a[64], b[64];
      hfdea_format_quantity(g->wall_thickness, HFDEA_DIM_LENGTH, a, sizeof a);
      hfdea_format_quantity(g->outer_radius, HFDEA_DIM_LENGTH, b, sizeof b);
      hfdea_check_report(&L->c, kt, "must be smaller than outer_radius (%s >= %s)", a, b);
      L->bad[ka] = L->bad[kb] = L->bad[kt] = 1;
      return;
    }
  }
  g->wall_thickness = g->outer_radius - g->inner_radius; /* the invariant, exactly */
}

static double mu0_of(const hfdea_hyperelastic *h) {
  switch (h->model) {
    case HFDEA_HYPER_NEO_HOOKEAN:
    case HFDEA_HYPER_GENT: return h->mu;
    case HFDEA_HYPER_MOONEY_RIVLIN: return 2.0 * (h->C10 + h->C01);
    case HFDEA_HYPER_YEOH: return 2.0 * h->C10;
  }
  return 0.0;
}

static void resolve_custom(loader *L) {
  hfdea_scenario *s = L->s;
  resolve_geometry(L);
  int kk = hfdea_key_find("material.bulk_modulus");
  if (!given(L, kk) && !L->bad[kk]) {
    double mu0 = mu0_of(&s->material.hyperelastic);
    if (mu0 > 0)
      s->material.bulk_modulus = BULK_FACTOR * mu0;
    else
      L->bad[kk] = 1; /* the hyperelastic errors explain it */
  }
  int km = hfdea_key_find("load.hanging_mass"), kp = hfdea_key_find("load.prestretch");
  if (!given(L, km) && !given(L, kp)) {
    hfdea_check_report(&L->c, km, "required: give load.hanging_mass or load.prestretch (found "
                       "neither; expected e.g. hanging_mass: 0.6 g or prestretch: 1.2)");
    L->bad[km] = L->bad[kp] = 1;
  }
  int kmax = hfdea_key_find("protocol.max");
  if (!given(L, kmax) && !L->bad[kmax] && hfdea_key_active(s, kmax)) {
    if (s->protocol.type == HFDEA_PROTOCOL_CHARGE)
      required_missing(L, kmax);
    else
      s->protocol.max = hfdea_key_get(kmax)->def;
  }
  int kd = hfdea_key_find("output.directory");
  if (!given(L, kd) && !L->bad[kd]) {
    memset(s->output.directory, 0, sizeof s->output.directory);
    snprintf(s->output.directory, sizeof s->output.directory, "out/%s",
             s->name[0] ? s->name : "scenario");
  }
}

/* Each sweep value applied to the resolved scenario must give a valid one. */
static int check_sweep_values(loader *L) {
  hfdea_scenario *s = L->s;
  if (!s->has_sweep || !hfdea_scenario_key_is_numeric(s->sweep.parameter)) return HFDEA_OK;
  hfdea_scenario *copy = malloc(sizeof *copy);
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  if (!copy || !d) {
    free(copy);
    hfdea_diagnostics_free(&d);
    return HFDEA_ERR_MEMORY;
  }
  int kv = hfdea_key_find("sweep.values");
  for (int i = 0; i < s->sweep.n_values; i++) {
    memcpy(copy, s, sizeof *copy);
    if (hfdea_scenario_set_number(copy, s->sweep.parameter, s->sweep.values[i], s->sweep.hold,
                                  d) == HFDEA_OK)
      continue;
    char p[FULL_KEY], v[64];
    snprintf(p, sizeof p, "sweep.values[%d]", i);
    hfdea_format_quantity(s->sweep.values[i],
                          hfdea_key_dimension(s, hfdea_key_find(s->sweep.parameter)), v,
                          sizeof v);
    ynode at = {YN_SCALAR, L->value_loc[i].line, L->value_loc[i].column, 0, NULL, NULL, 0, 0};
    node_error(L, &L->src[kv], &at, p, "%s = %s gives an invalid scenario: %s",
               s->sweep.parameter, v,
               hfdea_diagnostics_count(d) ? hfdea_diagnostics_message(d, 0) : "?");
    hfdea_diagnostics_free(&d);
    d = hfdea_diagnostics_create();
    if (!d) break;
  }
  hfdea_diagnostics_free(&d);
  free(copy);
  return HFDEA_OK;
}

/* ---- the driver --------------------------------------------------------------------- */

static void loader_free(loader *L) {
  free(L->src);
  free(L->sec);
  free(L->bad);
  for (int i = 0; i < L->n_trees; i++) hfdea_yn_free(&L->trees[i]);
  free(L->trees);
}

static int run_loader(loader *L, const ynode *root, const hfdea_override *ov, int n_ov) {
  hfdea_scenario *s = L->s;
  if (!root) {
    file_error(L, "empty scenario (found no keys; expected a YAML mapping with hfdea: 1, "
               "name, geometry, material, load)");
  } else if (root->type != YN_MAP) {
    node_error(L, NULL, root, "file", "the top level must be a mapping of keys (found %s; "
               "expected hfdea: 1, name: ..., geometry: ...)", node_kind(root));
  } else {
    walk_map(L, root, "");
  }
  for (int i = 0; i < n_ov; i++) HFDEA_CALL(apply_override(L, &ov[i]));
  if (!root || root->type != YN_MAP) {
    /* nothing else to say about a file that is not a mapping, unless overrides erred */
    return HFDEA_OK;
  }
  /* the keys that decide which others are meaningful */
  static const char *const first[] = {"material.hyperelastic.model", "core.type",
                                      "protocol.type", "study", "sweep.inner_study"};
  s->has_sweep = L->sec[hfdea_section_find("sweep")].origin != SRC_DEFAULT;
  s->has_compare = L->sec[hfdea_section_find("compare")].origin != SRC_DEFAULT;
  s->load.prestretch_given = given(L, hfdea_key_find("load.prestretch"));
  for (size_t i = 0; i < sizeof first / sizeof first[0]; i++)
    resolve_key(L, hfdea_key_find(first[i]));
  int kmodel = hfdea_key_find("material.hyperelastic.model");
  for (int k = 0; k < hfdea_key_count(); k++) {
    int done = 0;
    for (size_t i = 0; i < sizeof first / sizeof first[0]; i++)
      if (!strcmp(hfdea_key_get(k)->path, first[i])) done = 1;
    if (done) continue;
    /* constants of a model that failed to parse cannot be judged */
    if (L->bad[kmodel] && hfdea_key_get(k)->when == WHEN_HYPER) {
      L->bad[k] = 1;
      continue;
    }
    resolve_key(L, k);
  }
  resolve_custom(L);
  hfdea_check_scenario(s, &L->c);
  if (L->c.n_errors == 0) HFDEA_CALL(check_sweep_values(L));
  return HFDEA_OK;
}

static int load_text(const char *text, size_t length, const char *name, const char *folder,
                     const char *source_path, const hfdea_override *ov, int n_ov,
                     hfdea_scenario **out, hfdea_diagnostics *diag) {
  *out = NULL;
  loader L;
  memset(&L, 0, sizeof L);
  L.c.diag = diag;
  L.c.file = name;
  snprintf(L.folder, sizeof L.folder, "%s", folder);
  int nk = hfdea_key_count(), ns = hfdea_section_count();
  L.src = calloc((size_t)nk, sizeof *L.src);
  L.sec = calloc((size_t)ns, sizeof *L.sec);
  L.bad = calloc((size_t)nk, 1);
  L.s = calloc(1, sizeof *L.s);
  L.c.src = L.src;
  L.c.sec = L.sec;
  L.c.bad = L.bad;
  if (!L.src || !L.sec || !L.bad || !L.s) {
    loader_free(&L);
    free(L.s);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "out of memory loading %s", name);
  }
  ynode *root = NULL;
  int rc = HFDEA_OK;
  if (length > HFDEA_MAX_FILE_BYTES) {
    char what[256];
    snprintf(what, sizeof what, "too large (found %zu bytes; expected a scenario file of at "
             "most %d bytes)", length, HFDEA_MAX_FILE_BYTES);
    file_error(&L, what);
  } else {
    rc = hfdea_yn_parse(text, length, name, 1, &root, diag);
    if (rc == HFDEA_ERR_INPUT) {
      L.c.n_errors++;
      rc = HFDEA_OK;
    } else if (rc == HFDEA_OK) {
      rc = run_loader(&L, root, ov, n_ov);
    }
  }
  hfdea_yn_free(&root);
  int errors = L.c.n_errors;
  loader_free(&L);
  if (rc) {
    free(L.s);
    HFDEA_ERROR(rc, "loading %s failed", name);
  }
  if (errors) {
    free(L.s);
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: %d error%s in the scenario", name, errors,
                errors == 1 ? "" : "s");
  }
  memset(L.s->source_path, 0, sizeof L.s->source_path);
  snprintf(L.s->source_path, sizeof L.s->source_path, "%s", source_path);
  *out = L.s;
  return HFDEA_OK;
}

/* Folder of a path ("." when it has none). */
static void folder_of(const char *path, char *out, size_t size) {
  const char *slash = strrchr(path, '/');
  if (!slash) {
    snprintf(out, size, ".");
  } else if (slash == path) {
    snprintf(out, size, "/");
  } else {
    snprintf(out, size, "%.*s", (int)(slash - path), path);
  }
}

int hfdea_scenario_load_string(const char *text, size_t length, const char *name,
                               const hfdea_override *overrides, int n_overrides,
                               hfdea_scenario **out, hfdea_diagnostics *diag) {
  char folder[HFDEA_PATH_LEN];
  if (!name) name = "<string>";
  folder_of(name, folder, sizeof folder);
  return load_text(text ? text : "", text ? length : 0, name, folder, "", overrides,
                   n_overrides, out, diag);
}

int hfdea_scenario_load(const char *path, const hfdea_override *overrides, int n_overrides,
                        hfdea_scenario **out, hfdea_diagnostics *diag) {
  *out = NULL;
  FILE *f = fopen(path, "rb");
  if (!f) {
    hfdea_diag_addf(diag, "%s: cannot open the scenario file (found no readable file; "
                    "expected an existing YAML file)", path);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot open %s", path);
  }
  size_t cap = (size_t)HFDEA_MAX_FILE_BYTES + 1; /* one more byte tells "too large" */
  char *buf = malloc(cap);
  if (!buf) {
    fclose(f);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "out of memory reading %s", path);
  }
  size_t n = fread(buf, 1, cap, f);
  int read_error = ferror(f);
  size_t total = n;
  if (n == cap) { /* count the rest for the message, without keeping it */
    char sink[4096];
    size_t m;
    while ((m = fread(sink, 1, sizeof sink, f)) > 0) total += m;
  }
  fclose(f);
  if (read_error) {
    free(buf);
    hfdea_diag_addf(diag, "%s: cannot read the scenario file (found a read error; expected a "
                    "readable file)", path);
    HFDEA_ERROR(HFDEA_ERR_IO, "cannot read %s", path);
  }
  char folder[HFDEA_PATH_LEN];
  folder_of(path, folder, sizeof folder);
  int rc;
  if (total > (size_t)HFDEA_MAX_FILE_BYTES)
    rc = load_text(buf, total, path, folder, path, overrides, n_overrides, out, diag);
  else
    rc = load_text(buf, n, path, folder, path, overrides, n_overrides, out, diag);
  free(buf);
  return rc;
}

void hfdea_scenario_free(hfdea_scenario **s) {
  if (!s) return;
  free(*s);
  *s = NULL;
}

/* ---- sweeps: one numeric key at a time ------------------------------------------------ */

int hfdea_scenario_set_number(hfdea_scenario *s, const char *key, double value,
                              const char *hold, hfdea_diagnostics *diag) {
  if (!key || !hfdea_scenario_key_is_numeric(key)) {
    hfdea_diag_addf(diag, "%s: not a numeric scenario key (expected e.g. "
                    "geometry.inner_radius)", key ? key : "(null)");
    HFDEA_ERROR(HFDEA_ERR_INPUT, "not a numeric key: %s", key ? key : "(null)");
  }
  if (!hold) hold = "";
  if (hold[0] && !hfdea_scenario_key_is_numeric(hold)) {
    hfdea_diag_addf(diag, "%s: cannot hold '%s' (not a numeric scenario key)", key, hold);
    HFDEA_ERROR(HFDEA_ERR_INPUT, "not a numeric key: %s", hold);
  }
  if (!isfinite(value)) {
    hfdea_diag_addf(diag, "%s: not a finite number (found %g)", key, value);
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: not finite", key);
  }
  int k = hfdea_key_find(key);
  const key_info *ki = hfdea_key_get(k);
  hfdea_scenario *t = malloc(sizeof *t);
  if (!t) HFDEA_ERROR(HFDEA_ERR_MEMORY, "out of memory");
  memcpy(t, s, sizeof *t);
  hfdea_geometry *g = &t->geometry;
  int rc = HFDEA_OK;
  if (!strcmp(key, "geometry.inner_radius")) {
    double wall = g->wall_thickness;
    g->inner_radius = value;
    if (!strcmp(hold, "geometry.wall_thickness")) g->outer_radius = value + wall;
    g->wall_thickness = g->outer_radius - g->inner_radius;
  } else if (!strcmp(key, "geometry.outer_radius")) {
    double wall = g->wall_thickness;
    g->outer_radius = value;
    if (!strcmp(hold, "geometry.wall_thickness")) g->inner_radius = value - wall;
    g->wall_thickness = g->outer_radius - g->inner_radius;
  } else if (!strcmp(key, "geometry.wall_thickness")) {
    if (!strcmp(hold, "geometry.outer_radius"))
      g->inner_radius = g->outer_radius - value;
    else
      g->outer_radius = g->inner_radius + value;
    g->wall_thickness = g->outer_radius - g->inner_radius;
  } else if (!strcmp(key, "load.hanging_mass")) {
    t->load.prestretch_given = 0;
    t->load.prestretch = 0;
    t->load.hanging_mass = value;
  } else if (!strcmp(key, "load.prestretch")) {
    t->load.prestretch_given = 1;
    t->load.hanging_mass = 0;
    t->load.prestretch = value;
  } else if (!hfdea_key_active(t, k)) {
    char why[LIST_LEN];
    hfdea_key_inactive_reason(t, k, why, sizeof why);
    hfdea_diag_addf(diag, "%s: %s", key, why);
    rc = HFDEA_ERR_INPUT;
  } else if (ki->kind == KEY_INT) {
    if (value != floor(value) || fabs(value) > (double)WIDE_INT) {
      hfdea_diag_addf(diag, "%s: not an integer (found %.17g; expected a whole number)", key,
                      value);
      rc = HFDEA_ERR_INPUT;
    } else {
      *hfdea_key_int(t, k) = (int)value;
    }
  } else {
    *hfdea_key_number(t, k) = value;
  }
  if (rc == HFDEA_OK) {
    check_ctx c;
    memset(&c, 0, sizeof c);
    c.diag = diag;
    if (hfdea_check_scenario(t, &c) > 0) rc = HFDEA_ERR_INPUT;
  }
  if (rc == HFDEA_OK) memcpy(s, t, sizeof *s);
  free(t);
  if (rc) HFDEA_ERROR(rc, "%s = %g makes the scenario invalid", key, value);
  return HFDEA_OK;
}
