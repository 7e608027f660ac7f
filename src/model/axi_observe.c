/* Observables of the axisymmetric model: the reactions, the electrode
 * charge, the radii and surface charge densities at mid-length and the
 * largest true field, and the point values of the field output (VTK).
 *
 * A transient evaluates them at every history row, and its current needs
 * two more charges (a central difference along the velocity), so this is
 * built for repetition: each quantity reads only the elements it needs (the
 * charge the inner electrode's column, and there only the potential rows,
 * hfdea_wall_element_potential; the reactions the end rows), sums
 * into scalars in the same order a full assembly would (the values are the
 * same to the last bit), and the field scan uses shape data at the nodes of
 * the boundary elements precomputed once (hfdea_axi_observe_setup) instead
 * of rebuilding them per node and call. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "hfdea/status.h"
#include "model/axisymmetric_impl.h"
#include "model/model_impl.h"
#include "model/section.h"

/* Elements on the boundary of the wall: they hold the inner electrode, the
 * end caps and the surfaces where the field peaks. */
static int boundary_element(const hfdea_mesh *mesh, int e) {
  const int er = e % mesh->nr, ez = e / mesh->nr;
  return er == 0 || er == mesh->nr - 1 || ez == 0 || ez == mesh->nz - 1;
}

int hfdea_axi_observe_setup(axi_model *am) {
  const hfdea_mesh *mesh = am->mesh;
  hfdea_axi_observe_release(am);
  int n_bnd = 0;
  am->node_qp_of = malloc(sizeof(int) * (size_t)mesh->n_elements);
  if (!am->node_qp_of) HFDEA_ERROR(HFDEA_ERR_MEMORY, "observable shape data");
  for (int e = 0; e < mesh->n_elements; e++)
    am->node_qp_of[e] = boundary_element(mesh, e) ? n_bnd++ : -1;
  am->node_qp = malloc(sizeof(*am->node_qp) * (size_t)n_bnd);
  if (!am->node_qp) HFDEA_ERROR(HFDEA_ERR_MEMORY, "observable shape data");
  for (int e = 0; e < mesh->n_elements; e++) {
    if (am->node_qp_of[e] < 0) continue;
    double Rn[9], Zn[9];
    for (int k = 0; k < 9; k++) {
      Rn[k] = mesh->R[mesh->conn[e][k]];
      Zn[k] = mesh->Z[mesh->conn[e][k]];
    }
    for (int k = 0; k < HFDEA_Q2_NODES; k++)
      if (hfdea_wall_point_geometry(Rn, Zn, k % 3 - 1.0, k / 3 - 1.0,
                                    &am->node_qp[am->node_qp_of[e]][k]) != HFDEA_OK)
        HFDEA_ERROR(HFDEA_ERR_INPUT, "mesh element %d is inverted or degenerate", e);
  }
  return HFDEA_OK;
}

void hfdea_axi_observe_release(axi_model *am) {
  free(am->node_qp_of);
  free(am->node_qp);
  am->node_qp_of = NULL;
  am->node_qp = NULL;
}

/* Element and local point holding node (i, j) of the mesh; i is 0 or the last
 * radial node. */
static void locate_node(const hfdea_mesh *mesh, int i, int j, int *elem, double *xi, double *eta) {
  const int er = i == 0 ? 0 : mesh->nr - 1;
  int ez = j / 2;
  if (ez >= mesh->nz) ez = mesh->nz - 1;
  *elem = er + mesh->nr * ez;
  *xi = i == 0 ? -1.0 : 1.0;
  *eta = (double)(j - 2 * ez) - 1.0;
}

