/* docs/scenario-reference.md, written from the key table and the unit table
 * (`hfdea keys`).  The committed file is this function's output, and a test
 * fails when they differ, so the reference cannot drift from the code: to
 * change it, change the table (keys.c, units.c) or the prose here, then run
 * `hfdea keys > docs/scenario-reference.md`. */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "core/format.h"
#include "hfdea/status.h"
#include "scenario/scenario_impl.h"

/* Messages are built in bounded buffers and truncated on purpose. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum { CELL_LEN = 512, UNITS_LEN = 512 };

/* ---- defaults, ranges and kinds as text --------------------------------------------- */

void hfdea_key_default_text(int i, char *buf, size_t size) {
  const key_info *k = hfdea_key_get(i);
  if (k->default_text) {
    snprintf(buf, size, "%s", k->default_text);
    return;
  }
  if ((k->flags & KEYF_REQUIRED) && k->kind != KEY_INT) {
    snprintf(buf, size, "(required)");
    return;
  }
  switch (k->kind) {
    case KEY_NUMBER:
      if (k->dim == HFDEA_DIM_NONE || k->dim == HFDEA_DIM_FRACTION)
        hfdea_format_double(k->def, buf, size);
      else
        hfdea_format_quantity(k->def, k->dim, buf, size);
      return;
    case KEY_INT: snprintf(buf, size, "%d", (int)k->def); return;
    case KEY_BOOL: snprintf(buf, size, "%s", k->def != 0 ? "true" : "false"); return;
    case KEY_ENUM: snprintf(buf, size, "%s", k->names[(int)k->def]); return;
    default: snprintf(buf, size, "(none)"); return;
  }
}

void hfdea_key_off_text(int i, char *buf, size_t size) {
  const key_kind kind = hfdea_key_get(i)->kind;
  if (kind == KEY_FIELDS)
    snprintf(buf, size, "none");
  else if (kind == KEY_BRANCHES || kind == KEY_DEBYE)
    snprintf(buf, size, "[]");
  else
    hfdea_key_default_text(i, buf, size);
}

/* "1e+06" -> "1e6", "1e-06" -> "1e-6" (docs read better); `buf` has `size` bytes. */
static void tidy_exponents(char *buf, size_t size) {
  char in[CELL_LEN];
  snprintf(in, sizeof in, "%s", buf);
  size_t w = 0;
  for (size_t r = 0; in[r] && w + 1 < size; r++) {
    buf[w++] = in[r];
    if (in[r] != 'e' || r == 0 || in[r - 1] < '0' || in[r - 1] > '9') continue;
    if (in[r + 1] == '+') r++;
    else if (in[r + 1] == '-' && w + 1 < size) buf[w++] = in[++r];
    while (in[r + 1] == '0' && in[r + 2] >= '0' && in[r + 2] <= '9') r++;
  }
  buf[w] = '\0';
}

/* "0 < value <= 1 m"-style text of a numeric key's range. */
static void range_text(const key_info *k, char *buf, size_t size) {
  if (k->rule_text) {
    snprintf(buf, size, "%s", k->rule_text);
    return;
  }
  char lo[64], hi[64];
  switch (k->kind) {
    case KEY_NUMBER:
      hfdea_format_quantity(k->lo, k->dim, lo, sizeof lo);
      hfdea_format_quantity(k->hi, k->dim, hi, sizeof hi);
      snprintf(buf, size, "%s %s value %s %s", lo, (k->flags & KEYF_LO_OPEN) ? "<" : "<=",
               (k->flags & KEYF_HI_OPEN) ? "<" : "<=", hi);
      tidy_exponents(buf, size);
      return;
    case KEY_INT:
      if (k->lo == k->hi)
        snprintf(buf, size, "%d", (int)k->lo);
      else
        snprintf(buf, size, "%d..%d", (int)k->lo, (int)k->hi);
      return;
    case KEY_BOOL: snprintf(buf, size, "true, false"); return;
    case KEY_ENUM: {
      buf[0] = '\0';
      for (int j = 0; k->names[j]; j++) {
        size_t used = strlen(buf);
        snprintf(buf + used, size - used, "%s`%s`", j ? ", " : "", k->names[j]);
      }
      return;
    }
    default: snprintf(buf, size, "-"); return;
  }
}

