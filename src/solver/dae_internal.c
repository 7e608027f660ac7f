/* The Maxwell branches' internal variables eliminated from the condensed
 * Newton systems (dae_matrix.c), exactly, block by block.
 *
 * The internal variables A evolve by local laws Ȧ + gA(x, A) = 0: the
 * variables of one branch at one Gauss point couple among themselves and to
 * the dofs of their element only.  The condensed system is
 *     [K    K_xA] [δx]   [c_x]
 *     [G_Ax  D  ] [δA] = [c_A],     D = cj I + ∂gA/∂A,
 * and D is block diagonal, so δA = D⁻¹ (c_A − G_Ax δx) and
 *     (K − K_xA D⁻¹ G_Ax) δx = c_x − K_xA D⁻¹ c_A.
 * The Schur complement adds to each element's own block, inside the static
 * pattern: KLU factors a matrix on x (and q) alone, the size of the elastic
 * problem's, instead of one with 3 to 5 times the unknowns (two branches at
 * 9 Gauss points of 4 components each: 72 internal variables per element
 * against ~15 dofs), and its solves stream a correspondingly smaller factor.
 * The blocks are found from the model's pair pattern (variables joined by
 * an internal-internal entry share a block), so the model's numbering is
 * not assumed.  Each block is small and dense: D is factored by LU with
 * partial pivoting, once per Jacobian -- or, where it is diagonal (the
 * Maxwell branches: gA = (A - C̄⁻¹(x))/τ, so D = (cj + 1/τ) I and every
 * block is one variable), divided by, which is what the LU of a diagonal
 * matrix computes.  Consecutive blocks on the same rows and columns (one
 * element's Gauss points and branches) form a run, whose Schur terms go
 * into a dense copy of the element's block, written back once.
 *
 * IDA asks for most of its matrices at a new cj alone (transient_linsol.c),
 * and only D depends on cj.  So the elimination is in two parts: prepare
 * keeps the blocks of a Jacobian (K_xA, G_Ax, D0 = ∂gA/∂A), and apply
 * eliminates them at a cj.  For a run of diagonal blocks the Schur term is
 *     Σ_b Σ_l K_xA[:, l] G_Ax[l, :] / (cj + δ_bl) = Σ_g P_g / (cj + δ_g),
 * the terms grouped by their diagonal δ (one group per branch: δ = 1/τ), so
 * prepare sums the P_g once and apply divides r x c values per group: the
 * elimination at a new cj costs a few element blocks' worth of arithmetic
 * instead of a rank-72 update of every element.  Other blocks (not
 * diagonal) are factored at each apply. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "solver/dae_impl.h"

/* A block of more variables than this is not a local law (the model's
 * branches couple only a point's few components): refused, not factored. */
enum { INTERNAL_BLOCK_MAX = 64 };

enum { PAIR_OTHER = 0, PAIR_KXA, PAIR_GAX, PAIR_GAA };

static hfdea_index find_root(hfdea_index *parent, hfdea_index a) {
  while (parent[a] != a) {
    parent[a] = parent[parent[a]];
    a = parent[a];
  }
  return a;
}

/* Blocks of the internal variables: union-find over the internal-internal
 * pairs, blocks numbered by their smallest variable, variables ascending. */
