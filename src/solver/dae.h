/* The transient DAE of a model, apart from any integrator.
 *
 * State y = [x | v | A | q]: the static unknowns x (displacements, pressure,
 * potential, w, V_e, P), the velocities v of the displacement unknowns, the
 * internal variables A (Maxwell branches, Debye terms, resistive lines), and
 * (with a series resistance) the electrode charge q.  Rows of F(t, y, ẏ):
 *   displacement i:  ẋ_i - v_i = 0
 *   momentum i:      Σ_j M_ij v̇_j + r_i(x) + f_visc,i(x, A) (+ c v_w) = 0
 *   p, φ, V_e, P:    r_i(x) = 0                            (algebraic)
 *   A:               Ȧ + gA(x, A) = 0
 *   q:               R_s q̇ - (V_s - V_e) + R_s (σ/ε) q = 0  (R_s > 0)
 * r is the model's static residual, so the static (KINSOL) state is exactly
 * the long-time limit of every dwell.
 *
 * Why apart from the integrator: the DAE is what the physics defines, and
 * more than one method asks it the same questions -- IDA integrates it
 * (solver/transient.c holds one and drives IDA on it), the small-signal
 * frequency response linearizes it at an operating point and solves phasor
 * systems (J0 + iω J1) Y = B, and sensitivities or a Python caller want the
 * residual and its Jacobians at a state of their own.  So the object knows
 * no SUNDIALS: plain arrays in, plain arrays out, KLU only for its own
 * stability test (dae_stability.c).  Its pieces: the layout and the
 * residual (dae.c), the iteration matrices and their patterns
 * (dae_matrix.c), the internal variables' elimination from the condensed
 * matrix (dae_internal.c), the linearization and the Jacobian check
 * (dae_linearize.c), the stability test of a state (dae_stability.c). */
#ifndef HFDEA_SOLVER_DAE_H
#define HFDEA_SOLVER_DAE_H

#include "model/model.h"

/* A transient problem: the control, the circuit and the source, which the
 * DAE reads, and the integrator's settings, which only the IDA driver
 * (solver/transient.h) reads.  One struct, so that a study that both
 * linearizes and integrates (the frequency response) hands the same
 * problem to both and they cannot disagree about it. */
typedef struct hfdea_transient_params {
  hfdea_control control;          /* mass or length mode (voltage/charge set here)  */
  double rtol, atol;              /* IDA tolerances (atol per unit natural scale)   */
  double max_step;                /* s, 0 = none (IDA)                               */
  double series_resistance;       /* ohm                                             */
  double leakage_rate;            /* σ/ε, 1/s                                        */
  double breakdown_field;         /* V/m, 0 = no breakdown event (IDA)               */
  double (*source)(void *ctx, double t); /* V_s(t), V                              */
  void *source_ctx;
} hfdea_transient_params;

/* Quantities of a DAE state at a time, SI. */
typedef struct hfdea_transient_observables {
  hfdea_observables o;     /* static observables of x                       */
  double time;             /* s                                              */
  double source_voltage;   /* V                                              */
  double mass_velocity;    /* m/s, rate of elongation (> 0: the mass descends) */
  double current;          /* A, into the inner electrode incl. leakage      */
} hfdea_transient_observables;

typedef struct hfdea_dae hfdea_dae;

/* Create the DAE of `m` (borrowed; its control is set to prm->control).
 *   x0   in   a static state (m->n values): the static Jacobian's pattern is
 *             taken there (an inverted element: HFDEA_ERR_PHYSICS)
 *   prm  in   the problem (copied; the source callback and its context are
 *             borrowed)
 *   out  out  the DAE (hfdea_dae_free) */
int hfdea_dae_create(hfdea_model *m, const double *x0, const hfdea_transient_params *prm,
                     hfdea_dae **out);

/* Free `*dae` (may be NULL) and set it to NULL. */
void hfdea_dae_free(hfdea_dae **dae);

/* Size N of the state y. */
hfdea_index hfdea_dae_size(const hfdea_dae *dae);

