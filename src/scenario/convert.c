/* Converting one key's value, as the YAML tree holds it, into its typed SI
 * member of the scenario: scalars (numbers with units, integers, booleans,
 * enums, strings, paths) and the list-valued keys (coverage, field times,
 * viscoelastic branches, expectations; a sweep's keys are sweep_convert.c's).  Each converter reports
 * every problem of its value with the value's own location. */
#define _XOPEN_SOURCE 700

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "core/words.h"
#include "hfdea/status.h"
#include "output/schema.h"
#include "scenario/loader.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif


/* What key k expects, for messages. */
void hfdea_ld_expected_text(const hfdea_scenario *s, int k, char *buf, size_t size) {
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
      hfdea_ld_list_words(w, n, list, sizeof list);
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
  hfdea_ld_expected_text(L->s, k, exp, sizeof exp);
  if (n->type != YN_SCALAR) {
    hfdea_ld_error(L, o, n, hfdea_key_get(k)->path, "must be a single value (found %s; expected "
                   "%s)", hfdea_ld_node_kind(n), exp);
    return NULL;
  }
  if (is_null_text(n)) {
    hfdea_ld_error(L, o, n, hfdea_key_get(k)->path, "missing value (found nothing; expected %s)",
                   exp);
    return NULL;
  }
  return n->text;
}

static int set_string(loader *L, int k, const char *text) {
  const key_info *ki = hfdea_key_get(k);
  size_t len = strlen(text);
  if (len + 1 > ki->size) {
    hfdea_ld_error(L, &L->src[k], L->src[k].node, ki->path, "too long (found %zu characters; "
                   "expected at most %zu)", len, ki->size - 1);
    return HFDEA_ERR_INPUT;
  }
  char *dst = hfdea_key_string(L->s, k);
  memset(dst, 0, ki->size);
  memcpy(dst, text, len);
  return HFDEA_OK;
}

int hfdea_ld_resolve_file(const loader *L, const char *text, char *out, size_t n) {
  char joined[2 * HFDEA_PATH_LEN], resolved[PATH_MAX];
  if (text[0] == '/')
    snprintf(joined, sizeof joined, "%s", text);
  else
    snprintf(joined, sizeof joined, "%s/%s", L->folder, text);
  struct stat st;
  if (!realpath(joined, resolved) || stat(resolved, &st) != 0 || !S_ISREG(st.st_mode)) return 0;
  snprintf(out, n, "%s", resolved);
  return strlen(resolved) < n;
}

static int convert_path(loader *L, int k, const char *text) {
  const key_info *ki = hfdea_key_get(k);
  char joined[2 * HFDEA_PATH_LEN], resolved[PATH_MAX];
  if (text[0] == '/')
    snprintf(joined, sizeof joined, "%s", text);
  else
    snprintf(joined, sizeof joined, "%s/%s", L->folder, text);
  if (!hfdea_ld_resolve_file(L, text, resolved, sizeof resolved)) {
    hfdea_ld_error(L, &L->src[k], L->src[k].node, ki->path, "file not found (found '%s', looked "
                   "for '%s'; expected an existing file, relative to the scenario's folder)", text,
                   joined);
    return HFDEA_ERR_INPUT;
  }
  return set_string(L, k, resolved);
}

int hfdea_ld_item_number(loader *L, const key_src *o, const ynode *n, const char *path,
                       hfdea_dimension d, double *v) {
  char why[WHY_LEN];
  if (n->type != YN_SCALAR) {
    hfdea_ld_error(L, o, n, path, "must be a single value (found %s; expected a %s)",
                   hfdea_ld_node_kind(n), hfdea_dimension_name(d));
    return HFDEA_ERR_INPUT;
  }
  if (hfdea_parse_quantity(n->text, d, v, why, sizeof why)) {
    hfdea_ld_error(L, o, n, path, "%s", why);
    return HFDEA_ERR_INPUT;
  }
  return HFDEA_OK;
}

