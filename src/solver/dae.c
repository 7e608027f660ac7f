/* The DAE's layout, its residual and the observation of a state
 * (solver/dae.h says what the state and the rows are).
 *
 * The layout is fixed at creation: which static unknowns carry a velocity
 * (the displacements with mass; a held w has none), where the internal
 * variables and the circuit's charge sit.  The residual and the
 * observables take the state in plain arrays, so the IDA driver
 * (transient.c), the small-signal solves and a caller of its own evaluate
 * the same F and read a state the same way. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "core/constants.h"
#include "hfdea/status.h"
#include "solver/dae_impl.h"

/* Relative step of the forward difference that gives the current (1): the
 * largest unknown moves by this fraction.  √ε balances the difference's
 * truncation (~ the step, relative) against round-off in the charge (~ ε
 * over the step): both ~1e-8 of the current, far below the integration's
 * error in it (~1e-4). */
#define CURRENT_FD_STEP 1e-8

static int setup_layout(hfdea_dae *dae) {
  hfdea_model *m = dae->model;
  const hfdea_index n = m->n;
  dae->n = n;
  dae->vel_of = malloc(sizeof(hfdea_index) * (size_t)n);
  dae->disp_of = malloc(sizeof(hfdea_index) * (size_t)n);
  if (!dae->vel_of || !dae->disp_of) HFDEA_ERROR(HFDEA_ERR_MEMORY, "DAE layout");
  dae->nv = 0;
  dae->w_vel = -1;
  /* a displacement without mass (a massless wall, density 0) stays
   * quasi-static: no velocity, its momentum row is algebraic */
  unsigned char *has_mass = calloc((size_t)n, 1);
  if (!has_mass) HFDEA_ERROR(HFDEA_ERR_MEMORY, "DAE layout");
  for (hfdea_index k = 0; k < dae->dyn.n_mass; k++)
    if (dae->dyn.mass_row[k] == dae->dyn.mass_col[k] && dae->dyn.mass_val[k] > 0.0)
      has_mass[dae->dyn.mass_row[k]] = 1;
  for (hfdea_index i = 0; i < n; i++) {
    const int moving = dae->dyn.is_displacement[i] && has_mass[i] &&
                       !(i == m->w_index && dae->prm.control.length_control);
    dae->vel_of[i] = moving ? dae->nv : -1;
    if (moving) dae->disp_of[dae->nv++] = i;
  }
  free(has_mass);
  if (dae->vel_of[m->w_index] >= 0) dae->w_vel = dae->vel_of[m->w_index];
  dae->na = dae->dyn.n_internal;
  dae->nq = dae->prm.series_resistance > 0.0 ? 1 : 0;
  dae->N = n + dae->nv + dae->na + dae->nq;
  dae->Nz = n + dae->nq; /* the velocities and the internal variables eliminated */
  dae->q_index = dae->nq ? n + dae->nv + dae->na : -1;
  /* charge of one unit of q̂ is 2π ε V_ref H = 2π μ0 H³ / V_ref */
  const double H = m->length_scale;
  dae->charge_scale = HFDEA_TWO_PI * m->stress_scale * H * H * H / m->voltage_scale;
  dae->R_hat = dae->prm.series_resistance * dae->charge_scale / m->voltage_scale;
  return HFDEA_OK;
}

/* The work arrays of the model's Jacobian pieces and the residual. */
static int work_arrays(hfdea_dae *dae) {
  const hfdea_model *m = dae->model;
  dae->s_nnz = m->nnz;
  dae->s_colptr = malloc(sizeof(hfdea_index) * (size_t)(m->n + 1));
  dae->s_rowval = malloc(sizeof(hfdea_index) * (size_t)m->nnz);
  dae->s_val = malloc(sizeof(double) * (size_t)m->nnz);
  dae->internal_val = malloc(sizeof(double) * (size_t)(dae->dyn.n_internal_pairs + 1));
  dae->r_static = malloc(sizeof(double) * (size_t)m->n);
  dae->gA = malloc(sizeof(double) * (size_t)(dae->na + 1));
  dae->x_work = malloc(sizeof(double) * (size_t)dae->N);
  if (!dae->s_colptr || !dae->s_rowval || !dae->s_val || !dae->internal_val || !dae->r_static ||
      !dae->gA || !dae->x_work)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "DAE work arrays");
  return HFDEA_OK;
}

