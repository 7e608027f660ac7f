/* Private to src/solver: the DAE's data (solver/dae.h), shared by its
 * layout and residual (dae.c), its iteration matrices (dae_matrix.c), the
 * internal variables' elimination (dae_internal.c), the linearization
 * (dae_linearize.c) and the stability test (dae_stability.c), and read by
 * the IDA driver (transient.c, transient_linsol.c), which condenses its
 * Newton systems with the DAE's condensed matrix. */
#ifndef HFDEA_SOLVER_DAE_IMPL_H
#define HFDEA_SOLVER_DAE_IMPL_H

#include <math.h>

#include "fem/csc_pattern.h"
#include "solver/dae.h"

/* A pattern of an iteration matrix and the slot of every piece in it. */
typedef struct hfdea_slot_map {
  hfdea_csc_pattern pattern;
  hfdea_index *static_slot;     /* s_nnz -> slot                               */
  hfdea_index *internal_slot;   /* n_internal_pairs -> slot (-1: skipped)      */
  hfdea_index *mass_slot;       /* n_mass (-1: a massless dof)                 */
  hfdea_index *a_diag;          /* na: slots of the internal variables' diagonal */
  hfdea_index *kin_diag, *kin_vel; /* nv: (i, i) and (i, n+k) (full matrix only) */
  hfdea_index damp_slot, q_q, q_ve, ve_q;
} hfdea_slot_map;

/* The internal variables' blocks, eliminated from the condensed matrix
 * (dae_internal.c).  Block b holds the internal variables
 * var[var_start[b] .. var_start[b+1]) (m of them, local order ascending),
 * couples to the static rows row[row_start[b] .. row_end[b]) (r) through
 * K_xA and to the static columns col[col_start[b] .. col_end[b]) (c)
 * through G_Ax.  Dense, row-major, at the offsets of the block: K_xA r x m,
 * G_Ax m x c, D = cj I + ∂gA/∂A m x m (its LU after a Jacobian), and the
 * slots of the Schur term r x c in the condensed pattern. */
typedef struct hfdea_internal_elim {
  hfdea_index n_blocks;
  hfdea_index *block_of, *local_of;  /* na: block and place of each variable  */
  hfdea_index *var_start, *var;      /* n_blocks + 1, na                      */
  unsigned char *pair_kind;          /* per internal pair: K_xA, G_Ax, D, other */
  hfdea_index *pair_block, *pair_i, *pair_j; /* its block and dense (i, j)   */
  hfdea_index *row_start, *row_end, *row;
  hfdea_index *col_start, *col_end, *col;
  size_t *kxa_off, *gax_off, *d_off, *s_off;  /* n_blocks + 1               */
  double *dense;                     /* kxa, gax and d, one allocation        */
  double *kxa, *gax, *d;
  size_t *pair_dest;                 /* per pair: its entry of dense          */
  int *piv;                          /* na: D's pivots, at var_start[b]       */
  unsigned char *diag;               /* n_blocks: D diagonal (no LU needed)   */
  hfdea_index *schur_slot;
  /* runs of consecutive blocks on the same rows and columns (one element's
   * Gauss points and branches): blocks run_start[k] .. run_start[k + 1) */
  hfdea_index n_runs, *run_start;
  double *work;                      /* work_size: D⁻¹ G_Ax of one block      */
  size_t work_size;
  double *acc;                       /* acc_size: a run's Schur terms, rows    */
  size_t acc_size;
  double *row_work;                  /* the widest block's columns            */
  /* what the elimination keeps from the pieces of the last Jacobian, so a
   * new cj recombines without them (hfdea_dae_internal_apply): D0 = ∂gA/∂A
   * (d's layout), and for a run of diagonal blocks its terms grouped by
   * their diagonal δ: the Schur term is Σ_g P_g / (cj + δ_g), with P_g the
   * sum of the group's K_xA[:, l] G_Ax[l, :] (r x c each) */
  double *d0;
  unsigned char *run_fast;           /* n_runs: every block diagonal, grouped */
  hfdea_index *grp_start;            /* n_runs + 1: the run's groups          */
  double *grp_delta;                 /* per group: δ                          */
  double *grp_P;                     /* per group: P_g at grp_off[g]          */
  size_t *grp_off;                   /* na + 1: each group's P               */
  size_t grp_P_size;                 /* room in grp_P (grown as needed)       */
} hfdea_internal_elim;

