/* bench_static: the static staircase of the paper's fiber I (0 .. 2 kV in
 * 250 V steps, 0.6 g hanging) on several axisymmetric meshes, and the
 * long-fiber and analytic models for reference.  For each case: problem size,
 * Newton iterations per level, and where the time goes (assembly of residuals
 * and Jacobians vs KLU factorizations/solves and KINSOL's own work).
 *
 * The loop is the static study's (hfdea_loaded_reference, then hfdea_follow
 * level by level) without the files and without the per-level capacitance
 * probe, so it times the solver, not the output.
 *
 * Usage: bench_static [--mesh RxA]... [--scenario FILE] [--levels N] [--repeat K]
 *   --mesh RxA     axisymmetric mesh, radial x axial elements (repeatable;
 *                  default 2x20 4x80 8x320)
 *   --scenario F   scenario file (default scenarios/fiber1-staircase.yaml)
 *   --levels N     first N levels of the staircase (default all: 9)
 *   --repeat K     run each case K times and keep the fastest (default 1)
 * Not a ctest test. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <klu.h>

#include "core/clock.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "equilibrium/equilibrium.h"

#ifndef HFDEA_BENCH_SCENARIO
#define HFDEA_BENCH_SCENARIO "scenarios/fiber1-staircase.yaml"
#endif

enum { MAX_MESHES = 16, MAX_CASES = 64, MAX_LEVELS = 64 };

typedef struct bench_case {
  hfdea_model_type model;
  int nr, nz;            /* mesh (nz unused by long-fiber, both by analytic) */
  /* results */
  int ok;
  char error[1280]; /* room for a full error message and the solver's reason */
  long n, nnz;
  int newton_ref;
  int n_levels;
  int newton_level[MAX_LEVELS];
  long newton_total, residual_evals, jacobian_evals;
  double residual_s, jacobian_s, kinsol_s, total_s;
  double strain_top;     /* axial strain at the last level */
  /* KLU on the Jacobian of the final state (AMD + BTF, as the solvers use) */
  int have_klu;
  double lu_nnz;         /* nnz(L) + nnz(U) + off-diagonal blocks */
  double t_analyze, t_factor, t_refactor, t_solve; /* s, one call each */
  double v_top;
  hfdea_klu_stats klu;   /* the solver's own KLU counts and times */
} bench_case;

/* Time KLU alone on the Jacobian at state x: analyze (AMD, BTF), factor,
 * refactor, solve, and the fill of the factors. */
static void klu_probe(hfdea_model *m, const double *x, bench_case *bc) {
  const long n = (long)m->n, nnz = (long)m->nnz;
  SuiteSparse_long *cp = malloc(sizeof *cp * (size_t)(n + 1));
  SuiteSparse_long *ri = malloc(sizeof *ri * (size_t)nnz);
  double *v = malloc(sizeof *v * (size_t)nnz), *b = malloc(sizeof *b * (size_t)n);
  hfdea_index *cp64 = malloc(sizeof *cp64 * (size_t)(n + 1));
  hfdea_index *ri64 = malloc(sizeof *ri64 * (size_t)nnz);
  if (!cp || !ri || !v || !b || !cp64 || !ri64) goto done;
  if (m->ops->jacobian(m, x, cp64, ri64, v) != 0) goto done;
  for (long j = 0; j <= n; j++) cp[j] = (SuiteSparse_long)cp64[j];
  for (long k = 0; k < nnz; k++) ri[k] = (SuiteSparse_long)ri64[k];
  for (long i = 0; i < n; i++) b[i] = 1.0;
  klu_l_common common;
  klu_l_defaults(&common);
  common.ordering = 0; /* AMD, as SUNLinSol_KLUSetOrdering(…, 0) */
  double t = hfdea_wall_clock();
  klu_l_symbolic *sym = klu_l_analyze(n, cp, ri, &common);
  bc->t_analyze = hfdea_wall_clock() - t;
  if (!sym) goto done;
  t = hfdea_wall_clock();
  klu_l_numeric *num = klu_l_factor(cp, ri, v, sym, &common);
  bc->t_factor = hfdea_wall_clock() - t;
  if (num) {
    t = hfdea_wall_clock();
    klu_l_refactor(cp, ri, v, sym, num, &common);
    bc->t_refactor = hfdea_wall_clock() - t;
    t = hfdea_wall_clock();
    klu_l_solve(sym, num, n, 1, b, &common);
    bc->t_solve = hfdea_wall_clock() - t;
    bc->lu_nnz = (double)num->lnz + (double)num->unz + (double)num->nzoff;
    bc->have_klu = 1;
    klu_l_free_numeric(&num, &common);
  }
  klu_l_free_symbolic(&sym, &common);
done:
  free(cp);
  free(ri);
  free(v);
  free(b);
  free(cp64);
  free(ri64);
}

