/* The DAE's iteration matrices: the full one on y, for the linearization
 * and the Jacobian check (dae_linearize.c), and the condensed one that an
 * integrator's Newton iteration factors (transient_linsol.c), with their
 * patterns and the condensed right-hand side and solution.
 *
 * The iteration matrix is G = ∂F/∂y + cj ∂F/∂ẏ on y = [x | v | A | q].
 * Its kinematic rows ẋ_i - v_k = 0 make the velocities trivial to
 * eliminate: a Newton correction satisfies cj δx_i - δv_k = b_i, so
 *   δv_k = cj δx_i - b_i,
 * and the momentum row of dof i becomes a row in δx alone, with the mass
 * and the drag folded in as cj (cj M + C), the effective stiffness of an
 * implicit structural step.  The internal variables A are eliminated too,
 * block by block (dae_internal.c).  The condensed matrix on z = [x | q] has
 * the static Jacobian's pattern: the size of the elastic problem's, a
 * factor with less than half the fill of G's, whose AMD ordering cannot see
 * that the velocity unknowns are free to eliminate.  The condensed system
 * is the same linear system as G δ = b (the right-hand side carries the
 * eliminated rows: c_i = b_{n+k} + Σ_l (cj M + C)_kl b_l, and the internal
 * rows' -K_xA D⁻¹ b_A), so Newton's iterates are those of a solve with G to
 * round-off.  Both matrices are values on a fixed pattern in plain arrays:
 * whoever factors them (KLU through SUNDIALS, KLU's complex routines for
 * the phasors) wraps them. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "solver/dae_impl.h"

/* Map an extended index (static < n, internal >= n) to a y index. */
static hfdea_index ext_col(const hfdea_dae *dae, hfdea_index c) {
  if (c < 0) return -1;
  return c < dae->n ? c : dae->n + dae->nv + (c - dae->n);
}

/* Row of the static equation i in the DAE: momentum rows move to n + k. */
static hfdea_index ext_row(const hfdea_dae *dae, hfdea_index r) {
  if (r < 0) return -1;
  if (r >= dae->n) return dae->n + dae->nv + (r - dae->n);
  return dae->vel_of[r] >= 0 ? dae->n + dae->vel_of[r] : r;
}


/* The model's Jacobian pieces at (t, y, ẏ, cj): the static rows' matrix
 * with the rate terms at cj, and the internal variables' pairs.  Returns 0,
 * or the IDA convention (> 0 recoverable, < 0 not) on failure. */
static int jacobian_pieces(hfdea_dae *dae, double t, double cj, const double *y,
                           const double *yp) {
  hfdea_model *m = dae->model;
  const hfdea_control c = hfdea_dae_control_at(dae, t, y);
  m->ops->set_control(m, &c);
  int rc = m->ops->rate_jacobian(m, y, yp, cj, dae->s_colptr, dae->s_rowval, dae->s_val);
  if (rc == HFDEA_OK && dae->na) {
    rc = m->ops->internal_eval(m, y, y + dae->n + dae->nv, dae->r_static, dae->gA,
                               dae->internal_val);
    /* as the residual: no internal entries in a replaced row */
    const hfdea_index w = dae->prm.control.length_control ? m->w_index : -1;
    const hfdea_index ve = dae->nq ? -1 : m->ve_index;
    for (hfdea_index k = 0; k < dae->dyn.n_internal_pairs; k++) {
      const hfdea_index row = dae->dyn.internal_row[k];
      if (row >= 0 && (row == w || row == ve)) dae->internal_val[k] = 0.0;
    }
  }
  return rc == HFDEA_OK ? 0 : rc > 0 ? 1 : -1;
}

/* Values common to both matrices: the static rows with their rate terms
 * (add_static), the internal pieces, the internal variables' cj and the
 * circuit's row (add_rest). */
static void add_static(const hfdea_dae *dae, const hfdea_slot_map *s, double *val) {
  for (hfdea_index k = 0; k < dae->s_nnz; k++)
    val[s->static_slot[k]] += dae->s_val[k];
}

