/* The transient DAE linearized: the full iteration matrix against central
 * differences of the residual and the condensed solver against the full
 * matrix (verification), and ∂F/∂y, ∂F/∂ẏ, ∂F/∂V_s at
 * an operating point for the small-signal frequency response.  Both use the
 * full matrix on y (transient_dae.c builds its pattern on first use), not
 * the condensed one the integrator factors. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "hfdea/status.h"
#include "solver/transient_impl.h"

int hfdea_transient_check_jacobian(hfdea_transient *tr, double t, double cj, const double *y,
                                   const double *yp, double *rel_err) {
  const hfdea_index N = tr->N;
  HFDEA_CALL(hfdea_tr_full_pattern(tr));
  N_Vector Y = N_VClone(tr->y), YP = N_VClone(tr->y), R1 = N_VClone(tr->y),
           R2 = N_VClone(tr->y);
  SUNMatrix J = SUNSparseMatrix(N, N, tr->full.pattern.nnz, CSC_MAT, tr->ctx);
  double *dense = calloc((size_t)N, sizeof(double));
  if (!Y || !YP || !R1 || !R2 || !J || !dense) {
    free(dense);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "Jacobian check");
  }
  double *yv = N_VGetArrayPointer(Y), *ypv = N_VGetArrayPointer(YP);
  memcpy(yv, y, sizeof(double) * (size_t)N);
  memcpy(ypv, yp, sizeof(double) * (size_t)N);
  int rc = hfdea_tr_full_jacobian(t, cj, Y, YP, R1, J, tr, NULL, NULL, NULL);
  const hfdea_index *cp = SUNSparseMatrix_IndexPointers(J), *ri = SUNSparseMatrix_IndexValues(J);
  const double *val = SUNSparseMatrix_Data(J);
  double jmax = 0.0, err = 0.0;
  for (hfdea_index k = 0; k < tr->full.pattern.nnz; k++) jmax = fmax(jmax, fabs(val[k]));
  const double h = 1e-7;
  for (hfdea_index j = 0; j < N && rc == 0; j++) {
    for (hfdea_index i = 0; i < N; i++) dense[i] = 0.0;
    for (hfdea_index k = cp[j]; k < cp[j + 1]; k++) dense[ri[k]] = val[k];
    double *r1 = N_VGetArrayPointer(R1), *r2 = N_VGetArrayPointer(R2);
    yv[j] = y[j] + h;
    rc |= hfdea_tr_residual(t, Y, YP, R1, tr);
    yv[j] = y[j] - h;
    rc |= hfdea_tr_residual(t, Y, YP, R2, tr);
    yv[j] = y[j];
    for (hfdea_index i = 0; i < N; i++) dense[i] -= (r1[i] - r2[i]) / (2 * h);
    ypv[j] = yp[j] + h;
    rc |= hfdea_tr_residual(t, Y, YP, R1, tr);
    ypv[j] = yp[j] - h;
    rc |= hfdea_tr_residual(t, Y, YP, R2, tr);
    ypv[j] = yp[j];
    for (hfdea_index i = 0; i < N; i++) {
      dense[i] -= cj * (r1[i] - r2[i]) / (2 * h);
      err = fmax(err, fabs(dense[i]));
    }
  }
  *rel_err = err / jmax;
  free(dense);
  SUNMatDestroy(J);
  N_VDestroy(Y);
  N_VDestroy(YP);
  N_VDestroy(R1);
  N_VDestroy(R2);
  if (rc) HFDEA_ERROR(HFDEA_ERR_PHYSICS, "residual failed during the Jacobian check");
  return HFDEA_OK;
}

/* max |G x - b| of the CSC matrix G (values val) for the check below. */
static double residual_max(const hfdea_csc_pattern *P, const double *val, const double *x,
                           const double *b, double *r) {
  for (hfdea_index i = 0; i < P->n; i++) r[i] = -b[i];
  for (hfdea_index j = 0; j < P->n; j++)
    for (hfdea_index k = P->colptr[j]; k < P->colptr[j + 1]; k++) r[P->rowval[k]] += val[k] * x[j];
  double m = 0.0;
  for (hfdea_index i = 0; i < P->n; i++) m = fmax(m, fabs(r[i]));
  return m;
}

