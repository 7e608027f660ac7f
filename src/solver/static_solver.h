/* Static equilibrium of a model with the model's analytic sparse Jacobian
 * and KLU: the first solve factors the Jacobian at its start, and every
 * solve iterates on the kept factors: Newton steps by GMRES preconditioned
 * by them (static_krylov.h), or, for the polished solves a transient or a
 * small-signal study starts from, the modified Newton; where that fails,
 * KINSOL's Newton with line search takes over from the same start
 * (modified, then exact). */
#ifndef HFDEA_STATIC_SOLVER_H
#define HFDEA_STATIC_SOLVER_H

#include "model/model.h"
#include "solver/klu_linsol.h"

typedef struct hfdea_static_stats {
  long newton_iterations;   /* of the last solve                       */
  long newton_iterations_total; /* cumulative                          */
  long residual_evals;      /* cumulative                              */
  long jacobian_evals;      /* cumulative                              */
  double residual_seconds;  /* cumulative wall time in residuals        */
  double jacobian_seconds;  /* cumulative wall time in Jacobians        */
  double solve_seconds;     /* cumulative wall time in KINSol and the
                               final exact step                         */
  double final_residual;    /* max-norm of the residual at the end      */
  long polish_steps;        /* final corrections on the kept factors     */
  long kept_factor_iterations; /* of the modified Newton on the kept
                               factors (cumulative; part of
                               newton_iterations_total)                  */
  long krylov_iterations;   /* GMRES iterations of the Newton steps on the
                               kept factors (each a KLU solve and a
                               residual; cumulative)                      */
  long kept_factor_refreshes; /* fresh factors inside the modified Newton,
                               its contraction being too slow (cumulative) */
  long exact_retries;       /* solves redone by exact Newton after the
                               modified Newton failed (cumulative)      */
  hfdea_klu_stats klu;      /* KLU analyses, factorizations, solves, times */
} hfdea_static_stats;

typedef struct hfdea_static_solver hfdea_static_solver;

/* Create a solver for model `m` (borrowed, must outlive the solver).
 *   out  out  new solver (hfdea_static_solver_free) */
int hfdea_static_solver_create(hfdea_model *m, hfdea_static_solver **out);

/* Solve r(x) = 0 under the model's current control.
 *   x  in/out  initial guess; on HFDEA_OK the solution, else unchanged
 * Returns HFDEA_OK, or HFDEA_ERR_SOLVER (no convergence: message recorded). */
int hfdea_static_solver_solve(hfdea_static_solver *s, double *x);

/* Whether a converged solve is finished by one exact Newton step and
 * corrections down to round-off (default on).  Off, a solve stops where the
 * residual meets the tolerance (max-norm 1e-10): enough for static results,
 * and one Jacobian and one refactorization cheaper per solve; a transient or
 * small-signal study started from the state needs it on.
 *   on  in  nonzero: polish */
void hfdea_static_solver_set_polish(hfdea_static_solver *s, int on);

/* Statistics so far. */
void hfdea_static_solver_stats(const hfdea_static_solver *s, hfdea_static_stats *st);

void hfdea_static_solver_free(hfdea_static_solver **s);

#endif
