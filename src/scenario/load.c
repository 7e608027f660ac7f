/* Loading a scenario: YAML file -> node tree -> per-key sources (file values,
 * minus `--unset`, then `--set` overrides) -> typed SI values with defaults ->
 * checks.
 *
 * Phases (every phase reports all of its errors; a key that failed is marked
 * "bad" so later rules that depend on it stay quiet instead of cascading):
 *   1. read the file (size cap) and parse it (hfdea_yn_parse);
 *   2. walk the mappings: every key must be known (else "did you mean"), no
 *      duplicates, sections must be mappings;
 *   3. remove the --unset keys and sections from the file's, then apply the
 *      overrides at their keys, as if written there;
 *   4. convert the keys that decide which others are meaningful and used
 *      (model, study, the sweep's inner study, the frequency-response method,
 *      protocol type, hyperelastic model, core type), then every other key
 *      (convert.c): given and meaningful -> converted; given and not
 *      meaningful -> error; not given -> default or "required" (only when
 *      the model and study use it);
 *   5. the capabilities (capability.c): every given key must be used by the
 *      model and study;
 *   6. geometry (two of three radii), derived defaults (bulk modulus, output
 *      directory), then hfdea_check_scenario (ranges, cross-field rules), then
 *      the sweep's own rules and its points against the resolved scenario
 *      (sweep_finish.c). */
#define _XOPEN_SOURCE 700

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/words.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "scenario/loader.h"
#include "scenario/history_interval.h"
#include "scenario/sweep_space.h"

/* Messages are built in bounded buffers and truncated on purpose when a user
 * writes absurdly long keys or values. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

#define BULK_FACTOR 1000.0        /* default bulk modulus = 1000 mu0                 */
#define RADII_REL_TOL 1e-9        /* three radii given: B - A = t within this        */

/* ---- messages ---------------------------------------------------------------- */

