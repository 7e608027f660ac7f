/* Writing a resolved scenario: as a YAML scenario file (every key that is
 * meaningful and used by the model and study, SI numbers in the fewest digits
 * that read back to the same double, so that loading it back gives the
 * identical struct), and as a JSON object (summary.json's "scenario", the
 * checkpoint's identity of its scenario) through the one JSON writer of the
 * outputs (output/output.h), so that it is indented like the rest of the
 * file.  Both walk the key table.  Unused keys are left out: the file must
 * load again, and a key that was not used is not part of what was computed. */
#include <stdio.h>
#include <string.h>

#include "core/format.h"
#include "hfdea/status.h"
#include "output/output.h"
#include "scenario/scenario_impl.h"
#include "scenario/sweep_space.h"

enum { INDENT_STEP = 2, SECTION_NAME = 2 * HFDEA_KEY_LEN };

typedef struct emitter {
  FILE *out;
  int json;
} emitter;

void hfdea_yaml_write_string(FILE *out, const char *t) {
  fputc('"', out);
  for (const unsigned char *p = (const unsigned char *)t; *p; p++) {
    if (*p == '"' || *p == '\\')
      fprintf(out, "\\%c", *p);
    else if (*p == '\n')
      fputs("\\n", out);
    else if (*p == '\t')
      fputs("\\t", out);
    else if (*p < 0x20 || *p == 0x7f)
      fprintf(out, "\\x%02x", *p);
    else
      fputc(*p, out);
  }
  fputc('"', out);
}

static void write_string(const emitter *E, const char *t) { hfdea_yaml_write_string(E->out, t); }

/* A plain word (enum value): bare in YAML. */
static void write_word(const emitter *E, const char *w) { fputs(w, E->out); }

static void write_number(const emitter *E, double v) {
  char text[HFDEA_NUMBER_TEXT];
  fputs(hfdea_format_double(v, text, sizeof text), E->out);
}

static void write_numbers(const emitter *E, const double *v, int n) {
  fputc('[', E->out);
  for (int i = 0; i < n; i++) {
    if (i) fputs(", ", E->out);
    write_number(E, v[i]);
  }
  fputc(']', E->out);
}

/* The expect: list, one flow mapping per item. */
static void write_expectations(const emitter *E, const hfdea_scenario *s) {
  FILE *o = E->out;
  fputc('[', o);
  for (int i = 0; i < hfdea_scenario_expect_count(s); i++) {
    const hfdea_expect *e = hfdea_scenario_expect(s, i);
    fputs(i ? ", {" : "{", o);
    fputs("quantity: ", o);
    write_string(E, e->quantity);
    if (e->has_at) {
      const char *unit = !strcmp(e->at_unit_dimension, "voltage") ? " V"
                         : !strcmp(e->at_unit_dimension, "time")  ? " s"
                                                                  : "";
      char text[HFDEA_NUMBER_TEXT];
      fprintf(o, ", at: \"%s%s\"", hfdea_format_double(e->at, text, sizeof text), unit);
    }
    if (e->trend != HFDEA_TREND_NONE) {
      fputs(", trend: ", o);
      write_string(E, e->trend == HFDEA_TREND_INCREASING ? "increasing" : "decreasing");
    } else {
      fputs(", value: ", o);
      write_number(E, e->value);
    }
    if (e->rel_tol >= 0) {
      fputs(", rel_tol: ", o);
      write_number(E, e->rel_tol);
    }
    if (e->abs_tol >= 0) {
      fputs(", abs_tol: ", o);
      write_number(E, e->abs_tol);
    }
    fputc('}', o);
  }
  fputc(']', o);
}

/* The items of a list of pairs (material.viscoelastic, or .dielectric_relaxation
 * for kind KEY_DEBYE) into v, with their member names; returns the count. */
static int pair_items(const hfdea_scenario *s, key_kind kind, double (*v)[2],
                      const char *const **names) {
  static const char *const branch_names[2] = {"shear_modulus", "relaxation_time"};
  static const char *const debye_names[2] = {"delta_permittivity", "relaxation_time"};
  const hfdea_material *m = &s->material;
  *names = kind == KEY_DEBYE ? debye_names : branch_names;
  const int n = kind == KEY_DEBYE ? m->n_debye : m->n_branches;
  for (int i = 0; i < n; i++) {
    v[i][0] = kind == KEY_DEBYE ? m->debye[i].delta_permittivity : m->branch[i].shear_modulus;
    v[i][1] = kind == KEY_DEBYE ? m->debye[i].relaxation_time : m->branch[i].relaxation_time;
  }
  return n;
}