static void kind_text(const key_info *k, char *buf, size_t size) {
  switch (k->kind) {
    case KEY_NUMBER:
      if (k->dim == HFDEA_DIM_NONE)
        snprintf(buf, size, "number");
      else if (k->dim == HFDEA_DIM_FRACTION)
        snprintf(buf, size, "fraction (or %%)");
      else if (!strcmp(k->path, "protocol.max"))
        snprintf(buf, size, "voltage (V); charge (C) for a charge protocol");
      else if (!strcmp(k->path, "material.hyperelastic.mu"))
        snprintf(buf, size, "pressure (Pa); ogden: a list of pressures, one per term");
      else
        snprintf(buf, size, "%s (%s)", hfdea_dimension_name(k->dim),
                 hfdea_dimension_si_unit(k->dim));
      return;
    case KEY_INT: snprintf(buf, size, "integer"); return;
    case KEY_BOOL: snprintf(buf, size, "true/false"); return;
    case KEY_ENUM: snprintf(buf, size, "word"); return;
    case KEY_STRING: snprintf(buf, size, "text"); return;
    case KEY_PATH: snprintf(buf, size, "file"); return;
    case KEY_KEYNAME: snprintf(buf, size, "key path"); return;
    case KEY_COVERAGE: snprintf(buf, size, "[c0, c1], fractions (or %%)"); return;
    case KEY_FIELDS: snprintf(buf, size, "word or list of times"); return;
    case KEY_VALUES: snprintf(buf, size, "list of numbers"); return;
    case KEY_GRID: snprintf(buf, size, "mapping key -> list of values"); return;
    case KEY_POINTS: snprintf(buf, size, "list of mappings key -> value"); return;
    case KEY_SAMPLE: snprintf(buf, size, "mapping"); return;
    case KEY_VOLTAGES: snprintf(buf, size, "list of voltages (V)"); return;
    case KEY_COLUMNS: snprintf(buf, size, "column name or list of them"); return;
    case KEY_BRANCHES:
    case KEY_DEBYE: snprintf(buf, size, "list of mappings"); return;
    case KEY_TERMS: snprintf(buf, size, "list of numbers, one per term"); return;
    case KEY_EXPECT: snprintf(buf, size, "list of mappings"); return;
    case KEY_INVERSE:
      snprintf(buf, size, "%s", strstr(k->path, "objective") ? "mapping" : "list of mappings");
      return;
  }
  snprintf(buf, size, "?");
}

/* "all", or the models (`models` 1) or studies (0) of key k's `use`. */
static void use_text(const key_info *k, int models, char *buf, size_t size) {
  const int all = models ? k->use.models == KEY_M_ALL : k->use.studies == KEY_S_ALL;
  if (all) {
    snprintf(buf, size, "all");
    return;
  }
  char list[CELL_LEN];
  hfdea_use_describe(&k->use, models, list, sizeof list);
  const char *names = strchr(list, ' ') + 1; /* after "model " or "study " */
  snprintf(buf, size, "%s%s", names, (k->flags & KEYF_OFF) ? "; off value: all" : "");
}

/* Restrictions of single values ("`transient`: model axisymmetric or long-fiber."). */
static void values_text(const key_info *k, char *buf, size_t size) {
  buf[0] = '\0';
  if (!k->value_use) return;
  for (int j = 0; k->names[j]; j++) {
    const key_use *u = &k->value_use[j];
    char what[CELL_LEN];
    /* only what is narrower than the key's own use */
    if ((u->models & k->use.models) != k->use.models)
      hfdea_use_describe(u, 1, what, sizeof what);
    else if ((u->studies & k->use.studies) != k->use.studies)
      hfdea_use_describe(u, 0, what, sizeof what);
    else
      continue;
    size_t used = strlen(buf);
    snprintf(buf + used, size - used, " `%s` needs %s.", k->names[j], what);
  }
}

/* ---- Markdown ---------------------------------------------------------------------- */

/* One table cell: '|' escaped, no newlines. */
static void cell(FILE *out, const char *text) {
  fputs("| ", out);
  for (const char *p = text; *p; p++) {
    if (*p == '|') fputs("\\|", out);
    else if (*p == '\n') fputc(' ', out);
    else fputc(*p, out);
  }
  fputc(' ', out);
}

static void key_row(FILE *out, int i) {
  const key_info *k = hfdea_key_get(i);
  char name[CELL_LEN], kind[CELL_LEN], def[CELL_LEN], range[CELL_LEN], models[CELL_LEN],
      studies[CELL_LEN], when[CELL_LEN], values[CELL_LEN], meaning[3 * CELL_LEN];
  snprintf(name, sizeof name, "`%s`", k->path);
  kind_text(k, kind, sizeof kind);
  hfdea_key_default_text(i, def, sizeof def);
  tidy_exponents(def, sizeof def);
  range_text(k, range, sizeof range);
  use_text(k, 1, models, sizeof models);
  use_text(k, 0, studies, sizeof studies);
  hfdea_key_when_text(i, when, sizeof when);
  values_text(k, values, sizeof values);
  snprintf(meaning, sizeof meaning, "%s%s.%s", when, k->doc ? k->doc : "", values);
  meaning[strlen(when)] = (char)toupper((unsigned char)meaning[strlen(when)]);
  const char *cells[] = {name, kind, def, range, models, studies, meaning};
  for (size_t c = 0; c < sizeof cells / sizeof cells[0]; c++) cell(out, cells[c]);
  fputs("|\n", out);
}