int hfdea_transient_check_condensed(hfdea_transient *tr, double t, double cj, const double *y,
                                    const double *yp, double *rel_res) {
  const hfdea_index N = tr->N;
  HFDEA_CALL(hfdea_tr_full_pattern(tr));
  N_Vector Y = N_VClone(tr->y), YP = N_VClone(tr->y), B = N_VClone(tr->y), X = N_VClone(tr->y);
  SUNMatrix G = SUNSparseMatrix(N, N, tr->full.pattern.nnz, CSC_MAT, tr->ctx);
  double *r = malloc(sizeof(double) * (size_t)N);
  int rc = Y && YP && B && X && G && r ? HFDEA_OK : HFDEA_ERR_MEMORY;
  if (rc == HFDEA_OK) {
    memcpy(N_VGetArrayPointer(Y), y, sizeof(double) * (size_t)N);
    memcpy(N_VGetArrayPointer(YP), yp, sizeof(double) * (size_t)N);
    double *b = N_VGetArrayPointer(B);
    unsigned seed = 12345u; /* a fixed right-hand side of order 1 */
    for (hfdea_index i = 0; i < N; i++) {
      seed = seed * 1103515245u + 12345u;
      b[i] = (double)(seed >> 8) / (double)(1u << 24) - 0.5;
    }
    if (hfdea_tr_full_jacobian(t, cj, Y, YP, B, G, tr, NULL, NULL, NULL) != 0 ||
        hfdea_tr_condensed_jacobian(t, cj, Y, YP, B, tr->J, tr, NULL, NULL, NULL) != 0 ||
        SUNLinSolSetup(tr->LS, tr->J) != SUNLS_SUCCESS ||
        SUNLinSolSolve(tr->LS, tr->J, X, B, 0.0) != SUNLS_SUCCESS)
      rc = HFDEA_ERR_SOLVER;
  }
  if (rc == HFDEA_OK) {
    const double *val = SUNSparseMatrix_Data(G), *b = N_VGetArrayPointer(B);
    double bmax = 0.0;
    for (hfdea_index i = 0; i < N; i++) bmax = fmax(bmax, fabs(b[i]));
    *rel_res = residual_max(&tr->full.pattern, val, N_VGetArrayPointer(X), b, r) / bmax;
  }
  free(r);
  if (G) SUNMatDestroy(G);
  if (Y) N_VDestroy(Y);
  if (YP) N_VDestroy(YP);
  if (B) N_VDestroy(B);
  if (X) N_VDestroy(X);
  if (rc == HFDEA_ERR_MEMORY) HFDEA_ERROR(rc, "condensed-solver check");
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "condensed-solver check: a matrix or the solve failed");
  return HFDEA_OK;
}

/* A source that holds V_s at one value (the linearization's operating point). */
static double held_voltage(void *ctx, double t) {
  (void)t;
  return *(const double *)ctx;
}

/* The protocol's source, saved while V_s is held at one value. */
typedef struct held_source {
  double (*source)(void *ctx, double t);
  void *ctx;
  double V;
} held_source;

static void hold_source(hfdea_transient *tr, held_source *h, double V) {
  h->source = tr->prm.source;
  h->ctx = tr->prm.source_ctx;
  h->V = V;
  tr->prm.source = held_voltage;
  tr->prm.source_ctx = &h->V;
}

static void release_source(hfdea_transient *tr, const held_source *h) {
  tr->prm.source = h->source;
  tr->prm.source_ctx = h->ctx;
}

/* The linearization's workspace, made on first use and kept (a frequency
 * sweep linearizes once per frequency): y, ẏ wrap the caller's arrays. */
static int linearization_workspace(hfdea_transient *tr, const double *y, const double *yp) {
  HFDEA_CALL(hfdea_tr_full_pattern(tr));
  if (!tr->lin_y) tr->lin_y = N_VNewEmpty_Serial(tr->N, tr->ctx);
  if (!tr->lin_yp) tr->lin_yp = N_VNewEmpty_Serial(tr->N, tr->ctx);
  if (!tr->lin_r) tr->lin_r = N_VNew_Serial(tr->N, tr->ctx);
  if (!tr->lin_J) tr->lin_J = SUNSparseMatrix(tr->N, tr->N, tr->full.pattern.nnz, CSC_MAT, tr->ctx);
  if (!tr->lin_y || !tr->lin_yp || !tr->lin_r || !tr->lin_J)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "linearization workspace");
  N_VSetArrayPointer((double *)y, tr->lin_y);
  N_VSetArrayPointer((double *)yp, tr->lin_yp);
  return HFDEA_OK;
}

