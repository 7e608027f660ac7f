/* The long-tube reference solution (docs/physics.md §6).  See longtube.h.
 *
 * ---- Derivation ------------------------------------------------------------
 * Kinematics (incompressible, Z-independent, radii only): the material at
 * reference radius R sits at r with r² = a² + (R² − A²)/λz, so
 *   λθ = r/R,  λr = dr/dR = R/(r λz) = 1/(λθ λz),   r dr = R dR / λz.
 * Field: the electrodes are equipotentials at a and b, Gauss' law gives
 *   e = E(r) e_r,  E = V / (r ln(b/a)).
 * Cauchy stress (elastic + Maxwell), q the Lagrange multiplier of J = 1,
 * m_i = λi ∂W/∂λi (no sum):
 *   σ = −q I + diag(m_r, m_z, m_θ) + ε (e⊗e − ½|e|² I)
 *   σrr = −q + m_r + ½εE²,  σθθ = −q + m_θ − ½εE²,  σzz = −q + m_z − ½εE².
 * Outside the wall there is no field (a conducting liquid inside, the grounded
 * outer electrode outside), so the total stress above meets the boundary
 * conditions directly: σrr(b) = 0 and σrr(a) = −P (P the gauge pressure of a
 * sealed liquid lumen; P = 0 for an open one).
 *
 * Radial equilibrium dσrr/dr + (σrr − σθθ)/r = 0 with
 * σrr − σθθ = m_r − m_θ + εE² integrates from a to b:
 *   σrr(b) − σrr(a) = P = ∫_a^b (m_θ − m_r − εE²) dr/r,
 * and ∫_a^b εE² dr/r = ε V²/ln²(b/a) ∫ dr/r³ = ε V² (1/a² − 1/b²) / (2 ln²(b/a)):
 *   ∫_a^b (m_θ − m_r) dr/r = ε V² (1/a² − 1/b²) / (2 ln²(b/a)) + P.      (radial)
 * (So the lumen pressure enters with +P on the right when the equation is
 * written this way: an internal pressure, like the voltage term, must be
 * balanced by hoop tension m_θ > m_r, as docs/physics.md §6 writes it.)
 *
 * Axial: the wall's resultant N = 2π ∫_a^b σzz r dr.  Eliminate q with
 * σzz = σrr + (m_z − m_r) − εE² and integrate σrr by parts:
 *   ∫ σrr r dr = [σrr r²/2]_a^b − ∫ (r²/2) dσrr/dr dr
 *              = P a²/2 + ½ ∫ (m_r − m_θ + εE²) r dr,
 *   ∫ σzz r dr = P a²/2 + ½ ∫ (2m_z − m_r − m_θ) r dr − ½ ∫ εE² r dr,
 * with ∫ εE² r dr = ε V² / ln(b/a):
 *   N = π P a² + π ∫_a^b (2m_z − m_r − m_θ) r dr − π ε V² / ln(b/a).
 * The load F hangs on the end cap; a sealed lumen's liquid pushes that cap
 * outward with P π a², so N = F + P π a² and the pressure cancels:
 *   F = π ∫_a^b (2m_z − m_r − m_θ) r dr − π ε V² / ln(b/a)               (axial)
 * for both lumen types; the sealed lumen differs through P in (radial) and
 * the constraint a² λz = const (bore volume π a² λz L0).
 *
 * Check (V = 0, homogeneous λr = λθ = λz^(-1/2), a² λz = A²): (radial) holds
 * with m_θ = m_r for any isotropic W, and with neo-Hookean m_i = μ λi²,
 *   F = π (μλz² − μ/λz) (b² − a²) = π (B² − A²) μ (λz − λz⁻²),
 * the uniaxial nominal stress times the reference area (tested).
 *
 * ---- Numerics --------------------------------------------------------------
 * Both integrals are taken over the fixed reference interval R ∈ [A, B]
 * (dr/r = R dR/(λz r²), r dr = R dR/λz) by adaptive Gauss–Kronrod 7–15 with a
 * tolerance relative to the integral of the absolute terms (so a residual
 * that cancels to zero is still resolved).  Newton works on logarithms of the
 * unknowns (positivity for free), with a central-difference Jacobian, a step
 * cap and a backtracking (Armijo) line search; a trial point where the energy
 * is not defined (Gent or Arruda-Boyce locking) counts as a failed trial and halves the step.
 * Continuation in the load with a bound on the state increment per step keeps
 * the solution on the quasi-static branch.
 */
