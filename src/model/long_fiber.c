/* The 1-D long-fiber model (docs/physics.md §7): a radial Q2/Q1 FEM of one cross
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
#include "fem/visco_qp.h"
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
  /* dynamics */
  double mass_density, hanging_mass_scale, damping, wall_mass;
  int n_branches;
  double branch_G[HFDEA_MAX_BRANCHES], branch_tau[HFDEA_MAX_BRANCHES];
  hfdea_debye_terms debye;     /* Debye terms: their P follow the branches' A */
  hfdea_index n_int_branch, n_pairs_branch;
  unsigned char *is_disp;
  hfdea_index n_mass, *mass_row, *mass_col;
  double *mass_val;
  hfdea_index n_int, n_int_pairs, *int_row, *int_col;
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

/* Radial nodes at most whose tube-start pressure is computed. */
enum { LF_TUBE_MAX_NODES = 1025 };

static void lf_tube_state(const hfdea_model *m, double lambda_z, double a, double voltage,
                          double *x) {
  const lf_model *lm = (const lf_model *)m;
  const double as = a / m->length_scale, A = lm->A;
  const double b = sqrt(as * as + (lm->B * lm->B - A * A) / lambda_z);
  const double phi_in = voltage / m->voltage_scale;
  memset(x, 0, sizeof(double) * (size_t)m->n);
  double p[LF_TUBE_MAX_NODES];
  const int np = lm->n_nodes < LF_TUBE_MAX_NODES ? lm->n_nodes : LF_TUBE_MAX_NODES;
  hfdea_tube_pressures(&lm->prm, lambda_z, A, as, lm->B, phi_in, np, lm->Rn, p);
  for (int i = 0; i < lm->n_nodes; i++) {
    const double R = lm->Rn[i], r = sqrt(as * as + (R * R - A * A) / lambda_z);
    x[lm->node_dof[i][0]] = r - R;
    if (lm->node_dof[i][1] >= 0) x[lm->node_dof[i][1]] = phi_in * log(b / r) / log(b / as);
    if (lm->node_dof[i][2] >= 0) x[lm->node_dof[i][2]] = i < np ? p[i] : 0.0;
  }
  x[m->w_index] = lm->L0 * (1.0 - lambda_z);
  x[m->ve_index] = phi_in;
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
  o->far_voltage = o->voltage; /* ideal electrodes */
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
  free(lm->is_disp);
  free(lm->mass_row);
  free(lm->mass_col);
  free(lm->mass_val);
  free(lm->int_row);
  free(lm->int_col);
  free(m->unknown_scale);
  free(m->is_potential);
  hfdea_csc_pattern_release(&lm->pattern);
  free(lm);
}

static int lf_dynamics(hfdea_model *m, hfdea_dynamics *d);
static int lf_internal_relaxed(hfdea_model *m, const double *x, double *A);
static int lf_internal_eval(hfdea_model *m, const double *x, const double *A, double *r,
                            double *gA, double *jac);
static int lf_rate_residual(hfdea_model *m, const double *x, const double *xdot, double *r);
static int lf_rate_jacobian(hfdea_model *m, const double *x, const double *xdot, double cj,
                            hfdea_index *colptr, hfdea_index *rowval, double *val);

static int lf_energy(hfdea_model *m, const double *x, double *potential);
static int lf_internal_energy(hfdea_model *m, const double *x, const double *A,
                              double *stored, double *dissipation);
static int lf_internal_charge(hfdea_model *m, const double *x, const double *A, double *charge);

