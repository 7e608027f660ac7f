/* The axisymmetric (r, z) finite-element model of the fiber wall.
 *
 * Unknowns per node: u_r, u_z, φ (Q2), and p at element corners (Q1); then
 * the global w (bottom cap displacement, all bottom u_z tied to it), V_e
 * (inner electrode potential, all inner φ tied to it) and, for a sealed core,
 * the lumen pressure P (Lagrange multiplier of the bore volume).
 * Fixed dofs (top u_z, clamped u_r, outer-electrode φ) are eliminated; all
 * their values are zero.  Everything is non-dimensional (see model.h).
 *
 * Assembly allocates nothing: the element-to-slot map, the Gauss-point shape
 * data and the work arrays are built once in axisymmetric_create().
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "fem/csc_pattern.h"
#include "fem/visco_qp.h"
#include "fem/wall_element.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "mesh/mesh.h"
#include "model/model.h"
#include "model/axisymmetric_impl.h"
#include "model/model_impl.h"
#include "model/section.h"

/* Relative tolerance for locating nodes on the electrode coverage (1). */
#define COVERAGE_TOL 1e-9


/* ---- edges of the sealed bore: G = ½ ∫ r² dz along R = A --------------- */

double hfdea_axi_bore_edge(double A, const double Z[3], const double ue[EDGE_NLOC],
                           double re[EDGE_NLOC], double Ke[EDGE_NLOC * EDGE_NLOC]) {
  const double P = ue[6];
  double G = 0.0;
  if (re) memset(re, 0, sizeof(double) * EDGE_NLOC);
  if (Ke) memset(Ke, 0, sizeof(double) * EDGE_NLOC * EDGE_NLOC);
  for (int g = 0; g < HFDEA_GAUSS_1D; g++) {
    double N[3], dN[3];
    hfdea_shape_q2_1d(hfdea_gauss3_x[g], N, dN);
    const double wq = hfdea_gauss3_w[g];
    double r = 0, zeta = 0;
    for (int k = 0; k < 3; k++) {
      r += N[k] * (A + ue[k]);
      zeta += dN[k] * (Z[k] + ue[3 + k]);
    }
    G += wq * 0.5 * r * r * zeta;
    double dG[6];
    for (int k = 0; k < 3; k++) {
      dG[k] = wq * r * N[k] * zeta;
      dG[3 + k] = wq * 0.5 * r * r * dN[k];
    }
    if (re) {
      for (int k = 0; k < 6; k++) re[k] -= P * dG[k];
    }
    if (Ke) {
      for (int k = 0; k < 6; k++) {
        Ke[k * EDGE_NLOC + 6] -= dG[k];
        Ke[6 * EDGE_NLOC + k] -= dG[k];
      }
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
          Ke[a * EDGE_NLOC + b] -= P * wq * N[a] * N[b] * zeta;
          const double rz = P * wq * r * N[a] * dN[b];
          Ke[a * EDGE_NLOC + 3 + b] -= rz;
          Ke[(3 + b) * EDGE_NLOC + a] -= rz;
        }
    }
  }
  return G;
}

/* The element at (x, xdot): with the wall's viscous rate terms when xdot
 * is given and the wall is damped (Ke: their derivative at cj), the static
 * element otherwise. */
static int element(axi_model *am, int e, const double *x, const double *xdot, double cj,
                   double *Ke) {
  gather(am->ldof[e], WALL_NLOC, x, am->ue);
  const hfdea_wall_damping damp = {am->base.bulk_damping_time, am->base.wall_damping_time};
  if (!xdot || (!(damp.tau_b > 0.0) && !(damp.tau_v > 0.0)))
    return hfdea_wall_element(&am->prm, am->qp[e], am->body_force, am->ue, am->re, Ke);
  double ue_dot[WALL_NLOC];
  gather(am->ldof[e], WALL_NLOC, xdot, ue_dot);
  return hfdea_wall_element_rate(&am->prm, am->qp[e], am->body_force, &damp, am->ue, ue_dot, cj,
                                 am->re, Ke);
}

/* Free residual: element and edge sums without the rows' load or
 * replacement terms, with the rate terms at xdot (NULL: static).  Also
 * returns the clamp reaction (scaled). */
static int assemble_free_residual(axi_model *am, const double *x, const double *xdot, double *r,
                                  double *clamp, double *bore_G) {
  const hfdea_mesh *mesh = am->mesh;
  memset(r, 0, sizeof(double) * (size_t)am->base.n);
  double reaction = 0.0;
  for (int e = 0; e < mesh->n_elements; e++) {
    const hfdea_index *ld = am->ldof[e];
    int rc = element(am, e, x, xdot, 0.0, NULL);
    if (rc != HFDEA_OK) return rc;
    for (int i = 0; i < WALL_NLOC; i++) {
      if (ld[i] >= 0) r[ld[i]] += am->re[i];
      else if (ld[i] == DOF_FIXED_TOP) reaction += am->re[i];
    }
  }
  double G = 0.0;
  if (am->sealed) {
    double ue[EDGE_NLOC], re[EDGE_NLOC];
    for (int k = 0; k < mesh->nz; k++) {
      gather(am->edof[k], EDGE_NLOC, x, ue);
      G += hfdea_axi_bore_edge(am->A, am->edge_Z[k], ue, re, NULL);
      for (int i = 0; i < EDGE_NLOC; i++)
        if (am->edof[k][i] >= 0) r[am->edof[k][i]] += re[i];
    }
  }
  if (clamp) *clamp = reaction;
  if (bore_G) *bore_G = G;
  return HFDEA_OK;
}

/* The residual r(x) (xdot NULL) or with the rate terms at xdot: the free
 * sums, then the rows of w, V_e and P get their loads or replacements. */
static int residual_at(hfdea_model *m, const double *x, const double *xdot, double *r) {
  axi_model *am = (axi_model *)m;
  double G;
  int rc = assemble_free_residual(am, x, xdot, r, NULL, &G);
  if (rc != HFDEA_OK) return rc;
  if (am->lines && !am->control.lines_open) hfdea_axi_lines_static_residual(am, x, r);
  const hfdea_index w = m->w_index, ve = m->ve_index;
  r[w] = am->control.length_control ? x[w] - am->w_target
                                    : r[w] + am->mass_force + am->liquid_weight;
  r[ve] = am->control.charge_control ? r[ve] + am->charge_load : x[ve] - am->ve_target;
  if (am->sealed) {
    const double P = x[am->p_index];
    r[am->p_index] = am->G0 - G - P * am->G0_over_K;
  }
  return HFDEA_OK;
}

