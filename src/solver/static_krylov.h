/* Newton–Krylov steps on kept factors (private to the static solver).
 *
 * One Newton step J(x) d = -r(x) solved by GMRES, right-preconditioned by a
 * direct factorization of the Jacobian of an earlier state (the factors KLU
 * keeps), with the products J(x) z taken as directional differences of the
 * residual.  Why: the modified Newton on the same factors is Richardson's
 * iteration on that system and converges linearly, at the stale factors'
 * contraction (0.2-0.5 per iteration on the held fiber, bench/README.md);
 * GMRES pays the same per iteration (one triangular solve and one residual)
 * but removes the few slow modes the stale Jacobian gets wrong in a few
 * iterations, so a level needs no refactorization and about half the solves.
 * The Jacobian is never assembled for the products: a residual costs 1/16 of
 * an assembly (bench/README.md).  Plain arrays of N_Vectors, no SUNDIALS
 * solver: the preconditioner's vectors are kept (flexible-GMRES storage) so
 * the step needs no extra solve at the end. */
#ifndef HFDEA_STATIC_KRYLOV_H
#define HFDEA_STATIC_KRYLOV_H

#include <sundials/sundials_nvector.h>

/* What a step needs from its caller.  Both return 0 on success, > 0 for a
 * recoverable failure (an inverted element), < 0 for an error. */
typedef struct hfdea_nk_ops {
  void *user; /* borrowed, passed to both */
  /* r = r(x).  x in, r out. */
  int (*residual)(void *user, N_Vector x, N_Vector r);
  /* z = P⁻¹ v with the kept factors.  v in (may be overwritten), z out. */
  int (*precondition)(void *user, N_Vector v, N_Vector z);
} hfdea_nk_ops;

typedef struct hfdea_nk hfdea_nk;

/* Workspace for Krylov spaces of up to max_dim vectors like tmpl.
 *   tmpl     in   a vector of the problem's layout (borrowed)
 *   max_dim  in   largest Krylov dimension (>= 1)
 *   out      out  new workspace (hfdea_nk_free) */
int hfdea_nk_create(N_Vector tmpl, int max_dim, hfdea_nk **out);

void hfdea_nk_free(hfdea_nk **k);

/* GMRES for J(x) d = -r, where r = r(x), in the 2-norm of scale ⊙ (·),
 * until the linear residual's norm is below ratio_target times that of r,
 * or the Krylov space is full.
 *   ops      in   residual and preconditioner
 *   x        in   the state (left unchanged)
 *   r        in   r(x)
 *   scale    in   weights of the norm (KINSOL's fscale)
 *   ratio_target in  relative reduction of the linear residual wanted
 *   d        out  the step (the best one in the space built)
 *   its      out  Krylov iterations (= preconditioner solves = residuals)
 *   ratio    out  the linear residual's norm over r's, as GMRES computes it
 * Returns 0, or the first failing ops call's code (d undefined). */
int hfdea_nk_step(hfdea_nk *k, const hfdea_nk_ops *ops, N_Vector x, N_Vector r, N_Vector scale,
                  double ratio_target, N_Vector d, int *its, double *ratio);

#endif
