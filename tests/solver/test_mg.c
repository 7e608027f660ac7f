/* The multigrid preconditioner prototype of bench/mg (issue 16), piece by
 * piece, on the axisymmetric model's layout and Jacobian.
 * What must hold:
 *   - the prolongation reproduces, at every free fine dof, a coarse field
 *     that is quadratic in Z for u_r, u_z, φ and linear in Z for the
 *     pressure, on a graded mesh (the interpolation is in the nodes'
 *     reference Z), with the tied w and V_e mapped to themselves and the
 *     eliminated dofs read as zero: sliding, clamped and partial coverage
 *     (mutations caught: the pressure injected instead of interpolated, the
 *     Q2 weights of two rows instead of three; not caught, as it cannot be:
 *     a stencil of three other rows, which reproduces a quadratic as well);
 *   - each coarse operator equals Pᵀ A P formed densely from the finer
 *     level's operator and P, every entry (none outside its pattern;
 *     mutation caught: the product's accumulator overwritten, not summed);
 *   - GMRES right-preconditioned by the V-cycle on 2 x 128 elements
 *     reaches a true relative residual of 1e-10 and KLU's answer to within
 *     the conditioning, in at most MAX_ITS iterations (measured 19-23;
 *     mutations caught: the coarse correction left out, 40 iterations reach
 *     only 2e-2; the Q2 weights of two rows, 40 reach 8e-7);
 *   - optimal order across the wall: on 64 element rows, 2, 4, 8 and 16
 *     radial elements take the same iterations to 1e-6, within SPREAD
 *     (measured 17 each; mutation caught: point relaxation inside the
 *     strips instead of their line solves, no convergence in 40). */
#include <klu.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "mg.h"
#include "model/model.h"
#include "workdir.h"

enum { MAX_ITS = 40, RESTART = 40, SPREAD = 2, MAX_LOOSE_ITS = 20 };
#define EXACT 1e-12         /* relative: interpolation and products in round-off */
#define TIGHT 1e-10         /* GMRES's relative residual */
#define LOOSE 1e-6          /* ... for the iteration counts across the wall */
#define AGREE 1e-6          /* the answer against KLU's, relative max-norm */
#define LOADED_VOLTS 1500.0 /* the tube start's potential: coupling in the Jacobian */

typedef enum { SLIDING, CLAMPED, PARTIAL } ends_case;

static void held_fiber(hfdea_scenario *s, int nr, int nz, double grading, ends_case e) {
  fixture_fiber1(s);
  s->mesh.radial_elements = nr;
  s->mesh.axial_elements = nz;
  s->mesh.axial_grading = grading;
  s->material.relative_permittivity = 4.7; /* bench/peer/fiber1-held.yaml's wall */
  s->material.bulk_modulus = 1e4 * 2.0 * (64.5e3 + 17.3e3);
  if (e == CLAMPED) s->ends.top = s->ends.bottom = HFDEA_END_CLAMPED;
  if (e == PARTIAL) {
    s->electrodes.outer_coverage[0] = 0.2;
    s->electrodes.outer_coverage[1] = 0.8;
  }
  s->load.prestretch = 1.1248;
  s->load.prestretch_given = 1;
  s->load.fixed_length = 1;
}

/* The fields: u_r = (1 + i) q1(Z) (clamped: (1 + i) Z (L - Z)), u_z = (L - Z)(w/L + c i Z) (w at
 * the bottom, 0 at the top), φ = (1 - i/I) V_e + i (I - i) q2(Z) (V_e on the bore, 0 on the outer
 * surface), p = (1 + i)(a + b Z): each quadratic (pressure linear) in Z at every i and consistent
 * with the ties and the eliminations. */
static double field(ends_case e, int q, int i, int I, double Z, double L) {
  const double w = 0.3, ve = -0.7;
  switch (q) {
    case 0:
      return (1.0 + i) * (e == CLAMPED ? 0.01 * Z * (L - Z) : 0.2 + 0.5 * Z - 0.03 * Z * Z);
    case 1:
      return (L - Z) * (w / L + 0.01 * i * Z);
    case 2:
      return (1.0 - (double)i / I) * ve + i * (I - i) * (0.1 - 0.02 * Z + 0.004 * Z * Z);
    default:
      return (1.0 + i) * (1.5 - 0.25 * Z);
  }
}