static void write_value(const emitter *E, const hfdea_scenario *s, int k) {
  const key_info *ki = hfdea_key_get(k);
  const char *base = (const char *)s + ki->offset;
  FILE *o = E->out;
  int iv;
  double dv;
  if (hfdea_key_is_list(s, k)) {
    write_numbers(E, hfdea_key_terms((hfdea_scenario *)s, k), s->material.hyperelastic.n_terms);
    return;
  }
  switch (ki->kind) {
    case KEY_TERMS: return; /* a list: above */
    case KEY_NUMBER:
      memcpy(&dv, base, sizeof dv);
      write_number(E, dv);
      return;
    case KEY_INT:
      memcpy(&iv, base, sizeof iv);
      fprintf(o, "%d", iv);
      return;
    case KEY_BOOL:
      memcpy(&iv, base, sizeof iv);
      fputs(iv ? "true" : "false", o);
      return;
    case KEY_ENUM:
      memcpy(&iv, base, sizeof iv);
      write_word(E, ki->names[iv]);
      return;
    case KEY_STRING:
    case KEY_PATH:
    case KEY_KEYNAME: write_string(E, base); return;
    case KEY_COVERAGE:
      fputc('[', o);
      write_number(E, s->electrodes.outer_coverage[0]);
      fputs(", ", o);
      write_number(E, s->electrodes.outer_coverage[1]);
      fputc(']', o);
      return;
    case KEY_FIELDS: {
      const hfdea_output *out = &s->output;
      int n = 0;
      fputc('[', o);
      if (out->fields == HFDEA_FIELDS_STEPS) {
        write_word(E, "steps");
        n++;
      }
      if (out->fields == HFDEA_FIELDS_TIMES)
        for (int i = 0; i < out->n_field_times; i++, n++) {
          if (n) fputs(", ", o);
          write_number(E, out->field_times[i]);
        }
      if (out->fields != HFDEA_FIELDS_NONE && out->fields_end) {
        if (n) fputs(", ", o);
        write_word(E, "end");
      }
      fputc(']', o);
      return;
    }
    case KEY_VALUES:
    case KEY_GRID:
    case KEY_POINTS:
    case KEY_SAMPLE: hfdea_sweep_space_write_yaml(s->sweep.space, o); return;
    case KEY_VOLTAGES: write_numbers(E, s->sweep.report_at, s->sweep.n_report_at); return;
    case KEY_COLUMNS:
      fputc('[', o);
      for (int i = 0; i < s->sweep.n_maps; i++) {
        if (i) fputs(", ", o);
        write_string(E, s->sweep.maps[i]);
      }
      fputc(']', o);
      return;
    case KEY_INVERSE: hfdea_inverse_write_yaml(o, s, k); return;
    case KEY_BRANCHES:
    case KEY_DEBYE: {
      double v[HFDEA_MAX_BRANCHES + HFDEA_MAX_DEBYE_TERMS][2];
      const char *const *names;
      const int n = pair_items(s, ki->kind, v, &names);
      fputc('[', o);
      for (int i = 0; i < n; i++) {
        fprintf(o, "%s%s: ", i ? ", {" : "{", names[0]);
        write_number(E, v[i][0]);
        fprintf(o, ", %s: ", names[1]);
        write_number(E, v[i][1]);
        fputc('}', o);
      }
      fputc(']', o);
      return;
    }
    case KEY_EXPECT: write_expectations(E, s); return;
  }
}

/* 1 if key k gives the sweep's points in the form they were given in (the
 * other forms' keys are not written: each excludes the others). */
static int sweep_form_wanted(const hfdea_scenario *s, const key_info *ki) {
  static const key_kind forms[] = {KEY_VALUES, KEY_GRID, KEY_POINTS, KEY_SAMPLE};
  const hfdea_sweep_space *sp = s->sweep.space;
  if (!strcmp(ki->path, "sweep.parameter")) return sp && sp->form == HFDEA_SWEEP_VALUES;
  for (size_t f = 0; f < sizeof forms / sizeof forms[0]; f++)
    if (ki->kind == forms[f]) return sp && sp->form == (hfdea_sweep_form)f;
  return 1;
}

static int key_wanted(const emitter *E, const hfdea_scenario *s, int k) {
  const key_info *ki = hfdea_key_get(k);
  if (!hfdea_key_active(s, k)) return 0;
  if (!sweep_form_wanted(s, ki)) return 0;
  /* an unused key is left out -- but `output.fields: none`, the one off value
   * that differs from its default, must be written to load back the same */
  const int off_not_default = ki->kind == KEY_FIELDS && hfdea_key_is_off(s, k);
  if (!hfdea_key_used(s, k) && !off_not_default) return 0;
  if (!E->json && (ki->flags & KEYF_NO_YAML)) return 0;
  return 1;
}

