/* A multigrid preconditioner prototype for the axisymmetric model's static
 * Jacobian (issue 16: can an iterative solver make the held fiber's cost
 * per level grow as N^<=1.1 when the wall is refined, where KLU's grows as
 * N^1.6?).  A bench prototype, not wired into the solvers.
 *
 * The wall's elements are long in z and thin in r, so the strong coupling
 * is across the wall.  The robust pairing for that is line relaxation in
 * the strong direction with semicoarsening in the other:
 *   - levels coarsen in z only (nz, nz/2, ...; stop where nz is odd or
 *     small); the prolongation is the Q2 Lagrange interpolation in Z of
 *     u_r, u_z and φ and the linear one of the Q1 pressure, row by row
 *     of the mesh, and maps each global unknown (w, V_e) to itself;
 *   - coarse operators are Galerkin products A_c = Pᵀ A P (pattern once,
 *     values per Jacobian);
 *   - the smoother is multiplicative block Gauss–Seidel over overlapping
 *     radial strips (strip s of a level: every free dof of node rows 2s,
 *     2s+1, 2s+2, a whole line across the wall), each strip's submatrix
 *     factored by KLU; forward before the coarse correction, backward
 *     after; the global unknowns get a point update first;
 *   - the coarsest level is factored by KLU;
 *   - one V-cycle is the right preconditioner of restarted GMRES.
 *
 * Matrices are CSR with 32-bit indices (the largest case, 3e5 unknowns,
 * has 2e7 entries).  KLU is given a CSR matrix as if it were CSC, so it
 * factors the transpose, and klu_tsolve applies the inverse of the CSR
 * matrix itself. */
#ifndef HFDEA_BENCH_MG_H
#define HFDEA_BENCH_MG_H

#include <stddef.h>

#include "model/model.h"

/* A sparse matrix in CSR: rows 0..n-1, columns 0..m-1, rows sorted. */
typedef struct mg_csr {
  int n, m;
  int *p, *j; /* n + 1 row starts, p[n] column indices */
  double *x;  /* p[n] values (NULL for a pattern)      */
} mg_csr;

void mg_csr_free(mg_csr *a);

/* y = A x (n) and r = b - A x (n). */
void mg_csr_apply(const mg_csr *a, const double *x, double *y);
void mg_csr_residual(const mg_csr *a, const double *x, const double *b, double *r);

/* C = A B, pattern only (rows sorted), then values.
 *   a, b  in   A (n x k) and B (k x m); symbolic reads their patterns
 *   c     out  the product (mg_csr_free); numeric fills c->x
 * Return 0, or -1 out of memory. */
int mg_spgemm_symbolic(const mg_csr *a, const mg_csr *b, mg_csr *c);
int mg_spgemm_numeric(const mg_csr *a, const mg_csr *b, mg_csr *c);

/* Aᵀ with its values (t: mg_csr_free).  Returns 0 or -1. */
int mg_csr_transpose(const mg_csr *a, mg_csr *t);

/* A level's layout: its element counts, node Z and dof map (owned copies). */
typedef struct mg_layout {
  int nr, nz, nodes_r, nodes_z;
  int n;                 /* unknowns of the level                       */
  double *Z;             /* nodes_r nodes_z                             */
  int (*dof)[4];         /* node -> u_r, u_z, φ, p dof, or -1           */
  unsigned char *global; /* n: 1 where no single node holds the dof     */
} mg_layout;

void mg_layout_free(mg_layout *l);

/* The fine layout of an axisymmetric model (view: its layout accessor).
 * Returns 0, or < 0 (an HFDEA_ERR_* code: not axisymmetric, memory). */
int mg_layout_from_model(const hfdea_model *m, mg_layout *out);

/* The next coarser layout (nz / 2 element rows) and the prolongation P
 * (fine n x coarse n) from it.
 *   fine          in   the layout (nz even)
 *   coarse        out  its layout (mg_layout_free)
 *   keep_globals  in   1: the global unknowns map to themselves; 0: they
 *                      are left out of the coarse levels (their rows are
 *                      identity rows: fixed mode), as eliminated dofs are
 *   P             out  the prolongation, with values (mg_csr_free)
 * Returns 0, or -1 (nz odd, memory). */
