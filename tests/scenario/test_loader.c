/* The scenario loader: defaults, all errors of a file reported, the YAML round
 * trip, `--set` on every key of the key table, sweeps (set_number) and JSON. */
#define _XOPEN_SOURCE 700

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "scenario/scenario_impl.h"
#include "scenario_same.h"
#include "workdir.h"



static const char *base_mr_ =
    "hfdea: 1\n"
    "name: m\n"
    "geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
    "material:\n"
    "  hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}\n"
    "  relative_permittivity: 2.8\n"
    "load: {hanging_mass: 0.6 g}\n";
static const char *base_nh_ =
    "hfdea: 1\n"
    "name: n\n"
    "geometry: {inner_radius: 142 um, wall_thickness: 93 um, length: 20 mm}\n"
    "material:\n"
    "  hyperelastic: {model: neo-hookean, mu: 100 kPa}\n"
    "  relative_permittivity: 2.8\n"
    "load: {prestretch: 1.2}\n";
static const char *base_yeoh_ =
    "hfdea: 1\n"
    "name: y\n"
    "geometry: {outer_radius: 235 um, wall_thickness: 93 um, length: 20 mm}\n"
    "material:\n"
    "  hyperelastic: {model: yeoh, C10: 60 kPa}\n"
    "  relative_permittivity: 2.8\n"
    "load: {hanging_mass: 0.6 g}\n";

/* Load text with overrides; returns the scenario or NULL (prints diagnostics if verbose). */
static hfdea_scenario *load(const char *text, const hfdea_override *ov, int n, int verbose,
                            hfdea_diagnostics **diag_out) {
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  hfdea_scenario *s = NULL;
  int rc = hfdea_scenario_load_string(text, strlen(text), "base.yaml", ov, n, &s, d);
  if (rc != HFDEA_OK && verbose) hfdea_diagnostics_print(d, stdout);
  hfdea_error_clear();
  if (diag_out)
    *diag_out = d;
  else
    hfdea_diagnostics_free(&d);
  return s;
}

/* Write s as YAML into a new string. */
static char *to_yaml(const hfdea_scenario *s) {
  FILE *f = tmpfile();
  hfdea_scenario_write_yaml(s, f);
  long n = ftell(f);
  rewind(f);
  char *buf = calloc((size_t)n + 1, 1);
  if (fread(buf, 1, (size_t)n, f) != (size_t)n) buf[0] = '\0';
  fclose(f);
  return buf;
}

static char *to_json(const hfdea_scenario *s) {
  FILE *f = tmpfile();
  hfdea_scenario_write_json(s, f, 2);
  long n = ftell(f);
  rewind(f);
  char *buf = calloc((size_t)n + 1, 1);
  if (fread(buf, 1, (size_t)n, f) != (size_t)n) buf[0] = '\0';
  fclose(f);
  return buf;
}

static void round_trip(const hfdea_scenario *s, const char *what) {
  char *y = to_yaml(s);
  hfdea_scenario *t = load(y, NULL, 0, 1, NULL);
  CHECKF(t != NULL, "%s: the written YAML does not load:\n%s", what, y);
  if (t) {
    CHECKF(scenario_same(s, t), "%s: round trip changed the scenario:\n%s", what, y);
    char *y2 = to_yaml(t);
    CHECKF(!strcmp(y, y2), "%s: second write differs", what);
    free(y2);
  }
  hfdea_scenario_free(&t);
  free(y);
}