static int axi_residual(hfdea_model *m, const double *x, double *r) {
  return residual_at(m, x, NULL, r);
}

static int axi_rate_residual(hfdea_model *m, const double *x, const double *xdot, double *r) {
  return residual_at(m, x, xdot, r);
}

/* The Jacobian ∂r/∂x (xdot NULL) or ∂r/∂x + cj ∂r/∂ẋ with the rate terms. */
static int jacobian_at(hfdea_model *m, const double *x, const double *xdot, double cj,
                       hfdea_index *colptr, hfdea_index *rowval, double *val) {
  axi_model *am = (axi_model *)m;
  const hfdea_mesh *mesh = am->mesh;
  const hfdea_csc_pattern *P = &am->pattern;
  memcpy(colptr, P->colptr, sizeof(hfdea_index) * (size_t)(P->n + 1));
  memcpy(rowval, P->rowval, sizeof(hfdea_index) * (size_t)P->nnz);
  memset(val, 0, sizeof(double) * (size_t)P->nnz);
  for (int e = 0; e < mesh->n_elements; e++) {
    int rc = element(am, e, x, xdot, cj, am->Ke);
    if (rc != HFDEA_OK) return rc;
    const hfdea_index *slot = am->slot + (size_t)e * WALL_NLOC * WALL_NLOC;
    for (int k = 0; k < WALL_NLOC * WALL_NLOC; k++)
      if (slot[k] >= 0) val[slot[k]] += am->Ke[k];
  }
  if (am->sealed) {
    double ue[EDGE_NLOC], Ke[EDGE_NLOC * EDGE_NLOC];
    for (int k = 0; k < mesh->nz; k++) {
      gather(am->edof[k], EDGE_NLOC, x, ue);
      hfdea_axi_bore_edge(am->A, am->edge_Z[k], ue, NULL, Ke);
      const hfdea_index *slot = am->edge_slot + (size_t)k * EDGE_NLOC * EDGE_NLOC;
      for (int i = 0; i < EDGE_NLOC * EDGE_NLOC; i++)
        if (slot[i] >= 0) val[slot[i]] += Ke[i];
    }
    hfdea_index d = hfdea_csc_slot(P, am->p_index, am->p_index);
    val[d] -= am->G0_over_K;
  }
  if (am->lines && !am->control.lines_open) hfdea_axi_lines_static_jacobian(am, val);
  if (am->control.length_control) {
    for (hfdea_index k = 0; k < am->n_w_row_slots; k++) val[am->w_row_slots[k]] = 0.0;
    val[am->w_diag_slot] = 1.0;
  }
  if (!am->control.charge_control) {
    for (hfdea_index k = 0; k < am->n_ve_row_slots; k++) val[am->ve_row_slots[k]] = 0.0;
    val[am->ve_diag_slot] = 1.0;
  }
  return HFDEA_OK;
}

static int axi_jacobian(hfdea_model *m, const double *x, hfdea_index *colptr,
                        hfdea_index *rowval, double *val) {
  return jacobian_at(m, x, NULL, 0.0, colptr, rowval, val);
}

static int axi_rate_jacobian(hfdea_model *m, const double *x, const double *xdot, double cj,
                             hfdea_index *colptr, hfdea_index *rowval, double *val) {
  return jacobian_at(m, x, xdot, cj, colptr, rowval, val);
}

static int axi_set_control(hfdea_model *m, const hfdea_control *c) {
  axi_model *am = (axi_model *)m;
  const double H = m->length_scale, mu0 = m->stress_scale, Vr = m->voltage_scale;
  am->control = *c;
  am->mass_force = c->hanging_mass * am->gravity / (HFDEA_TWO_PI * mu0 * H * H);
  am->w_target = am->L0 - c->length / H;
  am->ve_target = c->voltage / Vr;
  /* Q = -2π ε V_ref H r_ve  =>  the load term is Q / (2π ε V_ref H) */
  am->charge_load = c->charge / (HFDEA_TWO_PI * am->permittivity * Vr * H);
  return HFDEA_OK;
}

static void axi_reference_state(const hfdea_model *m, double *x) {
  memset(x, 0, sizeof(double) * (size_t)m->n);
}

/* Radial node positions at most (a tube start's pressures are per radius). */
enum { TUBE_MAX_RADIAL_NODES = 1025 };

/* Near a clamped end the wall cannot contract, and the long tube's radial
 * displacement is brought to the clamp's zero over this length (scaled: wall
 * thicknesses), mesh-independently.  Setting it in the end element alone
 * left a jump over one element: the start's residual grew as the axial
 * element shrank, and so did Newton's steps (8 x 2752 clamped: 39 Newton
 * steps and 4 factorizations, against 16 and 2 with the blend; 0.5, 1 and
 * 2 thicknesses gave 15-17 steps on 4 x 86 ... 8 x 2752, bench/README.md). */
#define CLAMP_BLEND_LENGTH 1.0

/* The factor on the tube's radial displacement at Z: 0 at a clamped end,
 * → 1 a few blend lengths from it; 1 where both ends slide. */
static double clamp_blend(int clamp_lo, int clamp_hi, double L0, double Z) {
  double f = 1.0;
  if (clamp_lo) f *= -expm1(-Z / CLAMP_BLEND_LENGTH);
  if (clamp_hi) f *= -expm1(-(L0 - Z) / CLAMP_BLEND_LENGTH);
  return f;
}

