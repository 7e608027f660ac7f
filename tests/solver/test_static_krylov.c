/* The static solver's Newton–Krylov on kept factors (solver/static_krylov.h)
 * and the static study's use of it on the held, clamped fiber.
 * What must hold:
 *   - GMRES right-preconditioned by P on a linear residual A x - b with
 *     P⁻¹A = I + a rank-2 matrix reaches any accuracy in 3 iterations (its
 *     minimal polynomial has degree 3), the step solving A d = -r there to
 *     the directional differences' accuracy;
 *   - a capacitance probe under another control (the held length after the
 *     hanging reference) returns to the accepted state bit for bit;
 *   - the held, clamped staircase (4 x 24, 0 .. 2 kV in 250 V) costs one
 *     analysis, one factorization and at most one refactorization (measured
 *     none; the modified Newton it replaces: 2 refactorizations, 53
 *     iterations, 3-5 per level), at most 2 Newton steps per level, and at
 *     most MAX_KRYLOV Krylov iterations in all (measured 50);
 *   - its strains are exact Newton's: those of the same staircase solved
 *     with the polish (exact Newton steps to a residual of 1e-16) agree to
 *     STRAIN_AGREEMENT (measured 7.7e-14): the convergence test is unchanged,
 *     only the way to it. */
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>

#include "check.h"
#include "equilibrium/equilibrium.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "solver/static_krylov.h"
#include "workdir.h"

enum { N = 50, N_LEVELS = 9, MAX_NEWTON_PER_LEVEL = 2, MAX_KRYLOV = 60 };
#define STEP_ACCURACY 1e-6     /* the differences' relative error is ~1e-8 */
#define STRAIN_AGREEMENT 1e-10 /* absolute, strains of order 1e-2 */

/* ---- GMRES on A = D + u1 v1ᵀ + u2 v2ᵀ, preconditioned by D ---------------- */

typedef struct linear_problem {
  double d[N], u[2][N], v[2][N], b[N];
} linear_problem;

static void apply_a(const linear_problem *p, const double *x, double *y) {
  double dot[2] = {0.0, 0.0};
  for (int i = 0; i < N; i++)
    for (int k = 0; k < 2; k++) dot[k] += p->v[k][i] * x[i];
  for (int i = 0; i < N; i++) y[i] = p->d[i] * x[i] + p->u[0][i] * dot[0] + p->u[1][i] * dot[1];
}

static int lin_residual(void *user, N_Vector x, N_Vector r) {
  const linear_problem *p = user;
  double *rv = N_VGetArrayPointer(r);
  apply_a(p, N_VGetArrayPointer(x), rv);
  for (int i = 0; i < N; i++) rv[i] -= p->b[i];
  return 0;
}

static int lin_precondition(void *user, N_Vector v, N_Vector z) {
  const linear_problem *p = user;
  const double *vv = N_VGetArrayPointer(v);
  double *zv = N_VGetArrayPointer(z);
  for (int i = 0; i < N; i++) zv[i] = vv[i] / p->d[i];
  return 0;
}

static void gmres_rank2(void) {
  linear_problem p;
  for (int i = 0; i < N; i++) { /* fixed, well-conditioned data */
    p.d[i] = 1.0 + 0.1 * i;
    p.u[0][i] = sin(0.3 * i + 0.1);
    p.v[0][i] = cos(0.7 * i);
    p.u[1][i] = 0.05 * (i % 7) - 0.1;
    p.v[1][i] = 1.0 / (1.0 + i);
    p.b[i] = 1.0 + 0.01 * i * i;
  }
  SUNContext ctx = NULL;
  CHECK(SUNContext_Create(NULL, &ctx) == 0);
  N_Vector x = N_VNew_Serial(N, ctx), r = N_VClone(x), d = N_VClone(x), w = N_VClone(x);
  N_VConst(1.0, w);
  for (int i = 0; i < N; i++) N_VGetArrayPointer(x)[i] = 0.2 * cos(i);
  hfdea_nk *k = NULL;
  CHECK(hfdea_nk_create(x, 10, &k) == HFDEA_OK);
  const hfdea_nk_ops ops = {.user = &p, .residual = lin_residual, .precondition = lin_precondition};
  lin_residual(&p, x, r);
  const double r0 = sqrt(N_VDotProd(r, r));
  int its = 0;
  double ratio = 1.0;
  CHECK(hfdea_nk_step(k, &ops, x, r, w, STEP_ACCURACY, d, &its, &ratio) == 0);
  /* the true linear residual of the step */
  N_VLinearSum(1.0, x, 1.0, d, x);
  lin_residual(&p, x, r);
  const double r1 = sqrt(N_VDotProd(r, r));
  printf("GMRES, P^-1 A = I + rank 2: %d iterations, estimated ratio %.2e, true %.2e\n", its,
         ratio, r1 / r0);
  CHECK(its <= 3);
  CHECK(r1 / r0 < STEP_ACCURACY);
  hfdea_nk_free(&k);
  N_VDestroy(x);
  N_VDestroy(r);
  N_VDestroy(d);
  N_VDestroy(w);
  SUNContext_Free(&ctx);
}

/* ---- the held, clamped fiber --------------------------------------------- */