static void test_defaults(void) {
  hfdea_scenario *s = load(base_mr_, NULL, 0, 1, NULL);
  CHECKF(s != NULL, "minimal scenario does not load");
  if (!s) return;
  CHECKF(s->geometry.wall_thickness == s->geometry.outer_radius - s->geometry.inner_radius,
        "wall thickness");
  CHECKF(s->material.bulk_modulus == 1000.0 * 2.0 * (64.5e3 + 17.3e3), "bulk default %g",
        s->material.bulk_modulus);
  CHECKF(s->material.density == 1000.0, "density");
  CHECKF(s->core.type == HFDEA_CORE_OPEN && s->ends.top == HFDEA_END_SLIDING &&
            s->ends.bottom == HFDEA_END_SLIDING, "core/ends");
  CHECKF(s->electrodes.outer_coverage[0] == 0 && s->electrodes.outer_coverage[1] == 1, "coverage");
  CHECKF(s->load.gravity == 9.81 && s->load.hanging_mass == 0.6e-3 && !s->load.prestretch_given,
        "load");
  CHECKF(s->protocol.type == HFDEA_PROTOCOL_STAIRCASE && s->protocol.start == 0 &&
            s->protocol.step == 250 && s->protocol.max == 2000 && s->protocol.dwell == 5 &&
            s->protocol.rise_time == 1e-3 && !s->protocol.down, "protocol");
  CHECKF(s->study == HFDEA_STUDY_TRANSIENT && s->model == HFDEA_MODEL_AXISYMMETRIC, "study");
  CHECKF(s->mesh.radial_elements == 4 && s->mesh.axial_elements == 80 && s->mesh.order == 2 &&
            s->mesh.axial_grading == 1, "mesh");
  CHECKF(s->solver.rtol == 1e-6 && s->solver.atol == 1e-10 && s->solver.max_step == 0, "solver");
  /* history_interval: the 5 s dwell / 2500 (scenario/history_interval.h) */
  CHECKF(!strcmp(s->output.directory, "out/m") && s->output.history_interval == 2e-3 &&
            s->output.fields == HFDEA_FIELDS_END && s->output.plots == 1 &&
            s->output.checkpoint_interval == 0, "output");
  CHECKF(s->frequency_response.method == HFDEA_FR_SMALL_SIGNAL &&
            s->frequency_response.dc == 1000 && s->frequency_response.amplitude == 50 &&
            s->frequency_response.f_from == 0.5 && s->frequency_response.f_to == 200 &&
            s->frequency_response.points == 40 &&
            s->frequency_response.spacing == HFDEA_SPACING_LOG &&
            s->frequency_response.cycles == 20, "frequency response");
  CHECKF(!s->has_sweep && !s->has_compare && hfdea_scenario_expect_count(s) == 0 && s->material.n_branches == 0,
        "optional parts");
  /* constants of other models stay 0 */
  CHECKF(s->material.hyperelastic.mu == 0 && s->material.hyperelastic.Jm == 0, "unused constants");
  hfdea_scenario_free(&s);
  CHECKF(s == NULL, "free sets NULL");

  hfdea_scenario *y = load(base_yeoh_, NULL, 0, 1, NULL);
  CHECKF(y && y->geometry.inner_radius == 235e-6 - 93e-6, "inner from outer - wall");
  hfdea_scenario_free(&y);
}

static void test_all_errors(void) {
  const char *text =
      "hfdea: 1\n"
      "name: m\n"
      "geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 kg}\n"
      "material:\n"
      "  hyperelastic: {model: mooney-rivlin, C10: -64.5 kPa, C01: 17.3 kPa}\n"
      "  relative_permittivity: 2.8\n"
      "  densty: 1000\n"
      "load: {hanging_mass: 0.6 g}\n"
      "protocol: {step: 300 V}\n"
      "mesh: {radial_elements: 0}\n";
  static const char *const want[] = {
      "base.yaml:3:64: geometry.length: wrong unit (found 'kg', a mass; expected a length",
      "base.yaml:5:45: material.hyperelastic.C10: must be positive (found -64.5 kPa",
      "base.yaml:7:3: material.densty: unknown key; did you mean 'density'?",
      "base.yaml:9:18: protocol.step: max is not reached in whole steps",
      "base.yaml:10:25: mesh.radial_elements: too small (found 0",
  };
  enum { N_WANT = (int)(sizeof want / sizeof want[0]) };
  hfdea_diagnostics *d = NULL;
  hfdea_scenario *s = load(text, NULL, 0, 0, &d);
  CHECKF(s == NULL, "a scenario with errors loaded");
  CHECKF(hfdea_diagnostics_count(d) == N_WANT, "expected %d errors, got %d", N_WANT,
        hfdea_diagnostics_count(d));
  for (int i = 0; i < N_WANT; i++) {
    int found = 0;
    for (int j = 0; j < hfdea_diagnostics_count(d); j++)
      if (strstr(hfdea_diagnostics_message(d, j), want[i])) found = 1;
    CHECKF(found, "missing error: %s", want[i]);
  }
  if (check_failures_) hfdea_diagnostics_print(d, stdout);
  hfdea_diagnostics_free(&d);
  CHECKF(d == NULL, "diagnostics_free sets NULL");
}

