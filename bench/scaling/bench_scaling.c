/* bench_scaling: what one step of fiber I costs, from ~1e3 to ~2e5
 * unknowns, and the fitted exponents of cost ~ n^p.
 *
 * For each mesh: the loaded 0 V equilibrium and the 250 V level (the static
 * study's reference and first level) are solved once, and the time per
 * Newton iteration of those solves as the static solver ran them (one
 * analysis and factorization, then modified Newton iterations on the kept
 * factors) is reported ("as run").  At that state the pieces of an iteration
 * are timed: residual, Jacobian (assembly), KLU refactorization on the kept
 * ordering and pivots, KLU solve; a full Newton iteration is all four, the
 * static solver's iteration (on kept factors) the residual and the
 * solve.  Each piece is repeated (--repeat, default 5) and the fastest kept.
 * Then a transient step (IDA + KLU on the condensed Newton system) is timed:
 * from that state the source rises to 500 V in 1 ms and holds, and the wall
 * time of the integration to --span (default 10 ms) over IDA's step count
 * is the cost per step as IDA runs it (with its Jacobian reuse).  The fits
 * are least squares of log(cost) on log(unknowns) (static) or log(state
 * size) (transient).
 *
 * Usage: bench_scaling [--mesh RxA]... [--repeat K] [--span MS | --no-transient]
 * Not a ctest test. */
#include <klu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "solver/transient.h"
#include "equilibrium/equilibrium.h"

#ifndef HFDEA_BENCH_SCENARIO
#define HFDEA_BENCH_SCENARIO "scenarios/fiber1-staircase.yaml"
#endif

enum { MAX_MESHES = 16 };
/* the state is the equilibrium at this level (V): a loaded, charged fiber */
#define STATE_VOLTAGE 250.0
/* the transient from there: a rise to this level (V) in RISE_TIME (s) */
#define TRANSIENT_LEVEL 500.0
#define RISE_TIME 1e-3
#define DEFAULT_SPAN 10e-3 /* s */

typedef struct row {
  int nr, nz;
  long n, nnz, nnz_lu;
  double t_res, t_jac, t_refactor, t_solve; /* s, fastest of the repeats */
  double t_as_run;  /* s per Newton iteration of the solves to the state, as the
                       static solver ran them (modified Newton, KLU reuse) */
  long iterations, setups;
  long n_state, steps;   /* transient: DAE state size, IDA steps       */
  double t_step;         /* s per IDA step (0: not run)                */
} row;

static double ramp_source(void *ctx, double t) {
  (void)ctx;
  return t >= RISE_TIME ? TRANSIENT_LEVEL
                        : STATE_VOLTAGE + (TRANSIENT_LEVEL - STATE_VOLTAGE) * t / RISE_TIME;
}

/* The transient step cost from the equilibrium x of model m under control c. */
static int measure_transient(const hfdea_scenario *s, hfdea_model *m, const double *x,
                             const hfdea_control *c, double span, row *out) {
  const hfdea_transient_params prm = {.control = *c,
                                      .rtol = s->solver.rtol,
                                      .atol = s->solver.atol,
                                      .max_step = s->solver.max_step,
                                      .source = ramp_source};
  hfdea_transient *tr = NULL;
  HFDEA_CALL(hfdea_transient_create(m, x, 0.0, &prm, &tr));
  double t = 0.0;
  const double t0 = hfdea_wall_clock();
  int rc = hfdea_transient_set_stop(tr, RISE_TIME);
  if (rc == HFDEA_OK) rc = hfdea_transient_advance(tr, RISE_TIME, &t);
  if (rc == HFDEA_OK) rc = hfdea_transient_set_stop(tr, span);
  if (rc == HFDEA_OK) rc = hfdea_transient_advance(tr, span, &t);
  const double wall = hfdea_wall_clock() - t0;
  hfdea_transient_stats st;
  hfdea_transient_get_stats(tr, &st);
  hfdea_transient_free(&tr);
  if (rc != HFDEA_OK) return rc;
  out->n_state = st.n_state;
  out->steps = st.steps;
  out->t_step = st.steps ? wall / (double)st.steps : 0.0;
  return HFDEA_OK;
}

static double fastest(double a, double b) { return a < b ? a : b; }

