/* bench_linsol: the sparse direct solvers SuiteSparse offers on hfdea's
 * static Jacobian (the held fiber of bench/peer/fiber1-held.yaml at the
 * long tube's start, clamped or sliding ends), mesh by mesh: KLU with its
 * AMD ordering as the solvers run it, KLU with a banded order along the
 * fiber (reverse Cuthill-McKee), KLU with a METIS nested-dissection
 * ordering (CHOLMOD's), and UMFPACK (multifrontal, BLAS-3 on dense fronts)
 * with its default and METIS orderings.  Prints, per solver: the fill
 * nnz(L+U), the analysis, the first factorization, a refactorization with the
 * same pivots (KLU: klu_refactor; UMFPACK: a numeric factorization on the
 * kept symbolic one) and a solve, each the fastest of --repeat calls, and
 * the relative residual of the solve.  What it measures decides which solver
 * the static and transient solvers use (bench/README.md, issue 16).
 *
 * Usage: bench_linsol [--mesh RxA]... [--clamped] [--repeat K] [--no-klu-metis]
 * Not a ctest test. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cholmod.h>
#include <klu.h>
#include <umfpack.h>

#include "core/clock.h"
#include "klu_time.h"
#include "hfdea/scenario.h"
#include "hfdea/status.h"
#include "model/model.h"

#ifndef HFDEA_BENCH_SCENARIO
#define HFDEA_BENCH_SCENARIO "bench/peer/fiber1-held.yaml"
#endif

enum { MAX_MESHES = 16 };

typedef bench_csc csc;
typedef bench_timing timing;

/* METIS nested dissection of A + Aᵀ through CHOLMOD (perm: n). */
static int metis_order(const csc *A, int *perm) {
  cholmod_common c;
  cholmod_start(&c);
  cholmod_sparse *M = cholmod_allocate_sparse((size_t)A->n, (size_t)A->n, (size_t)A->p[A->n], 1,
                                              1, 0, CHOLMOD_PATTERN, &c);
  memcpy(M->p, A->p, sizeof(int) * (size_t)(A->n + 1));
  memcpy(M->i, A->i, sizeof(int) * (size_t)A->p[A->n]);
  int ok = cholmod_metis(M, NULL, 0, 1, perm, &c);
  cholmod_free_sparse(&M, &c);
  cholmod_finish(&c);
  return ok ? 0 : -1;
}

/* A vertex of more neighbours than this many times sqrt(n) is dense (AMD's
 * own default threshold is 10): the tied unknowns w and V_e couple to a whole
 * end cap or to the whole bore, and a breadth-first sweep through them would
 * jump along the fiber instead of following it. */
#define RCM_DENSE_FACTOR 10.0

static int degree(const csc *A, int v) { return A->p[v + 1] - A->p[v]; }

/* Breadth-first levels from `start` over the pattern of A (structurally
 * symmetric here, so A's columns are the graph), the dense vertices
 * (seen[v] = 2 on entry) left out: order[0 .. count) in visiting order,
 * each level's new vertices by increasing degree (Cuthill-McKee).  Returns
 * the last vertex visited, the farthest from start. */
static int bfs_order(const csc *A, int start, const unsigned char *dense, int *order,
                     unsigned char *seen, int *count) {
  const int n = A->n;
  memcpy(seen, dense, (size_t)n);
  int head = 0, tail = 0, last = start, k = 0;
  for (int root = start; root < n;) {
    if (!seen[root]) {
      seen[root] = 1;
      order[tail++] = root;
    }
    while (head < tail) {
      const int v = order[head++], from = tail;
      last = v;
      for (int q = A->p[v]; q < A->p[v + 1]; q++)
        if (!seen[A->i[q]]) {
          seen[A->i[q]] = 1;
          order[tail++] = A->i[q];
        }
      for (int a = from + 1; a < tail; a++) /* insertion sort: a level is short */
        for (int b = a; b > from && degree(A, order[b]) < degree(A, order[b - 1]); b--) {
          const int t = order[b];
          order[b] = order[b - 1];
          order[b - 1] = t;
        }
    }
    while (k < n && seen[k]) k++; /* a disconnected part: sweep it too */
    root = k;
  }
  *count = tail;
  return last;
}

/* Reverse Cuthill-McKee from a pseudo-peripheral vertex (two sweeps), the
 * dense vertices last: on the thin, long fiber the levels are
 * cross-sections, so this is the banded order along z that the issue asks
 * to weigh against AMD (perm: n). */