/* 1 if section `sec` has anything to write. */
static int section_wanted(const emitter *E, const hfdea_scenario *s, const char *sec) {
  size_t n = strlen(sec);
  for (int k = 0; k < hfdea_key_count(); k++) {
    const char *p = hfdea_key_get(k)->path;
    if (!strncmp(p, sec, n) && p[n] == '.' && key_wanted(E, s, k)) return 1;
  }
  return 0;
}

static void begin_member(const emitter *E, int level, const char *name) {
  fprintf(E->out, "%*s%s:", INDENT_STEP * (level - 1), "", name);
}

static void emit_members(const emitter *E, const hfdea_scenario *s, const char *sec,
                         int level) {
  char parent[SECTION_NAME];
  for (int k = 0; k < hfdea_key_count(); k++) {
    hfdea_key_parent(hfdea_key_get(k)->path, parent, sizeof parent);
    if (strcmp(parent, sec) || !key_wanted(E, s, k)) continue;
    begin_member(E, level, hfdea_key_last_part(hfdea_key_get(k)->path));
    fputc(' ', E->out);
    write_value(E, s, k);
    fputc('\n', E->out);
  }
  for (int i = 1; i < hfdea_section_count(); i++) {
    const char *name = hfdea_section_get(i);
    hfdea_key_parent(name, parent, sizeof parent);
    if (strcmp(parent, sec) || !section_wanted(E, s, name)) continue;
    begin_member(E, level, hfdea_key_last_part(name));
    fputc('\n', E->out);
    emit_members(E, s, name, level + 1);
  }
}

/* ---- JSON ------------------------------------------------------------------ */

static void json_fields(hfdea_json *j, const hfdea_output *out) {
  hfdea_json_array(j);
  if (out->fields == HFDEA_FIELDS_STEPS) hfdea_json_string(j, "steps");
  if (out->fields == HFDEA_FIELDS_TIMES)
    for (int i = 0; i < out->n_field_times; i++) hfdea_json_number(j, out->field_times[i]);
  if (out->fields != HFDEA_FIELDS_NONE && out->fields_end) hfdea_json_string(j, "end");
  hfdea_json_close_array(j);
}

static void json_expect(hfdea_json *j, const hfdea_expect *e) {
  hfdea_json_object(j);
  hfdea_json_key(j, "quantity");
  hfdea_json_string(j, e->quantity);
  if (e->has_at) {
    hfdea_json_key(j, "at");
    hfdea_json_number(j, e->at);
    hfdea_json_key(j, "at_dimension");
    hfdea_json_string(j, e->at_unit_dimension);
  }
  if (e->trend != HFDEA_TREND_NONE) {
    hfdea_json_key(j, "trend");
    hfdea_json_string(j, e->trend == HFDEA_TREND_INCREASING ? "increasing" : "decreasing");
  } else {
    hfdea_json_key(j, "value");
    hfdea_json_number(j, e->value);
  }
  if (e->rel_tol >= 0) {
    hfdea_json_key(j, "rel_tol");
    hfdea_json_number(j, e->rel_tol);
  }
  if (e->abs_tol >= 0) {
    hfdea_json_key(j, "abs_tol");
    hfdea_json_number(j, e->abs_tol);
  }
  hfdea_json_close_object(j);
}

static void json_numbers(hfdea_json *j, const double *v, int n) {
  hfdea_json_array(j);
  for (int i = 0; i < n; i++) hfdea_json_number(j, v[i]);
  hfdea_json_close_array(j);
}

