/* Study dispatch: picks the study and model the scenario asks for. */
#include "hfdea/study.h"
#include "hfdea/status.h"

#ifndef HFDEA_VERSION_STRING
#define HFDEA_VERSION_STRING "unknown"
#endif

const char *hfdea_version(void) { return HFDEA_VERSION_STRING; }

int hfdea_study_run(const hfdea_scenario *s, const hfdea_run_options *opt) {
  (void)opt;
  HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
              "study '%s' with model '%s' is not available in hfdea %s yet",
              hfdea_study_name(s->study), hfdea_model_name(s->model), hfdea_version());
}
