/* The multigrid prototype's hierarchy and V-cycle (mg.h): Galerkin coarse
 * operators, the radial-strip block Gauss–Seidel smoother and the coarsest
 * level's KLU factors.
 *
 * A strip's submatrix is gathered from its level's operator through slots
 * found once (the strip's dofs are increasing and the operator's rows are
 * sorted, so the submatrix's rows come out sorted), and KLU analyses it
 * once and refactors it per Jacobian.  Strips overlap by one node row (the
 * even rows, where neighbouring elements meet), so the sweep is an
 * overlapping multiplicative Schwarz method over lines across the wall.
 * (Without the overlap, mg_options.no_overlap, a cycle is half as dear but
 * stagnates on fine rows: bench/README.md.) */
#include <klu.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/clock.h"
#include "hfdea/status.h"
#include "mg.h"

typedef struct mg_strip {
  int n;      /* dofs                                               */
  int *dof;   /* n level dofs, increasing                           */
  int *p, *i; /* the submatrix's CSR rows (KLU reads the transpose) */
  double *x;
  int *slot; /* p[n]: the level operator's entry each value copies  */
  klu_symbolic *sym;
  klu_numeric *num;
} mg_strip;

typedef struct mg_level {
  mg_layout lay;
  mg_csr A;        /* the operator                                    */
  mg_csr P, R, AP; /* to the next coarser level: P, R = Pᵀ, A P        */
  int n_strips;
  mg_strip *strip;
  int n_globals, *globals, *gdiag; /* global dofs, their diagonal slots */
  double *x, *b, *r, *w, *loc;     /* work (loc: the largest strip)    */
  double *e, *f;                   /* work of a W-cycle's second visit */
} mg_level;

struct mg_hierarchy {
  int n_levels;
  mg_level *lv;
  mg_options opt;
  klu_common kc;
  klu_symbolic *csym; /* the coarsest level's factors */
  klu_numeric *cnum;
  int factored;
  mg_stats st;
};

/* Strip s: node rows 2s+1, 2s+2 and, overlapping its neighbour (or as the
 * first strip), 2s. */
static int strip_create(mg_level *L, int s, int overlap, int *loc_of, mg_strip *st) {
  const mg_layout *y = &L->lay;
  const int j0 = overlap || s == 0 ? 2 * s : 2 * s + 1;
  int n = 0;
  for (int j = j0; j <= 2 * s + 2; j++)
    for (int i = 0; i < y->nodes_r; i++)
      for (int q = 0; q < 4; q++) {
        const int d = y->dof[i + y->nodes_r * j][q];
        if (d >= 0 && !y->global[d]) n++;
      }
  st->n = n;
  st->dof = malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
  if (!st->dof) return -1;
  n = 0;
  for (int d = 0; d < L->A.n; d++) loc_of[d] = 0;
  for (int j = j0; j <= 2 * s + 2; j++)
    for (int i = 0; i < y->nodes_r; i++)
      for (int q = 0; q < 4; q++) {
        const int d = y->dof[i + y->nodes_r * j][q];
        if (d >= 0 && !y->global[d]) loc_of[d] = 1;
      }
  for (int d = 0; d < L->A.n; d++)
    if (loc_of[d]) st->dof[n++] = d;
  for (int d = 0; d < L->A.n; d++) loc_of[d] = -1;
  for (int k = 0; k < n; k++) loc_of[st->dof[k]] = k;
  int nnz = 0;
  for (int k = 0; k < n; k++)
    for (int t = L->A.p[st->dof[k]]; t < L->A.p[st->dof[k] + 1]; t++) nnz += loc_of[L->A.j[t]] >= 0;
  st->p = malloc(sizeof(int) * (size_t)(n + 1));
  st->i = malloc(sizeof(int) * (size_t)(nnz > 0 ? nnz : 1));
  st->x = malloc(sizeof(double) * (size_t)(nnz > 0 ? nnz : 1));
  st->slot = malloc(sizeof(int) * (size_t)(nnz > 0 ? nnz : 1));
  if (!st->p || !st->i || !st->x || !st->slot) return -1;
  nnz = 0;
  for (int k = 0; k < n; k++) {
    st->p[k] = nnz;
    for (int t = L->A.p[st->dof[k]]; t < L->A.p[st->dof[k] + 1]; t++)
      if (loc_of[L->A.j[t]] >= 0) {
        st->i[nnz] = loc_of[L->A.j[t]];
        st->slot[nnz++] = t;
      }
  }
  st->p[n] = nnz;
  for (int k = 0; k < n; k++) loc_of[st->dof[k]] = -1;
  return 0;
}

