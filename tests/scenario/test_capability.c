/* Capabilities: no setting is silently ignored.  Generated from the key
 * table, for every key and every model x study (static, transient, the three
 * frequency-response methods, a sweep of a static and of a transient study, a
 * calibration and an optimization of a static study):
 *   - giving the key's example loads exactly when the key (and its enum value)
 *     is used by that model and study, as the table says (the rule evaluated
 *     here independently of capability.c);
 *   - when it loads, the value is in the scenario (it changed it) and the
 *     validate output (write_yaml) loads back to the identical scenario;
 *   - an on/off key given at its off value loads everywhere and changes
 *     nothing.
 * Then the facts themselves, written from the models' code, not from the
 * table: which model can run which study, and the settings issue 13 found
 * ignored (analytic and long-fiber ignoring clamped ends and partial
 * electrodes, a static study ignoring dynamics, ...).  Then the one rule for
 * unused blocks (sweep:, frequency_response:, compare:), --unset, and the
 * "did you mean" of --set. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "scenario/scenario_impl.h"
#include "scenario_same.h"
#include "workdir.h"


enum { MAX_OV = 16, CTX_TEXT = 512, N_BASES = 3 };

static const char *const bases_[N_BASES] = {
    "hfdea: 1\nname: m\ngeometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
    "material:\n  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}\n"
    "  relative_permittivity: 2.8\nload: {hanging_mass: 0.6 g}\n",
    "hfdea: 1\nname: n\ngeometry: {inner_radius: 142 um, wall_thickness: 93 um, length: 20 mm}\n"
    "material:\n  hyperelastic: {model: neo-hookean, mu: 100 kPa}\n"
    "  relative_permittivity: 2.8\nload: {prestretch: 1.2}\n",
    "hfdea: 1\nname: y\ngeometry: {outer_radius: 235 um, wall_thickness: 93 um, length: 20 mm}\n"
    "material:\n  hyperelastic: {model: yeoh, C10: 60 kPa}\n"
    "  relative_permittivity: 2.8\nload: {hanging_mass: 0.6 g}\n"};

/* ---- contexts: a model and a study ------------------------------------------------ */

typedef struct context {
  int model;             /* hfdea_model_type                             */
  int study;             /* hfdea_study_type                             */
  int method;            /* frequency response: hfdea_fr_method, else -1  */
  int inner;             /* sweep, calibrate, optimize: the inner study, else -1 */
} context;

static const char *const method_names_[] = {"small-signal", "time-domain", "both"};

static int n_contexts(context *c) {
  int n = 0;
  for (int m = 0; m < 3; m++) {
    c[n++] = (context){m, HFDEA_STUDY_STATIC, -1, -1};
    c[n++] = (context){m, HFDEA_STUDY_TRANSIENT, -1, -1};
    for (int f = 0; f < 3; f++) c[n++] = (context){m, HFDEA_STUDY_FREQUENCY_RESPONSE, f, -1};
    c[n++] = (context){m, HFDEA_STUDY_SWEEP, -1, HFDEA_STUDY_STATIC};
    c[n++] = (context){m, HFDEA_STUDY_SWEEP, -1, HFDEA_STUDY_TRANSIENT};
    c[n++] = (context){m, HFDEA_STUDY_CALIBRATE, -1, HFDEA_STUDY_STATIC};
    c[n++] = (context){m, HFDEA_STUDY_OPTIMIZE, -1, HFDEA_STUDY_STATIC};
  }
  return n;
}

/* The overrides that make context c; strings in `store`. */
static int context_overrides(const context *c, hfdea_override *ov, char store[][64]) {
  int n = 0;
  snprintf(store[n], 64, "%s", hfdea_model_name((hfdea_model_type)c->model));
  ov[n] = (hfdea_override){"model", store[n]}, n++;
  snprintf(store[n], 64, "%s", hfdea_study_name((hfdea_study_type)c->study));
  ov[n] = (hfdea_override){"study", store[n]}, n++;
  if (c->method >= 0)
    ov[n++] = (hfdea_override){"frequency_response.method", method_names_[c->method]};
  if (c->study == HFDEA_STUDY_CALIBRATE) {
    ov[n++] = (hfdea_override){"calibrate.parameters",
                               "[{key: material.relative_permittivity, min: 1.5, max: 8}]"};
    ov[n++] = (hfdea_override){"calibrate.data", "[{file: table.csv}]"};
  } else if (c->study == HFDEA_STUDY_OPTIMIZE) {
    ov[n++] = (hfdea_override){"optimize.parameters",
                               "[{key: geometry.inner_radius, min: 50 um, max: 200 um}]"};
    ov[n++] = (hfdea_override){"optimize.objective",
                               "{quantity: axial_strain, at: 250 V, goal: maximize}"};
  } else if (c->inner >= 0) {
    ov[n++] = (hfdea_override){"sweep.parameter", "geometry.length"};
    ov[n++] = (hfdea_override){"sweep.values", "[20 mm]"};
    snprintf(store[n], 64, "%s", hfdea_study_name((hfdea_study_type)c->inner));
    ov[n] = (hfdea_override){"sweep.inner_study", store[n]}, n++;
  }
  return n;
}