static int convert_coverage(loader *L, int k) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  const char *path = hfdea_key_get(k)->path;
  if (n->type != YN_SEQ || n->n_kids != 2) {
    hfdea_ld_error(L, o, n, path, "must be a list of two fractions (found %s%s; expected e.g. "
                   "[0.0, 1.0])", hfdea_ld_node_kind(n),
                   n->type == YN_SEQ ? " of another length" : "");
    return HFDEA_ERR_INPUT;
  }
  double c[2];
  for (int i = 0; i < 2; i++) {
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    if (hfdea_ld_item_number(L, o, n->kid[i], p, HFDEA_DIM_FRACTION, &c[i])) return HFDEA_ERR_INPUT;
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
    hfdea_ld_error(L, o, n, path, "must be end, steps, none or a list (found a mapping; expected "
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
      if (hfdea_ld_item_number(L, o, it, p, HFDEA_DIM_TIME, &t)) {
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      if (nt >= HFDEA_MAX_FIELD_TIMES) {
        hfdea_ld_error(L, o, it, path, "too many snapshot times (found more than %d; expected at "
                       "most %d)", HFDEA_MAX_FIELD_TIMES, HFDEA_MAX_FIELD_TIMES);
        return HFDEA_ERR_INPUT;
      }
      if (t < 0 || (nt > 0 && !(t > out->field_times[nt - 1]))) {
        hfdea_ld_error(L, o, it, p, "snapshot times must be non-negative and increasing (found "
                       "%s; expected a time after the previous one)", it->text);
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      out->field_times[nt++] = t;
    }
  }
  if (rc) return rc;
  if ((none && (count > 1)) || (steps && nt > 0)) {
    hfdea_ld_error(L, o, n, path, "cannot combine these (found %s%s%s; expected none alone, steps "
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

/* Check the members of one list-item mapping against `names`; returns -1 and
 * reports on an unknown or duplicate member, else fills idx[] per pair. */
int hfdea_ld_item_members(loader *L, const key_src *o, const ynode *map, const char *path,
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
      hfdea_ld_list_words((const char **)names, n_names, list, sizeof list);
      if (best) snprintf(hint, sizeof hint, "; did you mean '%s'?", best);
      hfdea_ld_error(L, o, kn, p, "unknown key%s (found '%s'; expected one of %s)", hint,
                     kn->type == YN_SCALAR ? kn->text : hfdea_ld_node_kind(kn), list);
      rc = HFDEA_ERR_INPUT;
    } else if (val[j]) {
      hfdea_ld_error(L, o, kn, p, "duplicate key (first at line %d; expected each key once)",
                     val[j]->line);
      rc = HFDEA_ERR_INPUT;
    } else {
      val[j] = map->kid[i + 1];
    }
  }
  return rc;
}

/* A list of mappings of two positive numbers each: the Maxwell branches
 * (material.viscoelastic) and the Debye terms (material.dielectric_relaxation). */
typedef struct pair_list {
  const char *what;              /* "branches", "terms"                          */
  const char *example;           /* a valid list, for messages                  */
  const char *names[2];          /* the members                                 */
  hfdea_dimension dims[2];
  double maxima[2];              /* each 0 < value <= maximum                    */
  int max_items;
} pair_list;

static const pair_list branch_list = {
    "branches", "[{shear_modulus: 20 kPa, relaxation_time: 0.5 s}]",
    {"shear_modulus", "relaxation_time"}, {HFDEA_DIM_PRESSURE, HFDEA_DIM_TIME},
    {HFDEA_MAX_BRANCH_MODULUS, HFDEA_MAX_BRANCH_TIME}, HFDEA_MAX_BRANCHES};
static const pair_list debye_list = {
    "terms", "[{delta_permittivity: 1.2, relaxation_time: 1 ms}]",
    {"delta_permittivity", "relaxation_time"}, {HFDEA_DIM_NONE, HFDEA_DIM_TIME},
    {HFDEA_MAX_DEBYE_DELTA, HFDEA_MAX_BRANCH_TIME}, HFDEA_MAX_DEBYE_TERMS};

/* Read key k as list `d` into v (2 values per item) and *count. */
static int convert_pairs(loader *L, int k, const pair_list *d, double (*v)[2], int *count) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  const char *path = hfdea_key_get(k)->path;
  if (n->type != YN_SEQ) {
    hfdea_ld_error(L, o, n, path, "must be a list of %s (found %s; expected e.g. %s)", d->what,
                   hfdea_ld_node_kind(n), d->example);
    return HFDEA_ERR_INPUT;
  }
  if (n->n_kids > d->max_items) {
    hfdea_ld_error(L, o, n, path, "too many %s (found %d; expected at most %d)", d->what,
                   n->n_kids, d->max_items);
    return HFDEA_ERR_INPUT;
  }
  int rc = HFDEA_OK;
  for (int i = 0; i < n->n_kids; i++) {
    const ynode *it = n->kid[i];
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    v[i][0] = v[i][1] = 0.0;
    if (it->type != YN_MAP) {
      hfdea_ld_error(L, o, it, p, "must be a mapping (found %s; expected {%s: ..., %s: ...})",
                     hfdea_ld_node_kind(it), d->names[0], d->names[1]);
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    const ynode *val[2];
    if (hfdea_ld_item_members(L, o, it, p, d->names, 2, val)) rc = HFDEA_ERR_INPUT;
    for (int j = 0; j < 2; j++) {
      char q[FULL_KEY];
      snprintf(q, sizeof q, "%s.%s", p, d->names[j]);
      if (!val[j]) {
        hfdea_ld_error(L, o, it, q, "required key missing (found no %s; expected a positive %s)",
                       d->names[j], hfdea_dimension_name(d->dims[j]));
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      if (hfdea_ld_item_number(L, o, val[j], q, d->dims[j], &v[i][j])) {
        rc = HFDEA_ERR_INPUT;
        continue;
      }
      if (!(v[i][j] > 0 && v[i][j] <= d->maxima[j])) {
        char a[64];
        hfdea_format_quantity(d->maxima[j], d->dims[j], a, sizeof a);
        hfdea_ld_error(L, o, val[j], q, "out of range (found %s; expected 0 < value <= %s)",
                       val[j]->text, a);
        rc = HFDEA_ERR_INPUT;
      }
    }
  }
  *count = n->n_kids;
  return rc;
}

static int convert_branches(loader *L, int k) {
  double v[HFDEA_MAX_BRANCHES][2];
  int n = 0;
  const int rc = convert_pairs(L, k, &branch_list, v, &n);
  for (int i = 0; i < n; i++) {
    L->s->material.branch[i].shear_modulus = v[i][0];
    L->s->material.branch[i].relaxation_time = v[i][1];
  }
  L->s->material.n_branches = n;
  return rc;
}

static int convert_debye(loader *L, int k) {
  double v[HFDEA_MAX_DEBYE_TERMS][2];
  int n = 0;
  const int rc = convert_pairs(L, k, &debye_list, v, &n);
  for (int i = 0; i < n; i++) {
    L->s->material.debye[i].delta_permittivity = v[i][0];
    L->s->material.debye[i].relaxation_time = v[i][1];
  }
  L->s->material.n_debye = n;
  return rc;
}

/* One number per Ogden term (material.hyperelastic.mu with model ogden, and
 * .alpha): a list of 1..HFDEA_MAX_OGDEN_TERMS, or one number for one term;
 * each item in the key's range (alpha: also not 0); alpha as long as mu. */
static int convert_terms(loader *L, int k) {
  const key_info *ki = hfdea_key_get(k);
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  const ynode *one[1] = {n};
  const ynode *const *items = n->type == YN_SEQ ? (const ynode *const *)n->kid : one;
  const int count = n->type == YN_SEQ ? n->n_kids : 1, alpha = ki->kind == KEY_TERMS;
  hfdea_hyperelastic *h = &L->s->material.hyperelastic;
  if (n->type == YN_MAP || count < 1 || count > HFDEA_MAX_OGDEN_TERMS) {
    char found[64];
    if (n->type == YN_SEQ) snprintf(found, sizeof found, "a list of %d", count);
    else snprintf(found, sizeof found, "%s", hfdea_ld_node_kind(n));
    hfdea_ld_error(L, o, n, ki->path, "must be a list of 1 to %d %s, one per Ogden term (found "
                   "%s; expected e.g. %s)", HFDEA_MAX_OGDEN_TERMS,
                   alpha ? "exponents" : "moduli", found,
                   alpha ? "[1.3, 5.0]" : "[60 kPa, 0.5 kPa]");
    return HFDEA_ERR_INPUT;
  }
  int rc = HFDEA_OK;
  /* mu (converted first) set n_terms if its list had a valid length */
  if (alpha && h->n_terms > 0 && count != h->n_terms) {
    hfdea_ld_error(L, o, n, ki->path, "one exponent per modulus (found %d exponent%s for the %d "
                   "modul%s of material.hyperelastic.mu; expected %d)", count,
                   count == 1 ? "" : "s", h->n_terms, h->n_terms == 1 ? "us" : "i", h->n_terms);
    rc = HFDEA_ERR_INPUT;
  }
  double *v = hfdea_key_terms(L->s, k);
  for (int i = 0; i < count; i++) {
    char p[FULL_KEY], lo[64], hi[64];
    snprintf(p, sizeof p, "%s[%d]", ki->path, i);
    if (hfdea_ld_item_number(L, o, items[i], p, ki->dim, &v[i])) {
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    const int ok = alpha ? v[i] != 0.0 && v[i] >= ki->lo && v[i] <= ki->hi
                         : v[i] > ki->lo && v[i] <= ki->hi;
    if (ok) continue;
    hfdea_format_quantity(alpha ? 0.0 : ki->lo, ki->dim, lo, sizeof lo);
    hfdea_format_quantity(ki->hi, ki->dim, hi, sizeof hi);
    hfdea_ld_error(L, o, items[i], p, "out of range (found %s; expected %s < %s <= %s%s)",
                   items[i]->text, lo, alpha ? "|alpha_p|" : "mu_p", hi,
                   alpha ? "" : ": each term's own shear modulus, the initial one is their sum");
    rc = HFDEA_ERR_INPUT;
  }
  if (!alpha) h->n_terms = count;
  return rc;
}

/* The members of one expect: item, and the checks of each (convert_expect). */
static const char *const expect_names_[] = {"quantity", "at", "value", "rel_tol", "abs_tol",
                                             "trend"};
enum { E_QUANTITY, E_AT, E_VALUE, E_REL, E_ABS, E_TREND, E_COUNT };

/* One check of item `it` (path p) of the expect: list, its members val[],
 * into e.  Each returns HFDEA_OK or HFDEA_ERR_INPUT (reported through L). */
typedef struct expect_item {
  loader *L;
  const key_src *o;
  const ynode *it;
  const ynode *val[E_COUNT];
  const char *p;
} expect_item;

/* quantity: steady.<column> | history.<column> | sweep.<column> | summary.<key>. */
static int expect_quantity(const expect_item *x, hfdea_expect *e) {
  char q[FULL_KEY + 16];
  int rc = HFDEA_OK;
  snprintf(q, sizeof q, "%s.quantity", x->p);
  if (!x->val[E_QUANTITY] || x->val[E_QUANTITY]->type != YN_SCALAR) {
    hfdea_ld_error(x->L, x->o, x->val[E_QUANTITY] ? x->val[E_QUANTITY] : x->it, q,
                   "required (found %s; expected steady.<column>, history.<column> or "
                   "summary.<key>)",
                   x->val[E_QUANTITY] ? hfdea_ld_node_kind(x->val[E_QUANTITY]) : "nothing");
    rc = HFDEA_ERR_INPUT;
  } else {
    const char *t = x->val[E_QUANTITY]->text;
    int kind_ok = !strncmp(t, "steady.", 7) || !strncmp(t, "history.", 8) ||
                  !strncmp(t, "summary.", 8) || !strncmp(t, "sweep.", 6);
    const char *dot = strchr(t, '.');
    if (!kind_ok || !dot[1] || strlen(t) >= sizeof e->quantity) {
      hfdea_ld_error(x->L, x->o, x->val[E_QUANTITY], q, "not a quantity (found '%s'; expected "
                     "steady.<column>, history.<column>, sweep.<column> or summary.<key>)", t);
      rc = HFDEA_ERR_INPUT;
    } else {
      memset(e->quantity, 0, sizeof e->quantity);
      memcpy(e->quantity, t, strlen(t));
    }
  }
  return rc;
}

/* trend: increasing | decreasing, instead of a value (required for sweep.*). */
static int expect_trend(const expect_item *x, hfdea_expect *e) {
  char q[FULL_KEY + 16];
  int rc = HFDEA_OK;
  if (x->val[E_TREND]) {
    snprintf(q, sizeof q, "%s.trend", x->p);
    const char *tt = x->val[E_TREND]->type == YN_SCALAR ? x->val[E_TREND]->text : NULL;
    if (tt && !strcmp(tt, "increasing")) {
      e->trend = HFDEA_TREND_INCREASING;
    } else if (tt && !strcmp(tt, "decreasing")) {
      e->trend = HFDEA_TREND_DECREASING;
    } else {
      hfdea_ld_error(x->L, x->o, x->val[E_TREND], q,
                     "not a trend (found %s%s%s; expected increasing or "
                     "decreasing)", tt ? "'" : "", tt ? tt : hfdea_ld_node_kind(x->val[E_TREND]),
                     tt ? "'" : "");
      rc = HFDEA_ERR_INPUT;
    }
    if (!strncmp(e->quantity, "summary.", 8)) {
      hfdea_ld_error(x->L, x->o, x->val[E_TREND], q,
                     "a summary value has no trend (found %s; expected a "
                     "steady.<column>, history.<column> or sweep.<column> quantity)",
                     e->quantity);
      rc = HFDEA_ERR_INPUT;
    }
    for (int j = E_VALUE; j <= E_ABS; j++)
      if (x->val[j]) {
        snprintf(q, sizeof q, "%s.%s", x->p, expect_names_[j]);
        hfdea_ld_error(x->L, x->o, x->val[j], q,
                       "not used with a trend (found %s with trend %s; expected "
                       "either value (and its tolerances) or trend)", expect_names_[j],
                       tt ? tt : "?");
        rc = HFDEA_ERR_INPUT;
      }
  } else if (!strncmp(e->quantity, "sweep.", 6)) {
    snprintf(q, sizeof q, "%s.trend", x->p);
    hfdea_ld_error(x->L, x->o, x->it, q,
                   "required for a sweep quantity (found no trend; expected trend: "
                   "increasing or decreasing over the swept values)");
    rc = HFDEA_ERR_INPUT;
  }
  return rc;
}

/* The dimension of quantity e->quantity (hfdea_column_dimension), or -1 when
 * it is not known: the quantity was refused, or a summary key carries no
 * unit suffix (events.0.last_converged is a voltage or a charge, calibration
 * values take their key's unit).  Table columns always carry their unit
 * (src/output/schema.h), so a steady column without one is dimensionless. */
static int expect_dimension(const hfdea_expect *e, const char **unit) {
  *unit = "";
  if (!e->quantity[0]) return -1;
  const hfdea_dimension d = hfdea_column_dimension(e->quantity, unit);
  return !(*unit)[0] && !strncmp(e->quantity, "summary.", 8) ? -1 : (int)d;
}

/* A value or abs_tol of quantity e->quantity (node n, path q): in the
 * dimension its name's unit suffix gives, so a voltage written for a force
 * is refused, not read as its SI number. */
static int expect_number(const expect_item *x, const ynode *n, const char *q,
                         const hfdea_expect *e, double *v) {
  char why[WHY_LEN], example[64];
  const char *unit;
  const int dim = expect_dimension(e, &unit);
  if (dim < 0) {
    hfdea_dimension found;
    if (!hfdea_parse_quantity_any(n->text, v, &found, why, sizeof why)) return HFDEA_OK;
    hfdea_ld_error(x->L, x->o, n, q, "%s", why);
    return HFDEA_ERR_INPUT;
  }
  const hfdea_dimension want = (hfdea_dimension)dim;
  snprintf(example, sizeof example, "1.5 (%s, SI)", unit);
  if (hfdea_parse_quantity_for(n->text, want, want == HFDEA_DIM_NONE ? example : NULL, v, why,
                               sizeof why)) {
    /* "wrong unit (found ...)" -> "wrong unit for steady.blocked_force_N, a force (found ...)" */
    const char *paren = strstr(why, " (");
    const int head = paren ? (int)(paren - why) : (int)strlen(why);
    const char *what = want == HFDEA_DIM_NONE ? "in " : want == HFDEA_DIM_FRACTION ? "" : "a ";
    hfdea_ld_error(x->L, x->o, n, q, "%.*s for %s, %s%s%s", head, why, e->quantity, what,
                   want == HFDEA_DIM_NONE        ? unit
                   : want == HFDEA_DIM_FRACTION ? "dimensionless"
                                                : hfdea_dimension_name(want),
                   paren ? paren : "");
    return HFDEA_ERR_INPUT;
  }
  return HFDEA_OK;
}

/* value: the expected number (unless a trend is given). */
static int expect_value(const expect_item *x, hfdea_expect *e) {
  char q[FULL_KEY + 16];
  int rc = HFDEA_OK;
  snprintf(q, sizeof q, "%s.value", x->p);
  if (x->val[E_TREND]) {
    /* the trend replaces the value */
  } else if (!x->val[E_VALUE]) {
    hfdea_ld_error(x->L, x->o, x->it, q,
                   "required key missing (found no value; expected the expected number)");
    rc = HFDEA_ERR_INPUT;
  } else if (x->val[E_VALUE]->type != YN_SCALAR) {
    hfdea_ld_error(x->L, x->o, x->val[E_VALUE], q,
                   "must be a single value (found %s; expected a number)",
                   hfdea_ld_node_kind(x->val[E_VALUE]));
    rc = HFDEA_ERR_INPUT;
  } else if (expect_number(x, x->val[E_VALUE], q, e, &e->value)) {
    rc = HFDEA_ERR_INPUT;
  }
  return rc;
}

/* at: where in the table (a voltage for steady and sweep, a time for history). */
static int expect_at(const expect_item *x, hfdea_expect *e) {
  char q[FULL_KEY + 16];
  int rc = HFDEA_OK;
  if (x->val[E_AT]) {
    snprintf(q, sizeof q, "%s.at", x->p);
    char why[WHY_LEN];
    hfdea_dimension d = HFDEA_DIM_NONE;
    if (x->val[E_AT]->type != YN_SCALAR ||
        hfdea_parse_quantity_any(x->val[E_AT]->text, &e->at, &d, why, sizeof why)) {
      hfdea_ld_error(x->L, x->o, x->val[E_AT], q, "%s",
                     x->val[E_AT]->type != YN_SCALAR ? "must be a single value (found a "
                                                       "collection; expected e.g. 2 kV or 5 s)"
                                                     : why);
      rc = HFDEA_ERR_INPUT;
    } else {
      int steady = !strncmp(e->quantity, "steady.", 7);
      int history = !strncmp(e->quantity, "history.", 8);
      int sweep = !strncmp(e->quantity, "sweep.", 6);
      if (((steady || sweep) && d != HFDEA_DIM_NONE && d != HFDEA_DIM_VOLTAGE) ||
          (history && d != HFDEA_DIM_NONE && d != HFDEA_DIM_TIME) ||
          (!steady && !history && !sweep && e->quantity[0])) {
        hfdea_ld_error(x->L, x->o, x->val[E_AT], q,
                       "wrong kind of 'at' (found %s, a %s; expected %s)",
                       x->val[E_AT]->text, hfdea_dimension_name(d),
                       steady || sweep ? "a voltage" : history ? "a time"
                       : "no 'at' for summary values");
        rc = HFDEA_ERR_INPUT;
      } else if ((steady || history) && e->trend != HFDEA_TREND_NONE) {
        hfdea_ld_error(x->L, x->o, x->val[E_AT], q,
                       "not used with a %s trend (found at: %s; expected "
                       "no 'at': the trend runs over every row of %s)",
                       steady ? "steady" : "history", x->val[E_AT]->text,
                       steady ? HFDEA_FILE_STEADY : HFDEA_FILE_HISTORY);
        rc = HFDEA_ERR_INPUT;
      }
      e->has_at = 1;
      snprintf(e->at_unit_dimension, sizeof e->at_unit_dimension, "%s",
               d == HFDEA_DIM_VOLTAGE ? "voltage" : d == HFDEA_DIM_TIME ? "time" : "");
    }
  }
  return rc;
}

/* abs_tol: 1 % of a dimensional quantity (a force) is refused with its own
 * message: it is a relative tolerance (rel_tol), not 0.01 N.  Returns
 * HFDEA_ERR_INPUT (reported) for such a percentage, else HFDEA_OK. */
static int abs_tol_percent(const expect_item *x, const char *q, const hfdea_expect *e) {
  const char *unit, *text = x->val[E_ABS]->text;
  double v;
  hfdea_dimension found;
  char why[WHY_LEN];
  const int dim = expect_dimension(e, &unit);
  const hfdea_dimension d = dim < 0 ? HFDEA_DIM_FRACTION : (hfdea_dimension)dim;
  if (d == HFDEA_DIM_FRACTION || hfdea_parse_quantity_any(text, &v, &found, why, sizeof why) ||
      found != HFDEA_DIM_FRACTION)
    return HFDEA_OK;
  hfdea_ld_error(x->L, x->o, x->val[E_ABS], q,
                 "a percentage is not an absolute tolerance (found '%s' for %s, which is in "
                 "%s; expected a tolerance in its unit%s%s%s, or rel_tol: %s for a relative "
                 "one)", text, e->quantity, unit, d == HFDEA_DIM_NONE ? "" : " such as ",
                 d == HFDEA_DIM_NONE ? "" : hfdea_dimension_examples(d),
                 d == HFDEA_DIM_NONE ? " (a bare number)" : "", text);
  return HFDEA_ERR_INPUT;
}

/* rel_tol: a fraction; abs_tol: in the quantity's own unit (a percentage
 * only for a dimensionless one); both >= 0 (-1 when not given). */
static int expect_tolerances(const expect_item *x, hfdea_expect *e) {
  char q[FULL_KEY + 16];
  int rc = HFDEA_OK;
  e->rel_tol = -1;
  e->abs_tol = -1;
  for (int j = E_REL; j <= E_ABS; j++) {
    if (!x->val[j]) continue;
    snprintf(q, sizeof q, "%s.%s", x->p, expect_names_[j]);
    double t;
    if (j == E_ABS && x->val[j]->type == YN_SCALAR && abs_tol_percent(x, q, e)) {
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    if (j == E_ABS && x->val[j]->type == YN_SCALAR
            ? expect_number(x, x->val[j], q, e, &t)
            : hfdea_ld_item_number(x->L, x->o, x->val[j], q, HFDEA_DIM_FRACTION, &t)) {
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    if (t < 0) {
      hfdea_ld_error(x->L, x->o, x->val[j], q, "must not be negative (found %s; expected >= 0)",
                     x->val[j]->text);
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    if (j == E_REL)
      e->rel_tol = t;
    else
      e->abs_tol = t;
  }
  return rc;
}

static int convert_expect(loader *L, int k) {
  const key_src *o = &L->src[k];
  const ynode *n = o->node;
  const char *path = hfdea_key_get(k)->path;
  if (n->type != YN_SEQ) {
    hfdea_ld_error(L, o, n, path, "must be a list (found %s; expected e.g. - {quantity: "
                   "steady.axial_strain, at: 2 kV, value: 0.015, rel_tol: 0.02})",
                   hfdea_ld_node_kind(n));
    return HFDEA_ERR_INPUT;
  }
  if (n->n_kids > HFDEA_MAX_EXPECT) {
    hfdea_ld_error(L, o, n, path, "too many expectations (found %d; expected at most %d)",
                   n->n_kids, HFDEA_MAX_EXPECT);
    return HFDEA_ERR_INPUT;
  }
  free(L->s->expectations);
  L->s->expectations = calloc(1, sizeof *L->s->expectations +
                                     (size_t)n->n_kids * sizeof L->s->expectations->item[0]);
  if (!L->s->expectations) return HFDEA_ERR_MEMORY;
  int rc = HFDEA_OK;
  for (int i = 0; i < n->n_kids; i++) {
    char p[FULL_KEY];
    snprintf(p, sizeof p, "%s[%d]", path, i);
    expect_item x = {.L = L, .o = o, .it = n->kid[i], .p = p};
    hfdea_expect *e = &L->s->expectations->item[i];
    if (x.it->type != YN_MAP) {
      hfdea_ld_error(L, o, x.it, p, "must be a mapping (found %s; expected {quantity: ..., "
                     "value: ...})", hfdea_ld_node_kind(x.it));
      rc = HFDEA_ERR_INPUT;
      continue;
    }
    if (hfdea_ld_item_members(L, o, x.it, p, expect_names_, E_COUNT, x.val)) rc = HFDEA_ERR_INPUT;
    e->loc.line = x.it->line;
    e->loc.column = x.it->column;
    /* in this order: the trend needs the quantity, the 'at' the trend */
    if (expect_quantity(&x, e)) rc = HFDEA_ERR_INPUT;
    if (expect_trend(&x, e)) rc = HFDEA_ERR_INPUT;
    if (expect_value(&x, e)) rc = HFDEA_ERR_INPUT;
    if (expect_at(&x, e)) rc = HFDEA_ERR_INPUT;
    if (expect_tolerances(&x, e)) rc = HFDEA_ERR_INPUT;
  }
  L->s->expectations->n = n->n_kids;
  return rc;
}

/* Convert the given value of key k into the scenario. */
int hfdea_ld_convert(loader *L, int k) {
  const key_info *ki = hfdea_key_get(k);
  const key_src *o = &L->src[k];
  char why[WHY_LEN];
  switch (ki->kind) {
    case KEY_COVERAGE: return convert_coverage(L, k);
    case KEY_FIELDS: return convert_fields(L, k);
    case KEY_VALUES:
    case KEY_GRID:
    case KEY_POINTS:
    case KEY_SAMPLE:
    case KEY_VOLTAGES:
    case KEY_COLUMNS: return hfdea_ld_convert_sweep(L, k);
    case KEY_BRANCHES: return convert_branches(L, k);
    case KEY_DEBYE: return convert_debye(L, k);
    case KEY_EXPECT: return convert_expect(L, k);
    case KEY_TERMS: return convert_terms(L, k);
    case KEY_INVERSE: return hfdea_ld_convert_inverse(L, k);
    default: break;
  }
  if (hfdea_key_is_list(L->s, k)) return convert_terms(L, k);
  const char *text = scalar_of(L, k);
  if (!text) return HFDEA_ERR_INPUT;
  switch (ki->kind) {
    case KEY_NUMBER: {
      double v;
      if (hfdea_parse_quantity_for(text, hfdea_key_dimension(L->s, k), ki->example, &v, why,
                                   sizeof why)) {
        hfdea_ld_error(L, o, o->node, ki->path, "%s", why);
        return HFDEA_ERR_INPUT;
      }
      *hfdea_key_number(L->s, k) = v;
      return HFDEA_OK;
    }
    case KEY_INT: {
      long v;
      if (hfdea_parse_int(text, -WIDE_INT, WIDE_INT, &v, why, sizeof why)) {
        hfdea_ld_error(L, o, o->node, ki->path, "%s", why);
        return HFDEA_ERR_INPUT;
      }
      if (!strcmp(ki->path, "hfdea") && v != 1) {
        hfdea_ld_error(L, o, o->node, ki->path, "unsupported schema version (found %ld; expected "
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
      hfdea_ld_error(L, o, o->node, ki->path, "not a boolean (found '%s'; expected true or false)",
                     text);
      return HFDEA_ERR_INPUT;
    }
    case KEY_ENUM: {
      int n = 0;
      for (; ki->names[n]; n++)
        if (!strcmp(text, ki->names[n])) return *hfdea_key_int(L->s, k) = n, HFDEA_OK;
      const char *best = hfdea_closest_word(text, ki->names, n);
      char exp[LIST_LEN], hint[HFDEA_KEY_LEN + 32] = "";
      hfdea_ld_expected_text(L->s, k, exp, sizeof exp);
      if (best) snprintf(hint, sizeof hint, "; did you mean '%s'?", best);
      hfdea_ld_error(L, o, o->node, ki->path, "unknown value%s (found '%s'; expected %s)", hint,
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
void hfdea_ld_set_default(loader *L, int k) {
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
    case KEY_COLUMNS:
      s->sweep.n_maps = 1;
      snprintf(s->sweep.maps[0], sizeof s->sweep.maps[0], "%s", HFDEA_SWEEP_DEFAULT_MAP);
      return;
    default: return; /* strings "", lists empty */
  }
}

