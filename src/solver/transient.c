/* The transient integrator: IDA through a protocol, segment by segment,
 * with restarts at the jumps of the source and at checkpoints, and the
 * observables of the state it reaches.  The DAE itself (residual, iteration
 * matrices, the condensed linear solver) is in transient_dae.c, its
 * linearization in transient_linearize.c; transient.h says what the state
 * and the rows are. */
#include "solver/transient.h"
#include "solver/transient_impl.h"

#include <ida/ida.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "core/constants.h"
#include "fem/csc_pattern.h"
#include "core/clock.h"
#include "hfdea/status.h"
#include "solver/klu_linsol.h"
#include "solver/sundials_call.h"

/* Velocity tolerances: a displacement tolerance per this time (s).  The
 * hanging mass moves on the time scale of its oscillation (> ms), and its
 * velocity is error-tested at this absolute tolerance: it carries the
 * motion the outputs report (strain, velocity, current) and the energy of
 * the oscillation, which rides on a large static displacement that the
 * relative tolerance of w alone would not resolve. */
#define VELOCITY_TIME_SCALE 1e-3
/* The wall's own nodes follow the mass quasi-statically but carry the
 * wall's own modes: thickness and breathing modes of microseconds, and
 * axial waves along the fiber (fiber I: ~0.5 kHz, damped by the wall's
 * Kelvin-Voigt viscosity to a damping ratio of ~0.01-0.03) that every
 * voltage step excites and that ring for ~0.5 s.  Their velocities are left
 * out of IDA's error test (like the algebraic unknowns, see id_err): their
 * displacements are error-tested, which bounds the velocity of every mode
 * the steps resolve, and no output reads a wall velocity.  Tested, they held
 * the main job at ~14 steps per period of the axial wave until it had
 * decayed below this tolerance (85 % of its steps; bench/README.md).  Newton
 * still converges them on this scale: a millisecond scale made the error
 * test, and a much looser one Newton, chase the microsecond modes' noise. */
#define WALL_VELOCITY_TIME_SCALE 1e-6
/* Relative step of the forward difference that gives the current (1): the
 * largest unknown moves by this fraction.  √ε balances the difference's
 * truncation (~ the step, relative) against round-off in the charge (~ ε
 * over the step): both ~1e-8 of the current, far below the integration's
 * error in it (~1e-4). */
#define CURRENT_FD_STEP 1e-8
enum { IDA_MAX_STEPS = 1000000 };
/* IDA is called for at most this many steps at a time, so that a stalled
 * integration is seen long before IDA_MAX_STEPS: continuing a call that ran
 * out of steps is the same computation as one longer call. */
enum { IDA_STEP_CHUNK = 10000 };

/* An IDA setup call, checked and named (sundials_call.h). */
#define IDA_CALL(call) HFDEA_SUN_CALL(call, IDA_SUCCESS, IDA_MEM_FAIL)
/* A chunk of steps that advances less than this (s) has stalled: the fastest
 * motion the models resolve (the wall's own damped vibration) takes
 * microseconds, so an average step below 1e-13 s means the state is running
 * into a singularity (the wall collapsing past pull-in, an element about to
 * invert) that smaller and smaller steps chase without end. */
#define IDA_STALL_ADVANCE 1e-9

static int breakdown_root(double t, N_Vector yy, N_Vector ypv, double *g, void *user) {
  (void)t; (void)ypv;
  hfdea_transient *tr = user;
  hfdea_observables o;
  if (tr->model->ops->observe(tr->model, N_VGetArrayPointer(yy), &o) != HFDEA_OK) {
    hfdea_error_clear();
    return 1;
  }
  g[0] = o.max_field - tr->prm.breakdown_field;
  return 0;
}

static void ida_silent(int code, const char *module, const char *function, char *msg, void *u) {
  (void)code; (void)module; (void)function; (void)msg; (void)u;
}

