/* Private to src/model: the axisymmetric model's data, shared by its
 * equations (axisymmetric.c) and its observables (axi_observe.c).
 *
 * The observables are split off because they run at every history row of a
 * transient (~20 000 times for the main job), so they keep their own
 * precomputed shape data and touch only the elements they read; the
 * equations file keeps the assembly the solvers call. */
#ifndef HFDEA_MODEL_AXISYMMETRIC_IMPL_H
#define HFDEA_MODEL_AXISYMMETRIC_IMPL_H

#include "fem/bmatrix.h"
#include "fem/csc_pattern.h"
#include "fem/wall_element.h"
#include "material/material.h"
#include "mesh/mesh.h"
#include "model/model.h"
#include "model/model_impl.h"

enum {
  DOF_FIXED = -1,     /* eliminated, value 0                              */
  DOF_FIXED_TOP = -2, /* eliminated top u_z: its residual is the clamp force */
  EDGE_NLOC = 7       /* sealed-core edge: u_r, u_z of 3 nodes and P       */
};

/* An edge of a resistive electrode (axi_lines.c): three nodes along Z on
 * the bore (R = A) or the outer surface (R = B). */
typedef struct axi_line_edge {
  int inner;              /* 1: the core (bore), 0: the outer electrode      */
  double R;               /* scaled reference radius of the surface          */
  double Z[3];            /* scaled reference Z of its nodes                 */
  hfdea_index dof[9];     /* u_r(3), u_z(3), φ(3) of its nodes (-1: fixed)   */
  hfdea_index node[3];    /* each node's line index, or -1 (a feed node)     */
} axi_line_edge;

typedef struct axi_model {
  hfdea_model base;
  hfdea_mesh *mesh;
  hfdea_point_params prm; /* scaled material                             */
  double body_force;      /* wall weight per volume, scaled               */
  double L0;              /* scaled reference length                      */
  double A, B;            /* scaled reference radii                       */
  hfdea_wall_qp (*qp)[HFDEA_GAUSS_2D];
  hfdea_index (*ldof)[WALL_NLOC];
  hfdea_index *slot;      /* n_elements x WALL_NLOC², -1 outside          */
  hfdea_csc_pattern pattern;
  /* rows replaced in fixed mode: the slots of row w and row V_e */
  hfdea_index *w_row_slots, n_w_row_slots, w_diag_slot;
  hfdea_index *ve_row_slots, n_ve_row_slots, ve_diag_slot;
  /* sealed core */
  int sealed;
  hfdea_index p_index;
  double G0;              /* reference bore volume / 2π, scaled            */
  double G0_over_K;       /* G0 / K_liquid (0: incompressible liquid)     */
  double liquid_weight;   /* scaled weight of the liquid on the end cap   */
  hfdea_index (*edof)[EDGE_NLOC];
  double (*edge_Z)[3];
  hfdea_index *edge_slot; /* nz x EDGE_NLOC²                              */
  /* SI values the control needs */
  double gravity;         /* m/s^2                                        */
  double permittivity;    /* F/m                                          */
  /* control, scaled */
  hfdea_control control;
  double mass_force;      /* m g / (2π μ0 H²)                             */
  double w_target, ve_target, charge_load;
  hfdea_index (*node_dof)[4]; /* node -> dof of u_r, u_z, φ, p (or DOF_*) */
  /* dynamics */
  double mass_density;    /* ρ H²/μ0 (s²)                                  */
  double hanging_mass_scale; /* 1/(2π μ0 H): kg -> scaled (s²)            */
  double damping;         /* scaled drag on w (s)                          */
  int n_branches;
  double branch_G[HFDEA_MAX_BRANCHES], branch_tau[HFDEA_MAX_BRANCHES];
  hfdea_debye_terms debye;     /* Debye terms (axi_debye.c): P after the branches' A */
  hfdea_index n_int_branch, n_pairs_branch;
  /* resistive electrodes (axi_lines.c): the untied potentials of their nodes
   * (line nodes) and, in the DAE, those nodes' charges after the terms' P */
  int lines;                   /* 1: a resistive electrode                      */
  double line_k[2];            /* 1/s: inner σ/(2ε), outer 1/(R_s ε H); 0 ideal */
  int feed;                    /* hfdea_feed_end                                */
  int outer_rows[2];           /* covered node rows of the outer surface (lo, hi) */
  hfdea_index n_line, *line_dof; /* line nodes, inner first, and their φ dofs    */
  unsigned char *line_inner;   /* n_line: 1 on the bore                         */
  int n_line_edges;
  axi_line_edge *line_edge;
  unsigned char *inner_phi;    /* n: the inner electrode's potentials (V_e, line) */
  unsigned char *constraint;   /* n: line dofs (an equilibrium's constraints)    */
  unsigned char *node_electrode; /* mesh nodes: 0, 1 inner, 2 outer electrode    */
  hfdea_index line_int0, line_pair0; /* first line charge, first line pair        */
  hfdea_index *line_move_start;  /* n_line + 1: each inner node's entries of    */
  hfdea_index *line_move_from, *line_move_to; /* its row and V_e's row (slots)  */
  hfdea_index *line_diag, *line_dve; /* n_line: slots (d, d) and (d, V_e)        */
  int far_node[2];             /* mesh nodes of the far-end potentials          */
  unsigned char *is_disp;
  hfdea_index n_mass, *mass_row, *mass_col;
  double *mass_val;
  hfdea_index n_int, n_int_pairs, *int_row, *int_col;
  /* observables (axi_observe.c): shape data at the 9 nodes of every
   * element on the wall's boundary, where the field is scanned */
  int *node_qp_of;        /* n_elements: row of node_qp, -1 inside        */
  hfdea_wall_qp (*node_qp)[HFDEA_Q2_NODES];
  /* work */
  double ue[WALL_NLOC], re[WALL_NLOC], Ke[WALL_NLOC * WALL_NLOC];
  /* mid-length node row */
  int mid_row;
} axi_model;