static const hfdea_model_ops lf_ops = {
    .name = "long-fiber",
    .set_control = lf_set_control,
    .reference_state = lf_reference_state,
    .tube_state = lf_tube_state,
    .residual = lf_residual,
    .jacobian = lf_jacobian,
    .observe = lf_observe,
    .dynamics = lf_dynamics,
    .internal_relaxed = lf_internal_relaxed,
    .internal_eval = lf_internal_eval,
    .rate_residual = lf_rate_residual,
    .rate_jacobian = lf_rate_jacobian,
    .energy = lf_energy,
    .internal_energy = lf_internal_energy,
    .internal_charge = lf_internal_charge,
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
  lm->base.is_potential = calloc((size_t)n, 1);
  if (!lm->work_residual || !lm->base.unknown_scale || !lm->base.is_potential)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "work");
  for (hfdea_index k = 0; k < n; k++) lm->base.unknown_scale[k] = 1.0;
  for (int i = 0; i < lm->n_nodes; i++)
    if (lm->node_dof[i][1] >= 0) lm->base.is_potential[lm->node_dof[i][1]] = 1;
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
  lm->permittivity = HFDEA_EPSILON0 * hfdea_static_relative_permittivity(&s->material);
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
  lm->mass_density = s->material.density * H * H / mu0;
  lm->hanging_mass_scale = 1.0 / (HFDEA_TWO_PI * mu0 * H);
  lm->damping = s->load.mass_damping / (HFDEA_TWO_PI * mu0 * H);
  lm->wall_mass = s->material.density * HFDEA_PI *
                  (g->outer_radius * g->outer_radius - g->inner_radius * g->inner_radius) *
                  g->length;
  lm->n_branches = s->material.n_branches;
  for (int k = 0; k < s->material.n_branches; k++) {
    lm->branch_G[k] = s->material.branch[k].shear_modulus / mu0;
    lm->branch_tau[k] = s->material.branch[k].relaxation_time;
  }
  hfdea_model_debye_terms(s, &lm->debye);
  if (rc == HFDEA_OK) rc = lf_build(lm);
  if (rc != HFDEA_OK) {
    lf_destroy(&lm->base);
    HFDEA_CALL(rc);
  }
  *out = &lm->base;
  return HFDEA_OK;
}

/* ---- dynamics ------------------------------------------------------------ */

enum { LF_NU = 4 }; /* displacement dofs of an element: u_r(3), w */

static int lf_udof(int k) { return k < 3 ? RAD_UR + k : RAD_W; }

static void lf_ucols(const hfdea_radial_qp *q, double L0, hfdea_bcol B[LF_NU]) {
  for (int k = 0; k < 3; k++)
    B[k] = (hfdea_bcol){2, {HFDEA_PT_FRR, HFDEA_PT_FTT, 0}, {q->dNdR[k], q->N[k] / q->R, 0}};
  B[3] = (hfdea_bcol){1, {HFDEA_PT_FZZ, 0, 0}, {-1.0 / L0, 0, 0}};
}

static hfdea_index lf_aidx(const lf_model *lm, int e, int g, int k, int c) {
  return (((hfdea_index)e * HFDEA_GAUSS_1D + g) * lm->n_branches + k) * HFDEA_SYM4_N + c;
}

/* The Debye terms act on the displacement dofs and the potentials: u_r(3), w, φ(3). */
enum { LF_ND = LF_NU + 3 };

static int lf_xdof(int k) { return k < LF_NU ? lf_udof(k) : RAD_PHI + (k - LF_NU); }

/* Debye variable index of (element, Gauss point, term, component), after the branches'. */
static hfdea_index lf_pidx(const lf_model *lm, int e, int g, int k, int c) {
  return lm->n_int_branch +
         (((hfdea_index)e * HFDEA_GAUSS_1D + g) * lm->debye.n + k) * HFDEA_DEBYE_NP + c;
}

static hfdea_index lf_debye_pairs_per_element(const lf_model *lm) {
  if (!lm->debye.n) return 0;
  return LF_ND * LF_ND + (hfdea_index)HFDEA_GAUSS_1D * lm->debye.n *
                             (2 * LF_ND * HFDEA_DEBYE_NP + HFDEA_DEBYE_NP);
}

/* Element e's point states, weights and B columns over its LF_ND dofs
 * (lm->ue gathered). */
static void lf_debye_points(const lf_model *lm, int e, double pt[][HFDEA_PT_NVAR], double *w,
                            hfdea_bcol *B) {
  for (int g = 0; g < HFDEA_GAUSS_1D; g++) {
    const hfdea_radial_qp *q = &lm->qp[e][g];
    hfdea_radial_point_state(q, lm->L0, lm->ue, pt[g], NULL);
    w[g] = q->weight * lm->L0;
    lf_ucols(q, lm->L0, B + g * LF_ND);
    for (int k = 0; k < 3; k++)
      B[g * LF_ND + LF_NU + k] = (hfdea_bcol){1, {HFDEA_PT_ER, 0, 0}, {-q->dNdR[k], 0, 0}};
  }
}