static void strip_free(mg_strip *st, klu_common *kc) {
  if (st->num) klu_free_numeric(&st->num, kc);
  if (st->sym) klu_free_symbolic(&st->sym, kc);
  free(st->dof);
  free(st->p);
  free(st->i);
  free(st->x);
  free(st->slot);
}

/* Strips, globals and work of a smoothed level (every level but the last). */
static int level_smoother(mg_hierarchy *h, mg_level *L) {
  const int n = L->A.n;
  int *loc_of = malloc(sizeof(int) * (size_t)n);
  L->n_strips = L->lay.nz;
  L->strip = calloc((size_t)L->n_strips, sizeof(mg_strip));
  if (!loc_of || !L->strip) {
    free(loc_of);
    return -1;
  }
  int big = 1;
  for (int s = 0; s < L->n_strips; s++) {
    mg_strip *st = &L->strip[s];
    if (strip_create(L, s, !h->opt.no_overlap, loc_of, st) != 0) {
      free(loc_of);
      return -1;
    }
    st->sym = klu_analyze(st->n, st->p, st->i, &h->kc);
    if (!st->sym) {
      free(loc_of);
      return -1;
    }
    if (st->n > big) big = st->n;
  }
  free(loc_of);
  L->n_globals = 0;
  for (int d = 0; d < n; d++) L->n_globals += L->lay.global[d];
  L->globals = malloc(sizeof(int) * (size_t)(L->n_globals + 1));
  L->gdiag = malloc(sizeof(int) * (size_t)(L->n_globals + 1));
  L->loc = malloc(sizeof(double) * (size_t)big);
  if (!L->globals || !L->gdiag || !L->loc) return -1;
  for (int d = 0, g = 0; d < n; d++)
    if (L->lay.global[d]) {
      L->globals[g] = d;
      L->gdiag[g] = -1;
      for (int t = L->A.p[d]; t < L->A.p[d + 1]; t++)
        if (L->A.j[t] == d) L->gdiag[g] = t;
      g++;
    }
  h->st.strips += L->n_strips;
  return 0;
}

static int level_work(mg_level *L) {
  const size_t n = (size_t)(L->A.n > 0 ? L->A.n : 1);
  L->x = malloc(sizeof(double) * n);
  L->b = malloc(sizeof(double) * n);
  L->r = malloc(sizeof(double) * n);
  L->w = malloc(sizeof(double) * n);
  L->e = malloc(sizeof(double) * n);
  L->f = malloc(sizeof(double) * n);
  return L->x && L->b && L->r && L->w && L->e && L->f ? 0 : -1;
}

static int csr_copy_pattern(const mg_csr *a, mg_csr *c) {
  *c = (mg_csr){.n = a->n, .m = a->m};
  c->p = malloc(sizeof(int) * (size_t)(a->n + 1));
  c->j = malloc(sizeof(int) * (size_t)(a->p[a->n] > 0 ? a->p[a->n] : 1));
  c->x = calloc((size_t)(a->p[a->n] > 0 ? a->p[a->n] : 1), sizeof(double));
  if (!c->p || !c->j || !c->x) return -1;
  memcpy(c->p, a->p, sizeof(int) * (size_t)(a->n + 1));
  memcpy(c->j, a->j, sizeof(int) * (size_t)a->p[a->n]);
  return 0;
}

static size_t csr_bytes(const mg_csr *a) {
  return a->p ? sizeof(int) * (size_t)(a->n + 1) +
                    (sizeof(int) + sizeof(double)) * (size_t)a->p[a->n]
              : 0;
}

/* Levels: coarsen the layout while the rows allow it, the Galerkin patterns. */
static int build_levels(mg_hierarchy *h, const mg_layout *fine, const mg_csr *a) {
  const int max = h->opt.max_levels > 0 ? h->opt.max_levels : 1;
  h->lv = calloc((size_t)max, sizeof(mg_level));
  if (!h->lv) return -1;
  mg_level *L = &h->lv[0];
  h->n_levels = 1;
  if (csr_copy_pattern(a, &L->A) != 0) return -1;
  L->lay = *fine; /* a deep copy below */
  L->lay.Z = NULL;
  L->lay.dof = NULL;
  L->lay.global = NULL;
  {
    const size_t nodes = (size_t)fine->nodes_r * (size_t)fine->nodes_z;
    L->lay.Z = malloc(sizeof(double) * nodes);
    L->lay.dof = malloc(sizeof(*fine->dof) * nodes);
    L->lay.global = malloc((size_t)fine->n + 1);
    if (!L->lay.Z || !L->lay.dof || !L->lay.global) return -1;
    memcpy(L->lay.Z, fine->Z, sizeof(double) * nodes);
    memcpy(L->lay.dof, fine->dof, sizeof(*fine->dof) * nodes);
    memcpy(L->lay.global, fine->global, (size_t)fine->n);
  }
  while (h->n_levels < max && L->lay.nz % 2 == 0 && L->lay.nz / 2 >= h->opt.min_rows) {
    mg_level *C = &h->lv[h->n_levels];
    if (mg_coarsen(&L->lay, &C->lay, !h->opt.fixed_globals, &L->P) != 0) return -1;
    h->n_levels++; /* mg_free frees what follows if it fails */
    if (mg_csr_transpose(&L->P, &L->R) != 0) return -1;
    if (mg_spgemm_symbolic(&L->A, &L->P, &L->AP) != 0) return -1;
    if (mg_spgemm_symbolic(&L->R, &L->AP, &C->A) != 0) return -1;
    L = C;
  }
  return 0;
}

