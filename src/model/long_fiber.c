/* The 1-D long-fiber model (physics.md §7). */
#include "hfdea/status.h"
#include "model/model_impl.h"

int hfdea_model_long_fiber_create(const hfdea_scenario *s, hfdea_model **out) {
  (void)s;
  *out = NULL;
  HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "model 'long-fiber' is not available yet");
}
