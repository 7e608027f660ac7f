/* A sweep's points (sweep_space.h): the table, the grid's cartesian product,
 * the Latin hypercube sample, the writers of the resolved form, the public
 * accessors (hfdea_sweep_point_count, ...), and the sweepable keys -- a
 * numeric key or one number of a list key -- resolved against the key table.
 *
 * The sample's generator is splitmix64 (Steele, Lea and Flood 2014): 64 bits
 * of state, a fixed sequence per seed on every platform, so a scenario file
 * with `seed:` names its points exactly (rand() would differ between C
 * libraries). */
#include "scenario/sweep_space.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/format.h"
#include "hfdea/status.h"
#include "output/output.h"

/* splitmix64's constants (its published definition). */
#define SPLITMIX_GAMMA 0x9e3779b97f4a7c15ULL
#define SPLITMIX_MUL1 0xbf58476d1ce4e5b9ULL
#define SPLITMIX_MUL2 0x94d049bb133111ebULL
#define UNIT_53 0x1.0p-53 /* 2^-53: 53 random bits -> [0, 1) */
enum { RANDOM_SHIFT = 11, TEXT_LEN = 256 }; /* 64 - 53; a message part */

/* Branch members, in the order of sweep_key_ref.member. */
static const char *const branch_members[] = {"shear_modulus", "relaxation_time"};

hfdea_sweep_space *hfdea_sweep_space_create(void) {
  hfdea_sweep_space *sp = calloc(1, sizeof *sp);
  if (sp) sp->form = HFDEA_SWEEP_VALUES;
  return sp;
}

void hfdea_sweep_space_free(hfdea_sweep_space **sp) {
  if (!sp || !*sp) return;
  for (int k = 0; k < HFDEA_MAX_SWEEP_KEYS; k++) free((*sp)->axis[k]);
  free((*sp)->values);
  free((*sp)->loc);
  free(*sp);
  *sp = NULL;
}

int hfdea_sweep_space_add_key(hfdea_sweep_space *sp, const char *path, hfdea_source_loc at) {
  if (sp->n_keys >= HFDEA_MAX_SWEEP_KEYS || strlen(path) >= HFDEA_KEY_LEN) return -1;
  const int k = sp->n_keys++;
  snprintf(sp->key[k], sizeof sp->key[k], "%s", path);
  sp->key_loc[k] = at;
  sp->unit[k][0] = '\0';
  sp->unit_si[k] = 1.0;
  return k;
}

void hfdea_sweep_space_note_unit(hfdea_sweep_space *sp, int k, const char *text) {
  if (k < 0 || sp->unit[k][0] || !text) return;
  char *end = NULL;
  strtod(text, &end);
  if (!end || end == text) return;
  while (*end == ' ' || *end == '\t') end++;
  if (!*end || strlen(end) >= SWEEP_UNIT_LEN) return;
  char one[SWEEP_UNIT_LEN + 8], why[256];
  double si = 0.0;
  hfdea_dimension d;
  snprintf(one, sizeof one, "1 %s", end);
  if (hfdea_parse_quantity_any(one, &si, &d, why, sizeof why) != HFDEA_OK || !(si > 0.0)) {
    hfdea_error_clear();
    return;
  }
  snprintf(sp->unit[k], sizeof sp->unit[k], "%s", end);
  sp->unit_si[k] = si;
}

int hfdea_sweep_space_alloc_points(hfdea_sweep_space *sp, int n) {
  free(sp->values);
  free(sp->loc);
  sp->n_points = 0;
  sp->values = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1) * (size_t)(sp->n_keys + 1));
  sp->loc = malloc(sizeof *sp->loc * (size_t)(n > 0 ? n : 1));
  if (!sp->values || !sp->loc) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%d sweep points", n);
  sp->n_points = n;
  return HFDEA_OK;
}

