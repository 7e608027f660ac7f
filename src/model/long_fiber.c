/* The 1-D long-fiber model (physics.md §7): a radial Q2/Q1 FEM of one cross
 * section far from the ends, with the axial stretch as one global unknown.
 * Unknowns: u_r, φ per node, p per element vertex, then w (bottom-cap
 * displacement, λz = 1 - w/L0), V_e and, sealed, the lumen pressure P.
 * The section stands for mid-length: it carries the mass and half the wall's
 * weight.  Same constitutive code and the same control semantics as the
 * axisymmetric model, so the two can be compared number for number. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "fem/csc_pattern.h"
#include "fem/radial_element.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "model/model_impl.h"

enum { LF_FIXED = -1 };

typedef struct lf_model {
  hfdea_model base;
  int nr, n_nodes;
  double A, B, L0;       /* scaled                                   */
  double *Rn;            /* node radii, scaled                        */
  hfdea_point_params prm;
  hfdea_radial_qp (*qp)[HFDEA_GAUSS_1D];
  hfdea_index (*ldof)[RAD_NLOC];
  hfdea_index *slot;     /* nr x RAD_NLOC²                            */
  hfdea_csc_pattern pattern;
  hfdea_index (*node_dof)[3]; /* u_r, φ, p                          */
  hfdea_index *w_row_slots, n_w_row_slots, w_diag_slot;
  hfdea_index *ve_row_slots, n_ve_row_slots, ve_diag_slot;
  int sealed;
  hfdea_index p_index;
  double G0, G0_over_K;
  double extra_weight;   /* scaled: half the wall + the liquid          */
  double wall_weight_si; /* N                                          */
  double gravity, permittivity;
  hfdea_control control;
  double mass_force, w_target, ve_target, charge_load;
  double *work_residual;
  double ue[RAD_NLOC], re[RAD_NLOC], Ke[RAD_NLOC * RAD_NLOC];
} lf_model;

static void gather(const hfdea_index *ld, const double *x, double *ue) {
  for (int i = 0; i < RAD_NLOC; i++) ue[i] = ld[i] >= 0 ? x[ld[i]] : 0.0;
}

/* Bore: G = ½ a² (L0 - w). */
static double bore_G(const lf_model *lm, const double *x, double *dG_da, double *dG_dw) {
  const double a = lm->A + x[lm->node_dof[0][0]];
  const double l = lm->L0 - x[lm->base.w_index];
  if (dG_da) *dG_da = a * l;
  if (dG_dw) *dG_dw = -0.5 * a * a;
  return 0.5 * a * a * l;
}

static int lf_free_residual(lf_model *lm, const double *x, double *r) {
  memset(r, 0, sizeof(double) * (size_t)lm->base.n);
  for (int e = 0; e < lm->nr; e++) {
    gather(lm->ldof[e], x, lm->ue);
    int rc = hfdea_radial_element(&lm->prm, lm->qp[e], lm->L0, lm->ue, lm->re, NULL);
    if (rc != HFDEA_OK) return rc;
    for (int i = 0; i < RAD_NLOC; i++)
      if (lm->ldof[e][i] >= 0) r[lm->ldof[e][i]] += lm->re[i];
  }
  if (lm->sealed) {
    double dGa, dGw;
    bore_G(lm, x, &dGa, &dGw);
    const double P = x[lm->p_index];
    r[lm->node_dof[0][0]] -= P * dGa;
    r[lm->base.w_index] -= P * dGw;
  }
  return HFDEA_OK;
}

static int lf_residual(hfdea_model *m, const double *x, double *r) {
  lf_model *lm = (lf_model *)m;
  int rc = lf_free_residual(lm, x, r);
  if (rc != HFDEA_OK) return rc;
  const hfdea_index w = m->w_index, ve = m->ve_index;
  r[w] = lm->control.length_control ? x[w] - lm->w_target
                                    : r[w] + lm->mass_force + lm->extra_weight;
  r[ve] = lm->control.charge_control ? r[ve] + lm->charge_load : x[ve] - lm->ve_target;
  if (lm->sealed)
    r[lm->p_index] = lm->G0 - bore_G(lm, x, NULL, NULL) - x[lm->p_index] * lm->G0_over_K;
  return HFDEA_OK;
}

