/* One evaluation of a calibration or an optimization (see inverse_run.h). */
#include "study/inverse_run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/schema.h"
#include "scenario/scenario.h"
#include "study/distribute.h"
#include "study/points.h"
#include "study/study_impl.h"

/* Messages and titles are built in bounded buffers and truncated on purpose
 * when a user writes absurdly long keys, names or paths. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wformat-truncation"
#endif

enum { MAX_BASE_OVERRIDES = HFDEA_MAX_DATA_SETS + 5 };
_Static_assert((int)HFDEA_MAX_INVERSE_PARAMETERS <= (int)HFDEA_MAX_SWEEP_KEYS,
               "the parameters are set at once as a sweep point's keys");

/* s as YAML text (malloc'd, *len bytes). */
static int scenario_text(const hfdea_scenario *s, char **text, size_t *len) {
  *text = NULL;
  *len = 0;
  FILE *f = open_memstream(text, len);
  if (!f) HFDEA_ERROR(HFDEA_ERR_MEMORY, "the scenario's text");
  const int rc = hfdea_scenario_write_yaml(s, f);
  if (fclose(f) != 0 || rc != HFDEA_OK) {
    free(*text);
    *text = NULL;
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "the scenario's text");
  }
  return HFDEA_OK;
}

int hfdea_inverse_base(const hfdea_scenario *s, const char *const *sets, int n_sets,
                       hfdea_scenario **out, hfdea_diagnostics *diag) {
  *out = NULL;
  if (n_sets > HFDEA_MAX_DATA_SETS)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "%d overrides of a data file", n_sets);
  hfdea_override ov[MAX_BASE_OVERRIDES];
  char keys[HFDEA_MAX_DATA_SETS][HFDEA_SET_TEXT_LEN];
  int n = 0;
  ov[n++] = (hfdea_override){"calibrate", HFDEA_UNSET};
  ov[n++] = (hfdea_override){"optimize", HFDEA_UNSET};
  ov[n++] = (hfdea_override){"study", hfdea_study_name(s->inverse.inner_study)};
  for (int i = 0; i < n_sets; i++) {
    const char *eq = strchr(sets[i], '=');
    if (!eq) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "override '%s' without '='", sets[i]);
    snprintf(keys[i], sizeof keys[i], "%.*s", (int)(eq - sets[i]), sets[i]);
    ov[n++] = (hfdea_override){keys[i], eq + 1};
  }
  /* a file's set: of the mass or the prestretch is its load, replacing the
   * scenario's other one (set: cannot --unset; the loader refuses both) */
  for (int i = 0; i < n_sets; i++) {
    const int mass = !strcmp(keys[i], "load.hanging_mass");
    if (mass || !strcmp(keys[i], "load.prestretch")) {
      ov[n++] = (hfdea_override){mass ? "load.prestretch" : "load.hanging_mass", HFDEA_UNSET};
      break;
    }
  }
  char *text = NULL;
  size_t len = 0;
  HFDEA_CALL(scenario_text(s, &text, &len));
  /* named as the file, so a relative path in `sets` starts at its folder */
  const char *name = s->source_path[0] ? s->source_path : "scenario.yaml";
  const int rc = hfdea_scenario_load_string(text, len, name, ov, n, out, diag);
  free(text);
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "the scenario of the evaluations"); /* exit2: sink (the loader) */
  return HFDEA_OK;
}

int hfdea_inverse_point(const hfdea_scenario *base, const hfdea_inverse *inv, const double *x,
                        hfdea_scenario *run, char *why, size_t why_size) {
  *run = *base;
  hfdea_diagnostics *d = hfdea_diagnostics_create();
  if (!d) HFDEA_ERROR(HFDEA_ERR_MEMORY, "diagnostics");
  const char *keys[HFDEA_MAX_INVERSE_PARAMETERS];
  for (int j = 0; j < inv->n_parameters; j++) keys[j] = inv->parameter[j].key;
  /* all at once: the radii are set together, whatever their order */
  const int invalid =
      hfdea_scenario_set_numbers(run, inv->n_parameters, keys, x, NULL, d) != HFDEA_OK;
  hfdea_error_clear();
  if (invalid)
    snprintf(why, why_size, "%s", hfdea_diagnostics_count(d) ? hfdea_diagnostics_message(d, 0)
                                                             : "an invalid scenario");
  hfdea_diagnostics_free(&d);
  return invalid ? HFDEA_INVERSE_INVALID : HFDEA_OK;
}

void hfdea_inverse_outcome_release(hfdea_inverse_outcome *o) {
  hfdea_table_free(&o->table);
  memset(o, 0, sizeof *o);
}

/* An event of the inner run: the outcome says what; the trace is cleared. */
static int is_event(int rc) { return rc == HFDEA_ERR_PHYSICS || rc == HFDEA_ERR_SOLVER; }