static void test_round_trip(void) {
  static const char *const files[] = {"scenarios/fiber1-staircase.yaml",
                                      "scenarios/fiber2-staircase.yaml"};
  for (int i = 0; i < 2; i++) {
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", HFDEA_SOURCE_DIR, files[i]);
    hfdea_scenario *s = NULL;
    hfdea_diagnostics *d = hfdea_diagnostics_create();
    int rc = hfdea_scenario_load(path, NULL, 0, &s, d);
    CHECKF(rc == HFDEA_OK, "%s does not load", files[i]);
    if (rc) hfdea_diagnostics_print(d, stdout);
    hfdea_diagnostics_free(&d);
    if (s) {
      CHECKF(!strcmp(s->source_path, path), "source_path");
      CHECKF(s->geometry.outer_radius == (i ? 303e-6 : 235e-6), "Table 1 outer radius");
      CHECKF(s->geometry.inner_radius == (i ? 222e-6 : 142e-6), "Table 1 inner radius");
      CHECKF(s->material.hyperelastic.C10 == 64.5e3 && s->material.hyperelastic.C01 == 17.3e3,
            "Table 2");
      CHECKF(s->load.hanging_mass == 0.6e-3 && s->protocol.step == 250 &&
                s->protocol.max == 2000, "load/protocol");
      round_trip(s, files[i]);
    }
    hfdea_scenario_free(&s);
  }
  /* variations that exercise every kind of key */
  static const char *const variations[] = {
      "core: {type: sealed, liquid_density: 1520 kg/m^3, liquid_bulk_modulus: 2 GPa}\n"
      "ends: {top: clamped, bottom: sliding}\n"
      "electrodes: {outer_coverage: [0.1, 0.9], series_resistance: 10 Mohm, "
      "leakage_conductivity: 1e-12 S/m}\n"
      "output: {fields: [0.5 s, 1.25 s, end], plots: false, checkpoint_interval: 1 s}\n"
      "description: 'quotes \" and \\ and tabs\t and ünïcode'\n",
      "study: frequency-response\nmodel: long-fiber\n"
      "frequency_response: {method: both, dc: 1.5 kV, amplitude: 20 V, cycles: 9,\n"
      "  frequencies: {from: 0.1 Hz, to: 1 kHz, points: 12, spacing: linear}}\n",
      "protocol: {type: sine, dc: 500 V, amplitude: 100 V, frequency: 3 Hz, cycles: 7}\n"
      "model: long-fiber\noutput: {fields: none}\n",
      "study: sweep\n"
      "sweep: {parameter: geometry.inner_radius, values: [50 um, 100 um, 150 um],\n"
      "  hold: geometry.wall_thickness, inner_study: static}\n"
      "expect:\n"
      "  - {quantity: steady.axial_strain, at: 2 kV, value: 0.015, rel_tol: 0.02}\n"
      "  - {quantity: history.length_m, at: 5 s, value: 21 mm, abs_tol: 1e-6}\n"
      "  - {quantity: summary.prestretch, value: 1.1}\n",
      "protocol: {type: charge, max: 50 nC, points: 30}\nstudy: static\n"
      "material:\n  hyperelastic: {model: gent, mu: 100 kPa, Jm: 80}\n"
      "  relative_permittivity: 3.3\n"
      "  breakdown_field: 80 V/um\n",
      "material:\n  hyperelastic: {model: gent, mu: 100 kPa, Jm: 80}\n"
      "  relative_permittivity: 3.3\n"
      "  viscoelastic: [{shear_modulus: 20 kPa, relaxation_time: 0.5 s},\n"
      "                 {shear_modulus: 5 kPa, relaxation_time: 20 s}]\n",
      "protocol: {type: ramp, start: 100 V, rate: 50 V/s, max: 3 kV}\n"
      "output: {fields: [1 s, end]}\nload: {hanging_mass: 1 g, fixed_length: true}\n",
      "protocol: {step: 125 V, max: 1.5 kV, down: true, rise_time: 0 s}\noutput: {fields: none}\n",
      "material:\n  hyperelastic: {model: arruda-boyce, mu: 120 kPa, locking_stretch: 2.3}\n"
      "  relative_permittivity: 3\n",
      "material:\n  hyperelastic: {model: ogden, mu: [60.5 kPa, 0.123456789 kPa, 3 kPa],\n"
      "    alpha: [1.3, 5.0, -2.0]}\n  relative_permittivity: 3\n",
      "material:\n  hyperelastic: {model: ogden, mu: 100 kPa, alpha: 2}\n"
      "  relative_permittivity: 3\n",
  };
  for (size_t i = 0; i < sizeof variations / sizeof variations[0]; i++) {
    /* the variation's sections replace the base's (later keys are in new sections) */
    char text[8192];
    const char *base = strstr(variations[i], "material:") ? base_nh_ : base_mr_;
    if (strstr(variations[i], "material:")) {
      /* base without its material section */
      snprintf(text, sizeof text,
               "hfdea: 1\nname: v\ngeometry: {inner_radius: 142 um, outer_radius: 235 um, "
               "length: 20 mm}\nload: {prestretch: 1.2}\n%s", variations[i]);
    } else if (strstr(variations[i], "load:")) {
      snprintf(text, sizeof text,
               "hfdea: 1\nname: v\ngeometry: {inner_radius: 142 um, outer_radius: 235 um, "
               "length: 20 mm}\nmaterial: {hyperelastic: {model: neo-hookean, mu: 1e5}, "
               "relative_permittivity: 3}\n%s", variations[i]);
    } else {
      snprintf(text, sizeof text, "%s%s", base, variations[i]);
    }
    hfdea_scenario *s = load(text, NULL, 0, 1, NULL);
    CHECKF(s != NULL, "variation %zu does not load:\n%s", i, text);
    if (s) {
      char what[64];
      snprintf(what, sizeof what, "variation %zu", i);
      round_trip(s, what);
    }
    hfdea_scenario_free(&s);
  }
}