#include "analytic/longtube.h"

#include <math.h>
#include <string.h>

#include "core/constants.h"
#include "hfdea/status.h"
#include "material/material.h"

/* ---- numerical constants ---------------------------------------------------- */
static const double QUAD_RTOL = 1e-14;      /* quadrature error / integral of |terms| */
enum { QUAD_MAX_INTERVALS = 128 };          /* adaptive subdivision limit            */
static const double NEWTON_RTOL = 1e-13;    /* residual / magnitude of its terms     */
static const double NEWTON_NOISE = 100.0;   /* accept when stuck within this × tol   */
enum { NEWTON_MAX_ITER = 60, LINE_SEARCH_MAX = 40 };
static const double NEWTON_MAX_STEP = 0.5;  /* cap of a Newton step in ln(a), ln(λz) */
static const double ARMIJO_C = 1e-4;        /* sufficient-decrease constant          */
static const double FD_STEP = 1e-6;         /* central-difference step in ln space   */
static const double SINGULAR_RTOL = 1e-14;  /* |det J| below this × its terms: singular */
static const double PATH_MAX_DX = 0.1;      /* max change of ln(a), ln(λz) per step  */
static const double PATH_MIN_DT = 1e-9;     /* smallest continuation step (of 1)     */
enum { PATH_MAX_STEPS = 2000 };

