/* Private to src/solver: the IDA driver's data, shared by the integration
 * (transient.c) and the condensed linear solver IDA's Newton iteration
 * uses (transient_linsol.c).  The DAE it integrates is an hfdea_dae
 * (dae_impl.h): the driver owns one and reads its layout. */
#ifndef HFDEA_SOLVER_TRANSIENT_IMPL_H
#define HFDEA_SOLVER_TRANSIENT_IMPL_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include "solver/dae_impl.h"
#include "solver/transient.h"

struct hfdea_transient {
  hfdea_dae *dae;               /* the DAE (owned)                              */
  SUNLinearSolver klu;          /* KLU on the condensed matrix (inside LS)     */
  /* SUNDIALS */
  SUNContext ctx;
  void *ida;
  N_Vector y, yp, atol, id;
  N_Vector id_err;              /* id without the wall velocities: IDA's error test */
  SUNMatrix J;                  /* the condensed matrix IDA hands to LS        */
  SUNLinearSolver LS;           /* the condensed solver (transient_linsol.c)   */
  double t;
  double wall_seconds;
  /* IDA counters of the integrators before the last (re)initialization:
   * IDAReInit and a restart zero IDA's own counters */
  long base_steps, base_res, base_jac, base_nni, base_ncf, base_netf;
  /* the stability test (dae_stability.c) at the start of the run: the sign
   * of det K_V and its smallest singular value */
  int stab_sign0;
  double stab_sigma0;
  /* what the last advance ended on, and the instability's data */
  hfdea_transient_event event;
  hfdea_transient_instability instability;
  /* the observed entries of y (index ranges [obs_lo, obs_hi)): what
   * hfdea_dae_observe reads; y and ẏ hold only these at t while
   * state_partial (transient_interp.c) */
  hfdea_index obs_lo[3 + HFDEA_REACTION_RANGES], obs_hi[3 + HFDEA_REACTION_RANGES];
  int n_obs_ranges;
  int state_partial;
  /* 1: IDA's normal mode, which interpolates the whole state at every
   * output time (with a root function, and in tests/solver to compare) */
  int ida_normal;
  /* IDA returned at its stop time t_stop (and has cleared it): its last
   * step ends within round-off of t_stop and no step may pass it */
  int stop_reached;
  double t_stop;
  /* the last iteration matrix IDA asked for (transient_linsol.c): its t and
   * cj, and how many were recombined at a new cj from the pieces kept */
  double jac_t, jac_cj;
  long jac_ncf;                 /* IDA's Newton failures then               */
  long jac_recombined;
};

/* IDA's Jacobian function: the DAE's condensed matrix at cj into tr->J. */
int hfdea_tr_condensed_jacobian(double t, double cj, N_Vector yy, N_Vector ypv, N_Vector rr,
                                SUNMatrix Jm, void *user, N_Vector t1, N_Vector t2,
                                N_Vector t3);

/* The condensed linear solver: a direct solver for IDA on y that factors
 * the condensed matrix with KLU (tr->klu, made here) and recovers the
 * velocities and internal variables.  *out is SUNLinSolFree'd by its owner. */
int hfdea_tr_condensed_solver(hfdea_transient *tr, SUNLinearSolver *out);

/* The output between IDA's steps (transient_interp.c):
 *   observed_setup        the observed ranges of y from the DAE's layout
 *   interpolate_observed  y, ẏ at t on the observed ranges, with IDA's
 *                         interpolant over its last step (t in it, else
 *                         HFDEA_ERR_INTERNAL), bit for bit as IDAGetSolution;
 *                         tr->t = t, the state partial
 *   state_at              the whole of y, ẏ at t in IDA's last step
 *                         (IDAGetSolution); tr->t = t
 *   full_state            state_at tr->t when only the observed part is
 *                         there; no-op otherwise */
int hfdea_tr_observed_setup(hfdea_transient *tr);
int hfdea_tr_interpolate_observed(hfdea_transient *tr, double t);
int hfdea_tr_state_at(hfdea_transient *tr, double t);
int hfdea_tr_full_state(hfdea_transient *tr);

/* A fold is a singular value of K_V this far below its value at the start
 * (a stable equilibrium).  Along a stable branch σ_min ∝ √(V_c - V), so the
 * ratio 1e-2 is a state within ~1e-4 of the fold voltage: at the fold.  The
 * stalls measured give 2e-10 to 2e-8 for a massless wall (the integration
 * ends within round-off of the fold) and 6e-5 to 2e-4 for inertial walls
 * caught in their collapse (docs/viscoelasticity.md, §5a). */
#define HFDEA_TR_FOLD_SIGMA_RATIO 1e-2

#endif
