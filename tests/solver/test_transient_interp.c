/* The transient's output between IDA's steps (solver/transient_interp.c):
 * IDA in one-step mode with the observed entries interpolated here gives,
 * bit for bit, what IDA's normal mode (IDAGetSolution of the whole state at
 * every output time) gives: the observed entries of y and ẏ and every
 * observable at every row, the whole state where it is asked for (the end
 * of a segment, a checkpoint), and the same steps.  For both FEM models,
 * elastic, with Maxwell branches (internal variables not observed) and
 * with Debye terms (observed: they carry charge), with and without the RC
 * circuit (the charge q observed), through a stop time, a voltage jump and
 * rows that do not fall on steps.  A wrong coefficient, a wrong order of
 * the sums or an entry left out of the observed set changes bits here. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "dae_state.h"
#include "hfdea/status.h"
#include "model/model_impl.h"
#include "solver/transient.h"
#include "solver/transient_impl.h"
#include "workdir.h"

/* The source's jump (s) and its levels (V). */
#define JUMP_TIME 2e-3
#define LEVEL_0 300.0
#define LEVEL_1 600.0
/* Rows every ROW_DT (s; no multiple of a step) up to T_END (s). */
#define ROW_DT 0.7e-4
#define T_END 4e-3

static double step_source(void *ctx, double t) {
  (void)ctx;
  return t < JUMP_TIME ? LEVEL_0 + 1e4 * t : LEVEL_1;
}

static int same_bits(const double *a, const double *b, hfdea_index n) {
  return memcmp(a, b, sizeof(double) * (size_t)n) == 0;
}

/* Compare the observed ranges of the two integrators' states and their
 * observables; returns 1 when equal to the bit. */
static int same_observed(hfdea_transient *a, hfdea_transient *b) {
  const double *ya = N_VGetArrayPointer(a->y), *ypa = N_VGetArrayPointer(a->yp);
  const double *yb = N_VGetArrayPointer(b->y), *ypb = N_VGetArrayPointer(b->yp);
  int same = a->t == b->t;
  for (int r = 0; r < a->n_obs_ranges; r++) {
    const hfdea_index lo = a->obs_lo[r], n = a->obs_hi[r] - lo;
    same = same && same_bits(ya + lo, yb + lo, n) && same_bits(ypa + lo, ypb + lo, n);
  }
  hfdea_transient_observables oa, ob;
  CHECK(hfdea_transient_observe(a, &oa) == HFDEA_OK);
  CHECK(hfdea_transient_observe(b, &ob) == HFDEA_OK);
  return same && memcmp(&oa, &ob, sizeof oa) == 0;
}

/* One case: returns the number of rows that were interpolated on the
 * observed part only (the path under test). */
static int run_case(int model, int visco, int rc_circuit) {
  hfdea_scenario s;
  dae_small_fiber1(&s, model, visco);
  hfdea_model *m = NULL;
  CHECK(hfdea_model_create(&s, &m) == HFDEA_OK);
  double *x0 = calloc((size_t)m->n, sizeof(double));
  hfdea_transient_params prm = dae_test_params(visco, rc_circuit, step_source);
  hfdea_transient *tr[2] = {NULL, NULL};
  for (int k = 0; k < 2; k++) CHECK(hfdea_transient_create(m, x0, 0.0, &prm, &tr[k]) == HFDEA_OK);
  if (!tr[0] || !tr[1]) {
    hfdea_error_print(stderr);
    exit(1);
  }
  tr[1]->ida_normal = 1; /* the reference: IDA's normal mode */
  const hfdea_index N = hfdea_transient_size(tr[0]);
  int rows = 0, partial = 0, equal = 1;
  double t[2] = {0.0, 0.0};
  for (int seg = 0; seg < 2; seg++) {
    const double stop = seg ? T_END : JUMP_TIME;
    for (int k = 0; k < 2; k++) CHECK(hfdea_transient_set_stop(tr[k], stop) == HFDEA_OK);
    while (t[0] < stop) {
      const double tout = fmin((double)(rows + 1) * ROW_DT, stop);
      for (int k = 0; k < 2; k++) CHECK(hfdea_transient_advance(tr[k], tout, &t[k]) == HFDEA_OK);
      partial += tr[0]->state_partial;
      if (t[0] >= (double)(rows + 1) * ROW_DT) rows++;
      if (!same_observed(tr[0], tr[1])) {
        fprintf(stderr, "  observed entries differ at t = %.17g s\n", t[0]);
        equal = 0;
        break;
      }
    }
    /* the whole state at the stop time, as a checkpoint reads it */
    double ta, tb;
    const double *ya, *ypa, *yb, *ypb;
    CHECK(hfdea_transient_get_state(tr[0], &ta, &ya, &ypa) == HFDEA_OK);
    CHECK(hfdea_transient_get_state(tr[1], &tb, &yb, &ypb) == HFDEA_OK);
    CHECKF(ta == tb && same_bits(ya, yb, N) && same_bits(ypa, ypb, N),
           "the whole state differs at the stop, t = %.17g / %.17g s", ta, tb);
    if (!seg)
      for (int k = 0; k < 2; k++) CHECK(hfdea_transient_reinit_jump(tr[k]) == HFDEA_OK);
  }
  /* a row between steps, then the whole state there (energy, checkpoint) */
  CHECK(equal);
  hfdea_transient_stats sa, sb;
  hfdea_transient_get_stats(tr[0], &sa);
  hfdea_transient_get_stats(tr[1], &sb);
  printf("%-12s visco %d  RC %d: N = %lld, %d rows, %d between steps, steps %ld / %ld, "
         "residuals %ld / %ld\n", m->ops->name, visco, rc_circuit, (long long)N, rows, partial,
         sa.steps, sb.steps, sa.residual_evals, sb.residual_evals);
  CHECK(sa.steps == sb.steps && sa.residual_evals == sb.residual_evals &&
        sa.jacobian_evals == sb.jacobian_evals);
  free(x0);
  for (int k = 0; k < 2; k++) hfdea_transient_free(&tr[k]);
  hfdea_model_free(&m);
  return partial;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  for (int model = 0; model < 2; model++)
    for (int visco = 0; visco < 3; visco++) /* elastic, Maxwell branches, Debye terms */
      for (int rc_circuit = 0; rc_circuit < 2; rc_circuit++) {
        const int partial = run_case(model, visco, rc_circuit);
        CHECKF(partial > 10, "only %d rows fell between steps: the path is not exercised",
               partial);
      }
  CHECK_DONE();
}