static int setup_layout(hfdea_transient *tr) {
  hfdea_model *m = tr->model;
  const hfdea_index n = m->n;
  tr->n = n;
  tr->vel_of = malloc(sizeof(hfdea_index) * (size_t)n);
  tr->disp_of = malloc(sizeof(hfdea_index) * (size_t)n);
  if (!tr->vel_of || !tr->disp_of) HFDEA_ERROR(HFDEA_ERR_MEMORY, "transient layout");
  tr->nv = 0;
  tr->w_vel = -1;
  /* a displacement without mass (a massless wall, density 0) stays
   * quasi-static: no velocity, its momentum row is algebraic */
  unsigned char *has_mass = calloc((size_t)n, 1);
  if (!has_mass) HFDEA_ERROR(HFDEA_ERR_MEMORY, "transient layout");
  for (hfdea_index k = 0; k < tr->dyn.n_mass; k++)
    if (tr->dyn.mass_row[k] == tr->dyn.mass_col[k] && tr->dyn.mass_val[k] > 0.0)
      has_mass[tr->dyn.mass_row[k]] = 1;
  for (hfdea_index i = 0; i < n; i++) {
    const int moving = tr->dyn.is_displacement[i] && has_mass[i] &&
                       !(i == m->w_index && tr->prm.control.length_control);
    tr->vel_of[i] = moving ? tr->nv : -1;
    if (moving) tr->disp_of[tr->nv++] = i;
  }
  free(has_mass);
  if (tr->vel_of[m->w_index] >= 0) tr->w_vel = tr->vel_of[m->w_index];
  tr->na = tr->dyn.n_internal;
  tr->nq = tr->prm.series_resistance > 0.0 ? 1 : 0;
  tr->N = n + tr->nv + tr->na + tr->nq;
  tr->Nz = n + tr->nq; /* the velocities and the internal variables eliminated */
  tr->q_index = tr->nq ? n + tr->nv + tr->na : -1;
  /* charge of one unit of q̂ is 2π ε V_ref H = 2π μ0 H³ / V_ref */
  const double H = m->length_scale;
  tr->charge_scale = HFDEA_TWO_PI * m->stress_scale * H * H * H / m->voltage_scale;
  tr->R_hat = tr->prm.series_resistance * tr->charge_scale / m->voltage_scale;
  return HFDEA_OK;
}

/* Initial y, y' from the static state: velocities 0, branches relaxed,
 * charge from the static state.  y' = 0 is consistent for a static state. */
static int initial_state(hfdea_transient *tr, const double *x0) {
  hfdea_model *m = tr->model;
  double *y = N_VGetArrayPointer(tr->y), *yp = N_VGetArrayPointer(tr->yp);
  memset(y, 0, sizeof(double) * (size_t)tr->N);
  memset(yp, 0, sizeof(double) * (size_t)tr->N);
  memcpy(y, x0, sizeof(double) * (size_t)tr->n);
  if (tr->na) HFDEA_CALL(m->ops->internal_relaxed(m, x0, y + tr->n + tr->nv));
  if (tr->nq) {
    hfdea_observables o;
    HFDEA_CALL(m->ops->observe(m, x0, &o));
    y[tr->q_index] = o.charge / tr->charge_scale;
  }
  /* tolerances and the differential/algebraic split */
  double *atol = N_VGetArrayPointer(tr->atol), *id = N_VGetArrayPointer(tr->id);
  for (hfdea_index i = 0; i < tr->N; i++) {
    atol[i] = tr->prm.atol;
    id[i] = 0.0;
  }
  for (hfdea_index k = 0; k < tr->nv; k++) {
    id[tr->disp_of[k]] = 1.0;
    id[tr->n + k] = 1.0;
    atol[tr->n + k] = tr->prm.atol / (k == tr->w_vel ? VELOCITY_TIME_SCALE
                                                     : WALL_VELOCITY_TIME_SCALE);
  }
  for (hfdea_index k = 0; k < tr->na; k++) id[tr->n + tr->nv + k] = 1.0;
  if (tr->nq) id[tr->q_index] = 1.0;
  /* the error test's mask: the wall velocities out (WALL_VELOCITY_TIME_SCALE) */
  double *ie = N_VGetArrayPointer(tr->id_err);
  memcpy(ie, id, sizeof(double) * (size_t)tr->N);
  for (hfdea_index k = 0; k < tr->nv; k++)
    if (k != tr->w_vel) ie[tr->n + k] = 0.0;
  return HFDEA_OK;
}