/* Split "a=b;c=d" (copied into buf) into overrides. */
static int split_context(const char *text, char *buf, size_t size, hfdea_override *ov, int max) {
  int n = 0;
  snprintf(buf, size, "%s", text ? text : "");
  for (char *p = buf; p && *p && n < max;) {
    char *semi = strchr(p, ';');
    if (semi) *semi = '\0';
    char *eq = strchr(p, '=');
    if (eq) {
      *eq = '\0';
      ov[n++] = (hfdea_override){p, eq + 1};
    }
    p = semi ? semi + 1 : NULL;
  }
  return n;
}

/* ---- the rule, evaluated here from the table's masks ------------------------------ */

static unsigned study_bit(int study, int method) {
  switch (study) {
    case HFDEA_STUDY_STATIC: return KEY_S_STATIC;
    case HFDEA_STUDY_TRANSIENT: return KEY_S_TRANSIENT;
    case HFDEA_STUDY_FREQUENCY_RESPONSE:
      return method == HFDEA_FR_SMALL_SIGNAL ? KEY_S_SMALL_SIGNAL
             : method == HFDEA_FR_TIME_DOMAIN ? KEY_S_TIME_DOMAIN : KEY_S_FREQUENCY;
    case HFDEA_STUDY_CALIBRATE: return KEY_S_CALIBRATE;
    case HFDEA_STUDY_OPTIMIZE: return KEY_S_OPTIMIZE;
    default: return KEY_S_SWEEP;
  }
}

/* Documented: a sweep uses its own keys (mask sweep alone) and the keys of
 * its inner study whose mask includes the sweep bit. */
static int covers(key_use u, const context *c) {
  const int inverse = c->study == HFDEA_STUDY_CALIBRATE || c->study == HFDEA_STUDY_OPTIMIZE;
  if (!((u.models >> c->model) & 1u)) return 0;
  if (c->study != HFDEA_STUDY_SWEEP && !inverse)
    return (u.studies & study_bit(c->study, c->method)) != 0;
  /* calibrate and optimize: their own keys, and the inner study's as in a sweep */
  if (inverse && (u.studies & study_bit(c->study, -1))) return 1;
  if (!(u.studies & KEY_S_SWEEP)) return 0;
  return (u.studies == KEY_S_SWEEP && !inverse) || (u.studies & study_bit(c->inner, -1)) != 0;
}

static int index_of(const char *const *names, const char *v) {
  for (int i = 0; names[i]; i++)
    if (!strcmp(names[i], v)) return i;
  return -1;
}

/* The context after the overrides (the last model/study/method/inner wins). */
static context effective(const hfdea_override *ov, int n) {
  static const char *const studies[] = {"transient", "static", "frequency-response", "sweep",
                                        "calibrate", "optimize", NULL};
  static const char *const models[] = {"axisymmetric", "long-fiber", "analytic", NULL};
  context c = {HFDEA_MODEL_AXISYMMETRIC, HFDEA_STUDY_TRANSIENT, HFDEA_FR_SMALL_SIGNAL,
               HFDEA_STUDY_STATIC};
  for (int i = 0; i < n; i++) {
    if (!strcmp(ov[i].key, "model")) c.model = index_of(models, ov[i].value);
    if (!strcmp(ov[i].key, "study")) c.study = index_of(studies, ov[i].value);
    if (!strcmp(ov[i].key, "frequency_response.method"))
      c.method = index_of(method_names_, ov[i].value);
    if (!strcmp(ov[i].key, "sweep.inner_study") || !strcmp(ov[i].key, "calibrate.inner_study") ||
        !strcmp(ov[i].key, "optimize.inner_study"))
      c.inner = index_of(studies, ov[i].value);
  }
  return c;
}

/* 1 if override i is replaced by a later one of the same key. */
static int replaced(const hfdea_override *ov, int n, int i) {
  for (int j = i + 1; j < n; j++)
    if (!strcmp(ov[j].key, ov[i].key)) return 1;
  return 0;
}

/* Documented (the key table's Allowed column): a key its model and study
 * use that still does nothing with the examples' values -- output.fields
 * times (the example) in a static run, sweep.pullin_tolerance in a
 * transient sweep.  Restated here, not read from capability.c. */
static int idle(const key_info *k, const context *c) {
  const int compound = c->study == HFDEA_STUDY_SWEEP || c->study == HFDEA_STUDY_CALIBRATE ||
                       c->study == HFDEA_STUDY_OPTIMIZE;
  const int run = compound ? c->inner : c->study;
  if (!strcmp(k->path, "output.fields")) return run == HFDEA_STUDY_STATIC;
  if (!strcmp(k->path, "sweep.pullin_tolerance"))
    return c->study == HFDEA_STUDY_SWEEP && c->inner == HFDEA_STUDY_TRANSIENT;
  return 0;
}

