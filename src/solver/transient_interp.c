/* The state at an output time between IDA's steps, on the part of it that
 * the observables read.
 *
 * Why: a transient writes a history row every few milliseconds, ten times
 * as often as IDA steps on the main job, and IDA's own output in normal
 * mode (IDAGetSolution at every row) interpolates the whole state y and ẏ
 * -- three quarters of whose entries there are the Maxwell branches'
 * internal variables, which no observable reads (hfdea_dae_observe reads
 * the static part x, ẋ, the charge q and, with Debye terms, the internal
 * variables that carry charge).  So the integrator steps in IDA's one-step
 * mode (transient.c) and a row interpolates only the observed entries, with
 * IDA's own interpolant: the same formula and the same arithmetic, entry by
 * entry, as IDAGetSolution of SUNDIALS 6.4 (ida.c) through the serial
 * vector's linear combinations (nvector_serial.c), so the observed values
 * are the same to the last bit as those IDA would return, and the outputs
 * do not change (tests/solver/test_transient_interp.c compares the two
 * bit for bit).  The rest of the state is interpolated only when someone
 * asks for the whole of it (a checkpoint, the energy, a restart):
 * hfdea_tr_full_state.
 *
 * IDA's interpolant lives in its private memory (the divided differences
 * phi, the step history psi, the order kused); Debian's libsundials-dev
 * installs ida_impl.h, which declares it, and the library it describes is
 * the one this file links against. */
#include <ida/ida.h>
#include <ida/ida_impl.h>
#include <sundials/sundials_config.h>
#include <math.h>

#include "hfdea/status.h"
#include "solver/transient_impl.h"

/* IDA's private memory is laid out as in the release this was written
 * against; another release must be checked (test_transient_interp compares
 * bit for bit) before this file is built against it. */
#if SUNDIALS_VERSION_MAJOR != 6 || SUNDIALS_VERSION_MINOR != 4
#error "transient_interp.c reads IDA's private interpolant as in SUNDIALS 6.4: check it against this release"
#endif

/* IDA's interpolation of the whole state (ida.c): exported by
 * libsundials_ida 6.4 and what IDASolve itself calls, but declared in no
 * installed header. */
int IDAGetSolution(void *ida_mem, sunrealtype t, N_Vector yret, N_Vector ypret);

/* IDAGetSolution's legality fuzz: t may lie this many unit roundoffs of
 * (|tn| + |h|) before the last step's start (ida.c: HUNDRED * uround). */
#define IDA_INTERP_FUZZ 100.0

int hfdea_tr_observed_setup(hfdea_transient *tr) {
  const hfdea_dae *dae = tr->dae;
  int k = 0;
  tr->obs_lo[k] = 0;
  tr->obs_hi[k++] = dae->n;
  const hfdea_index a0 = dae->n + dae->nv;
  const hfdea_model_ops *ops = dae->model->ops;
  if (dae->dyn.charged_internal && dae->na > 0) {
    tr->obs_lo[k] = a0;
    tr->obs_hi[k++] = a0 + dae->na;
  } else if (dae->dyn.maxwell_branches && dae->na > 0 && ops->reaction_internal) {
    /* the branches' variables the reactions read (hfdea_dae_observe) */
    hfdea_index lo[HFDEA_REACTION_RANGES], hi[HFDEA_REACTION_RANGES];
    const int n = ops->reaction_internal(dae->model, lo, hi);
    for (int i = 0; i < n; i++) {
      tr->obs_lo[k] = a0 + lo[i];
      tr->obs_hi[k++] = a0 + hi[i];
    }
  } else if (dae->dyn.maxwell_branches && dae->na > 0) {
    tr->obs_lo[k] = a0;
    tr->obs_hi[k++] = a0 + dae->na;
  }
  if (dae->nq) {
    tr->obs_lo[k] = dae->q_index;
    tr->obs_hi[k++] = dae->q_index + 1;
  }
  tr->n_obs_ranges = k;
  return HFDEA_OK;
}

/* z = Σ c_i X_i over entries [lo, hi), as N_VLinearCombination_Serial (the
 * fused operation, which y has) computes it: one vector is N_VScale, two are
 * N_VLinearSum with its special cases (the only ones whose rounding differs
 * from the plain sum are a·(x ± y) for a = ±b), more are c_0 X_0 + c_1 X_1
 * + ... in that order. */