static int find_blocks(hfdea_dae *dae, hfdea_internal_elim *e) {
  const hfdea_index n = dae->n, na = dae->na;
  hfdea_index *parent = malloc(sizeof(hfdea_index) * (size_t)na);
  e->block_of = malloc(sizeof(hfdea_index) * (size_t)na);
  e->local_of = malloc(sizeof(hfdea_index) * (size_t)na);
  e->var_start = malloc(sizeof(hfdea_index) * (size_t)(na + 1));
  if (!parent || !e->block_of || !e->local_of || !e->var_start) {
    free(parent);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable blocks");
  }
  for (hfdea_index a = 0; a < na; a++) parent[a] = a;
  for (hfdea_index k = 0; k < dae->dyn.n_internal_pairs; k++) {
    const hfdea_index r = dae->dyn.internal_row[k], c = dae->dyn.internal_col[k];
    if (r < n || c < n) continue; /* also skips -1 */
    const hfdea_index ra = find_root(parent, r - n), rc = find_root(parent, c - n);
    if (ra != rc) parent[ra > rc ? ra : rc] = ra > rc ? rc : ra;
  }
  /* the root is a block's smallest variable: number the blocks in its order */
  e->n_blocks = 0;
  for (hfdea_index a = 0; a < na; a++) {
    const hfdea_index root = find_root(parent, a);
    e->block_of[a] = root == a ? e->n_blocks++ : e->block_of[root];
  }
  memset(e->var_start, 0, sizeof(hfdea_index) * (size_t)(e->n_blocks + 1));
  for (hfdea_index a = 0; a < na; a++) e->local_of[a] = e->var_start[e->block_of[a] + 1]++;
  for (hfdea_index b = 0; b < e->n_blocks; b++) {
    if (e->var_start[b + 1] > INTERNAL_BLOCK_MAX) {
      free(parent);
      HFDEA_ERROR(HFDEA_ERR_INTERNAL, "internal variables coupled in a block of %ld (> %d)",
                  (long)e->var_start[b + 1], INTERNAL_BLOCK_MAX);
    }
    e->var_start[b + 1] += e->var_start[b];
  }
  free(parent);
  e->var = malloc(sizeof(hfdea_index) * (size_t)na);
  if (!e->var) HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable blocks");
  for (hfdea_index a = 0; a < na; a++) e->var[e->var_start[e->block_of[a]] + e->local_of[a]] = a;
  return HFDEA_OK;
}

/* Append v to the block's distinct list list[start .. *end) (linear search:
 * a block touches one element's dofs). */
static hfdea_index list_index(hfdea_index *list, hfdea_index start, hfdea_index *end,
                              hfdea_index v) {
  for (hfdea_index i = start; i < *end; i++)
    if (list[i] == v) return i - start;
  list[(*end)++] = v;
  return *end - start - 1;
}

/* Classify every pair and give it its place in its block's dense arrays:
 * K_xA rows and G_Ax columns are each block's distinct static indices. */
static int place_pairs(hfdea_dae *dae, hfdea_internal_elim *e) {
  const hfdea_index n = dae->n, np = dae->dyn.n_internal_pairs, nb = e->n_blocks;
  e->pair_kind = calloc((size_t)np + 1, 1);
  e->pair_block = malloc(sizeof(hfdea_index) * (size_t)(np + 1));
  e->pair_i = malloc(sizeof(hfdea_index) * (size_t)(np + 1));
  e->pair_j = malloc(sizeof(hfdea_index) * (size_t)(np + 1));
  e->row_start = calloc((size_t)nb + 1, sizeof(hfdea_index));
  e->col_start = calloc((size_t)nb + 1, sizeof(hfdea_index));
  if (!e->pair_kind || !e->pair_block || !e->pair_i || !e->pair_j || !e->row_start ||
      !e->col_start)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable pairs");
  /* counts of K_xA and G_Ax pairs per block bound the distinct lists */
  for (hfdea_index k = 0; k < np; k++) {
    const hfdea_index r = dae->dyn.internal_row[k], c = dae->dyn.internal_col[k];
    if (r < 0 || c < 0) continue;
    if (r < n && c >= n) e->row_start[e->block_of[c - n] + 1]++;
    else if (r >= n && c < n) e->col_start[e->block_of[r - n] + 1]++;
  }
  for (hfdea_index b = 0; b < nb; b++) {
    e->row_start[b + 1] += e->row_start[b];
    e->col_start[b + 1] += e->col_start[b];
  }
  e->row = malloc(sizeof(hfdea_index) * (size_t)(e->row_start[nb] + 1));
  e->col = malloc(sizeof(hfdea_index) * (size_t)(e->col_start[nb] + 1));
  hfdea_index *row_end = malloc(sizeof(hfdea_index) * (size_t)(nb + 1));
  hfdea_index *col_end = malloc(sizeof(hfdea_index) * (size_t)(nb + 1));
  if (!e->row || !e->col || !row_end || !col_end) {
    free(row_end);
    free(col_end);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable pairs");
  }
  memcpy(row_end, e->row_start, sizeof(hfdea_index) * (size_t)nb);
  memcpy(col_end, e->col_start, sizeof(hfdea_index) * (size_t)nb);
  for (hfdea_index k = 0; k < np; k++) {
    const hfdea_index r = dae->dyn.internal_row[k], c = dae->dyn.internal_col[k];
    if (r < 0 || c < 0 || (r < n && c < n)) continue;
    const hfdea_index b = e->block_of[(c >= n ? c : r) - n];
    e->pair_block[k] = b;
    if (r < n) {
      e->pair_kind[k] = PAIR_KXA;
      e->pair_i[k] = list_index(e->row, e->row_start[b], &row_end[b], r);
      e->pair_j[k] = e->local_of[c - n];
    } else if (c < n) {
      e->pair_kind[k] = PAIR_GAX;
      e->pair_i[k] = e->local_of[r - n];
      e->pair_j[k] = list_index(e->col, e->col_start[b], &col_end[b], c);
    } else {
      e->pair_kind[k] = PAIR_GAA;
      e->pair_i[k] = e->local_of[r - n];
      e->pair_j[k] = e->local_of[c - n];
    }
  }
  /* a block's distinct rows are row[row_start[b] .. row_end[b]) (the
   * reserved room may be larger), its columns likewise */
  e->row_end = row_end;
  e->col_end = col_end;
  return HFDEA_OK;
}