/* Element e's Debye terms at (x in lm->ue, P): r (global) += forces and
 * charges; gP, jac (the element's pairs, or NULL) as hfdea_model_debye_element. */
static int lf_debye_element(lf_model *lm, int e, const double *P, double *r, double *gP,
                            double *jac) {
  double pt[HFDEA_GAUSS_1D][HFDEA_PT_NVAR], w[HFDEA_GAUSS_1D], r_x[LF_ND] = {0};
  hfdea_bcol B[HFDEA_GAUSS_1D * LF_ND];
  lf_debye_points(lm, e, pt, w, B);
  const int rc = hfdea_model_debye_element(&lm->debye, HFDEA_GAUSS_1D,
                                           (const double (*)[HFDEA_PT_NVAR])pt, w, B, LF_ND, P,
                                           r_x, gP, jac);
  for (int i = 0; i < LF_ND && rc == HFDEA_OK; i++) {
    const hfdea_index gi = lm->ldof[e][lf_xdof(i)];
    if (gi >= 0) r[gi] += r_x[i];
  }
  return rc;
}

static hfdea_index lf_pairs_per_element(const lf_model *lm) {
  return LF_NU * LF_NU +
         (hfdea_index)HFDEA_GAUSS_1D * lm->n_branches * (2 * LF_NU * HFDEA_SYM4_N + HFDEA_SYM4_N);
}

static int lf_build_dynamics(lf_model *lm) {
  const hfdea_index n = lm->base.n;
  lm->is_disp = calloc((size_t)n, 1);
  const size_t nm = (size_t)lm->nr * 9 + 1;
  lm->mass_row = malloc(sizeof(hfdea_index) * nm);
  lm->mass_col = malloc(sizeof(hfdea_index) * nm);
  lm->mass_val = malloc(sizeof(double) * nm);
  if (!lm->is_disp || !lm->mass_row || !lm->mass_col || !lm->mass_val)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "mass matrix");
  for (int i = 0; i < lm->n_nodes; i++) lm->is_disp[lm->node_dof[i][0]] = 1;
  lm->is_disp[lm->base.w_index] = 1;
  hfdea_index c = 0;
  for (int e = 0; e < lm->nr; e++)
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        double v = 0;
        for (int g = 0; g < HFDEA_GAUSS_1D; g++)
          v += lm->qp[e][g].weight * lm->qp[e][g].N[a] * lm->qp[e][g].N[b];
        lm->mass_row[c] = lm->ldof[e][RAD_UR + a];
        lm->mass_col[c] = lm->ldof[e][RAD_UR + b];
        lm->mass_val[c++] = lm->mass_density * lm->L0 * v;
      }
  /* last: the hanging mass and a third of the wall (u_z linear in Z) on w */
  lm->mass_row[c] = lm->mass_col[c] = lm->base.w_index;
  lm->mass_val[c++] = 0.0;
  lm->n_mass = c;
  /* internal variables: the branches' A, then the Debye terms' P */
  lm->n_int_branch = lm->n_branches ? lf_aidx(lm, lm->nr, 0, 0, 0) : 0;
  lm->n_int = lf_pidx(lm, lm->nr, 0, 0, 0);
  const hfdea_index per = lm->n_branches ? lf_pairs_per_element(lm) : 0;
  const hfdea_index per_d = lf_debye_pairs_per_element(lm);
  lm->n_pairs_branch = per * lm->nr;
  lm->n_int_pairs = lm->n_pairs_branch + per_d * lm->nr;
  if (!lm->n_int) return HFDEA_OK;
  lm->int_row = malloc(sizeof(hfdea_index) * (size_t)lm->n_int_pairs);
  lm->int_col = malloc(sizeof(hfdea_index) * (size_t)lm->n_int_pairs);
  if (!lm->int_row || !lm->int_col) HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal pattern");
  hfdea_index udof[LF_ND],
      a0[HFDEA_GAUSS_1D * (HFDEA_MAX_BRANCHES > HFDEA_MAX_DEBYE_TERMS ? HFDEA_MAX_BRANCHES
                                                                     : HFDEA_MAX_DEBYE_TERMS)];
  for (int e = 0; e < lm->nr; e++) {
    for (int i = 0; i < LF_ND; i++) udof[i] = lm->ldof[e][lf_xdof(i)];
    int q = 0;
    for (int g = 0; g < HFDEA_GAUSS_1D; g++)
      for (int k = 0; k < lm->n_branches; k++) a0[q++] = n + lf_aidx(lm, e, g, k, 0);
    if (q)
      hfdea_model_internal_pairs(udof, LF_NU, a0, q, HFDEA_SYM4_N, lm->int_row + per * e,
                                 lm->int_col + per * e);
    q = 0;
    for (int g = 0; g < HFDEA_GAUSS_1D; g++)
      for (int k = 0; k < lm->debye.n; k++) a0[q++] = n + lf_pidx(lm, e, g, k, 0);
    const hfdea_index o = lm->n_pairs_branch + per_d * e;
    if (q)
      hfdea_model_internal_pairs(udof, LF_ND, a0, q, HFDEA_DEBYE_NP, lm->int_row + o,
                                 lm->int_col + o);
  }
  return HFDEA_OK;
}

