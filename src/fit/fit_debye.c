/* Debye terms from a dielectric spectrum (`hfdea fit-dielectric`): the
 * relative permittivity ε*(ω) = ε' − iε'' measured at frequencies f, fitted by
 *   ε*(ω) = ε∞ + Σ_k Δε_k / (1 + iωτ_k),   ω = 2πf,
 *   ε'  = ε∞ + Σ Δε_k / (1 + ω²τ_k²),   ε'' = Σ Δε_k ωτ_k / (1 + ω²τ_k²).
 * The model is linear in (ε∞, Δε_k) for given relaxation times, so those are
 * eliminated (variable projection): for each set of θ_k = ln τ_k the
 * amplitudes are the exact least squares of the stacked real and loss parts
 * (Householder QR, fit.c), and the reduced residual is minimized over θ by
 * Levenberg-Marquardt with a central-difference Jacobian.  The times start
 * greedily: term k scans a log grid over the measured band (the others held
 * at their refined values), then all are refined together.  Noise-free data
 * of well-separated terms come back to round-off (tests/fit).
 * The reader goes through the shared CSV reader (output/csv_read.h):
 * frequency_<unit>, permittivity_real, permittivity_imag (the loss ε'' >= 0:
 * a negative column, the other sign convention, is refused, check_loss);
 * other columns are refused. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit/fit.h"
#include "fit/fit_impl.h"
#include "hfdea/status.h"
#include "core/constants.h"
#include "output/csv_read.h"

enum {
  DEBYE_GRID_PER_DECADE = 8,   /* start grid of the relaxation times          */
  DEBYE_LM_ITERATIONS = 400,   /* Levenberg-Marquardt iterations at most      */
  DEBYE_MAX_ROWS = 2 * 100000  /* stacked residuals (real and loss parts)    */
};
#define DEBYE_GRID_MARGIN 10.0   /* the grid reaches this factor past the band */
#define DEBYE_FD_STEP 1e-6       /* central-difference step in ln τ             */
#define DEBYE_LM_LAMBDA0 1e-3    /* initial damping                             */
#define DEBYE_SS_RTOL 1e-15      /* relative change of the sum of squares: done */

enum { DRS_FREQUENCY, DRS_REAL, DRS_IMAG, DRS_QUANTITIES };
static const hfdea_data_quantity drs_quantities_[DRS_QUANTITIES] = {
    [DRS_FREQUENCY] = {"frequency", HFDEA_DIM_FREQUENCY, 0, NULL},
    [DRS_REAL] = {"permittivity_real", HFDEA_DIM_NONE, 0, NULL},
    [DRS_IMAG] = {"permittivity_imag", HFDEA_DIM_NONE, 0, NULL}};
static const hfdea_data_spec drs_spec_ = {"frequency_Hz,permittivity_real,permittivity_imag",
                                          drs_quantities_, DRS_QUANTITIES, 0};

void hfdea_dielectric_free(hfdea_dielectric_data *d) {
  if (!d) return;
  free(d->frequency);
  free(d->eps_real);
  free(d->eps_imag);
  free(d->line);
  free(d->source);
  memset(d, 0, sizeof *d);
}

/* The loss of a lossy dielectric is not negative (ε* = ε' − iε'', every
 * Debye term gives ε'' = Δε ωτ/(1 + ω²τ²) >= 0).  A spectrum written in the
 * other convention (ε' + iε'') has ε'' < 0 throughout and would be fitted to
 * nonsense (review F7: R² 0.49, scenario lines printed).  Refused: a column
 * whose sum is negative (the convention: robust to noise about zero loss),
 * or one point below −DRS_LOSS_NOISE of the largest |ε''| (a sign slip of
 * that row: measured losses scatter far less than a tenth of their peak).
 * Noise of either sign about a near-zero loss passes.  Returns HFDEA_OK or
 * the input error, recorded at the most negative point. */
