/* The multigrid prototype's levels (mg.h): the fine layout copied from the
 * axisymmetric model, and semicoarsening in z with its prolongation.
 *
 * Coarse node (i, m) is fine node (i, 2m) and copies its dof status (a
 * fixed dof stays fixed, a global unknown maps to its coarse self, the
 * pressure survives only on the coarse corners).  A fine node on an odd
 * row takes the coarse Q2 Lagrange interpolant in Z through its coarse
 * element's three rows at the same i, at its own reference Z, so a field
 * quadratic in Z is reproduced exactly on a graded mesh too; a fine corner
 * between two coarse corners takes the pressure linear in Z between them.
 * P has one row per fine dof (not per node): a global unknown's row is a 1
 * in its own coarse column, or (keep_globals 0: the globals' rows are
 * identity rows, exact after the fine level's point update) empty, the
 * coarse levels then carrying no correction of them. */
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "mg.h"

enum { FIELDS = 4, FIELD_P = 3, MAX_ROW = 3 /* entries of a P row */ };

void mg_layout_free(mg_layout *l) {
  free(l->Z);
  free(l->dof);
  free(l->global);
  memset(l, 0, sizeof *l);
}

static int layout_alloc(mg_layout *l, int nr, int nz, int n) {
  l->nr = nr;
  l->nz = nz;
  l->nodes_r = 2 * nr + 1;
  l->nodes_z = 2 * nz + 1;
  l->n = n;
  const size_t nodes = (size_t)l->nodes_r * (size_t)l->nodes_z;
  l->Z = malloc(sizeof(double) * nodes);
  l->dof = malloc(sizeof(*l->dof) * nodes);
  l->global = calloc((size_t)(n > 0 ? n : 1), 1);
  if (!l->Z || !l->dof || !l->global) {
    mg_layout_free(l);
    return -1;
  }
  return 0;
}

int mg_layout_from_model(const hfdea_model *m, mg_layout *out) {
  memset(out, 0, sizeof *out);
  hfdea_axi_layout v;
  HFDEA_CALL(hfdea_model_axisymmetric_layout(m, &v));
  if (layout_alloc(out, v.nr, v.nz, (int)m->n) != 0) HFDEA_ERROR(HFDEA_ERR_MEMORY, "mg layout");
  const int nodes = v.nodes_r * v.nodes_z;
  int *count = calloc((size_t)out->n, sizeof(int));
  if (!count) {
    mg_layout_free(out);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "mg layout");
  }
  for (int nd = 0; nd < nodes; nd++) {
    out->Z[nd] = v.Z[nd];
    for (int f = 0; f < FIELDS; f++) {
      const hfdea_index d = v.node_dof[nd][f];
      out->dof[nd][f] = d >= 0 ? (int)d : -1;
      if (d >= 0) count[d]++;
    }
  }
  for (int d = 0; d < out->n; d++) out->global[d] = count[d] != 1;
  free(count);
  return HFDEA_OK;
}

/* Number the coarse dofs: node dofs node by node, the globals after them
 * in fine order (gmap: fine dof -> coarse index of a global). */
static void coarse_dofs(const mg_layout *f, mg_layout *c, int keep_globals, int *gmap, int *n_out) {
  int n = 0;
  for (int m = 0; m < c->nodes_z; m++)
    for (int i = 0; i < c->nodes_r; i++) {
      const int cn = i + c->nodes_r * m, fn = i + f->nodes_r * (2 * m);
      c->Z[cn] = f->Z[fn];
      for (int q = 0; q < FIELDS; q++) {
        const int d = f->dof[fn][q];
        const int corner = i % 2 == 0 && m % 2 == 0;
        c->dof[cn][q] = d < 0 || f->global[d] || (q == FIELD_P && !corner) ? -1 : n++;
      }
    }
  for (int d = 0; d < f->n; d++) gmap[d] = f->global[d] && keep_globals ? n++ : -1;
  for (int m = 0; m < c->nodes_z; m++)
    for (int i = 0; i < c->nodes_r; i++) {
      const int cn = i + c->nodes_r * m, fn = i + f->nodes_r * (2 * m);
      for (int q = 0; q < FIELDS; q++) {
        const int d = f->dof[fn][q];
        if (d >= 0 && f->global[d]) c->dof[cn][q] = gmap[d];
      }
    }
  *n_out = n;
}