enum { AXI_NU = 18 }; /* displacement dofs of an element: u_r(9), u_z(9) */

/* Local element dof of displacement dof k (0..17). */
static inline int axi_udof(int k) { return k < 9 ? WALL_UR + k : WALL_UZ + (k - 9); }

/* B columns of the 18 displacement dofs at a point. */
static inline void axi_ucols(const hfdea_wall_qp *q, hfdea_bcol B[AXI_NU]) {
  for (int k = 0; k < 9; k++) {
    B[k] = (hfdea_bcol){3, {HFDEA_PT_FRR, HFDEA_PT_FRZ, HFDEA_PT_FTT},
                        {q->dNdR[k], q->dNdZ[k], q->N[k] / q->R}};
    B[9 + k] = (hfdea_bcol){2, {HFDEA_PT_FZR, HFDEA_PT_FZZ, 0}, {q->dNdR[k], q->dNdZ[k], 0}};
  }
}

/* ue = x at the element's local dofs ld (0 where a dof is eliminated). */
static inline void gather(const hfdea_index *ld, int nloc, const double *x, double *ue) {
  for (int i = 0; i < nloc; i++) ue[i] = ld[i] >= 0 ? x[ld[i]] : 0.0;
}

/* Does element e hold a dof whose reaction is observed (w, the top clamp)? */
static inline int holds_reaction(const axi_model *am, int e) {
  const hfdea_index *ld = am->ldof[e];
  for (int i = 0; i < WALL_NLOC; i++)
    if (ld[i] == am->base.w_index || ld[i] == DOF_FIXED_TOP) return 1;
  return 0;
}

/* Residual (gradient of -P (G - G0)) and Hessian of one inner edge of a
 * sealed bore.
 *   A    in   scaled reference inner radius
 *   Z    in   reference Z of the edge's 3 nodes
 *   ue   in   u_r(3), u_z(3), P
 *   re   out  EDGE_NLOC residual entries (NULL: skip)
 *   Ke   out  EDGE_NLOC² row-major Hessian (NULL: skip)
 * Returns G of the edge (½ ∫ r² dz). */
double hfdea_axi_bore_edge(double A, const double Z[3], const double ue[EDGE_NLOC],
                           double re[EDGE_NLOC], double Ke[EDGE_NLOC * EDGE_NLOC]);

/* (Re)build the observables' shape data from the mesh (after creation and
 * after a distortion).  Returns HFDEA_OK or HFDEA_ERR_MEMORY / _INPUT. */
int hfdea_axi_observe_setup(axi_model *am);

/* Free what hfdea_axi_observe_setup allocated. */
void hfdea_axi_observe_release(axi_model *am);

