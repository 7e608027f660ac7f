/* The transient DAE's residual, its iteration matrices and the linear
 * solver IDA's Newton iteration uses.
 *
 * IDA's iteration matrix is G = ∂F/∂y + cj ∂F/∂ẏ on y = [x | v | A | q].
 * Its kinematic rows ẋ_i - v_k = 0 make the velocities trivial to
 * eliminate: a Newton correction satisfies cj δx_i - δv_k = b_i, so
 *   δv_k = cj δx_i - b_i,
 * and the momentum row of dof i becomes a row in δx alone, with the mass
 * and the drag folded in as cj (cj M + C), the effective stiffness of an
 * implicit structural step.  The Maxwell branches' internal variables A are
 * eliminated too, block by block (transient_internal.c).  The condensed
 * matrix on z = [x | q] has the static Jacobian's pattern: the size of the
 * elastic problem's, a factor with less than half the fill of G's, whose
 * AMD ordering cannot see that the velocity unknowns are free to eliminate.
 * The condensed system is the same linear system as G δ = b (the right-hand
 * side carries the eliminated rows: c_i = b_{n+k} + Σ_l (cj M + C)_kl b_l,
 * and the internal rows' -K_xA D⁻¹ b_A),
 * so Newton's iterates are those of a solve with G to round-off.
 *
 * The full matrix G is still built, on first use, for the small-signal
 * linearization and the FD Jacobian check (transient_linearize.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "solver/klu_linsol.h"
#include "solver/transient_impl.h"

/* Map an extended index (static < n, internal >= n) to a y index. */
static hfdea_index ext_col(const hfdea_transient *tr, hfdea_index c) {
  if (c < 0) return -1;
  return c < tr->n ? c : tr->n + tr->nv + (c - tr->n);
}

/* Row of the static equation i in the DAE: momentum rows move to n + k. */
static hfdea_index ext_row(const hfdea_transient *tr, hfdea_index r) {
  if (r < 0) return -1;
  if (r >= tr->n) return tr->n + tr->nv + (r - tr->n);
  return tr->vel_of[r] >= 0 ? tr->n + tr->vel_of[r] : r;
}

/* The source voltage at t.  The protocol is right-continuous at a jump, but
 * the segment that ends there is the dwell before it: up to and at its stop
 * time the source takes its left limit, so the state IDA returns at the stop
 * (and the steady row written from it) belongs to the old level whether IDA
 * solved there or interpolated to it; hfdea_transient_reinit_jump then
 * switches to the new level. */
double hfdea_tr_source_at(const hfdea_transient *tr, double t) {
  if (t >= tr->t_segment_end) t = nextafter(tr->t_segment_end, -INFINITY);
  return tr->prm.source(tr->prm.source_ctx, t);
}

/* The control at time t and state y (charge comes from the circuit). */
hfdea_control hfdea_tr_control_at(const hfdea_transient *tr, double t, const double *y) {
  hfdea_control c = tr->prm.control;
  c.lines_open = 1; /* resistive electrodes: the lines carry their nodes' charges */
  if (tr->nq) {
    c.charge_control = 1;
    c.charge = y[tr->q_index] * tr->charge_scale;
  } else {
    c.charge_control = 0;
    c.voltage = hfdea_tr_source_at(tr, t);
  }
  return c;
}