static void held_fiber(hfdea_scenario *s) {
  fixture_fiber1(s);
  s->mesh.radial_elements = 4;
  s->mesh.axial_elements = 24;
  s->ends.top = s->ends.bottom = HFDEA_END_CLAMPED;
  s->load.prestretch = 1.1248;
  s->load.prestretch_given = 1;
  s->load.fixed_length = 1;
}

/* The probe under the held length returns to the hanging reference's bits. */
static void probe_returns_exactly(void) {
  hfdea_scenario s;
  held_fiber(&s);
  hfdea_equilibrium *eq = NULL;
  CHECK(hfdea_equilibrium_create(&s, &eq) == HFDEA_OK);
  if (!eq) return;
  hfdea_equilibrium_set_polish(eq, 0);
  hfdea_control c0 = {.length = s.geometry.length, .length_control = 1};
  hfdea_path p = {.from = c0, .to = c0};
  p.to.length = s.load.prestretch * s.geometry.length;
  hfdea_observables o;
  double good, bad;
  CHECK(hfdea_follow(eq, &p, &o, &good, &bad, NULL, 0) == HFDEA_OK);
  /* the hanging reference (force control), as hfdea_loaded_reference has it */
  hfdea_control hang = {.length = s.geometry.length, .hanging_mass = o.hold_force / s.load.gravity};
  hfdea_path ph = {.from = hang, .to = hang};
  CHECK(hfdea_follow(eq, &ph, &o, &good, &bad, NULL, 0) == HFDEA_OK);
  const hfdea_index n = hfdea_equilibrium_model(eq)->n;
  double *x = malloc(sizeof(double) * (size_t)n);
  if (!x) return;
  memcpy(x, hfdea_equilibrium_state(eq), sizeof(double) * (size_t)n);
  /* the probe under the held length: another control than the accepted one */
  hfdea_control held = p.to;
  double C = 0.0;
  held.length = o.length;
  CHECK(hfdea_capacitance(eq, &held, &o, &C) == HFDEA_OK);
  CHECK(C > 0.0);
  CHECK(memcmp(x, hfdea_equilibrium_state(eq), sizeof(double) * (size_t)n) == 0);
  free(x);
  hfdea_equilibrium_free(&eq);
}

/* The staircase from the held reference; strains per level into e, the
 * Newton steps per level into steps. */
static void staircase(int polish, double e[N_LEVELS][4], long steps[N_LEVELS],
                      hfdea_equilibrium_stats *st) {
  hfdea_scenario s;
  held_fiber(&s);
  hfdea_equilibrium *eq = NULL;
  hfdea_reference ref;
  CHECK(hfdea_equilibrium_create(&s, &eq) == HFDEA_OK);
  if (!eq) return;
  hfdea_equilibrium_set_polish(eq, polish);
  CHECK(hfdea_loaded_reference(eq, &s, &ref) == HFDEA_OK);
  hfdea_equilibrium_stats a, b;
  hfdea_equilibrium_get_stats(eq, &a);
  for (int k = 0; k < N_LEVELS; k++) {
    hfdea_control c = ref.control;
    c.voltage = 250.0 * k;
    hfdea_observables o;
    CHECK(hfdea_equilibrium_solve(eq, &c, &o) == HFDEA_OK);
    hfdea_strains(&ref.obs, &o, e[k]);
    hfdea_equilibrium_get_stats(eq, &b);
    steps[k] = b.newton_iterations - a.newton_iterations;
    a = b;
  }
  *st = b;
  hfdea_equilibrium_free(&eq);
}

static void held_staircase(void) {
  double e_nk[N_LEVELS][4], e_exact[N_LEVELS][4];
  long steps[N_LEVELS], steps_exact[N_LEVELS];
  hfdea_equilibrium_stats st, st_exact;
  staircase(0, e_nk, steps, &st);
  staircase(1, e_exact, steps_exact, &st_exact);
  double worst = 0.0;
  long most = 0;
  printf("held clamped 4x24, Newton steps per level:");
  for (int k = 0; k < N_LEVELS; k++) {
    printf(" %ld", steps[k]);
    most = steps[k] > most ? steps[k] : most;
    for (int q = 0; q < 4; q++) worst = fmax(worst, fabs(e_nk[k][q] - e_exact[k][q]));
  }
  printf("\n  %ld Krylov iterations, KLU: %ld analysis, %ld factorization, %ld "
         "refactorizations, %ld solves; strains against exact Newton's within %.2e (inner "
         "radial strain at 2 kV %.6e)\n",
         st.krylov_iterations, st.klu.analyses, st.klu.factorizations, st.klu.refactorizations,
         st.klu.solves, worst, e_nk[N_LEVELS - 1][1]);
  CHECK(st.klu.analyses == 1 && st.klu.factorizations == 1 && st.klu.refactorizations <= 1);
  CHECK(most <= MAX_NEWTON_PER_LEVEL);
  CHECK(st.krylov_iterations > 0 && st.krylov_iterations <= MAX_KRYLOV);
  CHECK(worst < STRAIN_AGREEMENT);
  CHECK(fabs(e_nk[N_LEVELS - 1][1]) > 1e-2); /* the wall did respond */
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  gmres_rank2();
  probe_returns_exactly();
  held_staircase();
  CHECK_DONE();
}