/* ---- Debye terms (axi_debye.c) ---------------------------------------------
 * Each point's terms act on the element's 18 displacement and 9 potential
 * dofs (AXI_ND); their variables follow the branches' in the internal vector
 * and their pairs follow the branches' pairs. */
enum { AXI_ND = AXI_NU + 9 };

/* Internal-variable index of (element, Gauss point, term, component). */
hfdea_index hfdea_axi_pidx(const axi_model *am, int e, int g, int k, int c);

/* Pairs of one element's terms (0 without terms). */
hfdea_index hfdea_axi_debye_pairs_per_element(const axi_model *am);

/* Element e's pairs (n: static unknowns) into row, col. */
void hfdea_axi_debye_pairs(const axi_model *am, int e, hfdea_index *row, hfdea_index *col);

/* Element e's terms at (x in am->ue, P): r (global) += forces and charges;
 * gP, jac (the element's pairs, or NULL) as hfdea_model_debye_element. */
int hfdea_axi_debye_element(axi_model *am, int e, const double *P, double *r, double *gP,
                            double *jac);

/* Element e's relaxed P (am->ue gathered), and its energy (+= e2). */
int hfdea_axi_debye_relaxed(axi_model *am, int e, double *P);
int hfdea_axi_debye_energy(axi_model *am, int e, const double *P, double e2[2]);

/* The model's internal_charge operation (model.h). */
int hfdea_axi_internal_charge(hfdea_model *m, const double *x, const double *A, double *charge);

/* ---- resistive electrodes (axi_lines.c) --------------------------------------
 * setup    from the scenario, before the dofs are numbered
 * untied   whether node (i, j)'s potential is a line dof
 * build    after numbering: the line nodes, edges, flags, far-end nodes
 * pairs    the pattern's extra pairs (an equilibrium moves each inner line
 *          node's row onto V_e's), and slots their slots */
int hfdea_axi_lines_setup(axi_model *am, const hfdea_scenario *s);
int hfdea_axi_line_untied(const axi_model *am, int i, int j);
int hfdea_axi_lines_build(axi_model *am);
int hfdea_axi_lines_pairs(const axi_model *am, hfdea_pair_list *pl);
int hfdea_axi_lines_slots(axi_model *am);
void hfdea_axi_lines_release(axi_model *am);

/* An equilibrium's rows (control.lines_open 0): each inner line node's free
 * row is added to V_e's and replaced by φ_d - V_e = 0, each outer one by
 * φ_d = 0; in r (residual) or val (Jacobian on the pattern, before the
 * control's replacements). */
void hfdea_axi_lines_static_residual(const axi_model *am, const double *x, double *r);
void hfdea_axi_lines_static_jacobian(const axi_model *am, double *val);

/* The lines' internal variables in the DAE (their nodes' charges):
 *   count   how many (the internal vector's tail), and their pairs
 *   pairs   fill the pairs (row, col) from line_pair0
 *   relaxed the charges of the equilibrium x (r_free: its free residual)
 *   eval    r += the charges in their rows (and -Σ inner in V_e's), gA =
 *           the lines' conduction, jac (pair values from line_pair0) */
hfdea_index hfdea_axi_lines_pair_count(const axi_model *am);
void hfdea_axi_lines_fill_pairs(const axi_model *am, hfdea_index *row, hfdea_index *col);
void hfdea_axi_lines_relaxed(const axi_model *am, const double *r_free, double *q);
void hfdea_axi_lines_eval(const axi_model *am, const double *x, const double *q, double *r,
                          double *gA, double *jac);

/* Joule heating of the lines at x (W). */
double hfdea_axi_lines_power(const axi_model *am, const double *x);

/* The lines' part of the electrodes' work Σ Q_i φ_i beyond Q V_e (J):
 * Σ q_d (φ_d − V_e) of the inner line nodes, Σ q_d φ_d of the outer ones
 * (q: the line charges), so that the stored field energy is −Π_field +
 * Q V_e + this. */
double hfdea_axi_lines_field_work(const axi_model *am, const double *x, const double *q);

/* The far-end potential difference (scaled) of state x. */
double hfdea_axi_lines_far_voltage(const axi_model *am, const double *x);

/* The model's observe and charge operations (model.h). */
int hfdea_axi_observe(hfdea_model *m, const double *x, hfdea_observables *o);
int hfdea_axi_charge(hfdea_model *m, const double *x, double *charge);

#endif
