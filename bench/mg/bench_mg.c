/* bench_mg: the multigrid prototype (mg.h) against KLU on the held fiber's
 * static Jacobian (bench/peer/fiber1-held.yaml at the long tube's start,
 * as bench_linsol takes it; or, with --loaded V, at the equilibrium under
 * V volts after a static solve, where the Maxwell stress softens the
 * wall), mesh by mesh.  Prints per mesh: unknowns, levels, the coarsest
 * level's unknowns, GMRES iterations to 1e-6 (and its true relative
 * residual), those of one solve run to 1e-10 or 100 iterations at which
 * the residual first fell under 1e-3, 1e-8 and 1e-10 (-1: never) and the
 * true residual it ended with, the time of a V-cycle and of the solve to 1e-6, the
 * hierarchy's setup (symbolic; numeric: Galerkin products and strip and
 * coarsest factorizations, first and again with the kept pivots), its
 * memory, and KLU's analysis, factorization, refactorization and solve on
 * the same matrix as the solvers give it (bench/linsol/klu_time.h; its
 * residual is max|A x - b| / max|b|, the hierarchy's are 2-norms).  Times are wall seconds, the
 * fastest of --repeat. What it measures answers issue 16's radial-scaling question
 * (bench/README.md, "A multigrid preconditioner across the wall").
 *
 * Usage: bench_mg [--mesh RxA]... [--clamped] [--partial] [--loaded V]
 *                 [--sweeps K] [--w-cycle] [--fixed-globals] [--no-overlap]
 *                 [--restart M] [--min-rows R] [--max-levels L] [--repeat K]
 *                 [--damping W] [--factor CYCLES] [--no-klu]
 * Not a ctest test. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "klu_time.h"
#include "mg.h"
#include "model/model.h"
#include "solver/static_solver.h"

#ifndef HFDEA_BENCH_SCENARIO
#define HFDEA_BENCH_SCENARIO "bench/peer/fiber1-held.yaml"
#endif

/* The tight solve stops at TIGHT_ITERATIONS: from 16 radial elements on,
 * 1e-10 lies under the round-off floor of this matrix's residual (KLU's own
 * solve leaves 5e-10 at 16x344), and GMRES stagnates at ~2e-10. */
enum { MAX_MESHES = 16, MAX_ITERATIONS = 2000, TIGHT_ITERATIONS = 100 };
static const double LOOSE_TOL = 1e-6, TIGHT_TOL = 1e-10; /* relative residuals */
static const double NEWTON_TOL = 1e-3, MID_TOL = 1e-8;   /* read off the tight solve */
static const double PARTIAL_COVERAGE[2] = {0.2, 0.8};    /* fractions of L0 */
static const double MIB = 1048576.0;                     /* bytes */

typedef struct options {
  int meshes[MAX_MESHES][2], n_meshes, clamped, partial, repeat, klu;
  double loaded; /* V; 0: the long tube's start */
  mg_options mg;
  int restart;
  int factor_cycles; /* > 0: also the V-cycle's convergence factor over so many cycles */
} options;

/* The model's Jacobian at x in 32-bit CSC (k: what the solvers give KLU)
 * and in CSR (a: the hierarchy's fine operator). */
static int jacobian(hfdea_model *m, const double *x, bench_csc *k, mg_csr *a) {
  hfdea_index *cp = malloc(sizeof(hfdea_index) * (size_t)(m->n + 1));
  hfdea_index *ri = malloc(sizeof(hfdea_index) * (size_t)m->nnz);
  *k = (bench_csc){.n = (int)m->n};
  k->p = malloc(sizeof(int) * (size_t)(m->n + 1));
  k->i = malloc(sizeof(int) * (size_t)m->nnz);
  k->x = malloc(sizeof(double) * (size_t)m->nnz);
  int rc =
      cp && ri && k->p && k->i && k->x ? m->ops->jacobian(m, x, cp, ri, k->x) : HFDEA_ERR_MEMORY;
  if (rc == HFDEA_OK) {
    for (hfdea_index j = 0; j <= m->n; j++) k->p[j] = (int)cp[j];
    for (hfdea_index q = 0; q < m->nnz; q++) k->i[q] = (int)ri[q];
    /* the CSC read as CSR is Aᵀ; its transpose is A in CSR */
    const mg_csr t = {.n = k->n, .m = k->n, .p = k->p, .j = k->i, .x = k->x};
    if (mg_csr_transpose(&t, a) != 0) rc = HFDEA_ERR_MEMORY;
  }
  free(cp);
  free(ri);
  return rc;
}

