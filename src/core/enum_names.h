/* The names of the public enums, NULL-terminated and in enum order
 * (enum_names.c); hfdea_model_name() and friends (hfdea/scenario.h) read
 * them. */
#ifndef HFDEA_CORE_ENUM_NAMES_H
#define HFDEA_CORE_ENUM_NAMES_H

#include "hfdea/scenario.h"

extern const char *const hfdea_hyper_model_names_[]; /* hfdea_hyper_model    */
extern const char *const hfdea_protocol_names_[];    /* hfdea_protocol_type  */
extern const char *const hfdea_study_names_[];       /* hfdea_study_type     */
extern const char *const hfdea_model_names_[];       /* hfdea_model_type     */

#endif