int mg_create(const mg_layout *fine, const mg_csr *a, const mg_options *opt, mg_hierarchy **out) {
  *out = NULL;
  mg_hierarchy *h = calloc(1, sizeof *h);
  if (!h) HFDEA_ERROR(HFDEA_ERR_MEMORY, "mg hierarchy");
  h->opt = *opt;
  klu_defaults(&h->kc);
  const double t0 = hfdea_wall_clock();
  int rc = build_levels(h, fine, a);
  for (int l = 0; rc == 0 && l < h->n_levels; l++) {
    rc = level_work(&h->lv[l]);
    if (rc == 0 && l + 1 < h->n_levels) rc = level_smoother(h, &h->lv[l]);
  }
  if (rc == 0) {
    const mg_csr *C = &h->lv[h->n_levels - 1].A;
    h->csym = klu_analyze(C->n, C->p, C->j, &h->kc);
    if (!h->csym) rc = -1;
  }
  h->st.symbolic_seconds = hfdea_wall_clock() - t0;
  h->st.levels = h->n_levels;
  h->st.n_coarsest = h->n_levels > 0 ? h->lv[h->n_levels - 1].A.n : 0;
  *out = h;
  if (rc != 0) {
    mg_free(out);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "mg hierarchy: out of memory or a KLU analysis failed");
  }
  return HFDEA_OK;
}

static int factor(klu_symbolic *sym, klu_numeric **num, const mg_csr *pat, double *x,
                  klu_common *kc) {
  if (*num) return klu_refactor(pat->p, pat->j, x, sym, *num, kc) ? 0 : -1;
  *num = klu_factor(pat->p, pat->j, x, sym, kc);
  return *num ? 0 : -1;
}

int mg_setup_numeric(mg_hierarchy *h, const double *ax) {
  const double t0 = hfdea_wall_clock();
  mg_level *F = &h->lv[0];
  memcpy(F->A.x, ax, sizeof(double) * (size_t)F->A.p[F->A.n]);
  for (int l = 0; l + 1 < h->n_levels; l++) {
    mg_level *L = &h->lv[l];
    if (mg_spgemm_numeric(&L->A, &L->P, &L->AP) != 0 ||
        mg_spgemm_numeric(&L->R, &L->AP, &h->lv[l + 1].A) != 0)
      HFDEA_ERROR(HFDEA_ERR_MEMORY, "mg Galerkin product");
    for (int s = 0; s < L->n_strips; s++) {
      mg_strip *st = &L->strip[s];
      for (int k = 0; k < st->p[st->n]; k++) st->x[k] = L->A.x[st->slot[k]];
      const mg_csr pat = {.n = st->n, .m = st->n, .p = st->p, .j = st->i};
      if (factor(st->sym, &st->num, &pat, st->x, &h->kc) != 0)
        HFDEA_ERROR(HFDEA_ERR_SOLVER, "mg: strip %d of level %d is singular (KLU status %d)", s, l,
                    h->kc.status);
    }
  }
  mg_level *C = &h->lv[h->n_levels - 1];
  if (factor(h->csym, &h->cnum, &C->A, C->A.x, &h->kc) != 0)
    HFDEA_ERROR(HFDEA_ERR_SOLVER, "mg: the coarsest matrix is singular (KLU status %d)",
                h->kc.status);
  h->factored = 1;
  h->st.numeric_seconds = hfdea_wall_clock() - t0;
  return HFDEA_OK;
}

/* Point updates of the global unknowns (their rows are identity rows in
 * fixed mode, so one update makes them exact). */
static void smooth_globals(mg_level *L, const double *b, double *x) {
  for (int g = 0; g < L->n_globals; g++) {
    const int d = L->globals[g];
    if (L->gdiag[g] < 0 || L->A.x[L->gdiag[g]] == 0.0) continue;
    double r = b[d];
    for (int t = L->A.p[d]; t < L->A.p[d + 1]; t++) r -= L->A.x[t] * x[L->A.j[t]];
    x[d] += r / L->A.x[L->gdiag[g]];
  }
}