/* Offsets of each block's dense arrays (K_xA r x m, G_Ax m x c, D m x m,
 * Schur slots r x c). */
static int dense_layout(hfdea_internal_elim *e) {
  const hfdea_index nb = e->n_blocks;
  e->kxa_off = malloc(sizeof(size_t) * (size_t)(nb + 1));
  e->gax_off = malloc(sizeof(size_t) * (size_t)(nb + 1));
  e->d_off = malloc(sizeof(size_t) * (size_t)(nb + 1));
  e->s_off = malloc(sizeof(size_t) * (size_t)(nb + 1));
  if (!e->kxa_off || !e->gax_off || !e->d_off || !e->s_off)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable blocks");
  e->kxa_off[0] = e->gax_off[0] = e->d_off[0] = e->s_off[0] = 0;
  e->work_size = 1;
  for (hfdea_index b = 0; b < nb; b++) {
    const size_t m = (size_t)(e->var_start[b + 1] - e->var_start[b]);
    const size_t r = (size_t)(e->row_end[b] - e->row_start[b]);
    const size_t c = (size_t)(e->col_end[b] - e->col_start[b]);
    e->kxa_off[b + 1] = e->kxa_off[b] + r * m;
    e->gax_off[b + 1] = e->gax_off[b] + m * c;
    e->d_off[b + 1] = e->d_off[b] + m * m;
    e->s_off[b + 1] = e->s_off[b] + r * c;
    if (m * (c > 1 ? c : 1) > e->work_size) e->work_size = m * (c > 1 ? c : 1);
  }
  size_t c_max = 1;
  for (hfdea_index b = 0; b < nb; b++)
    if ((size_t)(e->col_end[b] - e->col_start[b]) > c_max)
      c_max = (size_t)(e->col_end[b] - e->col_start[b]);
  e->dense = malloc(sizeof(double) * (e->kxa_off[nb] + e->gax_off[nb] + e->d_off[nb] + 1));
  e->piv = malloc(sizeof(int) * (size_t)(e->var_start[nb] + 1));
  e->diag = calloc((size_t)nb + 1, 1);
  e->schur_slot = malloc(sizeof(hfdea_index) * (e->s_off[nb] + 1));
  e->work = malloc(sizeof(double) * e->work_size);
  e->row_work = malloc(sizeof(double) * c_max);
  e->d0 = malloc(sizeof(double) * (e->d_off[nb] + 1));
  e->grp_delta = malloc(sizeof(double) * (size_t)(e->var_start[nb] + 1));
  e->grp_off = malloc(sizeof(size_t) * (size_t)(e->var_start[nb] + 1));
  if (!e->dense || !e->piv || !e->diag || !e->schur_slot || !e->work || !e->row_work ||
      !e->d0 || !e->grp_delta || !e->grp_off)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable blocks");
  e->kxa = e->dense;
  e->gax = e->kxa + e->kxa_off[nb];
  e->d = e->gax + e->gax_off[nb];
  return HFDEA_OK;
}