/* The state the Jacobian is taken at: the long tube's start, or (loaded >
 * 0) the equilibrium there under `loaded` volts. */
static int state(hfdea_model *m, const hfdea_scenario *s, double loaded, double *x) {
  hfdea_control c = {.length_control = 1, .length = s->load.prestretch * s->geometry.length};
  m->ops->set_control(m, &c);
  const double lambda = s->load.prestretch;
  m->ops->tube_state(m, lambda, s->geometry.inner_radius / sqrt(lambda), 0.0, x);
  if (!(loaded > 0.0)) return HFDEA_OK;
  hfdea_static_solver *ss = NULL;
  HFDEA_CALL(hfdea_static_solver_create(m, &ss));
  hfdea_static_solver_set_polish(ss, 0);
  enum { RAMP_STEPS = 4 }; /* the staircase's 500 V steps up to 2 kV */
  int rc = HFDEA_OK;
  for (int k = 1; k <= RAMP_STEPS && rc == HFDEA_OK; k++) {
    c.voltage = loaded * k / RAMP_STEPS;
    m->ops->set_control(m, &c);
    rc = hfdea_static_solver_solve(ss, x);
  }
  hfdea_static_solver_free(&ss);
  return rc;
}

static double relres(const mg_csr *a, const double *x, const double *b) {
  double *r = malloc(sizeof(double) * (size_t)a->n), rn = 0.0, bn = 0.0;
  mg_csr_residual(a, x, b, r);
  for (int i = 0; i < a->n; i++) {
    rn += r[i] * r[i];
    bn += b[i] * b[i];
  }
  free(r);
  return sqrt(rn / bn);
}

/* The V-cycle as a stationary iteration, x += M⁻¹ (b - A x), from 0: the
 * residual's 2-norm reduction per cycle, geometric mean over cycles
 * count/2 .. count (the asymptotic convergence factor of multigrid). */
static double cycle_factor(mg_hierarchy *h, const double *b, int count) {
  const mg_csr *a = mg_fine_operator(h);
  const size_t n = (size_t)a->n;
  double *x = calloc(n, sizeof(double)), *r = malloc(sizeof(double) * n);
  double *d = malloc(sizeof(double) * n), half = 0.0, last = 0.0;
  for (int k = 1; k <= count; k++) {
    mg_csr_residual(a, x, b, r);
    mg_vcycle(h, r, d);
    for (size_t i = 0; i < n; i++) x[i] += d[i];
    mg_csr_residual(a, x, b, r);
    double rn = 0.0;
    for (size_t i = 0; i < n; i++) rn += r[i] * r[i];
    if (k == count / 2) half = sqrt(rn);
    if (k == count) last = sqrt(rn);
  }
  free(x);
  free(r);
  free(d);
  return pow(last / half, 1.0 / (count - count / 2));
}