static void prolongation_reproduces(ends_case e) {
  hfdea_scenario s;
  held_fiber(&s, 3, 8, 0.5, e);
  hfdea_model *m = NULL;
  CHECK(hfdea_model_create(&s, &m) == HFDEA_OK);
  mg_layout f = {0}, c = {0};
  mg_csr P = {0};
  CHECK(mg_layout_from_model(m, &f) == HFDEA_OK);
  CHECK(mg_coarsen(&f, &c, 1, &P) == 0);
  CHECK(P.n == f.n && P.m == c.n && c.nz == 4);
  const int I = f.nodes_r - 1;
  const double L = f.Z[f.nodes_r * (f.nodes_z - 1)];
  double *xc = calloc((size_t)c.n, sizeof(double)), *xf = calloc((size_t)f.n, sizeof(double));
  for (int nd = 0; nd < c.nodes_r * c.nodes_z; nd++)
    for (int q = 0; q < 4; q++)
      if (c.dof[nd][q] >= 0) xc[c.dof[nd][q]] = field(e, q, nd % c.nodes_r, I, c.Z[nd], L);
  mg_csr_apply(&P, xc, xf);
  double err = 0.0;
  int checked = 0;
  for (int nd = 0; nd < f.nodes_r * f.nodes_z; nd++)
    for (int q = 0; q < 4; q++)
      if (f.dof[nd][q] >= 0) {
        const double want = field(e, q, nd % f.nodes_r, I, f.Z[nd], L);
        err = fmax(err, fabs(xf[f.dof[nd][q]] - want) / (1.0 + fabs(want)));
        checked++;
      }
  CHECKF(err <= EXACT, "ends case %d: P x_c misses the field by %.3g", (int)e, err);
  CHECK(checked > f.n / 2);
  free(xc);
  free(xf);
  mg_csr_free(&P);
  mg_layout_free(&c);
  mg_layout_free(&f);
  hfdea_model_free(&m);
}

/* The model's Jacobian at the long tube's start (LOADED_VOLTS on the bore)
 * in CSR, and the model's layout. */
static void held_jacobian(ends_case e, int nr, int nz, mg_csr *a, mg_layout *lay) {
  hfdea_scenario s;
  held_fiber(&s, nr, nz, 1.0, e);
  hfdea_model *m = NULL;
  CHECK(hfdea_model_create(&s, &m) == HFDEA_OK);
  const hfdea_control ctl = {
      .length_control = 1, .length = 1.1248 * s.geometry.length, .voltage = LOADED_VOLTS};
  m->ops->set_control(m, &ctl);
  double *x = calloc((size_t)m->n, sizeof(double)), *v = malloc(sizeof(double) * (size_t)m->nnz);
  hfdea_index *cp = malloc(sizeof(hfdea_index) * (size_t)(m->n + 1));
  hfdea_index *ri = malloc(sizeof(hfdea_index) * (size_t)m->nnz);
  m->ops->tube_state(m, 1.1248, s.geometry.inner_radius / sqrt(1.1248), LOADED_VOLTS, x);
  CHECK(m->ops->jacobian(m, x, cp, ri, v) == HFDEA_OK);
  mg_csr t = {.n = (int)m->n, .m = (int)m->n, .x = v}; /* CSC of A = CSR of Aᵀ */
  t.p = malloc(sizeof(int) * (size_t)(m->n + 1));
  t.j = malloc(sizeof(int) * (size_t)m->nnz);
  for (hfdea_index j = 0; j <= m->n; j++) t.p[j] = (int)cp[j];
  for (hfdea_index k = 0; k < m->nnz; k++) t.j[k] = (int)ri[k];
  CHECK(mg_csr_transpose(&t, a) == 0);
  CHECK(mg_layout_from_model(m, lay) == HFDEA_OK);
  mg_csr_free(&t);
  free(cp);
  free(ri);
  free(x);
  hfdea_model_free(&m);
}