int hfdea_sweep_space_expand_grid(hfdea_sweep_space *sp, hfdea_source_loc at) {
  double total = 1.0;
  for (int k = 0; k < sp->n_keys; k++) total *= sp->n_axis[k];
  if (total > HFDEA_MAX_SWEEP_POINTS)
    HFDEA_ERROR(HFDEA_ERR_INPUT, "the grid has %.0f points (expected at most %d)", total,
                HFDEA_MAX_SWEEP_POINTS);
  HFDEA_CALL(hfdea_sweep_space_alloc_points(sp, (int)total));
  int idx[HFDEA_MAX_SWEEP_KEYS] = {0};
  for (int i = 0; i < sp->n_points; i++) {
    for (int k = 0; k < sp->n_keys; k++) sp->values[(size_t)i * sp->n_keys + k] = sp->axis[k][idx[k]];
    sp->loc[i] = at;
    /* the last key varies fastest: an odometer */
    for (int k = sp->n_keys - 1; k >= 0; k--) {
      if (++idx[k] < sp->n_axis[k]) break;
      idx[k] = 0;
    }
  }
  return HFDEA_OK;
}

/* splitmix64: the next 64 bits of the sequence of state *x. */
static uint64_t splitmix_next(uint64_t *x) {
  uint64_t z = (*x += SPLITMIX_GAMMA);
  z = (z ^ (z >> 30)) * SPLITMIX_MUL1;
  z = (z ^ (z >> 27)) * SPLITMIX_MUL2;
  return z ^ (z >> 31);
}

static double uniform01(uint64_t *x) { return (double)(splitmix_next(x) >> RANDOM_SHIFT) * UNIT_53; }

int hfdea_sweep_space_draw_sample(hfdea_sweep_space *sp, hfdea_source_loc at) {
  const int n = sp->sample_n;
  HFDEA_CALL(hfdea_sweep_space_alloc_points(sp, n));
  int *perm = malloc(sizeof(int) * (size_t)n);
  if (!perm) HFDEA_ERROR(HFDEA_ERR_MEMORY, "sample of %d points", n);
  uint64_t state = (uint64_t)sp->sample_seed;
  for (int k = 0; k < sp->n_keys; k++) {
    /* a random permutation of the strata (Fisher-Yates) */
    for (int i = 0; i < n; i++) perm[i] = i;
    for (int i = n - 1; i > 0; i--) {
      const int j = (int)(uniform01(&state) * (i + 1));
      const int t = perm[i];
      perm[i] = perm[j];
      perm[j] = t;
    }
    const double a = sp->log_scale[k] ? log(sp->lo[k]) : sp->lo[k];
    const double b = sp->log_scale[k] ? log(sp->hi[k]) : sp->hi[k];
    for (int i = 0; i < n; i++) {
      const double u = (perm[i] + uniform01(&state)) / n;
      double v = a + u * (b - a);
      if (sp->log_scale[k]) v = exp(v);
      /* round-off at a stratum's edge must not leave the range */
      sp->values[(size_t)i * sp->n_keys + k] = fmin(sp->hi[k], fmax(sp->lo[k], v));
    }
  }
  for (int i = 0; i < n; i++) sp->loc[i] = at;
  free(perm);
  return HFDEA_OK;
}

/* ---- writing the resolved form ---------------------------------------------- */

static void yaml_number(FILE *out, double v) {
  char text[HFDEA_NUMBER_TEXT];
  fputs(hfdea_format_double(v, text, sizeof text), out);
}