static void axi_tube_state(const hfdea_model *m, double lambda_z, double a, double voltage,
                           double *x) {
  const axi_model *am = (const axi_model *)m;
  const hfdea_mesh *mesh = am->mesh;
  const double H = m->length_scale, as = a / H, A = am->A, Bs = mesh->R[mesh->nodes_r - 1];
  const double b = sqrt(as * as + (Bs * Bs - A * A) / lambda_z);
  const double phi_in = voltage / m->voltage_scale;
  double Ri[TUBE_MAX_RADIAL_NODES], pi[TUBE_MAX_RADIAL_NODES];
  const int nr = mesh->nodes_r < TUBE_MAX_RADIAL_NODES ? mesh->nodes_r : TUBE_MAX_RADIAL_NODES;
  for (int i = 0; i < nr; i++) Ri[i] = mesh->R[hfdea_mesh_node(mesh, i, 0)];
  hfdea_tube_pressures(&am->prm, lambda_z, A, as, Bs, phi_in, nr, Ri, pi);
  memset(x, 0, sizeof(double) * (size_t)m->n);
  const int clamp_lo = am->node_dof[hfdea_mesh_node(mesh, mesh->nodes_r - 1, 0)][0] == DOF_FIXED;
  const int clamp_hi =
      am->node_dof[hfdea_mesh_node(mesh, mesh->nodes_r - 1, mesh->nodes_z - 1)][0] == DOF_FIXED;
  for (int j = 0; j < mesh->nodes_z; j++)
    for (int i = 0; i < mesh->nodes_r; i++) {
      const int nd = hfdea_mesh_node(mesh, i, j);
      const double R = mesh->R[nd], Z = mesh->Z[nd];
      const double r = sqrt(as * as + (R * R - A * A) / lambda_z);
      const hfdea_index *d = am->node_dof[nd];
      if (d[0] >= 0) x[d[0]] = clamp_blend(clamp_lo, clamp_hi, am->L0, Z) * (r - R);
      if (d[1] >= 0) x[d[1]] = (lambda_z - 1.0) * (Z - am->L0);
      if (d[2] >= 0) x[d[2]] = phi_in * log(b / r) / log(b / as);
      if (d[3] >= 0) x[d[3]] = i < nr ? pi[i] : 0.0;
    }
  x[m->w_index] = am->L0 * (1.0 - lambda_z);
  x[m->ve_index] = phi_in;
}

static void axi_destroy(hfdea_model *m) {
  axi_model *am = (axi_model *)m;
  hfdea_mesh_free(&am->mesh);
  free(am->qp);
  free(am->ldof);
  free(am->slot);
  free(am->node_dof);
  free(am->w_row_slots);
  free(am->ve_row_slots);
  free(am->edof);
  free(am->edge_Z);
  free(am->edge_slot);
  hfdea_axi_observe_release(am);
  hfdea_axi_lines_release(am);
  free(am->is_disp);
  free(am->mass_row);
  free(am->mass_col);
  free(am->mass_val);
  free(am->int_row);
  free(am->int_col);
  free(m->unknown_scale);
  free(m->is_potential);
  hfdea_csc_pattern_release(&am->pattern);
  free(am);
}

static int axi_dynamics(hfdea_model *m, hfdea_dynamics *d);
static int axi_internal_relaxed(hfdea_model *m, const double *x, double *A);
static int axi_internal_eval(hfdea_model *m, const double *x, const double *A, double *r,
                             double *gA, double *jac);

static int axi_internal_reactions(hfdea_model *m, const double *x, const double *A,
                                  double *clamp_force, double *hold_force);
static int axi_reaction_internal(const hfdea_model *m, hfdea_index lo[], hfdea_index hi[]);
static int axi_energy(hfdea_model *m, const double *x, double *potential);
static int axi_internal_energy(hfdea_model *m, const double *x, const double *A,
                               double *stored, double *dissipation);

static const hfdea_model_ops axi_ops = {
    .name = "axisymmetric",
    .set_control = axi_set_control,
    .reference_state = axi_reference_state,
    .tube_state = axi_tube_state,
    .residual = axi_residual,
    .jacobian = axi_jacobian,
    .observe = hfdea_axi_observe,
    .charge = hfdea_axi_charge,
    .dynamics = axi_dynamics,
    .internal_relaxed = axi_internal_relaxed,
    .internal_eval = axi_internal_eval,
    .rate_residual = axi_rate_residual,
    .rate_jacobian = axi_rate_jacobian,
    .energy = axi_energy,
    .internal_energy = axi_internal_energy,
    .internal_charge = hfdea_axi_internal_charge,
    .internal_reactions = axi_internal_reactions,
    .reaction_internal = axi_reaction_internal,
    .destroy = axi_destroy,
};

/* Slots of one row (scan of the pattern: done once). */
static int row_slots(const hfdea_csc_pattern *P, hfdea_index row, hfdea_index **slots,
                     hfdea_index *count) {
  hfdea_index n = 0;
  for (hfdea_index j = 0; j < P->n; j++)
    if (hfdea_csc_slot(P, row, j) >= 0) n++;
  *slots = malloc(sizeof(hfdea_index) * (size_t)(n ? n : 1));
  if (!*slots) HFDEA_ERROR(HFDEA_ERR_MEMORY, "row slots");
  *count = 0;
  for (hfdea_index j = 0; j < P->n; j++) {
    hfdea_index s = hfdea_csc_slot(P, row, j);
    if (s >= 0) (*slots)[(*count)++] = s;
  }
  return HFDEA_OK;
}

/* The node row where the radial strains and charge densities are read: the
 * one nearest the middle of the outer electrode (mid-length for a full or
 * centred one).  Mid-length itself would be bare wall, or an electrode's
 * singular edge, when the electrode covers only one side. */
static int observation_row(const hfdea_mesh *mesh, const hfdea_electrodes *el) {
  const double target = 0.5 * (el->outer_coverage[0] + el->outer_coverage[1]) *
                        mesh->Z[hfdea_mesh_node(mesh, mesh->nodes_r - 1, mesh->nodes_z - 1)];
  int best = 0;
  for (int j = 1; j < mesh->nodes_z; j++) {
    const double Z = mesh->Z[hfdea_mesh_node(mesh, mesh->nodes_r - 1, j)];
    const double Zb = mesh->Z[hfdea_mesh_node(mesh, mesh->nodes_r - 1, best)];
    if (fabs(Z - target) < fabs(Zb - target) - 1e-12 * fabs(target)) best = j;
  }
  return best;
}

/* Number the dofs node by node: w and V_e tied, fixed dofs marked, the
 * electrode coverage of the outer surface from the scenario. */
