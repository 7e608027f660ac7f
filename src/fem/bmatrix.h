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

#endif