/* Gauss–Kronrod 7-15 nodes on [-1, 1] (QUADPACK qk15). */
static const double XGK[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
static const double WGK[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
static const double WG[4] = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

/* ---- the problem at one load ---------------------------------------------- */

typedef enum {
  UNK_A_LZ, /* open, force control:  x = (ln(a/A), ln λz); eqs (radial, axial) */
  UNK_A,    /* open, length control: x = (ln(a/A));        eq  (radial)        */
  UNK_LZ,   /* sealed, force control: x = (ln λz), a² = c/λz; eq (axial)       */
  UNK_NONE  /* sealed, length control: everything explicit                     */
} unknown_set;

typedef struct problem {
  const hfdea_longtube_params *p;
  unknown_set unk;
  int n;              /* number of unknowns (0, 1, 2)                       */
  int charge;         /* 0: `e` is the voltage, 1: charge per ref. length    */
  double e;           /* V or Q                                             */
  double m;           /* F (force control) or λz (length control)           */
  double c;           /* a² λz when the lumen is sealed                      */
  double stress_scale;/* μ0                                                 */
  double force_scale; /* π (B² − A²) μ0                                      */
} problem;

typedef struct evaluation {
  double a, b, lz, V, lnba;
  double I_rad, I_ax;       /* ∫ (m_θ − m_r) dr/r,  ∫ (2m_z − m_r − m_θ) r dr */
  double M_rad, M_ax;       /* the same with absolute values of the terms    */
  double elec_rad, elec_ax; /* εV²(1/a² − 1/b²)/(2 ln²), π ε V² / ln          */
  double P;                 /* lumen pressure (sealed), else 0               */
  double F;                 /* axial force from (axial)                      */
  double res[2], tol[2];    /* scaled residuals and their tolerances         */
} evaluation;

/* Integrands at reference radius R: g[0..1] the two integrals, g[2..3] the
 * magnitudes. Returns HFDEA_OK or a recoverable code (chain locking). */
static int integrand(const problem *pb, double a2, double lz, double R, double g[4]) {
  const double A = pb->p->A;
  double r2 = a2 + (R - A) * (R + A) / lz;
  double r = sqrt(r2);
  double lt = r / R;
  double lambda[3] = {1.0 / (lt * lz), lz, lt}; /* (λr, λz, λθ) */
  double mm[3];
  int rc = hfdea_principal_tensions(&pb->p->hyper, lambda, mm);
  if (rc != HFDEA_OK) return rc > 0 ? rc : HFDEA_RECOVERABLE_INVERTED;
  double w_rad = R / (lz * r2); /* dr/r = w_rad dR */
  double w_ax = R / lz;         /* r dr = w_ax dR  */
  g[0] = (mm[2] - mm[0]) * w_rad;
  g[1] = (2.0 * mm[1] - mm[0] - mm[2]) * w_ax;
  g[2] = (fabs(mm[2]) + fabs(mm[0])) * w_rad;
  g[3] = (2.0 * fabs(mm[1]) + fabs(mm[0]) + fabs(mm[2])) * w_ax;
  return HFDEA_OK;
}

typedef struct gk_interval {
  double lo, hi;
  double val[4];
  double err[2];
} gk_interval;

static int gk15(const problem *pb, double a2, double lz, gk_interval *iv) {
  double c = 0.5 * (iv->lo + iv->hi), h = 0.5 * (iv->hi - iv->lo);
  double k[4] = {0, 0, 0, 0}, gsum[2] = {0, 0};
  double g[4];
  int rc = integrand(pb, a2, lz, c, g);
  if (rc) return rc;
  for (int q = 0; q < 4; q++) k[q] += WGK[7] * g[q];
  for (int q = 0; q < 2; q++) gsum[q] += WG[3] * g[q];
  for (int j = 0; j < 7; j++) {
    double gp[4], gm[4];
    if ((rc = integrand(pb, a2, lz, c + h * XGK[j], gp))) return rc;
    if ((rc = integrand(pb, a2, lz, c - h * XGK[j], gm))) return rc;
    for (int q = 0; q < 4; q++) k[q] += WGK[j] * (gp[q] + gm[q]);
    if (j % 2 == 1)
      for (int q = 0; q < 2; q++) gsum[q] += WG[j / 2] * (gp[q] + gm[q]);
  }
  for (int q = 0; q < 4; q++) iv->val[q] = h * k[q];
  for (int q = 0; q < 2; q++) iv->err[q] = fabs(h * (k[q] - gsum[q]));
  return HFDEA_OK;
}

/* Adaptive GK15 over [A, B]: out[0..3] as the integrand's g. */
static int integrate(const problem *pb, double a2, double lz, double out[4]) {
  gk_interval iv[QUAD_MAX_INTERVALS];
  int n = 1;
  iv[0].lo = pb->p->A;
  iv[0].hi = pb->p->B;
  int rc = gk15(pb, a2, lz, &iv[0]);
  if (rc) return rc;
  for (;;) {
    double tot[4] = {0, 0, 0, 0}, err[2] = {0, 0};
    for (int i = 0; i < n; i++) {
      for (int q = 0; q < 4; q++) tot[q] += iv[i].val[q];
      for (int q = 0; q < 2; q++) err[q] += iv[i].err[q];
    }
    double tol0 = QUAD_RTOL * tot[2], tol1 = QUAD_RTOL * tot[3];
    if ((err[0] <= tol0 && err[1] <= tol1) || n + 1 > QUAD_MAX_INTERVALS) {
      memcpy(out, tot, sizeof tot);
      return HFDEA_OK; /* at the limit the estimate is conservative: accept */
    }
    int worst = 0;
    double wmax = -1.0;
    for (int i = 0; i < n; i++) {
      double w = iv[i].err[0] / (tol0 > 0 ? tol0 : 1.0) + iv[i].err[1] / (tol1 > 0 ? tol1 : 1.0);
      if (w > wmax) { wmax = w; worst = i; }
    }
    double mid = 0.5 * (iv[worst].lo + iv[worst].hi);
    iv[n].lo = mid;
    iv[n].hi = iv[worst].hi;
    iv[worst].hi = mid;
    if ((rc = gk15(pb, a2, lz, &iv[worst]))) return rc;
    if ((rc = gk15(pb, a2, lz, &iv[n]))) return rc;
    n++;
  }
}

/* The state (a, λz) of unknowns x. */
static void unpack(const problem *pb, const double *x, double *a2, double *lz) {
  const double A = pb->p->A;
  *a2 = *lz = NAN;
  switch (pb->unk) {
    case UNK_A_LZ: *a2 = A * A * exp(2.0 * x[0]); *lz = exp(x[1]); break;
    case UNK_A:    *a2 = A * A * exp(2.0 * x[0]); *lz = pb->m; break;
    case UNK_LZ:   *lz = exp(x[0]); *a2 = pb->c / *lz; break;
    case UNK_NONE: *lz = pb->m; *a2 = pb->c / *lz; break;
  }
}

/* Evaluate everything at x.  Returns HFDEA_OK or > 0 (undefined energy or a
 * non-finite value: a failed trial point). */
static int evaluate(const problem *pb, const double *x, evaluation *ev) {
  const hfdea_longtube_params *p = pb->p;
  double a2, lz;
  unpack(pb, x, &a2, &lz);
  if (!(a2 > 0.0) || !(lz > 0.0) || !isfinite(a2) || !isfinite(lz))
    return HFDEA_RECOVERABLE_INVERTED;
  double db2 = (p->B - p->A) * (p->B + p->A) / lz; /* b² − a², exact */
  double b2 = a2 + db2;
  double in[4];
  int rc = integrate(pb, a2, lz, in);
  if (rc) return rc;
  ev->a = sqrt(a2);
  ev->b = sqrt(b2);
  ev->lz = lz;
  ev->lnba = 0.5 * log1p(db2 / a2);
  ev->V = pb->charge ? pb->e * ev->lnba / (2.0 * HFDEA_PI * p->permittivity * lz) : pb->e;
  double eV2 = p->permittivity * ev->V * ev->V;
  ev->elec_rad = eV2 * (db2 / (a2 * b2)) / (2.0 * ev->lnba * ev->lnba);
  ev->elec_ax = HFDEA_PI * eV2 / ev->lnba;
  ev->I_rad = in[0];
  ev->I_ax = in[1];
  ev->M_rad = in[2];
  ev->M_ax = in[3];
  ev->F = HFDEA_PI * ev->I_ax - ev->elec_ax;
  ev->P = p->sealed ? ev->I_rad - ev->elec_rad : 0.0;
  double rad = (ev->I_rad - ev->elec_rad - ev->P) / pb->stress_scale;
  double rad_tol = NEWTON_RTOL * (ev->M_rad + ev->elec_rad + fabs(ev->P)) / pb->stress_scale;
  double ax = 0.0, ax_tol = 0.0;
  if (pb->unk == UNK_A_LZ || pb->unk == UNK_LZ) {
    ax = (ev->F - pb->m) / pb->force_scale;
    ax_tol = NEWTON_RTOL * (HFDEA_PI * ev->M_ax + ev->elec_ax + fabs(pb->m)) / pb->force_scale;
  }
  switch (pb->unk) {
    case UNK_A_LZ: ev->res[0] = rad; ev->tol[0] = rad_tol; ev->res[1] = ax; ev->tol[1] = ax_tol; break;
    case UNK_A:    ev->res[0] = rad; ev->tol[0] = rad_tol; ev->res[1] = 0; ev->tol[1] = 0; break;
    case UNK_LZ:   ev->res[0] = ax;  ev->tol[0] = ax_tol;  ev->res[1] = 0; ev->tol[1] = 0; break;
    case UNK_NONE: ev->res[0] = ev->res[1] = ev->tol[0] = ev->tol[1] = 0; break;
  }
  for (int i = 0; i < 2; i++)
    if (!isfinite(ev->res[i])) return HFDEA_RECOVERABLE_INVERTED;
  return HFDEA_OK;
}

static int converged(const problem *pb, const evaluation *ev, double factor) {
  for (int i = 0; i < pb->n; i++)
    if (!(fabs(ev->res[i]) <= factor * ev->tol[i])) return 0;
  return 1;
}

static double norm2(const problem *pb, const evaluation *ev) {
  double s = 0.0;
  for (int i = 0; i < pb->n; i++) s += ev->res[i] * ev->res[i];
  return sqrt(s);
}

/* Central-difference Jacobian J[i][j] = ∂res_i/∂x_j at x (base evaluation
 * ev0 for a one-sided fallback).  Returns HFDEA_OK or > 0. */
static int jacobian(const problem *pb, const double *x, const evaluation *ev0, double J[2][2]) {
  for (int j = 0; j < pb->n; j++) {
    double xp[2] = {x[0], x[1]}, xm[2] = {x[0], x[1]};
    xp[j] += FD_STEP;
    xm[j] -= FD_STEP;
    evaluation ep, em;
    int rp = evaluate(pb, xp, &ep), rm = evaluate(pb, xm, &em);
    for (int i = 0; i < pb->n; i++) {
      if (rp == HFDEA_OK && rm == HFDEA_OK)
        J[i][j] = (ep.res[i] - em.res[i]) / (2.0 * FD_STEP);
      else if (rp == HFDEA_OK)
        J[i][j] = (ep.res[i] - ev0->res[i]) / FD_STEP;
      else if (rm == HFDEA_OK)
        J[i][j] = (ev0->res[i] - em.res[i]) / FD_STEP;
      else
        return rp;
    }
  }
  return HFDEA_OK;
}

/* Solve J dx = −res for n = 1, 2.  Returns 0, or 1 when J is singular. */
static int linear_solve(int n, double J[2][2], const double *res, double *dx) {
  if (n == 1) {
    if (!(fabs(J[0][0]) > 0.0) || !isfinite(J[0][0])) return 1;
    dx[0] = -res[0] / J[0][0];
    return 0;
  }
  double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  double scale = fabs(J[0][0] * J[1][1]) + fabs(J[0][1] * J[1][0]);
  if (!(fabs(det) > SINGULAR_RTOL * scale) || !isfinite(det)) return 1;
  dx[0] = -(res[0] * J[1][1] - res[1] * J[0][1]) / det;
  dx[1] = -(J[0][0] * res[1] - J[1][0] * res[0]) / det;
  return 0;
}

/* Damped Newton from x (updated in place).  Returns HFDEA_OK with ev at the
 * solution, or 1 on failure (no trace pushed: the caller decides). */
static int newton(const problem *pb, double *x, evaluation *ev, int *iterations) {
  if (evaluate(pb, x, ev) != HFDEA_OK) return 1;
  if (pb->n == 0) return HFDEA_OK;
  for (int it = 0; it < NEWTON_MAX_ITER; it++) {
    if (converged(pb, ev, 1.0)) return HFDEA_OK;
    double J[2][2], dx[2] = {0, 0};
    if (jacobian(pb, x, ev, J) != HFDEA_OK) return 1;
    if (linear_solve(pb->n, J, ev->res, dx)) return 1;
    double big = 0.0;
    for (int i = 0; i < pb->n; i++) big = fmax(big, fabs(dx[i]));
    if (!isfinite(big)) return 1;
    if (big > NEWTON_MAX_STEP)
      for (int i = 0; i < pb->n; i++) dx[i] *= NEWTON_MAX_STEP / big;
    double f0 = norm2(pb, ev), alpha = 1.0;
    int accepted = 0;
    for (int ls = 0; ls < LINE_SEARCH_MAX; ls++, alpha *= 0.5) {
      double xt[2] = {x[0], x[1]};
      for (int i = 0; i < pb->n; i++) xt[i] += alpha * dx[i];
      evaluation et;
      if (evaluate(pb, xt, &et) != HFDEA_OK) continue; /* e.g. Gent locking */
      if (norm2(pb, &et) <= (1.0 - ARMIJO_C * alpha) * f0 || converged(pb, &et, 1.0)) {
        x[0] = xt[0];
        x[1] = xt[1];
        *ev = et;
        accepted = 1;
        break;
      }
    }
    (*iterations)++;
    if (!accepted) return converged(pb, ev, NEWTON_NOISE) ? HFDEA_OK : 1;
  }
  return converged(pb, ev, 1.0) || converged(pb, ev, NEWTON_NOISE) ? HFDEA_OK : 1;
}

/* Follow the equilibrium from the solution x at loads (e0, m0) to (e1, m1).
 * Returns HFDEA_OK (x, ev at the target) or HFDEA_ERR_SOLVER (trace pushed). */
static int follow_path(problem *pb, double e0, double m0, double e1, double m1, double *x,
                       evaluation *ev, int *iterations, int *steps) {
  double t = 0.0, dt = 1.0, tangent[2] = {0, 0};
  int have_tangent = 0;
  for (int k = 0; k < PATH_MAX_STEPS && t < 1.0; k++) {
    double tn = fmin(1.0, t + dt);
    pb->e = e0 + tn * (e1 - e0);
    pb->m = m0 + tn * (m1 - m0);
    double xt[2] = {x[0], x[1]};
    if (have_tangent)
      for (int i = 0; i < pb->n; i++) {
        double d = tangent[i] * (tn - t);
        xt[i] += fmax(-PATH_MAX_DX, fmin(PATH_MAX_DX, d));
      }
    evaluation et;
    int ok = newton(pb, xt, &et, iterations) == HFDEA_OK;
    double moved = 0.0;
    for (int i = 0; i < pb->n; i++) moved = fmax(moved, fabs(xt[i] - x[i]));
    if (ok && moved <= PATH_MAX_DX) {
      for (int i = 0; i < pb->n; i++) tangent[i] = (xt[i] - x[i]) / (tn - t);
      have_tangent = 1;
      x[0] = xt[0];
      x[1] = xt[1];
      *ev = et;
      t = tn;
      (*steps)++;
      dt = fmin(2.0 * dt, 1.0);
    } else {
      dt *= 0.5;
      if (dt < PATH_MIN_DT) break;
    }
  }
  if (t >= 1.0) return HFDEA_OK;
  const char *what = pb->charge ? "charge per reference length" : "voltage";
  const char *unit = pb->charge ? "C/m" : "V";
  int length = pb->unk == UNK_A || pb->unk == UNK_NONE;
  double e_reached = e0 + t * (e1 - e0);
  HFDEA_ERROR(HFDEA_ERR_SOLVER,
              "long tube: no equilibrium on the quasi-static path beyond %s %.6g %s "
              "(requested %.6g %s at %s %.6g%s): electromechanical instability (pull-in), "
              "chain locking (Gent, Arruda-Boyce) or loss of convergence",
              what, e_reached, unit, e1, unit, length ? "axial stretch" : "axial force", m1,
              length ? "" : " N");
}

static void setup(problem *pb, const hfdea_longtube_params *p, unknown_set unk, int charge) {
  double mu0 = hfdea_material_mu0(&p->hyper);
  pb->p = p;
  pb->unk = unk;
  pb->n = unk == UNK_A_LZ ? 2 : unk == UNK_NONE ? 0 : 1;
  pb->charge = charge;
  pb->e = 0.0;
  pb->m = 0.0;
  pb->c = p->sealed_a2lz > 0.0 ? p->sealed_a2lz : p->A * p->A;
  pb->stress_scale = mu0;
  pb->force_scale = HFDEA_PI * (p->B - p->A) * (p->B + p->A) * mu0;
}

/* dF/dλz at the solution with the electrical control held fixed: Schur
 * complement of the force-control Jacobian (open), or the total derivative
 * along a² λz = c (sealed). */
static double axial_stiffness(const problem *pb, const evaluation *ev) {
  problem q = *pb;
  double x[2];
  if (pb->p->sealed) {
    q.unk = UNK_LZ;
    q.n = 1;
    x[0] = log(ev->lz);
    x[1] = 0.0;
  } else {
    q.unk = UNK_A_LZ;
    q.n = 2;
    x[0] = log(ev->a / pb->p->A);
    x[1] = log(ev->lz);
  }
  q.m = ev->F;
  evaluation e0;
  double J[2][2];
  if (evaluate(&q, x, &e0) != HFDEA_OK || jacobian(&q, x, &e0, J) != HFDEA_OK) return NAN;
  double dF_dlnlz = pb->p->sealed ? J[0][0] : J[1][1] - J[1][0] * J[0][1] / J[0][0];
  return q.force_scale * dF_dlnlz / ev->lz;
}

static void fill_state(const problem *pb, const evaluation *ev, int iterations, int steps,
                       hfdea_longtube_state *out) {
  const double eps = pb->p->permittivity;
  hfdea_longtube_state s;
  s.a = ev->a;
  s.b = ev->b;
  s.lambda_z = ev->lz;
  s.voltage = ev->V;
  s.lumen_pressure = ev->P;
  s.axial_force = ev->F;
  s.axial_stiffness = axial_stiffness(pb, ev);
  s.charge_per_length = 2.0 * HFDEA_PI * eps * ev->V / ev->lnba;
  s.charge_per_ref_length = ev->lz * s.charge_per_length;
  s.max_field = ev->V / (ev->a * ev->lnba);
  s.inner_charge_density = eps * s.max_field;
  s.outer_charge_density = eps * ev->V / (ev->b * ev->lnba);
  s.newton_iterations = iterations;
  s.continuation_steps = steps;
  *out = s;
}

int hfdea_longtube_check(const hfdea_longtube_params *p) {
  if (!p) HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: NULL parameters");
  if (!(p->A > 0.0) || !(p->B > p->A) || !isfinite(p->B))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: need 0 < A < B (found A = %g m, B = %g m)", p->A,
                p->B);
  if (!(p->permittivity > 0.0) || !isfinite(p->permittivity))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: permittivity must be > 0 (found %g F/m)",
                p->permittivity);
  double mu0 = hfdea_material_mu0(&p->hyper);
  if (!(mu0 > 0.0) || !isfinite(mu0))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: initial shear modulus must be > 0 (found %g Pa)",
                mu0);
  if (p->hyper.model == HFDEA_HYPER_GENT && !(p->hyper.Jm > 0.0))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: Gent Jm must be > 0 (found %g)", p->hyper.Jm);
  if (p->hyper.model == HFDEA_HYPER_ARRUDA_BOYCE && !(p->hyper.locking_stretch > 1.0))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: Arruda-Boyce locking_stretch must be > 1 (found "
                "%g)", p->hyper.locking_stretch);
  if (p->hyper.model == HFDEA_HYPER_OGDEN) {
    if (p->hyper.n_terms < 1 || p->hyper.n_terms > HFDEA_MAX_OGDEN_TERMS)
      HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: Ogden needs 1 to %d terms (found %d)",
                  HFDEA_MAX_OGDEN_TERMS, p->hyper.n_terms);
    for (int i = 0; i < p->hyper.n_terms; i++)
      if (!(p->hyper.mu_p[i] > 0.0) || !(p->hyper.alpha_p[i] != 0.0) ||
          !isfinite(p->hyper.alpha_p[i]))
        HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: Ogden term %d needs mu_p > 0 and alpha_p != 0 "
                    "(found %g Pa, %g)", i + 1, p->hyper.mu_p[i], p->hyper.alpha_p[i]);
  }
  if (p->sealed && !isfinite(p->sealed_a2lz))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: sealed_a2lz is not finite");
  return HFDEA_OK;
}