static int lf_dynamics(hfdea_model *m, hfdea_dynamics *d) {
  lf_model *lm = (lf_model *)m;
  if (!lm->is_disp) HFDEA_CALL(lf_build_dynamics(lm));
  lm->mass_val[lm->n_mass - 1] =
      (lm->control.hanging_mass + lm->wall_mass / 3.0) * lm->hanging_mass_scale;
  *d = (hfdea_dynamics){.is_displacement = lm->is_disp, .n_mass = lm->n_mass,
                        .mass_row = lm->mass_row, .mass_col = lm->mass_col,
                        .mass_val = lm->mass_val, .w_damping = lm->damping,
                        .n_internal = lm->n_int, .n_internal_pairs = lm->n_int_pairs,
                        .internal_row = lm->int_row, .internal_col = lm->int_col,
                        .charged_internal = lm->debye.n > 0,
                        .maxwell_branches = lm->n_branches > 0};
  return HFDEA_OK;
}

static int lf_internal_relaxed(hfdea_model *m, const double *x, double *A) {
  lf_model *lm = (lf_model *)m;
  for (int e = 0; e < lm->nr; e++) {
    gather(lm->ldof[e], x, lm->ue);
    for (int g = 0; g < HFDEA_GAUSS_1D; g++) {
      double pt[HFDEA_PT_NVAR], cinv[HFDEA_SYM4_N];
      hfdea_radial_point_state(&lm->qp[e][g], lm->L0, lm->ue, pt, NULL);
      if (hfdea_maxwell_relaxed(pt, cinv) != HFDEA_OK)
        HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d in the initial state", e);
      for (int k = 0; k < lm->n_branches; k++)
        for (int c = 0; c < HFDEA_SYM4_N; c++) A[lf_aidx(lm, e, g, k, c)] = cinv[c];
    }
    if (!lm->debye.n) continue;
    double pt[HFDEA_GAUSS_1D][HFDEA_PT_NVAR], w[HFDEA_GAUSS_1D];
    hfdea_bcol B[HFDEA_GAUSS_1D * LF_ND];
    lf_debye_points(lm, e, pt, w, B);
    if (hfdea_model_debye_relaxed(&lm->debye, HFDEA_GAUSS_1D,
                                  (const double (*)[HFDEA_PT_NVAR])pt,
                                  A + lf_pidx(lm, e, 0, 0, 0)) != HFDEA_OK)
      HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d in the initial state", e);
  }
  return HFDEA_OK;
}