int hfdea_tr_residual(double t, N_Vector yy, N_Vector ypv, N_Vector rr, void *user) {
  hfdea_transient *tr = user;
  const double t0 = hfdea_wall_clock();
  const double *y = N_VGetArrayPointer(yy), *yp = N_VGetArrayPointer(ypv);
  double *r = N_VGetArrayPointer(rr);
  hfdea_model *m = tr->model;
  const hfdea_control c = hfdea_tr_control_at(tr, t, y);
  m->ops->set_control(m, &c);
  int rc = m->ops->rate_residual(m, y, yp, tr->r_static);
  if (rc == HFDEA_OK && tr->na) {
    /* a replaced row (w held, V_e prescribed) stays the replacement: the
     * internal variables' forces and charges go to the free rows only */
    const double rw = tr->r_static[m->w_index], rve = tr->r_static[m->ve_index];
    rc = m->ops->internal_eval(m, y, y + tr->n + tr->nv, tr->r_static, tr->gA, NULL);
    if (tr->prm.control.length_control) tr->r_static[m->w_index] = rw;
    if (!tr->nq) tr->r_static[m->ve_index] = rve;
  }
  if (rc != HFDEA_OK) {
    tr->residual_seconds += hfdea_wall_clock() - t0;
    return rc > 0 ? 1 : -1;
  }
  const double *v = y + tr->n, *vp = yp + tr->n;
  for (hfdea_index i = 0; i < tr->n; i++) {
    const hfdea_index k = tr->vel_of[i];
    if (k >= 0) {
      r[i] = yp[i] - v[k];
      r[tr->n + k] = tr->r_static[i];
    } else {
      r[i] = tr->r_static[i];
    }
  }
  for (hfdea_index t_ = 0; t_ < tr->dyn.n_mass; t_++) {
    const hfdea_index ki = tr->vel_of[tr->dyn.mass_row[t_]], kj = tr->vel_of[tr->dyn.mass_col[t_]];
    if (ki >= 0 && kj >= 0) r[tr->n + ki] += tr->dyn.mass_val[t_] * vp[kj];
  }
  if (tr->w_vel >= 0) r[tr->n + tr->w_vel] += tr->dyn.w_damping * v[tr->w_vel];
  for (hfdea_index k = 0; k < tr->na; k++) {
    const hfdea_index a = tr->n + tr->nv + k;
    r[a] = yp[a] + tr->gA[k];
  }
  if (tr->nq) {
    const hfdea_index q = tr->q_index;
    const double Vs = hfdea_tr_source_at(tr, t) / m->voltage_scale;
    r[q] = tr->R_hat * yp[q] - (Vs - y[m->ve_index]) + tr->R_hat * tr->prm.leakage_rate * y[q];
  }
  tr->residual_seconds += hfdea_wall_clock() - t0;
  return 0;
}

/* The model's Jacobian pieces at (t, y, ẏ, cj): the static rows' matrix
 * with the rate terms at cj, and the internal variables' pairs.  Returns 0,
 * or the IDA convention (> 0 recoverable, < 0 not) on failure. */
static int jacobian_pieces(hfdea_transient *tr, double t, double cj, const double *y,
                           const double *yp) {
  hfdea_model *m = tr->model;
  const hfdea_control c = hfdea_tr_control_at(tr, t, y);
  m->ops->set_control(m, &c);
  int rc = m->ops->rate_jacobian(m, y, yp, cj, tr->s_colptr, tr->s_rowval, tr->s_val);
  if (rc == HFDEA_OK && tr->na) {
    rc = m->ops->internal_eval(m, y, y + tr->n + tr->nv, tr->r_static, tr->gA, tr->internal_val);
    /* as the residual: no internal entries in a replaced row */
    const hfdea_index w = tr->prm.control.length_control ? m->w_index : -1;
    const hfdea_index ve = tr->nq ? -1 : m->ve_index;
    for (hfdea_index k = 0; k < tr->dyn.n_internal_pairs; k++) {
      const hfdea_index row = tr->dyn.internal_row[k];
      if (row >= 0 && (row == w || row == ve)) tr->internal_val[k] = 0.0;
    }
  }
  return rc == HFDEA_OK ? 0 : rc > 0 ? 1 : -1;
}

/* Values common to both matrices: the static rows with their rate terms,
 * the internal pieces, the internal variables' cj and the circuit's row. */
static void add_common(const hfdea_transient *tr, const hfdea_slot_map *s, double cj,
                       double *val) {
  for (hfdea_index k = 0; k < tr->s_nnz; k++)
    val[s->static_slot[k]] += tr->s_val[k];
  for (hfdea_index k = 0; k < tr->dyn.n_internal_pairs; k++)
    if (s->internal_slot[k] >= 0) val[s->internal_slot[k]] += tr->internal_val[k];
  for (hfdea_index k = 0; k < tr->na; k++)
    if (s->a_diag[k] >= 0) val[s->a_diag[k]] += cj;
  if (tr->nq) {
    val[s->q_q] += cj * tr->R_hat + tr->R_hat * tr->prm.leakage_rate;
    val[s->q_ve] += 1.0;
    val[s->ve_q] += 1.0; /* V_e row: free charge residual + q̂ */
  }
}

/* Zero the values of a matrix on pattern P and restore its index arrays
 * (SUNMatZero clears them too). */
static double *reset_matrix(SUNMatrix Jm, const hfdea_csc_pattern *P) {
  memcpy(SUNSparseMatrix_IndexPointers(Jm), P->colptr, sizeof(hfdea_index) * (size_t)(P->n + 1));
  memcpy(SUNSparseMatrix_IndexValues(Jm), P->rowval, sizeof(hfdea_index) * (size_t)P->nnz);
  double *val = SUNSparseMatrix_Data(Jm);
  memset(val, 0, sizeof(double) * (size_t)P->nnz);
  return val;
}