/* The loaded V = 0 state under axial force F: homogeneous uniaxial (any
 * isotropic W), then, for a sealed lumen whose volume differs from A², the
 * V = 0 equilibrium with that volume.  x receives the unknowns of `pb`. */
static int zero_voltage_state(const problem *pb, double F, double *x, int *iterations) {
  problem u;
  setup(&u, pb->p, UNK_LZ, 0);
  u.c = pb->p->A * pb->p->A; /* homogeneous: a² λz = A² */
  u.m = F;
  double xu[2] = {0.0, 0.0};
  evaluation ev;
  if (newton(&u, xu, &ev, iterations) != HFDEA_OK)
    HFDEA_ERROR(HFDEA_ERR_SOLVER,
                "long tube: no uniaxial equilibrium at 0 V under axial force %.6g N", F);
  if (pb->unk == UNK_A_LZ) {
    x[0] = -0.5 * xu[0]; /* a = A λz^(-1/2) */
    x[1] = xu[0];
    return HFDEA_OK;
  }
  /* sealed, force control */
  problem s = *pb;
  s.e = 0.0;
  s.m = F;
  x[0] = xu[0];
  x[1] = 0.0;
  if (newton(&s, x, &ev, iterations) != HFDEA_OK)
    HFDEA_ERROR(HFDEA_ERR_SOLVER,
                "long tube: no sealed-lumen equilibrium at 0 V under axial force %.6g N "
                "(a²λz = %.6g m²)",
                F, s.c);
  return HFDEA_OK;
}