void hfdea_sweep_space_write_yaml(const hfdea_sweep_space *sp, FILE *out) {
  switch (sp->form) {
    case HFDEA_SWEEP_VALUES: /* sweep.values: one key */
      fputc('[', out);
      for (int i = 0; i < sp->n_points; i++) {
        if (i) fputs(", ", out);
        yaml_number(out, sp->values[i]);
      }
      fputc(']', out);
      return;
    case HFDEA_SWEEP_GRID:
      fputc('{', out);
      for (int k = 0; k < sp->n_keys; k++) {
        fprintf(out, "%s%s: [", k ? ", " : "", sp->key[k]);
        for (int i = 0; i < sp->n_axis[k]; i++) {
          if (i) fputs(", ", out);
          yaml_number(out, sp->axis[k][i]);
        }
        fputc(']', out);
      }
      fputc('}', out);
      return;
    case HFDEA_SWEEP_POINTS:
      fputc('[', out);
      for (int i = 0; i < sp->n_points; i++) {
        fputs(i ? ", {" : "{", out);
        for (int k = 0; k < sp->n_keys; k++) {
          fprintf(out, "%s%s: ", k ? ", " : "", sp->key[k]);
          yaml_number(out, sp->values[(size_t)i * sp->n_keys + k]);
        }
        fputc('}', out);
      }
      fputc(']', out);
      return;
    case HFDEA_SWEEP_SAMPLE:
      fprintf(out, "{n: %d, seed: %ld", sp->sample_n, sp->sample_seed);
      for (int k = 0; k < sp->n_keys; k++) {
        fprintf(out, ", %s: {min: ", sp->key[k]);
        yaml_number(out, sp->lo[k]);
        fputs(", max: ", out);
        yaml_number(out, sp->hi[k]);
        fprintf(out, ", log: %s}", sp->log_scale[k] ? "true" : "false");
      }
      fputc('}', out);
      return;
  }
}

static void json_list(hfdea_json *j, const double *v, int n, int stride) {
  hfdea_json_array(j);
  for (int i = 0; i < n; i++) hfdea_json_number(j, v[(size_t)i * stride]);
  hfdea_json_close_array(j);
}

void hfdea_sweep_space_write_json(const hfdea_sweep_space *sp, hfdea_json *j) {
  switch (sp->form) {
    case HFDEA_SWEEP_VALUES: json_list(j, sp->values, sp->n_points, 1); return;
    case HFDEA_SWEEP_GRID:
      hfdea_json_object(j);
      for (int k = 0; k < sp->n_keys; k++) {
        hfdea_json_key(j, sp->key[k]);
        json_list(j, sp->axis[k], sp->n_axis[k], 1);
      }
      hfdea_json_close_object(j);
      return;
    case HFDEA_SWEEP_POINTS:
      hfdea_json_array(j);
      for (int i = 0; i < sp->n_points; i++) {
        hfdea_json_object(j);
        for (int k = 0; k < sp->n_keys; k++) {
          hfdea_json_key(j, sp->key[k]);
          hfdea_json_number(j, sp->values[(size_t)i * sp->n_keys + k]);
        }
        hfdea_json_close_object(j);
      }
      hfdea_json_close_array(j);
      return;
    case HFDEA_SWEEP_SAMPLE:
      hfdea_json_object(j);
      hfdea_json_key(j, "n");
      hfdea_json_integer(j, sp->sample_n);
      hfdea_json_key(j, "seed");
      hfdea_json_integer(j, sp->sample_seed);
      for (int k = 0; k < sp->n_keys; k++) {
        hfdea_json_key(j, sp->key[k]);
        hfdea_json_object(j);
        hfdea_json_key(j, "min");
        hfdea_json_number(j, sp->lo[k]);
        hfdea_json_key(j, "max");
        hfdea_json_number(j, sp->hi[k]);
        hfdea_json_key(j, "log");
        hfdea_json_bool(j, sp->log_scale[k]);
        hfdea_json_close_object(j);
      }
      hfdea_json_close_object(j);
      return;
  }
}

/* ---- the public accessors ------------------------------------------------------- */

static const hfdea_sweep_space *space_of(const hfdea_scenario *s) {
  return s && s->has_sweep ? s->sweep.space : NULL;
}

hfdea_sweep_form hfdea_sweep_get_form(const hfdea_scenario *s) {
  const hfdea_sweep_space *sp = space_of(s);
  return sp ? sp->form : HFDEA_SWEEP_VALUES;
}

int hfdea_sweep_point_count(const hfdea_scenario *s) {
  const hfdea_sweep_space *sp = space_of(s);
  return sp ? sp->n_points : 0;
}

int hfdea_sweep_key_count(const hfdea_scenario *s) {
  const hfdea_sweep_space *sp = space_of(s);
  return sp ? sp->n_keys : 0;
}

