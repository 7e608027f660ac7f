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
 * partial pivoting, once per Jacobian. */
#include <math.h>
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
  e->kxa = malloc(sizeof(double) * (e->kxa_off[nb] + 1));
  e->gax = malloc(sizeof(double) * (e->gax_off[nb] + 1));
  e->d = malloc(sizeof(double) * (e->d_off[nb] + 1));
  e->piv = malloc(sizeof(int) * (size_t)(e->var_start[nb] + 1));
  e->schur_slot = malloc(sizeof(hfdea_index) * (e->s_off[nb] + 1));
  e->work = malloc(sizeof(double) * e->work_size);
  if (!e->kxa || !e->gax || !e->d || !e->piv || !e->schur_slot || !e->work)
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "internal-variable blocks");
  return HFDEA_OK;
}

int hfdea_dae_internal_setup(hfdea_dae *dae) {
  hfdea_internal_elim *e = &dae->elim;
  memset(e, 0, sizeof *e);
  if (dae->na == 0) return HFDEA_OK;
  int rc = find_blocks(dae, e);
  if (rc == HFDEA_OK) rc = place_pairs(dae, e);
  if (rc == HFDEA_OK) rc = dense_layout(e);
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

/* The dense blocks from the pair values and cj. */
static void gather_blocks(hfdea_dae *dae, double cj) {
  hfdea_internal_elim *e = &dae->elim;
  const hfdea_index nb = e->n_blocks;
  memset(e->kxa, 0, sizeof(double) * e->kxa_off[nb]);
  memset(e->gax, 0, sizeof(double) * e->gax_off[nb]);
  memset(e->d, 0, sizeof(double) * e->d_off[nb]);
  for (hfdea_index k = 0; k < dae->dyn.n_internal_pairs; k++) {
    if (e->pair_kind[k] == PAIR_OTHER) continue;
    const hfdea_index b = e->pair_block[k], i = e->pair_i[k], j = e->pair_j[k];
    const double v = dae->internal_val[k];
    const hfdea_index m = e->var_start[b + 1] - e->var_start[b];
    switch (e->pair_kind[k]) {
      case PAIR_KXA: e->kxa[e->kxa_off[b] + (size_t)(i * m + j)] += v; break;
      case PAIR_GAX: {
        const hfdea_index c = e->col_end[b] - e->col_start[b];
        e->gax[e->gax_off[b] + (size_t)(i * c + j)] += v;
        break;
      }
      case PAIR_GAA: e->d[e->d_off[b] + (size_t)(i * m + j)] += v; break;
      default: break;
    }
  }
  for (hfdea_index b = 0; b < nb; b++) {
    const hfdea_index m = e->var_start[b + 1] - e->var_start[b];
    for (hfdea_index l = 0; l < m; l++) e->d[e->d_off[b] + (size_t)(l * m + l)] += cj;
  }
}

int hfdea_dae_internal_eliminate(hfdea_dae *dae, double cj, double *val) {
  hfdea_internal_elim *e = &dae->elim;
  if (e->n_blocks == 0) return 0;
  gather_blocks(dae, cj);
  for (hfdea_index b = 0; b < e->n_blocks; b++) {
    const int m = (int)(e->var_start[b + 1] - e->var_start[b]);
    const int r = (int)(e->row_end[b] - e->row_start[b]);
    const int c = (int)(e->col_end[b] - e->col_start[b]);
    double *d = e->d + e->d_off[b];
    int *piv = e->piv + e->var_start[b];
    if (lu_factor(m, d, piv) != 0) return 1; /* recoverable: IDA retries a smaller step */
    /* T = D⁻¹ G_Ax, then the Schur term K_xA T off the element's block */
    double *T = e->work;
    memcpy(T, e->gax + e->gax_off[b], sizeof(double) * (size_t)(m * c));
    lu_solve(m, d, piv, c, T);
    const double *kxa = e->kxa + e->kxa_off[b];
    const hfdea_index *slot = e->schur_slot + e->s_off[b];
    for (int i = 0; i < r; i++)
      for (int j = 0; j < c; j++) {
        double s = 0.0;
        for (int l = 0; l < m; l++) s += kxa[i * m + l] * T[l * c + j];
        val[slot[i * c + j]] -= s;
      }
  }
  return 0;
}

void hfdea_dae_internal_rhs(const hfdea_dae *dae, const double *bA, double *cx) {
  const hfdea_internal_elim *e = &dae->elim;
  for (hfdea_index b = 0; b < e->n_blocks; b++) {
    const int m = (int)(e->var_start[b + 1] - e->var_start[b]);
    const int r = (int)(e->row_end[b] - e->row_start[b]);
    double u[INTERNAL_BLOCK_MAX];
    for (int l = 0; l < m; l++) u[l] = bA[e->var[e->var_start[b] + l]];
    lu_solve(m, e->d + e->d_off[b], e->piv + e->var_start[b], 1, u);
    const double *kxa = e->kxa + e->kxa_off[b];
    for (int i = 0; i < r; i++) {
      double s = 0.0;
      for (int l = 0; l < m; l++) s += kxa[i * m + l] * u[l];
      cx[e->row[e->row_start[b] + i]] -= s;
    }
  }
}

void hfdea_dae_internal_recover(const hfdea_dae *dae, const double *bA, const double *dx,
                               double *dA) {
  const hfdea_internal_elim *e = &dae->elim;
  for (hfdea_index b = 0; b < e->n_blocks; b++) {
    const int m = (int)(e->var_start[b + 1] - e->var_start[b]);
    const int c = (int)(e->col_end[b] - e->col_start[b]);
    const double *gax = e->gax + e->gax_off[b];
    const hfdea_index *col = e->col + e->col_start[b];
    double u[INTERNAL_BLOCK_MAX];
    for (int l = 0; l < m; l++) {
      double s = bA[e->var[e->var_start[b] + l]];
      for (int j = 0; j < c; j++) s -= gax[l * c + j] * dx[col[j]];
      u[l] = s;
    }
    lu_solve(m, e->d + e->d_off[b], e->piv + e->var_start[b], 1, u);
    for (int l = 0; l < m; l++) dA[e->var[e->var_start[b] + l]] = u[l];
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
  free(e->kxa);
  free(e->gax);
  free(e->d);
  free(e->piv);
  free(e->schur_slot);
  free(e->work);
  memset(e, 0, sizeof *e);
}