/* Every override's key (and enum value) is used in the effective context. */
static int expected_ok(const hfdea_override *ov, int n) {
  const context c = effective(ov, n);
  for (int i = 0; i < n; i++) {
    if (replaced(ov, n, i)) continue;
    const key_info *k = hfdea_key_get(hfdea_key_find(ov[i].key));
    if (!covers(k->use, &c) || (!strcmp(ov[i].value, k->example) && idle(k, &c))) return 0;
    if (k->kind == KEY_ENUM && k->value_use) {
      int v = index_of(k->names, ov[i].value);
      if (v >= 0 && !covers(k->value_use[v], &c)) return 0;
    }
  }
  return 1;
}

/* ---- loading ------------------------------------------------------------------------ */

static hfdea_scenario *load(const char *text, const hfdea_override *ov, int n,
                            hfdea_diagnostics **diag_out) {
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  hfdea_scenario *s = NULL;
  hfdea_scenario_load_string(text, strlen(text), "base.yaml", ov, n, &s, d);
  hfdea_error_clear();
  if (diag_out) *diag_out = d;
  else hfdea_diagnostics_free(&d);
  return s;
}

/* write_yaml, then load that text: the identical scenario (validate's promise). */
static int reloads_identically(const hfdea_scenario *s) {
  FILE *f = tmpfile();
  if (!f) return 0;
  hfdea_scenario_write_yaml(s, f);
  long n = ftell(f);
  rewind(f);
  char *buf = calloc((size_t)n + 1, 1);
  int ok = buf && fread(buf, 1, (size_t)n, f) == (size_t)n;
  fclose(f);
  hfdea_scenario *t = ok ? load(buf, NULL, 0, NULL) : NULL;
  ok = t && scenario_same(s, t);
  if (!ok) printf("---- does not reload identically:\n%s----\n", buf ? buf : "");
  hfdea_scenario_free(&t);
  free(buf);
  return ok;
}

static void print_diag(hfdea_diagnostics *d) {
  for (int i = 0; i < hfdea_diagnostics_count(d); i++)
    printf("    %s\n", hfdea_diagnostics_message(d, i));
}

/* The base that accepts key k (its example and context) in its home context. */
static const char *base_for(int k) {
  const key_info *ki = hfdea_key_get(k);
  for (int b = 0; b < N_BASES; b++) {
    hfdea_override ov[MAX_OV];
    char buf[CTX_TEXT];
    int n = split_context(ki->context, buf, sizeof buf, ov, MAX_OV - 1);
    ov[n++] = (hfdea_override){ki->path, ki->example};
    hfdea_scenario *s = load(bases_[b], ov, n, NULL);
    const int ok = s != NULL;
    hfdea_scenario_free(&s);
    if (ok) return bases_[b];
  }
  return NULL;
}

/* ---- the generated matrix ---------------------------------------------------------- */

/* 1 if one of the first n overrides sets `key` (then the key's example may
 * equal what the context already set). */
static int n_same_key(const hfdea_override *ov, int n, const char *key) {
  for (int i = 0; i < n; i++)
    if (!strcmp(ov[i].key, key)) return 1;
  return 0;
}