/* Each pair's entry of the dense arrays (after dense_layout). */
static int pair_destinations(const hfdea_dae *dae, hfdea_internal_elim *e) {
  const hfdea_index np = dae->dyn.n_internal_pairs;
  e->pair_dest = malloc(sizeof(size_t) * (size_t)(np + 1));
  if (!e->pair_dest) HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable pairs");
  for (hfdea_index k = 0; k < np; k++) {
    if (e->pair_kind[k] == PAIR_OTHER) {
      e->pair_dest[k] = SIZE_MAX; /* its block, i and j are not set */
      continue;
    }
    const hfdea_index b = e->pair_block[k], i = e->pair_i[k], j = e->pair_j[k];
    const size_t m = (size_t)(e->var_start[b + 1] - e->var_start[b]);
    const size_t c = (size_t)(e->col_end[b] - e->col_start[b]);
    switch (e->pair_kind[k]) {
      case PAIR_KXA: e->pair_dest[k] = (size_t)(e->kxa - e->dense) + e->kxa_off[b] +
                                       (size_t)i * m + (size_t)j; break;
      case PAIR_GAX: e->pair_dest[k] = (size_t)(e->gax - e->dense) + e->gax_off[b] +
                                       (size_t)i * c + (size_t)j; break;
      case PAIR_GAA: e->pair_dest[k] = (size_t)(e->d - e->dense) + e->d_off[b] +
                                       (size_t)i * m + (size_t)j; break;
      default: e->pair_dest[k] = SIZE_MAX; break;
    }
  }
  return HFDEA_OK;
}

/* Do blocks a and b couple to the same rows and columns, in the same order? */
static int same_rows_cols(const hfdea_internal_elim *e, hfdea_index a, hfdea_index b) {
  const hfdea_index r = e->row_end[a] - e->row_start[a], c = e->col_end[a] - e->col_start[a];
  if (r != e->row_end[b] - e->row_start[b] || c != e->col_end[b] - e->col_start[b]) return 0;
  return memcmp(e->row + e->row_start[a], e->row + e->row_start[b],
                sizeof(hfdea_index) * (size_t)r) == 0 &&
         memcmp(e->col + e->col_start[a], e->col + e->col_start[b],
                sizeof(hfdea_index) * (size_t)c) == 0;
}

/* The runs of consecutive blocks on the same rows and columns, and the
 * room for a run's dense Schur block (its rows, its columns). */
static int find_runs(hfdea_internal_elim *e) {
  const hfdea_index nb = e->n_blocks;
  e->run_start = malloc(sizeof(hfdea_index) * (size_t)(nb + 1));
  e->run_fast = calloc((size_t)nb + 1, 1);
  e->grp_start = malloc(sizeof(hfdea_index) * (size_t)(nb + 1));
  if (!e->run_start || !e->run_fast || !e->grp_start)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable runs");
  e->n_runs = 0;
  e->acc_size = 1;
  for (hfdea_index b = 0; b < nb; b++) {
    if (b == 0 || !same_rows_cols(e, b - 1, b)) e->run_start[e->n_runs++] = b;
    const size_t r = (size_t)(e->row_end[b] - e->row_start[b]);
    const size_t c = (size_t)(e->col_end[b] - e->col_start[b]);
    const size_t need = r * c > r + c ? r * c : r + c;
    if (need > e->acc_size) e->acc_size = need;
  }
  e->run_start[e->n_runs] = nb;
  e->acc = malloc(sizeof(double) * e->acc_size);
  if (!e->acc) HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable runs");
  return HFDEA_OK;
}

int hfdea_dae_internal_setup(hfdea_dae *dae) {
  hfdea_internal_elim *e = &dae->elim;
  memset(e, 0, sizeof *e);
  if (dae->na == 0) return HFDEA_OK;
  int rc = find_blocks(dae, e);
  if (rc == HFDEA_OK) rc = place_pairs(dae, e);
  if (rc == HFDEA_OK) rc = dense_layout(e);
  if (rc == HFDEA_OK) rc = pair_destinations(dae, e);
  if (rc == HFDEA_OK) rc = find_runs(e);
  if (rc != HFDEA_OK) hfdea_dae_internal_release(dae);
  return rc;
}