#define DRS_LOSS_NOISE 0.1 /* of max |ε''|: a negative point beyond this is refused */
static int check_loss(const hfdea_data_table *t, int col_f, int col_imag) {
  double sum = 0.0, peak = 0.0, low = 0.0;
  int worst = -1;
  for (int r = 0; r < t->n_rows; r++) {
    const double v = hfdea_data_value(t, r, col_imag);
    sum += v;
    peak = fmax(peak, fabs(v));
    if (v < low) {
      low = v;
      worst = r;
    }
  }
  if (worst < 0 || (sum >= 0.0 && low >= -DRS_LOSS_NOISE * peak)) return HFDEA_OK;
  /* exit2: drs-negative-loss */
  return hfdea_data_error(t, worst, col_imag,
                          "negative loss (found %g at %g Hz; %s; expected the loss eps'' >= 0: "
                          "the convention is eps* = eps' - i eps'', eps'' >= 0 for a lossy "
                          "dielectric; %s)", low, hfdea_data_value(t, worst, col_f),
                          sum < 0.0 ? "the column sums to a negative loss"
                                    : "more than a tenth of the largest |eps''| below zero",
                          sum < 0.0 ? "a spectrum written as eps' + i eps'' has eps'' < 0: "
                                      "negate the column"
                                    : "check the sign of this row");
}

int hfdea_dielectric_read(const char *path, hfdea_dielectric_data *d) {
  memset(d, 0, sizeof *d);
  hfdea_data_table t;
  HFDEA_CALL(hfdea_data_read(path, &drs_spec_, &t));
  int col[DRS_QUANTITIES], rc = HFDEA_OK;
  char e[256];
  for (int q = 0; q < DRS_QUANTITIES && rc == HFDEA_OK; q++) {
    col[q] = hfdea_data_find(&t, q, 0);
    if (col[q] < 0) /* exit2: drs-missing-column */
      rc = hfdea_data_error(&t, -1, -1, "no %s column (expected %s; a spectrum needs %s)",
                            drs_quantities_[q].name,
                            hfdea_data_expected(&drs_spec_, q, e, sizeof e), drs_spec_.example);
  }
  const size_t n = (size_t)(t.n_rows ? t.n_rows : 1);
  if (rc == HFDEA_OK) {
    d->frequency = malloc(sizeof(double) * n);
    d->eps_real = malloc(sizeof(double) * n);
    d->eps_imag = malloc(sizeof(double) * n);
    d->line = malloc(sizeof(int) * n);
    d->source = malloc(strlen(path) + 1);
    if (!d->frequency || !d->eps_real || !d->eps_imag || !d->line || !d->source)
      rc = HFDEA_RECORD(HFDEA_ERR_MEMORY, "%s: %d points", path, t.n_rows);
  }
  for (int r = 0; r < t.n_rows && rc == HFDEA_OK; r++) {
    const double f = hfdea_data_value(&t, r, col[DRS_FREQUENCY]);
    if (!(f > 0.0)) /* exit2: drs-frequency-range */
      rc = hfdea_data_error(&t, r, col[DRS_FREQUENCY], "not a frequency (found %g Hz; expected a "
                            "frequency > 0)", f);
    d->frequency[r] = f;
    d->eps_real[r] = hfdea_data_value(&t, r, col[DRS_REAL]);
    d->eps_imag[r] = hfdea_data_value(&t, r, col[DRS_IMAG]);
    d->line[r] = t.line[r];
  }
  if (rc == HFDEA_OK) rc = check_loss(&t, col[DRS_FREQUENCY], col[DRS_IMAG]);
  if (rc == HFDEA_OK) {
    strcpy(d->source, path);
    d->n = t.n_rows;
    d->header_line = t.header_line;
  }
  hfdea_data_free(&t);
  if (rc != HFDEA_OK) hfdea_dielectric_free(d);
  return rc;
}

/* ---- the fit ---------------------------------------------------------------- */

typedef struct debye_problem {
  const hfdea_dielectric_data *d;
  double scale;      /* max |ε*|: the data solved at order one            */
  int k;             /* terms                                             */
  double *A, *b;     /* 2n x (k + 1) design matrix and right-hand side     */
  double *res;       /* 2n residuals of the last projection               */
} debye_problem;

/* Project the amplitudes for the times exp(th[0..k)): amplitudes into amp
 * (ε∞ then Δε_k, in the data's units) and residuals (scaled) into q->res.
 * Returns the scaled sum of squares (+inf if the columns are dependent). */