static int run_case(const hfdea_scenario *base, bench_case *bc, int n_levels_max) {
  hfdea_scenario s = *base;
  s.model = bc->model;
  s.study = HFDEA_STUDY_STATIC;
  s.mesh.radial_elements = bc->nr;
  if (bc->model == HFDEA_MODEL_AXISYMMETRIC) s.mesh.axial_elements = bc->nz;
  const hfdea_protocol *p = &s.protocol;
  int n_levels = (int)((p->max - p->start) / p->step + 0.5) + 1;
  if (n_levels > n_levels_max) n_levels = n_levels_max;
  if (n_levels > MAX_LEVELS) n_levels = MAX_LEVELS;
  bc->n_levels = n_levels;

  const double t0 = hfdea_wall_clock();
  hfdea_equilibrium *eq = NULL;
  hfdea_reference ref;
  hfdea_equilibrium_stats st0, st1;
  hfdea_observables obs;
  double s_good, s_bad;
  char why[512] = "";
  int rc = hfdea_equilibrium_create(&s, &eq);
  if (rc == HFDEA_OK) hfdea_equilibrium_set_polish(eq, 0); /* as the static study runs it */
  if (rc == HFDEA_OK) rc = hfdea_loaded_reference(eq, &s, &ref);
  if (rc != HFDEA_OK) goto fail;
  hfdea_equilibrium_get_stats(eq, &st0);
  bc->newton_ref = (int)st0.newton_iterations;
  hfdea_control cur = ref.control;
  for (int k = 0; k < n_levels; k++) {
    const double V = p->start + k * p->step > p->max ? p->max : p->start + k * p->step;
    hfdea_path path = {.from = cur, .to = cur};
    path.to.voltage = V;
    rc = hfdea_follow(eq, &path, &obs, &s_good, &s_bad, why, sizeof why);
    if (rc != HFDEA_OK) goto fail;
    cur = path.to;
    hfdea_equilibrium_get_stats(eq, &st1);
    bc->newton_level[k] = (int)(st1.newton_iterations - st0.newton_iterations);
    st0 = st1;
    double e[4];
    hfdea_strains(&ref.obs, &obs, e);
    bc->strain_top = e[0];
    bc->v_top = V;
  }
  bc->total_s = hfdea_wall_clock() - t0;
  hfdea_equilibrium_get_stats(eq, &st1);
  bc->n = st1.n_unknowns;
  bc->nnz = st1.nnz;
  bc->newton_total = st1.newton_iterations;
  bc->residual_evals = st1.residual_evals;
  bc->jacobian_evals = st1.jacobian_evals;
  bc->residual_s = st1.residual_seconds;
  bc->jacobian_s = st1.jacobian_seconds;
  bc->kinsol_s = st1.solve_seconds;
  bc->klu = st1.klu;
  bc->ok = 1;
  if (bc->model != HFDEA_MODEL_ANALYTIC)
    klu_probe(hfdea_equilibrium_model(eq), hfdea_equilibrium_state(eq), bc);
  hfdea_equilibrium_free(&eq);
  return HFDEA_OK;
fail:
  snprintf(bc->error, sizeof bc->error, "%s%s%s", hfdea_error_message(), why[0] ? " / " : "",
           why);
  hfdea_error_clear();
  hfdea_equilibrium_free(&eq);
  bc->ok = 0;
  return rc;
}

static const char *model_label(hfdea_model_type m) {
  switch (m) {
    case HFDEA_MODEL_AXISYMMETRIC: return "axisymmetric";
    case HFDEA_MODEL_LONG_FIBER: return "long-fiber";
    default: return "analytic";
  }
}

static void usage(FILE *f) {
  fprintf(f, "usage: bench_static [--mesh RxA]... [--scenario FILE] [--levels N] [--repeat K]\n");
}