static const char intro_[] =
    "# Scenario reference\n"
    "\n"
    "<!-- Generated by `hfdea keys` from the key table (src/scenario/keys.c) and the unit\n"
    "table (src/core/units.c); do not edit. `ctest -R scenario_reference` fails when\n"
    "this file differs from the command's output. -->\n"
    "\n"
    "A scenario is a YAML file (schema version 1): the fiber, the load, the voltage\n"
    "protocol, the model and the study. `hfdea validate FILE` checks it and prints it\n"
    "resolved, every default filled in and every value in SI units.\n"
    "\n"
    "## Values, units and paths\n"
    "\n"
    "- A number without a unit is SI. A string `\"<number> <unit>\"` is converted\n"
    "  exactly (the correctly rounded SI value), with a unit of the key's dimension\n"
    "  (units below). Units are case-sensitive: `mV` and `MV` differ, and `4 kv` is\n"
    "  refused with \"did you mean 'kV'?\".\n"
    "- `%` is accepted only by the keys whose value is a *fraction* (the outer\n"
    "  electrode's coverage, relative tolerances, `rel_tol`, and an `expect` value\n"
    "  or `abs_tol` of a dimensionless quantity such as a strain):\n"
    "  `40 %` is 0.4. A stretch is not a fraction: `load.prestretch: 1.2` is a 20 %\n"
    "  prestretch, and `20 %` there is refused.\n"
    "- `output.directory` is relative to the working directory (where `hfdea` runs),\n"
    "  like `-o DIR`. Data files (`protocol.file`, `compare.file`) are relative to the\n"
    "  scenario file's folder, so a scenario and its data move together. Absolute paths\n"
    "  are used as given.\n"
    "- Every error names the file, line and column (or `--set KEY:`), the key, what was\n"
    "  found and what was expected; all errors of a file are reported at once; the\n"
    "  exit code is 2 and nothing is written.\n"
    "\n"
    "## Every setting is honoured or refused\n"
    "\n"
    "A key you give must be used by the scenario's model and study; otherwise it is an\n"
    "error, never silently ignored. The columns *Models* and *Studies* below say which\n"
    "use each key. In particular:\n"
    "\n"
    "- A key you do not give takes its default, whatever the model; an unused default\n"
    "  is never an error. Only a model and a study that cannot go together are, even\n"
    "  when one of them is the default (`model: analytic` with the default `study:\n"
    "  transient`): the table *Models and studies* below.\n"
    "- Keys that switch an effect on (a partial electrode, clamped ends, a series\n"
    "  resistance, leakage, viscoelastic branches, mass damping, a compressible core\n"
    "  liquid, a breakdown field, checkpoints, VTK fields, a time-step limit) may be\n"
    "  given at their *off* value (the default; `none` for `output.fields`) with any\n"
    "  model and study, because every model represents that (\"off value: all\").\n"
    "- A block (`sweep:`, `compare:`, `frequency_response:`, `protocol:`, `mesh:`, ...)\n"
    "  whose keys the study or model does not use is refused as one error at the block:\n"
    "  `sweep:` needs `study: sweep`, `frequency_response:` needs `study:\n"
    "  frequency-response`, `compare:` a static or transient study, `protocol:` is not\n"
    "  used by a frequency response (its drive is `frequency_response.dc` and\n"
    "  `amplitude`).\n"
    "- Numerical settings count too: `mesh.axial_elements` with `model: long-fiber`\n"
    "  (which has no axial mesh), or `solver.rtol` with a static study (static solves\n"
    "  always converge to a residual of 1e-10), are errors rather than settings that\n"
    "  do nothing.\n"
    "- A frequency response counts as small-signal, time-domain or both after its\n"
    "  `method`; `frequency_response.cycles` and `tolerance`, the time integrator's\n"
    "  `solver` keys and `material.breakdown_field` need the time-domain method.\n"
    "- A sweep uses the keys of its `inner_study` (except `compare:` and\n"
    "  `output.checkpoint_interval`, marked \"not inside a sweep\"), and its parameter\n"
    "  must be a key the model and the inner study use.\n"
    "\n"
    "To switch model, study or protocol type on the command line without editing the\n"
    "file, remove what the new choice does not use with `--unset KEY` (a key or a whole\n"
    "block; it removes the key from the file before the `--set` values apply):\n"
    "\n"
    "```sh\n"
    "hfdea run fiber.yaml --set protocol.type=ramp --unset protocol.step \\\n"
    "    --set protocol.rate=\"100 V/s\"\n"
    "hfdea validate scenarios/fiber1-measured.yaml --set model=analytic --unset mesh \\\n"
    "    --unset material.bulk_modulus\n"
    "```\n"
    "\n";