static int rcm_order(const csc *A, int *perm) {
  const int n = A->n;
  int *order = malloc(sizeof(int) * (size_t)n), count = 0;
  unsigned char *seen = malloc((size_t)n), *dense = calloc((size_t)n, 1);
  if (!order || !seen || !dense) {
    free(order);
    free(seen);
    free(dense);
    return -1;
  }
  const double dense_degree = RCM_DENSE_FACTOR * sqrt((double)n);
  for (int v = 0; v < n; v++) dense[v] = degree(A, v) > dense_degree ? 2 : 0;
  int start = 0;
  while (start < n - 1 && dense[start]) start++;
  const int far = bfs_order(A, start, dense, order, seen, &count);
  bfs_order(A, far, dense, order, seen, &count);
  for (int k = 0; k < count; k++) perm[k] = order[count - 1 - k];
  for (int v = 0; v < n; v++)
    if (dense[v]) perm[count++] = v;
  free(order);
  free(seen);
  free(dense);
  return 0;
}

static void run_umfpack(const csc *A, const double *b, int ordering, int repeat, timing *t) {
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  control[UMFPACK_ORDERING] = ordering;
  double *x = malloc(sizeof(double) * (size_t)A->n);
  memset(t, 0, sizeof *t);
  for (int r = 0; r < repeat; r++) {
    void *S = NULL, *N = NULL;
    double t0 = hfdea_wall_clock();
    umfpack_di_symbolic(A->n, A->n, A->p, A->i, A->x, &S, control, info);
    bench_keep_min(&t->analyze, hfdea_wall_clock() - t0);
    t0 = hfdea_wall_clock();
    umfpack_di_numeric(A->p, A->i, A->x, S, &N, control, info);
    bench_keep_min(&t->factor, hfdea_wall_clock() - t0);
    t->fill = (long)(info[UMFPACK_LNZ] + info[UMFPACK_UNZ]);
    umfpack_di_free_numeric(&N);
    t0 = hfdea_wall_clock();
    umfpack_di_numeric(A->p, A->i, A->x, S, &N, control, info);
    bench_keep_min(&t->refactor, hfdea_wall_clock() - t0);
    t0 = hfdea_wall_clock();
    umfpack_di_solve(UMFPACK_A, A->p, A->i, A->x, x, b, N, control, info);
    bench_keep_min(&t->solve, hfdea_wall_clock() - t0);
    umfpack_di_free_numeric(&N);
    umfpack_di_free_symbolic(&S);
  }
  t->residual = bench_residual(A, x, b);
  free(x);
}

/* The static Jacobian of scenario s at the long tube's start, in 32 bits. */
static int jacobian(const hfdea_scenario *s, csc *A) {
  hfdea_model *m = NULL;
  HFDEA_CALL(hfdea_model_create(s, &m));
  const hfdea_control c = {.length_control = 1, .length = s->load.prestretch * s->geometry.length};
  m->ops->set_control(m, &c);
  double *x = calloc((size_t)m->n, sizeof(double)), *v = malloc(sizeof(double) * (size_t)m->nnz);
  hfdea_index *cp = malloc(sizeof(hfdea_index) * (size_t)(m->n + 1));
  hfdea_index *ri = malloc(sizeof(hfdea_index) * (size_t)m->nnz);
  const double lambda = s->load.prestretch;
  m->ops->tube_state(m, lambda, s->geometry.inner_radius / sqrt(lambda), 0.0, x);
  int rc = m->ops->jacobian(m, x, cp, ri, v);
  A->n = (int)m->n;
  A->p = malloc(sizeof(int) * (size_t)(m->n + 1));
  A->i = malloc(sizeof(int) * (size_t)m->nnz);
  A->x = v;
  for (hfdea_index j = 0; j <= m->n; j++) A->p[j] = (int)cp[j];
  for (hfdea_index k = 0; k < m->nnz; k++) A->i[k] = (int)ri[k];
  free(x);
  free(cp);
  free(ri);
  hfdea_model_free(&m);
  return rc;
}

static void print_row(const char *mesh, int n, long nnz, const char *name, const timing *t) {
  printf("%-8s %8d %9ld  %-16s %10ld %5.1fx %9.4f %9.4f %9.4f %9.5f %9.1e\n", mesh, n, nnz, name,
         t->fill, (double)t->fill / (double)nnz, t->analyze, t->factor, t->refactor, t->solve,
         t->residual);
  fflush(stdout);
}