/* Report an error about node n (from origin o) under `path`. */
void hfdea_ld_error(loader *L, const key_src *o, const ynode *n, const char *path,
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

const char *hfdea_ld_node_kind(const ynode *n) {
  return n->type == YN_MAP ? "a mapping" : n->type == YN_SEQ ? "a list" : "a single value";
}

/* Join "a" and "b" into "a.b" (or "b" when a is ""). */
static void join(char *out, size_t size, const char *a, const char *b) {
  if (a[0])
    snprintf(out, size, "%s.%s", a, b);
  else
    snprintf(out, size, "%s", b);
}

/* The member names of section `sec` (last path parts) into cand. */
static int section_members(const char *sec, const char **cand, int max) {
  int n = 0;
  char parent[FULL_KEY];
  for (int k = 0; k < hfdea_key_count() && n < max; k++) {
    hfdea_key_parent(hfdea_key_get(k)->path, parent, sizeof parent);
    if (!strcmp(parent, sec)) cand[n++] = hfdea_key_last_part(hfdea_key_get(k)->path);
  }
  for (int i = 1; i < hfdea_section_count() && n < max; i++) {
    hfdea_key_parent(hfdea_section_get(i), parent, sizeof parent);
    if (!strcmp(parent, sec)) cand[n++] = hfdea_key_last_part(hfdea_section_get(i));
  }
  return n;
}

void hfdea_ld_list_words(const char **w, int n, char *buf, size_t size) {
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
  hfdea_ld_list_words(cand, n, list, sizeof list);
  const char *best = hfdea_closest_word(kn->text, cand, n);
  if (best) {
    snprintf(hint, sizeof hint, "; did you mean '%s'?", best);
  } else {
    /* the right key in the wrong section? */
    for (int k = 0; k < hfdea_key_count(); k++)
      if (!strcmp(hfdea_key_last_part(hfdea_key_get(k)->path), kn->text)) {
        snprintf(hint, sizeof hint, "; did you mean '%s'?", hfdea_key_get(k)->path);
        break;
      }
  }
  hfdea_ld_error(L, NULL, kn, full, "unknown key%s (found '%s'; expected one of %s%s%s)", hint,
                 kn->text, sec[0] ? sec : "the top-level keys", sec[0] ? ": " : ": ", list);
}

static void walk_map(loader *L, const ynode *map, const char *sec) {
  for (int i = 0; i + 1 < map->n_kids; i += 2) {
    if (L->c.n_errors > HFDEA_MAX_DIAGNOSTICS) return;
    const ynode *kn = map->kid[i], *vn = map->kid[i + 1];
    if (kn->type != YN_SCALAR || !kn->text[0]) {
      hfdea_ld_error(L, NULL, kn, sec[0] ? sec : "file",
                     "keys must be plain words (found %s as a key; expected e.g. length)",
                     kn->type == YN_SCALAR ? "an empty string" : hfdea_ld_node_kind(kn));
      continue;
    }
    char full[FULL_KEY];
    join(full, sizeof full, sec, kn->text);
    int si = hfdea_section_find(full);
    if (si > 0) {
      if (L->sec[si].origin != SRC_DEFAULT) {
        hfdea_ld_error(L, NULL, kn, full, "duplicate key (first at line %d; expected each key "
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
        hfdea_ld_list_words(cand, section_members(full, cand, MAX_CANDIDATES), list, sizeof list);
        hfdea_ld_error(L, NULL, vn, full, "must be a mapping (found %s; expected keys: %s)",
                       hfdea_ld_node_kind(vn), list);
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
      hfdea_ld_error(L, NULL, kn, full, "duplicate key (first at line %d; expected each key once)",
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

/* "; did you mean 'load.gravity'?" for a key path typed on the command line:
 * a path a typo or two away ("geometry.inner_radus"); else a key with the
 * same last part in another section ("material.gravity", "inner_radius");
 * else the closest path; else the closest last part ("radial_element").  ""
 * when nothing is close. */
static void command_line_hint(const char *key, char *hint, size_t size) {
  enum { TYPO_EDITS = 2 };
  const char *cand[2 * MAX_CANDIDATES], *last[MAX_CANDIDATES], *best = NULL;
  const char *part = hfdea_key_last_part(key);
  int n = 0, nl = 0;
  for (int i = 0; i < hfdea_key_count() && nl < MAX_CANDIDATES; i++) {
    cand[n++] = hfdea_key_get(i)->path;
    last[nl++] = hfdea_key_last_part(hfdea_key_get(i)->path);
  }
  for (int i = 1; i < hfdea_section_count() && n < 2 * MAX_CANDIDATES; i++)
    cand[n++] = hfdea_section_get(i);
  const char *full = hfdea_closest_word(key, cand, n);
  if (full && hfdea_edit_distance(key, full) <= TYPO_EDITS) best = full;
  for (int i = 0; i < nl && !best; i++)
    if (!strcmp(last[i], part)) best = hfdea_key_get(i)->path;
  if (!best) best = full;
  if (!best) {
    const char *near = hfdea_closest_word(part, last, nl);
    for (int i = 0; i < nl && !best; i++)
      if (last[i] == near) best = hfdea_key_get(i)->path;
  }
  hint[0] = '\0';
  if (best) snprintf(hint, size, "; did you mean '%s'?", best);
}

/* `key` is LIST[i]... of a list-valued key (material.viscoelastic[0].x):
 * report that, not "unknown key" (review F16).  Returns 1 if reported. */
static int element_override(loader *L, const char *option, const char *key) {
  char base[FULL_KEY];
  const char *bracket = strchr(key, '[');
  if (!bracket || (size_t)(bracket - key) >= sizeof base) return 0;
  memcpy(base, key, (size_t)(bracket - key));
  base[bracket - key] = '\0';
  const int k = hfdea_key_find(base);
  if (k < 0) return 0;
  const key_info *ki = hfdea_key_get(k);
  sweep_key_ref ref;
  if (hfdea_sweep_key_parse(key, &ref))
    hfdea_diag_addf(L->c.diag, "%s %s: %s: one element of a list cannot be %s alone (found "
                    "'%s'; expected the whole list, e.g. %s '%s=%s'; a sweep, calibrate or "
                    "optimize takes the element path)", option, key, key,
                    strcmp(option, "--set") ? "unset" : "set", key, option, base, ki->example);
  else
    hfdea_diag_addf(L->c.diag, "%s %s: %s: no such element or field of %s (found '%s'; "
                    "expected an item of the form %s)", option, key, key, base, key,
                    ki->example);
  L->c.n_errors++;
  return 1;
}

/* An unknown key after --set or --unset (`option`). */
static void unknown_override(loader *L, const char *option, const char *key) {
  char hint[FULL_KEY + 32];
  if (element_override(L, option, key)) return;
  command_line_hint(key, hint, sizeof hint);
  hfdea_diag_addf(L->c.diag, "%s %s: %s: unknown key%s (found '%s'; expected a key path such "
                  "as geometry.inner_radius; `hfdea keys` lists them)", option, key, key, hint,
                  key);
  L->c.n_errors++;
}

/* --unset KEY: forget the file's value of KEY, or of every key and section
 * under the section KEY, as if the file did not have them. */
static void apply_unset(loader *L, const char *key) {
  int k = hfdea_key_find(key), si = hfdea_section_find(key);
  if (!key[0] || (k < 0 && si <= 0)) {
    unknown_override(L, "--unset", key);
    return;
  }
  if (k >= 0) {
    if (L->src[k].origin == SRC_FILE) memset(&L->src[k], 0, sizeof L->src[k]);
    return;
  }
  size_t n = strlen(key);
  for (int i = 0; i < hfdea_key_count(); i++) {
    const char *p = hfdea_key_get(i)->path;
    if (!strncmp(p, key, n) && p[n] == '.' && L->src[i].origin == SRC_FILE)
      memset(&L->src[i], 0, sizeof L->src[i]);
  }
  for (int i = 1; i < hfdea_section_count(); i++) {
    const char *p = hfdea_section_get(i);
    if ((i == si || (!strncmp(p, key, n) && p[n] == '.')) && L->sec[i].origin == SRC_FILE)
      memset(&L->sec[i], 0, sizeof L->sec[i]);
  }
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
      hfdea_ld_list_words(cand, section_members(key, cand, MAX_CANDIDATES), list, sizeof list);
      hfdea_ld_error(L, &origin, NULL, key, "a section, not a value (found '%s'; expected one "
                     "of its keys: %s, or --unset %s to remove the whole section)", key, list,
                     key);
      return HFDEA_OK;
    }
    unknown_override(L, "--set", key);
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
    hfdea_ld_error(L, &origin, NULL, key, "empty value (found '%s='; expected %s=VALUE, e.g. "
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
  hfdea_key_parent(key, parent, sizeof parent);
  while (parent[0]) {
    int si = hfdea_section_find(parent);
    if (si > 0 && L->sec[si].origin == SRC_DEFAULT) L->sec[si] = origin;
    char up[FULL_KEY];
    hfdea_key_parent(parent, up, sizeof up);
    memcpy(parent, up, sizeof parent);
  }
  return HFDEA_OK;
}

static int given(const loader *L, int k) { return L->src[k].origin != SRC_DEFAULT; }

/* load.hanging_mass and load.prestretch exclude each other.  A --set of one
 * on a file that gives the other is refused as a file giving both is (it
 * used to drop the file's value without a word), naming the --unset that
 * makes the --set a replacement; a file giving both is WHEN_MASS's. */
static void exclusive_load(loader *L) {
  const int km = hfdea_key_find("load.hanging_mass"), kp = hfdea_key_find("load.prestretch");
  if (!given(L, km) || !given(L, kp) || L->bad[km] || L->bad[kp]) return;
  if (L->src[km].origin != SRC_SET && L->src[kp].origin != SRC_SET) return;
  const int k = L->src[kp].origin == SRC_SET ? kp : km, other = k == kp ? km : kp;
  const char *name = hfdea_key_get(k)->path, *gone = hfdea_key_get(other)->path;
  if (L->src[other].origin == SRC_SET)
    hfdea_check_report(&L->c, k, "give one of load.hanging_mass and load.prestretch (found "
                       "--set of both; expected one --set)");
  else
    hfdea_check_report(&L->c, k, "replaces %s, which the file gives (found both; expected one "
                       "of them: --unset %s --set %s=...)", gone, gone, name);
  L->bad[km] = L->bad[kp] = 1;
}

static void required_missing(loader *L, int k) {
  char exp[LIST_LEN];
  hfdea_ld_expected_text(L->s, k, exp, sizeof exp);
  hfdea_check_report(&L->c, k, "required key missing (found nothing; expected %s)", exp);
  L->bad[k] = 1;
}

/* 1 if the model and study use key k, as far as they are known (a failed
 * model or study key leaves every key "used": nothing is judged on a guess). */
static int used(const loader *L, int k) {
  return L->selectors_bad || hfdea_key_used(L->s, k);
}

/* Convert key k if given (and meaningful), else default it.  A given key the
 * model and study do not use is left at its default for the capability check
 * to report, unless its value must be read: an on/off key (is it off?) or an
 * enum (which keys does it make meaningful?). */
static void resolve_key(loader *L, int k) {
  const key_info *ki = hfdea_key_get(k);
  if (L->bad[k]) return;
  int active = hfdea_key_active(L->s, k);
  if (given(L, k)) {
    if (!active) {
      char why[LIST_LEN];
      hfdea_key_inactive_reason(L->s, k, why, sizeof why);
      hfdea_ld_error(L, &L->src[k], L->src[k].node, ki->path, "%s", why);
      L->bad[k] = 1;
      return;
    }
    /* enums are always read: their values decide which keys are meaningful */
    if (!used(L, k) && !(ki->flags & KEYF_OFF) && ki->kind != KEY_ENUM) {
      if (!(ki->flags & KEYF_CUSTOM)) hfdea_ld_set_default(L, k);
      return;
    }
    if (hfdea_ld_convert(L, k)) L->bad[k] = 1;
    return;
  }
  if (!active) return;
  if (ki->flags & KEYF_CUSTOM) return;
  if ((ki->flags & KEYF_REQUIRED) && used(L, k)) {
    required_missing(L, k);
    return;
  }
  hfdea_ld_set_default(L, k);
}

/* ---- phase 6: the custom rules ------------------------------------------------------ */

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
      /* a --set of the third: say which --unset makes it replace one */
      const int three[3] = {ka, kb, kt};
      int ks = -1, n_set = 0;
      for (int i = 0; i < 3; i++)
        if (L->src[three[i]].origin == SRC_SET) ks = three[i], n_set++;
      if (n_set == 1) {
        const char *o[2];
        for (int i = 0, j = 0; i < 3; i++)
          if (three[i] != ks) o[j++] = hfdea_key_get(three[i])->path;
        hfdea_check_report(&L->c, ks, "disagrees with the file's %s and %s (found wall %s, but "
                           "outer_radius - inner_radius = %s; expected two of the three: add "
                           "--unset %s or --unset %s)", o[0], o[1], a, b, o[0], o[1]);
      } else {
        hfdea_check_report(&L->c, kt, "inconsistent with the radii (found %s, but outer_radius "
                           "- inner_radius = %s; expected two of the three, or three that "
                           "agree)", a, b);
      }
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

static void resolve_custom(loader *L) {
  hfdea_scenario *s = L->s;
  resolve_geometry(L);
  int kk = hfdea_key_find("material.bulk_modulus");
  if (!given(L, kk) && !L->bad[kk]) {
    double mu0 = hfdea_material_mu0(&s->material.hyperelastic);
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
    if (s->protocol.type == HFDEA_PROTOCOL_CHARGE && used(L, kmax))
      required_missing(L, kmax);
    else
      s->protocol.max = hfdea_key_get(kmax)->def;
  }
  /* (a value given but not used by the study was not read: derived too) */
  int kh = hfdea_key_find("output.history_interval");
  if (!(given(L, kh) && used(L, kh)) && !L->bad[kh])
    s->output.history_interval = hfdea_history_interval_default(&s->protocol);
  int kd = hfdea_key_find("output.directory");
  if (!given(L, kd) && !L->bad[kd]) {
    memset(s->output.directory, 0, sizeof s->output.directory);
    snprintf(s->output.directory, sizeof s->output.directory, "out/%s",
             s->name[0] ? s->name : "scenario");
  }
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
    hfdea_ld_error(L, NULL, root, "file", "the top level must be a mapping of keys (found %s; "
                   "expected hfdea: 1, name: ..., geometry: ...)", hfdea_ld_node_kind(root));
  } else {
    walk_map(L, root, "");
  }
  /* --unset first (it edits the file), then every --set, whatever their order */
  for (int i = 0; i < n_ov; i++)
    if (ov[i].value == HFDEA_UNSET) apply_unset(L, ov[i].key ? ov[i].key : "");
  for (int i = 0; i < n_ov; i++)
    if (ov[i].value != HFDEA_UNSET) HFDEA_CALL(apply_override(L, &ov[i]));
  if (!root || root->type != YN_MAP) {
    /* nothing else to say about a file that is not a mapping, unless overrides erred */
    return HFDEA_OK;
  }
  /* the keys that decide which others are meaningful and used, in this order:
   * whether the later ones are used depends on the earlier ones */
  static const char *const first[] = {"model", "study", "sweep.inner_study",
                                      "calibrate.inner_study", "optimize.inner_study",
                                      "frequency_response.method", "protocol.type",
                                      "material.hyperelastic.model", "core.type"};
  enum { N_SELECTORS = 6 }; /* model .. frequency_response.method */
  s->has_sweep = L->sec[hfdea_section_find("sweep")].origin != SRC_DEFAULT;
  s->inverse.has_calibrate = L->sec[hfdea_section_find("calibrate")].origin != SRC_DEFAULT;
  s->inverse.has_optimize = L->sec[hfdea_section_find("optimize")].origin != SRC_DEFAULT;
  s->has_compare = L->sec[hfdea_section_find("compare")].origin != SRC_DEFAULT;
  exclusive_load(L);
  s->load.prestretch_given = given(L, hfdea_key_find("load.prestretch"));
  /* a sweep's inner study is known before it is converted: default static */
  s->sweep.inner_study = HFDEA_STUDY_STATIC;
  s->inverse.inner_study = HFDEA_STUDY_STATIC;
  for (size_t i = 0; i < sizeof first / sizeof first[0]; i++) {
    int k = hfdea_key_find(first[i]);
    resolve_key(L, k);
    if (i < N_SELECTORS && L->bad[k]) L->selectors_bad = 1;
  }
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
  if (!L->selectors_bad) hfdea_check_capabilities(s, &L->c, L->bad);
  resolve_custom(L);
  hfdea_check_scenario(s, &L->c);
  if (L->c.n_errors == 0) hfdea_check_inverse(s, &L->c);
  HFDEA_CALL(hfdea_ld_finish_sweep(L));
  return HFDEA_OK;
}

/* Load YAML text; `unused` (may be NULL) collects the unused given keys
 * instead of reporting them (check_ctx.unused). */
static int load_text(const char *text, size_t length, const char *name, const char *folder,
                     const char *source_path, const hfdea_override *ov, int n_ov,
                     hfdea_diagnostics *unused, hfdea_scenario **out, hfdea_diagnostics *diag) {
  *out = NULL;
  loader L;
  memset(&L, 0, sizeof L);
  L.c.diag = diag;
  L.c.unused = unused;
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
    hfdea_scenario_free(&L.s);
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
    hfdea_scenario_free(&L.s);
    HFDEA_ERROR(rc, "loading %s failed", name);
  }
  if (errors) {
    hfdea_scenario_free(&L.s);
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
                   n_overrides, NULL, out, diag);
}

/* hfdea_scenario_load with the unused-key collector of load_text. */
static int load_file(const char *path, const hfdea_override *overrides, int n_overrides,
                     hfdea_diagnostics *unused, hfdea_scenario **out, hfdea_diagnostics *diag) {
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
    rc = load_text(buf, total, path, folder, path, overrides, n_overrides, unused, out, diag);
  else
    rc = load_text(buf, n, path, folder, path, overrides, n_overrides, unused, out, diag);
  free(buf);
  return rc;
}

int hfdea_scenario_load(const char *path, const hfdea_override *overrides, int n_overrides,
                        hfdea_scenario **out, hfdea_diagnostics *diag) {
  return load_file(path, overrides, n_overrides, NULL, out, diag);
}

int hfdea_scenario_unused(const char *path, const hfdea_override *overrides, int n_overrides,
                          hfdea_diagnostics *unused, hfdea_diagnostics *diag) {
  hfdea_scenario *s = NULL;
  const int rc = load_file(path, overrides, n_overrides, unused, &s, diag);
  hfdea_scenario_free(&s);
  return rc;
}

void hfdea_scenario_free(hfdea_scenario **s) {
  if (!s) return;
  if (*s) hfdea_sweep_space_free(&(*s)->sweep.space);
  if (*s) free((*s)->expectations);
  free(*s);
  *s = NULL;
}

int hfdea_scenario_expect_count(const hfdea_scenario *s) {
  return s && s->expectations ? s->expectations->n : 0;
}

const hfdea_expect *hfdea_scenario_expect(const hfdea_scenario *s, int i) {
  return &s->expectations->item[i];
}
