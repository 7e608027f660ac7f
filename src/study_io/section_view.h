/* What section.png shows, computed apart from the drawing so that it can be
 * checked against a hand computation (tests/study/test_section_view.c).
 *
 * Positions: the reference (the loaded 0 V state, strains' reference) is
 * drawn where it is, x_ref = X + u_ref; the shown state is drawn as
 * x_ref + s (x - x_ref): only the voltage-induced displacement is scaled,
 * by s = output.section_scale (1: true positions).  Both in m.  Where s
 * would turn the picture inside out (large strains near pull-in: a wall
 * thinned by 30 % drawn 5 times thinned is gone), it is lowered to the
 * largest value that leaves every drawn wall thickness and element length at
 * least a quarter of its reference value, and the legend says so.
 *
 * Where the 2-D model matters: the outer electrode covers the outer-surface
 * nodes whose mesh position Z lies in electrodes.outer_coverage x L0 (the
 * rule the model fixes their potential by); a clamped end holds its row of
 * nodes.  Each clamped end and each electrode edge inside the length gets a
 * zoom at true aspect of about ZOOM_WALLS wall thicknesses (features closer
 * than that share one); a uniform fiber (sliding ends, full electrode) gets
 * one zoom at mid-length.  In a zoom the shown state is shifted along z so
 * that the feature's material point sits at its reference position (the
 * weight's end moves by millimetres, the wall by micrometres): the caption
 * says by how much. */
#ifndef HFDEA_STUDY_IO_SECTION_VIEW_H
#define HFDEA_STUDY_IO_SECTION_VIEW_H

#include "output/plot.h"

/* Nodal values of the structured mesh, node (i, j) at i + nodes_r j, SI. */
typedef struct hfdea_section_nodes {
  int nodes_r, nodes_z;
  const double *R, *Z;           /* mesh (unloaded) positions, m; Z from 0 to L0 */
  const double *ur_ref, *uz_ref; /* displacement of the reference state, m       */
  const double *ur, *uz;         /* displacement of the shown state, m           */
  const double *phi;             /* potential of the shown state, V              */
} hfdea_section_nodes;

/* What the scenario says about the picture. */
typedef struct hfdea_section_setup {
  double length;                 /* L0, m                                        */
  double wall;                   /* wall thickness, m (the size of a zoom)       */
  double coverage[2];            /* electrodes.outer_coverage, fractions of L0   */
  int clamped_bottom, clamped_top;
  double scale;                  /* output.section_scale (> 0)                   */
  double voltage;                /* V of the shown state (named in the legend)   */
  const char *title;
} hfdea_section_setup;

typedef struct hfdea_section_view {
  hfdea_plot_section_spec spec;  /* for hfdea_plot_section; points into the view */
  double scale;                  /* the scale drawn at (<= the setup's)           */
  double *block;                 /* r, z, r_ref, z_ref, value (owned)             */
  char state_text[256], ref_text[128], captions[HFDEA_PLOT_SECTION_MAX_ZOOMS][768];
} hfdea_section_view;

/* Fill `v` (hfdea_section_view_release) from the nodes and the setup.
 * HFDEA_ERR_INTERNAL for a grid under 2 x 2 or a scale <= 0 (the scenario
 * checks both), HFDEA_ERR_MEMORY. */
int hfdea_section_view_build(const hfdea_section_nodes *n, const hfdea_section_setup *setup,
                             hfdea_section_view *v);
void hfdea_section_view_release(hfdea_section_view *v);

#endif
