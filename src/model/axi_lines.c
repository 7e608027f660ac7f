/* Resistive electrodes along the fiber (electrodes.core_conductivity,
 * electrodes.outer_sheet_resistance, electrodes.feed): the ionic-liquid core
 * and the outer electrode as 1-D conductors along z, so that the charge
 * travels as an RC transmission line coupled to the wall.
 *
 * Each node of a resistive electrode but its feed node(s) gets its own
 * potential (a line node: its φ is no longer tied to V_e, or no longer fixed
 * at 0 on the outer surface), and in the transient's DAE its charge q_d is an
 * internal variable:
 *   φ_d row:  r_d(x) + q_d = 0                 (the node holds charge q_d;
 *             the feed's row V_e gets −Σ q_d of the inner nodes: the source's
 *             charge is what the line has not carried away)
 *   q_d row:  q̇_d + Σ_edges k ∫ G N_d,ξ φ,ξ / z,ξ dξ = 0  (the current the line
 *             carries out of node d; Galerkin on the edge's Q2 shapes)
 * with G the conductance per current length in units of k: the core's
 * σ π a² (k = σ/(2ε), G = a²: the deformed bore, a = A + u_r) and the outer
 * sheet's 2π b / R_s (k = 1/(R_s ε H), G = b); z,ξ stretches the conductor
 * with the wall.  Everything scaled as the model (charge per 2π ε V_ref H,
 * lengths per H).  An equilibrium carries no current: every electrode is one
 * potential, so there (control.lines_open 0) each inner line node's free row
 * is moved onto V_e's (the electrode's charge is the sum) and replaced by
 * φ_d − V_e = 0, an outer one's by φ_d = 0 — the static state the DAE starts
 * from, with q_d its nodes' charges and no current. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/constants.h"
#include "fem/shape.h"
#include "hfdea/status.h"
#include "model/axisymmetric_impl.h"

/* Relative tolerance for locating nodes on the electrode coverage (1). */
#define LINE_COVERAGE_TOL 1e-9

int hfdea_axi_lines_setup(axi_model *am, const hfdea_scenario *s) {
  const hfdea_mesh *mesh = am->mesh;
  const hfdea_electrodes *el = &s->electrodes;
  const double eps = am->permittivity, H = am->base.length_scale;
  am->line_k[0] = el->core_conductivity > 0.0 ? el->core_conductivity / (2.0 * eps) : 0.0;
  am->line_k[1] = el->outer_sheet_resistance > 0.0
                      ? 1.0 / (el->outer_sheet_resistance * eps * H) : 0.0;
  am->lines = am->line_k[0] > 0.0 || am->line_k[1] > 0.0;
  am->feed = (int)el->feed;
  /* the outer surface's covered node rows */
  const double c0 = el->outer_coverage[0] * am->L0, c1 = el->outer_coverage[1] * am->L0;
  const double tol = LINE_COVERAGE_TOL * am->L0;
  am->outer_rows[0] = mesh->nodes_z;
  am->outer_rows[1] = -1;
  for (int j = 0; j < mesh->nodes_z; j++) {
    const double Z = mesh->Z[hfdea_mesh_node(mesh, mesh->nodes_r - 1, j)];
    if (Z < c0 - tol || Z > c1 + tol) continue;
    if (j < am->outer_rows[0]) am->outer_rows[0] = j;
    if (j > am->outer_rows[1]) am->outer_rows[1] = j;
  }
  return HFDEA_OK;
}

/* Is node row j a feed of the electrode whose node rows run lo..hi? */
static int is_feed(int feed, int j, int lo, int hi) {
  return (feed != HFDEA_FEED_BOTTOM && j == hi) || (feed != HFDEA_FEED_TOP && j == lo);
}

