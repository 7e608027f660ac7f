/* The DAE linearized: ∂F/∂y, ∂F/∂ẏ and ∂F/∂V_s at an operating point (the
 * small-signal frequency response), the outputs of a state under a held
 * source, and the iteration matrix against central differences of the
 * residual (verification).  All on the full matrix on y (dae_matrix.c
 * builds its pattern on first use), not the condensed one an integrator
 * factors. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "solver/dae_impl.h"

/* Relative step of the Jacobian check's central differences (1), on a
 * state of order 1 in the model's scaled units. */
#define CHECK_FD_STEP 1e-7

int hfdea_dae_check_jacobian(hfdea_dae *dae, double t, double cj, const double *y,
                             const double *yp, double *rel_err) {
  const hfdea_index N = dae->N;
  const hfdea_index *cp, *ri;
  hfdea_index nnz;
  HFDEA_CALL(hfdea_dae_pattern(dae, &cp, &ri, &nnz));
  const size_t n = (size_t)N;
  double *w = malloc(sizeof(double) * (5 * n + (size_t)nnz));
  if (!w) HFDEA_ERROR(HFDEA_ERR_MEMORY, "Jacobian check");
  double *yv = w, *ypv = w + n, *r1 = w + 2 * n, *r2 = w + 3 * n, *dense = w + 4 * n,
         *val = w + 5 * n;
  memcpy(yv, y, sizeof(double) * n);
  memcpy(ypv, yp, sizeof(double) * n);
  int rc = hfdea_dae_iteration_matrix(dae, t, cj, yv, ypv, val);
  double jmax = 0.0, err = 0.0;
  for (hfdea_index k = 0; k < nnz; k++) jmax = fmax(jmax, fabs(val[k]));
  const double h = CHECK_FD_STEP;
  for (hfdea_index j = 0; j < N && rc == 0; j++) {
    for (hfdea_index i = 0; i < N; i++) dense[i] = 0.0;
    for (hfdea_index k = cp[j]; k < cp[j + 1]; k++) dense[ri[k]] = val[k];
    yv[j] = y[j] + h;
    rc |= hfdea_dae_residual(dae, t, yv, ypv, r1);
    yv[j] = y[j] - h;
    rc |= hfdea_dae_residual(dae, t, yv, ypv, r2);
    yv[j] = y[j];
    for (hfdea_index i = 0; i < N; i++) dense[i] -= (r1[i] - r2[i]) / (2 * h);
    ypv[j] = yp[j] + h;
    rc |= hfdea_dae_residual(dae, t, yv, ypv, r1);
    ypv[j] = yp[j] - h;
    rc |= hfdea_dae_residual(dae, t, yv, ypv, r2);
    ypv[j] = yp[j];
    for (hfdea_index i = 0; i < N; i++) {
      dense[i] -= cj * (r1[i] - r2[i]) / (2 * h);
      err = fmax(err, fabs(dense[i]));
    }
  }
  *rel_err = err / jmax;
  free(w);
  if (rc) HFDEA_ERROR(HFDEA_ERR_PHYSICS, "residual failed during the Jacobian check");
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

static void hold_source(hfdea_dae *dae, held_source *h, double V) {
  h->source = dae->prm.source;
  h->ctx = dae->prm.source_ctx;
  h->V = V;
  dae->prm.source = held_voltage;
  dae->prm.source_ctx = &h->V;
}

static void release_source(hfdea_dae *dae, const held_source *h) {
  dae->prm.source = h->source;
  dae->prm.source_ctx = h->ctx;
}

/* Relative step of the V_s difference quotient (F is affine in V_s: only
 * round-off matters), against the model's voltage scale. */
#define SOURCE_FD_STEP 1e-3

int hfdea_dae_linearize(hfdea_dae *dae, double V, const double *y, const double *yp, double *J0,
                        double *J1, double *dF_dV) {
  HFDEA_CALL(hfdea_dae_full_pattern(dae));
  const hfdea_index nnz = dae->full.pattern.nnz;
  if ((J0 || J1) && !dae->full_val && !(dae->full_val = malloc(sizeof(double) * (size_t)nnz)))
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "linearization (%ld entries)", (long)nnz);
  held_source h;
  hold_source(dae, &h, V);
  int rc = HFDEA_OK;
  /* the time does not enter: the source is held */
  const double t = 0.0;
  if (J0 || J1) {
    /* the iteration matrix is affine in cj: J0 at cj = 0, J1 from cj = 1 */
    const double *val = dae->full_val;
    if (hfdea_dae_iteration_matrix(dae, t, 0.0, y, yp, dae->full_val) != 0)
      rc = HFDEA_RECORD(HFDEA_ERR_PHYSICS, "the linearization state has an inverted element");
    if (rc == HFDEA_OK) {
      if (J0) memcpy(J0, val, sizeof(double) * (size_t)nnz);
      if (J1) memcpy(J1, val, sizeof(double) * (size_t)nnz);
    }
    if (rc == HFDEA_OK && J1 && hfdea_dae_iteration_matrix(dae, t, 1.0, y, yp, dae->full_val) != 0)
      rc = HFDEA_RECORD(HFDEA_ERR_PHYSICS, "the linearization state has an inverted element");
    if (rc == HFDEA_OK && J1)
      for (hfdea_index k = 0; k < nnz; k++) J1[k] = val[k] - J1[k];
  }
  if (rc == HFDEA_OK && dF_dV) {
    const double dV = SOURCE_FD_STEP * dae->model->voltage_scale;
    double *Fm = dae->x_work;
    h.V = V + dV;
    if (hfdea_dae_residual(dae, t, y, yp, dF_dV) != 0) rc = HFDEA_ERR_PHYSICS;
    h.V = V - dV;
    if (rc == HFDEA_OK && hfdea_dae_residual(dae, t, y, yp, Fm) != 0) rc = HFDEA_ERR_PHYSICS;
    if (rc == HFDEA_OK)
      for (hfdea_index i = 0; i < dae->N; i++) dF_dV[i] = (dF_dV[i] - Fm[i]) / (2.0 * dV);
    if (rc != HFDEA_OK)
      rc = HFDEA_RECORD(HFDEA_ERR_PHYSICS, "the residual failed near the linearization state");
  }
  release_source(dae, &h);
  return rc;
}

int hfdea_dae_observe_state(hfdea_dae *dae, double V, const double *y, hfdea_observables *out) {
  held_source h;
  hold_source(dae, &h, V);
  const hfdea_control c = hfdea_dae_control_at(dae, 0.0, y);
  release_source(dae, &h);
  HFDEA_CALL(dae->model->ops->set_control(dae->model, &c));
  HFDEA_CALL(dae->model->ops->observe(dae->model, y, out));
  double qi;
  HFDEA_CALL(hfdea_dae_internal_charge(dae, y, &qi));
  out->charge += qi; /* the Debye terms' polarization */
  return HFDEA_OK;
}

