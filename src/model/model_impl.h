/* Private to src/model: constructors of the concrete models and the shared
 * non-dimensionalization.  (What the writers above read of the axisymmetric
 * section is model/section.h.) */
#ifndef HFDEA_MODEL_IMPL_H
#define HFDEA_MODEL_IMPL_H

#include "model/model.h"

/* Fill length_scale (wall thickness), stress_scale (mu0) and voltage_scale
 * (H sqrt(mu0/ε)) of `m` from the scenario. */
int hfdea_model_scales(const hfdea_scenario *s, hfdea_model *m);

int hfdea_model_axisymmetric_create(const hfdea_scenario *s, hfdea_model **out);
int hfdea_model_long_fiber_create(const hfdea_scenario *s, hfdea_model **out);

/* Verification only: distort the axisymmetric mesh's interior nodes. */
int hfdea_model_axisymmetric_distort(hfdea_model *m, double amplitude);

#endif
