/* The transient integrator: IDA on the model's DAE (solver/dae.h) through
 * a protocol, segment by segment, with restarts at the jumps of the source
 * and at checkpoints, the observables of the state it reaches, and the
 * stability test where it stalls.  The DAE (residual, iteration matrices,
 * observation of a state) knows no integrator; what IDA needs on top of it
 * is here: tolerances and the differential/algebraic split, the residual
 * and root callbacks, and the condensed linear solver (transient_linsol.c). */
#include "solver/transient.h"
#include "solver/transient_impl.h"

#include <ida/ida.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_sparse.h>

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
  hfdea_model *m = tr->dae->model;
  hfdea_observables o;
  if (m->ops->observe(m, N_VGetArrayPointer(yy), &o) != HFDEA_OK) {
    hfdea_error_clear();
    return 1;
  }
  g[0] = o.max_field - tr->dae->prm.breakdown_field;
  return 0;
}

/* IDA's residual function: the DAE's. */
static int ida_residual(double t, N_Vector yy, N_Vector ypv, N_Vector rr, void *user) {
  hfdea_transient *tr = user;
  return hfdea_dae_residual(tr->dae, t, N_VGetArrayPointer(yy), N_VGetArrayPointer(ypv),
                            N_VGetArrayPointer(rr));
}

static void ida_silent(int code, const char *module, const char *function, char *msg, void *u) {
  (void)code; (void)module; (void)function; (void)msg; (void)u;
}

/* Initial y, y' from the static state (hfdea_dae_initial_state), the
 * tolerances and the differential/algebraic split. */
static int initial_state(hfdea_transient *tr, const double *x0) {
  const hfdea_dae *dae = tr->dae;
  HFDEA_CALL(hfdea_dae_initial_state(tr->dae, x0, N_VGetArrayPointer(tr->y),
                                     N_VGetArrayPointer(tr->yp)));
  double *atol = N_VGetArrayPointer(tr->atol), *id = N_VGetArrayPointer(tr->id);
  for (hfdea_index i = 0; i < dae->N; i++) {
    atol[i] = dae->prm.atol;
    id[i] = 0.0;
  }
  for (hfdea_index k = 0; k < dae->nv; k++) {
    id[dae->disp_of[k]] = 1.0;
    id[dae->n + k] = 1.0;
    atol[dae->n + k] = dae->prm.atol / (k == dae->w_vel ? VELOCITY_TIME_SCALE
                                                        : WALL_VELOCITY_TIME_SCALE);
  }
  for (hfdea_index k = 0; k < dae->na; k++) id[dae->n + dae->nv + k] = 1.0;
  if (dae->nq) id[dae->q_index] = 1.0;
  /* the error test's mask: the wall velocities out (WALL_VELOCITY_TIME_SCALE) */
  double *ie = N_VGetArrayPointer(tr->id_err);
  memcpy(ie, id, sizeof(double) * (size_t)dae->N);
  for (hfdea_index k = 0; k < dae->nv; k++)
    if (k != dae->w_vel) ie[dae->n + k] = 0.0;
  return HFDEA_OK;
}

/* A fresh KLU solver and IDA integrator at (tr->t, y, y'), with the same
 * settings every time: the initial creation and every restart go through
 * here, so a restarted integration is the same computation whether the
 * state came from memory or from a checkpoint file. */