static int lf_internal_eval(hfdea_model *m, const double *x, const double *A, double *r,
                            double *gA, double *jac) {
  lf_model *lm = (lf_model *)m;
  const hfdea_index per = lf_pairs_per_element(lm), per_d = lf_debye_pairs_per_element(lm);
  for (int e = 0; e < lm->nr; e++) {
    gather(lm->ldof[e], x, lm->ue);
    if (lm->debye.n) {
      const hfdea_index p0 = lf_pidx(lm, e, 0, 0, 0);
      const int rc = lf_debye_element(lm, e, A + p0, r, gA + p0,
                                      jac ? jac + lm->n_pairs_branch + per_d * e : NULL);
      if (rc != HFDEA_OK) return rc;
    }
    if (!lm->n_branches) continue;
    double r_u[LF_NU] = {0};
    double *J = jac ? jac + per * e : NULL;
    double *K_uu = J, *blocks = J ? J + LF_NU * LF_NU : NULL;
    if (J) memset(K_uu, 0, sizeof(double) * LF_NU * LF_NU);
    for (int g = 0; g < HFDEA_GAUSS_1D; g++) {
      const hfdea_radial_qp *q = &lm->qp[e][g];
      double pt[HFDEA_PT_NVAR];
      hfdea_radial_point_state(q, lm->L0, lm->ue, pt, NULL);
      hfdea_bcol B[LF_NU];
      lf_ucols(q, lm->L0, B);
      const hfdea_index a0 = lf_aidx(lm, e, g, 0, 0);
      const int rc = hfdea_visco_qp(lm->n_branches, lm->branch_G, lm->branch_tau, pt, A + a0, B,
                                    LF_NU, q->weight * lm->L0, r_u, gA + a0, K_uu, blocks);
      if (rc != HFDEA_OK) return rc;
      if (blocks) blocks += lm->n_branches * HFDEA_VISCO_BLOCK(LF_NU);
    }
    for (int i = 0; i < LF_NU; i++) {
      const hfdea_index gi = lm->ldof[e][lf_udof(i)];
      if (gi >= 0) r[gi] += r_u[i];
    }
  }
  return HFDEA_OK;
}

/* ---- bulk viscosity: p rows gain τ_b J̇ ------------------------------------ */

/* r += the rate terms at (x, ẋ); J (NULL: skip) += their ∂/∂x + cj ∂/∂ẋ on
 * the static pattern. */
static int lf_rate_terms(hfdea_model *m, const double *x, const double *xdot, double cj,
                         double *r, double *J) {
  lf_model *mm = (lf_model *)m;
  const double tau_b = m->bulk_damping_time, tau_v = m->wall_damping_time;
  if (!(tau_b > 0.0) && !(tau_v > 0.0)) return HFDEA_OK;
  const size_t per = (size_t)RAD_NLOC * RAD_NLOC;
  double ue_dot[RAD_NLOC];
  for (int e = 0; e < mm->nr; e++) {
    gather(mm->ldof[e], x, mm->ue);
    gather(mm->ldof[e], xdot, ue_dot);
    const hfdea_index *slot = mm->slot + (size_t)e * per;
    for (int g = 0; g < HFDEA_GAUSS_1D; g++) {
      const hfdea_radial_qp *q = &mm->qp[e][g];
      double pt[HFDEA_PT_NVAR], rate[HFDEA_PT_NVAR];
      hfdea_radial_point_state(q, mm->L0, mm->ue, pt, NULL);
      hfdea_radial_point_state(q, mm->L0, ue_dot, rate, NULL);
      rate[HFDEA_PT_FRR] -= 1.0; /* Ḟ has no identity part */
      rate[HFDEA_PT_FZZ] -= 1.0;
      rate[HFDEA_PT_FTT] -= 1.0;
      hfdea_bcol B[LF_NU];
      lf_ucols(q, mm->L0, B);
      const double w = q->weight * mm->L0;
      /* bulk viscosity in the pressure rows: p = κ (J - 1 + τ_b J̇) */
      double Jdot, dJ[HFDEA_PT_NVAR], dJdot[HFDEA_PT_NVAR];
      hfdea_point_jdot(pt, rate, &Jdot, dJ, dJdot);
      for (int k = 0; k < 2; k++) {
        const hfdea_index row = mm->ldof[e][RAD_P + k];
        if (row >= 0) r[row] += w * tau_b * q->Np[k] * Jdot;
      }
      /* Kelvin-Voigt viscosity in the momentum rows */
      double P[HFDEA_PT_NVAR], dPdx[HFDEA_PT_NVAR][HFDEA_PT_NVAR], dPdxd[HFDEA_PT_NVAR][HFDEA_PT_NVAR];
      hfdea_point_kelvin_voigt(tau_v, pt, rate, P, J ? dPdx : NULL, dPdxd);
      for (int i = 0; i < LF_NU; i++) {
        const hfdea_index gi = mm->ldof[e][lf_udof(i)];
        double s = 0;
        for (int a = 0; a < B[i].n; a++) s += B[i].coef[a] * P[B[i].var[a]];
        if (gi >= 0) r[gi] += w * s;
      }
      if (!J) continue;
      for (int j = 0; j < LF_NU; j++) {
        double cx = 0, cxd = 0;
        for (int a = 0; a < B[j].n; a++) {
          cx += dJdot[B[j].var[a]] * B[j].coef[a];
          cxd += dJ[B[j].var[a]] * B[j].coef[a];
        }
        for (int k = 0; k < 2; k++) {
          const hfdea_index sl = slot[(size_t)(RAD_P + k) * RAD_NLOC + lf_udof(j)];
          if (sl < 0) continue;
          J[sl] += w * tau_b * q->Np[k] * (cx + cj * cxd);
        }
        for (int i = 0; i < LF_NU; i++) {
          const hfdea_index sl = slot[(size_t)lf_udof(i) * RAD_NLOC + lf_udof(j)];
          if (sl < 0) continue;
          double hx = 0, hxd = 0;
          for (int a = 0; a < B[i].n; a++)
            for (int b = 0; b < B[j].n; b++) {
              const double cc = B[i].coef[a] * B[j].coef[b];
              hx += cc * dPdx[B[i].var[a]][B[j].var[b]];
              hxd += cc * dPdxd[B[i].var[a]][B[j].var[b]];
            }
          J[sl] += w * (hx + cj * hxd);
        }
      }
    }
  }
  return HFDEA_OK;
}