int mg_coarsen(const mg_layout *fine, mg_layout *coarse, int keep_globals, mg_csr *P);

/* Options of the hierarchy. */
typedef struct mg_options {
  int min_rows;      /* stop coarsening at this many element rows or fewer (>= 1) */
  int max_levels;    /* at most this many levels (>= 1)                         */
  int sweeps;        /* smoothing sweeps before and after the coarse correction  */
  int cycle_index;   /* coarse-level cycles per correction: 1 (or 0) V, 2 W     */
  int fixed_globals; /* 1: the globals' rows are identity rows (held length and
                        voltage): the coarse levels leave them out            */
  double damping;    /* strip updates x += damping d; 0 means 1 (undamped)       */
  int no_overlap;    /* 1: strips of node rows 2s+1, 2s+2 (the first also 2s),
                        a partition; 0: each strip also holds row 2s          */
} mg_options;

typedef struct mg_hierarchy mg_hierarchy;

/* What a setup and the hierarchy cost. */
typedef struct mg_stats {
  int levels;
  int n_coarsest;          /* unknowns of the coarsest level             */
  double symbolic_seconds; /* patterns: products, strips, KLU analyses   */
  double numeric_seconds;  /* last mg_setup_numeric: products, factors   */
  size_t operator_bytes;   /* level operators, P, R, A P                 */
  size_t factor_bytes;     /* KLU's memory for the strips and coarsest   */
  long strips;             /* strips over all smoothed levels            */
} mg_stats;

/* Build the hierarchy's patterns for the fine operator's pattern.
 *   fine  in   the fine layout (copied)
 *   a     in   the fine operator's pattern (CSR, n = fine->n; copied)
 *   opt   in   options
 *   out   out  the hierarchy (mg_free)
 * Returns 0, or < 0 (memory, a KLU analysis failed). */
int mg_create(const mg_layout *fine, const mg_csr *a, const mg_options *opt, mg_hierarchy **out);

/* Take the fine operator's values (ax: in a's pattern's order) and form
 * the coarse operators and every factorization (refactorizations after the
 * first).  Returns 0, or < 0 (a singular strip or coarsest matrix). */
int mg_setup_numeric(mg_hierarchy *h, const double *ax);

/* One V-cycle: x = M⁻¹ b on the fine level (b, x: n; x overwritten). */
void mg_vcycle(mg_hierarchy *h, const double *b, double *x);

/* The fine operator (values of the last setup). */
const mg_csr *mg_fine_operator(const mg_hierarchy *h);

/* The operator and prolongation of level l (0: fine; P of the coarsest is
 * empty), for the tests.  Returns NULL past the last level. */
const mg_csr *mg_level_operator(const mg_hierarchy *h, int l);
const mg_csr *mg_level_prolongation(const mg_hierarchy *h, int l);

void mg_get_stats(const mg_hierarchy *h, mg_stats *st);
void mg_free(mg_hierarchy **h);

/* Restarted GMRES, right-preconditioned by the V-cycle, from x = 0.
 *   h        in   the hierarchy (its fine operator is A)
 *   b        in   n
 *   x        out  n
 *   restart  in   Krylov vectors per cycle
 *   rtol     in   stop at ||b - A x||_2 <= rtol ||b||_2 (the true residual)
 *   max_it   in   at most this many iterations
 *   its      out  iterations (each one V-cycle and one product)
 *   relres   out  the true relative residual at the end
 *   history  out  NULL, or max_it: the rotations' estimate of the relative
 *                 residual after each iteration (the first *its written)
 * Returns 0 (converged), 1 (max_it reached), -1 (memory). */
int mg_gmres(mg_hierarchy *h, const double *b, double *x, int restart, double rtol, int max_it,
             int *its, double *relres, double *history);

#endif
