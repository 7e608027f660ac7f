/* Everything `hfdea run` refuses before it computes, in one place, so that
 * `hfdea validate` refuses the same (issue 13: validate passed files that
 * run then rejected).  The scenario loader has checked the scenario itself;
 * these checks need the data files (the protocol table, compare: data) or
 * the study layer (what a study can run, every value of a sweep).
 *
 * Each check records its error with HFDEA_ERROR; hfdea_study_check_inputs
 * runs them all and moves every message into the diagnostics, so a file with
 * three problems shows three messages.  Every error site is tagged
 * "exit2: ID" (tests/study/test_inputs.c runs one bad input per ID through
 * validate and run). */
#include <stdio.h>
#include <stdlib.h>

#include "hfdea/status.h"
#include "hfdea/study.h"
#include "scenario/scenario.h"
#include "study/calibrate_data.h"
#include "study/inverse_run.h"
#include "study_io/compare.h"
#include "scenario/source.h"
#include "study/study_impl.h"
#include "study/sweep_impl.h"

enum { MAX_SWEEP_ERRORS = 10 }; /* sweep points reported before the check stops */

int hfdea_study_can_run(const hfdea_scenario *s, hfdea_study_type study) {
  const char *file = s->source_path;
  if (s->model == HFDEA_MODEL_ANALYTIC && study == HFDEA_STUDY_TRANSIENT)
    /* exit2: analytic-transient */
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "%s: model: the analytic long tube is quasi-static (found "
                "model analytic with study transient; expected model axisymmetric or long-fiber, "
                "or study static)", file);
  if (s->model == HFDEA_MODEL_ANALYTIC && study == HFDEA_STUDY_FREQUENCY_RESPONSE)
    /* exit2: analytic-frequency */
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "%s: model: the analytic long tube is quasi-static (found "
                "model analytic with study frequency-response; expected model axisymmetric or "
                "long-fiber)", file);
  if (study == HFDEA_STUDY_TRANSIENT && s->protocol.type == HFDEA_PROTOCOL_CHARGE)
    /* exit2: transient-charge-protocol */
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "%s: protocol.type: a charge protocol prescribes static "
                "levels (found protocol charge with study transient; expected study static)",
                file);
  if (study == HFDEA_STUDY_STATIC) {
    double *levels = NULL;
    int n = 0;
    HFDEA_CALL(hfdea_static_levels(s, &levels, &n));
    free(levels);
  }
  return HFDEA_OK;
}

/* The transient study's protocol table: read and checked like the run reads it. */
static int check_table(const hfdea_scenario *s) {
  if (s->protocol.type != HFDEA_PROTOCOL_TABLE) return HFDEA_OK;
  hfdea_source *src = NULL;
  HFDEA_CALL(hfdea_source_create(&s->protocol, &src));
  hfdea_source_free(&src);
  return HFDEA_OK;
}

/* Checkpoints hold an integrator state: only a transient study has one. */
static int check_checkpoint(const hfdea_scenario *s) {
  if (s->output.checkpoint_interval > 0.0 && s->study != HFDEA_STUDY_TRANSIENT)
    /* exit2: checkpoint-study */
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "%s: output.checkpoint_interval: checkpoints are written "
                "by transient studies only (found study %s; expected 0, or study transient)",
                s->source_path, hfdea_study_name(s->study));
  return HFDEA_OK;
}

/* The errors found: how many, and whether memory ran out. */
typedef struct found {
  int n, memory;
} found;

/* Move the recorded error (if rc < 0) into diag, with `suffix`; count it. */
static void collect(int rc, const char *suffix, hfdea_diagnostics *diag, found *f) {
  if (rc >= 0) return;
  hfdea_diag_addf(diag, "%s%s", hfdea_error_message(), suffix);
  hfdea_error_clear();
  f->n++;
  f->memory |= rc == HFDEA_ERR_MEMORY;
}

/* Every point of a sweep makes a scenario its inner study can run. */
static void check_sweep(const hfdea_scenario *s, hfdea_diagnostics *diag, found *f) {
  hfdea_scenario *run = malloc(sizeof *run);
  hfdea_diagnostics *why = hfdea_diagnostics_create();
  if (!run || !why) f->memory = 1;
  for (int i = 0; run && why && i < hfdea_sweep_point_count(s); i++) {
    char at[HFDEA_KEY_LEN + 512], text[512];
    hfdea_sweep_point_text(s, i, 1, text, sizeof text);
    snprintf(at, sizeof at, " (at sweep point %d: %s)", i + 1, text);
    const int rc = hfdea_sweep_point_scenario(s, i, run, why);
    collect(rc, "", diag, f);
    if (rc != HFDEA_OK) continue;
    const int rs = hfdea_study_can_run(run, run->study);
    collect(rs, at, diag, f);
    /* the table is the same file at every point: read once */
    if (rs == HFDEA_OK && i == 0 && run->study == HFDEA_STUDY_TRANSIENT)
      collect(check_table(run), "", diag, f);
    if (f->n >= MAX_SWEEP_ERRORS) break; /* one reason is the same for many points */
  }
  hfdea_diagnostics_free(&why);
  free(run);
}

/* Every measured file of a calibration, and the scenario it is run with. */
static void check_calibrate(const hfdea_scenario *s, hfdea_diagnostics *diag, found *f) {
  for (int i = 0; i < s->inverse.n_data; i++) {
    hfdea_calibrate_set d;
    collect(hfdea_calibrate_set_load(s, i, &d), "", diag, f);
    hfdea_calibrate_set_release(&d);
  }
}

/* The scenario an optimization evaluates, and that its study can run. */
static void check_optimize(const hfdea_scenario *s, hfdea_diagnostics *diag, found *f) {
  hfdea_scenario *base = NULL;
  const int rc = hfdea_inverse_base(s, NULL, 0, &base, diag);
  if (rc == HFDEA_OK) {
    collect(hfdea_study_can_run(base, base->study), "", diag, f);
  } else {
    f->n++;
    f->memory |= rc == HFDEA_ERR_MEMORY;
    hfdea_error_clear();
  }
  hfdea_scenario_free(&base);
}

int hfdea_study_check_inputs(const hfdea_scenario *s, hfdea_diagnostics *diag) {
  found f = {0, 0};
  collect(check_checkpoint(s), "", diag, &f);
  collect(hfdea_compare_check(s), "", diag, &f);
  if (s->study == HFDEA_STUDY_SWEEP) {
    check_sweep(s, diag, &f);
  } else if (s->study == HFDEA_STUDY_CALIBRATE) {
    check_calibrate(s, diag, &f);
  } else if (s->study == HFDEA_STUDY_OPTIMIZE) {
    check_optimize(s, diag, &f);
  } else {
    const int rc = hfdea_study_can_run(s, s->study);
    collect(rc, "", diag, &f);
    if (rc == HFDEA_OK && s->study == HFDEA_STUDY_TRANSIENT) collect(check_table(s), "", diag, &f);
  }
  if (f.memory) HFDEA_ERROR(HFDEA_ERR_MEMORY, "checking the inputs of %s", s->source_path);
  return f.n ? HFDEA_ERR_INPUT : HFDEA_OK; /* exit2: sink (the checks above) */
}