/* A fresh KLU solver and IDA integrator at (tr->t, y, y'), with the same
 * settings every time: the initial creation and every restart go through
 * here, so a restarted integration is the same computation whether the
 * state came from memory or from a checkpoint file. */
static int integrator_setup(hfdea_transient *tr) {
  const hfdea_transient_params *prm = &tr->prm;
  /* the condensed solver (transient_dae.c) on hfdea's KLU: AMD on A + Aᵀ (far
   * less fill than SUNDIALS' default COLAMD on this structurally symmetric
   * matrix), one analysis for the whole run, kept across the IDAReInit of
   * every jump. */
  HFDEA_CALL(hfdea_tr_condensed_solver(tr, &tr->LS));
  HFDEA_SUN_NEW(tr->ida, IDACreate(tr->ctx));
  IDA_CALL(IDAInit(tr->ida, hfdea_tr_residual, tr->t, tr->y, tr->yp));
  IDA_CALL(IDASVtolerances(tr->ida, prm->rtol, tr->atol));
  IDA_CALL(IDASetUserData(tr->ida, tr));
  /* IDA reads id for its error test (IDASetSuppressAlg) and for IDACalcIC;
   * the integration runs with the test's mask, reinit_jump switches to the
   * full split for the initial condition */
  IDA_CALL(IDASetId(tr->ida, tr->id_err));
  IDA_CALL(IDASetSuppressAlg(tr->ida, SUNTRUE));
  IDA_CALL(IDASetLinearSolver(tr->ida, tr->LS, tr->J));
  IDA_CALL(IDASetJacFn(tr->ida, hfdea_tr_condensed_jacobian));
  IDA_CALL(IDASetMaxNumSteps(tr->ida, IDA_STEP_CHUNK));
  IDA_CALL(IDASetErrHandlerFn(tr->ida, ida_silent, NULL));
  if (prm->max_step > 0.0) IDA_CALL(IDASetMaxStep(tr->ida, prm->max_step));
  if (prm->breakdown_field > 0.0) IDA_CALL(IDARootInit(tr->ida, 1, breakdown_root));
  return HFDEA_OK;
}

/* Add IDA's counters to the base before they are zeroed. */
static void accumulate_counters(hfdea_transient *tr) {
  long v;
  if (!tr->ida) return;
  if (IDAGetNumSteps(tr->ida, &v) == IDA_SUCCESS) tr->base_steps += v;
  if (IDAGetNumResEvals(tr->ida, &v) == IDA_SUCCESS) tr->base_res += v;
  if (IDAGetNumJacEvals(tr->ida, &v) == IDA_SUCCESS) tr->base_jac += v;
  if (IDAGetNumNonlinSolvIters(tr->ida, &v) == IDA_SUCCESS) tr->base_nni += v;
  if (IDAGetNumNonlinSolvConvFails(tr->ida, &v) == IDA_SUCCESS) tr->base_ncf += v;
  if (IDAGetNumErrTestFails(tr->ida, &v) == IDA_SUCCESS) tr->base_netf += v;
}

/* The SUNDIALS context, the condensed pattern and the state vectors. */
static int solver_vectors(hfdea_transient *tr, const double *x0) {
  HFDEA_SUN_CALL(SUNContext_Create(NULL, &tr->ctx), 0, -1); /* -1: its allocation failed */
  HFDEA_CALL(hfdea_tr_internal_setup(tr));
  HFDEA_CALL(hfdea_tr_condensed_pattern(tr, x0));
  HFDEA_SUN_NEW(tr->y, N_VNew_Serial(tr->N, tr->ctx));
  /* IDA clones its vectors from y: with the fused operations its linear
   * combinations (the predictor, IDAGetSolution's interpolation at every
   * history row) are one pass over the state instead of one per term */
  HFDEA_SUN_CALL(N_VEnableFusedOps_Serial(tr->y, SUNTRUE), 0, -1);
  HFDEA_SUN_NEW(tr->yp, N_VNew_Serial(tr->N, tr->ctx));
  HFDEA_SUN_NEW(tr->atol, N_VNew_Serial(tr->N, tr->ctx));
  HFDEA_SUN_NEW(tr->id, N_VNew_Serial(tr->N, tr->ctx));
  HFDEA_SUN_NEW(tr->id_err, N_VNew_Serial(tr->N, tr->ctx));
  return HFDEA_OK;
}