int hfdea_axi_line_untied(const axi_model *am, int i, int j) {
  const hfdea_mesh *mesh = am->mesh;
  if (i == 0) return am->line_k[0] > 0.0 && !is_feed(am->feed, j, 0, mesh->nodes_z - 1);
  if (i != mesh->nodes_r - 1 || !(am->line_k[1] > 0.0)) return 0;
  return j >= am->outer_rows[0] && j <= am->outer_rows[1] &&
         !is_feed(am->feed, j, am->outer_rows[0], am->outer_rows[1]);
}

/* The node row the far-end potential is read at: away from the feed (the
 * middle when both ends are fed). */
static int far_row(int feed, int lo, int hi) {
  return feed == HFDEA_FEED_TOP ? lo : feed == HFDEA_FEED_BOTTOM ? hi : (lo + hi) / 2;
}

/* The edges of the resistive electrodes and their nodes' line indices. */
static int build_edges(axi_model *am, const hfdea_index *line_of) {
  const hfdea_mesh *mesh = am->mesh;
  am->line_edge = calloc((size_t)(2 * mesh->nz + 1), sizeof *am->line_edge);
  if (!am->line_edge) HFDEA_ERROR(HFDEA_ERR_MEMORY, "electrode lines");
  am->n_line_edges = 0;
  for (int side = 0; side < 2; side++) {
    if (!(am->line_k[side] > 0.0)) continue;
    const int i = side ? mesh->nodes_r - 1 : 0;
    for (int k = 0; k < mesh->nz; k++) {
      const int j0 = 2 * k;
      if (side && (j0 < am->outer_rows[0] || j0 + 2 > am->outer_rows[1])) continue;
      axi_line_edge *ed = &am->line_edge[am->n_line_edges++];
      ed->inner = !side;
      ed->R = mesh->R[hfdea_mesh_node(mesh, i, j0)];
      for (int a = 0; a < 3; a++) {
        const int nd = hfdea_mesh_node(mesh, i, j0 + a);
        const hfdea_index *d = am->node_dof[nd];
        ed->Z[a] = mesh->Z[nd];
        ed->dof[a] = d[0] >= 0 ? d[0] : -1;
        ed->dof[3 + a] = d[1] >= 0 ? d[1] : -1;
        ed->dof[6 + a] = d[2] >= 0 ? d[2] : -1;
        ed->node[a] = d[2] >= 0 ? line_of[d[2]] : -1;
      }
    }
  }
  return HFDEA_OK;
}

int hfdea_axi_lines_build(axi_model *am) {
  const hfdea_mesh *mesh = am->mesh;
  const hfdea_index n = am->base.n, ve = am->base.ve_index;
  am->inner_phi = calloc((size_t)n, 1);
  am->constraint = calloc((size_t)n, 1);
  am->node_electrode = calloc((size_t)mesh->n_nodes, 1);
  am->line_dof = malloc(sizeof(hfdea_index) * (size_t)(mesh->n_nodes + 1));
  am->line_inner = malloc((size_t)mesh->n_nodes + 1);
  hfdea_index *line_of = malloc(sizeof(hfdea_index) * (size_t)n);
  if (!am->inner_phi || !am->constraint || !am->node_electrode || !am->line_dof ||
      !am->line_inner || !line_of) {
    free(line_of);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "electrode lines");
  }
  for (hfdea_index k = 0; k < n; k++) line_of[k] = -1;
  am->inner_phi[ve] = 1;
  am->n_line = 0;
  for (int side = 0; side < 2; side++) /* inner nodes first */
    for (int j = 0; j < mesh->nodes_z; j++) {
      const int i = side ? mesh->nodes_r - 1 : 0, nd = hfdea_mesh_node(mesh, i, j);
      const int on = side ? j >= am->outer_rows[0] && j <= am->outer_rows[1] : 1;
      if (on) am->node_electrode[nd] = (unsigned char)(side ? 2 : 1);
      if (!hfdea_axi_line_untied(am, i, j)) continue;
      const hfdea_index d = am->node_dof[nd][2];
      am->line_dof[am->n_line] = d;
      am->line_inner[am->n_line] = (unsigned char)!side;
      line_of[d] = am->n_line++;
      am->constraint[d] = 1;
      if (!side) am->inner_phi[d] = 1;
    }
  am->far_node[0] = hfdea_mesh_node(mesh, 0, far_row(am->feed, 0, mesh->nodes_z - 1));
  am->far_node[1] = am->outer_rows[1] >= 0
                        ? hfdea_mesh_node(mesh, mesh->nodes_r - 1,
                                          far_row(am->feed, am->outer_rows[0], am->outer_rows[1]))
                        : -1;
  const int rc = am->lines ? build_edges(am, line_of) : HFDEA_OK;
  free(line_of);
  return rc;
}