int hfdea_dae_create(hfdea_model *m, const double *x0, const hfdea_transient_params *prm,
                     hfdea_dae **out) {
  *out = NULL;
  hfdea_dae *dae = calloc(1, sizeof *dae);
  if (!dae) HFDEA_ERROR(HFDEA_ERR_MEMORY, "DAE");
  dae->model = m;
  dae->prm = *prm;
  dae->t_segment_end = INFINITY;
  int rc = m->ops->set_control(m, &prm->control);
  if (rc == HFDEA_OK) rc = m->ops->dynamics(m, &dae->dyn);
  if (rc == HFDEA_OK) rc = setup_layout(dae);
  if (rc == HFDEA_OK) rc = work_arrays(dae);
  if (rc == HFDEA_OK) rc = hfdea_dae_internal_setup(dae);
  if (rc == HFDEA_OK) rc = hfdea_dae_condensed_pattern(dae, x0);
  if (rc != HFDEA_OK) {
    hfdea_dae_free(&dae);
    return rc;
  }
  *out = dae;
  return HFDEA_OK;
}

void hfdea_dae_free(hfdea_dae **ptr) {
  if (!ptr || !*ptr) return;
  hfdea_dae *dae = *ptr;
  hfdea_dae_slot_map_release(&dae->full);
  hfdea_dae_slot_map_release(&dae->cond);
  free(dae->cond_base);
  free(dae->s_rate);
  hfdea_dae_internal_release(dae);
  void *arrays[] = {dae->full_val, dae->moving_mass_row, dae->moving_mass_col,
                    dae->moving_mass_val, dae->vel_of, dae->disp_of, dae->s_colptr,
                    dae->s_rowval, dae->s_val, dae->internal_val, dae->r_static, dae->gA,
                    dae->x_work};
  for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; k++) free(arrays[k]);
  free(dae);
  *ptr = NULL;
}

hfdea_index hfdea_dae_size(const hfdea_dae *dae) { return dae->N; }

int hfdea_dae_initial_state(hfdea_dae *dae, const double *x0, double *y, double *yp) {
  hfdea_model *m = dae->model;
  memset(y, 0, sizeof(double) * (size_t)dae->N);
  memset(yp, 0, sizeof(double) * (size_t)dae->N);
  memcpy(y, x0, sizeof(double) * (size_t)dae->n);
  HFDEA_CALL(m->ops->set_control(m, &dae->prm.control));
  if (dae->na) HFDEA_CALL(m->ops->internal_relaxed(m, x0, y + dae->n + dae->nv));
  if (dae->nq) {
    hfdea_observables o;
    HFDEA_CALL(m->ops->observe(m, x0, &o));
    y[dae->q_index] = o.charge / dae->charge_scale;
  }
  return HFDEA_OK;
}

void hfdea_dae_set_segment_end(hfdea_dae *dae, double t_end) { dae->t_segment_end = t_end; }

double hfdea_dae_source(const hfdea_dae *dae, double t) { return hfdea_dae_source_at(dae, t); }