int hfdea_dae_internal_pattern(const hfdea_dae *dae, hfdea_pair_list *pl) {
  const hfdea_internal_elim *e = &dae->elim;
  for (hfdea_index b = 0; b < e->n_blocks; b++)
    for (hfdea_index i = e->row_start[b]; i < e->row_end[b]; i++)
      for (hfdea_index j = e->col_start[b]; j < e->col_end[b]; j++)
        HFDEA_CALL(hfdea_pair_list_add(pl, e->row[i], e->col[j]));
  return HFDEA_OK;
}

void hfdea_dae_internal_slots(hfdea_dae *dae, const hfdea_csc_pattern *P) {
  hfdea_internal_elim *e = &dae->elim;
  for (hfdea_index b = 0; b < e->n_blocks; b++) {
    hfdea_index *slot = e->schur_slot + e->s_off[b];
    for (hfdea_index i = e->row_start[b]; i < e->row_end[b]; i++)
      for (hfdea_index j = e->col_start[b]; j < e->col_end[b]; j++)
        *slot++ = hfdea_csc_slot(P, e->row[i], e->col[j]);
  }
}

/* LU with partial pivoting of the m x m row-major a, in place. */
static int lu_factor(int m, double *a, int *piv) {
  for (int k = 0; k < m; k++) {
    int p = k;
    for (int i = k + 1; i < m; i++)
      if (fabs(a[i * m + k]) > fabs(a[p * m + k])) p = i;
    piv[k] = p;
    if (!(a[p * m + k] != 0.0)) return -1;
    if (p != k)
      for (int j = 0; j < m; j++) {
        const double t = a[k * m + j];
        a[k * m + j] = a[p * m + j];
        a[p * m + j] = t;
      }
    for (int i = k + 1; i < m; i++) {
      const double l = a[i * m + k] /= a[k * m + k];
      for (int j = k + 1; j < m; j++) a[i * m + j] -= l * a[k * m + j];
    }
  }
  return 0;
}

/* Solve with lu_factor's factors for the nrhs columns of the m x nrhs
 * row-major x, in place. */
static void lu_solve(int m, const double *a, const int *piv, int nrhs, double *x) {
  for (int k = 0; k < m; k++)
    if (piv[k] != k)
      for (int j = 0; j < nrhs; j++) {
        const double t = x[k * nrhs + j];
        x[k * nrhs + j] = x[piv[k] * nrhs + j];
        x[piv[k] * nrhs + j] = t;
      }
  for (int i = 1; i < m; i++)
    for (int k = 0; k < i; k++)
      for (int j = 0; j < nrhs; j++) x[i * nrhs + j] -= a[i * m + k] * x[k * nrhs + j];
  for (int i = m - 1; i >= 0; i--) {
    for (int k = i + 1; k < m; k++)
      for (int j = 0; j < nrhs; j++) x[i * nrhs + j] -= a[i * m + k] * x[k * nrhs + j];
    for (int j = 0; j < nrhs; j++) x[i * nrhs + j] /= a[i * m + i];
  }
}

/* The dense blocks from the pair values: K_xA, G_Ax and D0 = ∂gA/∂A. */
static void gather_blocks(hfdea_dae *dae) {
  hfdea_internal_elim *e = &dae->elim;
  const hfdea_index nb = e->n_blocks;
  memset(e->dense, 0, sizeof(double) * (e->kxa_off[nb] + e->gax_off[nb] + e->d_off[nb]));
  for (hfdea_index k = 0; k < dae->dyn.n_internal_pairs; k++)
    if (e->pair_kind[k] != PAIR_OTHER) e->dense[e->pair_dest[k]] += dae->internal_val[k];
  memcpy(e->d0, e->d, sizeof(double) * e->d_off[nb]);
}

/* Is the m x m row-major a diagonal? */
static int is_diagonal(int m, const double *a) {
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++)
      if (i != j && a[i * m + j] != 0.0) return 0;
  return 1;
}

/* T = D⁻¹ G_Ax of block b (m x c, into e->work): D factored in place (or,
 * diagonal, divided by).  Returns 0, or 1 for a singular D. */