static int axi_number_dofs(axi_model *am, const hfdea_scenario *s) {
  hfdea_mesh *mesh = am->mesh;
  const int top_row = mesh->nodes_z - 1;
  const double c0 = s->electrodes.outer_coverage[0] * am->L0;
  const double c1 = s->electrodes.outer_coverage[1] * am->L0;
  const double ctol = COVERAGE_TOL * am->L0;
  HFDEA_CALL(hfdea_axi_lines_setup(am, s)); /* resistive electrodes untie their nodes */
  am->node_dof = malloc(sizeof(*am->node_dof) * (size_t)mesh->n_nodes);
  if (!am->node_dof) HFDEA_ERROR(HFDEA_ERR_MEMORY, "dof map");
  hfdea_index n = 0;
  const hfdea_index TIE_W = -10, TIE_VE = -11; /* resolved after counting */
  for (int j = 0; j < mesh->nodes_z; j++)
    for (int i = 0; i < mesh->nodes_r; i++) {
      const int nd = hfdea_mesh_node(mesh, i, j);
      hfdea_index *d = am->node_dof[nd];
      const int bottom = j == 0, top = j == top_row;
      const int clamped = (bottom && s->ends.bottom == HFDEA_END_CLAMPED) ||
                          (top && s->ends.top == HFDEA_END_CLAMPED);
      d[0] = clamped ? DOF_FIXED : n++;
      d[1] = top ? DOF_FIXED_TOP : bottom ? TIE_W : n++;
      const double Z = mesh->Z[nd];
      if (hfdea_axi_line_untied(am, i, j)) d[2] = n++;
      else if (i == 0) d[2] = TIE_VE;
      else if (i == mesh->nodes_r - 1 && Z >= c0 - ctol && Z <= c1 + ctol) d[2] = DOF_FIXED;
      else d[2] = n++;
      d[3] = mesh->pressure_node[nd] >= 0 ? n++ : DOF_FIXED;
    }
  am->base.w_index = n++;
  am->base.ve_index = n++;
  if (am->sealed) am->p_index = n++;
  am->base.n = n;
  for (int nd = 0; nd < mesh->n_nodes; nd++)
    for (int f = 0; f < 4; f++) {
      if (am->node_dof[nd][f] == TIE_W) am->node_dof[nd][f] = am->base.w_index;
      if (am->node_dof[nd][f] == TIE_VE) am->node_dof[nd][f] = am->base.ve_index;
    }
  return hfdea_axi_lines_build(am);
}

/* Element dof lists, Gauss data and (sealed core) the edges along R = A. */
static int axi_element_data(axi_model *am) {
  hfdea_mesh *mesh = am->mesh;
  /* element dof lists and Gauss data */
  am->ldof = malloc(sizeof(*am->ldof) * (size_t)mesh->n_elements);
  am->qp = malloc(sizeof(*am->qp) * (size_t)mesh->n_elements);
  if (!am->ldof || !am->qp) HFDEA_ERROR(HFDEA_ERR_MEMORY, "element data");
  for (int e = 0; e < mesh->n_elements; e++) {
    double Rn[9], Zn[9];
    for (int k = 0; k < 9; k++) {
      const int nd = mesh->conn[e][k];
      Rn[k] = mesh->R[nd];
      Zn[k] = mesh->Z[nd];
      am->ldof[e][WALL_UR + k] = am->node_dof[nd][0];
      am->ldof[e][WALL_UZ + k] = am->node_dof[nd][1];
      am->ldof[e][WALL_PHI + k] = am->node_dof[nd][2];
    }
    for (int k = 0; k < HFDEA_Q1_NODES; k++)
      am->ldof[e][WALL_P + k] = am->node_dof[mesh->conn[e][hfdea_q1_corner_of[k]]][3];
    if (hfdea_wall_geometry(Rn, Zn, am->qp[e]) != HFDEA_OK)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "mesh element %d is inverted or degenerate", e);
  }
  /* sealed-core edges along R = A */
  if (am->sealed) {
    am->edof = malloc(sizeof(*am->edof) * (size_t)mesh->nz);
    am->edge_Z = malloc(sizeof(*am->edge_Z) * (size_t)mesh->nz);
    if (!am->edof || !am->edge_Z) HFDEA_ERROR(HFDEA_ERR_MEMORY, "edges");
    for (int k = 0; k < mesh->nz; k++) {
      for (int a = 0; a < 3; a++) {
        const int nd = hfdea_mesh_node(mesh, 0, 2 * k + a);
        am->edof[k][a] = am->node_dof[nd][0];
        am->edof[k][3 + a] = am->node_dof[nd][1] == DOF_FIXED_TOP ? DOF_FIXED
                                                                   : am->node_dof[nd][1];
        am->edge_Z[k][a] = mesh->Z[nd];
      }
      am->edof[k][6] = am->p_index;
    }
  }
  return HFDEA_OK;
}