static void one_case(const char *base, int k, const context *cx, int *cases, int *refused) {
  const key_info *ki = hfdea_key_get(k);
  hfdea_override ov[MAX_OV];
  char store[MAX_OV][64], buf[CTX_TEXT];
  int n = context_overrides(cx, ov, store);
  /* a sweep gives its points one way: the grid, points or sample of the
   * key under test replaces the context's parameter and values */
  if (ki->kind == KEY_GRID || ki->kind == KEY_POINTS || ki->kind == KEY_SAMPLE) {
    int m = 0;
    for (int i = 0; i < n; i++)
      if (strcmp(ov[i].key, "sweep.parameter") && strcmp(ov[i].key, "sweep.values")) ov[m++] = ov[i];
    n = m;
  }
  n += split_context(ki->context, buf, sizeof buf, ov + n, MAX_OV - 1 - n);
  hfdea_scenario *before = load(base, ov, n, NULL);
  ov[n++] = (hfdea_override){ki->path, ki->example};
  const int want = expected_ok(ov, n);
  hfdea_diagnostics *d = NULL;
  hfdea_scenario *after = load(base, ov, n, &d);
  (*cases)++;
  *refused += !after;
  CHECKF((after != NULL) == want, "%s=%s with model %s, study %s%s%s%s%s: %s (expected %s)",
        ki->path, ki->example, hfdea_model_name((hfdea_model_type)cx->model),
        hfdea_study_name((hfdea_study_type)cx->study), cx->method >= 0 ? " method " : "",
        cx->method >= 0 ? method_names_[cx->method] : "", cx->inner >= 0 ? " inner " : "",
        cx->inner >= 0 ? hfdea_study_name((hfdea_study_type)cx->inner) : "",
        after ? "loaded" : "refused", want ? "loaded" : "refused");
  if ((after != NULL) != want) print_diag(d);
  /* a refusal names one of the keys given (or its block) */
  if (!after && !want) {
    int named = 0;
    for (int i = 0; i < hfdea_diagnostics_count(d); i++) {
      const char *m = hfdea_diagnostics_message(d, i);
      named |= strstr(m, "this block is not used") != NULL;
      for (int j = 0; j < n; j++) {
        char at[128];
        snprintf(at, sizeof at, ": %s: ", ov[j].key);
        named |= strstr(m, at) != NULL;
      }
    }
    CHECKF(named, "the refusal of %s names none of the keys given", ki->path);
    if (!named) print_diag(d);
  }
  if (after) {
    const int single = (ki->kind == KEY_INT && ki->lo == ki->hi) || !strcmp(ki->path, "hfdea") ||
                       n_same_key(ov, n - 1, ki->path);
    if (before && !single)
      CHECKF(!scenario_same(before, after), "%s=%s loaded but changed nothing (model %s)", ki->path,
            ki->example, hfdea_model_name((hfdea_model_type)cx->model));
    CHECKF(reloads_identically(after), "%s: validate output does not reload", ki->path);
  }
  hfdea_diagnostics_free(&d);
  hfdea_scenario_free(&before);
  hfdea_scenario_free(&after);
}

static void test_generated_matrix(void) {
  context cx[32];
  const int nc = n_contexts(cx);
  int cases = 0, refused = 0;
  for (int k = 0; k < hfdea_key_count(); k++) {
    const char *base = base_for(k);
    CHECKF(base != NULL, "%s=%s loads on no base", hfdea_key_get(k)->path,
          hfdea_key_get(k)->example);
    if (!base) continue;
    for (int c = 0; c < nc; c++) one_case(base, k, &cx[c], &cases, &refused);
  }
  printf("generated: %d key x model x study cases, %d refused as the table says\n", cases,
         refused);
  CHECKF(refused > 0 && refused < cases, "both outcomes occur");
}

/* Every on/off key at its off value: accepted with every model and study it
 * can appear in, and the same scenario as without it. */
static void test_off_values(void) {
  context cx[32];
  const int nc = n_contexts(cx);
  int cases = 0;
  for (int k = 0; k < hfdea_key_count(); k++) {
    const key_info *ki = hfdea_key_get(k);
    if (!(ki->flags & KEYF_OFF)) continue;
    char off[128];
    hfdea_key_off_text(k, off, sizeof off);
    for (int c = 0; c < nc; c++) {
      hfdea_override ov[MAX_OV];
      char store[MAX_OV][64], buf[CTX_TEXT];
      int n = context_overrides(&cx[c], ov, store);
      n += split_context(ki->context, buf, sizeof buf, ov + n, MAX_OV - 1 - n);
      hfdea_scenario *before = load(bases_[0], ov, n, NULL);
      if (!before) continue; /* an impossible model/study pair */
      ov[n++] = (hfdea_override){ki->path, off};
      hfdea_diagnostics *d = NULL;
      hfdea_scenario *after = load(bases_[0], ov, n, &d);
      cases++;
      CHECKF(after != NULL, "%s=%s (off) refused with model %s", ki->path, off,
            hfdea_model_name((hfdea_model_type)cx[c].model));
      if (!after) print_diag(d);
      if (after && ki->kind != KEY_FIELDS)
        CHECKF(scenario_same(before, after), "%s=%s (off) changed the scenario", ki->path, off);
      if (after) CHECKF(reloads_identically(after), "%s off: does not reload", ki->path);
      hfdea_diagnostics_free(&d);
      hfdea_scenario_free(&before);
      hfdea_scenario_free(&after);
    }
  }
  printf("off values: %d cases accepted\n", cases);
}

/* ---- the facts, from the models' code ---------------------------------------------- */

/* Load base 0 with overrides "k=v;k=v"; returns 1 if it loads.  With `want_in`,
 * the first message must contain it. */
static int loads(const char *sets, const char *want_in) {
  hfdea_override ov[MAX_OV];
  char buf[CTX_TEXT];
  int n = split_context(sets, buf, sizeof buf, ov, MAX_OV);
  hfdea_diagnostics *d = NULL;
  hfdea_scenario *s = load(bases_[0], ov, n, &d);
  const int ok = s != NULL;
  if (want_in) {
    int found = 0;
    for (int i = 0; i < hfdea_diagnostics_count(d); i++)
      found |= strstr(hfdea_diagnostics_message(d, i), want_in) != NULL;
    CHECKF(!ok && found, "%s: expected a refusal with '%s'", sets, want_in);
    if (!found) print_diag(d);
  }
  hfdea_diagnostics_free(&d);
  hfdea_scenario_free(&s);
  return ok;
}