struct hfdea_dae {
  hfdea_model *model;
  hfdea_dynamics dyn;
  hfdea_transient_params prm;
  /* the stop time of the segment being integrated (+inf once a jump there
   * has been taken): the source is left-continuous at it (source_at) */
  double t_segment_end;
  hfdea_index n, nv, na, nq, N; /* static, velocities, internal, charge, total */
  hfdea_index *vel_of;          /* n: velocity index or -1                     */
  hfdea_index *disp_of;         /* nv: static index of velocity k              */
  hfdea_index w_vel;            /* velocity index of w or -1                   */
  hfdea_index q_index;          /* y index of q or -1                          */
  double R_hat;                 /* 2π ε H R_s (s)                              */
  double charge_scale;          /* C per unit q̂: 2π ε V_ref H                  */
  /* the model's Jacobian pieces at the last evaluation (dae_matrix.c) */
  hfdea_index s_nnz, *s_colptr, *s_rowval;  /* static Jacobian scratch        */
  double *s_val;                /* with the rate terms at the matrix's cj      */
  double *internal_val;         /* n_internal_pairs                            */
  /* the full iteration matrix on y (linearization, Jacobian check), built on
   * first use: its pattern and the slot of every piece */
  hfdea_slot_map full;
  double *full_val;             /* its values (linearization), made on first use */
  /* the condensed iteration matrix on z = [x, q] that IDA's Newton
   * iteration factors (velocities and internal variables eliminated) */
  hfdea_index Nz;
  hfdea_slot_map cond;
  hfdea_internal_elim elim;     /* the internal variables, eliminated from it  */
  double cj_setup;              /* cj of the condensed matrix last built       */
  /* the condensed matrix's values without its cj terms and the Schur
   * complement, from the pieces of the last assembly (cond.pattern.nnz):
   * hfdea_dae_condensed_recombine builds the matrix at another cj from it */
  double *cond_base;
  double *s_rate;               /* 2 s_nnz: the static rows' rate terms per cj, then
                                 * the rest (at cj = 0), of the last assembly */
  int cond_kept;                /* 1: cond_base and the elimination's pieces kept */
  /* the mass entries between velocity-carrying dofs (static indices) */
  hfdea_index n_moving_mass, *moving_mass_row, *moving_mass_col;
  double *moving_mass_val;
  /* work */
  double *r_static, *gA, *x_work;
  double residual_seconds, jacobian_seconds;
};

/* The source and the control are inline here: every piece of the DAE
 * (residual, matrices, linearization, stability) evaluates under them. */
/* The source voltage at t.  The protocol is right-continuous at a jump, but
 * the segment that ends there is the dwell before it: up to and at its stop
 * time the source takes its left limit, so the state IDA returns at the stop
 * (and the steady row written from it) belongs to the old level whether IDA
 * solved there or interpolated to it; the integrator switches to the new level. */
static inline double hfdea_dae_source_at(const hfdea_dae *dae, double t) {
  if (t >= dae->t_segment_end) t = nextafter(dae->t_segment_end, -INFINITY);
  return dae->prm.source(dae->prm.source_ctx, t);
}