/* One mesh: the hierarchy's setup and solves, then KLU's. */
static int run_case(const options *o, const hfdea_scenario *base, int k) {
  hfdea_scenario s = *base;
  s.mesh.radial_elements = o->meshes[k][0];
  s.mesh.axial_elements = o->meshes[k][1];
  if (o->clamped) s.ends.top = s.ends.bottom = HFDEA_END_CLAMPED;
  if (o->partial) memcpy(s.electrodes.outer_coverage, PARTIAL_COVERAGE, sizeof PARTIAL_COVERAGE);
  hfdea_model *m = NULL;
  HFDEA_CALL(hfdea_model_create(&s, &m));
  double *x = calloc((size_t)m->n, sizeof(double));
  mg_csr a = {0};
  bench_csc kcsc = {0};
  mg_layout lay = {0};
  mg_hierarchy *h = NULL;
  int rc = x ? state(m, &s, o->loaded, x) : HFDEA_ERR_MEMORY;
  if (rc == HFDEA_OK) rc = jacobian(m, x, &kcsc, &a);
  if (rc == HFDEA_OK) rc = mg_layout_from_model(m, &lay);
  if (rc == HFDEA_OK) rc = mg_create(&lay, &a, &o->mg, &h);
  if (rc == HFDEA_OK) rc = mg_setup_numeric(h, a.x);
  double first = 0.0, again = 0.0, vcyc = 0.0, solve6 = 0.0, res6 = 0.0, res10 = 0.0;
  int its6 = 0, its10 = 0, conv6 = -1;
  double *b = malloc(sizeof(double) * (size_t)m->n), *y = malloc(sizeof(double) * (size_t)m->n);
  double hist[TIGHT_ITERATIONS];
  if (rc == HFDEA_OK && b && y) {
    mg_stats st;
    mg_get_stats(h, &st);
    first = st.numeric_seconds;
    for (int i = 0; i < a.n; i++) b[i] = sin(0.37 * i) + 1.5;
    for (int r = 0; r < o->repeat; r++) {
      mg_setup_numeric(h, a.x); /* refactorizations on the kept pivots */
      mg_get_stats(h, &st);
      bench_keep_min(&again, st.numeric_seconds);
      double t0 = hfdea_wall_clock();
      mg_vcycle(h, b, y);
      bench_keep_min(&vcyc, hfdea_wall_clock() - t0);
      t0 = hfdea_wall_clock();
      conv6 = mg_gmres(h, b, y, o->restart, LOOSE_TOL, MAX_ITERATIONS, &its6, &res6, NULL);
      bench_keep_min(&solve6, hfdea_wall_clock() - t0);
    }
    mg_gmres(h, b, y, o->restart, TIGHT_TOL, TIGHT_ITERATIONS, &its10, &res10, hist);
    const double check = relres(&a, y, b); /* independent of GMRES's own */
    int its3 = -1, its8 = -1, its10c = -1; /* first iteration under each, -1: never */
    for (int q = its10 - 1; q >= 0; q--) {
      if (hist[q] <= NEWTON_TOL) its3 = q + 1;
      if (hist[q] <= MID_TOL) its8 = q + 1;
      if (hist[q] <= TIGHT_TOL) its10c = q + 1;
    }
    if (o->factor_cycles > 0)
      printf("V-cycle as a stationary iteration: residual reduced by %.3f per cycle "
             "(cycles %d .. %d)\n",
             cycle_factor(h, b, o->factor_cycles), o->factor_cycles / 2, o->factor_cycles);
    bench_timing kt = {0};
    if (o->klu) bench_klu_run(&kcsc, b, NULL, o->repeat, &kt);
    printf(
        "%4dx%-5d %7d %9d %2d %6d  %4d %4d%s %7.1e %4d %4d %7.1e  %8.4f %8.3f  %7.3f %7.3f "
        "%7.3f %7.1f %7.1f   %7.3f %7.3f %7.3f %8.5f %7.1f %7.1e\n",
        o->meshes[k][0], o->meshes[k][1], a.n, a.p[a.n], st.levels, st.n_coarsest, its3, its6,
        conv6 == 0 ? " " : "*", res6, its8, its10c, check, vcyc, solve6, st.symbolic_seconds, first,
        again, (double)st.operator_bytes / MIB, (double)st.factor_bytes / MIB, kt.analyze,
        kt.factor, kt.refactor, kt.solve, (double)kt.fill * (sizeof(double) + sizeof(int)) / MIB,
        kt.residual);
    fflush(stdout);
  } else if (rc == HFDEA_OK) {
    rc = HFDEA_ERR_MEMORY;
  }
  free(b);
  free(y);
  mg_free(&h);
  mg_layout_free(&lay);
  mg_csr_free(&a);
  free(kcsc.p);
  free(kcsc.i);
  free(kcsc.x);
  free(x);
  hfdea_model_free(&m);
  return rc;
}

