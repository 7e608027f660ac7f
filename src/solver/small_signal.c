/* The small-signal phasor solves of a DAE (small_signal.h says what they
 * solve and why here).  One operating point per solver: J0, J1 and ∂F/∂V
 * there, and the outputs o(y0), are computed once at creation; a frequency
 * is two complex factorizations at most (ω, and 2ω for harmonic 2) on the
 * one symbolic analysis, and the directional differences of F's Jacobian
 * and of the outputs the expansion needs. */
#include "solver/small_signal.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"

/* Relative state step of the first-difference output derivatives (1). */
#define OUTPUT_FD_STEP 1e-6
/* Relative state step of the Jacobian's forward differences (1): truncation
 * ~ step, round-off ~ 1e-16 |J| / step, and |J| carries the bulk modulus
 * (~1e3 μ0) — measured on fiber I, 2 x 4 mesh: 1e-5 agrees with the
 * time-domain harmonic 2 to 1e-3, 1e-6 is off by 6 %, 1e-7 by 100 %. */
#define JACOBIAN_FD_STEP 1e-5
/* State step of the outputs' second differences, in the model's scaled
 * units: truncation ~ step², round-off ~ 1e-16 / step² (1). */
#define SECOND_FD_STEP 1e-3
/* Real work vectors of the small-signal solve (directions and quadratics). */
enum { WORK_VECTORS = 9 };

struct hfdea_small_signal {
  hfdea_dae *dae;               /* borrowed                                    */
  hfdea_ss_outputs outputs;     /* the caller's o(y) and its context            */
  void *ctx;
  int n_out;
  double a;                     /* V, the sine's amplitude                      */
  double V0;                    /* V, the bias the source is held at            */
  hfdea_index N;
  double *y0, *yp0, *dFdV, *Fw, *yw, *ypw;
  double *work;                 /* WORK_VECTORS x N                            */
  const hfdea_index *colptr, *rowval; /* the DAE Jacobian's pattern (borrowed) */
  double *J0, *J1;              /* ∂F/∂y, ∂F/∂ẏ at the operating point         */
  double *J0w, *J1w;            /* the same at a perturbed state               */
  double complex *rhs, *Y1;
  hfdea_harmonic *hs;
  double out0[HFDEA_SS_MAX_OUTPUTS]; /* o(y0)                                  */
};

static double max_abs(const double *v, hfdea_index n) {
  double m = 0.0;
  for (hfdea_index i = 0; i < n; i++) m = fmax(m, fabs(v[i]));
  return m;
}

/* A central difference of the outputs along a real direction u: the first
 * (Do·u) or the second (D²o[u, u]) derivative.  The step is relative to the
 * state for the first, absolute in scaled units for the second. */
static int output_difference(hfdea_small_signal *ss, const double *u, int second, double *d) {
  const double un = max_abs(u, ss->N);
  if (un == 0.0) {
    for (int k = 0; k < ss->n_out; k++) d[k] = 0.0;
    return HFDEA_OK;
  }
  const double h = second ? SECOND_FD_STEP / un
                          : OUTPUT_FD_STEP * fmax(1.0, max_abs(ss->y0, ss->N)) / un;
  double op[HFDEA_SS_MAX_OUTPUTS], om[HFDEA_SS_MAX_OUTPUTS];
  for (hfdea_index i = 0; i < ss->N; i++) ss->yw[i] = ss->y0[i] + h * u[i];
  HFDEA_CALL(ss->outputs(ss->ctx, ss->yw, op));
  for (hfdea_index i = 0; i < ss->N; i++) ss->yw[i] = ss->y0[i] - h * u[i];
  HFDEA_CALL(ss->outputs(ss->ctx, ss->yw, om));
  for (int k = 0; k < ss->n_out; k++)
    d[k] = second ? (op[k] - 2.0 * ss->out0[k] + om[k]) / (h * h) : (op[k] - om[k]) / (2.0 * h);
  return HFDEA_OK;
}

static int output_derivative(hfdea_small_signal *ss, const double *u, double *d) {
  return output_difference(ss, u, 0, d);
}

static int output_quadratic(hfdea_small_signal *ss, const double *u, double *q) {
  return output_difference(ss, u, 1, q);
}

/* y ← J(y0 + h u) w = J0 w_y + J1 w_yp on the linearization pattern. */
static void jacobian_times(const hfdea_small_signal *ss, const double *J0, const double *J1,
                           const double *wy, const double *wyp, double *out) {
  memset(out, 0, sizeof(double) * (size_t)ss->N);
  for (hfdea_index j = 0; j < ss->N; j++)
    for (hfdea_index k = ss->colptr[j]; k < ss->colptr[j + 1]; k++)
      out[ss->rowval[k]] += J0[k] * wy[j] + J1[k] * wyp[j];
}