static int lf_jacobian(hfdea_model *m, const double *x, hfdea_index *colptr, hfdea_index *rowval,
                       double *val) {
  lf_model *lm = (lf_model *)m;
  const hfdea_csc_pattern *P = &lm->pattern;
  memcpy(colptr, P->colptr, sizeof(hfdea_index) * (size_t)(P->n + 1));
  memcpy(rowval, P->rowval, sizeof(hfdea_index) * (size_t)P->nnz);
  memset(val, 0, sizeof(double) * (size_t)P->nnz);
  for (int e = 0; e < lm->nr; e++) {
    gather(lm->ldof[e], x, lm->ue);
    int rc = hfdea_radial_element(&lm->prm, lm->qp[e], lm->L0, lm->ue, lm->re, lm->Ke);
    if (rc != HFDEA_OK) return rc;
    const hfdea_index *slot = lm->slot + (size_t)e * RAD_NLOC * RAD_NLOC;
    for (int k = 0; k < RAD_NLOC * RAD_NLOC; k++)
      if (slot[k] >= 0) val[slot[k]] += lm->Ke[k];
  }
  if (lm->sealed) {
    const hfdea_index ia = lm->node_dof[0][0], iw = m->w_index, ip = lm->p_index;
    const double a = lm->A + x[ia], l = lm->L0 - x[iw], Pv = x[ip];
    double dGa, dGw;
    bore_G(lm, x, &dGa, &dGw);
    val[hfdea_csc_slot(P, ia, ia)] -= Pv * l;
    val[hfdea_csc_slot(P, ia, iw)] += Pv * a;
    val[hfdea_csc_slot(P, iw, ia)] += Pv * a;
    val[hfdea_csc_slot(P, ia, ip)] -= dGa;
    val[hfdea_csc_slot(P, ip, ia)] -= dGa;
    val[hfdea_csc_slot(P, iw, ip)] -= dGw;
    val[hfdea_csc_slot(P, ip, iw)] -= dGw;
    val[hfdea_csc_slot(P, ip, ip)] -= lm->G0_over_K;
  }
  if (lm->control.length_control) {
    for (hfdea_index k = 0; k < lm->n_w_row_slots; k++) val[lm->w_row_slots[k]] = 0.0;
    val[lm->w_diag_slot] = 1.0;
  }
  if (!lm->control.charge_control) {
    for (hfdea_index k = 0; k < lm->n_ve_row_slots; k++) val[lm->ve_row_slots[k]] = 0.0;
    val[lm->ve_diag_slot] = 1.0;
  }
  return HFDEA_OK;
}

static int lf_set_control(hfdea_model *m, const hfdea_control *c) {
  lf_model *lm = (lf_model *)m;
  const double H = m->length_scale, mu0 = m->stress_scale, Vr = m->voltage_scale;
  lm->control = *c;
  lm->mass_force = c->hanging_mass * lm->gravity / (HFDEA_TWO_PI * mu0 * H * H);
  lm->w_target = lm->L0 - c->length / H;
  lm->ve_target = c->voltage / Vr;
  lm->charge_load = c->charge / (HFDEA_TWO_PI * lm->permittivity * Vr * H);
  return HFDEA_OK;
}

static void lf_reference_state(const hfdea_model *m, double *x) {
  memset(x, 0, sizeof(double) * (size_t)m->n);
}

