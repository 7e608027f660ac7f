/* A sparse column of B = ∂x/∂(local dof): each displacement or potential dof
 * moves at most three of the seven point variables (F, E0). */
#ifndef HFDEA_FEM_BMATRIX_H
#define HFDEA_FEM_BMATRIX_H

enum { HFDEA_BCOL_MAX = 3 };

typedef struct hfdea_bcol {
  int n;                      /* variables this dof moves           */
  int var[HFDEA_BCOL_MAX];    /* their indices (HFDEA_PT_*)         */
  double coef[HFDEA_BCOL_MAX];/* ∂x_var / ∂dof                      */
} hfdea_bcol;

/* The point-to-element pushes every internal-variable kernel makes (Maxwell
 * branches, visco_qp.c; Debye terms, debye_qp.c), written once (bmatrix.c).
 * nloc <= HFDEA_BCOL_MAX_NLOC columns, x the 7 point variables (HFDEA_PT_*). */
enum { HFDEA_BCOL_MAX_NLOC = 27 /* the axisymmetric element's u and φ dofs */ };

/* r[i] += weight Σ_a B[i].coef[a] g[B[i].var[a]]: the element vector of a
 * point gradient g (7 values). */
void hfdea_bcol_gradient(const hfdea_bcol *B, int nloc, const double *g, double weight,
                         double *r);

/* K (nloc x nloc, row-major) += weight Bᵀ H B of a point Hessian H (7 x 7,
 * row-major), through H B first: each column's few coefficients applied
 * once, not a 4-deep loop per dof pair. */
void hfdea_bcol_hessian(const hfdea_bcol *B, int nloc, const double *H, double weight,
                        double *K);

#endif