static int block_solve(hfdea_internal_elim *e, hfdea_index b, int m, int c) {
  double *d = e->d + e->d_off[b], *T = e->work;
  int *piv = e->piv + e->var_start[b];
  const double *gax = e->gax + e->gax_off[b];
  e->diag[b] = (unsigned char)is_diagonal(m, d);
  if (e->diag[b]) {
    for (int l = 0; l < m; l++) {
      const double dl = d[l * m + l];
      if (!(dl != 0.0)) return 1;
      piv[l] = l;
      for (int j = 0; j < c; j++) T[l * c + j] = gax[l * c + j] / dl;
    }
    return 0;
  }
  if (lu_factor(m, d, piv) != 0) return 1;
  memcpy(T, gax, sizeof(double) * (size_t)(m * c));
  lu_solve(m, d, piv, c, T);
  return 0;
}

/* acc (r x c) -= K_xA T of block b, T = e->work (m x c): each entry's sum
 * over l from 0 in order, as the Schur term's dot product. */
static void schur_subtract(hfdea_internal_elim *e, hfdea_index b, int m, int r, int c,
                           double *acc) {
  const double *kxa = e->kxa + e->kxa_off[b], *T = e->work;
  double *s = e->row_work;
  for (int i = 0; i < r; i++) {
    for (int j = 0; j < c; j++) s[j] = 0.0;
    for (int l = 0; l < m; l++) {
      const double k = kxa[i * m + l];
      const double *Tl = T + l * c;
      for (int j = 0; j < c; j++) s[j] += k * Tl[j];
    }
    double *ai = acc + (size_t)i * (size_t)c;
    for (int j = 0; j < c; j++) ai[j] -= s[j];
  }
}

/* The group of the run's groups [g0, *g1) with diagonal δ: found, or a new
 * one appended. */
static hfdea_index group_of(hfdea_internal_elim *e, hfdea_index g0, hfdea_index *g1,
                            double delta) {
  for (hfdea_index g = g0; g < *g1; g++)
    if (e->grp_delta[g] == delta) return g;
  e->grp_delta[*g1] = delta;
  return (*g1)++;
}

/* The groups of the runs of diagonal blocks and the room for their P. */
static int find_groups(hfdea_internal_elim *e) {
  hfdea_index ng = 0;
  size_t size = 0;
  for (hfdea_index k = 0; k < e->n_runs; k++) {
    const hfdea_index b0 = e->run_start[k], b1 = e->run_start[k + 1];
    e->grp_start[k] = ng;
    int fast = 1;
    for (hfdea_index b = b0; b < b1 && fast; b++) fast = e->diag[b];
    e->run_fast[k] = (unsigned char)fast;
    if (!fast) continue;
    const size_t rc = (size_t)(e->row_end[b0] - e->row_start[b0]) *
                      (size_t)(e->col_end[b0] - e->col_start[b0]);
    for (hfdea_index b = b0; b < b1; b++) {
      const hfdea_index m = e->var_start[b + 1] - e->var_start[b];
      for (hfdea_index l = 0; l < m; l++) {
        const hfdea_index before = ng;
        group_of(e, e->grp_start[k], &ng, e->d0[e->d_off[b] + (size_t)(l * m + l)]);
        if (ng > before) {
          e->grp_off[before] = size;
          size += rc;
        }
      }
    }
  }
  e->grp_start[e->n_runs] = ng;
  if (size > e->grp_P_size) {
    double *P = realloc(e->grp_P, sizeof(double) * size);
    if (!P) HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable Schur terms");
    e->grp_P = P;
    e->grp_P_size = size;
  }
  if (size) memset(e->grp_P, 0, sizeof(double) * size);
  return HFDEA_OK;
}