static int measure(const hfdea_scenario *base, int nr, int nz, int repeat, double span,
                   row *out) {
  hfdea_scenario s = *base;
  s.model = HFDEA_MODEL_AXISYMMETRIC;
  s.study = HFDEA_STUDY_STATIC;
  s.mesh.radial_elements = nr;
  s.mesh.axial_elements = nz;
  memset(out, 0, sizeof *out);
  out->nr = nr;
  out->nz = nz;
  hfdea_equilibrium *eq = NULL;
  hfdea_reference ref;
  hfdea_observables obs;
  double s_good, s_bad;
  char why[256] = "";
  HFDEA_CALL(hfdea_equilibrium_create(&s, &eq));
  hfdea_equilibrium_set_polish(eq, 0); /* as the static study runs it */
  int rc = hfdea_loaded_reference(eq, &s, &ref);
  hfdea_path path = {.from = ref.control, .to = ref.control};
  path.to.voltage = STATE_VOLTAGE;
  if (rc == HFDEA_OK) rc = hfdea_follow(eq, &path, &obs, &s_good, &s_bad, why, sizeof why);
  if (rc != HFDEA_OK) {
    hfdea_equilibrium_free(&eq);
    return rc;
  }
  hfdea_equilibrium_stats st;
  hfdea_equilibrium_get_stats(eq, &st);
  out->iterations = st.newton_iterations;
  out->setups = st.jacobian_evals;
  out->t_as_run = st.newton_iterations ? st.solve_seconds / (double)st.newton_iterations : 0.0;
  hfdea_model *m = hfdea_equilibrium_model(eq);
  const double *x = hfdea_equilibrium_state(eq);
  const long n = (long)m->n, nnz = (long)m->nnz;
  out->n = n;
  out->nnz = nnz;
  double *r = malloc(sizeof *r * (size_t)n), *b = malloc(sizeof *b * (size_t)n);
  double *v = malloc(sizeof *v * (size_t)nnz);
  hfdea_index *cp = malloc(sizeof *cp * (size_t)(n + 1)), *ri = malloc(sizeof *ri * (size_t)nnz);
  rc = r && b && v && cp && ri ? HFDEA_OK : HFDEA_ERR_MEMORY;
  /* 32-bit KLU on AMD + BTF, as the solvers (src/solver/klu_linsol.c) */
  int *Ap = malloc(sizeof *Ap * (size_t)(n + 1)), *Ai = malloc(sizeof *Ai * (size_t)nnz);
  if (!Ap || !Ai) rc = HFDEA_ERR_MEMORY;
  klu_common common;
  klu_defaults(&common);
  common.ordering = 0;
  klu_symbolic *sym = NULL;
  klu_numeric *num = NULL;
  out->t_res = out->t_jac = out->t_refactor = out->t_solve = INFINITY;
  for (int k = 0; k < repeat && rc == HFDEA_OK; k++) {
    double t = hfdea_wall_clock();
    rc = m->ops->residual(m, x, r);
    out->t_res = fastest(out->t_res, hfdea_wall_clock() - t);
    t = hfdea_wall_clock();
    if (rc == HFDEA_OK) rc = m->ops->jacobian(m, x, cp, ri, v);
    out->t_jac = fastest(out->t_jac, hfdea_wall_clock() - t);
    if (rc != HFDEA_OK) break;
    if (!sym) {
      for (long j = 0; j <= n; j++) Ap[j] = (int)cp[j];
      for (long j = 0; j < nnz; j++) Ai[j] = (int)ri[j];
      sym = klu_analyze((int)n, Ap, Ai, &common);
      num = sym ? klu_factor(Ap, Ai, v, sym, &common) : NULL;
      if (!num) {
        rc = HFDEA_ERR_SOLVER;
        break;
      }
      out->nnz_lu = (long)(num->lnz + num->unz + num->nzoff);
    }
    t = hfdea_wall_clock();
    klu_refactor(Ap, Ai, v, sym, num, &common);
    out->t_refactor = fastest(out->t_refactor, hfdea_wall_clock() - t);
    memcpy(b, r, sizeof *b * (size_t)n);
    t = hfdea_wall_clock();
    klu_solve(sym, num, (int)n, 1, b, &common);
    out->t_solve = fastest(out->t_solve, hfdea_wall_clock() - t);
  }
  if (num) klu_free_numeric(&num, &common);
  if (sym) klu_free_symbolic(&sym, &common);
  free(Ap);
  free(Ai);
  if (rc == HFDEA_OK && span > 0.0) rc = measure_transient(&s, m, x, &path.to, span, out);
  free(r);
  free(b);
  free(v);
  free(cp);
  free(ri);
  hfdea_equilibrium_free(&eq);
  return rc;
}

