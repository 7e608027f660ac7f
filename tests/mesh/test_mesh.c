/* The structured wall mesh (src/mesh): counts, numbering and connectivity,
 * exact boundaries, element sizes that tile the wall (their areas sum to
 * (B - A) L), affine Q2 elements (mid nodes at the midpoints), the axial
 * grading law (symmetric, the given end-to-middle ratio up to the smooth
 * profile, uniform at grading 1), distortion that keeps the boundary, and
 * refusals of bad requests. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "core/constants.h"
#include "hfdea/status.h"
#include "mesh/mesh.h"
#include "workdir.h"

#define A_IN 1.5   /* inner radius (any unit) */
#define B_OUT 2.5  /* outer radius            */
#define LENGTH 40.0
#define TOL 1e-12  /* relative, round-off of sums of a few hundred terms */

/* Axial size of element row ez (corner z of its top minus its bottom). */
static double row_size(const hfdea_mesh *m, int ez) {
  const int e = m->nr * ez; /* its first element */
  return m->Z[m->conn[e][6]] - m->Z[m->conn[e][0]];
}

static void test_counts_and_tiling(int nr, int nz, double grading) {
  hfdea_mesh *m = NULL;
  CHECK(hfdea_mesh_create(A_IN, B_OUT, LENGTH, nr, nz, grading, &m) == HFDEA_OK);
  if (!m) return;
  CHECK(m->n_nodes == (2 * nr + 1) * (2 * nz + 1));
  CHECK(m->n_elements == nr * nz);
  CHECK(m->n_pressure == (nr + 1) * (nz + 1));
  /* every node belongs to an element; corners (and only they) carry pressure */
  int *used = calloc((size_t)m->n_nodes, sizeof *used);
  double area = 0.0;
  for (int e = 0; e < m->n_elements; e++) {
    const int *c = m->conn[e];
    for (int k = 0; k < HFDEA_Q2_NODES; k++) used[c[k]]++;
    for (int q = 0; q < HFDEA_Q1_NODES; q++)
      CHECK(m->pressure_node[c[hfdea_q1_corner_of[q]]] >= 0);
    CHECK(m->pressure_node[c[4]] < 0); /* the centre node */
    /* affine element: every mid node is the midpoint of its two corners */
    CHECK_CLOSE(m->R[c[1]], 0.5 * (m->R[c[0]] + m->R[c[2]]), TOL * B_OUT);
    CHECK_CLOSE(m->Z[c[3]], 0.5 * (m->Z[c[0]] + m->Z[c[6]]), TOL * LENGTH);
    CHECK_CLOSE(m->R[c[4]], 0.5 * (m->R[c[3]] + m->R[c[5]]), TOL * B_OUT);
    CHECK_CLOSE(m->Z[c[4]], 0.5 * (m->Z[c[1]] + m->Z[c[7]]), TOL * LENGTH);
    area += (m->R[c[2]] - m->R[c[0]]) * (m->Z[c[6]] - m->Z[c[0]]);
  }
  for (int n = 0; n < m->n_nodes; n++) CHECK(used[n] >= 1);
  free(used);
  CHECK_REL(area, (B_OUT - A_IN) * LENGTH, TOL, 1.0);
  /* the boundaries are exact (the constraints compare them with ==) */
  for (int j = 0; j < m->nodes_z; j++) {
    CHECK(m->R[hfdea_mesh_node(m, 0, j)] == A_IN);
    CHECK(m->R[hfdea_mesh_node(m, m->nodes_r - 1, j)] == B_OUT);
  }
  for (int i = 0; i < m->nodes_r; i++) {
    CHECK(m->Z[hfdea_mesh_node(m, i, 0)] == 0.0);
    CHECK(m->Z[hfdea_mesh_node(m, i, m->nodes_z - 1)] == LENGTH);
  }
  /* grading: sizes symmetric about mid-length, growing towards the middle,
   * in proportion to grading + (1 - grading) sin(pi (k + 1/2) / nz) */
  for (int k = 0; k < nz; k++) {
    CHECK_REL(row_size(m, k), row_size(m, nz - 1 - k), 1e-9, LENGTH / nz);
    const double want = grading + (1.0 - grading) * sin(HFDEA_PI * (k + 0.5) / nz);
    const double want0 = grading + (1.0 - grading) * sin(HFDEA_PI * 0.5 / nz);
    CHECK_REL(row_size(m, k) / row_size(m, 0), want / want0, 1e-9, 1.0);
    if (2 * k + 1 < nz) CHECK(row_size(m, k + 1) >= row_size(m, k) * (1.0 - 1e-12));
  }
  hfdea_mesh_free(&m);
  CHECK(m == NULL);
}

static void test_distort_keeps_boundary(void) {
  hfdea_mesh *m = NULL, *ref = NULL;
  CHECK(hfdea_mesh_create(A_IN, B_OUT, LENGTH, 3, 8, 0.5, &m) == HFDEA_OK);
  CHECK(hfdea_mesh_create(A_IN, B_OUT, LENGTH, 3, 8, 0.5, &ref) == HFDEA_OK);
  if (!m || !ref) return;
  hfdea_mesh_distort(m, 0.2);
  int moved = 0;
  for (int j = 0; j < m->nodes_z; j++)
    for (int i = 0; i < m->nodes_r; i++) {
      const int n = hfdea_mesh_node(m, i, j);
      const int on_r = i == 0 || i == m->nodes_r - 1, on_z = j == 0 || j == m->nodes_z - 1;
      if (on_r) CHECK(m->R[n] == ref->R[n]);
      if (on_z) CHECK(m->Z[n] == ref->Z[n]);
      moved += !on_r && !on_z && (m->R[n] != ref->R[n] || m->Z[n] != ref->Z[n]);
    }
  CHECK(moved > 0); /* the interior did move */
  hfdea_mesh_free(&m);
  hfdea_mesh_free(&ref);
}

static void test_refusals(void) {
  hfdea_mesh *m = NULL;
  CHECK(hfdea_mesh_create(B_OUT, A_IN, LENGTH, 2, 2, 1.0, &m) == HFDEA_ERR_INPUT && !m);
  CHECK(hfdea_mesh_create(A_IN, B_OUT, 0.0, 2, 2, 1.0, &m) == HFDEA_ERR_INPUT && !m);
  CHECK(hfdea_mesh_create(A_IN, B_OUT, LENGTH, 0, 2, 1.0, &m) == HFDEA_ERR_INPUT && !m);
  CHECK(hfdea_mesh_create(A_IN, B_OUT, LENGTH, 2, 2, 0.0, &m) == HFDEA_ERR_INPUT && !m);
  CHECK(hfdea_mesh_create(A_IN, B_OUT, LENGTH, 2, 2, 1.5, &m) == HFDEA_ERR_INPUT && !m);
  hfdea_error_clear();
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  test_counts_and_tiling(1, 1, 1.0);
  test_counts_and_tiling(2, 7, 1.0);
  test_counts_and_tiling(4, 12, 0.3);
  test_counts_and_tiling(3, 9, 0.05);
  test_distort_keeps_boundary();
  test_refusals();
  CHECK_DONE();
}
