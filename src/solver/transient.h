/* The transient integrator: SUNDIALS IDA with KLU on the model's DAE
 * (solver/dae.h: the state, its rows, the parameters and the observables).
 * An hfdea_transient owns an hfdea_dae and an IDA integrator on it; the
 * DAE alone (no integrator) serves whoever only evaluates or linearizes it. */
#ifndef HFDEA_TRANSIENT_H
#define HFDEA_TRANSIENT_H

#include "model/model.h"
#include "solver/dae.h"
#include "solver/klu_linsol.h"

typedef struct hfdea_transient_stats {
  long steps, residual_evals, jacobian_evals, nonlinear_iterations;
  long nonlinear_failures, error_test_failures;
  double residual_seconds, jacobian_seconds, wall_seconds;
  double last_step;        /* s                                            */
  int last_order;
  long n_state, nnz;
  hfdea_klu_stats klu;     /* analyses, factorizations, solves and their times */
} hfdea_transient_stats;

typedef struct hfdea_transient hfdea_transient;

/* What the last hfdea_transient_advance ended on. */
typedef enum hfdea_transient_event {
  HFDEA_TR_EVENT_NONE = 0,     /* reached t_out, or an IDA failure (HFDEA_ERR_SOLVER)  */
  HFDEA_TR_EVENT_BREAKDOWN,    /* the true field reached the breakdown field          */
  HFDEA_TR_EVENT_INSTABILITY,  /* the wall lost stability: the rate-dependent pull-in  */
  HFDEA_TR_EVENT_STALL         /* the steps shrank without end, the wall still stable  */
} hfdea_transient_event;

/* The stability test where an integration stalled (dae_stability.c). */
typedef struct hfdea_transient_instability {
  double time;            /* s, the last state the integration reached          */
  double source_voltage;  /* V, the source then                                  */
  double sigma_ratio;     /* σ_min of the instantaneous tangent K_V there / at t0  */
  int det_flipped;        /* 1: det K_V changed sign since t0 (past the fold)    */
} hfdea_transient_instability;

/* Create the integrator at t0 from a static equilibrium x0 of `m` under the
 * control that the source gives at t0 (model borrowed).
 *   m       in   model whose control (mass, length mode) is already set
 *   x0      in   static state (m->n)
 *   prm     in   parameters (copied)
 *   out     out  integrator (hfdea_transient_free) */
int hfdea_transient_create(hfdea_model *m, const double *x0, double t0,
                           const hfdea_transient_params *prm, hfdea_transient **out);

/* Stop exactly at `t_stop` (a breakpoint of the source). */
int hfdea_transient_set_stop(hfdea_transient *tr, double t_stop);

/* Advance to t_out (<= the stop time); *t_reached is where it stopped.
 * Returns HFDEA_OK; HFDEA_ERR_PHYSICS when the breakdown field was reached
 * (at *t_reached), an element inverted for good, or the integration stalled
 * (steps shrinking without end); HFDEA_ERR_SOLVER on another IDA failure.
 * Where it stalled or elements inverted, the stability test of the state
 * tells the wall's collapse past its electromechanical instability (the
 * rate-dependent pull-in, HFDEA_TR_EVENT_INSTABILITY) from another stall
 * (hfdea_transient_last_event).  The message says what, when and what to
 * try. */
int hfdea_transient_advance(hfdea_transient *tr, double t_out, double *t_reached);

/* What the last advance ended on; with HFDEA_TR_EVENT_INSTABILITY or
 * _STALL, *info (may be NULL) gets the stability test's data. */
hfdea_transient_event hfdea_transient_last_event(const hfdea_transient *tr,
                                                 hfdea_transient_instability *info);

/* Re-initialize after a jump of the source at the current time: algebraic
 * unknowns and all derivatives are recomputed (IDAReInit + IDACalcIC). */
int hfdea_transient_reinit_jump(hfdea_transient *tr);