int hfdea_dae_internal_prepare(hfdea_dae *dae) {
  hfdea_internal_elim *e = &dae->elim;
  if (e->n_blocks == 0) return HFDEA_OK;
  gather_blocks(dae);
  for (hfdea_index b = 0; b < e->n_blocks; b++) {
    const int m = (int)(e->var_start[b + 1] - e->var_start[b]);
    e->diag[b] = (unsigned char)is_diagonal(m, e->d0 + e->d_off[b]);
  }
  HFDEA_CALL(find_groups(e));
  /* P_g = Σ K_xA[:, l] G_Ax[l, :] over the group's terms */
  for (hfdea_index k = 0; k < e->n_runs; k++) {
    if (!e->run_fast[k]) continue;
    const hfdea_index b0 = e->run_start[k], b1 = e->run_start[k + 1];
    const int r = (int)(e->row_end[b0] - e->row_start[b0]);
    const int c = (int)(e->col_end[b0] - e->col_start[b0]);
    hfdea_index g1 = e->grp_start[k + 1];
    for (hfdea_index b = b0; b < b1; b++) {
      const int m = (int)(e->var_start[b + 1] - e->var_start[b]);
      const double *kxa = e->kxa + e->kxa_off[b], *gax = e->gax + e->gax_off[b];
      for (int l = 0; l < m; l++) {
        const hfdea_index g =
            group_of(e, e->grp_start[k], &g1, e->d0[e->d_off[b] + (size_t)(l * m + l)]);
        double *P = e->grp_P + e->grp_off[g];
        const double *gl = gax + l * c;
        for (int i = 0; i < r; i++) {
          const double ki = kxa[i * m + l];
          double *Pi = P + (size_t)i * (size_t)c;
          for (int j = 0; j < c; j++) Pi[j] += ki * gl[j];
        }
      }
    }
  }
  return HFDEA_OK;
}

/* acc -= Σ_g P_g / (cj + δ_g) over run k's groups; 1 for a singular one. */
static int grouped_subtract(const hfdea_internal_elim *e, hfdea_index k, double cj, size_t rc,
                            double *acc) {
  for (hfdea_index g = e->grp_start[k]; g < e->grp_start[k + 1]; g++) {
    const double den = cj + e->grp_delta[g];
    if (!(den != 0.0)) return 1;
    const double *P = e->grp_P + e->grp_off[g];
    for (size_t q = 0; q < rc; q++) acc[q] -= P[q] / den;
  }
  return 0;
}

int hfdea_dae_internal_apply(hfdea_dae *dae, double cj, double *val) {
  hfdea_internal_elim *e = &dae->elim;
  if (e->n_blocks == 0) return 0;
  /* D = D0 + cj I: what the right-hand sides and the recovery divide by (or
   * factor, below) */
  memcpy(e->d, e->d0, sizeof(double) * e->d_off[e->n_blocks]);
  for (hfdea_index b = 0; b < e->n_blocks; b++) {
    const hfdea_index m = e->var_start[b + 1] - e->var_start[b];
    for (hfdea_index l = 0; l < m; l++) e->d[e->d_off[b] + (size_t)(l * m + l)] += cj;
  }
  for (hfdea_index k = 0; k < e->n_runs; k++) {
    const hfdea_index b0 = e->run_start[k], b1 = e->run_start[k + 1];
    const int r = (int)(e->row_end[b0] - e->row_start[b0]);
    const int c = (int)(e->col_end[b0] - e->col_start[b0]);
    const hfdea_index *slot = e->schur_slot + e->s_off[b0];
    double *acc = e->acc;
    for (int q = 0; q < r * c; q++) acc[q] = val[slot[q]];
    if (e->run_fast[k]) {
      if (grouped_subtract(e, k, cj, (size_t)(r * c), acc) != 0) return 1;
    } else {
      for (hfdea_index b = b0; b < b1; b++) {
        const int m = (int)(e->var_start[b + 1] - e->var_start[b]);
        if (block_solve(e, b, m, c) != 0) return 1; /* recoverable: IDA retries a smaller step */
        schur_subtract(e, b, m, r, c, acc);
      }
    }
    for (int q = 0; q < r * c; q++) val[slot[q]] = acc[q];
  }
  return 0;
}

/* u = D⁻¹ u of block b (m values), with the factors of the last Jacobian. */
static void block_apply(const hfdea_internal_elim *e, hfdea_index b, int m, double *u) {
  const double *d = e->d + e->d_off[b];
  if (e->diag[b]) {
    for (int l = 0; l < m; l++) u[l] /= d[l * m + l];
    return;
  }
  lu_solve(m, d, e->piv + e->var_start[b], 1, u);
}

