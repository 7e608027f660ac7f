/* Is the wall still stable?  The test of a DAE state that the transient
 * applies where its integration stalls (transient.c), so that the collapse of the wall past its
 * electromechanical instability is reported as the rate-dependent pull-in
 * and not as a failure of the integrator.
 *
 * A viscoelastic wall at a given state of its Maxwell branches (internal
 * variables A, frozen over an instant) responds elastically with the
 * instantaneous tangent
 *   K_V = ∂r/∂x (x; A)      (the static rows with the branches' overstress,
 *                            the electrode potential held: voltage control),
 * the equilibrium's Hessian plus every branch's at its current A.  A
 * massless (quasi-static) wall follows x(A, V) until K_V becomes singular:
 * there the response rate ẋ = -K_V⁻¹(∂r/∂A Ȧ + ∂r/∂V V̇) diverges, the
 * steps shrink without end and the integration stalls exactly at the fold.
 * An inertial wall passes the fold and runs away: at its stall K_V has lost
 * the positive definiteness of its mechanical part.  Both show in K_V:
 *   - its smallest singular value σ_min, relative to the value at the start
 *     of the run (a stable equilibrium), collapses at the fold;
 *   - the sign of det K_V flips when an eigenvalue of the mechanical part
 *     crosses zero.  The potentials' and pressures' block of K_V is negative
 *     definite (−∫ε∇φ·∇φ, −∫p²/κ) whatever the deformation, so
 *     sign det K_V = (−1)^(n_φ + n_p) × sign det S with S the mechanical
 *     Schur complement: a flip means S is no longer positive definite.
 * One LU factorization (KLU) gives both: det from U's diagonal and the
 * parities of the row and column permutations, σ_min by inverse iteration
 * on Kᵀ K with the same factors.  It runs twice a run at most (the start,
 * the stall), so its cost is that of a few integration steps. */
#include <klu.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "solver/dae_impl.h"

/* Inverse iterations for σ_min: the estimate rises monotonically toward
 * 1/‖K⁻¹‖ and at a fold the singular value is isolated, so a few dozen
 * reach the accuracy a classification needs (STABILITY_SIGMA_TOL). */
enum { STABILITY_ITERATIONS = 60 };
#define STABILITY_SIGMA_TOL 1e-6

/* Parity of a permutation p of 0..n-1 (+1 even, −1 odd), by its cycles.
 *   seen  work, n bytes */
static int permutation_sign(const int *p, int n, unsigned char *seen) {
  int sign = 1;
  memset(seen, 0, (size_t)n);
  for (int i = 0; i < n; i++) {
    if (seen[i]) continue;
    int len = 0;
    for (int j = i; !seen[j]; j = p[j]) {
      seen[j] = 1;
      len++;
    }
    if (len % 2 == 0) sign = -sign;
  }
  return sign;
}

static double norm2(const double *v, int n) {
  double s = 0.0;
  for (int i = 0; i < n; i++) s += v[i] * v[i];
  return sqrt(s);
}

/* The tangent K_V at the static state x and the branches' A into dae->s_val
 * (the static pattern s_colptr/s_rowval).  Returns HFDEA_OK, or > 0 for an
 * inverted element. */
static int assemble_tangent(hfdea_dae *dae, const double *x, const double *A) {
  hfdea_model *m = dae->model;
  hfdea_control c = dae->prm.control;
  c.charge_control = 0;
  c.voltage = x[m->ve_index] * m->voltage_scale;
  int rc = m->ops->set_control(m, &c);
  if (rc == HFDEA_OK) rc = m->ops->jacobian(m, x, dae->s_colptr, dae->s_rowval, dae->s_val);
  if (rc == HFDEA_OK && dae->na) {
    rc = m->ops->internal_eval(m, x, A, dae->r_static, dae->gA, dae->internal_val);
    /* the branches' x-x entries (the rest couples A) into the static slots;
     * a replaced row (V_e, or w under length control) takes none */
    for (hfdea_index k = 0; rc == HFDEA_OK && k < dae->dyn.n_internal_pairs; k++) {
      const hfdea_index i = dae->dyn.internal_row[k], j = dae->dyn.internal_col[k];
      if (i < 0 || j < 0 || i >= dae->n || j >= dae->n) continue;
      if (i == m->ve_index || (i == m->w_index && c.length_control)) continue;
      /* a resistive electrode's node row is the equilibrium's constraint
       * (equipotential): the internal terms there are left out */
      if (dae->dyn.static_constraint && dae->dyn.static_constraint[i]) continue;
      for (hfdea_index s = dae->s_colptr[j]; s < dae->s_colptr[j + 1]; s++)
        if (dae->s_rowval[s] == i) {
          dae->s_val[s] += dae->internal_val[k];
          break;
        }
    }
  }
  return rc;
}

