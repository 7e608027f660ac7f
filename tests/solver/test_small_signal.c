/* The small-signal solves of a DAE alone (solver/dae.h, solver/small_signal.h:
 * no integrator, no study) against static equilibria found independently by
 * KINSOL.  As ω -> 0 the response is quasi-static: with
 * V_s = V0 + a sin ωt the outputs follow o(V_s(t)) of the equilibria, so
 *   harmonic 1:  O1(0) = a o'(V0)
 *   harmonic 2:  O2(0) = -(i/4) a² o''(V0)   (½ o'' a² sin² = ¼ o'' a² (1 - cos 2ωt))
 * with o' and o'' central differences of the electrode charge and the
 * fiber's length over equilibria at V0 ± δ.  Both FEM models, elastic, with
 * two Maxwell branches (relaxed at ω = 0: the equilibrium's material) and
 * with two Debye terms (ε_s at ω = 0, the equilibrium's permittivity): the
 * internal variables' entries of J0 and the second-order forcing from the
 * Jacobian's differences are all in the comparison.  A sign or factor error
 * in J0, ∂F/∂V, the outputs' differences or the 2f forcing shows as an O(1)
 * mismatch.  Measured: harmonic 1 within 6.4e-8, harmonic 2 within 2.7e-5
 * (the second difference's own truncation). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "dae_state.h"
#include "equilibrium/equilibrium.h"
#include "hfdea/status.h"
#include "model/model_impl.h"
#include "solver/dae.h"
#include "solver/small_signal.h"
#include "workdir.h"

#define V0 1000.0          /* V, the bias                                      */
#define AMPLITUDE 50.0     /* V                                                */
#define DELTA1 1.0         /* V, step of o' (truncation ~ (δ/V0)² ~ 1e-6)      */
#define DELTA2 20.0        /* V, step of o'' (truncation ~ (δ/V0)² ~ 4e-4)     */
enum { N_OUTPUTS = 2 };    /* charge (C), length (m) */

typedef struct outputs_ctx {
  hfdea_dae *dae;
} outputs_ctx;

static int outputs(void *ctx, const double *y, double *out) {
  const outputs_ctx *c = ctx;
  hfdea_observables o;
  HFDEA_CALL(hfdea_dae_observe_state(c->dae, V0, y, &o));
  out[0] = o.charge;
  out[1] = o.length;
  return HFDEA_OK;
}

static double held(void *ctx, double t) {
  (void)t;
  return *(const double *)ctx;
}

/* Charge and length of the equilibrium at V (from the accepted state). */
static int static_outputs(hfdea_equilibrium *eq, const hfdea_control *c0, double V,
                          double out[N_OUTPUTS]) {
  hfdea_control c = *c0;
  c.voltage = V;
  hfdea_observables o;
  HFDEA_CALL(hfdea_equilibrium_probe(eq, &c, &o));
  out[0] = o.charge;
  out[1] = o.length;
  return HFDEA_OK;
}

/* One case: the errors of harmonics 1 and 2 relative to the static ones. */
static int run_case(const hfdea_scenario *s, double *err1, double *err2) {
  hfdea_equilibrium *eq = NULL;
  hfdea_reference ref;
  HFDEA_CALL(hfdea_equilibrium_create(s, &eq));
  HFDEA_CALL(hfdea_loaded_reference(eq, s, &ref));
  hfdea_control c0 = ref.control;
  hfdea_path p = {.from = c0, .to = c0};
  p.to.voltage = V0;
  double s_good, s_bad;
  hfdea_observables o0;
  HFDEA_CALL(hfdea_follow(eq, &p, &o0, &s_good, &s_bad, NULL, 0));
  c0.voltage = V0;
  double op1[N_OUTPUTS], om1[N_OUTPUTS], op2[N_OUTPUTS], om2[N_OUTPUTS], mid[N_OUTPUTS];
  HFDEA_CALL(static_outputs(eq, &c0, V0, mid));
  HFDEA_CALL(static_outputs(eq, &c0, V0 + DELTA1, op1));
  HFDEA_CALL(static_outputs(eq, &c0, V0 - DELTA1, om1));
  HFDEA_CALL(static_outputs(eq, &c0, V0 + DELTA2, op2));
  HFDEA_CALL(static_outputs(eq, &c0, V0 - DELTA2, om2));
  hfdea_model *m = hfdea_equilibrium_model(eq);
  double V = V0;
  const hfdea_transient_params prm = {.control = c0, .source = held, .source_ctx = &V};
  outputs_ctx ctx = {0};
  hfdea_small_signal *ss = NULL;
  HFDEA_CALL(hfdea_dae_create(m, hfdea_equilibrium_state(eq), &prm, &ctx.dae));
  int rc = hfdea_small_signal_create(ctx.dae, hfdea_equilibrium_state(eq), V0, AMPLITUDE,
                                     N_OUTPUTS, outputs, &ctx, &ss);
  double complex o1[N_OUTPUTS], o2[N_OUTPUTS];
  if (rc == HFDEA_OK) rc = hfdea_small_signal_at(ss, 0.0, o1, o2);
  *err1 = *err2 = 0.0;
  for (int k = 0; k < N_OUTPUTS && rc == HFDEA_OK; k++) {
    const double d1 = AMPLITUDE * (op1[k] - om1[k]) / (2.0 * DELTA1);
    const double d2 = -0.25 * AMPLITUDE * AMPLITUDE * (op2[k] - 2.0 * mid[k] + om2[k]) /
                      (DELTA2 * DELTA2);
    /* O2 is purely imaginary and O1 purely real at ω = 0 */
    *err1 = fmax(*err1, cabs(o1[k] - d1) / fabs(d1));
    *err2 = fmax(*err2, cabs(o2[k] - I * d2) / fabs(d2));
    printf("  output %d: O1 %.9e%+.2ei (static %.9e), O2 %.2e%+.9ei (static %.9ei)\n", k,
           creal(o1[k]), cimag(o1[k]), d1, creal(o2[k]), cimag(o2[k]), d2);
  }
  hfdea_small_signal_free(&ss);
  hfdea_dae_free(&ctx.dae);
  hfdea_equilibrium_free(&eq);
  return rc;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  for (int model = 0; model < 2; model++)
    for (int visco = 0; visco < 3; visco++) { /* 1: Maxwell branches, 2: Debye terms */
      hfdea_scenario s;
      dae_small_fiber1(&s, model, visco);
      printf("%s, %s:\n", model ? "long-fiber" : "axisymmetric",
             visco == 0 ? "elastic" : visco == 1 ? "2 Maxwell branches" : "2 Debye terms");
      double e1 = 1.0, e2 = 1.0;
      const int rc = run_case(&s, &e1, &e2);
      if (rc != HFDEA_OK) hfdea_error_print(stderr);
      CHECK(rc == HFDEA_OK);
      printf("  relative error: harmonic 1 %.2e, harmonic 2 %.2e\n", e1, e2);
      CHECK(e1 < 1e-6); /* measured 3.7e-8 to 6.4e-8 */
      CHECK(e2 < 2e-4); /* measured 1.6e-5 to 2.7e-5: o'' by its difference, (δ/V0)² / 12 */
    }
  CHECK_DONE();
}