/* Point state (F, E0) and pressure at local (ξ, η) of element e. */
static int state_at(const axi_model *am, const double *x, int e, double xi, double eta,
                    double pt[HFDEA_PT_NVAR], double *p) {
  const hfdea_mesh *mesh = am->mesh;
  double Rn[9], Zn[9];
  for (int k = 0; k < 9; k++) {
    Rn[k] = mesh->R[mesh->conn[e][k]];
    Zn[k] = mesh->Z[mesh->conn[e][k]];
  }
  hfdea_wall_qp q;
  HFDEA_CALL(hfdea_wall_point_geometry(Rn, Zn, xi, eta, &q));
  double ue[WALL_NLOC];
  gather(am->ldof[e], WALL_NLOC, x, ue);
  hfdea_wall_point_state(&q, ue, pt, p);
  return HFDEA_OK;
}

/* ... and the enthalpy there. */
static int eval_at(axi_model *am, const double *x, int e, double xi, double eta,
                   double pt[HFDEA_PT_NVAR], hfdea_point_eval *ev) {
  double p;
  HFDEA_CALL(state_at(am, x, e, xi, eta, pt, &p));
  int rc = hfdea_point_enthalpy(&am->prm, pt, p, 0, ev);
  if (rc != HFDEA_OK) HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
  return HFDEA_OK;
}

/* Magnitude of the true field e = F⁻ᵀ E0 at a point. */
static double true_field(const double x[HFDEA_PT_NVAR]) {
  const double a = x[HFDEA_PT_FRR], b = x[HFDEA_PT_FRZ], c = x[HFDEA_PT_FZR],
               d = x[HFDEA_PT_FZZ];
  const double j2 = a * d - b * c;
  const double er = (d * x[HFDEA_PT_ER] - c * x[HFDEA_PT_EZ]) / j2;
  const double ez = (-b * x[HFDEA_PT_ER] + a * x[HFDEA_PT_EZ]) / j2;
  return sqrt(er * er + ez * ez);
}

/* Charge per current area on a surface R = const (reference normal ±e_R). */
static double surface_charge(const double x[HFDEA_PT_NVAR], const hfdea_point_eval *ev) {
  const double b = x[HFDEA_PT_FRZ], d = x[HFDEA_PT_FZZ], t = x[HFDEA_PT_FTT];
  return fabs(ev->dpsi[HFDEA_PT_ER]) / (t * sqrt(b * b + d * d));
}

/* The enthalpy at local node k (= kr + 3 kz) of boundary element e, from
 * the precomputed shape data. */
static int node_eval(axi_model *am, const double *x, int e, int k, double pt[HFDEA_PT_NVAR],
                     hfdea_point_eval *ev) {
  double p, ue[WALL_NLOC];
  gather(am->ldof[e], WALL_NLOC, x, ue);
  hfdea_wall_point_state(&am->node_qp[am->node_qp_of[e]][k], ue, pt, &p);
  if (hfdea_point_enthalpy(&am->prm, pt, p, 0, ev) != HFDEA_OK)
    HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
  return HFDEA_OK;
}

/* Boundary element and local node of mesh node (i, j), i = 0 or the last
 * radial node. */
static void node_element(const hfdea_mesh *mesh, int i, int j, int *elem, int *local) {
  int e;
  double xi, eta;
  locate_node(mesh, i, j, &e, &xi, &eta);
  *elem = e;
  *local = (int)(xi + 1.0) + 3 * (int)(eta + 1.0);
}

/* The free residual's rows that the observables read: V_e (the charge), w
 * (the hold force) and the top clamp's reaction, summed over the elements
 * that touch them (the inner column, the bottom and the top row), and the
 * sealed bore's G.  Each sum runs in the order of the full assembly. */
typedef struct free_rows {
  double ve, w, clamp, G;
} free_rows;