/* least-squares slope of log y on log x */
static double slope(const double *x, const double *y, int n) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < n; i++) {
    const double lx = log(x[i]), ly = log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

int main(int argc, char **argv) {
  int meshes[MAX_MESHES][2], n_meshes = 0, repeat = 5;
  double span = DEFAULT_SPAN;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--mesh") && i + 1 < argc && n_meshes < MAX_MESHES &&
        sscanf(argv[i + 1], "%dx%d", &meshes[n_meshes][0], &meshes[n_meshes][1]) == 2) {
      n_meshes++;
      i++;
    } else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = atoi(argv[++i]);
      if (repeat < 1) repeat = 1;
    } else if (!strcmp(argv[i], "--span") && i + 1 < argc) {
      span = 1e-3 * atof(argv[++i]);
      if (!(span > RISE_TIME)) span = DEFAULT_SPAN;
    } else if (!strcmp(argv[i], "--no-transient")) {
      span = 0.0;
    } else {
      fprintf(stderr, "usage: bench_scaling [--mesh RxA]... [--repeat K] [--span MS | "
                      "--no-transient]\n");
      return 2;
    }
  }
  if (n_meshes == 0) {
    const int def[][2] = {{2, 40}, {4, 80}, {8, 160}, {8, 320}, {16, 320}, {16, 640}, {16, 960}};
    n_meshes = (int)(sizeof def / sizeof def[0]);
    memcpy(meshes, def, sizeof def);
  }
  hfdea_scenario *base = NULL;
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  if (hfdea_scenario_load(HFDEA_BENCH_SCENARIO, NULL, 0, &base, diag) != HFDEA_OK) {
    hfdea_diagnostics_print(diag, stderr);
    hfdea_diagnostics_free(&diag);
    return 2;
  }
  hfdea_diagnostics_free(&diag);
  row rows[MAX_MESHES];
  double nx[MAX_MESHES], full[MAX_MESHES], kept[MAX_MESHES], asmb[MAX_MESHES];
  double lin[MAX_MESHES], run[MAX_MESHES], nt[MAX_MESHES], step[MAX_MESHES];
  int nrow = 0, ntr = 0;
  printf("bench_scaling: static Newton iteration at %g V (pieces fastest of %d); transient "
         "step of a rise to %g V, %g ms simulated\n",
         STATE_VOLTAGE, repeat, TRANSIENT_LEVEL, 1e3 * span);
  printf("%-8s %8s %10s %10s %9s %9s %9s %9s %9s %9s %5s %14s %8s %6s %9s\n", "mesh",
         "unknowns", "nnz(J)", "nnz(LU)", "residual", "Jacobian", "refactor", "solve", "full it",
         "kept it", "asm%", "as run", "state", "steps", "per step");
  printf("%-8s %8s %10s %10s %9s %9s %9s %9s %9s %9s %5s %14s %8s %6s %9s\n", "RxA", "", "", "",
         "ms", "ms", "ms", "ms", "ms", "ms", "", "ms (it/J)", "", "", "ms");
  for (int k = 0; k < n_meshes; k++) {
    row *w = &rows[nrow];
    if (measure(base, meshes[k][0], meshes[k][1], repeat, span, w) != HFDEA_OK) {
      fprintf(stderr, "bench_scaling: %dx%d failed: %s\n", meshes[k][0], meshes[k][1],
              hfdea_error_message());
      hfdea_error_clear();
      continue;
    }
    nx[nrow] = (double)w->n;
    full[nrow] = w->t_res + w->t_jac + w->t_refactor + w->t_solve;
    kept[nrow] = w->t_res + w->t_solve;
    asmb[nrow] = w->t_res + w->t_jac;
    lin[nrow] = w->t_refactor + w->t_solve;
    run[nrow] = w->t_as_run;
    if (w->t_step > 0.0) {
      nt[ntr] = (double)w->n_state;
      step[ntr++] = w->t_step;
    }
    char mesh[32];
    snprintf(mesh, sizeof mesh, "%dx%d", w->nr, w->nz);
    printf("%-8s %8ld %10ld %10ld %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f %4.0f%% %7.3f (%ld/%ld) "
           "%8ld %6ld %9.3f\n",
           mesh, w->n, w->nnz, w->nnz_lu, 1e3 * w->t_res, 1e3 * w->t_jac, 1e3 * w->t_refactor,
           1e3 * w->t_solve, 1e3 * full[nrow], 1e3 * kept[nrow], 100.0 * asmb[nrow] / full[nrow],
           1e3 * w->t_as_run, w->iterations, w->setups, w->n_state, w->steps, 1e3 * w->t_step);
    fflush(stdout);
    nrow++;
  }
  if (nrow >= 2) {
    printf("\nfitted exponents (cost ~ n^p, least squares on all rows):\n");
    printf("  full Newton iteration p = %.3f (assembly p = %.3f, KLU refactor + solve p = %.3f)\n",
           slope(nx, full, nrow), slope(nx, asmb, nrow), slope(nx, lin, nrow));
    printf("  kept-factor iteration (residual + solve) p = %.3f\n", slope(nx, kept, nrow));
    printf("  static iteration as run p = %.3f\n", slope(nx, run, nrow));
  }
  if (ntr >= 2) printf("  transient step as run (against the state size) p = %.3f\n",
                       slope(nt, step, ntr));
  hfdea_scenario_free(&base);
  return 0;
}