static int lf_point(const lf_model *lm, const double *x, int e, double xi,
                    double pt[HFDEA_PT_NVAR], hfdea_point_eval *ev) {
  hfdea_radial_qp q;
  hfdea_radial_point_geometry(lm->Rn[2 * e], lm->Rn[2 * e + 2], xi, &q);
  double ue[RAD_NLOC], p;
  gather(lm->ldof[e], x, ue);
  hfdea_radial_point_state(&q, lm->L0, ue, pt, &p);
  if (hfdea_point_enthalpy(&lm->prm, pt, p, 0, ev) != HFDEA_OK)
    HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
  return HFDEA_OK;
}

static int lf_observe(hfdea_model *m, const double *x, hfdea_observables *o) {
  lf_model *lm = (lf_model *)m;
  const double H = m->length_scale, mu0 = m->stress_scale, Vr = m->voltage_scale;
  const double eps = lm->permittivity;
  HFDEA_CALL(lf_free_residual(lm, x, lm->work_residual));
  memset(o, 0, sizeof *o);
  o->voltage = x[m->ve_index] * Vr;
  o->length = (lm->L0 - x[m->w_index]) * H;
  o->inner_radius = (lm->A + x[lm->node_dof[0][0]]) * H;
  o->outer_radius = (lm->B + x[lm->node_dof[lm->n_nodes - 1][0]]) * H;
  o->charge = -HFDEA_TWO_PI * eps * Vr * H * lm->work_residual[m->ve_index];
  const double force_scale = HFDEA_TWO_PI * mu0 * H * H;
  /* tension at mid-length minus half the wall: the force on the bottom cap */
  o->hold_force = -lm->work_residual[m->w_index] * force_scale - 0.5 * lm->wall_weight_si;
  o->clamp_force = o->hold_force + lm->wall_weight_si;
  if (lm->sealed) o->lumen_pressure = x[lm->p_index] * mu0;
  o->bore_volume = HFDEA_PI * o->inner_radius * o->inner_radius * o->length;
  const double sigma = eps * Vr / H;
  double pt[HFDEA_PT_NVAR], emax = 0.0;
  hfdea_point_eval ev;
  for (int e = 0; e < lm->nr; e++)
    for (int k = 0; k < 3; k++) {
      HFDEA_CALL(lf_point(lm, x, e, k - 1.0, pt, &ev));
      const double er = pt[HFDEA_PT_ER] / pt[HFDEA_PT_FRR];
      emax = fmax(emax, fabs(er));
      if (e == 0 && k == 0)
        o->inner_charge_density = fabs(ev.dpsi[HFDEA_PT_ER]) /
                                  (pt[HFDEA_PT_FTT] * pt[HFDEA_PT_FZZ]) * sigma;
      if (e == lm->nr - 1 && k == 2)
        o->outer_charge_density = fabs(ev.dpsi[HFDEA_PT_ER]) /
                                  (pt[HFDEA_PT_FTT] * pt[HFDEA_PT_FZZ]) * sigma;
    }
  o->max_field = emax * Vr / H;
  return HFDEA_OK;
}

static void lf_destroy(hfdea_model *m) {
  lf_model *lm = (lf_model *)m;
  free(lm->Rn);
  free(lm->qp);
  free(lm->ldof);
  free(lm->slot);
  free(lm->node_dof);
  free(lm->w_row_slots);
  free(lm->ve_row_slots);
  free(lm->work_residual);
  free(m->unknown_scale);
  hfdea_csc_pattern_release(&lm->pattern);
  free(lm);
}

static const hfdea_model_ops lf_ops = {
    .name = "long-fiber",
    .set_control = lf_set_control,
    .reference_state = lf_reference_state,
    .residual = lf_residual,
    .jacobian = lf_jacobian,
    .observe = lf_observe,
    .destroy = lf_destroy,
};