static int observed_rows(axi_model *am, const double *x, int inner_only, free_rows *f) {
  const hfdea_mesh *mesh = am->mesh;
  const hfdea_index w = am->base.w_index;
  *f = (free_rows){0.0, 0.0, 0.0, 0.0};
  for (int e = 0; e < mesh->n_elements; e++) {
    const int er = e % mesh->nr, ez = e / mesh->nr;
    if (er != 0 && (inner_only || (ez != 0 && ez != mesh->nz - 1))) continue;
    const hfdea_index *ld = am->ldof[e];
    gather(ld, WALL_NLOC, x, am->ue);
    if (inner_only || !holds_reaction(am, e)) {
      /* only V_e is read here: the potential rows alone (the same bits) */
      double re_phi[9];
      int rc = hfdea_wall_element_potential(&am->prm, am->qp[e], am->ue, re_phi);
      if (rc != HFDEA_OK) return rc;
      /* the inner electrode's potentials: V_e, and a resistive core's nodes */
      for (int k = 0; k < 9; k++)
        if (ld[WALL_PHI + k] >= 0 && am->inner_phi[ld[WALL_PHI + k]]) f->ve += re_phi[k];
      continue;
    }
    int rc = hfdea_wall_element(&am->prm, am->qp[e], am->body_force, am->ue, am->re, NULL);
    if (rc != HFDEA_OK) return rc;
    for (int i = 0; i < WALL_NLOC; i++) {
      if (ld[i] >= 0 && am->inner_phi[ld[i]]) f->ve += am->re[i];
      else if (ld[i] == w) f->w += am->re[i];
      else if (ld[i] == DOF_FIXED_TOP) f->clamp += am->re[i];
    }
  }
  if (am->sealed && !inner_only) {
    double ue[EDGE_NLOC], re[EDGE_NLOC];
    for (int k = 0; k < mesh->nz; k++) {
      gather(am->edof[k], EDGE_NLOC, x, ue);
      f->G += hfdea_axi_bore_edge(am->A, am->edge_Z[k], ue, re, NULL);
      for (int i = 0; i < EDGE_NLOC; i++)
        if (am->edof[k][i] == w) f->w += re[i];
    }
  }
  return HFDEA_OK;
}

/* Charge on the inner electrode (C) of the V_e row r_ve. */
static double charge_of(const axi_model *am, double r_ve) {
  const hfdea_model *m = &am->base;
  return -HFDEA_TWO_PI * am->permittivity * m->voltage_scale * m->length_scale * r_ve;
}

int hfdea_axi_charge(hfdea_model *m, const double *x, double *charge) {
  axi_model *am = (axi_model *)m;
  free_rows f;
  HFDEA_CALL(observed_rows(am, x, 1, &f));
  *charge = charge_of(am, f.ve);
  return HFDEA_OK;
}

int hfdea_axi_observe(hfdea_model *m, const double *x, hfdea_observables *o) {
  axi_model *am = (axi_model *)m;
  const hfdea_mesh *mesh = am->mesh;
  const double H = m->length_scale, mu0 = m->stress_scale, Vr = m->voltage_scale;
  const double eps = am->permittivity;
  free_rows f;
  HFDEA_CALL(observed_rows(am, x, 0, &f));
  memset(o, 0, sizeof *o);
  o->voltage = x[m->ve_index] * Vr;
  o->length = (am->L0 - x[m->w_index]) * H;
  const int in = hfdea_mesh_node(mesh, 0, am->mid_row);
  const int out = hfdea_mesh_node(mesh, mesh->nodes_r - 1, am->mid_row);
  o->inner_radius = (mesh->R[in] + x[am->node_dof[in][0]]) * H;
  o->outer_radius = (mesh->R[out] + x[am->node_dof[out][0]]) * H;
  o->charge = charge_of(am, f.ve);
  o->far_voltage = (am->lines ? hfdea_axi_lines_far_voltage(am, x) : x[m->ve_index]) * Vr;
  const double force_scale = HFDEA_TWO_PI * mu0 * H * H;
  o->clamp_force = f.clamp * force_scale;
  o->hold_force = -f.w * force_scale;
  if (am->sealed) {
    o->lumen_pressure = x[am->p_index] * mu0;
    o->bore_volume = HFDEA_TWO_PI * f.G * H * H * H;
  }
  const double sigma_scale = eps * Vr / H;
  int e, k;
  double pt[HFDEA_PT_NVAR];
  hfdea_point_eval ev;
  node_element(mesh, 0, am->mid_row, &e, &k);
  HFDEA_CALL(node_eval(am, x, e, k, pt, &ev));
  o->inner_charge_density = surface_charge(pt, &ev) * sigma_scale;
  node_element(mesh, mesh->nodes_r - 1, am->mid_row, &e, &k);
  HFDEA_CALL(node_eval(am, x, e, k, pt, &ev));
  o->outer_charge_density = surface_charge(pt, &ev) * sigma_scale;
  /* max true field over the nodes of the boundary elements: |grad φ| of the
   * (nearly harmonic) potential peaks on the surfaces */
  double emax = 0.0;
  for (int el = 0; el < mesh->n_elements; el++) {
    if (am->node_qp_of[el] < 0) continue;
    double ue[WALL_NLOC];
    gather(am->ldof[el], WALL_NLOC, x, ue);
    for (int kk = 0; kk < HFDEA_Q2_NODES; kk++) {
      hfdea_wall_point_state(&am->node_qp[am->node_qp_of[el]][kk], ue, pt, NULL);
      const double fld = true_field(pt);
      if (fld > emax) emax = fld;
    }
  }
  o->max_field = emax * Vr / H;
  return HFDEA_OK;
}

