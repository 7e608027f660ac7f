/* The names of the public enums (hfdea/scenario.h), as written in a
 * scenario file and in every output: the key table of src/scenario reads
 * and checks them, and every floor may name a model or study in what it
 * writes (the VTK metadata, the fit command), so they live in core. */
#include "core/enum_names.h"

const char *const hfdea_hyper_model_names_[] = {"neo-hookean", "mooney-rivlin", "yeoh", "gent",
                                           "arruda-boyce", "ogden", NULL};
const char *const hfdea_protocol_names_[] = {"staircase", "ramp", "sine", "table", "charge",
                                              NULL};
const char *const hfdea_study_names_[] = {"transient", "static", "frequency-response",
                                           "sweep", "calibrate", "optimize", NULL};
const char *const hfdea_model_names_[] = {"axisymmetric", "long-fiber", "analytic", NULL};

/* names[i] of a NULL-terminated list, or "?" when i is out of range. */
static const char *name_at(const char *const *names, int i) {
  for (int j = 0; names[j]; j++)
    if (j == i) return names[j];
  return "?";
}

const char *hfdea_hyper_model_name(hfdea_hyper_model m) {
  return name_at(hfdea_hyper_model_names_, (int)m);
}
const char *hfdea_study_name(hfdea_study_type s) { return name_at(hfdea_study_names_, (int)s); }
const char *hfdea_model_name(hfdea_model_type m) { return name_at(hfdea_model_names_, (int)m); }
const char *hfdea_protocol_name(hfdea_protocol_type p) {
  return name_at(hfdea_protocol_names_, (int)p);
}