int hfdea_dae_residual(hfdea_dae *dae, double t, const double *y, const double *yp, double *r) {
  const double t0 = hfdea_wall_clock();
  hfdea_model *m = dae->model;
  const hfdea_control c = hfdea_dae_control_at(dae, t, y);
  m->ops->set_control(m, &c);
  int rc = m->ops->rate_residual(m, y, yp, dae->r_static);
  if (rc == HFDEA_OK && dae->na) {
    /* a replaced row (w held, V_e prescribed) stays the replacement: the
     * internal variables' forces and charges go to the free rows only */
    const double rw = dae->r_static[m->w_index], rve = dae->r_static[m->ve_index];
    rc = m->ops->internal_eval(m, y, y + dae->n + dae->nv, dae->r_static, dae->gA, NULL);
    if (dae->prm.control.length_control) dae->r_static[m->w_index] = rw;
    if (!dae->nq) dae->r_static[m->ve_index] = rve;
  }
  if (rc != HFDEA_OK) {
    dae->residual_seconds += hfdea_wall_clock() - t0;
    return rc > 0 ? 1 : -1;
  }
  const double *v = y + dae->n, *vp = yp + dae->n;
  for (hfdea_index i = 0; i < dae->n; i++) {
    const hfdea_index k = dae->vel_of[i];
    if (k >= 0) {
      r[i] = yp[i] - v[k];
      r[dae->n + k] = dae->r_static[i];
    } else {
      r[i] = dae->r_static[i];
    }
  }
  for (hfdea_index t_ = 0; t_ < dae->dyn.n_mass; t_++) {
    const hfdea_index ki = dae->vel_of[dae->dyn.mass_row[t_]];
    const hfdea_index kj = dae->vel_of[dae->dyn.mass_col[t_]];
    if (ki >= 0 && kj >= 0) r[dae->n + ki] += dae->dyn.mass_val[t_] * vp[kj];
  }
  if (dae->w_vel >= 0) r[dae->n + dae->w_vel] += dae->dyn.w_damping * v[dae->w_vel];
  for (hfdea_index k = 0; k < dae->na; k++) {
    const hfdea_index a = dae->n + dae->nv + k;
    r[a] = yp[a] + dae->gA[k];
  }
  if (dae->nq) {
    const hfdea_index q = dae->q_index;
    const double Vs = hfdea_dae_source_at(dae, t) / m->voltage_scale;
    r[q] = dae->R_hat * yp[q] - (Vs - y[m->ve_index]) + dae->R_hat * dae->prm.leakage_rate * y[q];
  }
  dae->residual_seconds += hfdea_wall_clock() - t0;
  return 0;
}

/* The electrode charge of state y (C), by the model's charge-only
 * evaluation where it has one. */
static int charge_of(hfdea_dae *dae, const double *y, double *q) {
  hfdea_model *m = dae->model;
  if (m->ops->charge) {
    HFDEA_CALL(m->ops->charge(m, y, q));
  } else {
    hfdea_observables o;
    HFDEA_CALL(m->ops->observe(m, y, &o));
    *q = o.charge;
  }
  double qi;
  HFDEA_CALL(hfdea_dae_internal_charge(dae, y, &qi));
  *q += qi;
  return HFDEA_OK;
}

int hfdea_dae_internal_charge(hfdea_dae *dae, const double *y, double *q) {
  hfdea_model *m = dae->model;
  *q = 0.0;
  if (!dae->dyn.charged_internal || !m->ops->internal_charge) return HFDEA_OK;
  return m->ops->internal_charge(m, y, y + dae->n + dae->nv, q);
}

/* The Maxwell branches' share of the observed reactions (observe gives
 * the elastic and electric stresses' only): the model's own, or the row w
 * of the branches' forces (a model without clamp dofs: the long fiber,
 * whose clamp force is its hold force plus the wall's weight). */
static int internal_reactions(hfdea_dae *dae, const double *y, hfdea_observables *o) {
  hfdea_model *m = dae->model;
  if (!dae->dyn.maxwell_branches) return HFDEA_OK;
  const double *A = y + dae->n + dae->nv;
  if (m->ops->internal_reactions)
    return m->ops->internal_reactions(m, y, A, &o->clamp_force, &o->hold_force);
  memset(dae->r_static, 0, sizeof(double) * (size_t)dae->n);
  const int rc = m->ops->internal_eval(m, y, A, dae->r_static, dae->gA, NULL);
  if (rc != HFDEA_OK) HFDEA_ERROR(HFDEA_ERR_PHYSICS, "the branches' reactions: inverted element");
  const double f = -dae->r_static[m->w_index] * HFDEA_TWO_PI * m->stress_scale *
                   m->length_scale * m->length_scale;
  o->hold_force += f;
  o->clamp_force += f;
  return HFDEA_OK;
}

