/* ParaView output: the axisymmetric section as a VTK XML UnstructuredGrid
 * (.vtu, plain ASCII) and a .pvd collection of the snapshots of a run.
 * Both files are written atomically (temporary file, then rename), so a run
 * killed between snapshots leaves valid files behind. */
#ifndef HFDEA_VTK_H
#define HFDEA_VTK_H

#include "hfdea/scenario.h"
#include "model/model.h"

/* VTK cell type of the 9-node biquadratic quadrilateral. */
enum { HFDEA_VTK_BIQUADRATIC_QUAD = 28 };

/* Write the r-z section of the axisymmetric model at state `x` to `path`.
 * Points are (r, z, 0) in the current configuration (R + u_r, Z + u_z), m;
 * one VTK_BIQUADRATIC_QUAD per element (4 corners counter-clockwise, the
 * mid-edge nodes of edges 0-1, 1-2, 2-3, 3-0, then the centre).  Point data,
 * SI: "displacement" (u_r, u_z, 0) m, "potential" V, "pressure" Pa (the Q1
 * pressure at the corners, interpolated bilinearly at the other nodes) and
 * "reference_position" (R, Z, 0) m.  Field data "TimeValue" is `time` (s).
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

/* Write a ParaView collection listing `n` datasets to `path`.
 *   times  in  n time values (s)
 *   files  in  n file names, relative to the directory of `path`
 * Rewrite it after every snapshot: each version is a complete collection.
 * Returns HFDEA_OK, HFDEA_ERR_INPUT (NULL arrays with n > 0, n < 0, a
 * non-finite time) or HFDEA_ERR_IO. */
int hfdea_pvd_write(const char *path, const double *times, const char *const *files, int n);

#endif