static void add_rest(const hfdea_dae *dae, const hfdea_slot_map *s, double cj, double *val) {
  for (hfdea_index k = 0; k < dae->dyn.n_internal_pairs; k++)
    if (s->internal_slot[k] >= 0) val[s->internal_slot[k]] += dae->internal_val[k];
  for (hfdea_index k = 0; k < dae->na; k++)
    if (s->a_diag[k] >= 0) val[s->a_diag[k]] += cj;
  if (dae->nq) {
    val[s->q_q] += cj * dae->R_hat + dae->R_hat * dae->prm.leakage_rate;
    val[s->q_ve] += 1.0;
    val[s->ve_q] += 1.0; /* V_e row: free charge residual + q̂ */
  }
}

int hfdea_dae_iteration_matrix(hfdea_dae *dae, double t, double cj, const double *y,
                               const double *yp, double *val) {
  const double t0 = hfdea_wall_clock();
  HFDEA_CALL(hfdea_dae_full_pattern(dae));
  const hfdea_slot_map *s = &dae->full;
  memset(val, 0, sizeof(double) * (size_t)s->pattern.nnz);
  const int rc = jacobian_pieces(dae, t, cj, y, yp);
  if (rc == 0) {
    add_static(dae, s, val);
    add_rest(dae, s, cj, val);
    for (hfdea_index k = 0; k < dae->nv; k++) {
      val[s->kin_diag[k]] += cj;
      val[s->kin_vel[k]] -= 1.0;
    }
    for (hfdea_index k = 0; k < dae->dyn.n_mass; k++)
      if (s->mass_slot[k] >= 0) val[s->mass_slot[k]] += cj * dae->dyn.mass_val[k];
    if (s->damp_slot >= 0) val[s->damp_slot] += dae->dyn.w_damping;
  }
  dae->jacobian_seconds += hfdea_wall_clock() - t0;
  return rc;
}

int hfdea_dae_condensed_matrix(hfdea_dae *dae, double t, double cj, const double *y,
                               const double *yp, double *val) {
  const double t0 = hfdea_wall_clock();
  const hfdea_slot_map *s = &dae->cond;
  const size_t nnz = (size_t)s->pattern.nnz;
  dae->cond_kept = 0;
  if (!dae->cond_base && !(dae->cond_base = malloc(sizeof(double) * (nnz + 1))))
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "condensed matrix");
  if (!dae->s_rate && !(dae->s_rate = malloc(sizeof(double) * (size_t)(2 * dae->s_nnz + 1))))
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "condensed matrix");
  /* the static rows are affine in cj (the Kelvin-Voigt rate terms): their
   * values at this cj and at 0 give both parts (at this cj, not at 1: the
   * difference then carries round-off of the size of the values at this cj,
   * and a recombination at a cj near it reproduces them) */
  const double cj_split = cj != 0.0 ? cj : 1.0;
  int rc = jacobian_pieces(dae, t, cj_split, y, yp);
  if (rc == 0) {
    memcpy(dae->s_rate, dae->s_val, sizeof(double) * (size_t)dae->s_nnz);
    hfdea_model *m = dae->model;
    rc = m->ops->rate_jacobian(m, y, yp, 0.0, dae->s_colptr, dae->s_rowval, dae->s_val);
    rc = rc == HFDEA_OK ? 0 : rc > 0 ? 1 : -1;
  }
  if (rc == 0) {
    double *K = dae->s_rate + dae->s_nnz;
    for (hfdea_index k = 0; k < dae->s_nnz; k++) {
      dae->s_rate[k] = (dae->s_rate[k] - dae->s_val[k]) / cj_split;
      K[k] = dae->s_val[k];
    }
    /* the values without cj and the static rows: the internal pieces, the
     * circuit's constants */
    memset(dae->cond_base, 0, sizeof(double) * nnz);
    add_rest(dae, s, 0.0, dae->cond_base);
    rc = hfdea_dae_internal_prepare(dae) == HFDEA_OK ? 0 : -1;
  }
  if (rc == 0) {
    dae->cond_kept = 1;
    rc = hfdea_dae_condensed_recombine(dae, cj, val);
  }
  dae->jacobian_seconds += hfdea_wall_clock() - t0;
  return rc;
}