int hfdea_dae_observe(hfdea_dae *dae, double t, const double *y, const double *yp,
                      hfdea_transient_observables *out) {
  hfdea_model *m = dae->model;
  memset(out, 0, sizeof *out);
  const hfdea_control c = hfdea_dae_control_at(dae, t, y);
  HFDEA_CALL(m->ops->set_control(m, &c));
  HFDEA_CALL(m->ops->observe(m, y, &out->o));
  HFDEA_CALL(internal_reactions(dae, y, &out->o));
  double qi;
  HFDEA_CALL(hfdea_dae_internal_charge(dae, y, &qi));
  out->o.charge += qi; /* the Debye terms' polarization */
  out->time = t;
  out->source_voltage = hfdea_dae_source_at(dae, t);
  out->mass_velocity = -yp[m->w_index] * m->length_scale;
  if (dae->nq) {
    /* the source current feeds the electrode charge and the leakage */
    out->current =
        (yp[dae->q_index] + dae->prm.leakage_rate * y[dae->q_index]) * dae->charge_scale;
    return HFDEA_OK;
  }
  /* dq/dt = ∇q · ẋ by a forward directional difference from the state's own
   * charge: one more charge per history row instead of two */
  /* (and along Ṗ when the internal variables carry charge: Debye terms) */
  const hfdea_index a0 = dae->n + dae->nv, a1 = dae->dyn.charged_internal ? a0 + dae->na : a0;
  double norm = 0.0, xnorm = 0.0;
  for (hfdea_index i = 0; i < dae->n; i++) {
    norm = fmax(norm, fabs(yp[i]));
    xnorm = fmax(xnorm, fabs(y[i]));
  }
  for (hfdea_index i = a0; i < a1; i++) {
    norm = fmax(norm, fabs(yp[i]));
    xnorm = fmax(xnorm, fabs(y[i]));
  }
  double dqdt = 0.0;
  if (norm > 0.0) {
    const double h = CURRENT_FD_STEP * fmax(1.0, xnorm) / norm;
    double qp;
    for (hfdea_index i = 0; i < dae->n; i++) dae->x_work[i] = y[i] + h * yp[i];
    for (hfdea_index i = a0; i < a1; i++) dae->x_work[i] = y[i] + h * yp[i];
    HFDEA_CALL(charge_of(dae, dae->x_work, &qp));
    dqdt = (qp - out->o.charge) / h;
  }
  out->current = dqdt + dae->prm.leakage_rate * out->o.charge;
  return HFDEA_OK;
}

int hfdea_dae_energy(hfdea_dae *dae, double t, const double *y, double *kinetic,
                     double *potential) {
  hfdea_model *m = dae->model;
  const double *v = y + dae->n;
  const double H = m->length_scale;
  double ke = 0.0;
  for (hfdea_index k = 0; k < dae->dyn.n_mass; k++) {
    const hfdea_index ki = dae->vel_of[dae->dyn.mass_row[k]];
    const hfdea_index kj = dae->vel_of[dae->dyn.mass_col[k]];
    if (ki >= 0 && kj >= 0) ke += 0.5 * dae->dyn.mass_val[k] * v[ki] * v[kj];
  }
  *kinetic = HFDEA_TWO_PI * m->stress_scale * H * H * H * ke;
  const hfdea_control c = hfdea_dae_control_at(dae, t, y);
  HFDEA_CALL(m->ops->set_control(m, &c));
  HFDEA_CALL(m->ops->energy(m, y, potential));
  return HFDEA_OK;
}