void hfdea_dae_internal_rhs(const hfdea_dae *dae, const double *bA, double *cx) {
  const hfdea_internal_elim *e = &dae->elim;
  for (hfdea_index k = 0; k < e->n_runs; k++) {
    const hfdea_index b0 = e->run_start[k], b1 = e->run_start[k + 1];
    const int r = (int)(e->row_end[b0] - e->row_start[b0]);
    const hfdea_index *row = e->row + e->row_start[b0];
    double *acc = e->acc;
    for (int i = 0; i < r; i++) acc[i] = cx[row[i]];
    for (hfdea_index b = b0; b < b1; b++) {
      const int m = (int)(e->var_start[b + 1] - e->var_start[b]);
      const double *kxa = e->kxa + e->kxa_off[b];
      if (m == 1 && e->diag[b]) {
        /* a variable of its own (the branches): the general path's sums
         * unrolled, "0.0 +" keeping its bits (s = 0, s += k u) */
        const double u0 = bA[e->var[e->var_start[b]]] / e->d[e->d_off[b]];
        for (int i = 0; i < r; i++) acc[i] -= 0.0 + kxa[i] * u0;
        continue;
      }
      double u[INTERNAL_BLOCK_MAX];
      for (int l = 0; l < m; l++) u[l] = bA[e->var[e->var_start[b] + l]];
      block_apply(e, b, m, u);
      for (int i = 0; i < r; i++) {
        double s = 0.0;
        for (int l = 0; l < m; l++) s += kxa[i * m + l] * u[l];
        acc[i] -= s;
      }
    }
    for (int i = 0; i < r; i++) cx[row[i]] = acc[i];
  }
}

void hfdea_dae_internal_recover(const hfdea_dae *dae, const double *bA, const double *dx,
                                double *dA) {
  const hfdea_internal_elim *e = &dae->elim;
  for (hfdea_index k = 0; k < e->n_runs; k++) {
    const hfdea_index b0 = e->run_start[k], b1 = e->run_start[k + 1];
    const int c = (int)(e->col_end[b0] - e->col_start[b0]);
    const hfdea_index *col = e->col + e->col_start[b0];
    double *xc = e->acc;
    for (int j = 0; j < c; j++) xc[j] = dx[col[j]];
    for (hfdea_index b = b0; b < b1; b++) {
      const int m = (int)(e->var_start[b + 1] - e->var_start[b]);
      const double *gax = e->gax + e->gax_off[b];
      if (m == 1 && e->diag[b]) {
        const hfdea_index v = e->var[e->var_start[b]];
        double s = bA[v];
        for (int j = 0; j < c; j++) s -= gax[j] * xc[j];
        dA[v] = s / e->d[e->d_off[b]];
        continue;
      }
      double u[INTERNAL_BLOCK_MAX];
      for (int l = 0; l < m; l++) {
        double s = bA[e->var[e->var_start[b] + l]];
        for (int j = 0; j < c; j++) s -= gax[l * c + j] * xc[j];
        u[l] = s;
      }
      block_apply(e, b, m, u);
      for (int l = 0; l < m; l++) dA[e->var[e->var_start[b] + l]] = u[l];
    }
  }
}

void hfdea_dae_internal_release(hfdea_dae *dae) {
  hfdea_internal_elim *e = &dae->elim;
  free(e->block_of);
  free(e->local_of);
  free(e->var_start);
  free(e->var);
  free(e->pair_kind);
  free(e->pair_block);
  free(e->pair_i);
  free(e->pair_j);
  free(e->row_start);
  free(e->row_end);
  free(e->row);
  free(e->col_start);
  free(e->col_end);
  free(e->col);
  free(e->kxa_off);
  free(e->gax_off);
  free(e->d_off);
  free(e->s_off);
  free(e->dense);
  free(e->pair_dest);
  free(e->piv);
  free(e->diag);
  free(e->schur_slot);
  free(e->run_start);
  free(e->work);
  free(e->acc);
  free(e->row_work);
  free(e->d0);
  free(e->run_fast);
  free(e->grp_start);
  free(e->grp_delta);
  free(e->grp_P);
  free(e->grp_off);
  memset(e, 0, sizeof *e);
}
