/* bench_scaling: what one static Newton iteration of fiber I costs, from
 * ~1e3 to ~2e5 unknowns, and the fitted exponent of cost ~ n^p.
 *
 * For each mesh: the loaded 0 V equilibrium at 2 kV's neighbour (the static
 * study's reference, then the 250 V level) is solved once, and the time per
 * Newton iteration of those solves, as the static solver ran them (modified
 * Newton: Jacobian and KLU factors reused), is reported ("as run").  At that
 * state one full Newton iteration is then timed piece by piece: residual,
 * Jacobian (assembly), KLU refactorization on the kept ordering and pivots,
 * KLU solve.  Each piece is repeated (--repeat, default 5) and the fastest
 * kept.  The fits are least squares of log(cost) on log(n).
 *
 * Usage: bench_scaling [--mesh RxA]... [--repeat K]
 * Not a ctest test. */
#include <klu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "study/study_impl.h"

#ifndef HFDEA_BENCH_SCENARIO
#define HFDEA_BENCH_SCENARIO "scenarios/fiber1-staircase.yaml"
#endif

enum { MAX_MESHES = 16 };
/* the state is the equilibrium at this level (V): a loaded, charged fiber */
#define STATE_VOLTAGE 250.0

typedef struct row {
  int nr, nz;
  long n, nnz, nnz_lu;
  double t_res, t_jac, t_refactor, t_solve; /* s, fastest of the repeats */
  double t_as_run;  /* s per Newton iteration of the solves to the state, as the
                       static solver ran them (modified Newton, KLU reuse) */
  long iterations, setups;
} row;

static double fastest(double a, double b) { return a < b ? a : b; }

static int measure(const hfdea_scenario *base, int nr, int nz, int repeat, row *out) {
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
  klu_l_common common;
  klu_l_defaults(&common);
  common.ordering = 0; /* AMD + BTF, as the solvers */
  klu_l_symbolic *sym = NULL;
  klu_l_numeric *num = NULL;
  out->t_res = out->t_jac = out->t_refactor = out->t_solve = INFINITY;
  for (int k = 0; k < repeat && rc == HFDEA_OK; k++) {
    double t = hfdea_wall_clock();
    rc = m->ops->residual(m, x, r);
    out->t_res = fastest(out->t_res, hfdea_wall_clock() - t);
    t = hfdea_wall_clock();
    if (rc == HFDEA_OK) rc = m->ops->jacobian(m, x, cp, ri, v);
    out->t_jac = fastest(out->t_jac, hfdea_wall_clock() - t);
    if (rc != HFDEA_OK) break;
    /* sunindextype is int64_t = SuiteSparse_long on Debian */
    SuiteSparse_long *Ap = (SuiteSparse_long *)cp, *Ai = (SuiteSparse_long *)ri;
    if (!sym) {
      sym = klu_l_analyze(n, Ap, Ai, &common);
      num = sym ? klu_l_factor(Ap, Ai, v, sym, &common) : NULL;
      if (!num) {
        rc = HFDEA_ERR_SOLVER;
        break;
      }
      out->nnz_lu = (long)(num->lnz + num->unz + num->nzoff);
    }
    t = hfdea_wall_clock();
    klu_l_refactor(Ap, Ai, v, sym, num, &common);
    out->t_refactor = fastest(out->t_refactor, hfdea_wall_clock() - t);
    memcpy(b, r, sizeof *b * (size_t)n);
    t = hfdea_wall_clock();
    klu_l_solve(sym, num, n, 1, b, &common);
    out->t_solve = fastest(out->t_solve, hfdea_wall_clock() - t);
  }
  if (num) klu_l_free_numeric(&num, &common);
  if (sym) klu_l_free_symbolic(&sym, &common);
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
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--mesh") && i + 1 < argc && n_meshes < MAX_MESHES &&
        sscanf(argv[i + 1], "%dx%d", &meshes[n_meshes][0], &meshes[n_meshes][1]) == 2) {
      n_meshes++;
      i++;
    } else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = atoi(argv[++i]);
      if (repeat < 1) repeat = 1;
    } else {
      fprintf(stderr, "usage: bench_scaling [--mesh RxA]... [--repeat K]\n");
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
  double nx[MAX_MESHES], total[MAX_MESHES], asmb[MAX_MESHES], lin[MAX_MESHES];
  double run[MAX_MESHES];
  int nrow = 0;
  printf("bench_scaling: one static Newton iteration of fiber I at %g V (fastest of %d)\n",
         STATE_VOLTAGE, repeat);
  printf("%-8s %8s %10s %10s %10s %10s %10s %10s %10s %6s %12s\n", "mesh", "unknowns",
         "nnz(J)", "nnz(LU)", "residual", "Jacobian", "refactor", "solve", "iteration", "asm%",
         "as run");
  printf("%-8s %8s %10s %10s %10s %10s %10s %10s %10s %6s %12s\n", "RxA", "", "", "", "ms", "ms",
         "ms", "ms", "ms", "", "ms (it/J)");
  for (int k = 0; k < n_meshes; k++) {
    row *w = &rows[nrow];
    if (measure(base, meshes[k][0], meshes[k][1], repeat, w) != HFDEA_OK) {
      fprintf(stderr, "bench_scaling: %dx%d failed: %s\n", meshes[k][0], meshes[k][1],
              hfdea_error_message());
      hfdea_error_clear();
      continue;
    }
    const double it = w->t_res + w->t_jac + w->t_refactor + w->t_solve;
    nx[nrow] = (double)w->n;
    total[nrow] = it;
    asmb[nrow] = w->t_res + w->t_jac;
    lin[nrow] = w->t_refactor + w->t_solve;
    run[nrow] = w->t_as_run;
    char mesh[32];
    snprintf(mesh, sizeof mesh, "%dx%d", w->nr, w->nz);
    printf("%-8s %8ld %10ld %10ld %10.3f %10.3f %10.3f %10.3f %10.3f %5.0f%% %7.3f (%ld/%ld)\n",
           mesh, w->n, w->nnz, w->nnz_lu, 1e3 * w->t_res, 1e3 * w->t_jac, 1e3 * w->t_refactor,
           1e3 * w->t_solve, 1e3 * it, 100.0 * asmb[nrow] / it, 1e3 * w->t_as_run,
           w->iterations, w->setups);
    fflush(stdout);
    nrow++;
  }
  if (nrow >= 2)
    printf("\nfitted exponent (cost ~ n^p, least squares on all rows): iteration p = %.3f, "
           "assembly p = %.3f, KLU refactor + solve p = %.3f\n",
           slope(nx, total, nrow), slope(nx, asmb, nrow), slope(nx, lin, nrow));
  if (nrow >= 2)
    printf("fitted exponent of the Newton iteration as run (modified Newton): p = %.3f\n",
           slope(nx, run, nrow));
  hfdea_scenario_free(&base);
  return 0;
}