static void test_model_study_pairs(void) {
  /* the analytic tube is an equilibrium: static studies only (study.c,
   * transient_study.c and frequency_study.c refuse it at run time) */
  static const struct { const char *sets; int ok; } pairs[] = {
      {"model=analytic;study=static", 1},
      {"model=analytic;study=transient", 0},
      {"model=analytic;study=frequency-response", 0},
      {"model=analytic;study=sweep;sweep.parameter=geometry.length;sweep.values=[20 mm]", 1},
      {"model=analytic;study=sweep;sweep.parameter=geometry.length;sweep.values=[20 mm];"
       "sweep.inner_study=transient", 0},
      {"model=long-fiber;study=transient", 1},
      {"model=long-fiber;study=frequency-response", 1},
      {"model=long-fiber;study=static", 1},
      {"model=axisymmetric;study=frequency-response", 1},
  };
  for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++)
    CHECKF(loads(pairs[i].sets, NULL) == pairs[i].ok, "%s: expected %s", pairs[i].sets,
          pairs[i].ok ? "valid" : "refused");
  loads("model=analytic;study=transient", "quasi-static");
}

static void test_issue_13_settings(void) {
  /* long-fiber is a section far from the ends, fully covered (long_fiber.c) */
  loads("model=long-fiber;ends.top=clamped", "--set ends.top: ends.top: not used by model "
                                             "long-fiber");
  loads("model=long-fiber;electrodes.outer_coverage=[0.4, 0.6]",
        "expected model axisymmetric, which uses it, or the value that means off, [0, 1]");
  loads("model=long-fiber;mesh.axial_elements=40", "mesh.axial_elements: not used by model "
                                                   "long-fiber");
  CHECKF(loads("model=long-fiber;ends.top=sliding;electrodes.outer_coverage=[0, 1]", NULL),
        "long-fiber with sliding ends and a full electrode");
  /* analytic: incompressible, no mesh, no circuit (longtube.h) */
  loads("model=analytic;study=static;material.bulk_modulus=100 MPa", "material.bulk_modulus: "
                                                                     "not used by model analytic");
  loads("model=analytic;study=static;mesh.radial_elements=6", "mesh.radial_elements");
  loads("model=analytic;study=static;core.type=sealed;core.liquid_bulk_modulus=2 GPa",
        "core.liquid_bulk_modulus: not used by model analytic");
  CHECKF(loads("model=analytic;study=static;core.type=sealed;load.fixed_length=true;"
              "material.breakdown_field=80 V/um", NULL), "analytic: sealed, held, breakdown");
  /* a static study is an equilibrium: no dynamics, no circuit, no integrator */
  static const char *const dynamic[] = {
      "load.mass_damping=0.01 N s/m", "protocol.dwell=2 s", "protocol.rise_time=2 ms",
      "electrodes.series_resistance=1 Mohm", "electrodes.leakage_conductivity=1e-12 S/m",
      "material.viscoelastic=[{shear_modulus: 1 kPa, relaxation_time: 1 s}]",
      "material.wall_damping=false", "solver.rtol=1e-8", "solver.atol=1e-9",
      "solver.max_step=1 ms", "output.history_interval=2 ms", "output.checkpoint_interval=1 s"};
  for (size_t i = 0; i < sizeof dynamic / sizeof dynamic[0]; i++) {
    char sets[CTX_TEXT], key[128];
    snprintf(sets, sizeof sets, "study=static;%s", dynamic[i]);
    snprintf(key, sizeof key, "%.*s: not used by study static", (int)strcspn(dynamic[i], "="),
             dynamic[i]);
    loads(sets, key);
  }
  CHECKF(loads("study=static;protocol.down=true;material.breakdown_field=80 V/um;"
              "output.fields=steps", NULL), "static: down, breakdown, fields");
  /* a small-signal response has no cycles, integrator or breakdown check */
  loads("study=frequency-response;frequency_response.cycles=30", "frequency_response.cycles: "
        "not used by study frequency-response (method small-signal)");
  loads("study=frequency-response;material.breakdown_field=80 V/um", "material.breakdown_field");
  CHECKF(loads("study=frequency-response;frequency_response.method=time-domain;"
              "frequency_response.cycles=30;solver.rtol=1e-8;material.breakdown_field=80 V/um",
              NULL), "time-domain uses cycles, the integrator and breakdown");
  /* protocols: a static study steps through levels */
  loads("study=static;protocol.type=sine;protocol.amplitude=1 V;protocol.frequency=1 Hz",
        "protocol.type: sine is not available with study static");
  loads("protocol.type=charge;protocol.max=50 nC", "protocol.type: charge is not available with "
                                                   "study transient (the default)");
  /* a frequency response drives its own sine: a protocol is not used */
  loads("study=frequency-response;protocol.type=staircase", "protocol.type: not used by study "
                                                            "frequency-response");
  /* inside a sweep: no compare, no checkpoints; the parameter must be used */
  FILE *f = fopen("measured.csv", "w");
  if (f) fputs("voltage_V,axial_strain\n2000,0.041\n", f);
  if (f) fclose(f);
  loads("study=sweep;sweep.parameter=geometry.length;sweep.values=[20 mm];"
        "compare.file=measured.csv", "compare.file: not used by study sweep");
  loads("study=sweep;sweep.parameter=electrodes.series_resistance;sweep.values=[1 ohm]",
        "sweep.parameter: sweeps a key the run does not use");
  loads("study=sweep;sweep.parameter=geometry.length;sweep.values=[20 mm];sweep.hold=load.gravity",
        "sweep.hold: holds a key only while a radius is swept");
  /* a prestretch swept over a file that gives only a mass: the fix, not "not both" (F16) */
  loads("study=sweep;sweep.parameter=load.prestretch;sweep.values=[1.1, 1.2]",
        "cannot be swept here: used only in place of load.hanging_mass (found "
        "load.hanging_mass and no load.prestretch; expected a prestretch instead of the mass: "
        "--unset load.hanging_mass --set load.prestretch=1.2)");
  /* one element of a list: not an "unknown key" (F16) */
  loads("material.viscoelastic[0].shear_modulus=10 kPa",
        "material.viscoelastic[0].shear_modulus: one element of a list cannot be set alone "
        "(found 'material.viscoelastic[0].shear_modulus'; expected the whole list, e.g. --set "
        "'material.viscoelastic=[{shear_modulus: 20 kPa, relaxation_time: 0.5 s}]'");
  loads("material.viscoelastic[0].x=10 kPa",
        "material.viscoelastic[0].x: no such element or field of material.viscoelastic");
  remove("measured.csv");
}