static void json_value(hfdea_json *j, const hfdea_scenario *s, int k) {
  const key_info *ki = hfdea_key_get(k);
  const char *base = (const char *)s + ki->offset;
  int iv;
  double dv;
  if (hfdea_key_is_list(s, k)) {
    json_numbers(j, hfdea_key_terms((hfdea_scenario *)s, k), s->material.hyperelastic.n_terms);
    return;
  }
  switch (ki->kind) {
    case KEY_TERMS: return; /* a list: above */
    case KEY_NUMBER:
      memcpy(&dv, base, sizeof dv);
      hfdea_json_number(j, dv);
      return;
    case KEY_INT:
      memcpy(&iv, base, sizeof iv);
      hfdea_json_integer(j, iv);
      return;
    case KEY_BOOL:
      memcpy(&iv, base, sizeof iv);
      hfdea_json_bool(j, iv);
      return;
    case KEY_ENUM:
      memcpy(&iv, base, sizeof iv);
      hfdea_json_string(j, ki->names[iv]);
      return;
    case KEY_STRING:
    case KEY_PATH:
    case KEY_KEYNAME: hfdea_json_string(j, base); return;
    case KEY_COVERAGE:
      hfdea_json_array(j);
      hfdea_json_number(j, s->electrodes.outer_coverage[0]);
      hfdea_json_number(j, s->electrodes.outer_coverage[1]);
      hfdea_json_close_array(j);
      return;
    case KEY_FIELDS: json_fields(j, &s->output); return;
    case KEY_VALUES:
    case KEY_GRID:
    case KEY_POINTS:
    case KEY_SAMPLE: hfdea_sweep_space_write_json(s->sweep.space, j); return;
    case KEY_VOLTAGES: json_numbers(j, s->sweep.report_at, s->sweep.n_report_at); return;
    case KEY_COLUMNS:
      hfdea_json_array(j);
      for (int i = 0; i < s->sweep.n_maps; i++) hfdea_json_string(j, s->sweep.maps[i]);
      hfdea_json_close_array(j);
      return;
    case KEY_INVERSE: hfdea_inverse_write_json(j, s, k); return;
    case KEY_BRANCHES:
    case KEY_DEBYE: {
      double v[HFDEA_MAX_BRANCHES + HFDEA_MAX_DEBYE_TERMS][2];
      const char *const *names;
      const int n = pair_items(s, ki->kind, v, &names);
      hfdea_json_array(j);
      for (int i = 0; i < n; i++) {
        hfdea_json_object(j);
        hfdea_json_key(j, names[0]);
        hfdea_json_number(j, v[i][0]);
        hfdea_json_key(j, names[1]);
        hfdea_json_number(j, v[i][1]);
        hfdea_json_close_object(j);
      }
      hfdea_json_close_array(j);
      return;
    }
    case KEY_EXPECT:
      hfdea_json_array(j);
      for (int i = 0; i < hfdea_scenario_expect_count(s); i++)
        json_expect(j, hfdea_scenario_expect(s, i));
      hfdea_json_close_array(j);
      return;
  }
}

static void json_members(hfdea_json *j, const emitter *E, const hfdea_scenario *s,
                         const char *sec) {
  char parent[SECTION_NAME];
  if (!sec[0]) {
    hfdea_json_key(j, "source_path");
    hfdea_json_string(j, s->source_path);
  }
  for (int k = 0; k < hfdea_key_count(); k++) {
    hfdea_key_parent(hfdea_key_get(k)->path, parent, sizeof parent);
    if (strcmp(parent, sec) || !key_wanted(E, s, k)) continue;
    hfdea_json_key(j, hfdea_key_last_part(hfdea_key_get(k)->path));
    json_value(j, s, k);
  }
  if (!strcmp(sec, "load")) {
    hfdea_json_key(j, "prestretch_given");
    hfdea_json_bool(j, s->load.prestretch_given);
  }
  for (int i = 1; i < hfdea_section_count(); i++) {
    const char *name = hfdea_section_get(i);
    hfdea_key_parent(name, parent, sizeof parent);
    if (strcmp(parent, sec) || !section_wanted(E, s, name)) continue;
    hfdea_json_key(j, hfdea_key_last_part(name));
    hfdea_json_object(j);
    json_members(j, E, s, name);
    hfdea_json_close_object(j);
  }
}

int hfdea_scenario_json(const hfdea_scenario *s, hfdea_json *j) {
  const emitter E = {j->f, 1};
  hfdea_json_object(j);
  json_members(j, &E, s, "");
  hfdea_json_close_object(j);
  if (ferror(j->f)) HFDEA_ERROR(HFDEA_ERR_IO, "writing the scenario as JSON failed");
  return HFDEA_OK;
}

int hfdea_scenario_write_yaml(const hfdea_scenario *s, FILE *out) {
  emitter E = {out, 0};
  fprintf(out, "# resolved scenario (every default filled in, SI units)\n");
  emit_members(&E, s, "", 1);
  if (ferror(out)) HFDEA_ERROR(HFDEA_ERR_IO, "writing the resolved scenario failed");
  return HFDEA_OK;
}

int hfdea_scenario_write_json(const hfdea_scenario *s, FILE *out, int indent) {
  const emitter E = {out, 1};
  hfdea_json j;
  hfdea_json_begin_at(&j, out, indent);
  json_members(&j, &E, s, "");
  hfdea_json_close_object(&j);
  if (ferror(out)) HFDEA_ERROR(HFDEA_ERR_IO, "writing the scenario as JSON failed");
  return HFDEA_OK;
}
