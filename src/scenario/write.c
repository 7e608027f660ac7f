/* Writing a resolved scenario: as a YAML scenario file (every meaningful key,
 * SI numbers with %.17g, so that loading it back gives the identical struct),
 * and as a JSON object (summary.json's "scenario"). Both walk the key table. */
#include <stdio.h>
#include <string.h>

#include "hfdea/status.h"
#include "scenario/scenario_impl.h"

enum { INDENT_STEP = 2, SECTION_NAME = 2 * HFDEA_KEY_LEN };

typedef struct emitter {
  FILE *out;
  int json;
  int base;  /* JSON: spaces before the closing brace of the outer object */
} emitter;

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

static void write_string(const emitter *E, const char *t) {
  fputc('"', E->out);
  for (const unsigned char *p = (const unsigned char *)t; *p; p++) {
    if (*p == '"' || *p == '\\')
      fprintf(E->out, "\\%c", *p);
    else if (*p == '\n')
      fputs("\\n", E->out);
    else if (*p == '\t')
      fputs("\\t", E->out);
    else if (*p < 0x20 || *p == 0x7f)
      fprintf(E->out, E->json ? "\\u%04x" : "\\x%02x", *p);
    else
      fputc(*p, E->out);
  }
  fputc('"', E->out);
}

/* A plain word (enum value): bare in YAML, a string in JSON. */
static void write_word(const emitter *E, const char *w) {
  if (E->json)
    write_string(E, w);
  else
    fputs(w, E->out);
}

static void write_number(const emitter *E, double v) { fprintf(E->out, "%.17g", v); }

static void write_value(const emitter *E, const hfdea_scenario *s, int k) {
  const key_info *ki = hfdea_key_get(k);
  const char *base = (const char *)s + ki->offset;
  FILE *o = E->out;
  int iv;
  double dv;
  switch (ki->kind) {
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
      fputc('[', o);
      for (int i = 0; i < s->sweep.n_values; i++) {
        if (i) fputs(", ", o);
        write_number(E, s->sweep.values[i]);
      }
      fputc(']', o);
      return;
    case KEY_BRANCHES:
      fputc('[', o);
      for (int i = 0; i < s->material.n_branches; i++) {
        fputs(i ? ", {" : "{", o);
        fputs(E->json ? "\"shear_modulus\": " : "shear_modulus: ", o);
        write_number(E, s->material.branch[i].shear_modulus);
        fputs(E->json ? ", \"relaxation_time\": " : ", relaxation_time: ", o);
        write_number(E, s->material.branch[i].relaxation_time);
        fputc('}', o);
      }
      fputc(']', o);
      return;
    case KEY_EXPECT:
      fputc('[', o);
      for (int i = 0; i < s->n_expect; i++) {
        const hfdea_expect *e = &s->expect[i];
        fputs(i ? ", {" : "{", o);
        fputs(E->json ? "\"quantity\": " : "quantity: ", o);
        write_string(E, e->quantity);
        if (e->has_at) {
          const char *unit = !strcmp(e->at_unit_dimension, "voltage") ? " V"
                             : !strcmp(e->at_unit_dimension, "time")  ? " s"
                                                                      : "";
          fputs(E->json ? ", \"at\": " : ", at: ", o);
          if (E->json) {
            write_number(E, e->at);
          } else {
            fputc('"', o);
            fprintf(o, "%.17g%s", e->at, unit);
            fputc('"', o);
          }
          if (E->json) {
            fputs(", \"at_dimension\": ", o);
            write_string(E, e->at_unit_dimension);
          }
        }
        if (e->trend != HFDEA_TREND_NONE) {
          fputs(E->json ? ", \"trend\": " : ", trend: ", o);
          write_string(E, e->trend == HFDEA_TREND_INCREASING ? "increasing" : "decreasing");
        } else {
          fputs(E->json ? ", \"value\": " : ", value: ", o);
          write_number(E, e->value);
        }
        if (e->rel_tol >= 0) {
          fputs(E->json ? ", \"rel_tol\": " : ", rel_tol: ", o);
          write_number(E, e->rel_tol);
        }
        if (e->abs_tol >= 0) {
          fputs(E->json ? ", \"abs_tol\": " : ", abs_tol: ", o);
          write_number(E, e->abs_tol);
        }
        fputc('}', o);
      }
      fputc(']', o);
      return;
  }
}

static int key_wanted(const emitter *E, const hfdea_scenario *s, int k) {
  const key_info *ki = hfdea_key_get(k);
  if (!hfdea_key_active(s, k)) return 0;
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

static void begin_member(const emitter *E, int level, const char *name, int *first) {
  if (E->json) {
    fputs(*first ? "\n" : ",\n", E->out);
    fprintf(E->out, "%*s\"%s\": ", E->base + INDENT_STEP * level, "", name);
  } else {
    fprintf(E->out, "%*s%s:", INDENT_STEP * (level - 1), "", name);
  }
  *first = 0;
}

static void emit_members(const emitter *E, const hfdea_scenario *s, const char *sec,
                         int level) {
  char parent[SECTION_NAME];
  int first = 1;
  if (E->json && !sec[0]) {
    begin_member(E, level, "source_path", &first);
    write_string(E, s->source_path);
  }
  for (int k = 0; k < hfdea_key_count(); k++) {
    parent_of(hfdea_key_get(k)->path, parent, sizeof parent);
    if (strcmp(parent, sec) || !key_wanted(E, s, k)) continue;
    begin_member(E, level, last_part(hfdea_key_get(k)->path), &first);
    if (!E->json) fputc(' ', E->out);
    write_value(E, s, k);
    if (!E->json) fputc('\n', E->out);
  }
  if (E->json && !strcmp(sec, "load")) {
    begin_member(E, level, "prestretch_given", &first);
    fputs(s->load.prestretch_given ? "true" : "false", E->out);
  }
  for (int i = 1; i < hfdea_section_count(); i++) {
    const char *name = hfdea_section_get(i);
    parent_of(name, parent, sizeof parent);
    if (strcmp(parent, sec) || !section_wanted(E, s, name)) continue;
    begin_member(E, level, last_part(name), &first);
    if (E->json) {
      fputc('{', E->out);
      emit_members(E, s, name, level + 1);
      fprintf(E->out, "\n%*s}", E->base + INDENT_STEP * level, "");
    } else {
      fputc('\n', E->out);
      emit_members(E, s, name, level + 1);
    }
  }
}

int hfdea_scenario_write_yaml(const hfdea_scenario *s, FILE *out) {
  emitter E = {out, 0, 0};
  fprintf(out, "# resolved scenario (every default filled in, SI units)\n");
  emit_members(&E, s, "", 1);
  if (ferror(out)) HFDEA_ERROR(HFDEA_ERR_IO, "writing the resolved scenario failed");
  return HFDEA_OK;
}

int hfdea_scenario_write_json(const hfdea_scenario *s, FILE *out, int indent) {
  emitter E = {out, 1, indent > 0 ? indent : 0};
  fputc('{', out);
  emit_members(&E, s, "", 1);
  fprintf(out, "\n%*s}", E.base, "");
  if (ferror(out)) HFDEA_ERROR(HFDEA_ERR_IO, "writing the scenario as JSON failed");
  return HFDEA_OK;
}
