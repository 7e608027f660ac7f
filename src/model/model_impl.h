/* Private to src/model: constructors of the concrete models and the shared
 * non-dimensionalization. */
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

/* Values at one node of the axisymmetric mesh, SI. */
typedef struct hfdea_nodal_values {
  double R, Z;        /* reference position          */
  double ur, uz;      /* displacement                */
  double phi;         /* potential                   */
  int has_pressure;   /* corner node                 */
  double p;           /* pressure (corner nodes)     */
} hfdea_nodal_values;

int hfdea_model_axisymmetric_node_count(const hfdea_model *m);
int hfdea_model_axisymmetric_nodal(const hfdea_model *m, const double *x, int node,
                                   hfdea_nodal_values *out);

#endif