const char *hfdea_sweep_key(const hfdea_scenario *s, int k) {
  const hfdea_sweep_space *sp = space_of(s);
  return sp && k >= 0 && k < sp->n_keys ? sp->key[k] : NULL;
}

double hfdea_sweep_value(const hfdea_scenario *s, int i, int k) {
  const hfdea_sweep_space *sp = space_of(s);
  if (!sp || i < 0 || i >= sp->n_points || k < 0 || k >= sp->n_keys) return NAN;
  return sp->values[(size_t)i * sp->n_keys + k];
}

const char *hfdea_sweep_key_unit(const hfdea_scenario *s, int k, double *si) {
  const hfdea_sweep_space *sp = space_of(s);
  *si = 1.0;
  if (!sp || k < 0 || k >= sp->n_keys) return "";
  if (sp->unit[k][0]) {
    *si = sp->unit_si[k];
    return sp->unit[k];
  }
  const hfdea_dimension d = hfdea_sweep_key_dimension(s, sp->key[k]);
  return d == HFDEA_DIM_NONE || d == HFDEA_DIM_FRACTION ? "" : hfdea_dimension_si_unit(d);
}

void hfdea_sweep_format_value(const hfdea_scenario *s, int i, int k, char *buf, size_t n) {
  double si = 1.0;
  const char *unit = hfdea_sweep_key_unit(s, k, &si);
  const double v = hfdea_sweep_value(s, i, k) / si;
  if (unit[0]) snprintf(buf, n, "%.6g %s", v, unit);
  else snprintf(buf, n, "%.6g", v);
}

/* ---- sweepable keys ----------------------------------------------------------------- */

/* "base[i]rest": the index and where the rest starts; 0 if not that form. */
static int split_index(const char *path, char *base, size_t size, int *index, const char **rest) {
  const char *open = strchr(path, '[');
  if (!open || (size_t)(open - path) >= size) return 0;
  memcpy(base, path, (size_t)(open - path));
  base[open - path] = '\0';
  const char *p = open + 1;
  if (*p < '0' || *p > '9' || (p[0] == '0' && p[1] >= '0' && p[1] <= '9')) return 0;
  long v = 0;
  for (; *p >= '0' && *p <= '9'; p++)
    if ((v = 10 * v + (*p - '0')) > HFDEA_MAX_SWEEP_POINTS) return 0;
  if (*p != ']') return 0;
  *index = (int)v;
  *rest = p + 1;
  return 1;
}

int hfdea_sweep_key_parse(const char *path, sweep_key_ref *ref) {
  memset(ref, 0, sizeof *ref);
  if (!path || !path[0]) return 0;
  char base[HFDEA_KEY_LEN];
  const char *rest = NULL;
  int index = 0;
  if (!split_index(path, base, sizeof base, &index, &rest)) {
    const int k = hfdea_key_find(path);
    if (k < 0 || !strcmp(path, "hfdea")) return 0;
    const key_info *ki = hfdea_key_get(k);
    if (ki->kind != KEY_NUMBER && ki->kind != KEY_INT) return 0;
    ref->k = k;
    ref->dim = ki->dim;
    ref->integer = ki->kind == KEY_INT;
    return 1;
  }
  const int k = hfdea_key_find(base);
  if (k < 0) return 0;
  const key_info *ki = hfdea_key_get(k);
  ref->k = k;
  ref->index = index;
  if (ki->kind == KEY_COVERAGE && !rest[0] && index < 2) {
    ref->element = SWEEP_ELEMENT_COVERAGE;
    ref->dim = HFDEA_DIM_FRACTION;
    return 1;
  }
  if (ki->kind == KEY_BRANCHES && rest[0] == '.' && index < HFDEA_MAX_BRANCHES) {
    for (int m = 0; m < 2; m++)
      if (!strcmp(rest + 1, branch_members[m])) {
        ref->element = SWEEP_ELEMENT_BRANCH;
        ref->member = m;
        ref->dim = m == 0 ? HFDEA_DIM_PRESSURE : HFDEA_DIM_TIME;
        return 1;
      }
    return 0;
  }
  const int terms = ki->kind == KEY_TERMS || !strcmp(base, "material.hyperelastic.mu");
  if (terms && !rest[0] && index < HFDEA_MAX_OGDEN_TERMS) {
    ref->element = SWEEP_ELEMENT_TERM;
    ref->dim = ki->dim;
    return 1;
  }
  return 0;
}

