/* The small-signal response of a DAE (solver/dae.h) to a sine on its
 * source: the phasor solves at one frequency, harmonic 1 and the second-
 * order response at 2f.
 *
 * The DAE F(y, ẏ; V_s) = 0 is expanded about an operating point y0 (ẏ0 = 0,
 * V_s = V0).  With phasors in the sine convention,
 * z(t) = Im(Z e^{iωt}) = |Z| sin(ωt + arg Z), for V_s = V0 + a sin ωt:
 *   first order   (J0 + iω J1) Y1 = -a ∂F/∂V
 *   second order  (J0 + 2iω J1) Y2 = (i/4) D²F[Z, Z],  Z = (Y1, iω Y1, a)
 * J0 = ∂F/∂y and J1 = ∂F/∂ẏ are the DAE's exact Jacobians; every frequency
 * is a complex KLU factorization (solver/harmonic.c) that reuses one
 * symbolic analysis.  The second-order forcing is the quadratic part of F
 * along Z, by forward differences of the exact Jacobian: the V² forcing
 * that makes a fiber with no bias respond at 2f only.  Outputs o(y) (the
 * caller's: strains, charge, ...) follow the same expansion:
 *   O1 = Do·Y1,   O2 = Do·Y2 - (i/4) D²o[Y1, Y1]
 * by central differences of o along the real and imaginary parts.
 *
 * Here and not in the frequency study: the study only chooses the
 * frequencies, reduces and writes; the linear algebra of the expansion is
 * the DAE's, and a calibration or a Python caller asks it the same way. */
#ifndef HFDEA_SOLVER_SMALL_SIGNAL_H
#define HFDEA_SOLVER_SMALL_SIGNAL_H

#include <complex.h>

#include "solver/dae.h"
#include "solver/harmonic.h"

/* Outputs of a state at most (the caller's o(y)). */
enum { HFDEA_SS_MAX_OUTPUTS = 16 };

/* The caller's outputs o(y) of a DAE state y (hfdea_dae_size values):
 * n_out values into out.  Returns HFDEA_OK or an error code. */
typedef int (*hfdea_ss_outputs)(void *ctx, const double *y, double *out);

typedef struct hfdea_small_signal hfdea_small_signal;

/* Linearize at the operating point: the DAE's initial state at rest from
 * the static equilibrium x0 under the source held at V0, and factor nothing
 * yet (the symbolic analysis only).
 *   dae        in   the DAE (borrowed: must outlive the solver)
 *   x0         in   static equilibrium at V0 (m->n values, copied)
 *   V0, a      in   the source's bias and the sine's amplitude (V)
 *   n_out      in   1 .. HFDEA_SS_MAX_OUTPUTS
 *   outputs    in   o(y) and its context (borrowed)
 *   out        out  the solver (hfdea_small_signal_free) */
int hfdea_small_signal_create(hfdea_dae *dae, const double *x0, double V0, double a, int n_out,
                              hfdea_ss_outputs outputs, void *ctx, hfdea_small_signal **out);

/* The output phasors of harmonic 1 at ω (rad/s), o1 (n_out values), and of
 * harmonic 2 when o2 is not NULL.  HFDEA_ERR_SOLVER when J0 + iω J1 is
 * singular (ω exactly at an undamped resonance). */
int hfdea_small_signal_at(hfdea_small_signal *ss, double omega, double complex *o1,
                          double complex *o2);

/* The complex solver's counts and times so far. */
void hfdea_small_signal_stats(const hfdea_small_signal *ss, hfdea_harmonic_stats *st);

/* Free `*ss` (may be NULL) and set it to NULL. */
void hfdea_small_signal_free(hfdea_small_signal **ss);

#endif