/* The Jacobian pattern, the element-to-slot maps and the unknowns' scales. */
static int axi_pattern(axi_model *am) {
  hfdea_mesh *mesh = am->mesh;
  const hfdea_index n = am->base.n;
  hfdea_pair_list pairs;
  hfdea_pair_list_init(&pairs, n);
  int rc = hfdea_pair_list_reserve(
      &pairs, (size_t)mesh->n_elements * WALL_NLOC * WALL_NLOC +
                  (am->sealed ? (size_t)mesh->nz * EDGE_NLOC * EDGE_NLOC : 0) + 2);
  for (int e = 0; e < mesh->n_elements && rc == HFDEA_OK; e++)
    for (int i = 0; i < WALL_NLOC && rc == HFDEA_OK; i++)
      for (int j = 0; j < WALL_NLOC && rc == HFDEA_OK; j++)
        rc = hfdea_pair_list_add(&pairs, am->ldof[e][i], am->ldof[e][j]);
  for (int k = 0; am->sealed && k < mesh->nz && rc == HFDEA_OK; k++)
    for (int i = 0; i < EDGE_NLOC && rc == HFDEA_OK; i++)
      for (int j = 0; j < EDGE_NLOC && rc == HFDEA_OK; j++)
        rc = hfdea_pair_list_add(&pairs, am->edof[k][i], am->edof[k][j]);
  if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pairs, am->base.w_index, am->base.w_index);
  if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pairs, am->base.ve_index, am->base.ve_index);
  if (rc == HFDEA_OK) rc = hfdea_axi_lines_pairs(am, &pairs);
  if (rc == HFDEA_OK) rc = hfdea_csc_pattern_build(&pairs, &am->pattern);
  hfdea_pair_list_release(&pairs);
  HFDEA_CALL(rc);
  am->base.nnz = am->pattern.nnz;
  /* element-to-slot maps */
  const size_t per = (size_t)WALL_NLOC * WALL_NLOC;
  am->slot = malloc(sizeof(hfdea_index) * per * (size_t)mesh->n_elements);
  if (!am->slot) HFDEA_ERROR(HFDEA_ERR_MEMORY, "slot map");
  for (int e = 0; e < mesh->n_elements; e++)
    for (int i = 0; i < WALL_NLOC; i++)
      for (int j = 0; j < WALL_NLOC; j++)
        am->slot[e * per + (size_t)i * WALL_NLOC + j] =
            hfdea_csc_slot(&am->pattern, am->ldof[e][i], am->ldof[e][j]);
  if (am->sealed) {
    const size_t pe = (size_t)EDGE_NLOC * EDGE_NLOC;
    am->edge_slot = malloc(sizeof(hfdea_index) * pe * (size_t)mesh->nz);
    if (!am->edge_slot) HFDEA_ERROR(HFDEA_ERR_MEMORY, "edge slots");
    for (int k = 0; k < mesh->nz; k++)
      for (int i = 0; i < EDGE_NLOC; i++)
        for (int j = 0; j < EDGE_NLOC; j++)
          am->edge_slot[k * pe + (size_t)i * EDGE_NLOC + j] =
              hfdea_csc_slot(&am->pattern, am->edof[k][i], am->edof[k][j]);
  }
  HFDEA_CALL(row_slots(&am->pattern, am->base.w_index, &am->w_row_slots, &am->n_w_row_slots));
  HFDEA_CALL(row_slots(&am->pattern, am->base.ve_index, &am->ve_row_slots, &am->n_ve_row_slots));
  am->w_diag_slot = hfdea_csc_slot(&am->pattern, am->base.w_index, am->base.w_index);
  am->ve_diag_slot = hfdea_csc_slot(&am->pattern, am->base.ve_index, am->base.ve_index);
  HFDEA_CALL(hfdea_axi_lines_slots(am));
  am->base.unknown_scale = malloc(sizeof(double) * (size_t)n);
  am->base.is_potential = calloc((size_t)n, 1);
  if (!am->base.unknown_scale || !am->base.is_potential)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "work");
  for (hfdea_index k = 0; k < n; k++) am->base.unknown_scale[k] = 1.0;
  for (int nd = 0; nd < mesh->n_nodes; nd++)
    if (am->node_dof[nd][2] >= 0) am->base.is_potential[am->node_dof[nd][2]] = 1;
  return HFDEA_OK;
}

static int axi_build(axi_model *am, const hfdea_scenario *s) {
  HFDEA_CALL(axi_number_dofs(am, s));
  HFDEA_CALL(axi_element_data(am));
  return axi_pattern(am);
}

int hfdea_model_axisymmetric_create(const hfdea_scenario *s, hfdea_model **out) {
  *out = NULL;
  axi_model *am = calloc(1, sizeof *am);
  if (!am) HFDEA_ERROR(HFDEA_ERR_MEMORY, "axisymmetric model");
  am->base.ops = &axi_ops;
  int rc = hfdea_model_scales(s, &am->base);
  const double H = am->base.length_scale, mu0 = am->base.stress_scale;
  am->A = s->geometry.inner_radius / H;
  am->B = s->geometry.outer_radius / H;
  am->L0 = s->geometry.length / H;
  am->gravity = s->load.gravity;
  am->permittivity = HFDEA_EPSILON0 * hfdea_static_relative_permittivity(&s->material);
  hfdea_hyperelastic_scale(&s->material.hyperelastic, mu0, &am->prm.hyper);
  am->prm.bulk_modulus = s->material.bulk_modulus / mu0;
  am->prm.permittivity = 1.0;
  am->body_force = s->material.density * s->load.gravity * H / mu0;
  am->mass_density = s->material.density * H * H / mu0;
  am->hanging_mass_scale = 1.0 / (HFDEA_TWO_PI * mu0 * H);
  am->damping = s->load.mass_damping / (HFDEA_TWO_PI * mu0 * H);
  am->n_branches = s->material.n_branches;
  for (int k = 0; k < s->material.n_branches; k++) {
    am->branch_G[k] = s->material.branch[k].shear_modulus / mu0;
    am->branch_tau[k] = s->material.branch[k].relaxation_time;
  }
  hfdea_model_debye_terms(s, &am->debye);
  am->sealed = s->core.type == HFDEA_CORE_SEALED;
  if (am->sealed) {
    am->G0 = 0.5 * am->A * am->A * am->L0;
    am->G0_over_K = s->core.liquid_bulk_modulus > 0.0
                        ? am->G0 / (s->core.liquid_bulk_modulus / mu0) : 0.0;
    const double liquid_mass = s->core.liquid_density * HFDEA_PI *
                               s->geometry.inner_radius * s->geometry.inner_radius *
                               s->geometry.length;
    am->liquid_weight = liquid_mass * s->load.gravity / (HFDEA_TWO_PI * mu0 * H * H);
  }
  if (rc == HFDEA_OK)
    rc = hfdea_mesh_create(am->A, am->B, am->L0, s->mesh.radial_elements,
                           s->mesh.axial_elements, s->mesh.axial_grading, &am->mesh);
  if (rc == HFDEA_OK) am->mid_row = observation_row(am->mesh, &s->electrodes);
  if (rc == HFDEA_OK) rc = axi_build(am, s);
  if (rc == HFDEA_OK) rc = hfdea_axi_observe_setup(am);
  if (rc != HFDEA_OK) {
    axi_destroy(&am->base);
    HFDEA_CALL(rc);
  }
  *out = &am->base;
  return HFDEA_OK;
}

int hfdea_model_axisymmetric_distort(hfdea_model *m, double amplitude) {
  axi_model *am = (axi_model *)m;
  hfdea_mesh_distort(am->mesh, amplitude);
  for (int e = 0; e < am->mesh->n_elements; e++) {
    double Rn[9], Zn[9];
    for (int k = 0; k < 9; k++) {
      Rn[k] = am->mesh->R[am->mesh->conn[e][k]];
      Zn[k] = am->mesh->Z[am->mesh->conn[e][k]];
    }
    if (hfdea_wall_geometry(Rn, Zn, am->qp[e]) != HFDEA_OK)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "distortion %g inverts element %d", amplitude, e);
  }
  HFDEA_CALL(hfdea_axi_observe_setup(am));
  return HFDEA_OK;
}

