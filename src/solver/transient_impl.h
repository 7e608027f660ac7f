/* Private to src/solver: the transient integrator's data, shared by the
 * integration (transient.c), the DAE's residual, iteration matrices and
 * linear solver (transient_dae.c) and the linearization and Jacobian check
 * (transient_linearize.c). */
#ifndef HFDEA_SOLVER_TRANSIENT_IMPL_H
#define HFDEA_SOLVER_TRANSIENT_IMPL_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "fem/csc_pattern.h"
#include "solver/transient.h"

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
 * (transient_internal.c).  Block b holds the internal variables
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
  double *kxa, *gax, *d;
  int *piv;                          /* na: D's pivots, at var_start[b]       */
  hfdea_index *schur_slot;
  double *work;                      /* work_size: D⁻¹ G_Ax of one block      */
  size_t work_size;
} hfdea_internal_elim;

struct hfdea_transient {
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
  /* the model's Jacobian pieces at the last evaluation (transient_dae.c) */
  hfdea_index s_nnz, *s_colptr, *s_rowval;  /* static Jacobian scratch        */
  double *s_val;                /* with the rate terms at the matrix's cj      */
  double *internal_val;         /* n_internal_pairs                            */
  /* the full iteration matrix on y (linearization, Jacobian check), built on
   * first use: its pattern and the slot of every piece */
  hfdea_slot_map full;
  /* the condensed iteration matrix on z = [x, A, q] that IDA's Newton
   * iteration factors (velocities eliminated) */
  hfdea_index Nz;
  hfdea_slot_map cond;
  hfdea_internal_elim elim;     /* the internal variables, eliminated from it  */
  double cj_setup;              /* cj of the condensed matrix last built       */
  /* the mass entries between velocity-carrying dofs (static indices) */
  hfdea_index n_moving_mass, *moving_mass_row, *moving_mass_col;
  double *moving_mass_val;
  SUNLinearSolver klu;          /* KLU on the condensed matrix (inside LS)     */
  /* work */
  double *r_static, *gA, *x_work;
  /* SUNDIALS */
  SUNContext ctx;
  void *ida;
  N_Vector y, yp, atol, id;
  N_Vector id_err;              /* id without the wall velocities: IDA's error test */
  SUNMatrix J;                  /* the condensed matrix IDA hands to LS        */
  SUNLinearSolver LS;           /* the condensed solver (transient_dae.c)      */
  /* linearization workspace (hfdea_transient_linearize), made on first use */
  SUNMatrix lin_J;
  N_Vector lin_y, lin_yp, lin_r;
  double t;
  double residual_seconds, jacobian_seconds, wall_seconds;
  /* IDA counters of the integrators before the last (re)initialization:
   * IDAReInit and a restart zero IDA's own counters */
  long base_steps, base_res, base_jac, base_nni, base_ncf, base_netf;
  /* the stability test (transient_stability.c) at the start of the run: the
   * sign of det K_V and its smallest singular value */
  int stab_sign0;
  double stab_sigma0;
  /* what the last advance ended on, and the instability's data */
  hfdea_transient_event event;
  hfdea_transient_instability instability;
};


/* The DAE residual F(t, y, ẏ) (IDA's residual function). */
int hfdea_tr_residual(double t, N_Vector yy, N_Vector ypv, N_Vector rr, void *user);

/* The full iteration matrix ∂F/∂y + cj ∂F/∂ẏ on y's pattern (an IDA
 * Jacobian function; needs hfdea_tr_full_pattern first). */
int hfdea_tr_full_jacobian(double t, double cj, N_Vector yy, N_Vector ypv, N_Vector rr,
                           SUNMatrix Jm, void *user, N_Vector t1, N_Vector t2, N_Vector t3);

/* Build the full pattern and slots once (no-op afterwards). */
int hfdea_tr_full_pattern(hfdea_transient *tr);

/* The static Jacobian's pattern (s_colptr, s_rowval) at state x, the
 * condensed pattern and its slots, and the matrix IDA is given (tr->J). */