int hfdea_tr_full_jacobian(double t, double cj, N_Vector yy, N_Vector ypv, N_Vector rr,
                           SUNMatrix Jm, void *user, N_Vector t1, N_Vector t2, N_Vector t3) {
  (void)rr; (void)t1; (void)t2; (void)t3;
  hfdea_transient *tr = user;
  const double t0 = hfdea_wall_clock();
  const hfdea_slot_map *s = &tr->full;
  double *val = reset_matrix(Jm, &s->pattern);
  const int rc = jacobian_pieces(tr, t, cj, N_VGetArrayPointer(yy), N_VGetArrayPointer(ypv));
  if (rc == 0) {
    add_common(tr, s, cj, val);
    for (hfdea_index k = 0; k < tr->nv; k++) {
      val[s->kin_diag[k]] += cj;
      val[s->kin_vel[k]] -= 1.0;
    }
    for (hfdea_index k = 0; k < tr->dyn.n_mass; k++)
      if (s->mass_slot[k] >= 0) val[s->mass_slot[k]] += cj * tr->dyn.mass_val[k];
    if (s->damp_slot >= 0) val[s->damp_slot] += tr->dyn.w_damping;
  }
  tr->jacobian_seconds += hfdea_wall_clock() - t0;
  return rc;
}

int hfdea_tr_condensed_jacobian(double t, double cj, N_Vector yy, N_Vector ypv, N_Vector rr,
                                SUNMatrix Jm, void *user, N_Vector t1, N_Vector t2,
                                N_Vector t3) {
  (void)rr; (void)t1; (void)t2; (void)t3;
  hfdea_transient *tr = user;
  const double t0 = hfdea_wall_clock();
  const hfdea_slot_map *s = &tr->cond;
  double *val = reset_matrix(Jm, &s->pattern);
  const int rc = jacobian_pieces(tr, t, cj, N_VGetArrayPointer(yy), N_VGetArrayPointer(ypv));
  if (rc == 0) {
    add_common(tr, s, cj, val);
    /* the eliminated velocities: cj (cj M + C) on the momentum rows */
    for (hfdea_index k = 0; k < tr->dyn.n_mass; k++)
      if (s->mass_slot[k] >= 0) val[s->mass_slot[k]] += cj * cj * tr->dyn.mass_val[k];
    if (s->damp_slot >= 0) val[s->damp_slot] += cj * tr->dyn.w_damping;
    tr->cj_setup = cj;
  }
  const int erc = rc == 0 ? hfdea_tr_internal_eliminate(tr, cj, val) : rc;
  tr->jacobian_seconds += hfdea_wall_clock() - t0;
  return erc;
}

/* ---- patterns ------------------------------------------------------------- */

/* Both matrices' patterns in one pass: `row` maps the static equation i to
 * its matrix row, `col` an extended (static or internal) column, and the
 * velocity block (full matrix only) sits at n + k. */
typedef struct layout_map {
  int full;
} layout_map;

/* Matrix index of the static row / extended column r under map L. */
static hfdea_index map_row(const hfdea_transient *tr, const layout_map *L, hfdea_index r) {
  if (r < 0) return -1;
  /* z = [x | q]: the internal variables are eliminated (transient_internal.c) */
  if (!L->full) return r < tr->n ? r : -1;
  return ext_row(tr, r);
}

static hfdea_index map_col(const hfdea_transient *tr, const layout_map *L, hfdea_index c) {
  if (c < 0) return -1;
  return L->full ? ext_col(tr, c) : c < tr->n ? c : -1;
}

/* Matrix row and column of the mass entry k (both velocity-carrying), or -1. */
static void mass_entry(const hfdea_transient *tr, const layout_map *L, hfdea_index k,
                       hfdea_index *row, hfdea_index *col) {
  const hfdea_index i = tr->dyn.mass_row[k], j = tr->dyn.mass_col[k];
  const hfdea_index ki = tr->vel_of[i], kj = tr->vel_of[j];
  *row = *col = -1;
  if (ki < 0 || kj < 0) return;
  *row = L->full ? tr->n + ki : i;
  *col = L->full ? tr->n + kj : j;
}