int hfdea_dae_condensed_recombine(hfdea_dae *dae, double cj, double *val) {
  if (!dae->cond_kept)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "no condensed matrix to recombine at cj = %g", cj);
  const hfdea_slot_map *s = &dae->cond;
  memcpy(val, dae->cond_base, sizeof(double) * (size_t)s->pattern.nnz);
  const double *K = dae->s_rate + dae->s_nnz;
  for (hfdea_index k = 0; k < dae->s_nnz; k++)
    val[s->static_slot[k]] += K[k] + cj * dae->s_rate[k];
  for (hfdea_index k = 0; k < dae->na; k++)
    if (s->a_diag[k] >= 0) val[s->a_diag[k]] += cj;
  if (dae->nq) val[s->q_q] += cj * dae->R_hat;
  /* the eliminated velocities: cj (cj M + C) on the momentum rows */
  for (hfdea_index k = 0; k < dae->dyn.n_mass; k++)
    if (s->mass_slot[k] >= 0) val[s->mass_slot[k]] += cj * cj * dae->dyn.mass_val[k];
  if (s->damp_slot >= 0) val[s->damp_slot] += cj * dae->dyn.w_damping;
  dae->cj_setup = cj;
  return hfdea_dae_internal_apply(dae, cj, val);
}

/* ---- patterns ------------------------------------------------------------- */

/* Both matrices' patterns in one pass: `row` maps the static equation i to
 * its matrix row, `col` an extended (static or internal) column, and the
 * velocity block (full matrix only) sits at n + k. */
typedef struct layout_map {
  int full;
} layout_map;

/* Matrix index of the static row / extended column r under map L. */
static hfdea_index map_row(const hfdea_dae *dae, const layout_map *L, hfdea_index r) {
  if (r < 0) return -1;
  /* z = [x | q]: the internal variables are eliminated (dae_internal.c) */
  if (!L->full) return r < dae->n ? r : -1;
  return ext_row(dae, r);
}

static hfdea_index map_col(const hfdea_dae *dae, const layout_map *L, hfdea_index c) {
  if (c < 0) return -1;
  return L->full ? ext_col(dae, c) : c < dae->n ? c : -1;
}

/* Matrix row and column of the mass entry k (both velocity-carrying), or -1. */
static void mass_entry(const hfdea_dae *dae, const layout_map *L, hfdea_index k,
                       hfdea_index *row, hfdea_index *col) {
  const hfdea_index i = dae->dyn.mass_row[k], j = dae->dyn.mass_col[k];
  const hfdea_index ki = dae->vel_of[i], kj = dae->vel_of[j];
  *row = *col = -1;
  if (ki < 0 || kj < 0) return;
  *row = L->full ? dae->n + ki : i;
  *col = L->full ? dae->n + kj : j;
}