int hfdea_inverse_run(hfdea_rundir *rd, const char *folder, const hfdea_scenario *run,
                      const hfdea_run_options *opt, int plots, int history,
                      hfdea_inverse_outcome *out) {
  memset(out, 0, sizeof *out);
  hfdea_scenario *s = malloc(sizeof *s);
  if (!s) HFDEA_ERROR(HFDEA_ERR_MEMORY, "an evaluation's scenario");
  *s = *run;
  if (!plots) {
    s->output.plots = 0;
    s->output.fields = HFDEA_FIELDS_NONE;
    s->output.fields_end = 0;
  }
  /* quiet, serial; the caller's cancel flag stops an evaluation too */
  const hfdea_run_options o = {.quiet = 1, .force = opt ? opt->force : 0,
                               .debug = opt ? opt->debug : 0, .jobs = 1,
                               .cancel = opt ? opt->cancel : NULL};
  hfdea_console con;
  hfdea_console_init(&con, &o, 1);
  const hfdea_rundir_info info = {hfdea_version(), s->name, hfdea_study_name(s->study)};
  hfdea_rundir *child = NULL;
  int rc = hfdea_rundir_open_run(rd, folder, &info, &child);
  if (rc == HFDEA_OK)
    rc = s->study == HFDEA_STUDY_TRANSIENT ? hfdea_study_transient(s, child, &con, &o)
                                           : hfdea_study_static(s, child, &con, &o);
  out->status = rc;
  if (rc != HFDEA_OK) snprintf(out->message, sizeof out->message, "%s", hfdea_error_message());
  if (is_event(rc)) hfdea_error_clear();
  int frc = child ? hfdea_rundir_finish(child, hfdea_status_exit_code(rc)) : HFDEA_OK;
  const char *table = history ? HFDEA_FILE_HISTORY : HFDEA_FILE_STEADY;
  if (frc == HFDEA_OK && child && (rc == HFDEA_OK || is_event(rc)) &&
      hfdea_rundir_has_table(child, table)) /* a run stopped at once has none */
    frc = hfdea_rundir_read_table(child, table, &out->table);
  out->summary = con.summary;
  hfdea_rundir_free(&child);
  free(s);
  if (rc != HFDEA_OK && !is_event(rc)) return rc; /* its trace says what */
  if (frc != HFDEA_OK) HFDEA_ERROR(frc, "reading back the run in %s", folder);
  return HFDEA_OK;
}

int hfdea_inverse_jobs(const hfdea_run_options *opt) {
  if (hfdea_distribute_size() > 1) return 1; /* the study runs on rank 0 alone */
  /* serial unless asked: a batch is small (n or 2n points) and forks its
   * workers anew, which costs more than it saves on the paper's fits
   * (bench/README.md, Calibration) */
  return opt && opt->jobs > 1 ? opt->jobs : 1;
}

void hfdea_inverse_slot_folder(const char *base, int slot, char *buf, size_t size) {
  if (slot == 0)
    snprintf(buf, size, "%s", base);
  else
    snprintf(buf, size, "%s-%d", base, slot + 1);
}

/* One point of a batch for the points engine: the bytes are [ok, m
 * outputs] as doubles, then the reason of a failure ('\0'-terminated). */
static int batch_point(void *ctx, int i, void **data, size_t *size) {
  hfdea_inverse_batch *b = ctx;
  const size_t values = sizeof(double) * (size_t)(1 + b->m);
  *data = NULL;
  *size = 0;
  double *p = malloc(values + HFDEA_INVERSE_MESSAGE);
  if (!p) HFDEA_ERROR(HFDEA_ERR_MEMORY, "a batch's result");
  int ok = 0;
  char *why = (char *)p + values;
  why[0] = '\0';
  /* serial: one after the other in slot 0's folder; in workers each its own */
  const int rc = b->point(b->ctx, b->x + (size_t)i * b->n, b->jobs > 1 ? i : 0, p + 1, &ok, why,
                          HFDEA_INVERSE_MESSAGE);
  p[0] = ok;
  *data = p;
  *size = values + strlen(why) + 1;
  return rc;
}

int hfdea_inverse_batch_run(hfdea_inverse_batch *b, int np, const double *x, double *out,
                            int *ok) {
  b->x = x;
  hfdea_point_result *res = calloc((size_t)np, sizeof *res);
  if (!res) HFDEA_ERROR(HFDEA_ERR_MEMORY, "a batch of %d evaluations", np);
  const hfdea_points_plan plan = {np, batch_point, b, np > 1 ? b->jobs : 1, NULL, NULL};
  int rc = hfdea_points_run(&plan, res);
  const size_t values = sizeof(double) * (size_t)(1 + b->m);
  for (int i = 0; i < np && rc == HFDEA_OK; i++) {
    const hfdea_point_result *r = &res[i];
    if (r->status < 0) {
      rc = hfdea_error_push(r->status, __FILE__, __LINE__, __func__, "evaluation %d of a "
                            "batch: %s", i + 1, r->message[0] ? r->message : "failed");
      break;
    }
    if (!r->data || r->size <= values)
      rc = hfdea_error_push(HFDEA_ERR_INTERNAL, __FILE__, __LINE__, __func__, "a batch's "
                            "result of %zu bytes", r->size);
    if (rc != HFDEA_OK) break;
    double head;
    memcpy(&head, r->data, sizeof head);
    ok[i] = head != 0;
    memcpy(out + (size_t)i * b->m, (const char *)r->data + sizeof(double),
           sizeof(double) * (size_t)b->m);
    if (!ok[i]) snprintf(b->why, sizeof b->why, "%s", (const char *)r->data + values);
  }
  hfdea_point_results_free(res, np);
  free(res);
  return rc;
}

void hfdea_inverse_values_text(const hfdea_scenario *s, const hfdea_inverse *inv, const double *x,
                               char *buf, size_t size) {
  size_t used = 0;
  buf[0] = '\0';
  for (int j = 0; j < inv->n_parameters && used < size; j++) {
    char v[64];
    hfdea_inverse_value_text(s, inv->parameter[j].key, x[j], v, sizeof v);
    used += (size_t)snprintf(buf + used, size - used, "%s%s = %s", j ? ", " : "",
                             inv->parameter[j].key, v);
  }
}

void hfdea_inverse_value_text(const hfdea_scenario *s, const char *key, double v, char *buf,
                              size_t size) {
  hfdea_scenario_format_value(s, key, v, buf, size);
}