static int lf_build(lf_model *lm) {
  const int nr = lm->nr;
  lm->n_nodes = 2 * nr + 1;
  lm->Rn = malloc(sizeof(double) * (size_t)lm->n_nodes);
  lm->node_dof = malloc(sizeof(*lm->node_dof) * (size_t)lm->n_nodes);
  lm->qp = malloc(sizeof(*lm->qp) * (size_t)nr);
  lm->ldof = malloc(sizeof(*lm->ldof) * (size_t)nr);
  if (!lm->Rn || !lm->node_dof || !lm->qp || !lm->ldof)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "long-fiber arrays");
  hfdea_index n = 0;
  const hfdea_index TIE_VE = -10;
  for (int i = 0; i < lm->n_nodes; i++) {
    lm->Rn[i] = lm->A + (lm->B - lm->A) * i / (double)(lm->n_nodes - 1);
    lm->node_dof[i][0] = n++;
    lm->node_dof[i][1] = i == 0 ? TIE_VE : i == lm->n_nodes - 1 ? LF_FIXED : n++;
    lm->node_dof[i][2] = i % 2 == 0 ? n++ : LF_FIXED;
  }
  lm->Rn[lm->n_nodes - 1] = lm->B;
  lm->base.w_index = n++;
  lm->base.ve_index = n++;
  if (lm->sealed) lm->p_index = n++;
  lm->base.n = n;
  lm->node_dof[0][1] = lm->base.ve_index;
  (void)TIE_VE;
  for (int e = 0; e < nr; e++) {
    hfdea_radial_geometry(lm->Rn[2 * e], lm->Rn[2 * e + 2], lm->qp[e]);
    for (int k = 0; k < 3; k++) {
      lm->ldof[e][RAD_UR + k] = lm->node_dof[2 * e + k][0];
      lm->ldof[e][RAD_PHI + k] = lm->node_dof[2 * e + k][1];
    }
    lm->ldof[e][RAD_P] = lm->node_dof[2 * e][2];
    lm->ldof[e][RAD_P + 1] = lm->node_dof[2 * e + 2][2];
    lm->ldof[e][RAD_W] = lm->base.w_index;
  }
  hfdea_pair_list pairs;
  hfdea_pair_list_init(&pairs, n);
  int rc = HFDEA_OK;
  for (int e = 0; e < nr && rc == HFDEA_OK; e++)
    for (int i = 0; i < RAD_NLOC && rc == HFDEA_OK; i++)
      for (int j = 0; j < RAD_NLOC && rc == HFDEA_OK; j++)
        rc = hfdea_pair_list_add(&pairs, lm->ldof[e][i], lm->ldof[e][j]);
  if (lm->sealed) {
    const hfdea_index g[3] = {lm->node_dof[0][0], lm->base.w_index, lm->p_index};
    for (int i = 0; i < 3 && rc == HFDEA_OK; i++)
      for (int j = 0; j < 3 && rc == HFDEA_OK; j++) rc = hfdea_pair_list_add(&pairs, g[i], g[j]);
  }
  if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pairs, lm->base.ve_index, lm->base.ve_index);
  if (rc == HFDEA_OK) rc = hfdea_csc_pattern_build(&pairs, &lm->pattern);
  hfdea_pair_list_release(&pairs);
  HFDEA_CALL(rc);
  lm->base.nnz = lm->pattern.nnz;
  const size_t per = (size_t)RAD_NLOC * RAD_NLOC;
  lm->slot = malloc(sizeof(hfdea_index) * per * (size_t)nr);
  if (!lm->slot) HFDEA_ERROR(HFDEA_ERR_MEMORY, "slots");
  for (int e = 0; e < nr; e++)
    for (int i = 0; i < RAD_NLOC; i++)
      for (int j = 0; j < RAD_NLOC; j++)
        lm->slot[e * per + (size_t)i * RAD_NLOC + j] =
            hfdea_csc_slot(&lm->pattern, lm->ldof[e][i], lm->ldof[e][j]);
  /* the slots of rows w and V_e, for the fixed modes */
  hfdea_index *rows[2] = {NULL, NULL}, counts[2] = {0, 0};
  const hfdea_index which[2] = {lm->base.w_index, lm->base.ve_index};
  for (int r = 0; r < 2; r++) {
    rows[r] = malloc(sizeof(hfdea_index) * (size_t)n);
    if (!rows[r]) {
      free(rows[0]);
      HFDEA_ERROR(HFDEA_ERR_MEMORY, "row slots");
    }
    for (hfdea_index j = 0; j < n; j++) {
      const hfdea_index s = hfdea_csc_slot(&lm->pattern, which[r], j);
      if (s >= 0) rows[r][counts[r]++] = s;
    }
  }
  lm->w_row_slots = rows[0];
  lm->n_w_row_slots = counts[0];
  lm->ve_row_slots = rows[1];
  lm->n_ve_row_slots = counts[1];
  lm->w_diag_slot = hfdea_csc_slot(&lm->pattern, which[0], which[0]);
  lm->ve_diag_slot = hfdea_csc_slot(&lm->pattern, which[1], which[1]);
  lm->work_residual = malloc(sizeof(double) * (size_t)n);
  lm->base.unknown_scale = malloc(sizeof(double) * (size_t)n);
  if (!lm->work_residual || !lm->base.unknown_scale) HFDEA_ERROR(HFDEA_ERR_MEMORY, "work");
  for (hfdea_index k = 0; k < n; k++) lm->base.unknown_scale[k] = 1.0;
  return HFDEA_OK;
}

