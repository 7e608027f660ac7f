/* The transient DAE's iteration matrix ∂F/∂y + cj ∂F/∂ẏ equals central
 * differences of its residual, for both FEM models, elastic and with two
 * Maxwell branches, two Debye terms (their polarizations: the entries of the
 * displacements and potentials with them), or both, with and without the RC
 * circuit (leakage only without Debye terms: a scenario refuses the two
 * together), open and sealed core,
 * at a perturbed non-equilibrium state.  And the condensed solver that IDA's
 * Newton iteration uses (the velocities and the Maxwell branches' internal
 * variables eliminated) solves that matrix's
 * system to round-off, at a small and a large cj (the mass terms cj² M
 * dominating).  And the condensed matrix recombined at a new cj from the
 * pieces of an assembly at another (what IDA gets when only its cj moved:
 * solver/transient_linsol.c) equals a fresh assembly at the new cj at the
 * same state: it is exact in cj (the Kelvin-Voigt rate terms, the mass and
 * circuit terms, the internal variables' elimination). */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "dae_state.h"
#include "hfdea/status.h"
#include "model/model_impl.h"
#include "solver/dae_impl.h"
#include "solver/transient.h"
#include "workdir.h"

/* The recombination's agreement with a fresh assembly: round-off of the
 * rate terms' split (|cj_new / cj_old| ε of the values; 5e-16 measured). */
#define RECOMBINE_TOL 1e-11

/* max |recombined - fresh| / max |fresh| of the condensed matrix at cj_new
 * after an assembly at cj_old, state (y, ẏ) at t. */
static double recombine_error(hfdea_dae *dae, double t, double cj_old, double cj_new,
                              const double *y, const double *yp) {
  const size_t nnz = (size_t)dae->cond.pattern.nnz;
  double *a = malloc(sizeof(double) * nnz), *b = malloc(sizeof(double) * nnz);
  double big = 0.0, diff = INFINITY;
  if (a && b && hfdea_dae_condensed_matrix(dae, t, cj_old, y, yp, a) == 0 &&
      hfdea_dae_condensed_recombine(dae, cj_new, a) == 0 &&
      hfdea_dae_condensed_matrix(dae, t, cj_new, y, yp, b) == 0) {
    diff = 0.0;
    for (size_t k = 0; k < nnz; k++) {
      big = fmax(big, fabs(b[k]));
      diff = fmax(diff, fabs(a[k] - b[k]));
    }
  }
  free(a);
  free(b);
  return big > 0.0 ? diff / big : INFINITY;
}

static double constant_source(void *ctx, double t) {
  (void)ctx;
  return 300.0 + 1e4 * t;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  for (int model = 0; model < 2; model++)
    for (int visco = 0; visco < 4; visco++) /* bit 0: Maxwell branches, bit 1: Debye terms */
      for (int rc_circuit = 0; rc_circuit < 2; rc_circuit++)
        for (int sealed = 0; sealed < 2; sealed++) {
          hfdea_scenario s;
          dae_small_fiber1(&s, model, visco);
          if (sealed) {
            s.core.type = HFDEA_CORE_SEALED;
            s.core.liquid_density = 1500;
            s.core.liquid_bulk_modulus = 2e9;
          }
          hfdea_model *m = NULL;
          CHECK(hfdea_model_create(&s, &m) == HFDEA_OK);
          double *x0 = calloc((size_t)m->n, sizeof(double));
          hfdea_transient_params prm = dae_test_params(visco, rc_circuit, constant_source);
          hfdea_transient *tr = NULL;
          CHECK(hfdea_transient_create(m, x0, 0.0, &prm, &tr) == HFDEA_OK);
          if (!tr) {
            hfdea_error_print(stderr);
            return 1;
          }
          const hfdea_index N = hfdea_transient_size(tr);
          double *y = malloc(sizeof(double) * (size_t)N), *yp = malloc(sizeof(double) * (size_t)N);
          dae_perturbed_state(tr, m, 777u + (unsigned)(model * 16 + visco * 4 + rc_circuit * 2 +
                                                      sealed), y, yp);
          double err = 1.0;
          CHECK(hfdea_dae_check_jacobian(hfdea_transient_dae(tr), 0.001, 350.0, y, yp, &err) ==
                HFDEA_OK);
          printf("%-12s visco %d  RC %d  sealed %d: N = %lld, relative error %.2e\n", m->ops->name,
                 visco, rc_circuit, sealed, (long long)N, err);
          CHECK(err < 1e-6);
          for (int c = 0; c < 2; c++) {
            const double cj = c ? 1e7 : 350.0;
            double res = 1.0;
            CHECK(hfdea_transient_check_condensed(tr, 0.001, cj, y, yp, &res) == HFDEA_OK);
            printf("%-12s visco %d  RC %d  sealed %d: condensed solve at cj %.0e, relative "
                   "residual %.2e\n", m->ops->name, visco, rc_circuit, sealed, cj, res);
            CHECK(res < 1e-10); /* 1e-12 measured; 0.1 % off in the mass terms: 4e-7 */
          }
          for (int c = 0; c < 2; c++) {
            const double cj_old = c ? 1e7 : 350.0, cj_new = c ? 2.5e6 : 700.0;
            const double rerr = recombine_error(hfdea_transient_dae(tr), 0.001, cj_old, cj_new,
                                                y, yp);
            printf("%-12s visco %d  RC %d  sealed %d: recombined at cj %.1e from %.1e: relative "
                   "difference %.2e\n", m->ops->name, visco, rc_circuit, sealed, cj_new, cj_old,
                   rerr);
            CHECK(rerr < RECOMBINE_TOL);
          }
          free(y);
          free(yp);
          free(x0);
          hfdea_transient_free(&tr);
          hfdea_model_free(&m);
        }
  CHECK_DONE();
}