/* Restart the integration at the current (t, y, y'): a fresh IDA and KLU
 * with the same settings (order 1, a new initial step, a new factorization).
 * The transient study restarts at every checkpoint time, written or not, so
 * that a run resumed from a checkpoint repeats the uninterrupted run bit for
 * bit.  The statistics keep counting across restarts. */
int hfdea_transient_restart(hfdea_transient *tr);

/* The stability test (dae_stability.c) of the state y at time t, e.g. one
 * saved at an earlier output time, against the start state; the model's
 * control is restored to the integrator's own state after.
 *   y   in   hfdea_transient_size values (borrowed)
 *   in  out  the test: time t, the source there, σ_min ratio, det flip
 * Returns 1 unstable (past the fold, or singular), 0 stable, -1 when the
 * test cannot judge y (an inverted element). */
int hfdea_transient_stability_at(hfdea_transient *tr, double t, const double *y,
                                 hfdea_transient_instability *in);

/* The DAE state as the last output left it, without completing it (borrowed,
 * hfdea_transient_size values, valid until the next advance): the observed
 * entries at the output time, the others (a viscoelastic wall's branch
 * variables) as of IDA's last step, at most one step later.  What the study
 * keeps of each history row for a later stability test, at no cost to the
 * rows (hfdea_transient_get_state interpolates the whole state). */
const double *hfdea_transient_row_state(const hfdea_transient *tr);

/* The current time and DAE state (hfdea_transient_size values each,
 * borrowed: valid until the next advance).  Between IDA's steps only the
 * observed part of the state is interpolated at first (transient_interp.c):
 * this completes it. */
int hfdea_transient_get_state(hfdea_transient *tr, double *t, const double **y,
                              const double **yp);

/* Replace the state by (t, y, y') of a checkpoint and restart there.
 *   y, yp     in  hfdea_transient_size values each (copied; finite, else
 *                 HFDEA_ERR_INPUT)
 *   counters  in  statistics of the run up to t (steps, evaluations,
 *                 failures) that the totals continue from; the seconds
 *                 are not used (wall times count from the restart) */
int hfdea_transient_set_state(hfdea_transient *tr, double t, const double *y, const double *yp,
                              const hfdea_transient_stats *counters);

/* Observables at the current time. */
int hfdea_transient_observe(hfdea_transient *tr, hfdea_transient_observables *out);

/* Energies at the current time (J): kinetic ½ vᵀ M v and the model's
 * potential Π(x) (strain energy, field enthalpy, weights).  Without
 * dissipation, at a constant source voltage, their sum is conserved. */
int hfdea_transient_energy(hfdea_transient *tr, double *kinetic, double *potential);

/* The static part x of the current state (m->n values, borrowed; always
 * current: the observables read it). */
const double *hfdea_transient_static_state(const hfdea_transient *tr);

void hfdea_transient_get_stats(const hfdea_transient *tr, hfdea_transient_stats *st);

void hfdea_transient_free(hfdea_transient **tr);

/* Size of the DAE state y. */
hfdea_index hfdea_transient_size(const hfdea_transient *tr);

/* Verification: the condensed solver (the velocities eliminated, as IDA's
 * Newton iteration solves) against the full iteration matrix G at
 * (t, y, ẏ, cj): x from the condensed solve of G x = b for a fixed
 * pseudo-random b of order 1, and *rel_res = max |G x - b| / max |b|.
 * It refactors the integrator's matrix: call it before advancing
 * (transient_linsol.c). */
int hfdea_transient_check_condensed(hfdea_transient *tr, double t, double cj, const double *y,
                                    const double *yp, double *rel_res);

/* The DAE the integrator works on (borrowed: valid until
 * hfdea_transient_free): its residual, matrices and observation of a state
 * at states of the caller's own. */
hfdea_dae *hfdea_transient_dae(hfdea_transient *tr);

#endif
