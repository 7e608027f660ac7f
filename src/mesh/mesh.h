/* Structured r-z mesh of the fiber wall: nr x nz biquadratic (9-node)
 * quadrilaterals on [A, B] x [0, L0], with Q1 pressure nodes at the element
 * corners.  Coordinates are in whatever unit the caller gives (the models
 * use the wall thickness).  Nodes are numbered row by row from the bottom:
 * node(i, j) = i + (2 nr + 1) j, i radial, j axial. */
#ifndef HFDEA_MESH_H
#define HFDEA_MESH_H

enum { HFDEA_Q2_NODES = 9, HFDEA_Q1_NODES = 4 };

typedef struct hfdea_mesh {
  int nr, nz;          /* elements in r and z                         */
  int nodes_r;         /* 2 nr + 1                                    */
  int nodes_z;         /* 2 nz + 1                                    */
  int n_nodes;
  double *R, *Z;       /* reference coordinates of each node          */
  int n_elements;      /* nr nz, element e = er + nr ez                */
  int (*conn)[HFDEA_Q2_NODES]; /* local node k = kr + 3 kz -> global node */
  int *pressure_node;  /* node -> index among corner nodes, or -1      */
  int n_pressure;      /* corner nodes: (nr + 1)(nz + 1)               */
} hfdea_mesh;

/* Local Q2 nodes that carry the Q1 pressure, in Q1 order (ξ, η) = (-,-),(+,-),(-,+),(+,+). */
extern const int hfdea_q1_corner_of[HFDEA_Q1_NODES];

/* Build the mesh.
 *   A, B          in   inner and outer radius (A < B)
 *   L             in   length
 *   nr, nz        in   element counts (>= 1)
 *   axial_grading in   size of the end elements relative to the middle ones, (0, 1]
 *   out           out  the mesh (hfdea_mesh_free)
 * Returns HFDEA_OK, HFDEA_ERR_INPUT or HFDEA_ERR_MEMORY. */
int hfdea_mesh_create(double A, double B, double L, int nr, int nz, double axial_grading,
                      hfdea_mesh **out);

/* Move the interior nodes by a smooth field of relative size `amplitude`
 * (boundaries stay straight): elements become curved and non-rectangular.
 * For verification tests only. */
void hfdea_mesh_distort(hfdea_mesh *m, double amplitude);

void hfdea_mesh_free(hfdea_mesh **m);

static inline int hfdea_mesh_node(const hfdea_mesh *m, int i, int j) { return i + m->nodes_r * j; }

#endif