/* Relative step of the V_s difference quotient (F is affine in V_s: only
 * round-off matters), against the model's voltage scale. */
#define SOURCE_FD_STEP 1e-3

int hfdea_transient_linearize(hfdea_transient *tr, double V, const double *y, const double *yp,
                              const hfdea_index **colptr, const hfdea_index **rowval,
                              hfdea_index *nnz, double *J0, double *J1, double *dF_dV) {
  HFDEA_CALL(hfdea_tr_full_pattern(tr));
  const hfdea_csc_pattern *P = &tr->full.pattern;
  *colptr = P->colptr;
  *rowval = P->rowval;
  *nnz = P->nnz;
  if (!J0 && !J1 && !dF_dV) return HFDEA_OK;
  HFDEA_CALL(linearization_workspace(tr, y, yp));
  N_Vector Y = tr->lin_y, YP = tr->lin_yp, R = tr->lin_r;
  SUNMatrix J = tr->lin_J;
  held_source h;
  hold_source(tr, &h, V);
  int rc = HFDEA_OK;
  if (J0 || J1) {
    /* the iteration matrix is affine in cj: J0 at cj = 0, J1 from cj = 1 */
    const double *val = SUNSparseMatrix_Data(J);
    if (rc == HFDEA_OK && hfdea_tr_full_jacobian(tr->t, 0.0, Y, YP, R, J, tr, NULL, NULL, NULL) != 0)
      rc = HFDEA_RECORD(HFDEA_ERR_PHYSICS, "the linearization state has an inverted element");
    if (rc == HFDEA_OK) {
      if (J0) memcpy(J0, val, sizeof(double) * (size_t)P->nnz);
      if (J1) memcpy(J1, val, sizeof(double) * (size_t)P->nnz);
    }
    if (rc == HFDEA_OK && J1 && hfdea_tr_full_jacobian(tr->t, 1.0, Y, YP, R, J, tr, NULL, NULL, NULL) != 0)
      rc = HFDEA_RECORD(HFDEA_ERR_PHYSICS, "the linearization state has an inverted element");
    if (rc == HFDEA_OK && J1)
      for (hfdea_index k = 0; k < P->nnz; k++) J1[k] = val[k] - J1[k];
  }
  if (rc == HFDEA_OK && dF_dV) {
    const double dV = SOURCE_FD_STEP * tr->model->voltage_scale;
    double *Fm = N_VGetArrayPointer(R);
    h.V = V + dV;
    if (hfdea_tr_residual(tr->t, Y, YP, R, tr) != 0) rc = HFDEA_ERR_PHYSICS;
    if (rc == HFDEA_OK) memcpy(dF_dV, Fm, sizeof(double) * (size_t)tr->N);
    h.V = V - dV;
    if (rc == HFDEA_OK && hfdea_tr_residual(tr->t, Y, YP, R, tr) != 0) rc = HFDEA_ERR_PHYSICS;
    if (rc == HFDEA_OK)
      for (hfdea_index i = 0; i < tr->N; i++) dF_dV[i] = (dF_dV[i] - Fm[i]) / (2.0 * dV);
    if (rc != HFDEA_OK)
      rc = HFDEA_RECORD(HFDEA_ERR_PHYSICS, "the residual failed near the linearization state");
  }
  release_source(tr, &h);
  return rc;
}

int hfdea_transient_observe_state(hfdea_transient *tr, double V, const double *y,
                                  hfdea_observables *out) {
  held_source h;
  hold_source(tr, &h, V);
  const hfdea_control c = hfdea_tr_control_at(tr, tr->t, y);
  release_source(tr, &h);
  HFDEA_CALL(tr->model->ops->set_control(tr->model, &c));
  HFDEA_CALL(tr->model->ops->observe(tr->model, y, out));
  double qi;
  HFDEA_CALL(hfdea_tr_internal_charge(tr, y, &qi));
  out->charge += qi; /* the Debye terms' polarization */
  return HFDEA_OK;
}