int hfdea_transient_create(hfdea_model *m, const double *x0, double t0,
                           const hfdea_transient_params *prm, hfdea_transient **out) {
  *out = NULL;
  hfdea_transient *tr = calloc(1, sizeof *tr);
  if (!tr) HFDEA_ERROR(HFDEA_ERR_MEMORY, "transient solver");
  tr->model = m;
  tr->prm = *prm;
  tr->t_segment_end = INFINITY;
  tr->t = t0;
  int rc = m->ops->set_control(m, &prm->control);
  if (rc == HFDEA_OK) rc = m->ops->dynamics(m, &tr->dyn);
  if (rc == HFDEA_OK) rc = setup_layout(tr);
  if (rc == HFDEA_OK) {
    tr->s_nnz = m->nnz;
    tr->s_colptr = malloc(sizeof(hfdea_index) * (size_t)(m->n + 1));
    tr->s_rowval = malloc(sizeof(hfdea_index) * (size_t)m->nnz);
    tr->s_val = malloc(sizeof(double) * (size_t)m->nnz);
    tr->internal_val = malloc(sizeof(double) * (size_t)(tr->dyn.n_internal_pairs + 1));
    tr->r_static = malloc(sizeof(double) * (size_t)m->n);
    tr->gA = malloc(sizeof(double) * (size_t)(tr->na + 1));
    tr->x_work = malloc(sizeof(double) * (size_t)tr->N);
    if (!tr->s_colptr || !tr->s_rowval || !tr->s_val || !tr->internal_val || !tr->r_static ||
        !tr->gA || !tr->x_work)
      rc = HFDEA_RECORD(HFDEA_ERR_MEMORY, "work arrays");
  }
  if (rc == HFDEA_OK) rc = solver_vectors(tr, x0);
  if (rc == HFDEA_OK) rc = initial_state(tr, x0);
  if (rc == HFDEA_OK) rc = integrator_setup(tr);
  if (rc == HFDEA_OK) rc = hfdea_tr_stability_reference(tr);
  if (rc != HFDEA_OK) {
    hfdea_transient_free(&tr);
    return HFDEA_RECORD(rc, "setting up IDA/KLU at t = %g s", t0);
  }
  *out = tr;
  return HFDEA_OK;
}

int hfdea_transient_set_stop(hfdea_transient *tr, double t_stop) {
  if (IDASetStopTime(tr->ida, t_stop) != IDA_SUCCESS)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "stop time %g s is behind the integrator (%g s)", t_stop,
                tr->t);
  tr->t_segment_end = t_stop;
  return HFDEA_OK;
}

static const char *ida_flag_text(int flag) {
  switch (flag) {
    case IDA_TOO_MUCH_WORK: return "too many steps";
    case IDA_TOO_MUCH_ACC: return "the tolerances cannot be met";
    case IDA_ERR_FAIL: return "repeated error-test failures (a fast event the steps cannot follow)";
    case IDA_CONV_FAIL: return "repeated Newton convergence failures";
    case IDA_LSETUP_FAIL: return "the KLU factorization failed (singular Jacobian)";
    case IDA_LSOLVE_FAIL: return "the KLU solve failed";
    case IDA_RES_FAIL: return "the residual failed";
    case IDA_REP_RES_ERR: return "repeated inverted elements (the fiber collapsed or tore)";
    case IDA_CONSTR_FAIL: return "a constraint failed";
    default: return "IDA failed";
  }
}

/* What to try after IDA flag `flag`. */
static const char *ida_flag_hint(int flag) {
  switch (flag) {
    case IDA_TOO_MUCH_ACC:
      return "loosen solver.rtol and solver.atol (they ask for more digits than double precision "
             "holds)";
    case IDA_TOO_MUCH_WORK:
    case IDA_ERR_FAIL:
    case IDA_CONV_FAIL:
    case IDA_REP_RES_ERR:
      return "if the voltage is above the pull-in voltage (see a static study of the same "
             "scenario) the wall collapses and the run cannot go on: lower protocol.max or set "
             "material.breakdown_field; otherwise give a finite protocol.rise_time or a smaller "
             "solver.max_step";
    case IDA_LSETUP_FAIL:
    case IDA_LSOLVE_FAIL:
      return "the Jacobian became singular, as at an instability: check the load and the "
             "voltage against a static study of the same scenario";
    default:
      return "try a smaller solver.rtol or solver.max_step, or a finite protocol.rise_time";
  }
}

