/* ParaView output: the axisymmetric section as a VTK XML UnstructuredGrid
 * (.vtu, plain ASCII) and a .pvd collection of the snapshots of a run.
 * Both files are written atomically (temporary file, then rename), so a run
 * killed between snapshots leaves valid files behind. */
#ifndef HFDEA_VTK_H
#define HFDEA_VTK_H

#include "hfdea/scenario.h"
#include "model/model.h"

/* VTK cell types: the 9-node biquadratic quadrilateral of the section and
 * the 8-node hexahedron of the revolved body. */
enum { HFDEA_VTK_BIQUADRATIC_QUAD = 28, HFDEA_VTK_HEXAHEDRON = 12 };

/* Angular segments of a revolved body (output.revolve). */
enum { HFDEA_VTK_MIN_SEGMENTS = 3, HFDEA_VTK_MAX_SEGMENTS = 360 };

/* Write the r-z section of the axisymmetric model at state `x` to `path`.
 * Points are (r, z, 0) in the current configuration (R + u_r, Z + u_z), m;
 * one VTK_BIQUADRATIC_QUAD per element (4 corners counter-clockwise, the
 * mid-edge nodes of edges 0-1, 1-2, 2-3, 3-0, then the centre).  Point data,
 * SI:
 *   displacement            (u_r, u_z, 0) m
 *   potential               V
 *   pressure                Pa: the Q1 pressure at the corners, interpolated
 *                           bilinearly at the other nodes
 *   electric_field          (e_r, e_z, 0) V/m: the true field F^-T E0 in the
 *                           current configuration
 *   electric_field_magnitude  |e| V/m
 *   hoop_stretch            λθ = r/R
 *   axial_stretch           λz = |F e_Z|, stretch of the reference axial fibre
 *   radial_stretch          λr = |F e_R|, stretch of the reference radial fibre
 *   surface_charge_density  C/m^2 per current area, the charge of the electrode
 *                           (positive on the inner electrode at positive
 *                           voltage, negative on the outer one); 0 at every node
 *                           off the inner and outer electrode surfaces
 *   reference_position      (R, Z, 0) m
 * The gradient quantities (field, stretches, charge) are the Q2 gradient
 * evaluated at the node in every element that holds it, averaged over those
 * elements.  Field data "TimeValue" is `time` (s).
 *   path  in  file to write (its directory must exist)
 *   s     in  the scenario the model was built from (mesh size, model type)
 *   m     in  the axisymmetric model
 *   x     in  its state (the model's non-dimensional unknowns)
 *   time  in  time (s) or load parameter of the snapshot
 * Returns HFDEA_OK; HFDEA_ERR_UNSUPPORTED for a model other than
 * axisymmetric; HFDEA_ERR_INPUT if the model does not match the scenario's
 * mesh; HFDEA_ERR_MEMORY or HFDEA_ERR_IO. */
int hfdea_vtk_write_section(const char *path, const hfdea_scenario *s, hfdea_model *m,
                            const double *x, double time);

/* The same point data on the body revolved about the axis in `segments`
 * equal angular steps: point P is node P mod N (N nodes of the section) at
 * θ = 2π (P div N) / segments, and vectors (displacement, electric_field,
 * reference_position, the points) are rotated into (x, y, z) =
 * (v_r cos θ, v_r sin θ, v_z).  Each 9-node element is split into its 2 x 2
 * bilinear sub-quads and each sub-quad swept over one segment is a
 * VTK_HEXAHEDRON, so there are 4 x elements x segments cells.
 *   segments  in  HFDEA_VTK_MIN_SEGMENTS .. HFDEA_VTK_MAX_SEGMENTS
 * Other arguments and returns as hfdea_vtk_write_section (HFDEA_ERR_INPUT
 * also for a segment count out of range). */
int hfdea_vtk_write_revolved(const char *path, const hfdea_scenario *s, hfdea_model *m,
                             const double *x, double time, int segments);

/* Write a ParaView collection listing `n` datasets to `path`.
 *   times  in  n time values (s)
 *   files  in  n file names, relative to the directory of `path`
 * Rewrite it after every snapshot: each version is a complete collection.
 * Returns HFDEA_OK, HFDEA_ERR_INPUT (NULL arrays with n > 0, n < 0, a
 * non-finite time) or HFDEA_ERR_IO. */
int hfdea_pvd_write(const char *path, const double *times, const char *const *files, int n);

#endif