static int solve_force(const hfdea_longtube_params *p, int charge, double e, double F,
                       const hfdea_longtube_state *guess, hfdea_longtube_state *out) {
  HFDEA_CALL(hfdea_longtube_check(p));
  if (!out) HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: NULL output state");
  if (!isfinite(e) || !isfinite(F))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: non-finite load (%g, %g N)", e, F);
  problem pb;
  setup(&pb, p, p->sealed ? UNK_LZ : UNK_A_LZ, charge);
  int iterations = 0, steps = 0;
  double x[2] = {0, 0}, e0 = 0.0, m0 = F;
  if (guess) {
    if (!(guess->a > 0.0) || !(guess->lambda_z > 0.0))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: guess has a = %g, lambda_z = %g", guess->a,
                  guess->lambda_z);
    if (p->sealed) {
      x[0] = log(guess->lambda_z);
    } else {
      x[0] = log(guess->a / p->A);
      x[1] = log(guess->lambda_z);
    }
    e0 = charge ? guess->charge_per_ref_length : guess->voltage;
    m0 = guess->axial_force;
    if (!isfinite(e0) || !isfinite(m0))
      HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: guess has a non-finite load");
  } else {
    HFDEA_CALL(zero_voltage_state(&pb, F, x, &iterations));
  }
  evaluation ev;
  HFDEA_CALL(follow_path(&pb, e0, m0, e, F, x, &ev, &iterations, &steps));
  fill_state(&pb, &ev, iterations, steps, out);
  return HFDEA_OK;
}

