/* The axisymmetric model's section, as its writers read it (the VTK
 * snapshots of output/vtk.c, the section plot of the study): values at the
 * mesh's nodes and at the nodes of one element.  Apart from model.h because
 * only the axisymmetric model has a section, and apart from model_impl.h
 * because the floors above the model may use it. */
#ifndef HFDEA_MODEL_SECTION_H
#define HFDEA_MODEL_SECTION_H

#include "model/model.h"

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

/* Values at local node `local` (k = kr + 3 kz) of element `element`,
 * evaluated in that element (gradients jump between elements; the caller
 * averages the elements around a node).  SI. */
typedef struct hfdea_point_values {
  int node;               /* global node                                    */
  double F_rr, F_rz, F_zr, F_zz, F_tt; /* deformation gradient (r, z, θ),
                             rows current, columns reference; F_tt = r/R     */
  double e_r, e_z;        /* true field F^-T E0 in the current configuration, V/m */
  int electrode;          /* 0 none, 1 inner electrode, 2 outer electrode   */
  double charge_density;  /* C/m^2 per current area on the electrode (signed:
                             the charge of that electrode); 0 off electrodes */
} hfdea_point_values;

/*   m        in   the axisymmetric model
 *   x        in   its state
 *   element  in   0 .. n_elements-1 (e = er + nr ez)
 *   local    in   0 .. 8
 *   out      out  the values
 * Returns HFDEA_OK, HFDEA_ERR_PHYSICS (inverted element) or HFDEA_ERR_INTERNAL. */
int hfdea_model_axisymmetric_point(hfdea_model *m, const double *x, int element, int local,
                                   hfdea_point_values *out);

#endif