static double *dense(const mg_csr *a) {
  double *d = calloc((size_t)a->n * (size_t)a->m, sizeof(double));
  for (int i = 0; i < a->n; i++)
    for (int k = a->p[i]; k < a->p[i + 1]; k++) d[(size_t)i * a->m + a->j[k]] += a->x[k];
  return d;
}

static void galerkin_is_dense_product(void) {
  mg_csr a = {0};
  mg_layout lay = {0};
  held_jacobian(CLAMPED, 2, 8, &a, &lay);
  const mg_options opt = {.min_rows = 1, .max_levels = 8, .sweeps = 1};
  mg_hierarchy *h = NULL;
  CHECK(mg_create(&lay, &a, &opt, &h) == HFDEA_OK);
  CHECK(mg_setup_numeric(h, a.x) == HFDEA_OK);
  mg_stats st;
  mg_get_stats(h, &st);
  CHECKF(st.levels == 4, "levels %d (8, 4, 2, 1 element rows)", st.levels);
  for (int l = 0; l + 1 < st.levels; l++) {
    const mg_csr *A = mg_level_operator(h, l), *P = mg_level_prolongation(h, l);
    const mg_csr *Ac = mg_level_operator(h, l + 1);
    const int nf = A->n, nc = P->m;
    double *Ad = dense(A), *Pd = dense(P), *Cd = dense(Ac),
           *AP = calloc((size_t)nf * nc, sizeof(double));
    for (int i = 0; i < nf; i++)
      for (int k = 0; k < nf; k++)
        if (Ad[(size_t)i * nf + k] != 0.0)
          for (int j = 0; j < nc; j++)
            AP[(size_t)i * nc + j] += Ad[(size_t)i * nf + k] * Pd[(size_t)k * nc + j];
    double err = 0.0, big = 0.0;
    for (int i = 0; i < nc; i++)
      for (int j = 0; j < nc; j++) {
        double s = 0.0;
        for (int k = 0; k < nf; k++) s += Pd[(size_t)k * nc + i] * AP[(size_t)k * nc + j];
        err = fmax(err, fabs(s - Cd[(size_t)i * nc + j]));
        big = fmax(big, fabs(s));
      }
    CHECKF(Ac->n == nc && err <= EXACT * big, "level %d: |PᵀAP - A_c| = %.3g of %.3g", l + 1, err,
           big);
    free(Ad);
    free(Pd);
    free(Cd);
    free(AP);
  }
  mg_free(&h);
  mg_layout_free(&lay);
  mg_csr_free(&a);
}