static int integrator_setup(hfdea_transient *tr) {
  const hfdea_transient_params *prm = &tr->dae->prm;
  tr->dae->cond_kept = 0; /* a fresh integrator starts from a fresh Jacobian */
  /* the condensed solver (transient_linsol.c) on hfdea's KLU: AMD on A + Aᵀ (far
   * less fill than SUNDIALS' default COLAMD on this structurally symmetric
   * matrix), one analysis for the whole run, kept across the IDAReInit of
   * every jump. */
  HFDEA_CALL(hfdea_tr_condensed_solver(tr, &tr->LS));
  HFDEA_SUN_NEW(tr->ida, IDACreate(tr->ctx));
  IDA_CALL(IDAInit(tr->ida, ida_residual, tr->t, tr->y, tr->yp));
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

/* The SUNDIALS context, the condensed matrix and the state vectors. */
static int solver_vectors(hfdea_transient *tr) {
  const hfdea_dae *dae = tr->dae;
  HFDEA_SUN_CALL(SUNContext_Create(NULL, &tr->ctx), 0, -1); /* -1: its allocation failed */
  HFDEA_SUN_NEW(tr->J, SUNSparseMatrix(dae->Nz, dae->Nz, dae->cond.pattern.nnz, CSC_MAT, tr->ctx));
  HFDEA_SUN_NEW(tr->y, N_VNew_Serial(dae->N, tr->ctx));
  /* IDA clones its vectors from y: with the fused operations its linear
   * combinations (the predictor, IDAGetSolution's interpolation at every
   * history row) are one pass over the state instead of one per term */
  HFDEA_SUN_CALL(N_VEnableFusedOps_Serial(tr->y, SUNTRUE), 0, -1);
  HFDEA_SUN_NEW(tr->yp, N_VNew_Serial(dae->N, tr->ctx));
  HFDEA_SUN_NEW(tr->atol, N_VNew_Serial(dae->N, tr->ctx));
  HFDEA_SUN_NEW(tr->id, N_VNew_Serial(dae->N, tr->ctx));
  HFDEA_SUN_NEW(tr->id_err, N_VNew_Serial(dae->N, tr->ctx));
  return HFDEA_OK;
}

/* The stability test at the start state (tr->y at creation): stab_sign0,
 * stab_sigma0; the model's control restored after. */
static int stability_reference(hfdea_transient *tr) {
  const double *y = N_VGetArrayPointer(tr->y);
  HFDEA_CALL(hfdea_dae_stability(tr->dae, y, &tr->stab_sign0, &tr->stab_sigma0));
  const hfdea_control c = hfdea_dae_control_at(tr->dae, tr->t, y);
  HFDEA_CALL(tr->dae->model->ops->set_control(tr->dae->model, &c));
  return HFDEA_OK;
}

int hfdea_transient_stability_at(hfdea_transient *tr, double t, const double *y,
                                 hfdea_transient_instability *in) {
  int sign;
  double sigma;
  memset(in, 0, sizeof *in);
  in->time = t;
  in->source_voltage = hfdea_dae_source(tr->dae, t);
  const int rc = hfdea_dae_stability(tr->dae, y, &sign, &sigma);
  /* the model's control back to the integrator's own state */
  const double *now = N_VGetArrayPointer(tr->y);
  const hfdea_control c = hfdea_dae_control_at(tr->dae, tr->t, now);
  tr->dae->model->ops->set_control(tr->dae->model, &c);
  if (rc != HFDEA_OK) {
    hfdea_error_clear();
    return -1;
  }
  if (isnan(sigma)) return -1; /* an inverted element: no tangent to judge */
  in->sigma_ratio = tr->stab_sigma0 > 0.0 ? sigma / tr->stab_sigma0 : NAN;
  in->det_flipped = sign != 0 && tr->stab_sign0 != 0 && sign != tr->stab_sign0;
  const int singular = sign == 0 && sigma == 0.0;
  return in->det_flipped || singular || in->sigma_ratio < HFDEA_TR_FOLD_SIGMA_RATIO;
}

/* The test at the current state (tr->t, tr->y) into tr->instability: 1
 * when the wall has lost stability, 0 otherwise (also when the test cannot
 * run). */
static int unstable(hfdea_transient *tr) {
  if (hfdea_tr_full_state(tr) != HFDEA_OK) {
    hfdea_error_clear();
    return 0;
  }
  return hfdea_transient_stability_at(tr, tr->t, N_VGetArrayPointer(tr->y), &tr->instability) ==
         1;
}

int hfdea_transient_create(hfdea_model *m, const double *x0, double t0,
                           const hfdea_transient_params *prm, hfdea_transient **out) {
  *out = NULL;
  hfdea_transient *tr = calloc(1, sizeof *tr);
  if (!tr) HFDEA_ERROR(HFDEA_ERR_MEMORY, "transient solver");
  tr->t = t0;
  int rc = hfdea_dae_create(m, x0, prm, &tr->dae);
  if (rc == HFDEA_OK) rc = solver_vectors(tr);
  if (rc == HFDEA_OK) rc = initial_state(tr, x0);
  if (rc == HFDEA_OK) rc = hfdea_tr_observed_setup(tr);
  if (rc == HFDEA_OK) rc = integrator_setup(tr);
  if (rc == HFDEA_OK) rc = stability_reference(tr);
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
  hfdea_dae_set_segment_end(tr->dae, t_stop);
  tr->stop_reached = 0;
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
  if (unstable(tr)) {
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
                tr->dae->dyn.resistive_electrodes
                    ? "With resistive electrodes the fed end takes the source's voltage "
                      "first and the far end lags (history.csv: voltage_far_end_V)"
                : tr->dae->dyn.maxwell_branches
                    ? "A viscoelastic wall pulls in between the relaxed material's static "
                      "pull-in and the instantaneous modulus's, by the rate"
                : tr->dae->dyn.charged_internal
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

/* IDA in normal mode to t_out (IDA interpolates the whole state there):
 * with a root function, whose search intervals IDA's normal mode bounds
 * by t_out.  *tret where it stopped, *stalled when a chunk of steps
 * advanced less than IDA_STALL_ADVANCE; returns IDA's flag. */
static int advance_normal(hfdea_transient *tr, double t_out, double *tret, int *stalled) {
  double t_chunk = tr->t;
  long steps = 0;
  int flag;
  for (;;) {
    flag = IDASolve(tr->ida, t_out, tret, tr->y, tr->yp, IDA_NORMAL);
    if (flag != IDA_TOO_MUCH_WORK) break;
    steps += IDA_STEP_CHUNK;
    *stalled = *tret - t_chunk < IDA_STALL_ADVANCE;
    if (*stalled || steps >= IDA_MAX_STEPS) break;
    t_chunk = *tret;
  }
  return flag;
}

/* The state at t_out from IDA's last step, which ends at tn >= t_out: the
 * observed part interpolated (transient_interp.c), or the whole state
 * where IDA stopped at t_out (its stop time, already in y). */
static int output_at(hfdea_transient *tr, double t_out, double *tret) {
  if (tr->stop_reached && t_out == tr->t_stop && !tr->state_partial &&
      tr->t == tr->t_stop) {
    *tret = t_out;
    return IDA_TSTOP_RETURN;
  }
  if (hfdea_tr_interpolate_observed(tr, t_out) != HFDEA_OK) return IDA_ILL_INPUT;
  *tret = t_out;
  return IDA_SUCCESS;
}

/* IDA in one-step mode to t_out: the same steps as normal mode (IDA's
 * steps do not depend on t_out but for the first step's size, which
 * IDASolve takes from the same t_out), but the rows between steps
 * interpolate only the observed entries (transient_interp.c), and IDA
 * stops at its stop time as in normal mode.  Arguments as advance_normal. */
static int advance_one_step(hfdea_transient *tr, double t_out, double *tret, int *stalled) {
  double t_chunk = tr->t, tn = tr->t;
  long steps = 0;
  *tret = tr->t;
  if (t_out == tr->t) return IDA_SUCCESS; /* as IDA: t_out is its last return */
  for (;;) {
    if (IDAGetCurrentTime(tr->ida, &tn) != IDA_SUCCESS) return IDA_MEM_NULL;
    if (tr->stop_reached && t_out > tn) {
      if (t_out > tr->t_stop) {
        tr->stop_reached = 0; /* past the stop time (no new one set): on */
      } else {
        /* at (or within round-off before) the stop time: IDA returns the stop */
        if ((tr->state_partial || tr->t != tr->t_stop) &&
            hfdea_tr_state_at(tr, tr->t_stop) != HFDEA_OK)
          return IDA_ILL_INPUT;
        *tret = tr->t_stop;
        return IDA_TSTOP_RETURN;
      }
    }
    if (tn >= t_out) return output_at(tr, t_out, tret);
    const int flag = IDASolve(tr->ida, t_out, tret, tr->y, tr->yp, IDA_ONE_STEP);
    /* IDA wrote the whole state at *tret (its step's end, the stop time,
     * or where it failed) */
    tr->state_partial = 0;
    tr->t = *tret;
    if (flag < 0) return flag;
    if (flag == IDA_TSTOP_RETURN) {
      tr->stop_reached = 1;
      tr->t_stop = *tret;
      if (IDAGetCurrentTime(tr->ida, &tn) != IDA_SUCCESS) return IDA_MEM_NULL;
      if (t_out <= tn || t_out == tr->t_stop) return output_at(tr, t_out, tret);
    }
    if (++steps % IDA_STEP_CHUNK == 0) {
      *stalled = *tret - t_chunk < IDA_STALL_ADVANCE;
      if (*stalled || steps >= IDA_MAX_STEPS) return IDA_TOO_MUCH_WORK;
      t_chunk = *tret;
    }
  }
}

int hfdea_transient_advance(hfdea_transient *tr, double t_out, double *t_reached) {
  const double t0 = hfdea_wall_clock();
  double tret = tr->t;
  int stalled = 0;
  tr->event = HFDEA_TR_EVENT_NONE;
  const int flag = tr->ida_normal || tr->dae->prm.breakdown_field > 0.0
                       ? advance_normal(tr, t_out, &tret, &stalled)
                       : advance_one_step(tr, t_out, &tret, &stalled);
  tr->wall_seconds += hfdea_wall_clock() - t0;
  tr->t = tret;
  *t_reached = tret;
  if (flag == IDA_ROOT_RETURN) {
    tr->event = HFDEA_TR_EVENT_BREAKDOWN;
    HFDEA_ERROR(HFDEA_ERR_PHYSICS,
                "dielectric breakdown at t = %.9g s: the true field reached the breakdown field "
                "%.4g V/m. To see past it, raise or remove material.breakdown_field", tret,
                tr->dae->prm.breakdown_field);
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
    /* inverted elements, a singular iteration matrix, Newton or the error
     * test failing: where the wall collapses too (an inertial wall running
     * away past its fold: review F18), so the stability test tells */
    if (flag == IDA_REP_RES_ERR || flag == IDA_LSETUP_FAIL || flag == IDA_CONV_FAIL ||
        flag == IDA_ERR_FAIL)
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
  HFDEA_CALL(hfdea_tr_full_state(tr));
  accumulate_counters(tr);
  tr->stop_reached = 0;
  tr->dae->cond_kept = 0; /* the jump moved the state: a fresh Jacobian */
  hfdea_dae_set_segment_end(tr->dae, INFINITY); /* the jump is taken: the new level from now */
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

int hfdea_transient_observe(hfdea_transient *tr, hfdea_transient_observables *out) {
  return hfdea_dae_observe(tr->dae, tr->t, N_VGetArrayPointer(tr->y), N_VGetArrayPointer(tr->yp),
                           out);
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
  st->residual_seconds = tr->dae->residual_seconds;
  st->jacobian_seconds = tr->dae->jacobian_seconds;
  st->wall_seconds = tr->wall_seconds;
  st->n_state = (long)tr->dae->N;
  st->nnz = (long)tr->dae->cond.pattern.nnz;
  hfdea_klu_linsol_stats(tr->klu, &st->klu);
}

int hfdea_transient_restart(hfdea_transient *tr) {
  HFDEA_CALL(hfdea_tr_full_state(tr));
  accumulate_counters(tr);
  tr->stop_reached = 0;
  if (tr->ida) IDAFree(&tr->ida);
  if (tr->LS) SUNLinSolFree(tr->LS);
  tr->LS = NULL;
  HFDEA_CALL(integrator_setup(tr));
  return HFDEA_OK;
}

const double *hfdea_transient_row_state(const hfdea_transient *tr) {
  return N_VGetArrayPointer(tr->y);
}

int hfdea_transient_get_state(hfdea_transient *tr, double *t, const double **y,
                              const double **yp) {
  HFDEA_CALL(hfdea_tr_full_state(tr));
  *t = tr->t;
  *y = N_VGetArrayPointer(tr->y);
  *yp = N_VGetArrayPointer(tr->yp);
  return HFDEA_OK;
}

int hfdea_transient_set_state(hfdea_transient *tr, double t, const double *y, const double *yp,
                              const hfdea_transient_stats *counters) {
  const hfdea_index N = tr->dae->N;
  for (hfdea_index i = 0; i < N; i++)
    if (!isfinite(y[i]) || !isfinite(yp[i]))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "state value %ld is not finite", (long)i);
  memcpy(N_VGetArrayPointer(tr->y), y, sizeof(double) * (size_t)N);
  memcpy(N_VGetArrayPointer(tr->yp), yp, sizeof(double) * (size_t)N);
  tr->t = t;
  tr->state_partial = 0;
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
  N_Vector vectors[] = {tr->y, tr->yp, tr->atol, tr->id, tr->id_err};
  for (size_t k = 0; k < sizeof vectors / sizeof vectors[0]; k++)
    if (vectors[k]) N_VDestroy(vectors[k]);
  if (tr->ctx) SUNContext_Free(&tr->ctx);
  hfdea_dae_free(&tr->dae);
  free(tr);
  *ptr = NULL;
}

hfdea_index hfdea_transient_size(const hfdea_transient *tr) { return tr->dae->N; }

hfdea_dae *hfdea_transient_dae(hfdea_transient *tr) { return tr->dae; }

int hfdea_transient_energy(hfdea_transient *tr, double *kinetic, double *potential) {
  HFDEA_CALL(hfdea_tr_full_state(tr));
  return hfdea_dae_energy(tr->dae, tr->t, N_VGetArrayPointer(tr->y), kinetic, potential);
}
