/* The long-tube reference solution (docs/physics.md §6): the exact quasi-static
 * equilibrium of an incompressible hollow DEA fiber that is uniform along its
 * axis -- a fast design model (`model: analytic`) and the oracle of the
 * verification tests.
 *
 * Geometry: reference radii A < B; current inner/outer radii a < b; axial
 * stretch λz.  Incompressibility fixes every other radius,
 *     r² = a² + (R² − A²)/λz,   λθ = r/R,   λr = 1/(λθ λz),
 * so the state is (a, λz) plus, for a sealed (liquid-filled, closed) lumen,
 * the lumen pressure P with the bore volume a² λz conserved.
 *
 * Three ways to load it, each with a voltage- or a charge-controlled variant:
 *   force control   the axial force F (hanging weight) is given, λz is solved;
 *   length control  λz is given (held / blocked fiber), F is an output;
 *   charge control  the inner-electrode charge per REFERENCE length Q is
 *                   given instead of V (V is an output): it traces the
 *                   equilibrium curve past the voltage peak (pull-in).
 *
 * The voltage- and force-driven solves follow the quasi-static path from a
 * start state (the `guess`, or the loaded state at V = 0 when guess is NULL)
 * to the requested load by continuation with bounded state increments, so a
 * voltage beyond the electromechanical instability (the fold of V(Q)) is
 * reported as HFDEA_ERR_SOLVER rather than silently answered by a state on a
 * different (snapped-through) branch.
 *
 * Units: SI (any consistent set works).  No allocation, no globals; each call
 * costs some tens of microseconds.
 */
#ifndef HFDEA_ANALYTIC_LONGTUBE_H
#define HFDEA_ANALYTIC_LONGTUBE_H

#include "hfdea/scenario.h"

typedef struct hfdea_longtube_params {
  hfdea_hyperelastic hyper; /* any hyperelastic model (SI moduli)               */
  double A, B;              /* m   reference inner / outer radius, 0 < A < B    */
  double permittivity;      /* F/m ε = ε0 εr                                    */
  int sealed;               /* 0 open lumen (traction-free bore), 1 sealed:
                               incompressible liquid, bore volume a²λz fixed  */
  double sealed_a2lz;       /* m²  the conserved a²λz when sealed; <= 0 means A²
                               (sealed in the reference state -- equal to the
                               value at any loaded 0 V state, which is
                               homogeneous with a²λz = A²)                     */
} hfdea_longtube_params;

typedef struct hfdea_longtube_state {
  double a, b;                  /* m    current inner / outer radius            */
  double lambda_z;              /* 1    axial stretch l/L0                      */
  double voltage;               /* V    inner minus outer electrode potential   */
  double lumen_pressure;        /* Pa   P (sealed; gauge), 0 when open          */
  double axial_force;           /* N    F carried by fiber + lumen (the load)   */
  double axial_stiffness;       /* N    dF/dλz, the electrical control held
                                   fixed: V (voltage solves) or Q (charge
                                   solves); spring rate dF/dl = this / L0    */
  double charge_per_length;     /* C/m  2π ε V / ln(b/a), per CURRENT length    */
  double charge_per_ref_length; /* C/m  λz × charge_per_length (total = × L0)   */
  double inner_charge_density;  /* C/m² ε E(a)                                  */
  double outer_charge_density;  /* C/m² ε E(b)  (inner/outer = b/a)             */
  double max_field;             /* V/m  E(a) = V / (a ln(b/a))                  */
  int newton_iterations;        /* total Newton iterations of the call          */
  int continuation_steps;       /* accepted continuation steps of the call      */
} hfdea_longtube_state;

/* Check the parameters (radii, moduli, permittivity, sealed volume).
 * Returns HFDEA_OK or HFDEA_ERR_INPUT with a message. */
int hfdea_longtube_check(const hfdea_longtube_params *p);

/* Force control, voltage given: solve (a, λz) [open] or (λz, P) [sealed].
 *   p      in   parameters
 *   V      in   V   voltage
 *   F      in   N   axial force (tension > 0), e.g. m g of the hanging mass
 *   guess  in   a converged state of an earlier call with the same params
 *               (its voltage and axial_force are the continuation start), or
 *               NULL: start from the loaded 0 V state
 *   out    out  the equilibrium (may alias guess)
 * Returns HFDEA_OK, HFDEA_ERR_INPUT, or HFDEA_ERR_SOLVER (no equilibrium on
 * the quasi-static path, e.g. past the electromechanical instability). */
int hfdea_longtube_solve_force(const hfdea_longtube_params *p, double V, double F,
                               const hfdea_longtube_state *guess, hfdea_longtube_state *out);

/* Length control, voltage given: λz prescribed; solve a [open] (sealed: a
 * follows from the bore volume, P and F are explicit).  Output F.
 *   lambda_z  in   1  prescribed axial stretch (> 0)
 *   other arguments as hfdea_longtube_solve_force (guess: its voltage and
 *   lambda_z are the continuation start). */
int hfdea_longtube_solve_length(const hfdea_longtube_params *p, double V, double lambda_z,
                                const hfdea_longtube_state *guess, hfdea_longtube_state *out);

/* Force control, charge given: Q = charge per reference length (C/m; the
 * inner-electrode charge is Q L0); V = Q ln(b/a) / (2π ε λz) is an output.
 *   guess  in   its charge_per_ref_length and axial_force start the path, or NULL */
int hfdea_longtube_solve_force_charge(const hfdea_longtube_params *p, double Q, double F,
                                      const hfdea_longtube_state *guess,
                                      hfdea_longtube_state *out);

/* Length control, charge given (Q per reference length, λz prescribed). */
int hfdea_longtube_solve_length_charge(const hfdea_longtube_params *p, double Q,
                                       double lambda_z, const hfdea_longtube_state *guess,
                                       hfdea_longtube_state *out);

#endif /* HFDEA_ANALYTIC_LONGTUBE_H */