static void combine_fused(int nvec, const double *c, double *const *X, double *z, hfdea_index lo,
                          hfdea_index hi) {
  if (nvec == 2 && c[0] != 1.0 && c[1] != 1.0 && c[0] != -1.0 && c[1] != -1.0) {
    const double a = c[0], b = c[1];
    const double *x = X[0], *y = X[1];
    if (a == b) {
      for (hfdea_index j = lo; j < hi; j++) z[j] = a * (x[j] + y[j]);
      return;
    }
    if (a == -b) {
      for (hfdea_index j = lo; j < hi; j++) z[j] = a * (x[j] - y[j]);
      return;
    }
  }
  const double *x0 = X[0];
  for (hfdea_index j = lo; j < hi; j++) z[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; i++) {
    const double *xi = X[i];
    for (hfdea_index j = lo; j < hi; j++) z[j] += c[i] * xi[j];
  }
}

/* ... and as the generic N_VLinearCombination does for a vector without the
 * fused operation (ẏ: N_VScale, then N_VLinearSum(c_i, X_i, 1, z, z), an
 * axpy, for each further term): c_0 X_0 + c_1 X_1 + ... in that order. */
static void combine_plain(int nvec, const double *c, double *const *X, double *z, hfdea_index lo,
                          hfdea_index hi) {
  const double *x0 = X[0];
  for (hfdea_index j = lo; j < hi; j++) z[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; i++) {
    const double *xi = X[i];
    for (hfdea_index j = lo; j < hi; j++) z[j] += c[i] * xi[j];
  }
}

int hfdea_tr_interpolate_observed(hfdea_transient *tr, double t) {
  IDAMem ida = tr->ida;
  const double tfuzz = (ida->ida_hh < 0.0 ? -1.0 : 1.0) * IDA_INTERP_FUZZ * ida->ida_uround *
                       (fabs(ida->ida_tn) + fabs(ida->ida_hh));
  const double tp = ida->ida_tn - ida->ida_hused - tfuzz;
  if ((t - tp) * ida->ida_hh < 0.0 || (t - ida->ida_tn) * ida->ida_hh > 0.0)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "output time %.17g s is outside IDA's last step [%.17g, %.17g]",
                t, ida->ida_tn - ida->ida_hused, ida->ida_tn);
  /* IDAGetSolution's coefficients (ida.c), in its order of operations */
  const int kord = ida->ida_kused == 0 ? 1 : ida->ida_kused;
  double cvals[MXORDP1], dvals[MXORDP1];
  const double delt = t - ida->ida_tn;
  double c = 1.0, d = 0.0, gam = delt / ida->ida_psi[0];
  cvals[0] = c;
  for (int j = 1; j <= kord; j++) {
    d = d * gam + c / ida->ida_psi[j - 1];
    c = c * gam;
    gam = (delt + ida->ida_psi[j - 1]) / ida->ida_psi[j];
    cvals[j] = c;
    dvals[j - 1] = d;
  }
  double *phi[MXORDP1];
  for (int j = 0; j <= kord; j++) phi[j] = N_VGetArrayPointer(ida->ida_phi[j]);
  double *y = N_VGetArrayPointer(tr->y), *yp = N_VGetArrayPointer(tr->yp);
  for (int r = 0; r < tr->n_obs_ranges; r++) {
    combine_fused(kord + 1, cvals, phi, y, tr->obs_lo[r], tr->obs_hi[r]);
    combine_plain(kord, dvals, phi + 1, yp, tr->obs_lo[r], tr->obs_hi[r]);
  }
  tr->t = t;
  tr->state_partial = 1;
  return HFDEA_OK;
}

int hfdea_tr_state_at(hfdea_transient *tr, double t) {
  if (IDAGetSolution(tr->ida, t, tr->y, tr->yp) != IDA_SUCCESS)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "IDAGetSolution at t = %.17g s", t);
  tr->t = t;
  tr->state_partial = 0;
  return HFDEA_OK;
}

int hfdea_tr_full_state(hfdea_transient *tr) {
  return tr->state_partial ? hfdea_tr_state_at(tr, tr->t) : HFDEA_OK;
}