static int lf_internal_energy(hfdea_model *m, const double *x, const double *A,
                              double *stored, double *dissipation) {
  lf_model *lm = (lf_model *)m;
  double e2[2] = {0.0, 0.0};
  for (int e = 0; e < lm->nr; e++) {
    gather(lm->ldof[e], x, lm->ue);
    if (lm->debye.n) {
      double pt[HFDEA_GAUSS_1D][HFDEA_PT_NVAR], w[HFDEA_GAUSS_1D];
      hfdea_bcol B[HFDEA_GAUSS_1D * LF_ND];
      lf_debye_points(lm, e, pt, w, B);
      if (hfdea_model_debye_energy(&lm->debye, HFDEA_GAUSS_1D,
                                   (const double (*)[HFDEA_PT_NVAR])pt, w,
                                   A + lf_pidx(lm, e, 0, 0, 0), e2) != HFDEA_OK)
        HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
    }
    for (int g = 0; g < HFDEA_GAUSS_1D && lm->n_branches; g++) {
      const hfdea_radial_qp *q = &lm->qp[e][g];
      double pt[HFDEA_PT_NVAR];
      hfdea_radial_point_state(q, lm->L0, lm->ue, pt, NULL);
      for (int k = 0; k < lm->n_branches; k++)
        if (hfdea_visco_qp_energy(lm->branch_G[k], lm->branch_tau[k], pt,
                                  A + lf_aidx(lm, e, g, k, 0), q->weight * lm->L0, e2) != HFDEA_OK)
          HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
    }
  }
  /* scaled energy density μ0, volume H³ per radian */
  const double H = m->length_scale, scale = HFDEA_TWO_PI * m->stress_scale * H * H * H;
  *stored = scale * e2[0];
  *dissipation = scale * e2[1];
  return HFDEA_OK;
}

/* The Debye polarization's part of the inner electrode's charge: the V_e
 * row of the terms' free residual, in C (0 without terms). */