int hfdea_axi_lines_pairs(const axi_model *am, hfdea_pair_list *pl) {
  const hfdea_index ve = am->base.ve_index;
  for (int e = 0; am->lines && e < am->mesh->n_elements; e++) {
    const hfdea_index *ld = am->ldof[e];
    int holds = 0;
    for (int k = 0; k < 9; k++)
      if (ld[WALL_PHI + k] >= 0 && am->constraint[ld[WALL_PHI + k]] &&
          am->inner_phi[ld[WALL_PHI + k]]) {
        holds = 1;
        HFDEA_CALL(hfdea_pair_list_add(pl, ld[WALL_PHI + k], ve));
      }
    for (int i = 0; holds && i < WALL_NLOC; i++) HFDEA_CALL(hfdea_pair_list_add(pl, ve, ld[i]));
  }
  return HFDEA_OK;
}

int hfdea_axi_lines_slots(axi_model *am) {
  if (!am->lines) return HFDEA_OK;
  const hfdea_csc_pattern *P = &am->pattern;
  const hfdea_index n = am->base.n, ve = am->base.ve_index;
  hfdea_index *line_of = malloc(sizeof(hfdea_index) * (size_t)n);
  am->line_move_start = calloc((size_t)am->n_line + 1, sizeof(hfdea_index));
  am->line_diag = malloc(sizeof(hfdea_index) * (size_t)(am->n_line + 1));
  am->line_dve = malloc(sizeof(hfdea_index) * (size_t)(am->n_line + 1));
  if (!line_of || !am->line_move_start || !am->line_diag || !am->line_dve) {
    free(line_of);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "electrode lines");
  }
  for (hfdea_index k = 0; k < n; k++) line_of[k] = -1;
  for (hfdea_index l = 0; l < am->n_line; l++) line_of[am->line_dof[l]] = l;
  /* each line row's entries, counted then listed by line node */
  for (hfdea_index k = 0; k < P->nnz; k++)
    if (line_of[P->rowval[k]] >= 0) am->line_move_start[line_of[P->rowval[k]] + 1]++;
  for (hfdea_index l = 0; l < am->n_line; l++)
    am->line_move_start[l + 1] += am->line_move_start[l];
  const hfdea_index total = am->line_move_start[am->n_line];
  am->line_move_from = malloc(sizeof(hfdea_index) * (size_t)(total + 1));
  am->line_move_to = malloc(sizeof(hfdea_index) * (size_t)(total + 1));
  hfdea_index *fill = malloc(sizeof(hfdea_index) * (size_t)(am->n_line + 1));
  if (!am->line_move_from || !am->line_move_to || !fill) {
    free(line_of);
    free(fill);
    HFDEA_ERROR(HFDEA_ERR_MEMORY, "electrode lines");
  }
  memcpy(fill, am->line_move_start, sizeof(hfdea_index) * (size_t)am->n_line);
  for (hfdea_index j = 0; j < n; j++)
    for (hfdea_index k = P->colptr[j]; k < P->colptr[j + 1]; k++) {
      const hfdea_index l = line_of[P->rowval[k]];
      if (l < 0) continue;
      am->line_move_from[fill[l]] = k;
      am->line_move_to[fill[l]++] = am->line_inner[l] ? hfdea_csc_slot(P, ve, j) : -1;
    }
  for (hfdea_index l = 0; l < am->n_line; l++) {
    const hfdea_index d = am->line_dof[l];
    am->line_diag[l] = hfdea_csc_slot(P, d, d);
    am->line_dve[l] = am->line_inner[l] ? hfdea_csc_slot(P, d, ve) : -1;
  }
  free(line_of);
  free(fill);
  return HFDEA_OK;
}

