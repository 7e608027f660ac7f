/* The axisymmetric model's Debye terms (docs/dielectric-relaxation.md): the
 * layout of their polarization variables and pairs, and the per-element
 * loops that hand each element's points to the shared code
 * (model/common.c, fem/debye_qp.c).  Apart from axisymmetric.c, which keeps
 * the equations every run needs, because a term acts on the potentials as
 * well as the displacements (27 dofs an element, not the branches' 18). */
#include "core/constants.h"
#include "hfdea/status.h"
#include "model/axisymmetric_impl.h"

hfdea_index hfdea_axi_pidx(const axi_model *am, int e, int g, int k, int c) {
  return am->n_int_branch +
         (((hfdea_index)e * HFDEA_GAUSS_2D + g) * am->debye.n + k) * HFDEA_DEBYE_NP + c;
}

hfdea_index hfdea_axi_debye_pairs_per_element(const axi_model *am) {
  if (!am->debye.n) return 0;
  return AXI_ND * AXI_ND + (hfdea_index)HFDEA_GAUSS_2D * am->debye.n *
                               (2 * AXI_ND * HFDEA_DEBYE_NP + HFDEA_DEBYE_NP);
}

/* Local element dof of Debye dof k (0..26): the displacements, then φ. */
static int axi_xdof(int k) { return k < AXI_NU ? axi_udof(k) : WALL_PHI + (k - AXI_NU); }

void hfdea_axi_debye_pairs(const axi_model *am, int e, hfdea_index *row, hfdea_index *col) {
  hfdea_index xdof[AXI_ND], p0[HFDEA_GAUSS_2D * HFDEA_MAX_DEBYE_TERMS];
  for (int i = 0; i < AXI_ND; i++) xdof[i] = am->ldof[e][axi_xdof(i)];
  int q = 0;
  for (int g = 0; g < HFDEA_GAUSS_2D; g++)
    for (int k = 0; k < am->debye.n; k++) p0[q++] = am->base.n + hfdea_axi_pidx(am, e, g, k, 0);
  hfdea_model_internal_pairs(xdof, AXI_ND, p0, q, HFDEA_DEBYE_NP, row, col);
}

/* Element e's point states, weights and B columns (am->ue gathered). */
static void debye_points(const axi_model *am, int e, double pt[][HFDEA_PT_NVAR], double *w,
                         hfdea_bcol *B) {
  for (int g = 0; g < HFDEA_GAUSS_2D; g++) {
    const hfdea_wall_qp *q = &am->qp[e][g];
    hfdea_wall_point_state(q, am->ue, pt[g], NULL);
    w[g] = q->weight;
    axi_ucols(q, B + g * AXI_ND);
    for (int k = 0; k < 9; k++)
      B[g * AXI_ND + AXI_NU + k] =
          (hfdea_bcol){2, {HFDEA_PT_ER, HFDEA_PT_EZ, 0}, {-q->dNdR[k], -q->dNdZ[k], 0}};
  }
}

int hfdea_axi_debye_element(axi_model *am, int e, const double *P, double *r, double *gP,
                            double *jac) {
  double pt[HFDEA_GAUSS_2D][HFDEA_PT_NVAR], w[HFDEA_GAUSS_2D], r_x[AXI_ND] = {0};
  hfdea_bcol B[HFDEA_GAUSS_2D * AXI_ND];
  debye_points(am, e, pt, w, B);
  const int rc = hfdea_model_debye_element(&am->debye, HFDEA_GAUSS_2D,
                                           (const double (*)[HFDEA_PT_NVAR])pt, w, B, AXI_ND, P,
                                           r_x, gP, jac);
  for (int i = 0; i < AXI_ND && rc == HFDEA_OK; i++) {
    const hfdea_index gi = am->ldof[e][axi_xdof(i)];
    if (gi >= 0) r[gi] += r_x[i];
  }
  return rc;
}

int hfdea_axi_debye_relaxed(axi_model *am, int e, double *P) {
  double pt[HFDEA_GAUSS_2D][HFDEA_PT_NVAR], w[HFDEA_GAUSS_2D];
  hfdea_bcol B[HFDEA_GAUSS_2D * AXI_ND];
  debye_points(am, e, pt, w, B);
  return hfdea_model_debye_relaxed(&am->debye, HFDEA_GAUSS_2D,
                                   (const double (*)[HFDEA_PT_NVAR])pt, P);
}

int hfdea_axi_debye_energy(axi_model *am, int e, const double *P, double e2[2]) {
  double pt[HFDEA_GAUSS_2D][HFDEA_PT_NVAR], w[HFDEA_GAUSS_2D];
  hfdea_bcol B[HFDEA_GAUSS_2D * AXI_ND];
  debye_points(am, e, pt, w, B);
  return hfdea_model_debye_energy(&am->debye, HFDEA_GAUSS_2D,
                                  (const double (*)[HFDEA_PT_NVAR])pt, w, P, e2);
}

int hfdea_axi_internal_charge(hfdea_model *m, const double *x, const double *A, double *charge) {
  axi_model *am = (axi_model *)m;
  *charge = 0.0;
  if (!am->debye.n) return HFDEA_OK;
  double gP[HFDEA_GAUSS_2D * HFDEA_MAX_DEBYE_TERMS * HFDEA_DEBYE_NP], q = 0.0;
  for (int e = 0; e < am->mesh->n_elements; e++) {
    int holds = 0;
    for (int i = 0; i < 9; i++) {
      const hfdea_index d = am->ldof[e][WALL_PHI + i];
      holds |= d >= 0 && am->inner_phi[d]; /* V_e, or a resistive core's node */
    }
    if (!holds) continue;
    gather(am->ldof[e], WALL_NLOC, x, am->ue);
    /* the element's own residual: only its V_e entries are kept */
    double pt[HFDEA_GAUSS_2D][HFDEA_PT_NVAR], w[HFDEA_GAUSS_2D], r_x[AXI_ND] = {0};
    hfdea_bcol B[HFDEA_GAUSS_2D * AXI_ND];
    debye_points(am, e, pt, w, B);
    if (hfdea_model_debye_element(&am->debye, HFDEA_GAUSS_2D,
                                  (const double (*)[HFDEA_PT_NVAR])pt, w, B, AXI_ND,
                                  A + hfdea_axi_pidx(am, e, 0, 0, 0), r_x, gP, NULL) != HFDEA_OK)
      HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
    for (int i = 0; i < AXI_ND; i++)
      if (am->ldof[e][axi_xdof(i)] >= 0 && am->inner_phi[am->ldof[e][axi_xdof(i)]])
        q += r_x[i];
  }
  *charge = -HFDEA_TWO_PI * am->permittivity * m->voltage_scale * m->length_scale * q;
  return HFDEA_OK;
}