/* One fine dof's P row (up to MAX_ROW entries): fine node (i, j), field q. */
static int prolong_row(const mg_layout *f, const mg_layout *c, int i, int j, int q, int *col,
                       double *val) {
  const double Zf = f->Z[i + f->nodes_r * j];
  if (q == FIELD_P) {
    const int m = j / 2; /* a fine corner: j even */
    if (m % 2 == 0) {
      col[0] = c->dof[i + c->nodes_r * m][q];
      val[0] = 1.0;
      return 1;
    }
    const double Z0 = c->Z[i + c->nodes_r * (m - 1)], Z1 = c->Z[i + c->nodes_r * (m + 1)];
    const double t = (Zf - Z0) / (Z1 - Z0);
    col[0] = c->dof[i + c->nodes_r * (m - 1)][q];
    col[1] = c->dof[i + c->nodes_r * (m + 1)][q];
    val[0] = 1.0 - t;
    val[1] = t;
    return 2;
  }
  if (j % 2 == 0) {
    col[0] = c->dof[i + c->nodes_r * (j / 2)][q];
    val[0] = 1.0;
    return 1;
  }
  const int m0 = 2 * (j / 4); /* the coarse element's first row */
  double Zc[MAX_ROW];
  for (int k = 0; k < MAX_ROW; k++) Zc[k] = c->Z[i + c->nodes_r * (m0 + k)];
  int cnt = 0;
  for (int k = 0; k < MAX_ROW; k++) {
    double l = 1.0; /* Lagrange basis k of the three coarse rows, at Zf */
    for (int o = 0; o < MAX_ROW; o++)
      if (o != k) l *= (Zf - Zc[o]) / (Zc[k] - Zc[o]);
    const int cd = c->dof[i + c->nodes_r * (m0 + k)][q];
    if (cd >= 0) { /* an eliminated coarse dof interpolates its zero */
      col[cnt] = cd;
      val[cnt++] = l;
    }
  }
  return cnt;
}

/* Compress the per-dof rows into CSR, each row's columns sorted. */
static int rows_to_csr(int n, int m, const int *cnt, const int (*col)[MAX_ROW],
                       const double (*val)[MAX_ROW], mg_csr *P) {
  memset(P, 0, sizeof *P);
  P->n = n;
  P->m = m;
  P->p = malloc(sizeof(int) * (size_t)(n + 1));
  P->j = malloc(sizeof(int) * (size_t)n * MAX_ROW + 1);
  P->x = malloc(sizeof(double) * (size_t)n * MAX_ROW + 1);
  if (!P->p || !P->j || !P->x) {
    mg_csr_free(P);
    return -1;
  }
  int t = 0;
  for (int d = 0; d < n; d++) {
    P->p[d] = t;
    for (int k = 0; k < cnt[d]; k++) {
      int s = t++; /* insertion by column */
      while (s > P->p[d] && P->j[s - 1] > col[d][k]) {
        P->j[s] = P->j[s - 1];
        P->x[s] = P->x[s - 1];
        s--;
      }
      P->j[s] = col[d][k];
      P->x[s] = val[d][k];
    }
  }
  P->p[n] = t;
  return 0;
}

int mg_coarsen(const mg_layout *f, mg_layout *c, int keep_globals, mg_csr *P) {
  memset(c, 0, sizeof *c);
  memset(P, 0, sizeof *P);
  if (f->nz % 2 != 0) return -1;
  int *gmap = malloc(sizeof(int) * (size_t)f->n), *cnt = calloc((size_t)f->n, sizeof(int));
  int(*col)[MAX_ROW] = malloc(sizeof(*col) * (size_t)f->n);
  double(*val)[MAX_ROW] = malloc(sizeof(*val) * (size_t)f->n);
  int rc = -1, nc = 0;
  /* the coarse count is not known before numbering: allocate for the fine one */
  if (!gmap || !cnt || !col || !val || layout_alloc(c, f->nr, f->nz / 2, f->n) != 0) goto done;
  coarse_dofs(f, c, keep_globals, gmap, &nc);
  c->n = nc;
  for (int d = 0; d < f->n; d++)
    if (gmap[d] >= 0) {
      c->global[gmap[d]] = 1;
      col[d][0] = gmap[d];
      val[d][0] = 1.0;
      cnt[d] = 1;
    }
  for (int j = 0; j < f->nodes_z; j++)
    for (int i = 0; i < f->nodes_r; i++)
      for (int q = 0; q < FIELDS; q++) {
        const int d = f->dof[i + f->nodes_r * j][q];
        if (d >= 0 && !f->global[d]) cnt[d] = prolong_row(f, c, i, j, q, col[d], val[d]);
      }
  rc = rows_to_csr(f->n, nc, cnt, (const int(*)[MAX_ROW])col, (const double(*)[MAX_ROW])val, P);
done:
  if (rc != 0) mg_layout_free(c);
  free(gmap);
  free(cnt);
  free(col);
  free(val);
  return rc;
}