static int lf_internal_charge(hfdea_model *m, const double *x, const double *A, double *charge) {
  lf_model *lm = (lf_model *)m;
  *charge = 0.0;
  if (!lm->debye.n) return HFDEA_OK;
  const hfdea_index ve = m->ve_index;
  double gP[HFDEA_GAUSS_1D * HFDEA_MAX_DEBYE_TERMS * HFDEA_DEBYE_NP], q = 0.0;
  for (int e = 0; e < lm->nr; e++) {
    int holds = 0;
    for (int i = 0; i < 3; i++) holds |= lm->ldof[e][RAD_PHI + i] == ve;
    if (!holds) continue;
    gather(lm->ldof[e], x, lm->ue);
    /* the element's own residual: only its V_e entries are kept */
    double pt[HFDEA_GAUSS_1D][HFDEA_PT_NVAR], w[HFDEA_GAUSS_1D], r_x[LF_ND] = {0};
    hfdea_bcol B[HFDEA_GAUSS_1D * LF_ND];
    lf_debye_points(lm, e, pt, w, B);
    if (hfdea_model_debye_element(&lm->debye, HFDEA_GAUSS_1D,
                                  (const double (*)[HFDEA_PT_NVAR])pt, w, B, LF_ND,
                                  A + lf_pidx(lm, e, 0, 0, 0), r_x, gP, NULL) != HFDEA_OK)
      HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
    for (int i = 0; i < LF_ND; i++)
      if (lm->ldof[e][lf_xdof(i)] == ve) q += r_x[i];
  }
  *charge = -HFDEA_TWO_PI * lm->permittivity * m->voltage_scale * m->length_scale * q;
  return HFDEA_OK;
}

/* The rate terms add to the w row (its dof is a displacement): under
 * length control that row stays the replacement w - target. */
static int lf_rate_residual(hfdea_model *m, const double *x, const double *xdot, double *r) {
  lf_model *lm = (lf_model *)m;
  int rc = lf_residual(m, x, r); /* > 0: an inverted element, passed on */
  if (rc == HFDEA_OK) rc = lf_rate_terms(m, x, xdot, 0.0, r, NULL);
  if (rc == HFDEA_OK && lm->control.length_control) r[m->w_index] = x[m->w_index] - lm->w_target;
  return rc;
}

static int lf_rate_jacobian(hfdea_model *m, const double *x, const double *xdot, double cj,
                            hfdea_index *colptr, hfdea_index *rowval, double *val) {
  lf_model *lm = (lf_model *)m;
  int rc = lf_jacobian(m, x, colptr, rowval, val);
  /* the residual part is not needed: the work array takes it */
  if (rc == HFDEA_OK) rc = lf_rate_terms(m, x, xdot, cj, lm->work_residual, val);
  if (rc == HFDEA_OK && lm->control.length_control) {
    for (hfdea_index k = 0; k < lm->n_w_row_slots; k++) val[lm->w_row_slots[k]] = 0.0;
    val[lm->w_diag_slot] = 1.0;
  }
  return rc;
}

/* ---- the potential whose gradient is the residual ------------------------- */

static int lf_energy(hfdea_model *m, const double *x, double *potential) {
  lf_model *lm = (lf_model *)m;
  double pi = 0.0;
  for (int e = 0; e < lm->nr; e++) {
    gather(lm->ldof[e], x, lm->ue);
    for (int g = 0; g < HFDEA_GAUSS_1D; g++) {
      double pt[HFDEA_PT_NVAR], p;
      hfdea_radial_point_state(&lm->qp[e][g], lm->L0, lm->ue, pt, &p);
      hfdea_point_eval ev;
      if (hfdea_point_enthalpy(&lm->prm, pt, p, 0, &ev) != HFDEA_OK)
        HFDEA_ERROR(HFDEA_ERR_PHYSICS, "inverted element %d", e);
      pi += lm->qp[e][g].weight * lm->L0 * ev.psi;
    }
  }
  pi += (lm->mass_force + lm->extra_weight) * x[m->w_index];
  if (lm->sealed) {
    const double P = x[lm->p_index];
    pi += P * (lm->G0 - bore_G(lm, x, NULL, NULL)) - 0.5 * P * P * lm->G0_over_K;
  }
  const double H = m->length_scale;
  *potential = HFDEA_TWO_PI * m->stress_scale * H * H * H * pi;
  return HFDEA_OK;
}