static void gmres_solves(ends_case e) {
  mg_csr a = {0};
  mg_layout lay = {0};
  held_jacobian(e, 2, 128, &a, &lay);
  const mg_options opt = {.min_rows = 4, .max_levels = 8, .sweeps = 1};
  mg_hierarchy *h = NULL;
  CHECK(mg_create(&lay, &a, &opt, &h) == HFDEA_OK);
  CHECK(mg_setup_numeric(h, a.x) == HFDEA_OK);
  const int n = a.n;
  double *b = malloc(sizeof(double) * (size_t)n), *x = malloc(sizeof(double) * (size_t)n);
  double *xk = malloc(sizeof(double) * (size_t)n), *r = malloc(sizeof(double) * (size_t)n);
  for (int i = 0; i < n; i++) b[i] = sin(0.37 * i) + 1.5;
  int its = 0;
  double res = 1.0;
  CHECK(mg_gmres(h, b, x, RESTART, TIGHT, MAX_ITS, &its, &res, NULL) == 0);
  mg_csr_residual(&a, x, b, r); /* the true residual, apart from GMRES */
  double rn = 0.0, bn = 0.0;
  for (int i = 0; i < n; i++) {
    rn += r[i] * r[i];
    bn += b[i] * b[i];
  }
  CHECKF(sqrt(rn / bn) <= TIGHT && its <= MAX_ITS, "ends %d: %d its, residual %.3g", (int)e, its,
         sqrt(rn / bn));
  klu_common c; /* KLU on the CSR read as CSC (Aᵀ), so klu_tsolve */
  klu_defaults(&c);
  klu_symbolic *S = klu_analyze(n, a.p, a.j, &c);
  klu_numeric *N = klu_factor(a.p, a.j, a.x, S, &c);
  memcpy(xk, b, sizeof(double) * (size_t)n);
  CHECK(N && klu_tsolve(S, N, n, 1, xk, &c));
  double dx = 0.0, xm = 0.0;
  for (int i = 0; i < n; i++) {
    dx = fmax(dx, fabs(x[i] - xk[i]));
    xm = fmax(xm, fabs(xk[i]));
  }
  CHECKF(dx <= AGREE * xm, "ends %d: |x - x_KLU| = %.3g of %.3g", (int)e, dx, xm);
  printf("ends case %d, 2x128 (%d unknowns): %d GMRES its to %.1e, |x - x_KLU|/|x| = %.2e\n",
         (int)e, n, its, res, dx / xm);
  klu_free_numeric(&N, &c);
  klu_free_symbolic(&S, &c);
  free(b);
  free(x);
  free(xk);
  free(r);
  mg_free(&h);
  mg_layout_free(&lay);
  mg_csr_free(&a);
}

/* Optimal order across the wall: on 64 element rows, 2 to 16 radial elements
 * take the same GMRES iterations to 1e-6 (measured 17 each); a smoother
 * that did not solve the radial lines exactly would need more as the wall
 * is refined. */
static void iterations_bounded_across_wall(void) {
  int lo = 1 << 30, hi = 0;
  for (int nr = 2; nr <= 16; nr *= 2) {
    mg_csr a = {0};
    mg_layout lay = {0};
    held_jacobian(CLAMPED, nr, 64, &a, &lay);
    const mg_options opt = {.min_rows = 4, .max_levels = 8, .sweeps = 1};
    mg_hierarchy *h = NULL;
    CHECK(mg_create(&lay, &a, &opt, &h) == HFDEA_OK);
    CHECK(mg_setup_numeric(h, a.x) == HFDEA_OK);
    double *b = malloc(sizeof(double) * (size_t)a.n), *x = malloc(sizeof(double) * (size_t)a.n);
    for (int i = 0; i < a.n; i++) b[i] = sin(0.37 * i) + 1.5;
    int its = 0;
    double res = 1.0;
    CHECK(mg_gmres(h, b, x, RESTART, LOOSE, MAX_ITS, &its, &res, NULL) == 0);
    printf("clamped %dx64: %d GMRES its to %.1e\n", nr, its, res);
    lo = its < lo ? its : lo;
    hi = its > hi ? its : hi;
    free(b);
    free(x);
    mg_free(&h);
    mg_layout_free(&lay);
    mg_csr_free(&a);
  }
  CHECKF(hi - lo <= SPREAD && hi <= MAX_LOOSE_ITS, "iterations %d .. %d across the wall", lo, hi);
}

/* The layout accessor refuses a model without the axisymmetric mesh. */
static void layout_refuses_long_fiber(void) {
  hfdea_scenario s;
  fixture_long_fiber1(&s);
  hfdea_model *m = NULL;
  CHECK(hfdea_model_create(&s, &m) == HFDEA_OK);
  hfdea_axi_layout v;
  CHECK(hfdea_model_axisymmetric_layout(m, &v) == HFDEA_ERR_UNSUPPORTED);
  hfdea_model_free(&m);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  layout_refuses_long_fiber();
  for (int e = SLIDING; e <= PARTIAL; e++) prolongation_reproduces((ends_case)e);
  galerkin_is_dense_product();
  for (int e = SLIDING; e <= PARTIAL; e++) gmres_solves((ends_case)e);
  iterations_bounded_across_wall();
  CHECK_DONE();
}