/* Split "a=b;c=d" into overrides (strings point into buf). */
static int split_context(char *buf, hfdea_override *ov, int max) {
  int n = 0;
  for (char *p = buf; p && *p && n < max;) {
    char *semi = strchr(p, ';');
    if (semi) *semi = '\0';
    char *eq = strchr(p, '=');
    if (eq) {
      *eq = '\0';
      ov[n].key = p;
      ov[n].value = eq + 1;
      n++;
    }
    p = semi ? semi + 1 : NULL;
  }
  return n;
}

static void test_set_every_key(void) {
  const char *b[3] = {base_mr_, base_nh_, base_yeoh_};
  FILE *t = fopen("table.csv", "w"); /* protocol.file / compare.file examples */
  if (t) {
    fputs("t,V\n0,0\n1,100\n", t);
    fclose(t);
  }
  int covered = 0;
  for (int k = 0; k < hfdea_key_count(); k++) {
    const key_info *ki = hfdea_key_get(k);
    int ok = 0;
    for (int bi = 0; bi < 3 && !ok; bi++) {
      enum { MAX_OV = 8 };
      hfdea_override ov[MAX_OV];
      char ctx[512];
      snprintf(ctx, sizeof ctx, "%s", ki->context);
      int n = split_context(ctx, ov, MAX_OV - 1);
      hfdea_scenario *before = load(b[bi], ov, n, 0, NULL);
      ov[n].key = ki->path;
      ov[n].value = ki->example;
      hfdea_scenario *after = load(b[bi], ov, n + 1, 0, NULL);
      if (after) {
        int single = ki->kind == KEY_INT && ki->lo == ki->hi;
        /* before may fail when the context alone is incomplete (e.g. sweep values) */
        if (!before || single || !scenario_same(before, after)) ok = 1;
      }
      hfdea_scenario_free(&before);
      hfdea_scenario_free(&after);
    }
    CHECKF(ok, "--set %s=%s (context '%s') did not load and change the scenario on any base",
          ki->path, ki->example, ki->context);
    if (!ok)
      for (int bi = 0; bi < 3; bi++) {
        hfdea_override ov[8];
        char ctx[512];
        snprintf(ctx, sizeof ctx, "%s", ki->context);
        int n = split_context(ctx, ov, 7);
        ov[n].key = ki->path;
        ov[n].value = ki->example;
        hfdea_scenario *s = load(b[bi], ov, n + 1, 1, NULL);
        hfdea_scenario_free(&s);
      }
    covered++;
  }
  CHECKF(covered == hfdea_key_count(), "keys covered");
  remove("table.csv");

  /* a bad key: did you mean */
  hfdea_override bad_key = {"geometry.inner_radus", "150 um"};
  hfdea_diagnostics *d = NULL;
  hfdea_scenario *s = load(base_mr_, &bad_key, 1, 0, &d);
  CHECKF(!s && hfdea_diagnostics_count(d) == 1 &&
            strstr(hfdea_diagnostics_message(d, 0), "--set geometry.inner_radus:") &&
            strstr(hfdea_diagnostics_message(d, 0), "did you mean 'geometry.inner_radius'"),
        "bad --set key: '%s'", hfdea_diagnostics_message(d, 0));
  hfdea_diagnostics_free(&d);
  /* a bad value: names --set KEY, not a file location */
  hfdea_override bad_val = {"geometry.inner_radius", "150 kg"};
  s = load(base_mr_, &bad_val, 1, 0, &d);
  CHECKF(!s && hfdea_diagnostics_count(d) == 1 &&
            !strncmp(hfdea_diagnostics_message(d, 0),
                     "--set geometry.inner_radius: geometry.inner_radius: wrong unit", 62),
        "bad --set value: '%s'", hfdea_diagnostics_message(d, 0));
  hfdea_diagnostics_free(&d);
  /* a cross-field error caused by --set names the --set */
  hfdea_override big = {"geometry.inner_radius", "300 um"};
  s = load(base_mr_, &big, 1, 0, &d);
  CHECKF(!s && hfdea_diagnostics_count(d) == 1 &&
            strstr(hfdea_diagnostics_message(d, 0),
                   "--set geometry.inner_radius: geometry.inner_radius: must be smaller than "
                   "outer_radius (300 um >= 235 um)"),
        "cross-field --set: '%s'", hfdea_diagnostics_message(d, 0));
  hfdea_diagnostics_free(&d);
  /* a section is not settable; YAML syntax errors in the value are reported */
  hfdea_override sec = {"geometry", "{length: 1}"}, syn = {"electrodes.outer_coverage", "[0.1,"};
  s = load(base_mr_, &sec, 1, 0, &d);
  CHECKF(!s && strstr(hfdea_diagnostics_message(d, 0), "--set geometry: geometry: a section"),
        "section --set: '%s'", hfdea_diagnostics_message(d, 0));
  hfdea_diagnostics_free(&d);
  s = load(base_mr_, &syn, 1, 0, &d);
  CHECKF(!s && strstr(hfdea_diagnostics_message(d, 0), "--set electrodes.outer_coverage: yaml:"),
        "syntax --set: '%s'", hfdea_diagnostics_message(d, 0));
  hfdea_diagnostics_free(&d);
  /* --set prestretch on a file with a hanging mass is refused like a file
   * giving both (it used to drop the mass silently), naming the --unset;
   * with that --unset it replaces the mass */
  hfdea_override pre[] = {{"load.prestretch", "1.2"}, {"load.hanging_mass", HFDEA_UNSET}};
  s = load(base_mr_, pre, 1, 0, &d);
  CHECKF(!s && hfdea_diagnostics_count(d) == 1 &&
             strstr(hfdea_diagnostics_message(d, 0), "--set load.prestretch: load.prestretch: "
                    "replaces load.hanging_mass, which the file gives") &&
             strstr(hfdea_diagnostics_message(d, 0), "--unset load.hanging_mass"),
         "--set load.prestretch over the file's mass: '%s'",
         hfdea_diagnostics_count(d) ? hfdea_diagnostics_message(d, 0) : "(accepted)");
  hfdea_diagnostics_free(&d);
  hfdea_scenario_free(&s);
  s = load(base_mr_, pre, 2, 1, NULL);
  CHECKF(s && s->load.prestretch_given && s->load.prestretch == 1.2 && s->load.hanging_mass == 0,
        "--unset load.hanging_mass --set load.prestretch");
  hfdea_scenario_free(&s);
  /* the same for the third of the geometry: the message names the --unset */
  hfdea_override wall = {"geometry.wall_thickness", "90 um"};
  s = load(base_mr_, &wall, 1, 0, &d);
  CHECKF(!s && strstr(hfdea_diagnostics_message(d, 0), "--set geometry.wall_thickness: "
                      "geometry.wall_thickness: disagrees with the file's") &&
             strstr(hfdea_diagnostics_message(d, 0), "--unset geometry.inner_radius or --unset "
                    "geometry.outer_radius"),
         "--set of a third radius: '%s'", s ? "(accepted)" : hfdea_diagnostics_message(d, 0));
  hfdea_diagnostics_free(&d);
  hfdea_scenario_free(&s);
}

