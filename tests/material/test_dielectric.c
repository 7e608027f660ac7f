/* Debye term at a point (material/dielectric.c): the analytic derivatives of
 * the over-polarization energy Ψ_D and of the relaxed polarization against
 * central finite differences (each relative to its own largest entry, so the
 * terms' small entries are not hidden by a large one), at deformed states
 * with shear and field in both directions; the relaxed state (Ψ_D and both
 * its gradients zero); the nominal displacement of the whole enthalpy,
 * -∂/∂E0 [-(ε_s/2) f + Ψ_D] = ε∞ J C⁻¹E0 + P (ε∞ = ε_s - Δε); and the
 * undeformed 1-D form Ψ_D = (P - Δε E)²/(2Δε).  Also the static permittivity
 * ε_s = ε∞ + Σ Δε of a material. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "workdir.h"

enum { NV = HFDEA_PT_NVAR, NP = HFDEA_DEBYE_NP };
#define FD_STEP 1e-6
#define FD_RTOL 1e-7   /* central differences at step 1e-6: ~1e-10, round-off ~1e-10 */

static double max_abs(const double *v, int n) {
  double m = 0.0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(v[i]));
  return m;
}

static hfdea_debye_eval eval(double de, const double *x, const double *P) {
  hfdea_debye_eval e;
  memset(&e, 0, sizeof e);
  CHECK(hfdea_debye_point(de, x, P, 1, &e) == HFDEA_OK);
  return e;
}

/* The largest relative FD error of the gradient, Hessian, mixed block and
 * target derivative at (x0, P0). */
static double derivative_error(double de, const double *x0, const double *P0) {
  const hfdea_debye_eval e0 = eval(de, x0, P0);
  const double sg = fmax(max_abs(e0.dpsi, NV), max_abs(e0.dpsi_dP, NP));
  const double sh = max_abs(&e0.d2psi[0][0], NV * NV), sm = max_abs(&e0.d2psi_dxdP[0][0], NV * NP);
  const double st = max_abs(&e0.dtarget[0][0], NP * NV);
  double err = 0.0;
  for (int j = 0; j < NV + NP; j++) {
    double xp[NV], xm[NV], Pp[NP], Pm[NP];
    memcpy(xp, x0, sizeof xp);
    memcpy(xm, x0, sizeof xm);
    memcpy(Pp, P0, sizeof Pp);
    memcpy(Pm, P0, sizeof Pm);
    if (j < NV) {
      xp[j] += FD_STEP;
      xm[j] -= FD_STEP;
    } else {
      Pp[j - NV] += FD_STEP;
      Pm[j - NV] -= FD_STEP;
    }
    const hfdea_debye_eval ep = eval(de, xp, Pp), em = eval(de, xm, Pm);
    const double g = (ep.psi - em.psi) / (2 * FD_STEP);
    err = fmax(err, fabs(g - (j < NV ? e0.dpsi[j] : e0.dpsi_dP[j - NV])) / sg);
    for (int i = 0; i < NV; i++) {
      const double h = (ep.dpsi[i] - em.dpsi[i]) / (2 * FD_STEP);
      if (j < NV) err = fmax(err, fabs(h - e0.d2psi[i][j]) / sh);
      else err = fmax(err, fabs(h - e0.d2psi_dxdP[i][j - NV]) / sm);
    }
    for (int m = 0; m < NP && j < NV; m++) {
      const double t = (ep.target[m] - em.target[m]) / (2 * FD_STEP);
      err = fmax(err, fabs(t - e0.dtarget[m][j]) / st);
    }
  }
  return err;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  srand(4242u);
  const double de = 0.37;
  for (int trial = 0; trial < 20; trial++) {
    double x[NV], P[NP];
    for (int i = 0; i < NV; i++) x[i] = 0.3 * ((double)rand() / RAND_MAX - 0.5);
    x[HFDEA_PT_FRR] += 1.0;
    x[HFDEA_PT_FZZ] += 1.0;
    x[HFDEA_PT_FTT] += 1.0;
    x[HFDEA_PT_ER] *= 5.0;
    x[HFDEA_PT_EZ] *= 5.0;
    for (int m = 0; m < NP; m++) P[m] = (double)rand() / RAND_MAX - 0.5;
    const double err = derivative_error(de, x, P);
    if (trial < 3) printf("trial %d: largest relative FD error %.2e\n", trial, err);
    CHECKF(err < FD_RTOL, "trial %d: %.3e", trial, err);
    /* the relaxed state: no energy, no force, no charge, no drive */
    hfdea_debye_eval e = eval(de, x, P);
    double Pr[NP];
    CHECK(hfdea_debye_relaxed(de, x, Pr) == HFDEA_OK);
    CHECK_CLOSE(Pr[0], e.target[0], 1e-15);
    CHECK_CLOSE(Pr[1], e.target[1], 1e-15);
    const hfdea_debye_eval r = eval(de, x, Pr);
    CHECK(fabs(r.psi) < 1e-15);
    CHECK(max_abs(r.dpsi, NV) < 1e-14 && max_abs(r.dpsi_dP, NP) < 1e-14);
    /* D0 of the whole enthalpy: ε_s d - ∂Ψ_D/∂E0 = ε∞ d + P, d = target/Δε */
    for (int m = 0; m < NP; m++) {
      const double d = e.target[m] / de, eps_s = 2.5, eps_inf = eps_s - de;
      CHECK_CLOSE(eps_s * d - e.dpsi[HFDEA_PT_ER + m], eps_inf * d + P[m], 1e-13);
    }
  }
  /* undeformed, radial field: Ψ_D = (P - Δε E)²/(2Δε), target Δε E */
  const double x1[NV] = {1, 0, 0, 1, 1, 0.8, 0}, P1[NP] = {0.1, 0};
  const hfdea_debye_eval e1 = eval(de, x1, P1);
  CHECK_CLOSE(e1.psi, (0.1 - de * 0.8) * (0.1 - de * 0.8) / (2 * de), 1e-15);
  CHECK_CLOSE(e1.target[0], de * 0.8, 1e-15);
  CHECK_CLOSE(e1.dpsi_dP[0], (0.1 - de * 0.8) / de, 1e-14);
  /* an inverted point is refused for the integrator to cut its step */
  const double xi[NV] = {-1, 0, 0, 1, 1, 0, 0};
  hfdea_debye_eval ei;
  CHECK(hfdea_debye_point(de, xi, P1, 0, &ei) == HFDEA_RECOVERABLE_INVERTED);
  /* ε_s = ε∞ + Σ Δε */
  hfdea_material mat;
  memset(&mat, 0, sizeof mat);
  mat.relative_permittivity = 2.8;
  CHECK(hfdea_static_relative_permittivity(&mat) == 2.8);
  mat.n_debye = 2;
  mat.debye[0] = (hfdea_debye_term){1.2, 1e-3};
  mat.debye[1] = (hfdea_debye_term){0.5, 1.0};
  CHECK_CLOSE(hfdea_static_relative_permittivity(&mat), 4.5, 1e-15);
  CHECK_DONE();
}
