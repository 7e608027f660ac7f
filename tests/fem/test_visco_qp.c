/* A point's Maxwell branches done at once (hfdea_visco_qp) against the same
 * terms built branch by branch from the material point (hfdea_maxwell_point,
 * hfdea_cbar_inverse) and an explicit Bᵀ product written here: the residual,
 * the evolution residuals, K_uu and every branch's K_uA, K_Au, K_AA, on
 * deformations near J = 1 (the Newton root of J^(-1/3)) and far from it (the
 * cbrt fallback), with one, two and three branches.  C̄⁻¹ is also checked
 * against pow's J^(2/3), so a wrong root would fail here. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "fem/visco_qp.h"
#include "hfdea/status.h"
#include "workdir.h"

enum { NV = HFDEA_PT_NVAR, NA = HFDEA_SYM4_N, NLOC = 6, MAXB = 3 };

static unsigned next_(unsigned *state) {
  *state = *state * 1664525u + 1013904223u;
  return *state >> 8;
}
static double uniform(unsigned *s) { return (double)(next_(s) & 0xffff) / 65535.0 - 0.5; }

/* Sparse columns: each local dof moves two or three of the F entries. */
static void columns(unsigned *s, hfdea_bcol B[NLOC]) {
  for (int i = 0; i < NLOC; i++) {
    B[i].n = 2 + i % 2;
    for (int a = 0; a < B[i].n; a++) {
      B[i].var[a] = (i + 2 * a) % (HFDEA_PT_FTT + 1);
      B[i].coef[a] = 1.0 + uniform(s);
    }
  }
}

static double rel(double a, double b, double scale) { return fabs(a - b) / scale; }

/* Largest relative difference of the all-at-once terms from the per-branch
 * reference, for a deformation x. */
static double compare(const double x[NV], int nb, unsigned *s) {
  double G[MAXB], tau[MAXB], A[MAXB * NA];
  for (int k = 0; k < nb; k++) {
    G[k] = 0.2 + 0.1 * k;
    tau[k] = 0.5 * (k + 1);
    for (int m = 0; m < NA; m++) A[k * NA + m] = (m == HFDEA_SYM4_RZ ? 0.0 : 1.0) + 0.1 * uniform(s);
  }
  hfdea_bcol B[NLOC];
  columns(s, B);
  const double w = 0.7;
  double r[NLOC] = {0}, gA[MAXB * NA], K[NLOC * NLOC] = {0};
  double blocks[MAXB * HFDEA_VISCO_BLOCK(NLOC)];
  CHECK(hfdea_visco_qp(nb, G, tau, x, A, B, NLOC, w, r, gA, K, blocks) == HFDEA_OK);

  double r0[NLOC] = {0}, K0[NLOC * NLOC] = {0}, cinv[NA], dcinv[NA][NV];
  CHECK(hfdea_cbar_inverse(x, cinv, dcinv) == HFDEA_OK);
  double err = 0.0;
  for (int k = 0; k < nb; k++) {
    hfdea_maxwell_eval ev;
    CHECK(hfdea_maxwell_point(G[k], x, A + k * NA, 1, &ev) == HFDEA_OK);
    const double *blk = blocks + k * HFDEA_VISCO_BLOCK(NLOC);
    for (int i = 0; i < NLOC; i++) {
      for (int a = 0; a < B[i].n; a++) {
        r0[i] += w * B[i].coef[a] * ev.dpsi[B[i].var[a]];
        for (int j = 0; j < NLOC; j++)
          for (int b = 0; b < B[j].n; b++)
            K0[i * NLOC + j] += w * B[i].coef[a] * ev.d2psi[B[i].var[a]][B[j].var[b]] * B[j].coef[b];
      }
      for (int m = 0; m < NA; m++) {
        double uA = 0.0, Au = 0.0;
        for (int a = 0; a < B[i].n; a++) {
          uA += w * B[i].coef[a] * ev.d2psi_dA[B[i].var[a]][m];
          Au -= dcinv[m][B[i].var[a]] * B[i].coef[a] / tau[k];
        }
        err = fmax(err, rel(blk[i * NA + m], uA, 1.0));
        err = fmax(err, rel(blk[NLOC * NA + m * NLOC + i], Au, 1.0));
      }
    }
    for (int m = 0; m < NA; m++) {
      err = fmax(err, rel(gA[k * NA + m], (A[k * NA + m] - cinv[m]) / tau[k], 1.0));
      CHECK(blk[2 * NLOC * NA + m] == 1.0 / tau[k]);
    }
  }
  for (int i = 0; i < NLOC; i++) err = fmax(err, rel(r[i], r0[i], 1.0));
  for (int i = 0; i < NLOC * NLOC; i++) err = fmax(err, rel(K[i], K0[i], 1.0));

  /* C̄⁻¹_θθ = J^(2/3) / t², with pow's root */
  const double J = x[HFDEA_PT_FTT] * (x[HFDEA_PT_FRR] * x[HFDEA_PT_FZZ] -
                                      x[HFDEA_PT_FRZ] * x[HFDEA_PT_FZR]);
  const double t = x[HFDEA_PT_FTT];
  err = fmax(err, rel(cinv[HFDEA_SYM4_TT], pow(J, 2.0 / 3.0) / (t * t), 1.0));

  /* the overstress alone (g_A NULL) is the same residual */
  double r1[NLOC] = {0};
  CHECK(hfdea_visco_qp(nb, G, tau, x, A, B, NLOC, w, r1, NULL, NULL, NULL) == HFDEA_OK);
  for (int i = 0; i < NLOC; i++) CHECK(r1[i] == r[i]);
  return err;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  unsigned s = 12345u;
  /* F near the identity (|J - 1| < 0.1: the Newton root), then a compressed
   * and a stretched point (J 0.7 and 1.5: the cbrt fallback) */
  const double spread[] = {1e-3, 0.02, 0.3};
  const double volume[] = {1.004, 0.97, 0.7, 1.5};
  for (int c = 0; c < 4; c++)
    for (int nb = 1; nb <= MAXB; nb++) {
      double x[NV] = {0};
      const double d = spread[c < 3 ? c : 2], v = volume[c];
      x[HFDEA_PT_FRR] = 1.0 + d * uniform(&s);
      x[HFDEA_PT_FZZ] = 1.0 + d * uniform(&s);
      x[HFDEA_PT_FRZ] = d * uniform(&s);
      x[HFDEA_PT_FZR] = d * uniform(&s);
      x[HFDEA_PT_FTT] = v / (x[HFDEA_PT_FRR] * x[HFDEA_PT_FZZ] - x[HFDEA_PT_FRZ] * x[HFDEA_PT_FZR]);
      x[HFDEA_PT_ER] = 0.3; /* the field does not enter */
      const double err = compare(x, nb, &s);
      printf("case %d, %d branches: max relative difference %.3g\n", c, nb, err);
      CHECK(err < 1e-13);
    }
  /* an inverted point is refused, not evaluated */
  double x[NV] = {0}, G = 1.0, tau = 1.0, A[NA] = {1, 1, 0, 1}, r[NLOC] = {0};
  x[HFDEA_PT_FRR] = x[HFDEA_PT_FZZ] = 1.0;
  x[HFDEA_PT_FTT] = -1.0;
  hfdea_bcol B[NLOC];
  columns(&s, B);
  CHECK(hfdea_visco_qp(1, &G, &tau, x, A, B, NLOC, 1.0, r, NULL, NULL, NULL) ==
        HFDEA_RECOVERABLE_INVERTED);
  CHECK_DONE();
}