static int build_slot_map(hfdea_dae *dae, const layout_map *L, hfdea_slot_map *s) {
  hfdea_model *m = dae->model;
  const hfdea_index n = dae->n, size = L->full ? dae->N : dae->Nz;
  /* the internal variables after v in y (eliminated from z), the charge last */
  const hfdea_index a0 = L->full ? n + dae->nv : -1, q = L->full ? dae->q_index : dae->Nz - 1;
  hfdea_pair_list pl;
  hfdea_pair_list_init(&pl, size);
  int rc = hfdea_pair_list_reserve(&pl, (size_t)dae->s_nnz + (size_t)dae->dyn.n_internal_pairs +
                                            2 * (size_t)dae->nv + (size_t)dae->dyn.n_mass +
                                            (size_t)dae->na + 4);
  for (hfdea_index j = 0; j < n && rc == HFDEA_OK; j++)
    for (hfdea_index k = dae->s_colptr[j]; k < dae->s_colptr[j + 1] && rc == HFDEA_OK; k++)
      rc = hfdea_pair_list_add(&pl, map_row(dae, L, dae->s_rowval[k]), j);
  for (hfdea_index k = 0; k < dae->dyn.n_internal_pairs && rc == HFDEA_OK; k++)
    rc = hfdea_pair_list_add(&pl, map_row(dae, L, dae->dyn.internal_row[k]),
                             map_col(dae, L, dae->dyn.internal_col[k]));
  for (hfdea_index k = 0; L->full && k < dae->nv && rc == HFDEA_OK; k++) {
    const hfdea_index i = dae->disp_of[k];
    rc = hfdea_pair_list_add(&pl, i, i);
    if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pl, i, n + k);
  }
  for (hfdea_index k = 0; k < dae->dyn.n_mass && rc == HFDEA_OK; k++) {
    hfdea_index r, c;
    mass_entry(dae, L, k, &r, &c);
    rc = hfdea_pair_list_add(&pl, r, c);
  }
  const hfdea_index wd = dae->w_vel < 0 ? -1 : L->full ? n + dae->w_vel : m->w_index;
  if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pl, wd, wd);
  for (hfdea_index k = 0; L->full && k < dae->na && rc == HFDEA_OK; k++)
    rc = hfdea_pair_list_add(&pl, a0 + k, a0 + k);
  if (!L->full && rc == HFDEA_OK) rc = hfdea_dae_internal_pattern(dae, &pl);
  if (dae->nq && rc == HFDEA_OK) {
    rc = hfdea_pair_list_add(&pl, q, q);
    if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pl, q, m->ve_index);
    if (rc == HFDEA_OK) rc = hfdea_pair_list_add(&pl, m->ve_index, q);
  }
  if (rc == HFDEA_OK) rc = hfdea_csc_pattern_build(&pl, &s->pattern);
  hfdea_pair_list_release(&pl);
  HFDEA_CALL(rc);
  const hfdea_csc_pattern *P = &s->pattern;
  s->static_slot = malloc(sizeof(hfdea_index) * (size_t)(dae->s_nnz ? dae->s_nnz : 1));
  s->internal_slot = malloc(sizeof(hfdea_index) * (size_t)(dae->dyn.n_internal_pairs + 1));
  s->mass_slot = malloc(sizeof(hfdea_index) * (size_t)(dae->dyn.n_mass + 1));
  s->a_diag = malloc(sizeof(hfdea_index) * (size_t)(dae->na + 1));
  if (L->full) {
    s->kin_diag = malloc(sizeof(hfdea_index) * (size_t)(dae->nv + 1));
    s->kin_vel = malloc(sizeof(hfdea_index) * (size_t)(dae->nv + 1));
  }
  if (!s->static_slot || !s->internal_slot || !s->mass_slot || !s->a_diag ||
      (L->full && (!s->kin_diag || !s->kin_vel)))
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "transient slot maps");
  for (hfdea_index j = 0; j < n; j++)
    for (hfdea_index k = dae->s_colptr[j]; k < dae->s_colptr[j + 1]; k++)
      s->static_slot[k] = hfdea_csc_slot(P, map_row(dae, L, dae->s_rowval[k]), j);
  for (hfdea_index k = 0; k < dae->dyn.n_internal_pairs; k++)
    s->internal_slot[k] = hfdea_csc_slot(P, map_row(dae, L, dae->dyn.internal_row[k]),
                                         map_col(dae, L, dae->dyn.internal_col[k]));
  for (hfdea_index k = 0; L->full && k < dae->nv; k++) {
    s->kin_diag[k] = hfdea_csc_slot(P, dae->disp_of[k], dae->disp_of[k]);
    s->kin_vel[k] = hfdea_csc_slot(P, dae->disp_of[k], n + k);
  }
  for (hfdea_index k = 0; k < dae->dyn.n_mass; k++) {
    hfdea_index r, c;
    mass_entry(dae, L, k, &r, &c);
    s->mass_slot[k] = hfdea_csc_slot(P, r, c);
  }
  s->damp_slot = hfdea_csc_slot(P, wd, wd);
  for (hfdea_index k = 0; k < dae->na; k++)
    s->a_diag[k] = L->full ? hfdea_csc_slot(P, a0 + k, a0 + k) : -1;
  if (!L->full) hfdea_dae_internal_slots(dae, P);
  if (dae->nq) {
    s->q_q = hfdea_csc_slot(P, q, q);
    s->q_ve = hfdea_csc_slot(P, q, m->ve_index);
    s->ve_q = hfdea_csc_slot(P, m->ve_index, q);
  }
  return HFDEA_OK;
}

int hfdea_dae_full_pattern(hfdea_dae *dae) {
  if (dae->full.pattern.colptr) return HFDEA_OK;
  const layout_map L = {.full = 1};
  const int rc = build_slot_map(dae, &L, &dae->full);
  if (rc != HFDEA_OK) hfdea_dae_slot_map_release(&dae->full);
  return rc;
}