static void test_set_number(void) {
  hfdea_scenario *s = load(base_mr_, NULL, 0, 1, NULL);
  if (!s) return;
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  double wall = s->geometry.wall_thickness;
  CHECKF(hfdea_scenario_set_number(s, "geometry.inner_radius", 300e-6, "geometry.wall_thickness",
                                  d) == HFDEA_OK, "sweep inner, hold wall");
  CHECKF(s->geometry.inner_radius == 300e-6 && s->geometry.outer_radius == 300e-6 + wall &&
            s->geometry.wall_thickness == s->geometry.outer_radius - s->geometry.inner_radius,
        "hold wall: %g %g", s->geometry.inner_radius, s->geometry.outer_radius);
  double outer = s->geometry.outer_radius;
  CHECKF(hfdea_scenario_set_number(s, "geometry.inner_radius", 200e-6, NULL, d) == HFDEA_OK &&
            s->geometry.outer_radius == outer, "default hold keeps the outer radius");
  hfdea_scenario before;
  memcpy(&before, s, sizeof before);
  int rc = hfdea_scenario_set_number(s, "geometry.inner_radius", 1.0, NULL, d);
  CHECKF(rc == HFDEA_ERR_INPUT && memcmp(&before, s, sizeof before) == 0,
        "an invalid value is refused and leaves the scenario unchanged");
  CHECKF(hfdea_diagnostics_count(d) >= 1 &&
            strstr(hfdea_diagnostics_message(d, 0), "geometry.inner_radius"), "message");
  CHECKF(hfdea_scenario_set_number(s, "protocol.max", 1500, NULL, d) == HFDEA_OK &&
            s->protocol.max == 1500, "protocol.max");
  CHECKF(hfdea_scenario_set_number(s, "protocol.max", 1600, NULL, d) == HFDEA_ERR_INPUT,
        "unreachable staircase");
  CHECKF(hfdea_scenario_set_number(s, "mesh.axial_elements", 20.5, NULL, d) == HFDEA_ERR_INPUT,
        "integer key with a fraction");
  CHECKF(hfdea_scenario_set_number(s, "mesh.axial_elements", 20, NULL, d) == HFDEA_OK &&
            s->mesh.axial_elements == 20, "integer key");
  CHECKF(hfdea_scenario_set_number(s, "material.hyperelastic.mu", 1e5, NULL, d) ==
            HFDEA_ERR_INPUT, "constant of another model");
  CHECKF(hfdea_scenario_set_number(s, "name", 1, NULL, d) == HFDEA_ERR_INPUT, "not numeric");
  CHECKF(hfdea_scenario_set_number(s, "load.prestretch", 1.2, NULL, d) == HFDEA_OK &&
            s->load.prestretch_given && s->load.hanging_mass == 0, "prestretch");
  CHECKF(hfdea_scenario_set_number(s, "solver.rtol", NAN, NULL, d) == HFDEA_ERR_INPUT, "NaN");
  CHECKF(hfdea_scenario_key_is_numeric("geometry.inner_radius") &&
            hfdea_scenario_key_is_numeric("mesh.radial_elements") &&
            !hfdea_scenario_key_is_numeric("name") && !hfdea_scenario_key_is_numeric("geometry") &&
            !hfdea_scenario_key_is_numeric("nope") && !hfdea_scenario_key_is_numeric(NULL),
        "key_is_numeric");
  hfdea_error_clear();
  hfdea_diagnostics_free(&d);
  hfdea_scenario_free(&s);
}