int main(int argc, char **argv) {
  const char *scenario_path = HFDEA_BENCH_SCENARIO;
  int meshes[MAX_MESHES][2], n_meshes = 0, levels = MAX_LEVELS, repeat = 1;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--mesh") && i + 1 < argc) {
      int r, a;
      if (sscanf(argv[++i], "%dx%d", &r, &a) != 2 || r < 1 || a < 1 || n_meshes == MAX_MESHES) {
        usage(stderr);
        return 2;
      }
      meshes[n_meshes][0] = r;
      meshes[n_meshes++][1] = a;
    } else if (!strcmp(argv[i], "--scenario") && i + 1 < argc) {
      scenario_path = argv[++i];
    } else if (!strcmp(argv[i], "--levels") && i + 1 < argc) {
      levels = atoi(argv[++i]);
      if (levels < 1) levels = 1;
    } else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = atoi(argv[++i]);
      if (repeat < 1) repeat = 1;
    } else if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      usage(stdout);
      return 0;
    } else {
      usage(stderr);
      return 2;
    }
  }
  if (n_meshes == 0) {
    const int def[3][2] = {{2, 20}, {4, 80}, {8, 320}};
    memcpy(meshes, def, sizeof def);
    n_meshes = 3;
  }

  hfdea_scenario *base = NULL;
  hfdea_diagnostics *diag = hfdea_diagnostics_create();
  if (hfdea_scenario_load(scenario_path, NULL, 0, &base, diag) != HFDEA_OK) {
    fprintf(stderr, "bench_static: cannot load %s\n", scenario_path);
    hfdea_diagnostics_print(diag, stderr);
    hfdea_error_print(stderr);
    hfdea_diagnostics_free(&diag);
    return 2;
  }
  hfdea_diagnostics_free(&diag);
  base->output.plots = 0;
  base->output.fields = HFDEA_FIELDS_NONE;

  bench_case cases[MAX_CASES];
  int nc = 0;
  for (int k = 0; k < n_meshes; k++)
    cases[nc++] = (bench_case){.model = HFDEA_MODEL_AXISYMMETRIC, .nr = meshes[k][0],
                               .nz = meshes[k][1]};
  /* the long-fiber model at each distinct radial count */
  for (int k = 0; k < n_meshes; k++) {
    int seen = 0;
    for (int j = 0; j < k; j++) seen |= meshes[j][0] == meshes[k][0];
    if (!seen) cases[nc++] = (bench_case){.model = HFDEA_MODEL_LONG_FIBER, .nr = meshes[k][0]};
  }
  cases[nc++] = (bench_case){.model = HFDEA_MODEL_ANALYTIC, .nr = 1};

  printf("bench_static: %s\n", scenario_path);
  {
    const hfdea_protocol *p = &base->protocol;
    int n = (int)((p->max - p->start) / p->step + 0.5) + 1;
    if (n > levels) n = levels;
    if (n > MAX_LEVELS) n = MAX_LEVELS;
    const double top = p->start + (n - 1) * p->step > p->max ? p->max : p->start + (n - 1) * p->step;
    printf("  fiber: A = %g um, B = %g um, L0 = %g mm, hanging mass %g g; static levels %g V .. "
           "%g V step %g V (%d levels); repeat %d (fastest kept)\n",
           base->geometry.inner_radius * 1e6, base->geometry.outer_radius * 1e6,
           base->geometry.length * 1e3, base->load.hanging_mass * 1e3, p->start, top, p->step, n,
           repeat);
  }
  fflush(stdout);
  int failures = 0;
  for (int c = 0; c < nc; c++) {
    bench_case best = cases[c];
    for (int r = 0; r < repeat; r++) {
      bench_case t = cases[c];
      run_case(base, &t, levels);
      if (!t.ok) {
        best = t;
        break;
      }
      if (r == 0 || t.total_s < best.total_s) best = t;
    }
    cases[c] = best;
    if (!best.ok) failures++;
    char mesh[32] = "-";
    if (best.model == HFDEA_MODEL_AXISYMMETRIC) snprintf(mesh, sizeof mesh, "%dx%d", best.nr, best.nz);
    else if (best.model == HFDEA_MODEL_LONG_FIBER) snprintf(mesh, sizeof mesh, "%dx-", best.nr);
    fprintf(stderr, "  done: %s %s  %.3f s%s%s\n", model_label(best.model), mesh, best.total_s,
            best.ok ? "" : "  FAILED: ", best.ok ? "" : best.error);
  }

  /* ---- table ---- */
  printf("\n%-12s %-7s %8s %9s %4s %-30s %6s %6s %6s %9s %9s %9s %9s %12s\n", "model", "mesh",
         "unknowns", "nnz", "ref", "Newton per level", "Newton", "F-ev", "J-ev", "assembly",
         "KLU+KIN", "KINSol", "total", "axial strain");
  printf("%-12s %-7s %8s %9s %4s %-30s %6s %6s %6s %9s %9s %9s %9s %12s\n", "", "RxA", "", "",
         "", "(0 V .. top level)", "total", "", "", "s", "s", "s", "s", "at top");
  for (int c = 0; c < nc; c++) {
    const bench_case *b = &cases[c];
    char mesh[32], per[128] = "";
    if (b->model == HFDEA_MODEL_AXISYMMETRIC) snprintf(mesh, sizeof mesh, "%dx%d", b->nr, b->nz);
    else if (b->model == HFDEA_MODEL_LONG_FIBER) snprintf(mesh, sizeof mesh, "%dx-", b->nr);
    else snprintf(mesh, sizeof mesh, "-");
    if (!b->ok) {
      printf("%-12s %-7s FAILED: %s\n", model_label(b->model), mesh, b->error);
      continue;
    }
    size_t len = 0;
    for (int k = 0; k < b->n_levels && len + 8 < sizeof per; k++)
      len += (size_t)snprintf(per + len, sizeof per - len, "%s%d", k ? " " : "", b->newton_level[k]);
    if (b->model == HFDEA_MODEL_ANALYTIC) {
      printf("%-12s %-7s %8s %9s %4d %-30s %6ld %6s %6s %9s %9s %9s %9.4f %12.6f\n",
             model_label(b->model), mesh, "-", "-", b->newton_ref, per, b->newton_total, "-",
             "-", "-", "-", "-", b->total_s, b->strain_top);
      continue;
    }
    const double assembly = b->residual_s + b->jacobian_s;
    printf("%-12s %-7s %8ld %9ld %4d %-30s %6ld %6ld %6ld %9.4f %9.4f %9.4f %9.4f %12.6f\n",
           model_label(b->model), mesh, b->n, b->nnz, b->newton_ref, per, b->newton_total,
           b->residual_evals, b->jacobian_evals, assembly, b->kinsol_s - assembly, b->kinsol_s,
           b->total_s, b->strain_top);
  }
  printf("\nassembly = residual + Jacobian assembly; KLU+KIN = KINSol time - assembly\n"
         "(KLU factorizations and solves, line search, vector ops); total = wall time of the\n"
         "case incl. model setup and the loaded 0 V reference.  ref = Newton iterations of\n"
         "the loaded reference (0 V, hanging mass ramped on).  Axial strain at %g V relative\n"
         "to the loaded 0 V state.  Analytic: Newton counts are of its scalar solves.\n",
         cases[0].v_top);
  if (n_meshes > 0 && cases[0].ok) {
    printf("\nassembly split (residual / Jacobian, s):\n");
    for (int c = 0; c < nc; c++) {
      const bench_case *b = &cases[c];
      if (!b->ok || b->model == HFDEA_MODEL_ANALYTIC) continue;
      char mesh[32];
      if (b->model == HFDEA_MODEL_AXISYMMETRIC) snprintf(mesh, sizeof mesh, "%dx%d", b->nr, b->nz);
      else snprintf(mesh, sizeof mesh, "%dx-", b->nr);
      printf("  %-12s %-7s residual %8.4f (%ld evals, %.3g ms each)  Jacobian %8.4f (%ld "
             "evals, %.3g ms each)\n",
             model_label(b->model), mesh, b->residual_s, b->residual_evals,
             b->residual_evals ? 1e3 * b->residual_s / b->residual_evals : 0.0, b->jacobian_s,
             b->jacobian_evals, b->jacobian_evals ? 1e3 * b->jacobian_s / b->jacobian_evals : 0.0);
    }
  }
  printf("\nKLU inside KINSol (the solver's own counts, cumulative s):\n");
  for (int c = 0; c < nc; c++) {
    const bench_case *b = &cases[c];
    if (!b->ok || b->model == HFDEA_MODEL_ANALYTIC) continue;
    char mesh[32];
    if (b->model == HFDEA_MODEL_AXISYMMETRIC) snprintf(mesh, sizeof mesh, "%dx%d", b->nr, b->nz);
    else snprintf(mesh, sizeof mesh, "%dx-", b->nr);
    const hfdea_klu_stats *k = &b->klu;
    const double klu = k->analyze_seconds + k->factor_seconds + k->refactor_seconds +
                       k->solve_seconds;
    printf("  %-12s %-7s analyze %ld (%.4f)  factor %ld (%.4f)  refactor %ld (%.4f)  solve %ld "
           "(%.4f)  KLU %.4f  KINSOL rest %.4f\n",
           model_label(b->model), mesh, k->analyses, k->analyze_seconds, k->factorizations,
           k->factor_seconds, k->refactorizations, k->refactor_seconds, k->solves,
           k->solve_seconds, klu, b->kinsol_s - b->residual_s - b->jacobian_s - klu);
  }
  printf("\nKLU alone on the Jacobian of the final state (one call each, s):\n");
  for (int c = 0; c < nc; c++) {
    const bench_case *b = &cases[c];
    if (!b->ok || !b->have_klu) continue;
    char mesh[32];
    if (b->model == HFDEA_MODEL_AXISYMMETRIC) snprintf(mesh, sizeof mesh, "%dx%d", b->nr, b->nz);
    else snprintf(mesh, sizeof mesh, "%dx-", b->nr);
    printf("  %-12s %-7s nnz(J) %8ld  nnz(L+U) %10.0f (fill %5.1fx)  analyze %8.4f  factor "
           "%8.4f  refactor %8.4f  solve %8.5f\n",
           model_label(b->model), mesh, b->nnz, b->lu_nnz, b->lu_nnz / (double)b->nnz,
           b->t_analyze, b->t_factor, b->t_refactor, b->t_solve);
  }
  hfdea_scenario_free(&base);
  return failures ? 1 : 0;
}