int hfdea_scenario_key_is_numeric(const char *key) {
  sweep_key_ref ref;
  return hfdea_sweep_key_parse(key, &ref);
}

int hfdea_sweep_key_settable(const hfdea_scenario *s, const char *path,
                             const sweep_key_ref *ref, char *why, size_t size) {
  const key_info *ki = hfdea_key_get(ref->k);
  if (!hfdea_key_active(s, ref->k)) {
    hfdea_key_inactive_reason(s, ref->k, why, size);
    return 0;
  }
  if (!hfdea_key_used(s, ref->k)) {
    char need[TEXT_LEN], study[TEXT_LEN];
    const int model_ok = (ki->use.models >> s->model) & 1u;
    hfdea_use_describe(&ki->use, !model_ok, need, sizeof need);
    hfdea_scenario_study_text(s, study, sizeof study);
    snprintf(why, size, "not used by model %s with study %s (found %s; expected a key that %s "
             "uses)", hfdea_model_name(s->model), study, path, need);
    return 0;
  }
  const int ogden = s->material.hyperelastic.model == HFDEA_HYPER_OGDEN;
  switch (ref->element) {
    case SWEEP_ELEMENT_NONE:
      if (hfdea_key_is_list(s, ref->k)) {
        snprintf(why, size, "a list of one modulus per Ogden term (found %s; expected one of "
                 "its numbers, e.g. %s[0])", path, path);
        return 0;
      }
      return 1;
    case SWEEP_ELEMENT_COVERAGE: return 1;
    case SWEEP_ELEMENT_BRANCH:
      if (ref->index < s->material.n_branches) return 1;
      snprintf(why, size, "no such branch (found %s; expected an index below the %d branch%s "
               "of material.viscoelastic)", path, s->material.n_branches,
               s->material.n_branches == 1 ? "" : "es");
      return 0;
    case SWEEP_ELEMENT_TERM:
      if (ogden && ref->index < s->material.hyperelastic.n_terms) return 1;
      if (ogden)
        snprintf(why, size, "no such Ogden term (found %s; expected an index below the %d "
                 "term%s)", path, s->material.hyperelastic.n_terms,
                 s->material.hyperelastic.n_terms == 1 ? "" : "s");
      else
        snprintf(why, size, "one number of an Ogden list (found %s with model %s; expected "
                 "material.hyperelastic.model ogden, or the key without [...])", path,
                 hfdea_hyper_model_name(s->material.hyperelastic.model));
      return 0;
  }
  return 0;
}

double *hfdea_sweep_key_slot(hfdea_scenario *s, const sweep_key_ref *ref) {
  switch (ref->element) {
    case SWEEP_ELEMENT_COVERAGE: return &s->electrodes.outer_coverage[ref->index];
    case SWEEP_ELEMENT_BRANCH:
      return ref->member == 0 ? &s->material.branch[ref->index].shear_modulus
                              : &s->material.branch[ref->index].relaxation_time;
    case SWEEP_ELEMENT_TERM: return &hfdea_key_terms(s, ref->k)[ref->index];
    case SWEEP_ELEMENT_NONE: break;
  }
  return hfdea_key_number(s, ref->k);
}

hfdea_dimension hfdea_sweep_key_dimension(const hfdea_scenario *s, const char *path) {
  sweep_key_ref ref;
  if (!hfdea_sweep_key_parse(path, &ref)) return HFDEA_DIM_NONE;
  return ref.element == SWEEP_ELEMENT_NONE ? hfdea_key_dimension(s, ref.k) : ref.dim;
}