static double project(debye_problem *q, const double *th, double *amp) {
  const int n = q->d->n, rows = 2 * n, cols = q->k + 1;
  for (int i = 0; i < n; i++) {
    const double w = HFDEA_TWO_PI * q->d->frequency[i];
    q->A[i] = 1.0;
    q->A[n + i] = 0.0;
    for (int j = 0; j < q->k; j++) {
      const double wt = w * exp(th[j]), den = 1.0 + wt * wt;
      q->A[(size_t)(j + 1) * rows + i] = 1.0 / den;
      q->A[(size_t)(j + 1) * rows + n + i] = wt / den;
    }
    q->b[i] = q->d->eps_real[i] / q->scale;
    q->b[n + i] = q->d->eps_imag[i] / q->scale;
  }
  double x[HFDEA_FIT_MAX_PARAMS];
  if (hfdea_fit_lsq_qr(rows, cols, q->A, q->b, x) != 0) return INFINITY;
  double ss = 0.0;
  for (int i = 0; i < n; i++) {
    const double w = HFDEA_TWO_PI * q->d->frequency[i];
    double re = x[0], im = 0.0;
    for (int j = 0; j < q->k; j++) {
      const double wt = w * exp(th[j]), den = 1.0 + wt * wt;
      re += x[j + 1] / den;
      im += x[j + 1] * wt / den;
    }
    q->res[i] = re - q->d->eps_real[i] / q->scale;
    q->res[n + i] = im - q->d->eps_imag[i] / q->scale;
    ss += q->res[i] * q->res[i] + q->res[n + i] * q->res[n + i];
  }
  if (amp)
    for (int j = 0; j < cols; j++) amp[j] = x[j] * q->scale;
  return ss;
}

/* Solve the k x k symmetric positive system M x = g (Cholesky, in place).
 * Returns 0, or -1 if M is not positive definite. */
static int cholesky_solve(int k, double *M, double *g) {
  for (int j = 0; j < k; j++) {
    double s = M[j * k + j];
    for (int l = 0; l < j; l++) s -= M[j * k + l] * M[j * k + l];
    if (!(s > 0.0)) return -1;
    M[j * k + j] = sqrt(s);
    for (int i = j + 1; i < k; i++) {
      double t = M[i * k + j];
      for (int l = 0; l < j; l++) t -= M[i * k + l] * M[j * k + l];
      M[i * k + j] = t / M[j * k + j];
    }
  }
  for (int i = 0; i < k; i++) {
    for (int l = 0; l < i; l++) g[i] -= M[i * k + l] * g[l];
    g[i] /= M[i * k + i];
  }
  for (int i = k - 1; i >= 0; i--) {
    for (int l = i + 1; l < k; l++) g[i] -= M[l * k + i] * g[l];
    g[i] /= M[i * k + i];
  }
  return 0;
}

/* Levenberg-Marquardt on the first k times th (in place); returns the sum
 * of squares reached.  J: 2n x k work. */
