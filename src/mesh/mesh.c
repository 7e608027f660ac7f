/* Structured, optionally graded Q2 mesh of the wall. */
#include "mesh/mesh.h"

#include <math.h>
#include <stdlib.h>

#include "core/constants.h"
#include "hfdea/status.h"

const int hfdea_q1_corner_of[HFDEA_Q1_NODES] = {0, 2, 6, 8};

/* Axial element boundaries: sizes vary smoothly from `grading` (ends) to 1
 * (middle) times a common factor, symmetric about mid-length. */
static void axial_boundaries(int nz, double L, double grading, double *zb) {
  double total = 0.0;
  zb[0] = 0.0;
  for (int k = 0; k < nz; k++) {
    const double s = (k + 0.5) / nz;
    total += grading + (1.0 - grading) * sin(HFDEA_PI * s);
    zb[k + 1] = total;
  }
  for (int k = 0; k <= nz; k++) zb[k] *= L / total;
  zb[nz] = L;
}

int hfdea_mesh_create(double A, double B, double L, int nr, int nz, double axial_grading,
                      hfdea_mesh **out) {
  *out = NULL;
  if (!(A > 0.0 && B > A && L > 0.0) || nr < 1 || nz < 1 ||
      !(axial_grading > 0.0 && axial_grading <= 1.0))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "invalid mesh request (A=%g B=%g L=%g nr=%d nz=%d grading=%g)",
                A, B, L, nr, nz, axial_grading);
  hfdea_mesh *m = calloc(1, sizeof *m);
  if (!m) HFDEA_ERROR(HFDEA_ERR_MEMORY, "mesh");
  m->nr = nr;
  m->nz = nz;
  m->nodes_r = 2 * nr + 1;
  m->nodes_z = 2 * nz + 1;
  m->n_nodes = m->nodes_r * m->nodes_z;
  m->n_elements = nr * nz;
  m->R = malloc(sizeof(double) * m->n_nodes);
  m->Z = malloc(sizeof(double) * m->n_nodes);
  m->conn = malloc(sizeof(*m->conn) * m->n_elements);
  m->pressure_node = malloc(sizeof(int) * m->n_nodes);
  double *zb = malloc(sizeof(double) * (nz + 1));
  if (!m->R || !m->Z || !m->conn || !m->pressure_node || !zb) {
    free(zb);
    hfdea_mesh_free(&m);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "mesh arrays for %d nodes", 2 * nr + 1);
  }
  axial_boundaries(nz, L, axial_grading, zb);
  for (int j = 0; j < m->nodes_z; j++) {
    const double z = (j % 2 == 0) ? zb[j / 2] : 0.5 * (zb[j / 2] + zb[j / 2 + 1]);
    for (int i = 0; i < m->nodes_r; i++) {
      const int n = hfdea_mesh_node(m, i, j);
      m->R[n] = A + (B - A) * i / (double)(m->nodes_r - 1);
      m->Z[n] = z;
    }
  }
  /* Exact end values: no round-off at the boundaries the constraints use. */
  for (int j = 0; j < m->nodes_z; j++) {
    m->R[hfdea_mesh_node(m, 0, j)] = A;
    m->R[hfdea_mesh_node(m, m->nodes_r - 1, j)] = B;
  }
  free(zb);
  m->n_pressure = 0;
  for (int j = 0; j < m->nodes_z; j++)
    for (int i = 0; i < m->nodes_r; i++)
      m->pressure_node[hfdea_mesh_node(m, i, j)] =
          (i % 2 == 0 && j % 2 == 0) ? m->n_pressure++ : -1;
  for (int ez = 0; ez < nz; ez++)
    for (int er = 0; er < nr; er++) {
      const int e = er + nr * ez;
      for (int kz = 0; kz < 3; kz++)
        for (int kr = 0; kr < 3; kr++)
          m->conn[e][kr + 3 * kz] = hfdea_mesh_node(m, 2 * er + kr, 2 * ez + kz);
    }
  *out = m;
  return HFDEA_OK;
}

void hfdea_mesh_distort(hfdea_mesh *m, double amplitude) {
  const double A = m->R[0], B = m->R[m->nodes_r - 1];
  const double L = m->Z[m->n_nodes - 1];
  const double hr = (B - A) / m->nr, hz = L / m->nz;
  for (int j = 1; j < m->nodes_z - 1; j++)
    for (int i = 1; i < m->nodes_r - 1; i++) {
      const int n = hfdea_mesh_node(m, i, j);
      const double s = (m->R[n] - A) / (B - A), t = m->Z[n] / L;
      m->R[n] += amplitude * hr * sin(2.0 * HFDEA_PI * t) * sin(HFDEA_PI * s) * (1.0 + 0.5 * s);
      m->Z[n] += amplitude * hz * sin(HFDEA_PI * s) * cos(3.0 * HFDEA_PI * t) * sin(HFDEA_PI * t);
    }
}

void hfdea_mesh_free(hfdea_mesh **pm) {
  if (!pm || !*pm) return;
  hfdea_mesh *m = *pm;
  free(m->R);
  free(m->Z);
  free(m->conn);
  free(m->pressure_node);
  free(m);
  *pm = NULL;
}