/* The control at time t and state y (charge comes from the circuit). */
static inline hfdea_control hfdea_dae_control_at(const hfdea_dae *dae, double t,
                                                 const double *y) {
  hfdea_control c = dae->prm.control;
  c.lines_open = 1; /* resistive electrodes: the lines carry their nodes' charges */
  if (dae->nq) {
    c.charge_control = 1;
    c.charge = y[dae->q_index] * dae->charge_scale;
  } else {
    c.charge_control = 0;
    c.voltage = hfdea_dae_source_at(dae, t);
  }
  return c;
}

/* The internal variables' part of the inner electrode's charge at the state
 * y (C; the Debye terms' polarization, 0 without): what observe's charge of
 * the static part lacks. */
int hfdea_dae_internal_charge(hfdea_dae *dae, const double *y, double *q);

/* The patterns (dae_matrix.c): the full one on y, built once (no-op
 * afterwards); the static Jacobian's pattern at state x, the condensed
 * pattern on z and its slots, and the moving mass entries. */
int hfdea_dae_full_pattern(hfdea_dae *dae);
int hfdea_dae_condensed_pattern(hfdea_dae *dae, const double *x);
void hfdea_dae_slot_map_release(hfdea_slot_map *s);

/* The condensed iteration matrix on z = [x | q] at (t, y, ẏ, cj) into val
 * (cond.pattern's nnz values): the velocities and the internal variables
 * eliminated (dae_matrix.c says how).  Returns as hfdea_dae_residual. */
int hfdea_dae_condensed_matrix(hfdea_dae *dae, double t, double cj, const double *y,
                               const double *yp, double *val);

/* The condensed matrix at a new cj from the pieces of the last
 * hfdea_dae_condensed_matrix (their state y is kept: the static and
 * internal Jacobians are those of the last assembly, the cj terms and the
 * internal variables' elimination are exact at cj).  For a Newton iteration
 * that tolerates a stale Jacobian (IDA's modified Newton: its convergence
 * test catches one too stale).  No pieces kept: HFDEA_ERR_INTERNAL.
 * Returns as hfdea_dae_residual. */
int hfdea_dae_condensed_recombine(hfdea_dae *dae, double cj, double *val);

/* With the condensed matrix at cj_setup: c = the condensed right-hand side
 * of b (N values in, Nz out), and x = the full correction (N) from the
 * condensed solution z and b. */
void hfdea_dae_condense_rhs(const hfdea_dae *dae, const double *b, double *c);
void hfdea_dae_expand_solution(const hfdea_dae *dae, const double *z, const double *b,
                               double *x);

/* The internal variables' elimination (dae_internal.c):
 *   setup      the blocks from the model's pairs (no-op without branches)
 *   pattern    adds each block's Schur pairs (static rows x columns) to pl
 *   slots      their slots in the condensed pattern P
 *   prepare    the blocks from internal_val (the pieces of a Jacobian):
 *              kept for apply (D0, and the grouped Schur terms of the runs
 *              of diagonal blocks)
 *   apply      the elimination at cj from the kept blocks: D = D0 + cj I
 *              factored (or, diagonal, divided by), val -= the Schur terms;
 *              0, or 1 (recoverable) for a singular block
 *   rhs        c_x -= K_xA D⁻¹ c_A (bA: the internal rows' right-hand side)
 *   recover    δA = D⁻¹ (c_A - G_Ax δx) into dA (na) */
int hfdea_dae_internal_setup(hfdea_dae *dae);
int hfdea_dae_internal_pattern(const hfdea_dae *dae, hfdea_pair_list *pl);
void hfdea_dae_internal_slots(hfdea_dae *dae, const hfdea_csc_pattern *P);
int hfdea_dae_internal_prepare(hfdea_dae *dae);
int hfdea_dae_internal_apply(hfdea_dae *dae, double cj, double *val);
void hfdea_dae_internal_rhs(const hfdea_dae *dae, const double *bA, double *cx);
void hfdea_dae_internal_recover(const hfdea_dae *dae, const double *bA, const double *dx,
                                double *dA);
void hfdea_dae_internal_release(hfdea_dae *dae);

#endif
