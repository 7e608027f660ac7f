/* Study dispatch: creates the output directory and runs the study the
 * scenario names. */
#include "hfdea/study.h"

#include "hfdea/status.h"
#include "output/output.h"
#include "study/distribute.h"
#include "study/study_impl.h"

#ifndef HFDEA_VERSION_STRING
#define HFDEA_VERSION_STRING "unknown"
#endif

const char *hfdea_version(void) { return HFDEA_VERSION_STRING; }

int hfdea_study_run(const hfdea_scenario *s, const hfdea_run_options *opt) {
  static const hfdea_run_options defaults = {0};
  if (!opt) opt = &defaults;
  const char *dir = opt->output_directory ? opt->output_directory : s->output.directory;
  /* valid requests this version cannot honour: refused before anything is
   * written, never silently ignored */
  if (s->study == HFDEA_STUDY_FREQUENCY_RESPONSE)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "study 'frequency-response' is not available in hfdea %s yet (available: "
                "static, transient, sweep)", hfdea_version());
  if (s->has_compare)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "compare: (measured points to overlay and score) is not available in hfdea %s "
                "yet; remove it from the scenario", hfdea_version());
  if (s->output.checkpoint_interval > 0.0)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "output.checkpoint_interval: checkpoints are not available in hfdea %s yet; "
                "set it to 0", hfdea_version());
  /* under mpirun only a sweep shares its points; other studies run on rank 0 */
  if (s->study != HFDEA_STUDY_SWEEP && hfdea_distribute_rank() != 0) return HFDEA_OK;
  HFDEA_CALL(hfdea_output_mkdir(dir));
  switch (s->study) {
    case HFDEA_STUDY_STATIC: HFDEA_CALL(hfdea_study_static(s, dir, opt)); break;
    case HFDEA_STUDY_TRANSIENT: HFDEA_CALL(hfdea_study_transient(s, dir, opt)); break;
    case HFDEA_STUDY_SWEEP: HFDEA_CALL(hfdea_study_sweep(s, dir, opt)); break;
    case HFDEA_STUDY_FREQUENCY_RESPONSE: break;
  }
  return HFDEA_OK;
}