/* ---- point values for the field output (VTK) ------------------------------ */

int hfdea_model_axisymmetric_point(hfdea_model *m, const double *x, int element, int local,
                                   hfdea_point_values *out) {
  axi_model *am = (axi_model *)m;
  const hfdea_mesh *mesh = am->mesh;
  if (element < 0 || element >= mesh->n_elements || local < 0 || local >= HFDEA_Q2_NODES)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "element %d, local node %d", element, local);
  const int node = mesh->conn[element][local];
  double pt[HFDEA_PT_NVAR];
  hfdea_point_eval ev;
  HFDEA_CALL(eval_at(am, x, element, local % 3 - 1.0, local / 3 - 1.0, pt, &ev));
  const double H = m->length_scale, Vr = m->voltage_scale;
  out->node = node;
  out->F_rr = pt[HFDEA_PT_FRR];
  out->F_rz = pt[HFDEA_PT_FRZ];
  out->F_zr = pt[HFDEA_PT_FZR];
  out->F_zz = pt[HFDEA_PT_FZZ];
  out->F_tt = pt[HFDEA_PT_FTT];
  /* true field e = F^-T E0 (current components) */
  const double a = pt[HFDEA_PT_FRR], b = pt[HFDEA_PT_FRZ], c = pt[HFDEA_PT_FZR],
               d = pt[HFDEA_PT_FZZ], j2 = a * d - b * c;
  out->e_r = (d * pt[HFDEA_PT_ER] - c * pt[HFDEA_PT_EZ]) / j2 * Vr / H;
  out->e_z = (-b * pt[HFDEA_PT_ER] + a * pt[HFDEA_PT_EZ]) / j2 * Vr / H;
  /* electrode charge per current area: D0_R = -∂Ψ/∂E0_R through the surface
   * R = const, whose area grows by λθ |F e_Z|; the normal into the wall is +e_R
   * on the inner electrode and -e_R on the outer one */
  const int i = node % mesh->nodes_r;
  const int inner = i == 0;
  const int outer = i == mesh->nodes_r - 1 && am->node_electrode[node] == 2;
  out->electrode = inner ? 1 : outer ? 2 : 0;
  const double sigma = -ev.dpsi[HFDEA_PT_ER] / (pt[HFDEA_PT_FTT] * sqrt(b * b + d * d)) *
                       am->permittivity * Vr / H;
  out->charge_density = inner ? sigma : outer ? -sigma : 0.0;
  return HFDEA_OK;
}