static int solve_length(const hfdea_longtube_params *p, int charge, double e, double lz,
                        const hfdea_longtube_state *guess, hfdea_longtube_state *out) {
  HFDEA_CALL(hfdea_longtube_check(p));
  if (!out) HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: NULL output state");
  if (!isfinite(e) || !(lz > 0.0) || !isfinite(lz))
    HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: bad load (%g, lambda_z = %g)", e, lz);
  problem pb;
  setup(&pb, p, p->sealed ? UNK_NONE : UNK_A, charge);
  int iterations = 0, steps = 0;
  double x[2] = {0, 0};
  evaluation ev;
  if (p->sealed) { /* explicit: a² = c/λz, P and F from (radial), (axial) */
    pb.e = e;
    pb.m = lz;
    if (evaluate(&pb, x, &ev) != HFDEA_OK)
      HFDEA_ERROR(HFDEA_ERR_SOLVER,
                  "long tube: sealed state at lambda_z = %.6g is outside the material's "
                  "domain (Gent or Arruda-Boyce locking)",
                  lz);
  } else {
    double e0 = 0.0, m0 = lz;
    if (guess) {
      if (!(guess->a > 0.0) || !(guess->lambda_z > 0.0))
        HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: guess has a = %g, lambda_z = %g", guess->a,
                    guess->lambda_z);
      x[0] = log(guess->a / p->A);
      e0 = charge ? guess->charge_per_ref_length : guess->voltage;
      m0 = guess->lambda_z;
      if (!isfinite(e0))
        HFDEA_ERROR(HFDEA_ERR_INPUT, "long tube: guess has a non-finite load");
    } else {
      x[0] = -0.5 * log(lz); /* the homogeneous 0 V state, exact */
    }
    HFDEA_CALL(follow_path(&pb, e0, m0, e, lz, x, &ev, &iterations, &steps));
  }
  fill_state(&pb, &ev, iterations, steps, out);
  return HFDEA_OK;
}

int hfdea_longtube_solve_force(const hfdea_longtube_params *p, double V, double F,
                               const hfdea_longtube_state *guess, hfdea_longtube_state *out) {
  HFDEA_CALL(solve_force(p, 0, V, F, guess, out));
  return HFDEA_OK;
}

int hfdea_longtube_solve_length(const hfdea_longtube_params *p, double V, double lambda_z,
                                const hfdea_longtube_state *guess, hfdea_longtube_state *out) {
  HFDEA_CALL(solve_length(p, 0, V, lambda_z, guess, out));
  return HFDEA_OK;
}

int hfdea_longtube_solve_force_charge(const hfdea_longtube_params *p, double Q, double F,
                                      const hfdea_longtube_state *guess,
                                      hfdea_longtube_state *out) {
  HFDEA_CALL(solve_force(p, 1, Q, F, guess, out));
  return HFDEA_OK;
}

int hfdea_longtube_solve_length_charge(const hfdea_longtube_params *p, double Q,
                                       double lambda_z, const hfdea_longtube_state *guess,
                                       hfdea_longtube_state *out) {
  HFDEA_CALL(solve_length(p, 1, Q, lambda_z, guess, out));
  return HFDEA_OK;
}