static int build_slot_map(hfdea_transient *tr, const layout_map *L, hfdea_slot_map *s) {
  hfdea_model *m = tr->model;
  const hfdea_index n = tr->n, size = L->full ? tr->N : tr->Nz;
  /* the internal variables after v in y (eliminated from z), the charge last */
  const hfdea_index a0 = L->full ? n + tr->nv : -1, q = L->full ? tr->q_index : tr->Nz - 1;
  hfdea_pair_list pl;
  hfdea_pair_list_init(&pl, size);
  int rc = hfdea_pair_list_reserve(&pl, (size_t)tr->s_nnz + (size_t)tr->dyn.n_internal_pairs +
                                            2 * (size_t)tr->nv + (size_t)tr->dyn.n_mass +
                                            (size_t)tr->na + 4);
  for (hfdea_index j = 0; j < n && rc == HFDEA_OK; j++)
    for (hfdea_index k = tr->s_colptr[j]; k < tr->s_colptr[j + 1] && rc == HFDEA_OK; k++)
      rc = hfdea_pair_list_add(&pl, map_row(tr, L, tr->s_rowval[k]), j);
  for (hfdea_index k = 0; k < tr->dyn.n_internal_pairs && rc == HFDEA_OK; k++)
    rc = hfdea_pair_list_add(&pl, map_row(tr, L, tr->dyn.internal_row[k]),
                             map_col(tr, L, tr->dyn.internal_col[k]));
  for (hfdea_index k = 0; L->full && k < tr->nv && rc == HFDEA_OK; k++) {
    const hfdea_index i = tr->disp_of[k];
    rc = hfdea_pair_list_add(&pl, i, i);
    if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pl, i, n + k);
  }
  for (hfdea_index k = 0; k < tr->dyn.n_mass && rc == HFDEA_OK; k++) {
    hfdea_index r, c;
    mass_entry(tr, L, k, &r, &c);
    rc = hfdea_pair_list_add(&pl, r, c);
  }
  const hfdea_index wd = tr->w_vel < 0 ? -1 : L->full ? n + tr->w_vel : m->w_index;
  if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pl, wd, wd);
  for (hfdea_index k = 0; L->full && k < tr->na && rc == HFDEA_OK; k++)
    rc = hfdea_pair_list_add(&pl, a0 + k, a0 + k);
  if (!L->full && rc == HFDEA_OK) rc = hfdea_tr_internal_pattern(tr, &pl);
  if (tr->nq && rc == HFDEA_OK) {
    rc = hfdea_pair_list_add(&pl, q, q);
    if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pl, q, m->ve_index);
    if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pl, m->ve_index, q);
  }
  if (rc == HFDEA_OK) rc = hfdea_csc_pattern_build(&pl, &s->pattern);
  hfdea_pair_list_release(&pl);
  HFDEA_CALL(rc);
  const hfdea_csc_pattern *P = &s->pattern;
  s->static_slot = malloc(sizeof(hfdea_index) * (size_t)(tr->s_nnz ? tr->s_nnz : 1));
  s->internal_slot = malloc(sizeof(hfdea_index) * (size_t)(tr->dyn.n_internal_pairs + 1));
  s->mass_slot = malloc(sizeof(hfdea_index) * (size_t)(tr->dyn.n_mass + 1));
  s->a_diag = malloc(sizeof(hfdea_index) * (size_t)(tr->na + 1));
  if (L->full) {
    s->kin_diag = malloc(sizeof(hfdea_index) * (size_t)(tr->nv + 1));
    s->kin_vel = malloc(sizeof(hfdea_index) * (size_t)(tr->nv + 1));
  }
  if (!s->static_slot || !s->internal_slot || !s->mass_slot || !s->a_diag ||
      (L->full && (!s->kin_diag || !s->kin_vel)))
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "transient slot maps");
  for (hfdea_index j = 0; j < n; j++)
    for (hfdea_index k = tr->s_colptr[j]; k < tr->s_colptr[j + 1]; k++)
      s->static_slot[k] = hfdea_csc_slot(P, map_row(tr, L, tr->s_rowval[k]), j);
  for (hfdea_index k = 0; k < tr->dyn.n_internal_pairs; k++)
    s->internal_slot[k] = hfdea_csc_slot(P, map_row(tr, L, tr->dyn.internal_row[k]),
                                         map_col(tr, L, tr->dyn.internal_col[k]));
  for (hfdea_index k = 0; L->full && k < tr->nv; k++) {
    s->kin_diag[k] = hfdea_csc_slot(P, tr->disp_of[k], tr->disp_of[k]);
    s->kin_vel[k] = hfdea_csc_slot(P, tr->disp_of[k], n + k);
  }
  for (hfdea_index k = 0; k < tr->dyn.n_mass; k++) {
    hfdea_index r, c;
    mass_entry(tr, L, k, &r, &c);
    s->mass_slot[k] = hfdea_csc_slot(P, r, c);
  }
  s->damp_slot = hfdea_csc_slot(P, wd, wd);
  for (hfdea_index k = 0; k < tr->na; k++)
    s->a_diag[k] = L->full ? hfdea_csc_slot(P, a0 + k, a0 + k) : -1;
  if (!L->full) hfdea_tr_internal_slots(tr, P);
  if (tr->nq) {
    s->q_q = hfdea_csc_slot(P, q, q);
    s->q_ve = hfdea_csc_slot(P, q, m->ve_index);
    s->ve_q = hfdea_csc_slot(P, m->ve_index, q);
  }
  return HFDEA_OK;
}