/* Factor K (n, CSC with 64-bit indices, copied to KLU's 32-bit ones) and
 * measure it: *sign of det K, *sigma the estimate of σ_min (2-norm). */
static int measure(const hfdea_index *cp64, const hfdea_index *ri64, double *val, hfdea_index n64,
                   int *sign, double *sigma) {
  if (n64 >= INT_MAX || cp64[n64] > INT_MAX)
    HFDEA_ERROR(HFDEA_ERR_UNSUPPORTED, "stability test: matrix too large for KLU");
  const int n = (int)n64, nnz = (int)cp64[n64];
  int *cp = malloc(sizeof(int) * (size_t)(n + 1)), *ri = malloc(sizeof(int) * (size_t)(nnz + 1));
  double *v = malloc(sizeof(double) * (size_t)n), *u = malloc(sizeof(double) * (size_t)n);
  unsigned char *seen = malloc((size_t)n);
  klu_common common;
  klu_symbolic *S = NULL;
  klu_numeric *N = NULL;
  int rc = cp && ri && v && u && seen ? HFDEA_OK : HFDEA_ERR_MEMORY;
  if (rc == HFDEA_OK) {
    for (int j = 0; j <= n; j++) cp[j] = (int)cp64[j];
    for (int k = 0; k < nnz; k++) ri[k] = (int)ri64[k];
    klu_defaults(&common);
    S = klu_analyze(n, cp, ri, &common);
    N = S ? klu_factor(cp, ri, val, S, &common) : NULL;
  }
  *sign = 0;
  *sigma = 0.0; /* a factorization that fails is exactly singular */
  if (rc == HFDEA_OK && N) {
    const double *d = N->Udiag;
    int s = permutation_sign(N->Pnum, n, seen) * permutation_sign(S->Q, n, seen);
    for (int i = 0; i < n; i++) s = d[i] < 0.0 ? -s : s;
    *sign = s;
    /* σ_min by inverse iteration on Kᵀ K from a fixed start (determinism) */
    unsigned long g = 12345u;
    for (int i = 0; i < n; i++) {
      g = g * 6364136223846793005ul + 1442695040888963407ul;
      v[i] = 1.0 + (double)(g >> 40) / (double)(1ul << 24);
    }
    double est = 0.0;
    for (int it = 0; it < STABILITY_ITERATIONS; it++) {
      const double nv = norm2(v, n);
      for (int i = 0; i < n; i++) u[i] = v[i] / nv;
      memcpy(v, u, sizeof(double) * (size_t)n);
      if (!klu_solve(S, N, n, 1, u, &common)) break;
      const double nu = norm2(u, n);
      if (!(nu > 0.0) || !isfinite(nu)) break;
      const double next = 1.0 / nu;
      memcpy(v, u, sizeof(double) * (size_t)n);
      if (!klu_tsolve(S, N, n, 1, v, &common)) break;
      const int done = est > 0.0 && fabs(est - next) <= STABILITY_SIGMA_TOL * next;
      est = next;
      if (done) break;
    }
    *sigma = est;
  }
  if (N) klu_free_numeric(&N, &common);
  if (S) klu_free_symbolic(&S, &common);
  free(cp);
  free(ri);
  free(v);
  free(u);
  free(seen);
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "stability test work arrays");
  return HFDEA_OK;
}

int hfdea_dae_stability(hfdea_dae *dae, const double *y, int *sign, double *sigma) {
  const int rc = assemble_tangent(dae, y, y + dae->n + dae->nv);
  if (rc > 0) {
    hfdea_error_clear();
    *sign = 0;
    *sigma = NAN; /* an inverted element: no tangent to judge */
    return HFDEA_OK;
  }
  HFDEA_CALL(rc);
  return measure(dae->s_colptr, dae->s_rowval, dae->s_val, dae->n, sign, sigma);
}