int hfdea_tr_condensed_pattern(hfdea_transient *tr, const double *x);

/* IDA's Jacobian function: the condensed matrix at cj into tr->J. */
int hfdea_tr_condensed_jacobian(double t, double cj, N_Vector yy, N_Vector ypv, N_Vector rr,
                                SUNMatrix Jm, void *user, N_Vector t1, N_Vector t2,
                                N_Vector t3);

/* The condensed linear solver: a direct solver for IDA on y that factors
 * the condensed matrix with KLU (tr->klu, made here) and recovers the
 * velocities.  *out is SUNLinSolFree'd by its owner. */
int hfdea_tr_condensed_solver(hfdea_transient *tr, SUNLinearSolver *out);

void hfdea_tr_slot_map_release(hfdea_slot_map *s);

/* The internal variables' elimination (transient_internal.c):
 *   setup      the blocks from the model's pairs (no-op without branches)
 *   pattern    adds each block's Schur pairs (static rows x columns) to pl
 *   slots      their slots in the condensed pattern P
 *   eliminate  the blocks at cj from internal_val: D factored, val -= the
 *              Schur terms; 0, or 1 (recoverable) for a singular block
 *   rhs        c_x -= K_xA D⁻¹ c_A (bA: the internal rows' right-hand side)
 *   recover    δA = D⁻¹ (c_A - G_Ax δx) into dA (na) */
int hfdea_tr_internal_setup(hfdea_transient *tr);
int hfdea_tr_internal_pattern(const hfdea_transient *tr, hfdea_pair_list *pl);
void hfdea_tr_internal_slots(hfdea_transient *tr, const hfdea_csc_pattern *P);
int hfdea_tr_internal_eliminate(hfdea_transient *tr, double cj, double *val);
void hfdea_tr_internal_rhs(const hfdea_transient *tr, const double *bA, double *cx);
void hfdea_tr_internal_recover(const hfdea_transient *tr, const double *bA, const double *dx,
                               double *dA);
void hfdea_tr_internal_release(hfdea_transient *tr);

/* The stability test of the DAE state y (transient_stability.c): the
 * instantaneous tangent K_V at its static part and internal variables.
 *   sign   out  sign of det K_V (0: K_V is exactly singular or, with *sigma
 *               NaN, an element is inverted)
 *   sigma  out  estimate of K_V's smallest singular value (non-dimensional) */
int hfdea_tr_stability(hfdea_transient *tr, const double *y, int *sign, double *sigma);

/* A fold is a singular value of K_V this far below its value at the start
 * (a stable equilibrium).  Along a stable branch σ_min ∝ √(V_c - V), so the
 * ratio 1e-2 is a state within ~1e-4 of the fold voltage: at the fold.  The
 * stalls measured give 2e-10 to 2e-8 for a massless wall (the integration
 * ends within round-off of the fold) and 6e-5 to 2e-4 for inertial walls
 * caught in their collapse (docs/viscoelasticity.md, §5a). */
#define HFDEA_TR_FOLD_SIGMA_RATIO 1e-2

/* The test at the start state (tr->y at creation): stab_sign0, stab_sigma0. */
int hfdea_tr_stability_reference(hfdea_transient *tr);

/* The test at the current state (tr->t, tr->y): fills tr->instability and
 * returns 1 when the wall has lost stability (K_V singular against its start,
 * or det K_V flipped), 0 otherwise (also when the test cannot run). */
int hfdea_tr_unstable(hfdea_transient *tr);

/* The internal variables' part of the inner electrode's charge at the DAE
 * state y (C; the Debye terms' polarization, 0 without): what observe's
 * charge of the static part lacks. */
int hfdea_tr_internal_charge(hfdea_transient *tr, const double *y, double *q);

/* The source voltage at t (left-continuous at the segment's stop time) and
 * the control at (t, y). */
double hfdea_tr_source_at(const hfdea_transient *tr, double t);
hfdea_control hfdea_tr_control_at(const hfdea_transient *tr, double t, const double *y);

#endif