int hfdea_dae_pattern(hfdea_dae *dae, const hfdea_index **colptr, const hfdea_index **rowval,
                      hfdea_index *nnz) {
  HFDEA_CALL(hfdea_dae_full_pattern(dae));
  *colptr = dae->full.pattern.colptr;
  *rowval = dae->full.pattern.rowval;
  *nnz = dae->full.pattern.nnz;
  return HFDEA_OK;
}

int hfdea_dae_condensed_pattern(hfdea_dae *dae, const double *x) {
  hfdea_model *m = dae->model;
  /* the static Jacobian's pattern (scratch arrays hold it) */
  if (m->ops->jacobian(m, x, dae->s_colptr, dae->s_rowval, dae->s_val) != HFDEA_OK)
    HFDEA_ERROR(HFDEA_ERR_PHYSICS, "the initial state has an inverted element");
  const layout_map L = {.full = 0};
  HFDEA_CALL(build_slot_map(dae, &L, &dae->cond));
  /* the mass entries the right-hand side carries, between moving dofs */
  const size_t nm = (size_t)dae->dyn.n_mass + 1;
  dae->moving_mass_row = malloc(sizeof(hfdea_index) * nm);
  dae->moving_mass_col = malloc(sizeof(hfdea_index) * nm);
  dae->moving_mass_val = malloc(sizeof(double) * nm);
  if (!dae->moving_mass_row || !dae->moving_mass_col || !dae->moving_mass_val)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "mass entries");
  dae->n_moving_mass = 0;
  for (hfdea_index t = 0; t < dae->dyn.n_mass; t++) {
    const hfdea_index i = dae->dyn.mass_row[t], j = dae->dyn.mass_col[t];
    if (dae->vel_of[i] < 0 || dae->vel_of[j] < 0) continue;
    dae->moving_mass_row[dae->n_moving_mass] = i;
    dae->moving_mass_col[dae->n_moving_mass] = j;
    dae->moving_mass_val[dae->n_moving_mass++] = dae->dyn.mass_val[t];
  }
  return HFDEA_OK;
}

void hfdea_dae_slot_map_release(hfdea_slot_map *s) {
  hfdea_csc_pattern_release(&s->pattern);
  free(s->static_slot);
  free(s->internal_slot);
  free(s->mass_slot);
  free(s->a_diag);
  free(s->kin_diag);
  free(s->kin_vel);
  memset(s, 0, sizeof *s);
}

/* ---- the condensed right-hand side and solution ---------------------------- */


/* c = the condensed right-hand side of b (see the file comment). */
void hfdea_dae_condense_rhs(const hfdea_dae *dae, const double *b, double *c) {
  const hfdea_index n = dae->n;
  const double cj = dae->cj_setup;
  for (hfdea_index i = 0; i < n; i++) {
    const hfdea_index k = dae->vel_of[i];
    c[i] = k >= 0 ? b[n + k] : b[i];
  }
  const hfdea_index *mr = dae->moving_mass_row, *mc = dae->moving_mass_col;
  const double *mv = dae->moving_mass_val;
  for (hfdea_index t = 0; t < dae->n_moving_mass; t++) c[mr[t]] += cj * mv[t] * b[mc[t]];
  if (dae->w_vel >= 0) {
    const hfdea_index w = dae->disp_of[dae->w_vel];
    c[w] += dae->dyn.w_damping * b[w];
  }
  hfdea_dae_internal_rhs(dae, b + n + dae->nv, c);
  if (dae->nq) c[n] = b[dae->q_index];
}

/* x = the full correction from the condensed one z and b. */
void hfdea_dae_expand_solution(const hfdea_dae *dae, const double *z, const double *b,
                               double *x) {
  const hfdea_index n = dae->n;
  memcpy(x, z, sizeof(double) * (size_t)n);
  for (hfdea_index k = 0; k < dae->nv; k++) {
    const hfdea_index i = dae->disp_of[k];
    x[n + k] = dae->cj_setup * z[i] - b[i];
  }
  hfdea_dae_internal_recover(dae, b + n + dae->nv, z, x + n + dae->nv);
  if (dae->nq) x[dae->q_index] = z[n];
}