/* The error of an advance that stopped at tr->t on `cause` (what IDA did;
 * `flag` its flag for the hint, `code` the error code of a stall): the
 * rate-dependent pull-in when the stability test says the wall lost its
 * stability, else the stall or failure itself ("stalled: ..." when
 * `stalled`, "stopped: ..." otherwise). */
static int stop_error(hfdea_transient *tr, int code, int flag, int stalled, const char *cause) {
  if (hfdea_tr_unstable(tr)) {
    const hfdea_transient_instability *in = &tr->instability;
    char why[96];
    if (in->det_flipped && !(in->sigma_ratio < HFDEA_TR_FOLD_SIGMA_RATIO))
      snprintf(why, sizeof why, "is no longer positive definite (past the fold)");
    else
      snprintf(why, sizeof why, "became singular (σ_min %.2g of its start value)",
               in->sigma_ratio);
    tr->event = HFDEA_TR_EVENT_INSTABILITY;
    /* the trace keeps 512 characters: this message stays below */
    HFDEA_ERROR(HFDEA_ERR_PHYSICS,
                "rate-dependent pull-in at t = %.9g s, %.6g V: the wall's instantaneous tangent "
                "stiffness %s and the wall collapses (IDA: %s). %s; lower protocol.max to stay "
                "below", in->time, in->source_voltage, why, cause,
                tr->dyn.resistive_electrodes
                    ? "With resistive electrodes the fed end takes the source's voltage "
                      "first and the far end lags (history.csv: voltage_far_end_V)"
                : tr->dyn.maxwell_branches
                    ? "A viscoelastic wall pulls in between the relaxed material's static "
                      "pull-in and the instantaneous modulus's, by the rate"
                : tr->dyn.charged_internal
                    ? "With dielectric relaxation the wall pulls in between its static pull-in "
                      "at the relaxed permittivity and that at the instantaneous one, by the rate"
                    : "An elastic wall pulls in at its static pull-in (a static study), or "
                           "below it when its inertia overshoots a fast step");
  }
  tr->event = stalled ? HFDEA_TR_EVENT_STALL : HFDEA_TR_EVENT_NONE;
  if (stalled)
    HFDEA_ERROR(code, "the transient integration stalled at t = %.9g s: %s, as when the wall "
                "collapses (electromechanical instability) or an element is about to invert. "
                "Try: %s.", tr->t, cause, ida_flag_hint(flag));
  HFDEA_ERROR(code, "the transient integration stopped at t = %.9g s: %s (IDA flag %d). Try: %s.",
              tr->t, cause, flag, ida_flag_hint(flag));
}