int hfdea_model_long_fiber_create(const hfdea_scenario *s, hfdea_model **out) {
  *out = NULL;
  if (s->electrodes.outer_coverage[0] != 0.0 || s->electrodes.outer_coverage[1] != 1.0)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED,
                "model 'long-fiber' describes a fully covered fiber: electrodes.outer_coverage "
                "must be [0, 1] (use model 'axisymmetric' for partial electrodes)");
  lf_model *lm = calloc(1, sizeof *lm);
  if (!lm) HFDEA_ERROR(HFDEA_ERR_MEMORY, "long-fiber model");
  lm->base.ops = &lf_ops;
  int rc = hfdea_model_scales(s, &lm->base);
  const double H = lm->base.length_scale, mu0 = lm->base.stress_scale;
  lm->nr = s->mesh.radial_elements;
  lm->A = s->geometry.inner_radius / H;
  lm->B = s->geometry.outer_radius / H;
  lm->L0 = s->geometry.length / H;
  lm->gravity = s->load.gravity;
  lm->permittivity = HFDEA_EPSILON0 * s->material.relative_permittivity;
  hfdea_hyperelastic_scale(&s->material.hyperelastic, mu0, &lm->prm.hyper);
  lm->prm.bulk_modulus = s->material.bulk_modulus / mu0;
  lm->prm.permittivity = 1.0;
  const hfdea_geometry *g = &s->geometry;
  lm->wall_weight_si = s->material.density * s->load.gravity * HFDEA_PI *
                       (g->outer_radius * g->outer_radius - g->inner_radius * g->inner_radius) *
                       g->length;
  double extra = 0.5 * lm->wall_weight_si;
  lm->sealed = s->core.type == HFDEA_CORE_SEALED;
  if (lm->sealed) {
    lm->G0 = 0.5 * lm->A * lm->A * lm->L0;
    lm->G0_over_K = s->core.liquid_bulk_modulus > 0.0
                        ? lm->G0 / (s->core.liquid_bulk_modulus / mu0) : 0.0;
    extra += s->core.liquid_density * s->load.gravity * HFDEA_PI * g->inner_radius *
             g->inner_radius * g->length;
  }
  lm->extra_weight = extra / (HFDEA_TWO_PI * mu0 * H * H);
  if (rc == HFDEA_OK) rc = lf_build(lm);
  if (rc != HFDEA_OK) {
    lf_destroy(&lm->base);
    HFDEA_CALL(rc);
  }
  *out = &lm->base;
  return HFDEA_OK;
}