void hfdea_axi_lines_release(axi_model *am) {
  free(am->line_dof);
  free(am->line_inner);
  free(am->line_edge);
  free(am->inner_phi);
  free(am->constraint);
  free(am->node_electrode);
  free(am->line_move_start);
  free(am->line_move_from);
  free(am->line_move_to);
  free(am->line_diag);
  free(am->line_dve);
}

void hfdea_axi_lines_static_residual(const axi_model *am, const double *x, double *r) {
  const hfdea_index ve = am->base.ve_index;
  for (hfdea_index l = 0; l < am->n_line; l++) {
    const hfdea_index d = am->line_dof[l];
    if (am->line_inner[l]) {
      r[ve] += r[d];
      r[d] = x[d] - x[ve];
    } else {
      r[d] = x[d];
    }
  }
}

void hfdea_axi_lines_static_jacobian(const axi_model *am, double *val) {
  for (hfdea_index l = 0; l < am->n_line; l++) {
    for (hfdea_index m = am->line_move_start[l]; m < am->line_move_start[l + 1]; m++) {
      const hfdea_index from = am->line_move_from[m], to = am->line_move_to[m];
      if (to >= 0) val[to] += val[from];
      val[from] = 0.0;
    }
    val[am->line_diag[l]] = 1.0;
    if (am->line_dve[l] >= 0) val[am->line_dve[l]] = -1.0;
  }
}

/* ---- the lines in the DAE ----------------------------------------------------- */

/* Per line node: (φ_d, q_d) and (V_e, q_d) (-1 row for an outer node). */
enum { LINE_NODE_PAIRS = 2, EDGE_DOFS = 9 };

hfdea_index hfdea_axi_lines_pair_count(const axi_model *am) {
  hfdea_index c = LINE_NODE_PAIRS * am->n_line;
  for (int e = 0; e < am->n_line_edges; e++)
    for (int a = 0; a < 3; a++) c += am->line_edge[e].node[a] >= 0 ? EDGE_DOFS : 0;
  return c;
}

void hfdea_axi_lines_fill_pairs(const axi_model *am, hfdea_index *row, hfdea_index *col) {
  const hfdea_index q0 = am->base.n + am->line_int0, ve = am->base.ve_index;
  hfdea_index p = 0;
  for (hfdea_index l = 0; l < am->n_line; l++) {
    row[p] = am->line_dof[l];
    col[p++] = q0 + l;
    row[p] = am->line_inner[l] ? ve : -1;
    col[p++] = q0 + l;
  }
  for (int e = 0; e < am->n_line_edges; e++) {
    const axi_line_edge *ed = &am->line_edge[e];
    for (int a = 0; a < 3; a++) {
      if (ed->node[a] < 0) continue;
      for (int c = 0; c < EDGE_DOFS; c++) {
        row[p] = q0 + ed->node[a];
        col[p++] = ed->dof[c];
      }
    }
  }
}

void hfdea_axi_lines_relaxed(const axi_model *am, const double *r_free, double *q) {
  for (hfdea_index l = 0; l < am->n_line; l++) q[l] = -r_free[am->line_dof[l]];
}

/* The edge's conduction f_a = k ∫ G N_a,ξ φ,ξ / z,ξ dξ and (df: NULL to skip)
 * its derivatives ∂f_a/∂(u_r, u_z, φ of the 3 nodes); returns k ∫ G φ,ξ²/z,ξ
 * (the Joule power, scaled). */