/* Ogden's list keys: the stored terms, the bulk default from Σ mu_p, and no
 * single-number --set/sweep of them. */
static void test_ogden_keys(void) {
  const char *text =
      "hfdea: 1\nname: o\ngeometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
      "material: {hyperelastic: {model: ogden, mu: [90 kPa, 1 kPa, 9 kPa], alpha: [1.3, 5, -2]},"
      " relative_permittivity: 2.8}\nload: {hanging_mass: 0.6 g}\n";
  hfdea_scenario *s = load(text, NULL, 0, 1, NULL);
  CHECKF(s != NULL, "ogden scenario");
  if (!s) return;
  const hfdea_hyperelastic *h = &s->material.hyperelastic;
  CHECKF(h->model == HFDEA_HYPER_OGDEN && h->n_terms == 3 && h->mu_p[1] == 1e3 &&
            h->alpha_p[2] == -2.0 && h->mu == 0.0, "ogden terms");
  CHECKF(s->material.bulk_modulus == 1000.0 * 100e3, "bulk default 1000 sum mu_p: %g",
        s->material.bulk_modulus);
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  CHECKF(hfdea_scenario_set_number(s, "material.hyperelastic.mu", 1e5, NULL, d) ==
            HFDEA_ERR_INPUT && strstr(hfdea_diagnostics_message(d, 0), "a list of one modulus"),
        "one number for ogden's mu list");
  CHECKF(!hfdea_scenario_key_is_numeric("material.hyperelastic.alpha"), "alpha is a list");
  CHECKF(hfdea_scenario_key_is_numeric("material.hyperelastic.locking_stretch"), "lock numeric");
  hfdea_error_clear();
  hfdea_diagnostics_free(&d);
  hfdea_scenario_free(&s);
  /* --set gives the list form in YAML */
  hfdea_override ov[2] = {{"material.hyperelastic.mu", "[50 kPa, 50 kPa]"},
                          {"material.hyperelastic.alpha", "[2, -2]"}};
  s = load(text, ov, 2, 1, NULL);
  CHECKF(s && s->material.hyperelastic.n_terms == 2 && s->material.hyperelastic.alpha_p[1] == -2,
        "--set of the lists");
  hfdea_scenario_free(&s);
}

