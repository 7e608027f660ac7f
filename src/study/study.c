/* Study dispatch: creates the output directory and runs the study the
 * scenario names. */
#include "hfdea/study.h"

#include "hfdea/status.h"
#include "output/output.h"
#include "study/compare.h"
#include "study/source.h"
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
  /* a bad measured file is an input error, reported before anything is written */
  HFDEA_CALL(hfdea_compare_check(s));
  /* checkpoints hold an integrator state: only a transient study has one */
  if (s->output.checkpoint_interval > 0.0 && s->study != HFDEA_STUDY_TRANSIENT)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "output.checkpoint_interval: checkpoints are written by transient studies only "
                "(this one is '%s'); set it to 0", hfdea_study_name(s->study));
  if (opt->resume && s->study != HFDEA_STUDY_TRANSIENT)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "--resume continues a transient study from its checkpoint; this scenario's "
                "study is '%s'", hfdea_study_name(s->study));
  /* a protocol table is input too: read it before anything is written */
  if (s->protocol.type == HFDEA_PROTOCOL_TABLE) {
    hfdea_source *src = NULL;
    HFDEA_CALL(hfdea_source_create(&s->protocol, &src));
    hfdea_source_free(&src);
  }
  /* under mpirun a sweep and a frequency response share their points; other
   * studies run on rank 0 */
  if (s->study != HFDEA_STUDY_SWEEP && s->study != HFDEA_STUDY_FREQUENCY_RESPONSE &&
      hfdea_distribute_rank() != 0)
    return HFDEA_OK;
  /* a resumed run continues in an existing directory (its checkpoint says) */
  if (!opt->resume) HFDEA_CALL(hfdea_output_mkdir(dir));
  switch (s->study) {
    case HFDEA_STUDY_STATIC: HFDEA_CALL(hfdea_study_static(s, dir, opt)); break;
    case HFDEA_STUDY_TRANSIENT: HFDEA_CALL(hfdea_study_transient(s, dir, opt)); break;
    case HFDEA_STUDY_SWEEP: HFDEA_CALL(hfdea_study_sweep(s, dir, opt)); break;
    case HFDEA_STUDY_FREQUENCY_RESPONSE: HFDEA_CALL(hfdea_study_frequency(s, dir, opt)); break;
  }
  return HFDEA_OK;
}