/* Resistive electrodes along the fiber (model/axi_lines.c): lines along z of
 * the axisymmetric model's surfaces, carrying charge in time (the long fiber
 * has no z, the analytic tube no time; an equilibrium carries no current). */
static void test_resistive_electrodes(void) {
  static const char *const keys[] = {"electrodes.core_conductivity=1 S/m",
                                     "electrodes.outer_sheet_resistance=10 kohm"};
  for (int k = 0; k < 2; k++) {
    char sets[CTX_TEXT], key[128];
    const int kl = (int)strcspn(keys[k], "=");
    snprintf(sets, sizeof sets, "model=long-fiber;%s", keys[k]);
    snprintf(key, sizeof key, "%.*s", kl, keys[k]);
    loads(sets, key);
    snprintf(sets, sizeof sets, "model=axisymmetric;study=static;%s", keys[k]);
    snprintf(key, sizeof key, "%.*s: not used by study static", kl, keys[k]);
    loads(sets, key);
    snprintf(sets, sizeof sets, "model=analytic;study=static;%s", keys[k]);
    snprintf(key, sizeof key, "%.*s: not used by model analytic", kl, keys[k]);
    loads(sets, key);
    snprintf(sets, sizeof sets, "model=axisymmetric;study=frequency-response;%s", keys[k]);
    CHECKF(loads(sets, NULL), "%s", sets);
    snprintf(sets, sizeof sets, "model=axisymmetric;electrodes.feed=both;%s", keys[k]);
    CHECKF(loads(sets, NULL), "%s", sets);
  }
  /* a feed end of ideal electrodes would change nothing */
  loads("model=axisymmetric;electrodes.feed=bottom", "electrodes.feed: has no effect on ideal "
                                                     "electrodes");
  CHECKF(loads("model=axisymmetric;electrodes.feed=top", NULL), "the default feed");
}

/* ---- blocks, --unset, did you mean --------------------------------------------------- */

static const char block_base_[] =
    "hfdea: 1\nname: m\ngeometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
    "material:\n  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}\n"
    "  relative_permittivity: 2.8\nload: {hanging_mass: 0.6 g}\n";

/* Load block_base_ + extra with overrides; the messages into *d. */
static hfdea_scenario *load_extra(const char *extra, const hfdea_override *ov, int n,
                                  hfdea_diagnostics **d) {
  char text[4096];
  snprintf(text, sizeof text, "%s%s", block_base_, extra);
  return load(text, ov, n, d);
}

static void expect_only(hfdea_diagnostics *d, const char *want, const char *what) {
  CHECKF(hfdea_diagnostics_count(d) == 1 && strstr(hfdea_diagnostics_message(d, 0), want),
        "%s: expected one error '%s', got %d", what, want, hfdea_diagnostics_count(d));
  if (check_failures_) print_diag(d);
}

