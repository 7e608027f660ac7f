/* Study dispatch: creates the output directory and runs the study the
 * scenario names. */
#include "hfdea/study.h"

#include "hfdea/status.h"
#include "output/output.h"
#include "study/compare.h"
#include "study/study_impl.h"

#ifndef HFDEA_VERSION_STRING
#define HFDEA_VERSION_STRING "unknown"
#endif

const char *hfdea_version(void) { return HFDEA_VERSION_STRING; }

int hfdea_study_run(const hfdea_scenario *s, const hfdea_run_options *opt) {
  static const hfdea_run_options defaults = {0};
  if (!opt) opt = &defaults;
  const char *dir = opt->output_directory ? opt->output_directory : s->output.directory;
  /* a bad measured file is an input error, reported before anything is written */
  HFDEA_CALL(hfdea_compare_check(s));
  /* valid requests this version cannot honour: refused before anything is
   * written, never silently ignored */
  if (s->output.checkpoint_interval > 0.0)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "output.checkpoint_interval: checkpoints are not available in hfdea %s yet; "
                "set it to 0", hfdea_version());
  HFDEA_CALL(hfdea_output_mkdir(dir));
  switch (s->study) {
    case HFDEA_STUDY_STATIC: HFDEA_CALL(hfdea_study_static(s, dir, opt)); break;
    case HFDEA_STUDY_TRANSIENT: HFDEA_CALL(hfdea_study_transient(s, dir, opt)); break;
    case HFDEA_STUDY_SWEEP: HFDEA_CALL(hfdea_study_sweep(s, dir, opt)); break;
    case HFDEA_STUDY_FREQUENCY_RESPONSE: HFDEA_CALL(hfdea_study_frequency(s, dir, opt)); break;
  }
  return HFDEA_OK;
}