static void smooth_strip(mg_level *L, mg_strip *st, const double *b, double *x, double omega,
                         klu_common *kc) {
  for (int k = 0; k < st->n; k++) {
    const int d = st->dof[k];
    double r = b[d];
    for (int t = L->A.p[d]; t < L->A.p[d + 1]; t++) r -= L->A.x[t] * x[L->A.j[t]];
    L->loc[k] = r;
  }
  klu_tsolve(st->sym, st->num, st->n, 1, L->loc, kc);
  for (int k = 0; k < st->n; k++) x[st->dof[k]] += omega * L->loc[k];
}

static void cycle(mg_hierarchy *h, int l, const double *b, double *x) {
  mg_level *L = &h->lv[l];
  if (l == h->n_levels - 1) {
    memcpy(x, b, sizeof(double) * (size_t)L->A.n);
    klu_tsolve(h->csym, h->cnum, L->A.n, 1, x, &h->kc);
    return;
  }
  memset(x, 0, sizeof(double) * (size_t)L->A.n);
  const double omega = h->opt.damping > 0.0 ? h->opt.damping : 1.0;
  for (int k = 0; k < h->opt.sweeps; k++) {
    smooth_globals(L, b, x);
    for (int s = 0; s < L->n_strips; s++) smooth_strip(L, &L->strip[s], b, x, omega, &h->kc);
  }
  mg_csr_residual(&L->A, x, b, L->r);
  mg_level *C = &h->lv[l + 1];
  mg_csr_apply(&L->R, L->r, C->b);
  cycle(h, l + 1, C->b, C->x);
  for (int k = 1; k < h->opt.cycle_index && l + 1 < h->n_levels - 1; k++) {
    mg_csr_residual(&C->A, C->x, C->b, C->f); /* W-cycle: the coarse level again */
    cycle(h, l + 1, C->f, C->e);
    for (int i = 0; i < C->A.n; i++) C->x[i] += C->e[i];
  }
  mg_csr_apply(&L->P, C->x, L->w);
  for (int i = 0; i < L->A.n; i++) x[i] += L->w[i];
  for (int k = 0; k < h->opt.sweeps; k++) {
    smooth_globals(L, b, x);
    for (int s = L->n_strips - 1; s >= 0; s--) smooth_strip(L, &L->strip[s], b, x, omega, &h->kc);
  }
}

void mg_vcycle(mg_hierarchy *h, const double *b, double *x) { cycle(h, 0, b, x); }

const mg_csr *mg_fine_operator(const mg_hierarchy *h) { return &h->lv[0].A; }

const mg_csr *mg_level_operator(const mg_hierarchy *h, int l) {
  return l >= 0 && l < h->n_levels ? &h->lv[l].A : NULL;
}

const mg_csr *mg_level_prolongation(const mg_hierarchy *h, int l) {
  return l >= 0 && l < h->n_levels ? &h->lv[l].P : NULL;
}

void mg_get_stats(const mg_hierarchy *h, mg_stats *st) {
  *st = h->st;
  st->operator_bytes = 0;
  for (int l = 0; l < h->n_levels; l++) {
    const mg_level *L = &h->lv[l];
    st->operator_bytes +=
        csr_bytes(&L->A) + csr_bytes(&L->P) + csr_bytes(&L->R) + csr_bytes(&L->AP);
    for (int s = 0; s < L->n_strips; s++) /* dofs, rows, columns, values, slots */
      st->operator_bytes +=
          sizeof(int) * (size_t)(2 * L->strip[s].n + 1) +
          (2 * sizeof(int) + sizeof(double)) * (size_t)L->strip[s].p[L->strip[s].n];
  }
  st->factor_bytes = h->kc.memusage;
}

void mg_free(mg_hierarchy **hp) {
  mg_hierarchy *h = *hp;
  if (!h) return;
  if (h->cnum) klu_free_numeric(&h->cnum, &h->kc);
  if (h->csym) klu_free_symbolic(&h->csym, &h->kc);
  for (int l = 0; h->lv && l < h->n_levels; l++) {
    mg_level *L = &h->lv[l];
    for (int s = 0; L->strip && s < L->n_strips; s++) strip_free(&L->strip[s], &h->kc);
    free(L->strip);
    mg_layout_free(&L->lay);
    mg_csr_free(&L->A);
    mg_csr_free(&L->P);
    mg_csr_free(&L->R);
    mg_csr_free(&L->AP);
    free(L->globals);
    free(L->gdiag);
    free(L->x);
    free(L->b);
    free(L->r);
    free(L->w);
    free(L->e);
    free(L->f);
    free(L->loc);
  }
  free(h->lv);
  free(h);
  *hp = NULL;
}