/* The initial state at rest from the static state x0 (m->n values): y = x0,
 * velocities 0, branches relaxed, charge from x0; ẏ = 0, consistent for a
 * static equilibrium.  y, yp: out, N values each (caller's). */
int hfdea_dae_initial_state(hfdea_dae *dae, const double *x0, double *y, double *yp);

/* The source is left-continuous at t_end, the stop time of the segment an
 * integrator works on (INFINITY: none); see hfdea_dae_source. */
void hfdea_dae_set_segment_end(hfdea_dae *dae, double t_end);

/* The source voltage V_s(t), V. */
double hfdea_dae_source(const hfdea_dae *dae, double t);

/* The residual F(t, y, ẏ) into r (N values each).  Returns HFDEA_OK; 1 when
 * the state inverts an element (recoverable: a shorter step may not); < 0
 * on another failure. */
int hfdea_dae_residual(hfdea_dae *dae, double t, const double *y, const double *yp, double *r);

/* The CSC pattern of the iteration matrix on y (N + 1 and *nnz entries,
 * borrowed: valid until hfdea_dae_free), built on first use. */
int hfdea_dae_pattern(hfdea_dae *dae, const hfdea_index **colptr, const hfdea_index **rowval,
                      hfdea_index *nnz);

/* The iteration matrix G = ∂F/∂y + cj ∂F/∂ẏ at (t, y, ẏ) into val (nnz
 * values on hfdea_dae_pattern's pattern).  Returns as hfdea_dae_residual. */
int hfdea_dae_iteration_matrix(hfdea_dae *dae, double t, double cj, const double *y,
                               const double *yp, double *val);

/* The DAE linearized at (y, ẏ) under the source held at V (volts): the
 * values of J0 = ∂F/∂y and J1 = ∂F/∂ẏ on hfdea_dae_pattern's pattern (G is
 * affine in cj: J0 at cj = 0, J1 from cj = 1), and dF_dV = ∂F/∂V_s (per
 * volt, by a central difference: F is affine in V_s).
 *   J0, J1  out  nnz values each (caller's; either may be NULL)
 *   dF_dV   out  N values (may be NULL) */
int hfdea_dae_linearize(hfdea_dae *dae, double V, const double *y, const double *yp, double *J0,
                        double *J1, double *dF_dV);

/* Static observables of an arbitrary state y under the source held at V
 * (for directional derivatives of the outputs), the internal variables'
 * charge included. */
int hfdea_dae_observe_state(hfdea_dae *dae, double V, const double *y, hfdea_observables *out);

/* Observables of the state (y, ẏ) at time t: the static ones of y, the
 * source, the weight's velocity and the source current (from the circuit,
 * or dq/dt by a directional difference along ẏ). */
int hfdea_dae_observe(hfdea_dae *dae, double t, const double *y, const double *yp,
                      hfdea_transient_observables *out);

/* Energies of the state y at time t (J): kinetic ½ vᵀ M v and the model's
 * potential Π(x) (strain energy, field enthalpy, weights).  Without
 * dissipation, at a constant source voltage, their sum is conserved. */
int hfdea_dae_energy(hfdea_dae *dae, double t, const double *y, double *kinetic,
                     double *potential);

/* The stability test of the state y: the instantaneous tangent K_V of its
 * static part at its internal variables (dae_stability.c).  It leaves the
 * model under voltage control: set the control again before using it.
 *   sign   out  sign of det K_V (0: K_V is exactly singular or, with *sigma
 *               NaN, an element is inverted)
 *   sigma  out  estimate of K_V's smallest singular value (non-dimensional) */
int hfdea_dae_stability(hfdea_dae *dae, const double *y, int *sign, double *sigma);

/* Verification: max |G - G_fd| / max |G| of the iteration matrix at
 * (t, y, ẏ, cj) against central differences of the residual. */
int hfdea_dae_check_jacobian(hfdea_dae *dae, double t, double cj, const double *y,
                             const double *yp, double *rel_err);

#endif