/* D²F[u, w_k] for n_w directions w_k, by a forward difference of the exact
 * DAE Jacobian along u = (u_y, u_yp) from the operating point: round-off
 * ~ ε/h and truncation ~ h, against the ε/h² round-off
 * of a second difference of the residual, which the residual's large
 * cancelling terms (weight against tension) make unusable.  V_s enters F
 * affinely with a constant coefficient, so it has no second derivatives. */
static int residual_bilinear(hfdea_small_signal *ss, const double *uy, const double *uyp, int n_w,
                             const double *const *wy, const double *const *wyp, double **out) {
  /* the step is set by the state part: J is affine in ẏ (rate terms), so
   * the ẏ part of the step only has to ride along */
  const double un = max_abs(uy, ss->N);
  if (un == 0.0) {
    for (int k = 0; k < n_w; k++) memset(out[k], 0, sizeof(double) * (size_t)ss->N);
    return HFDEA_OK;
  }
  const double h = JACOBIAN_FD_STEP * fmax(1.0, max_abs(ss->y0, ss->N)) / un;
  for (hfdea_index i = 0; i < ss->N; i++) {
    ss->yw[i] = ss->y0[i] + h * uy[i];
    ss->ypw[i] = ss->yp0[i] + h * uyp[i];
  }
  HFDEA_CALL(hfdea_dae_linearize(ss->dae, ss->V0, ss->yw, ss->ypw, ss->J0w, ss->J1w, NULL));
  for (int k = 0; k < n_w; k++) {
    jacobian_times(ss, ss->J0w, ss->J1w, wy[k], wyp[k], out[k]);
    jacobian_times(ss, ss->J0, ss->J1, wy[k], wyp[k], ss->Fw);
    for (hfdea_index i = 0; i < ss->N; i++) out[k][i] = (out[k][i] - ss->Fw[i]) / h;
  }
  return HFDEA_OK;
}

/* Q[Z, Z] of a real symmetric bilinear form Q for complex Z, from Q(Re Z),
 * Q(Im Z) and Q(Re Z + Im Z) on the diagonal. */
static double complex complex_square(double qr, double qi, double qs) {
  return (qr - qi) + I * (qs - qr - qi);
}

/* The operating point's vectors and the linearization there. */
static int linearize(hfdea_small_signal *ss, const double *x0) {
  const size_t N = (size_t)ss->N;
  double **reals[] = {&ss->y0, &ss->yp0, &ss->dFdV, &ss->Fw, &ss->yw, &ss->ypw};
  for (size_t k = 0; k < sizeof reals / sizeof reals[0]; k++)
    if (!(*reals[k] = calloc(N, sizeof(double)))) HFDEA_ERROR(HFDEA_ERR_MEMORY, "small-signal");
  if (!(ss->work = malloc(sizeof(double) * WORK_VECTORS * N)))
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "small-signal work (%d x %ld)", WORK_VECTORS, (long)N);
  ss->rhs = calloc(N, sizeof(double complex));
  ss->Y1 = calloc(N, sizeof(double complex));
  if (!ss->rhs || !ss->Y1) HFDEA_ERROR(HFDEA_ERR_MEMORY, "small-signal");
  /* the transient's own initial state: velocities 0, branches relaxed */
  HFDEA_CALL(hfdea_dae_initial_state(ss->dae, x0, ss->y0, ss->yp0));
  hfdea_index nnz;
  HFDEA_CALL(hfdea_dae_pattern(ss->dae, &ss->colptr, &ss->rowval, &nnz));
  double **vals[] = {&ss->J0, &ss->J1, &ss->J0w, &ss->J1w};
  for (size_t k = 0; k < sizeof vals / sizeof vals[0]; k++)
    if (!(*vals[k] = malloc(sizeof(double) * (size_t)nnz)))
      HFDEA_ERROR(HFDEA_ERR_MEMORY, "linearization (%ld entries)", (long)nnz);
  HFDEA_CALL(hfdea_dae_linearize(ss->dae, ss->V0, ss->y0, ss->yp0, ss->J0, ss->J1, ss->dFdV));
  HFDEA_CALL(hfdea_harmonic_create(ss->N, ss->colptr, ss->rowval, ss->J0, ss->J1, &ss->hs));
  HFDEA_CALL(ss->outputs(ss->ctx, ss->y0, ss->out0));
  return HFDEA_OK;
}

int hfdea_small_signal_create(hfdea_dae *dae, const double *x0, double V0, double a, int n_out,
                              hfdea_ss_outputs outputs, void *ctx, hfdea_small_signal **out) {
  *out = NULL;
  if (n_out < 1 || n_out > HFDEA_SS_MAX_OUTPUTS)
    HFDEA_ERROR(HFDEA_ERR_INTERNAL, "small-signal: %d outputs (1 to %d)", n_out,
                HFDEA_SS_MAX_OUTPUTS);
  hfdea_small_signal *ss = calloc(1, sizeof *ss);
  if (!ss) HFDEA_ERROR(HFDEA_ERR_MEMORY, "small-signal");
  *ss = (hfdea_small_signal){.dae = dae, .outputs = outputs, .ctx = ctx, .n_out = n_out,
                             .a = a, .V0 = V0, .N = hfdea_dae_size(dae)};
  const int rc = linearize(ss, x0);
  if (rc != HFDEA_OK) {
    hfdea_small_signal_free(&ss);
    return rc;
  }
  *out = ss;
  return HFDEA_OK;
}