int main(int argc, char **argv) {
  int meshes[MAX_MESHES][2], n_meshes = 0, repeat = 2, clamped = 0, klu_metis = 1;
  for (int i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--mesh") && i + 1 < argc && n_meshes < MAX_MESHES &&
        sscanf(argv[i + 1], "%dx%d", &meshes[n_meshes][0], &meshes[n_meshes][1]) == 2) {
      n_meshes++;
      i++;
    } else if (!strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = atoi(argv[++i]) > 0 ? atoi(argv[i]) : 1;
    } else if (!strcmp(argv[i], "--clamped")) {
      clamped = 1;
    } else if (!strcmp(argv[i], "--no-klu-metis")) {
      klu_metis = 0; /* its fill is ~2.7x AMD's: gigabytes at 3e5 unknowns */
    } else {
      fprintf(stderr, "usage: bench_linsol [--mesh RxA]... [--clamped] [--repeat K] "
                      "[--no-klu-metis]\n");
      return 2;
    }
  }
  if (n_meshes == 0) {
    const int def[4][2] = {{4, 86}, {8, 172}, {16, 344}, {32, 688}};
    memcpy(meshes, def, sizeof def);
    n_meshes = 4;
  }
  hfdea_scenario *base = NULL;
  if (bench_load_scenario(HFDEA_BENCH_SCENARIO, &base) != HFDEA_OK) return 2;
  printf("bench_linsol: %s, %s ends, fastest of %d\n", HFDEA_BENCH_SCENARIO,
         clamped ? "clamped" : "sliding", repeat);
  printf("%-8s %8s %9s  %-16s %10s %6s %9s %9s %9s %9s %9s\n", "mesh", "n", "nnz(J)", "solver",
         "nnz(L+U)", "fill", "analyze", "factor", "refactor", "solve", "residual");
  printf("%-8s %8s %9s  %-16s %10s %6s %9s %9s %9s %9s %9s\n", "RxA", "", "", "", "", "", "s",
         "s", "s", "s", "");
  for (int k = 0; k < n_meshes; k++) {
    hfdea_scenario s = *base;
    s.mesh.radial_elements = meshes[k][0];
    s.mesh.axial_elements = meshes[k][1];
    if (clamped) s.ends.top = s.ends.bottom = HFDEA_END_CLAMPED;
    csc A;
    if (jacobian(&s, &A) != HFDEA_OK) {
      hfdea_error_print(stderr);
      return 1;
    }
    char mesh[32];
    snprintf(mesh, sizeof mesh, "%dx%d", meshes[k][0], meshes[k][1]);
    double *b = malloc(sizeof(double) * (size_t)A.n);
    for (int i = 0; i < A.n; i++) b[i] = sin(0.37 * i) + 1.5;
    int *perm = malloc(sizeof(int) * (size_t)A.n);
    timing t;
    const long nnz = A.p[A.n];
    bench_klu_run(&A, b, NULL, repeat, &t);
    print_row(mesh, A.n, nnz, "KLU AMD", &t);
    double t0 = hfdea_wall_clock();
    if (rcm_order(&A, perm) == 0) {
      const double t_rcm = hfdea_wall_clock() - t0;
      bench_klu_run(&A, b, perm, repeat, &t);
      t.analyze += t_rcm;
      print_row(mesh, A.n, nnz, "KLU RCM (band)", &t);
    }
    t0 = hfdea_wall_clock();
    if (klu_metis && metis_order(&A, perm) == 0) {
      const double t_metis = hfdea_wall_clock() - t0;
      bench_klu_run(&A, b, perm, repeat, &t);
      t.analyze += t_metis;
      print_row(mesh, A.n, nnz, "KLU METIS", &t);
    }
    run_umfpack(&A, b, UMFPACK_ORDERING_AMD, repeat, &t);
    print_row(mesh, A.n, nnz, "UMFPACK AMD", &t);
    run_umfpack(&A, b, UMFPACK_ORDERING_METIS, repeat, &t);
    print_row(mesh, A.n, nnz, "UMFPACK METIS", &t);
    free(b);
    free(perm);
    free(A.p);
    free(A.i);
    free(A.x);
  }
  hfdea_scenario_free(&base);
  return 0;
}