static double edge_conduction(const axi_model *am, const axi_line_edge *ed, const double *x,
                              double f[3], double df[3][EDGE_DOFS]) {
  const double k = am->line_k[ed->inner ? 0 : 1];
  double ue[EDGE_DOFS], power = 0.0;
  for (int c = 0; c < EDGE_DOFS; c++) ue[c] = ed->dof[c] >= 0 ? x[ed->dof[c]] : 0.0;
  memset(f, 0, sizeof(double) * 3);
  if (df) memset(df, 0, sizeof(double) * 3 * EDGE_DOFS);
  for (int g = 0; g < HFDEA_GAUSS_1D; g++) {
    double N[3], dN[3];
    hfdea_shape_q2_1d(hfdea_gauss3_x[g], N, dN);
    const double w = hfdea_gauss3_w[g] * k;
    double rho = ed->R, zp = 0.0, php = 0.0;
    for (int a = 0; a < 3; a++) {
      rho += N[a] * ue[a];
      zp += dN[a] * (ed->Z[a] + ue[3 + a]);
      php += dN[a] * ue[6 + a];
    }
    /* conductance per current length: the core's area, the sheet's width */
    const double G = ed->inner ? rho * rho : rho, dG = ed->inner ? 2.0 * rho : 1.0;
    power += w * G * php * php / zp;
    for (int a = 0; a < 3; a++) {
      f[a] += w * G * dN[a] * php / zp;
      if (!df) continue;
      for (int c = 0; c < 3; c++) {
        df[a][c] += w * dG * N[c] * dN[a] * php / zp;
        df[a][3 + c] -= w * G * dN[a] * php * dN[c] / (zp * zp);
        df[a][6 + c] += w * G * dN[a] * dN[c] / zp;
      }
    }
  }
  return power;
}

void hfdea_axi_lines_eval(const axi_model *am, const double *x, const double *q, double *r,
                          double *gA, double *jac) {
  const hfdea_index ve = am->base.ve_index;
  hfdea_index p = 0;
  for (hfdea_index l = 0; l < am->n_line; l++) {
    r[am->line_dof[l]] += q[l];
    if (am->line_inner[l]) r[ve] -= q[l];
    gA[l] = 0.0;
    if (jac) {
      jac[p++] = 1.0;
      jac[p++] = am->line_inner[l] ? -1.0 : 0.0;
    }
  }
  for (int e = 0; e < am->n_line_edges; e++) {
    const axi_line_edge *ed = &am->line_edge[e];
    double f[3], df[3][EDGE_DOFS];
    edge_conduction(am, ed, x, f, jac ? df : NULL);
    for (int a = 0; a < 3; a++) {
      if (ed->node[a] < 0) continue;
      gA[ed->node[a]] += f[a];
      for (int c = 0; jac && c < EDGE_DOFS; c++) jac[p++] = df[a][c];
    }
  }
}

double hfdea_axi_lines_power(const axi_model *am, const double *x) {
  const hfdea_model *m = &am->base;
  double p = 0.0, f[3];
  for (int e = 0; e < am->n_line_edges; e++)
    p += edge_conduction(am, &am->line_edge[e], x, f, NULL);
  /* scaled charge per 2π ε V_ref H times V_ref, per second */
  return HFDEA_TWO_PI * am->permittivity * m->voltage_scale * m->voltage_scale *
         m->length_scale * p;
}

double hfdea_axi_lines_field_work(const axi_model *am, const double *x, const double *q) {
  const hfdea_model *m = &am->base;
  double w = 0.0;
  for (hfdea_index l = 0; l < am->n_line; l++)
    w += q[l] * (x[am->line_dof[l]] - (am->line_inner[l] ? x[m->ve_index] : 0.0));
  return HFDEA_TWO_PI * am->permittivity * m->voltage_scale * m->voltage_scale *
         m->length_scale * w;
}

double hfdea_axi_lines_far_voltage(const axi_model *am, const double *x) {
  const hfdea_index di = am->node_dof[am->far_node[0]][2];
  const hfdea_index dn = am->far_node[1] >= 0 ? am->node_dof[am->far_node[1]][2] : -1;
  return (di >= 0 ? x[di] : 0.0) - (dn >= 0 ? x[dn] : 0.0);
}