static void test_blocks_and_unset(void) {
  hfdea_diagnostics *d = NULL;
  /* sweep: under a transient study -- one error at the block (line 9) */
  hfdea_scenario *s = load_extra("study: transient\nsweep: {parameter: geometry.length, "
                                 "values: [20 mm, 30 mm]}\n", NULL, 0, &d);
  CHECKF(!s, "sweep: under study transient was accepted");
  expect_only(d, "base.yaml:9:1: sweep: this block is not used by study transient (found sweep: "
              "with parameter, values; expected study sweep, or no sweep: block: remove it or "
              "--unset sweep)", "sweep under transient");
  hfdea_diagnostics_free(&d);
  /* ... and --unset sweep removes it */
  const hfdea_override unset_sweep[] = {{"sweep", HFDEA_UNSET}};
  s = load_extra("study: transient\nsweep: {parameter: geometry.length, values: [20 mm]}\n",
                 unset_sweep, 1, &d);
  CHECKF(s && !s->has_sweep, "--unset sweep");
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
  /* frequency_response: under a static study */
  s = load_extra("study: static\nfrequency_response: {dc: 500 V, frequencies: {from: 1 Hz}}\n",
                 NULL, 0, &d);
  CHECKF(!s, "frequency_response: under study static was accepted");
  expect_only(d, "base.yaml:9:1: frequency_response: this block is not used by study static",
              "frequency_response under static");
  hfdea_diagnostics_free(&d);
  /* compare: under a frequency response */
  FILE *f = fopen("m.csv", "w");
  if (f) fputs("voltage_V,axial_strain\n2000,0.041\n", f);
  if (f) fclose(f);
  s = load_extra("study: frequency-response\ncompare: {file: m.csv}\n", NULL, 0, &d);
  expect_only(d, "base.yaml:9:1: compare: this block is not used by study frequency-response",
              "compare under frequency-response");
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
  remove("m.csv");
  /* switch the protocol type without editing the file */
  const char *staircase = "protocol: {type: staircase, step: 500 V, max: 1 kV}\n";
  const hfdea_override to_ramp[] = {{"protocol.type", "ramp"},
                                    {"protocol.step", HFDEA_UNSET},
                                    {"protocol.rate", "100 V/s"}};
  s = load_extra(staircase, to_ramp, 3, &d);
  CHECKF(s && s->protocol.type == HFDEA_PROTOCOL_RAMP && s->protocol.rate == 100.0 &&
            s->protocol.max == 1000.0, "--set protocol.type=ramp --unset protocol.step");
  if (!s) print_diag(d);
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
  /* without the --unset the staircase key is refused, at its line */
  s = load_extra(staircase, to_ramp, 1, &d);
  CHECKF(!s && hfdea_diagnostics_count(d) >= 1 &&
            strstr(hfdea_diagnostics_message(d, 0), "base.yaml:8:"),
        "protocol.step under a ramp");
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
  /* the order of --set and --unset does not matter; --unset of an absent key is no error */
  const hfdea_override order[] = {{"protocol.rate", "100 V/s"}, {"protocol.type", "ramp"},
                                  {"protocol.step", HFDEA_UNSET}, {"mesh", HFDEA_UNSET}};
  s = load_extra(staircase, order, 4, &d);
  CHECKF(s && s->protocol.type == HFDEA_PROTOCOL_RAMP, "--set after --unset, absent --unset");
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
  /* --unset of a whole section the file has, and a typo */
  const hfdea_override whole[] = {{"protocol", HFDEA_UNSET}};
  s = load_extra(staircase, whole, 1, &d);
  CHECKF(s && s->protocol.step == 250.0 && s->protocol.max == 2000.0, "--unset protocol");
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
  const hfdea_override typo[] = {{"protocl.step", HFDEA_UNSET}};
  s = load_extra(staircase, typo, 1, &d);
  expect_only(d, "--unset protocl.step: protocl.step: unknown key; did you mean 'protocol.step'?",
              "--unset typo");
  hfdea_scenario_free(&s);
  hfdea_diagnostics_free(&d);
}

static void test_set_did_you_mean(void) {
  static const struct { const char *key, *hint; } cases[] = {
      {"geometry.inner_radus", "did you mean 'geometry.inner_radius'?"},
      {"inner_radius", "did you mean 'geometry.inner_radius'?"},        /* the section left out */
      {"material.gravity", "did you mean 'load.gravity'?"},             /* the wrong section   */
      {"radial_element", "did you mean 'mesh.radial_elements'?"},       /* and a typo          */
      {"electrode.outer_coverage", "did you mean 'electrodes.outer_coverage'?"},
      {"frequency_respons", "did you mean 'frequency_response'?"},      /* a section           */
      {"frequency_respons.dc", "did you mean 'frequency_response.dc'?"}, /* not protocol.dc   */
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    hfdea_override ov = {cases[i].key, "1"};
    hfdea_diagnostics *d = NULL;
    hfdea_scenario *s = load(bases_[0], &ov, 1, &d);
    char want[256];
    snprintf(want, sizeof want, "--set %s: %s: unknown key; %s", cases[i].key, cases[i].key,
             cases[i].hint);
    CHECKF(!s && hfdea_diagnostics_count(d) == 1 &&
              strstr(hfdea_diagnostics_message(d, 0), want),
          "--set %s: '%s'", cases[i].key, hfdea_diagnostics_message(d, 0));
    hfdea_scenario_free(&s);
    hfdea_diagnostics_free(&d);
  }
}