int hfdea_model_axisymmetric_layout(const hfdea_model *m, hfdea_axi_layout *out) {
  if (m->ops != &axi_ops)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "the %s model has no axisymmetric mesh layout",
                m->ops->name);
  const axi_model *am = (const axi_model *)m;
  *out = (hfdea_axi_layout){.nr = am->mesh->nr, .nz = am->mesh->nz,
                            .nodes_r = am->mesh->nodes_r, .nodes_z = am->mesh->nodes_z,
                            .Z = am->mesh->Z, .node_dof = (const hfdea_index(*)[4])am->node_dof};
  return HFDEA_OK;
}

int hfdea_model_axisymmetric_node_count(const hfdea_model *m) {
  return ((const axi_model *)m)->mesh->n_nodes;
}

int hfdea_model_axisymmetric_nodal(const hfdea_model *m, const double *x, int node,
                                   hfdea_nodal_values *out) {
  const axi_model *am = (const axi_model *)m;
  const hfdea_mesh *mesh = am->mesh;
  if (node < 0 || node >= mesh->n_nodes) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "node %d", node);
  const double H = m->length_scale;
  const hfdea_index *d = am->node_dof[node];
  out->R = mesh->R[node] * H;
  out->Z = mesh->Z[node] * H;
  out->ur = (d[0] >= 0 ? x[d[0]] : 0.0) * H;
  out->uz = (d[1] >= 0 ? x[d[1]] : 0.0) * H;
  out->phi = (d[2] >= 0 ? x[d[2]] : 0.0) * m->voltage_scale;
  out->has_pressure = d[3] >= 0;
  out->p = (d[3] >= 0 ? x[d[3]] : 0.0) * m->stress_scale;
  return HFDEA_OK;
}

/* ---- dynamics ------------------------------------------------------------ */

/* Internal-variable index of (element, Gauss point, branch, component). */
static hfdea_index axi_aidx(const axi_model *am, int e, int g, int k, int c) {
  return (((hfdea_index)e * HFDEA_GAUSS_2D + g) * am->n_branches + k) * HFDEA_SYM4_N + c;
}

/* Pairs of one element: the uu block, then per (point, branch) uA, Au, AA. */
static hfdea_index axi_pairs_per_element(const axi_model *am) {
  return AXI_NU * AXI_NU +
         (hfdea_index)HFDEA_GAUSS_2D * am->n_branches * (2 * AXI_NU * HFDEA_SYM4_N + HFDEA_SYM4_N);
}

static int axi_build_dynamics(axi_model *am) {
  const hfdea_mesh *mesh = am->mesh;
  const hfdea_index n = am->base.n;
  am->is_disp = calloc((size_t)n, 1);
  const size_t nm = (size_t)mesh->n_elements * 2 * 81 + 1;
  am->mass_row = malloc(sizeof(hfdea_index) * nm);
  am->mass_col = malloc(sizeof(hfdea_index) * nm);
  am->mass_val = malloc(sizeof(double) * nm);
  if (!am->is_disp || !am->mass_row || !am->mass_col || !am->mass_val)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "mass matrix");
  for (int nd = 0; nd < mesh->n_nodes; nd++)
    for (int f = 0; f < 2; f++)
      if (am->node_dof[nd][f] >= 0) am->is_disp[am->node_dof[nd][f]] = 1;
  am->is_disp[am->base.w_index] = 1;
  /* consistent mass: the same scalar block for u_r and u_z */
  hfdea_index c = 0;
  for (int e = 0; e < mesh->n_elements; e++)
    for (int f = 0; f < 2; f++)
      for (int a = 0; a < 9; a++)
        for (int b = 0; b < 9; b++) {
          const hfdea_index i = am->ldof[e][(f ? WALL_UZ : WALL_UR) + a];
          const hfdea_index j = am->ldof[e][(f ? WALL_UZ : WALL_UR) + b];
          if (i < 0 || j < 0) continue;
          double v = 0;
          for (int g = 0; g < HFDEA_GAUSS_2D; g++)
            v += am->qp[e][g].weight * am->qp[e][g].N[a] * am->qp[e][g].N[b];
          am->mass_row[c] = i;
          am->mass_col[c] = j;
          am->mass_val[c++] = am->mass_density * v;
        }
  /* the last entry is the hanging mass on w (set from the control) */
  am->mass_row[c] = am->mass_col[c] = am->base.w_index;
  am->mass_val[c++] = 0.0;
  am->n_mass = c;
  /* internal variables and their Jacobian pairs: the branches', the terms' */
  am->n_int_branch = am->n_branches ? axi_aidx(am, mesh->n_elements, 0, 0, 0) : 0;
  am->line_int0 = hfdea_axi_pidx(am, mesh->n_elements, 0, 0, 0);
  am->n_int = am->line_int0 + am->n_line;
  const hfdea_index per = am->n_branches ? axi_pairs_per_element(am) : 0;
  const hfdea_index per_d = hfdea_axi_debye_pairs_per_element(am);
  am->n_pairs_branch = per * mesh->n_elements;
  am->line_pair0 = am->n_pairs_branch + per_d * mesh->n_elements;
  am->n_int_pairs = am->line_pair0 + hfdea_axi_lines_pair_count(am);
  if (!am->n_int) return HFDEA_OK;
  am->int_row = malloc(sizeof(hfdea_index) * (size_t)am->n_int_pairs);
  am->int_col = malloc(sizeof(hfdea_index) * (size_t)am->n_int_pairs);
  if (!am->int_row || !am->int_col) HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal pattern");
  hfdea_index udof[AXI_NU], a0[HFDEA_GAUSS_2D * HFDEA_MAX_BRANCHES];
  for (int e = 0; e < mesh->n_elements; e++) {
    for (int i = 0; i < AXI_NU; i++) udof[i] = am->ldof[e][axi_udof(i)];
    int q = 0;
    for (int g = 0; g < HFDEA_GAUSS_2D; g++)
      for (int k = 0; k < am->n_branches; k++) a0[q++] = n + axi_aidx(am, e, g, k, 0);
    if (q)
      hfdea_model_internal_pairs(udof, AXI_NU, a0, q, HFDEA_SYM4_N, am->int_row + per * e,
                                 am->int_col + per * e);
    const hfdea_index o = am->n_pairs_branch + per_d * e;
    if (per_d) hfdea_axi_debye_pairs(am, e, am->int_row + o, am->int_col + o);
  }
  hfdea_axi_lines_fill_pairs(am, am->int_row + am->line_pair0, am->int_col + am->line_pair0);
  return HFDEA_OK;
}