/* The model x study table, from the values of `study` and `sweep.inner_study`. */
static void write_models(FILE *out) {
  const char *const *models = hfdea_model_names();
  const key_info *study = hfdea_key_get(hfdea_key_find("study"));
  fputs("## Models and studies\n\n| study |", out);
  for (int m = 0; models[m]; m++) fprintf(out, " %s |", models[m]);
  fputs("\n|---|", out);
  for (int m = 0; models[m]; m++) fputs("---|", out);
  fputc('\n', out);
  for (int v = 0; study->names[v]; v++) {
    fprintf(out, "| %s |", study->names[v]);
    for (int m = 0; models[m]; m++)
      fprintf(out, " %s |", ((study->value_use[v].models >> m) & 1u) ? "yes" : "no");
    fputc('\n', out);
  }
  fputs("\nA sweep repeats a static study with any model, a transient one with\n"
        "axisymmetric or long-fiber (`sweep.inner_study`). A static study steps through\n"
        "`staircase` or `charge` levels; a transient one follows a `staircase`, `ramp`,\n"
        "`sine` or `table` source; a frequency response has no protocol.\n\n", out);
}

static void write_keys(FILE *out) {
  fputs("## Keys\n\n"
        "*Models*/*Studies*: which models and studies use the key (\"all\": every one).\n"
        "*Allowed*: the range or rule the value must satisfy.\n", out);
  for (int si = 0; si < hfdea_section_count(); si++) {
    const char *sec = hfdea_section_get(si);
    int any = 0;
    for (int k = 0; k < hfdea_key_count(); k++) {
      const char *p = hfdea_key_get(k)->path, *dot = strrchr(p, '.');
      size_t plen = dot ? (size_t)(dot - p) : 0;
      if (plen != strlen(sec) || strncmp(p, sec, plen)) continue;
      if (!any) {
        fprintf(out, "\n### %s\n\n", sec[0] ? sec : "top level");
        fputs("| Key | Value | Default | Allowed | Models | Studies | Meaning |\n"
              "|---|---|---|---|---|---|---|\n", out);
        any = 1;
      }
      key_row(out, k);
    }
  }
  fputc('\n', out);
}

static void write_units(FILE *out) {
  fputs("## Units\n\n"
        "Every unit is a power of ten of the SI unit, `min` (60 s) and `h` (3600 s)\n"
        "exact multiples. Micro is written `u`, `µ` (U+00B5) or `μ` (U+03BC); ohm also\n"
        "`Ω` (U+03A9 or U+2126).\n\n"
        "| dimension | SI unit | accepted units | e.g. |\n|---|---|---|---|\n", out);
  for (int d = HFDEA_DIM_LENGTH; d <= HFDEA_DIM_FRACTION; d++) {
    char list[UNITS_LEN];
    hfdea_dimension_units((hfdea_dimension)d, list, sizeof list);
    const char *si = hfdea_dimension_si_unit((hfdea_dimension)d);
    cell(out, hfdea_dimension_name((hfdea_dimension)d));
    cell(out, si[0] ? si : "1");
    cell(out, list);
    cell(out, hfdea_dimension_examples((hfdea_dimension)d));
    fputs("|\n", out);
  }
}

/* The design quantities of optimize.objective and optimize.constraints. */
static void write_quantities(FILE *out) {
  fputs("## Design quantities (study optimize)\n\n"
        "`optimize.objective` and `optimize.constraints` name one of these. A quantity is\n"
        "read from the inner study's steady.csv at the level `at` (interpolated linearly\n"
        "along the rising voltage branch; without `at`: the top level). Limits are in the\n"
        "quantity's dimension, with units.\n\n"
        "| quantity | limits in | what it is |\n|---|---|---|\n", out);
  for (int i = 0; i < hfdea_design_quantity_count(); i++) {
    const hfdea_design_quantity_info *q = hfdea_design_quantity_get(i);
    fprintf(out, "| `%s` ", q->name);
    cell(out, q->dim == HFDEA_DIM_FRACTION ? "fraction (or %)" : hfdea_dimension_name(q->dim));
    cell(out, q->doc);
    fputs("|\n", out);
  }
  fputs("\n", out);
}

int hfdea_scenario_write_reference(FILE *out) {
  fputs(intro_, out);
  write_models(out);
  write_keys(out);
  write_quantities(out);
  write_units(out);
  if (ferror(out)) HFDEA_ERROR(HFDEA_ERR_IO, "writing the scenario reference failed");
  return HFDEA_OK;
}