/* Review 3, F11: keys the model and study use but that act on nothing under
 * the scenario's other choices are refused (they were accepted and ignored),
 * and left out of the resolved scenario; a data file's set: of a fitted key
 * is refused; set: values are resolved to SI like every other value. */
static void test_idle_keys(void) {
  loads("study=static;output.fields=[3 s, 5 s]", "--set output.fields: output.fields: has no "
        "effect here: a static study's levels are voltages, not times (found [3 s, 5 s];");
  loads("study=sweep;sweep.parameter=geometry.length;sweep.values=[20 mm];"
        "sweep.inner_study=static;output.fields=[1 s, end]", "output.fields: has no effect here");
  loads("protocol.type=ramp;protocol.rate=1 kV/s;output.fields=steps", "output.fields: has no "
        "effect here: steps snapshots the end of every dwell, and protocol ramp has none");
  loads("output.plots=false;output.section_scale=10", "output.section_scale: has no effect "
        "here: section.png, which it scales, is not drawn with output.plots false (found 10; "
        "expected output.plots true");
  loads("study=sweep;sweep.parameter=geometry.length;sweep.values=[20 mm];"
        "sweep.inner_study=transient;sweep.pullin_tolerance=1e-6", "sweep.pullin_tolerance: has "
        "no effect here: a transient inner study records the pull-in it meets without locating "
        "it (found 1e-6; expected sweep.inner_study static");
  /* where they act, they are taken */
  CHECKF(loads("study=static;output.fields=steps;output.section_scale=10", NULL) &&
             loads("output.fields=[1 s, end]", NULL) &&
             loads("study=sweep;sweep.parameter=geometry.length;sweep.values=[20 mm];"
                   "sweep.pullin_tolerance=1e-6", NULL),
         "fields, section_scale and pullin_tolerance where they act");
  /* output.plots false: section_scale is not written, so validate's output loads again */
  hfdea_override ov = {"output.plots", "false"};
  hfdea_scenario *s = load(bases_[0], &ov, 1, NULL);
  CHECKF(s && reloads_identically(s), "plots false reloads");
  hfdea_scenario_free(&s);
  static const char *const cal = "study=calibrate;calibrate.parameters=[{key: "
                                 "material.relative_permittivity, min: 1.5, max: 8}];";
  char sets[CTX_TEXT];
  snprintf(sets, sizeof sets, "%scalibrate.data=[{file: table.csv, set: "
           "{material.relative_permittivity: 3}}]", cal);
  loads(sets, "calibrate.data[0].set.material.relative_permittivity: "
        "material.relative_permittivity is fitted (calibrate.parameters[0]), so this value "
        "would be replaced by the fit (found 3;");
  /* set: values in SI: the resolved scenario says 0.001 (kg) for "1 g" */
  hfdea_override cv[3] = {{"study", "calibrate"},
                          {"calibrate.parameters",
                           "[{key: material.relative_permittivity, min: 1.5, max: 8}]"},
                          {"calibrate.data", "[{file: table.csv, set: {load.hanging_mass: \"1 "
                                             "g\", electrodes.outer_coverage: [10 %, 90 %]}}]"}};
  s = load(bases_[0], cv, 3, NULL);
  CHECKF(s && s->inverse.n_data == 1 &&
             !strcmp(s->inverse.data[0].set[0], "load.hanging_mass=0.001") &&
             !strcmp(s->inverse.data[0].set[1], "electrodes.outer_coverage=[0.1, 0.9]"),
         "set: in SI: '%s' '%s'", s ? s->inverse.data[0].set[0] : "", s ? s->inverse.data[0].set[1] : "");
  CHECKF(s && reloads_identically(s), "set: in SI reloads");
  hfdea_scenario_free(&s);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  FILE *t = fopen("table.csv", "w"); /* protocol.file / compare.file examples */
  if (t) {
    fputs("t,V\n0,0\n1,100\n", t);
    fclose(t);
  }
  test_generated_matrix();
  test_off_values();
  test_model_study_pairs();
  test_issue_13_settings();
  test_resistive_electrodes();
  test_blocks_and_unset();
  test_set_did_you_mean();
  test_idle_keys();
  remove("table.csv");
  CHECK_DONE();
}
