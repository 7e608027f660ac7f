/* Transient DAE of a model, integrated by SUNDIALS IDA with KLU.
 *
 * State y = [x | v | A | q]: the static unknowns x (displacements, pressure,
 * potential, w, V_e, P), the velocities v of the displacement unknowns, the
 * viscoelastic internal variables A, and (with a series resistance) the
 * electrode charge q.  Rows:
 *   displacement i:  ẋ_i - v_i = 0
 *   momentum i:      Σ_j M_ij v̇_j + r_i(x) + f_visc,i(x, A) (+ c v_w) = 0
 *   p, φ, V_e, P:    r_i(x) = 0                            (algebraic)
 *   A:               Ȧ + (A - C̄⁻¹(x))/τ = 0
 *   q:               R_s q̇ - (V_s - V_e) + R_s (σ/ε) q = 0  (R_s > 0)
 * r is the model's static residual, so the static (KINSOL) state is exactly
 * the long-time limit of every dwell. */
#ifndef HFDEA_TRANSIENT_H
#define HFDEA_TRANSIENT_H

#include "model/model.h"
#include "solver/klu_linsol.h"

typedef struct hfdea_transient_params {
  hfdea_control control;          /* mass or length mode (voltage/charge set here)  */
  double rtol, atol;              /* IDA tolerances (atol per unit natural scale)   */
  double max_step;                /* s, 0 = none                                     */
  double series_resistance;       /* ohm                                             */
  double leakage_rate;            /* σ/ε, 1/s                                        */
  double breakdown_field;         /* V/m, 0 = no breakdown event                     */
  double (*source)(void *ctx, double t); /* V_s(t), V                              */
  void *source_ctx;
} hfdea_transient_params;

typedef struct hfdea_transient_stats {
  long steps, residual_evals, jacobian_evals, nonlinear_iterations;
  long nonlinear_failures, error_test_failures;
  double residual_seconds, jacobian_seconds, wall_seconds;
  double last_step;        /* s                                            */
  int last_order;
  long n_state, nnz;
  hfdea_klu_stats klu;     /* analyses, factorizations, solves and their times */
} hfdea_transient_stats;

/* Quantities of the state at the current time, SI. */
typedef struct hfdea_transient_observables {
  hfdea_observables o;     /* static observables of x                       */
  double time;             /* s                                              */
  double source_voltage;   /* V                                              */
  double mass_velocity;    /* m/s, rate of elongation (> 0: the mass descends) */
  double current;          /* A, into the inner electrode incl. leakage      */
} hfdea_transient_observables;

typedef struct hfdea_transient hfdea_transient;

/* What the last hfdea_transient_advance ended on. */
typedef enum hfdea_transient_event {
  HFDEA_TR_EVENT_NONE = 0,     /* reached t_out, or an IDA failure (HFDEA_ERR_SOLVER)  */
  HFDEA_TR_EVENT_BREAKDOWN,    /* the true field reached the breakdown field          */
  HFDEA_TR_EVENT_INSTABILITY,  /* the wall lost stability: the rate-dependent pull-in  */
  HFDEA_TR_EVENT_STALL         /* the steps shrank without end, the wall still stable  */
} hfdea_transient_event;

/* The stability test where an integration stalled (transient_stability.c). */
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

/* The current time and DAE state (hfdea_transient_size values each,
 * borrowed: valid until the next advance). */
int hfdea_transient_get_state(const hfdea_transient *tr, double *t, const double **y,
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

/* The static part x of the current state (m->n values, borrowed). */
const double *hfdea_transient_static_state(const hfdea_transient *tr);

void hfdea_transient_get_stats(const hfdea_transient *tr, hfdea_transient_stats *st);

void hfdea_transient_free(hfdea_transient **tr);

/* Size of the DAE state y. */
hfdea_index hfdea_transient_size(const hfdea_transient *tr);

/* Verification: max |J - J_fd| / max |J| of the DAE iteration matrix
 * ∂F/∂y + cj ∂F/∂ẏ at (t, y, ẏ) against central differences. */
int hfdea_transient_check_jacobian(hfdea_transient *tr, double t, double cj, const double *y,
                                   const double *yp, double *rel_err);

/* Verification: the condensed solver (the velocities eliminated, as IDA's
 * Newton iteration solves) against the full iteration matrix G at
 * (t, y, ẏ, cj): x from the condensed solve of G x = b for a fixed
 * pseudo-random b of order 1, and *rel_res = max |G x - b| / max |b|.
 * It refactors the integrator's matrix: call it before advancing. */
int hfdea_transient_check_condensed(hfdea_transient *tr, double t, double cj, const double *y,
                                    const double *yp, double *rel_res);

/* ---- linearization (small-signal frequency response) --------------------- */

/* The DAE linearized at (y, ẏ) under the source voltage V: the values of
 * J0 = ∂F/∂y and J1 = ∂F/∂ẏ on the iteration matrix's pattern, and
 * dF_dV = ∂F/∂V_s (per volt, by a central difference: F is affine in V_s).
 *   colptr, rowval out  the CSC pattern (hfdea_transient_size + 1 and nnz
 *                       entries; borrowed, valid until hfdea_transient_free)
 *   nnz            out  number of entries
 *   J0, J1         out  nnz values each (caller's arrays; NULL: only the pattern)
 *   dF_dV          out  hfdea_transient_size values (may be NULL) */
int hfdea_transient_linearize(hfdea_transient *tr, double V, const double *y, const double *yp,
                              const hfdea_index **colptr, const hfdea_index **rowval,
                              hfdea_index *nnz, double *J0, double *J1, double *dF_dV);

/* Observables of an arbitrary state y at source voltage V (for directional
 * derivatives of the outputs).  out: SI observables of y's static part. */
int hfdea_transient_observe_state(hfdea_transient *tr, double V, const double *y,
                                  hfdea_observables *out);

#endif