static double refine(debye_problem *q, double *th, double *J) {
  const int rows = 2 * q->d->n, k = q->k;
  double ss = project(q, th, NULL), lambda = DEBYE_LM_LAMBDA0;
  double *r0 = J + (size_t)rows * k;
  for (int it = 0; it < DEBYE_LM_ITERATIONS && isfinite(ss) && ss > 0.0; it++) {
    memcpy(r0, q->res, sizeof(double) * (size_t)rows);
    for (int j = 0; j < k; j++) {
      double tp[HFDEA_MAX_DEBYE_TERMS];
      memcpy(tp, th, sizeof(double) * (size_t)k);
      tp[j] = th[j] + DEBYE_FD_STEP;
      project(q, tp, NULL);
      for (int i = 0; i < rows; i++) J[(size_t)j * rows + i] = q->res[i];
      tp[j] = th[j] - DEBYE_FD_STEP;
      project(q, tp, NULL);
      for (int i = 0; i < rows; i++)
        J[(size_t)j * rows + i] = (J[(size_t)j * rows + i] - q->res[i]) / (2.0 * DEBYE_FD_STEP);
    }
    double JtJ[HFDEA_MAX_DEBYE_TERMS * HFDEA_MAX_DEBYE_TERMS], Jtr[HFDEA_MAX_DEBYE_TERMS];
    for (int a = 0; a < k; a++) {
      Jtr[a] = 0.0;
      for (int i = 0; i < rows; i++) Jtr[a] -= J[(size_t)a * rows + i] * r0[i];
      for (int c = 0; c < k; c++) {
        double s = 0.0;
        for (int i = 0; i < rows; i++) s += J[(size_t)a * rows + i] * J[(size_t)c * rows + i];
        JtJ[a * k + c] = s;
      }
    }
    int improved = 0;
    while (!improved && lambda < 1e12) {
      double M[HFDEA_MAX_DEBYE_TERMS * HFDEA_MAX_DEBYE_TERMS], step[HFDEA_MAX_DEBYE_TERMS];
      memcpy(M, JtJ, sizeof(double) * (size_t)(k * k));
      memcpy(step, Jtr, sizeof(double) * (size_t)k);
      for (int a = 0; a < k; a++) M[a * k + a] *= 1.0 + lambda;
      if (cholesky_solve(k, M, step) != 0) {
        lambda *= 10.0;
        continue;
      }
      double trial[HFDEA_MAX_DEBYE_TERMS];
      for (int a = 0; a < k; a++) trial[a] = th[a] + step[a];
      const double st = project(q, trial, NULL);
      if (st < ss) {
        const double change = (ss - st) / ss;
        memcpy(th, trial, sizeof(double) * (size_t)k);
        ss = st;
        lambda = fmax(lambda / 10.0, 1e-12);
        improved = 1;
        if (change < DEBYE_SS_RTOL) it = DEBYE_LM_ITERATIONS;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return project(q, th, NULL);
}

/* The greedy start and the refinements: on return th holds the n_terms
 * times and the result's sum of squares is returned. */
static double search(debye_problem *q, int n_terms, double *th, double *J) {
  double fmin = INFINITY, fmax_ = 0.0;
  for (int i = 0; i < q->d->n; i++) {
    fmin = fmin < q->d->frequency[i] ? fmin : q->d->frequency[i];
    fmax_ = fmax_ > q->d->frequency[i] ? fmax_ : q->d->frequency[i];
  }
  const double lo = log(1.0 / (HFDEA_TWO_PI * fmax_ * DEBYE_GRID_MARGIN));
  const double hi = log(DEBYE_GRID_MARGIN / (HFDEA_TWO_PI * fmin));
  const int n_grid = 1 + (int)ceil((hi - lo) / log(10.0) * DEBYE_GRID_PER_DECADE);
  double ss = INFINITY;
  for (int k = 1; k <= n_terms; k++) {
    q->k = k;
    double best = INFINITY, best_th = lo;
    for (int g = 0; g < n_grid; g++) {
      th[k - 1] = lo + (hi - lo) * g / (n_grid > 1 ? n_grid - 1 : 1);
      const double s = project(q, th, NULL);
      if (s < best) {
        best = s;
        best_th = th[k - 1];
      }
    }
    th[k - 1] = best_th;
    ss = refine(q, th, J);
  }
  return ss;
}

int hfdea_fit_debye(const hfdea_dielectric_data *d, int n_terms, hfdea_debye_fit *out) {
  memset(out, 0, sizeof *out);
  const char *src = d->source ? d->source : "the spectrum";
  if (n_terms < 1 || n_terms > HFDEA_MAX_DEBYE_TERMS) /* exit2: drs-terms */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: %d Debye terms (expected 1 to %d)", src, n_terms,
                HFDEA_MAX_DEBYE_TERMS);
  /* each term needs two numbers beyond ε∞: distinct frequencies count */
  int distinct = 0;
  for (int i = 0; i < d->n; i++) {
    int seen = 0;
    for (int j = 0; j < i && !seen; j++) seen = d->frequency[j] == d->frequency[i];
    distinct += !seen;
  }
  if (distinct < n_terms + 1 || 2 * d->n > DEBYE_MAX_ROWS) /* exit2: drs-too-few */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: %d distinct frequencies cannot determine %d Debye "
                "term%s (expected at least %d, at most %d points)", src, distinct, n_terms,
                n_terms == 1 ? "" : "s", n_terms + 1, DEBYE_MAX_ROWS / 2);
  debye_problem q = {.d = d, .scale = 0.0};
  for (int i = 0; i < d->n; i++)
    q.scale = fmax(q.scale, hypot(d->eps_real[i], d->eps_imag[i]));
  if (!(q.scale > 0.0)) /* exit2: drs-all-zero */
    HFDEA_ERROR(HFDEA_ERR_INPUT, "%s: every permittivity is 0 (expected a spectrum)", src);
  const size_t rows = 2 * (size_t)d->n;
  q.A = malloc(sizeof(double) * rows * (HFDEA_MAX_DEBYE_TERMS + 2));
  q.b = malloc(sizeof(double) * rows);
  q.res = malloc(sizeof(double) * rows);
  double *J = malloc(sizeof(double) * rows * (HFDEA_MAX_DEBYE_TERMS + 1));
  if (!q.A || !q.b || !q.res || !J) {
    free(q.A); free(q.b); free(q.res); free(J);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s: Debye fit of %d points", src, d->n);
  }
  double th[HFDEA_MAX_DEBYE_TERMS] = {0}, amp[HFDEA_MAX_DEBYE_TERMS + 1];
  const double ss = search(&q, n_terms, th, J);
  int rc = HFDEA_OK;
  if (!isfinite(ss) || !isfinite(project(&q, th, amp)))
    rc = HFDEA_RECORD(HFDEA_ERR_SOLVER, "%s: no %d-term Debye fit found (the relaxation times "
                      "ran together)", src, n_terms);
  if (rc == HFDEA_OK) {
    /* the terms in order of their times */
    int order[HFDEA_MAX_DEBYE_TERMS];
    for (int j = 0; j < n_terms; j++) order[j] = j;
    for (int a = 1; a < n_terms; a++)
      for (int b = a; b > 0 && th[order[b]] < th[order[b - 1]]; b--) {
        const int t = order[b];
        order[b] = order[b - 1];
        order[b - 1] = t;
      }
    out->eps_inf = amp[0];
    out->n_terms = n_terms;
    for (int j = 0; j < n_terms; j++) {
      out->term[j].delta_permittivity = amp[order[j] + 1];
      out->term[j].relaxation_time = exp(th[order[j]]);
    }
    /* statistics in the data's units */
    double mr = 0.0, mi = 0.0, ss_tot = 0.0, ss_res = 0.0, mx = 0.0;
    for (int i = 0; i < d->n; i++) {
      mr += d->eps_real[i] / d->n;
      mi += d->eps_imag[i] / d->n;
    }
    for (int i = 0; i < d->n; i++) {
      ss_tot += (d->eps_real[i] - mr) * (d->eps_real[i] - mr) +
                (d->eps_imag[i] - mi) * (d->eps_imag[i] - mi);
      const double er = q.res[i] * q.scale, ei = q.res[d->n + i] * q.scale;
      ss_res += er * er + ei * ei;
      mx = fmax(mx, fmax(fabs(er), fabs(ei)));
    }
    out->n_points = d->n;
    out->r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : (ss_res == 0.0 ? 1.0 : 0.0);
    out->rms_residual = sqrt(ss_res / (2.0 * d->n));
    out->max_residual = mx;
  }
  free(q.A); free(q.b); free(q.res); free(J);
  return rc;
}

void hfdea_debye_spectrum(const hfdea_debye_fit *fit, double frequency, double *eps_real,
                          double *eps_imag) {
  const double w = HFDEA_TWO_PI * frequency;
  *eps_real = fit->eps_inf;
  *eps_imag = 0.0;
  for (int k = 0; k < fit->n_terms; k++) {
    const double wt = w * fit->term[k].relaxation_time, den = 1.0 + wt * wt;
    *eps_real += fit->term[k].delta_permittivity / den;
    *eps_imag += fit->term[k].delta_permittivity * wt / den;
  }
}