static int parse(int argc, char **argv, options *o) {
  *o = (options){.repeat = 2,
                 .klu = 1,
                 .restart = 40,
                 .mg = {.min_rows = 4, .max_levels = 12, .sweeps = 1, .cycle_index = 1}};
  for (int i = 1; i < argc; i++) {
    const int more = i + 1 < argc;
    if (!strcmp(argv[i], "--mesh") && more && o->n_meshes < MAX_MESHES &&
        sscanf(argv[i + 1], "%dx%d", &o->meshes[o->n_meshes][0], &o->meshes[o->n_meshes][1]) == 2)
      o->n_meshes++, i++;
    else if (!strcmp(argv[i], "--clamped"))
      o->clamped = 1;
    else if (!strcmp(argv[i], "--partial"))
      o->partial = 1;
    else if (!strcmp(argv[i], "--no-klu"))
      o->klu = 0;
    else if (!strcmp(argv[i], "--loaded") && more)
      o->loaded = atof(argv[++i]);
    else if (!strcmp(argv[i], "--sweeps") && more)
      o->mg.sweeps = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--w-cycle"))
      o->mg.cycle_index = 2;
    else if (!strcmp(argv[i], "--fixed-globals"))
      o->mg.fixed_globals = 1;
    else if (!strcmp(argv[i], "--no-overlap"))
      o->mg.no_overlap = 1;
    else if (!strcmp(argv[i], "--damping") && more)
      o->mg.damping = atof(argv[++i]);
    else if (!strcmp(argv[i], "--factor") && more)
      o->factor_cycles = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--restart") && more)
      o->restart = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--min-rows") && more)
      o->mg.min_rows = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--max-levels") && more)
      o->mg.max_levels = atoi(argv[++i]);
    else if (!strcmp(argv[i], "--repeat") && more)
      o->repeat = atoi(argv[++i]);
    else
      return -1;
  }
  if (o->repeat < 1 || o->restart < 1 || o->mg.sweeps < 1 || o->mg.min_rows < 1 ||
      o->mg.max_levels < 1)
    return -1;
  if (o->n_meshes == 0) {
    const int def[3][2] = {{4, 344}, {8, 344}, {16, 344}};
    memcpy(o->meshes, def, sizeof def);
    o->n_meshes = 3;
  }
  return 0;
}

int main(int argc, char **argv) {
  options o;
  if (parse(argc, argv, &o) != 0) {
    fprintf(stderr,
            "usage: bench_mg [--mesh RxA]... [--clamped] [--partial] [--loaded V] "
            "[--sweeps K] [--w-cycle] [--fixed-globals] [--no-overlap] [--restart M] "
            "[--min-rows R] [--max-levels L] [--repeat K] [--damping W] [--factor CYCLES] "
            "[--no-klu]\n");
    return 2;
  }
  hfdea_scenario *base = NULL;
  if (bench_load_scenario(HFDEA_BENCH_SCENARIO, &base) != HFDEA_OK) return 2;
  printf(
      "bench_mg: %s, %s ends%s, %s, GMRES(%d), %s-cycle, %d sweep(s), fastest of %d; "
      "* = not converged\n",
      HFDEA_BENCH_SCENARIO, o.clamped ? "clamped" : "sliding",
      o.partial ? ", partial [0.2, 0.8]" : "", o.loaded > 0.0 ? "loaded" : "tube start", o.restart,
      o.mg.cycle_index == 2 ? "W" : "V", o.mg.sweeps, o.repeat);
  if (o.loaded > 0.0) printf("loaded: the equilibrium at %g V\n", o.loaded);
  printf(
      "%-10s %7s %9s %2s %6s  %4s %5s %7s %4s %4s %7s  %8s %8s  %7s %7s %7s %7s %7s   %7s %7s "
      "%7s %8s %7s %7s\n",
      "mesh", "n", "nnz(J)", "lv", "n_crs", "it3", "it6", "res6", "it8", "it10", "resEnd", "vcycle",
      "solve6", "sym", "num1", "num2", "opMiB", "facMiB", "kluAn", "kluFac", "kluRef", "kluSol",
      "kluMiB", "kluRes");
  int rc = HFDEA_OK;
  for (int k = 0; k < o.n_meshes && rc == HFDEA_OK; k++) rc = run_case(&o, base, k);
  if (rc != HFDEA_OK) hfdea_error_print(stderr);
  hfdea_scenario_free(&base);
  return rc == HFDEA_OK ? 0 : 1;
}