static int axi_dynamics(hfdea_model *m, hfdea_dynamics *d) {
  axi_model *am = (axi_model *)m;
  if (!am->is_disp) HFDEA_CALL(axi_build_dynamics(am));
  am->mass_val[am->n_mass - 1] = am->control.hanging_mass * am->hanging_mass_scale;
  *d = (hfdea_dynamics){.is_displacement = am->is_disp, .n_mass = am->n_mass,
                        .mass_row = am->mass_row, .mass_col = am->mass_col,
                        .mass_val = am->mass_val, .w_damping = am->damping,
                        .n_internal = am->n_int, .n_internal_pairs = am->n_int_pairs,
                        .internal_row = am->int_row, .internal_col = am->int_col,
                        .charged_internal = am->debye.n > 0,
                        .static_constraint = am->lines ? am->constraint : NULL,
                        .resistive_electrodes = am->lines,
                        .maxwell_branches = am->n_branches > 0};
  return HFDEA_OK;
}

static int axi_internal_relaxed(hfdea_model *m, const double *x, double *A) {
  axi_model *am = (axi_model *)m;
  for (int e = 0; e < am->mesh->n_elements; e++) {
    gather(am->ldof[e], WALL_NLOC, x, am->ue);
    for (int g = 0; g < HFDEA_GAUSS_2D; g++) {
      double pt[HFDEA_PT_NVAR];
      hfdea_wall_point_state(&am->qp[e][g], am->ue, pt, NULL);
      double cinv[HFDEA_SYM4_N];
      if (hfdea_maxwell_relaxed(pt, cinv) != HFDEA_OK)
        HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d in the initial state", e);
      for (int k = 0; k < am->n_branches; k++)
        for (int c = 0; c < HFDEA_SYM4_N; c++) A[axi_aidx(am, e, g, k, c)] = cinv[c];
    }
    if (am->debye.n && hfdea_axi_debye_relaxed(am, e, A + hfdea_axi_pidx(am, e, 0, 0, 0)))
      HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d in the initial state", e);
  }
  if (!am->n_line) return HFDEA_OK;
  /* the lines' nodes hold the charges of the equilibrium's free rows */
  double *r = malloc(sizeof(double) * (size_t)m->n);
  if (!r) HFDEA_ERROR(HFDEA_ERR_MEMORY, "initial line charges");
  const int rc = assemble_free_residual(am, x, NULL, r, NULL, NULL);
  if (rc == HFDEA_OK) hfdea_axi_lines_relaxed(am, r, A + am->line_int0);
  free(r);
  if (rc != HFDEA_OK) HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element in the initial state");
  return HFDEA_OK;
}

/* Gauss point g of element e (its dofs gathered in am->ue): the point's
 * state and displacement columns, which the branches' terms take. */
static const hfdea_wall_qp *branch_point(const axi_model *am, int e, int g,
                                         double pt[HFDEA_PT_NVAR], hfdea_bcol B[AXI_NU]) {
  const hfdea_wall_qp *q = &am->qp[e][g];
  hfdea_wall_point_state(q, am->ue, pt, NULL);
  axi_ucols(q, B);
  return q;
}

/* The branches' terms of element e over its Gauss points, its dofs already
 * gathered into am->ue (hfdea_visco_qp's arguments, by element):
 *   A       in   all internal variables
 *   r_u     i/o  AXI_NU: + the overstress
 *   gA      out  the element's evolution residuals, at their place in the
 *                internal vector (NULL: the overstress alone)
 *   K_uu    i/o  AXI_NU x AXI_NU (NULL: no Jacobian)
 *   blocks  out  the element's per point and branch blocks (with K_uu) */
static int branch_element(axi_model *am, int e, const double *A, double *r_u, double *gA,
                          double *K_uu, double *blocks) {
  for (int g = 0; g < HFDEA_GAUSS_2D; g++) {
    double pt[HFDEA_PT_NVAR];
    hfdea_bcol B[AXI_NU];
    const hfdea_wall_qp *q = branch_point(am, e, g, pt, B);
    const hfdea_index a0 = axi_aidx(am, e, g, 0, 0);
    const int rc = hfdea_visco_qp(am->n_branches, am->branch_G, am->branch_tau, pt, A + a0, B,
                                  AXI_NU, q->weight, r_u, gA ? gA + a0 : NULL, K_uu, blocks);
    if (rc != HFDEA_OK) return rc;
    if (blocks) blocks += am->n_branches * HFDEA_VISCO_BLOCK(AXI_NU);
  }
  return HFDEA_OK;
}

static int axi_internal_eval(hfdea_model *m, const double *x, const double *A, double *r,
                             double *gA, double *jac) {
  axi_model *am = (axi_model *)m;
  const hfdea_index per = axi_pairs_per_element(am), per_d = hfdea_axi_debye_pairs_per_element(am);
  for (int e = 0; e < am->mesh->n_elements; e++) {
    gather(am->ldof[e], WALL_NLOC, x, am->ue);
    if (am->debye.n) {
      const hfdea_index p0 = hfdea_axi_pidx(am, e, 0, 0, 0);
      const int rc = hfdea_axi_debye_element(am, e, A + p0, r, gA + p0,
                                             jac ? jac + am->n_pairs_branch + per_d * e : NULL);
      if (rc != HFDEA_OK) return rc;
    }
    if (!am->n_branches) continue;
    double r_u[AXI_NU] = {0};
    double *J = jac ? jac + per * e : NULL;
    double *K_uu = J, *blocks = J ? J + AXI_NU * AXI_NU : NULL;
    if (J) memset(K_uu, 0, sizeof(double) * AXI_NU * AXI_NU);
    const int rc = branch_element(am, e, A, r_u, gA, K_uu, blocks); /* recoverable codes too */
    if (rc != HFDEA_OK) return rc;
    for (int i = 0; i < AXI_NU; i++) {
      const hfdea_index gi = am->ldof[e][axi_udof(i)];
      if (gi >= 0) r[gi] += r_u[i];
    }
  }
  if (am->n_line)
    hfdea_axi_lines_eval(am, x, A + am->line_int0, r, gA + am->line_int0,
                         jac ? jac + am->line_pair0 : NULL);
  return HFDEA_OK;
}

