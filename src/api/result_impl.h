/* Private to src/api: making a result handle (include/hfdea/run.h) out of
 * what a run kept (output/out_table.h) and what its console knew. */
#ifndef HFDEA_API_RESULT_IMPL_H
#define HFDEA_API_RESULT_IMPL_H

#include "hfdea/run.h"
#include "output/out_table.h"

/* What the run says about itself besides its tables. */
typedef struct hfdea_result_info {
  int status;                 /* the run's status                      */
  const char *message;        /* its error message, "" on success      */
  const char *event_type;     /* "" when it stopped on no event         */
  const char *event_message;
  const char *scenario_yaml;  /* the resolved scenario (copied)         */
} hfdea_result_info;

/* A new result holding store (ownership passes, also on failure: *store =
 * NULL) and a copy of info.
 *   out  out  the result (hfdea_result_free)
 * Returns HFDEA_OK or HFDEA_ERR_MEMORY. */
int hfdea_result_create(hfdea_out_store **store, const hfdea_result_info *info,
                        hfdea_result **out);

#endif /* HFDEA_API_RESULT_IMPL_H */