static void test_json(void) {
  const char *text =
      "hfdea: 1\nname: j\ndescription: \"say \\\"hi\\\"\\n\\\\ \\t\"\n"
      "geometry: {inner_radius: 142 um, outer_radius: 235 um, length: 20 mm}\n"
      "material: {hyperelastic: {model: mooney-rivlin, C10: 64.5 kPa, C01: 17.3 kPa}, "
      "relative_permittivity: 2.8}\nload: {hanging_mass: 0.6 g}\n";
  hfdea_scenario *s = load(text, NULL, 0, 1, NULL);
  CHECKF(s != NULL, "json scenario");
  if (!s) return;
  char *j = to_json(s);
  int depth = 0, min_depth = 0, in_str = 0, braces = 0;
  for (const char *p = j; *p; p++) {
    if (in_str) {
      if (*p == '\\') p++;
      else if (*p == '"') in_str = 0;
      else CHECKF((unsigned char)*p >= 0x20, "raw control character in a JSON string");
      continue;
    }
    if (*p == '"') in_str = 1;
    if (*p == '{' || *p == '[') depth++, braces++;
    if (*p == '}' || *p == ']') depth--;
    if (depth < min_depth) min_depth = depth;
  }
  CHECKF(depth == 0 && min_depth == 0 && !in_str && braces > 5, "JSON structure");
  CHECKF(j[0] == '{' && j[strlen(j) - 1] == '}', "one object");
  CHECKF(strstr(j, "\"inner_radius\": 0.000142,") != NULL, "shortest round-trip numbers");
  CHECKF(strstr(j, "\"wall_thickness\": ") != NULL, "derived wall thickness in JSON");
  CHECKF(strstr(j, "\"description\": \"say \\\"hi\\\"\\n\\\\ \\t\"") != NULL, "escaped string: %s", j);
  CHECKF(strstr(j, "\"model\": \"mooney-rivlin\"") != NULL, "enum as string");
  CHECKF(strstr(j, ",\n  }") == NULL && strstr(j, ",}") == NULL, "no trailing commas");
  CHECKF(strstr(j, "nan") == NULL && strstr(j, "inf") == NULL, "no non-finite numbers");
  free(j);
  hfdea_scenario_free(&s);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  test_defaults();
  test_all_errors();
  test_round_trip();
  test_set_every_key();
  test_set_number();
  test_ogden_keys();
  test_json();
  CHECK_DONE();
}