/* The branches' overstress at the dofs whose reactions are observed (the
 * top clamp's eliminated u_z, the length w), summed over the elements that
 * hold them: the history's forces include what the branches carry. */
static int axi_internal_reactions(hfdea_model *m, const double *x, const double *A,
                                  double *clamp_force, double *hold_force) {
  axi_model *am = (axi_model *)m;
  if (!am->n_branches) return HFDEA_OK;
  double clamp = 0.0, w = 0.0;
  const int nr = am->mesh->nr, ne = am->mesh->n_elements;
  for (int e = 0; e < ne; e = e == nr - 1 && ne > 2 * nr ? ne - nr : e + 1) {
    /* the bottom and the top row (axi_reaction_internal): the only ones
     * that hold w or the clamp's u_z */
    if (!holds_reaction(am, e)) continue;
    gather(am->ldof[e], WALL_NLOC, x, am->ue);
    double r_u[AXI_NU] = {0};
    const int rc = branch_element(am, e, A, r_u, NULL, NULL, NULL); /* recoverable codes too */
    if (rc != HFDEA_OK) return rc;
    for (int i = 0; i < AXI_NU; i++) {
      const hfdea_index gi = am->ldof[e][axi_udof(i)];
      if (gi == DOF_FIXED_TOP) clamp += r_u[i];
      else if (gi == m->w_index) w += r_u[i];
    }
  }
  const double force_scale = HFDEA_TWO_PI * m->stress_scale * m->length_scale * m->length_scale;
  *clamp_force += clamp * force_scale;
  *hold_force -= w * force_scale;
  return HFDEA_OK;
}

/* The branches' variables of the bottom and the top row of elements, which
 * axi_internal_reactions reads (elements are numbered row by row). */
static int axi_reaction_internal(const hfdea_model *m, hfdea_index lo[], hfdea_index hi[]) {
  const axi_model *am = (const axi_model *)m;
  const int nr = am->mesh->nr, ne = am->mesh->n_elements;
  if (!am->n_branches) return 0;
  if (ne <= 2 * nr) {
    lo[0] = 0;
    hi[0] = axi_aidx(am, ne, 0, 0, 0);
    return 1;
  }
  lo[0] = 0;
  hi[0] = axi_aidx(am, nr, 0, 0, 0);
  lo[1] = axi_aidx(am, ne - nr, 0, 0, 0);
  hi[1] = axi_aidx(am, ne, 0, 0, 0);
  return 2;
}

static int axi_internal_energy(hfdea_model *m, const double *x, const double *A,
                               double *stored, double *dissipation) {
  axi_model *am = (axi_model *)m;
  double e2[2] = {0.0, 0.0};
  for (int e = 0; e < am->mesh->n_elements; e++) {
    gather(am->ldof[e], WALL_NLOC, x, am->ue);
    if (am->debye.n &&
        hfdea_axi_debye_energy(am, e, A + hfdea_axi_pidx(am, e, 0, 0, 0), e2) != HFDEA_OK)
      HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
    for (int g = 0; g < HFDEA_GAUSS_2D && am->n_branches; g++) {
      const hfdea_wall_qp *q = &am->qp[e][g];
      double pt[HFDEA_PT_NVAR];
      hfdea_wall_point_state(q, am->ue, pt, NULL);
      for (int k = 0; k < am->n_branches; k++)
        if (hfdea_visco_qp_energy(am->branch_G[k], am->branch_tau[k], pt,
                                  A + axi_aidx(am, e, g, k, 0), q->weight, e2) != HFDEA_OK)
          HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
    }
  }
  /* scaled energy density μ0, volume H³ per radian */
  const double H = m->length_scale, scale = HFDEA_TWO_PI * m->stress_scale * H * H * H;
  /* the lines: their charges' share of the field energy, their Joule heat */
  const double *q = A + am->line_int0;
  *stored = scale * e2[0] + (am->n_line ? hfdea_axi_lines_field_work(am, x, q) : 0.0);
  *dissipation = scale * e2[1] + (am->n_line ? hfdea_axi_lines_power(am, x) : 0.0);
  return HFDEA_OK;
}

/* ---- the potential whose gradient is the residual ------------------------- */

static int axi_energy(hfdea_model *m, const double *x, double *potential) {
  axi_model *am = (axi_model *)m;
  double pi = 0.0;
  for (int e = 0; e < am->mesh->n_elements; e++) {
    gather(am->ldof[e], WALL_NLOC, x, am->ue);
    for (int g = 0; g < HFDEA_GAUSS_2D; g++) {
      const hfdea_wall_qp *q = &am->qp[e][g];
      double pt[HFDEA_PT_NVAR], p, uz = 0.0;
      hfdea_wall_point_state(q, am->ue, pt, &p);
      hfdea_point_eval ev;
      if (hfdea_point_enthalpy(&am->prm, pt, p, 0, &ev) != HFDEA_OK)
        HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
      for (int k = 0; k < 9; k++) uz += q->N[k] * am->ue[WALL_UZ + k];
      pi += q->weight * (ev.psi + am->body_force * uz);
    }
  }
  pi += (am->mass_force + am->liquid_weight) * x[m->w_index];
  if (am->sealed) {
    double G = 0.0, ue[EDGE_NLOC], re[EDGE_NLOC];
    for (int k = 0; k < am->mesh->nz; k++) {
      gather(am->edof[k], EDGE_NLOC, x, ue);
      G += hfdea_axi_bore_edge(am->A, am->edge_Z[k], ue, re, NULL);
    }
    const double P = x[am->p_index];
    pi += P * (am->G0 - G) - 0.5 * P * P * am->G0_over_K;
  }
  const double H = m->length_scale;
  *potential = HFDEA_TWO_PI * m->stress_scale * H * H * H * pi;
  return HFDEA_OK;
}