int hfdea_transient_advance(hfdea_transient *tr, double t_out, double *t_reached) {
  const double t0 = hfdea_wall_clock();
  double tret = tr->t, t_chunk = tr->t;
  long steps = 0;
  int flag, stalled = 0;
  tr->event = HFDEA_TR_EVENT_NONE;
  for (;;) {
    flag = IDASolve(tr->ida, t_out, &tret, tr->y, tr->yp, IDA_NORMAL);
    if (flag != IDA_TOO_MUCH_WORK) break;
    steps += IDA_STEP_CHUNK;
    stalled = tret - t_chunk < IDA_STALL_ADVANCE;
    if (stalled || steps >= IDA_MAX_STEPS) break;
    t_chunk = tret;
  }
  tr->wall_seconds += hfdea_wall_clock() - t0;
  tr->t = tret;
  *t_reached = tret;
  if (flag == IDA_ROOT_RETURN) {
    tr->event = HFDEA_TR_EVENT_BREAKDOWN;
    HFDEA_ERROR(HFDEA_ERR_PHYSICS,
                "dielectric breakdown at t = %.9g s: the true field reached the breakdown field "
                "%.4g V/m. To see past it, raise or remove material.breakdown_field", tret,
                tr->prm.breakdown_field);
  }
  char cause[160];
  if (stalled) {
    double h = 0.0;
    IDAGetLastStep(tr->ida, &h);
    snprintf(cause, sizeof cause, "%d steps advanced less than %g s (last step %.3g s)",
             IDA_STEP_CHUNK, IDA_STALL_ADVANCE, h);
    return stop_error(tr, HFDEA_ERR_PHYSICS, IDA_TOO_MUCH_WORK, 1, cause);
  }
  /* Newton failing at a step as short as a stalled one's: the same singularity */
  double h_now = 0.0;
  if ((flag == IDA_CONV_FAIL || flag == IDA_ERR_FAIL) &&
      IDAGetCurrentStep(tr->ida, &h_now) == IDA_SUCCESS &&
      h_now < IDA_STALL_ADVANCE / IDA_STEP_CHUNK) {
    snprintf(cause, sizeof cause, "%s at steps of %.3g s", ida_flag_text(flag), h_now);
    return stop_error(tr, HFDEA_ERR_PHYSICS, flag, 1, cause);
  }
  if (flag < 0) {
    snprintf(cause, sizeof cause, "%s", ida_flag_text(flag));
    /* inverted elements or a singular iteration matrix: where the wall
     * collapses too, so the stability test tells */
    if (flag == IDA_REP_RES_ERR || flag == IDA_LSETUP_FAIL)
      return stop_error(tr, flag == IDA_REP_RES_ERR ? HFDEA_ERR_PHYSICS : HFDEA_ERR_SOLVER,
                        flag, 0, cause);
    HFDEA_ERROR(HFDEA_ERR_SOLVER, "the transient integration stopped at t = %.9g s: %s (IDA "
                "flag %d). Try: %s.", tret, cause, flag, ida_flag_hint(flag));
  }
  return HFDEA_OK;
}

hfdea_transient_event hfdea_transient_last_event(const hfdea_transient *tr,
                                                 hfdea_transient_instability *info) {
  if (info) *info = tr->instability;
  return tr->event;
}

int hfdea_transient_reinit_jump(hfdea_transient *tr) {
  accumulate_counters(tr);
  tr->t_segment_end = INFINITY; /* the jump is taken: the new level from now */
  if (IDAReInit(tr->ida, tr->t, tr->y, tr->yp) != IDA_SUCCESS)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "IDAReInit failed at t = %g s", tr->t);
  /* look ahead a short time for the consistent algebraic state after the jump */
  const double tout1 = tr->t + 1e-6 * fmax(1.0, fabs(tr->t));
  /* the initial condition needs every differential unknown marked: the
   * velocities stay, their rates follow (the error test's mask after) */
  int flag = IDASetId(tr->ida, tr->id) == IDA_SUCCESS ? IDA_SUCCESS : IDA_ILL_INPUT;
  if (flag == IDA_SUCCESS) flag = IDACalcIC(tr->ida, IDA_YA_YDP_INIT, tout1);
  if (IDASetId(tr->ida, tr->id_err) != IDA_SUCCESS)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "IDASetId failed at t = %g s", tr->t);
  if (flag < 0)
    HFDEA_ERROR(HFDEA_ERR_SOLVER, "no consistent state after the voltage jump at t = %g s: %s",
                tr->t, ida_flag_text(flag));
  if (IDAGetConsistentIC(tr->ida, tr->y, tr->yp) != IDA_SUCCESS)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "IDAGetConsistentIC failed");
  return HFDEA_OK;
}

/* The electrode charge of state x (C), by the model's charge-only
 * evaluation where it has one. */
static int charge_of(hfdea_transient *tr, const double *y, double *q) {
  hfdea_model *m = tr->model;
  if (m->ops->charge) {
    HFDEA_CALL(m->ops->charge(m, y, q));
  } else {
    hfdea_observables o;
    HFDEA_CALL(m->ops->observe(m, y, &o));
    *q = o.charge;
  }
  double qi;
  HFDEA_CALL(hfdea_tr_internal_charge(tr, y, &qi));
  *q += qi;
  return HFDEA_OK;
}