int hfdea_tr_full_pattern(hfdea_transient *tr) {
  if (tr->full.pattern.colptr) return HFDEA_OK;
  const layout_map L = {.full = 1};
  const int rc = build_slot_map(tr, &L, &tr->full);
  if (rc != HFDEA_OK) hfdea_tr_slot_map_release(&tr->full);
  return rc;
}

int hfdea_tr_condensed_pattern(hfdea_transient *tr, const double *x) {
  hfdea_model *m = tr->model;
  /* the static Jacobian's pattern (scratch arrays hold it) */
  if (m->ops->jacobian(m, x, tr->s_colptr, tr->s_rowval, tr->s_val) != HFDEA_OK)
    HFDEA_ERROR(HFDEA_ERR_PHYSICS, "the initial state has an inverted element");
  const layout_map L = {.full = 0};
  HFDEA_CALL(build_slot_map(tr, &L, &tr->cond));
  /* the mass entries the right-hand side carries, between moving dofs */
  const size_t nm = (size_t)tr->dyn.n_mass + 1;
  tr->moving_mass_row = malloc(sizeof(hfdea_index) * nm);
  tr->moving_mass_col = malloc(sizeof(hfdea_index) * nm);
  tr->moving_mass_val = malloc(sizeof(double) * nm);
  if (!tr->moving_mass_row || !tr->moving_mass_col || !tr->moving_mass_val)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "mass entries");
  tr->n_moving_mass = 0;
  for (hfdea_index t = 0; t < tr->dyn.n_mass; t++) {
    const hfdea_index i = tr->dyn.mass_row[t], j = tr->dyn.mass_col[t];
    if (tr->vel_of[i] < 0 || tr->vel_of[j] < 0) continue;
    tr->moving_mass_row[tr->n_moving_mass] = i;
    tr->moving_mass_col[tr->n_moving_mass] = j;
    tr->moving_mass_val[tr->n_moving_mass++] = tr->dyn.mass_val[t];
  }
  tr->J = SUNSparseMatrix(tr->Nz, tr->Nz, tr->cond.pattern.nnz, CSC_MAT, tr->ctx);
  if (!tr->J) HFDEA_ERROR(HFDEA_ERR_MEMORY, "condensed iteration matrix");
  return HFDEA_OK;
}

void hfdea_tr_slot_map_release(hfdea_slot_map *s) {
  hfdea_csc_pattern_release(&s->pattern);
  free(s->static_slot);
  free(s->internal_slot);
  free(s->mass_slot);
  free(s->a_diag);
  free(s->kin_diag);
  free(s->kin_vel);
  memset(s, 0, sizeof *s);
}

/* ---- the condensed linear solver ------------------------------------------ */

typedef struct cond_content {
  hfdea_transient *tr;          /* borrowed                                   */
  N_Vector zb, zx;              /* Nz: condensed right-hand side and solution */
  double *b_copy;               /* N: b, when IDA solves in place             */
  sunindextype last_flag;
} cond_content;

static SUNLinearSolver_Type cond_gettype(SUNLinearSolver S) {
  (void)S;
  return SUNLINEARSOLVER_DIRECT;
}

static SUNLinearSolver_ID cond_getid(SUNLinearSolver S) {
  (void)S;
  return SUNLINEARSOLVER_CUSTOM;
}

static int cond_initialize(SUNLinearSolver S) {
  cond_content *c = S->content;
  return (int)(c->last_flag = SUNLinSolInitialize(c->tr->klu));
}