int hfdea_small_signal_at(hfdea_small_signal *ss, double omega, double complex *o1,
                          double complex *o2) {
  const hfdea_index N = ss->N;
  double *ur = ss->work, *ui = ur + N, *us = ui + N, *pr = us + N, *pi_ = pr + N,
         *qr = pi_ + N, *qi = qr + N, *qs = qi + N, *v = qs + N;
  HFDEA_CALL(hfdea_harmonic_factor(ss->hs, omega));
  for (hfdea_index i = 0; i < N; i++) ss->Y1[i] = -ss->a * ss->dFdV[i];
  HFDEA_CALL(hfdea_harmonic_solve(ss->hs, ss->Y1));
  for (hfdea_index i = 0; i < N; i++) {
    ur[i] = creal(ss->Y1[i]);
    ui[i] = cimag(ss->Y1[i]);
    us[i] = ur[i] + ui[i];
  }
  /* O1 = Do·Y1, the real and imaginary parts separately */
  double dr[HFDEA_SS_MAX_OUTPUTS], di[HFDEA_SS_MAX_OUTPUTS];
  HFDEA_CALL(output_derivative(ss, ur, dr));
  HFDEA_CALL(output_derivative(ss, ui, di));
  for (int k = 0; k < ss->n_out; k++) o1[k] = dr[k] + I * di[k];
  if (o2) {
    /* forcing (i/4) D²F[Z, Z], Z = (Y1, iω Y1): real part
     * Zr = (Re Y1, -ω Im Y1), imaginary part Zi = (Im Y1, ω Re Y1) */
    for (hfdea_index i = 0; i < N; i++) {
      pr[i] = -omega * ui[i];
      pi_[i] = omega * ur[i];
    }
    /* B[Zr, Zr], B[Zr, Zi] along Zr, and B[Zi, Zi] along Zi */
    const double *wy[2] = {ur, ui}, *wyp[2] = {pr, pi_};
    double *along_r[2] = {qr, qs}, *along_i[1] = {qi};
    HFDEA_CALL(residual_bilinear(ss, ur, pr, 2, wy, wyp, along_r));
    HFDEA_CALL(residual_bilinear(ss, ui, pi_, 1, wy + 1, wyp + 1, along_i));
    for (hfdea_index i = 0; i < N; i++)
      ss->rhs[i] = 0.25 * I * ((qr[i] - qi[i]) + 2.0 * I * qs[i]);
    HFDEA_CALL(hfdea_harmonic_factor(ss->hs, 2.0 * omega));
    HFDEA_CALL(hfdea_harmonic_solve(ss->hs, ss->rhs));
    /* O2 = Do·Y2 - (i/4) D²o[Y1, Y1] */
    double d2r[HFDEA_SS_MAX_OUTPUTS], d2i[HFDEA_SS_MAX_OUTPUTS], q1r[HFDEA_SS_MAX_OUTPUTS],
        q1i[HFDEA_SS_MAX_OUTPUTS], q1s[HFDEA_SS_MAX_OUTPUTS];
    for (hfdea_index i = 0; i < N; i++) v[i] = creal(ss->rhs[i]);
    HFDEA_CALL(output_derivative(ss, v, d2r));
    for (hfdea_index i = 0; i < N; i++) v[i] = cimag(ss->rhs[i]);
    HFDEA_CALL(output_derivative(ss, v, d2i));
    HFDEA_CALL(output_quadratic(ss, ur, q1r));
    HFDEA_CALL(output_quadratic(ss, ui, q1i));
    HFDEA_CALL(output_quadratic(ss, us, q1s));
    for (int k = 0; k < ss->n_out; k++)
      o2[k] = d2r[k] + I * d2i[k] - 0.25 * I * complex_square(q1r[k], q1i[k], q1s[k]);
  }
  return HFDEA_OK;
}


void hfdea_small_signal_stats(const hfdea_small_signal *ss, hfdea_harmonic_stats *st) {
  hfdea_harmonic_get_stats(ss->hs, st);
}

void hfdea_small_signal_free(hfdea_small_signal **ptr) {
  if (!ptr || !*ptr) return;
  hfdea_small_signal *ss = *ptr;
  hfdea_harmonic_free(&ss->hs);
  void *arrays[] = {ss->y0, ss->yp0, ss->dFdV, ss->Fw, ss->yw, ss->ypw, ss->work,
                    ss->J0, ss->J1, ss->J0w, ss->J1w, ss->rhs, ss->Y1};
  for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; k++) free(arrays[k]);
  free(ss);
  *ptr = NULL;
}