int hfdea_tr_internal_charge(hfdea_transient *tr, const double *y, double *q) {
  hfdea_model *m = tr->model;
  *q = 0.0;
  if (!tr->dyn.charged_internal || !m->ops->internal_charge) return HFDEA_OK;
  return m->ops->internal_charge(m, y, y + tr->n + tr->nv, q);
}

int hfdea_transient_observe(hfdea_transient *tr, hfdea_transient_observables *out) {
  hfdea_model *m = tr->model;
  const double *y = N_VGetArrayPointer(tr->y), *yp = N_VGetArrayPointer(tr->yp);
  memset(out, 0, sizeof *out);
  const hfdea_control c = hfdea_tr_control_at(tr, tr->t, y);
  HFDEA_CALL(m->ops->set_control(m, &c));
  HFDEA_CALL(m->ops->observe(m, y, &out->o));
  double qi;
  HFDEA_CALL(hfdea_tr_internal_charge(tr, y, &qi));
  out->o.charge += qi; /* the Debye terms' polarization */
  out->time = tr->t;
  out->source_voltage = hfdea_tr_source_at(tr, tr->t);
  out->mass_velocity = -yp[m->w_index] * m->length_scale;
  if (tr->nq) {
    /* the source current feeds the electrode charge and the leakage */
    out->current = (yp[tr->q_index] + tr->prm.leakage_rate * y[tr->q_index]) * tr->charge_scale;
    return HFDEA_OK;
  }
  /* dq/dt = ∇q · ẋ by a forward directional difference from the state's own
   * charge: one more charge per history row instead of two */
  /* (and along Ṗ when the internal variables carry charge: Debye terms) */
  const hfdea_index a0 = tr->n + tr->nv, a1 = tr->dyn.charged_internal ? a0 + tr->na : a0;
  double norm = 0.0, xnorm = 0.0;
  for (hfdea_index i = 0; i < tr->n; i++) {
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
    for (hfdea_index i = 0; i < tr->n; i++) tr->x_work[i] = y[i] + h * yp[i];
    for (hfdea_index i = a0; i < a1; i++) tr->x_work[i] = y[i] + h * yp[i];
    HFDEA_CALL(charge_of(tr, tr->x_work, &qp));
    dqdt = (qp - out->o.charge) / h;
  }
  out->current = dqdt + tr->prm.leakage_rate * out->o.charge;
  return HFDEA_OK;
}

const double *hfdea_transient_static_state(const hfdea_transient *tr) {
  return N_VGetArrayPointer(tr->y);
}

void hfdea_transient_get_stats(const hfdea_transient *tr, hfdea_transient_stats *st) {
  memset(st, 0, sizeof *st);
  if (tr->ida) {
    IDAGetNumSteps(tr->ida, &st->steps);
    IDAGetNumResEvals(tr->ida, &st->residual_evals);
    IDAGetNumJacEvals(tr->ida, &st->jacobian_evals);
    IDAGetNumNonlinSolvIters(tr->ida, &st->nonlinear_iterations);
    IDAGetNumNonlinSolvConvFails(tr->ida, &st->nonlinear_failures);
    IDAGetNumErrTestFails(tr->ida, &st->error_test_failures);
    IDAGetLastStep(tr->ida, &st->last_step);
    IDAGetLastOrder(tr->ida, &st->last_order);
  }
  st->steps += tr->base_steps;
  st->residual_evals += tr->base_res;
  st->jacobian_evals += tr->base_jac;
  st->nonlinear_iterations += tr->base_nni;
  st->nonlinear_failures += tr->base_ncf;
  st->error_test_failures += tr->base_netf;
  st->residual_seconds = tr->residual_seconds;
  st->jacobian_seconds = tr->jacobian_seconds;
  st->wall_seconds = tr->wall_seconds;
  st->n_state = (long)tr->N;
  st->nnz = (long)tr->cond.pattern.nnz;
  hfdea_klu_linsol_stats(tr->klu, &st->klu);
}

int hfdea_transient_restart(hfdea_transient *tr) {
  accumulate_counters(tr);
  if (tr->ida) IDAFree(&tr->ida);
  if (tr->LS) SUNLinSolFree(tr->LS);
  tr->LS = NULL;
  HFDEA_CALL(integrator_setup(tr));
  return HFDEA_OK;
}