static int cond_setup(SUNLinearSolver S, SUNMatrix A) {
  cond_content *c = S->content;
  return (int)(c->last_flag = SUNLinSolSetup(c->tr->klu, A));
}

/* c = the condensed right-hand side of b (see the file comment). */
static void condense_rhs(const hfdea_transient *tr, const double *b, double *c) {
  const hfdea_index n = tr->n;
  const double cj = tr->cj_setup;
  for (hfdea_index i = 0; i < n; i++) {
    const hfdea_index k = tr->vel_of[i];
    c[i] = k >= 0 ? b[n + k] : b[i];
  }
  const hfdea_index *mr = tr->moving_mass_row, *mc = tr->moving_mass_col;
  const double *mv = tr->moving_mass_val;
  for (hfdea_index t = 0; t < tr->n_moving_mass; t++) c[mr[t]] += cj * mv[t] * b[mc[t]];
  if (tr->w_vel >= 0) {
    const hfdea_index w = tr->disp_of[tr->w_vel];
    c[w] += tr->dyn.w_damping * b[w];
  }
  hfdea_tr_internal_rhs(tr, b + n + tr->nv, c);
  if (tr->nq) c[n] = b[tr->q_index];
}

/* x = the full correction from the condensed one z and b. */
static void expand_solution(const hfdea_transient *tr, const double *z, const double *b,
                            double *x) {
  const hfdea_index n = tr->n;
  memcpy(x, z, sizeof(double) * (size_t)n);
  for (hfdea_index k = 0; k < tr->nv; k++) {
    const hfdea_index i = tr->disp_of[k];
    x[n + k] = tr->cj_setup * z[i] - b[i];
  }
  hfdea_tr_internal_recover(tr, b + n + tr->nv, z, x + n + tr->nv);
  if (tr->nq) x[tr->q_index] = z[n];
}

static int cond_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
  (void)tol;
  cond_content *c = S->content;
  const hfdea_transient *tr = c->tr;
  const double *bv = N_VGetArrayPointer(b);
  if (x == b) {
    memcpy(c->b_copy, bv, sizeof(double) * (size_t)tr->N);
    bv = c->b_copy;
  }
  condense_rhs(tr, bv, N_VGetArrayPointer(c->zb));
  const int flag = SUNLinSolSolve(tr->klu, A, c->zx, c->zb, 0.0);
  if (flag == SUNLS_SUCCESS) expand_solution(tr, N_VGetArrayPointer(c->zx), bv, N_VGetArrayPointer(x));
  return (int)(c->last_flag = flag);
}

static sunindextype cond_lastflag(SUNLinearSolver S) {
  return ((cond_content *)S->content)->last_flag;
}

static int cond_free(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  cond_content *c = S->content;
  if (c) {
    if (c->zb) N_VDestroy(c->zb);
    if (c->zx) N_VDestroy(c->zx);
    free(c->b_copy);
    if (c->tr->klu) SUNLinSolFree(c->tr->klu);
    c->tr->klu = NULL;
    free(c);
    S->content = NULL;
  }
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

int hfdea_tr_condensed_solver(hfdea_transient *tr, SUNLinearSolver *out) {
  *out = NULL;
  HFDEA_CALL(hfdea_klu_linsol_create(tr->ctx, &tr->klu));
  SUNLinearSolver S = SUNLinSolNewEmpty(tr->ctx);
  cond_content *c = calloc(1, sizeof *c);
  if (S && c) {
    c->tr = tr;
    c->zb = N_VNew_Serial(tr->Nz, tr->ctx);
    c->zx = N_VNew_Serial(tr->Nz, tr->ctx);
    c->b_copy = malloc(sizeof(double) * (size_t)tr->N);
    S->content = c;
  }
  if (!S || !c || !c->zb || !c->zx || !c->b_copy) {
    if (S && c) cond_free(S);
    else {
      free(c);
      if (S) SUNLinSolFreeEmpty(S);
      SUNLinSolFree(tr->klu);
      tr->klu = NULL;
    }
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "condensed linear solver");
  }
  S->ops->gettype = cond_gettype;
  S->ops->getid = cond_getid;
  S->ops->initialize = cond_initialize;
  S->ops->setup = cond_setup;
  S->ops->solve = cond_solve;
  S->ops->lastflag = cond_lastflag;
  S->ops->free = cond_free;
  *out = S;
  return HFDEA_OK;
}