int hfdea_transient_get_state(const hfdea_transient *tr, double *t, const double **y,
                              const double **yp) {
  *t = tr->t;
  *y = N_VGetArrayPointer(tr->y);
  *yp = N_VGetArrayPointer(tr->yp);
  return HFDEA_OK;
}

int hfdea_transient_set_state(hfdea_transient *tr, double t, const double *y, const double *yp,
                              const hfdea_transient_stats *counters) {
  for (hfdea_index i = 0; i < tr->N; i++)
    if (!isfinite(y[i]) || !isfinite(yp[i]))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "state value %ld is not finite", (long)i);
  memcpy(N_VGetArrayPointer(tr->y), y, sizeof(double) * (size_t)tr->N);
  memcpy(N_VGetArrayPointer(tr->yp), yp, sizeof(double) * (size_t)tr->N);
  tr->t = t;
  HFDEA_CALL(hfdea_transient_restart(tr));
  /* the counters of the run so far replace those of the integrator that
   * was created only to be restarted (wall times count from here) */
  tr->base_steps = counters->steps;
  tr->base_res = counters->residual_evals;
  tr->base_jac = counters->jacobian_evals;
  tr->base_nni = counters->nonlinear_iterations;
  tr->base_ncf = counters->nonlinear_failures;
  tr->base_netf = counters->error_test_failures;
  return HFDEA_OK;
}

void hfdea_transient_free(hfdea_transient **ptr) {
  if (!ptr || !*ptr) return;
  hfdea_transient *tr = *ptr;
  if (tr->ida) IDAFree(&tr->ida);
  if (tr->LS) SUNLinSolFree(tr->LS);
  if (tr->J) SUNMatDestroy(tr->J);
  if (tr->y) N_VDestroy(tr->y);
  if (tr->yp) N_VDestroy(tr->yp);
  if (tr->atol) N_VDestroy(tr->atol);
  if (tr->id) N_VDestroy(tr->id);
  if (tr->id_err) N_VDestroy(tr->id_err);
  if (tr->lin_J) SUNMatDestroy(tr->lin_J);
  if (tr->lin_y) N_VDestroy(tr->lin_y);
  if (tr->lin_yp) N_VDestroy(tr->lin_yp);
  if (tr->lin_r) N_VDestroy(tr->lin_r);
  if (tr->ctx) SUNContext_Free(&tr->ctx);
  hfdea_tr_slot_map_release(&tr->full);
  hfdea_tr_slot_map_release(&tr->cond);
  hfdea_tr_internal_release(tr);
  free(tr->moving_mass_row);
  free(tr->moving_mass_col);
  free(tr->moving_mass_val);
  free(tr->vel_of);
  free(tr->disp_of);
  free(tr->s_colptr);
  free(tr->s_rowval);
  free(tr->s_val);
  free(tr->internal_val);
  free(tr->r_static);
  free(tr->gA);
  free(tr->x_work);
  free(tr);
  *ptr = NULL;
}

hfdea_index hfdea_transient_size(const hfdea_transient *tr) { return tr->N; }


int hfdea_transient_energy(hfdea_transient *tr, double *kinetic, double *potential) {
  hfdea_model *m = tr->model;
  const double *y = N_VGetArrayPointer(tr->y), *v = y + tr->n;
  const double H = m->length_scale;
  double ke = 0.0;
  for (hfdea_index k = 0; k < tr->dyn.n_mass; k++) {
    const hfdea_index ki = tr->vel_of[tr->dyn.mass_row[k]], kj = tr->vel_of[tr->dyn.mass_col[k]];
    if (ki >= 0 && kj >= 0) ke += 0.5 * tr->dyn.mass_val[k] * v[ki] * v[kj];
  }
  *kinetic = HFDEA_TWO_PI * m->stress_scale * H * H * H * ke;
  const hfdea_control c = hfdea_tr_control_at(tr, tr->t, y);
  HFDEA_CALL(m->ops->set_control(m, &c));
  HFDEA_CALL(m->ops->energy(m, y, potential));
  return HFDEA_OK;
}
