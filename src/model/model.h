/* A model: the discrete equilibrium equations of one fiber description
 * (axisymmetric r-z FEM, 1-D long fiber) behind one small interface that the
 * static solver (KINSOL), and later IDA and the small-signal solver, drive.
 *
 * Unknowns are non-dimensional: lengths in units of the wall thickness H,
 * stresses in units of the initial shear modulus mu0, potentials in units of
 * V_ref = H sqrt(mu0 / ε).  Observables are reported in SI.
 *
 * Two global unknowns make the four load cases one pattern:
 *   w   vertical displacement of the bottom end cap (tied dofs)  -- force or length control
 *   V_e potential of the inner electrode (tied dofs)             -- voltage or charge control
 * In "fixed" mode a global unknown's row is replaced by (unknown - target) = 0;
 * the reaction (clamp force, charge) is then read from the free residual.
 */
#ifndef HFDEA_MODEL_H
#define HFDEA_MODEL_H

#include "core/index.h"
#include "hfdea/scenario.h"

/* What is prescribed at one static solve. */
typedef struct hfdea_control {
  int charge_control;  /* 0: prescribe voltage, 1: prescribe inner-electrode charge   */
  double voltage;      /* V (voltage control)                                         */
  double charge;       /* C (charge control)                                          */
  int length_control;  /* 0: hanging mass hangs free, 1: bottom held at `length`      */
  double hanging_mass; /* kg (force control)                                          */
  double length;       /* m, distance between the end caps (length control)          */
  int lines_open;      /* resistive electrodes: 0 (an equilibrium) each electrode is one
                          potential; 1 (the transient's DAE) its nodes' rows are free and
                          their charges internal variables that the lines carry       */
} hfdea_control;

/* Quantities of one state, SI.  "Mid-electrode": the node row nearest the
 * middle of the outer electrode (mid-length for a full or centred one). */
typedef struct hfdea_observables {
  double voltage;               /* V   electrode voltage                          */
  double length;                /* m   distance between the end caps               */
  double inner_radius;          /* m   mid-electrode                                */
  double outer_radius;          /* m   mid-electrode                                */
  double charge;                /* C   on the inner electrode                      */
  double inner_charge_density;  /* C/m^2 current, mid-electrode                    */
  double outer_charge_density;  /* C/m^2 current, mid-electrode (magnitude)        */
  double max_field;             /* V/m max true field                              */
  double clamp_force;           /* N   force the top clamp carries                 */
  double hold_force;            /* N   force holding the bottom cap (length control) */
  double lumen_pressure;        /* Pa  sealed core                                 */
  double bore_volume;           /* m^3 sealed or open: current bore volume          */
  double far_voltage;           /* V   inner minus outer electrode potential at the
                                   end away from the feed (resistive electrodes;
                                   else the electrode voltage)                      */
} hfdea_observables;

typedef struct hfdea_model hfdea_model;

/* The dynamic extension of a model, for the transient DAE (solver/dae.h).
 * "Extended" indices number the static unknowns 0..n-1 and then the internal
 * (viscoelastic) variables n..n+n_internal-1.  All arrays are owned by the model. */
typedef struct hfdea_dynamics {
  const unsigned char *is_displacement; /* n: 1 where the unknown gets a velocity    */
  hfdea_index n_mass;                   /* consistent mass entries (static indices) */
  const hfdea_index *mass_row, *mass_col;
  const double *mass_val;               /* scaled: ρ H²/μ0 ∫ N N R, s²              */
  double w_damping;                     /* drag on w, scaled (s)                    */
  hfdea_index n_internal;               /* Maxwell-branch, Debye-term, line variables */
  hfdea_index n_internal_pairs;         /* Jacobian entries of the internal terms   */
  const hfdea_index *internal_row;      /* extended row, or -1 (skipped entry)      */
  const hfdea_index *internal_col;      /* extended column, or -1                   */
  int charged_internal;                 /* 1: the internal variables carry charge
                                           (Debye terms: internal_charge)          */
  const unsigned char *static_constraint; /* n or NULL: rows that an equilibrium
                                           replaces by a constraint (the nodes of a
                                           resistive electrode: equipotential)     */
  int resistive_electrodes;             /* 1: the far-end potential differs       */
  int maxwell_branches;                 /* 1: Maxwell branches among them (a
                                           viscoelastic wall; messages say so)     */
} hfdea_dynamics;

enum { HFDEA_REACTION_RANGES = 2 }; /* internal ranges the reactions read */

typedef struct hfdea_model_ops {
  const char *name;
  /* The prescribed loads of the next solves. */
  int (*set_control)(hfdea_model *m, const hfdea_control *c);
  /* Unknowns of the reference (undeformed, 0 V) state. */
  void (*reference_state)(const hfdea_model *m, double *x);
  /* Unknowns of the incompressible long-tube deformation: uniform axial
   * stretch lambda_z (the top end held), current radius r² = a² + (R² -
   * A²)/lambda_z, the potential logarithmic in r from `voltage` (V) at the
   * bore to 0 outside, pressures the tube's (axisymmetric model; 0 in the
   * long fiber's).  Where an end is clamped, the axisymmetric model brings
   * the radial displacement to 0 at the clamp over about a wall thickness.
   * A start for Newton far from the reference state; a (m) is the current
   * inner radius.  NULL: none. */
  void (*tube_state)(const hfdea_model *m, double lambda_z, double a, double voltage, double *x);
  /* Residual r(x) of the static equations; > 0 return: inverted element. */
  int (*residual)(hfdea_model *m, const double *x, double *r);
  /* Jacobian dr/dx in CSC on the model's fixed pattern: writes colptr, rowval
   * (always, see SUNMatZero) and values. */
  int (*jacobian)(hfdea_model *m, const double *x, hfdea_index *colptr, hfdea_index *rowval,
                  double *values);
  /* Observables of state x under the current control. */
  int (*observe)(hfdea_model *m, const double *x, hfdea_observables *obs);
  /* The inner electrode's charge (C) of state x, equal to observe's to the
   * last bit but without the other observables (a transient differentiates
   * it for the current at every history row).  NULL: use observe. */
  int (*charge)(hfdea_model *m, const double *x, double *charge);
  /* Dynamic extension under the current control (mass of the hanging load). */
  int (*dynamics)(hfdea_model *m, hfdea_dynamics *d);
  /* Relaxed internal variables A = C̄⁻¹ of state x (n_internal values). */
  int (*internal_relaxed)(hfdea_model *m, const double *x, double *A);
  /* Viscoelastic terms at (x, A): r_static += overstress forces (n), gA =
   * (A - C̄⁻¹)/τ (n_internal), jac = the n_internal_pairs Jacobian values
   * (∂(r_static, gA)/∂(x, A)), or NULL. > 0 return: inverted element. */
  int (*internal_eval)(hfdea_model *m, const double *x, const double *A, double *r_static,
                       double *gA, double *jac);
  /* Energy of the Maxwell branches at (x, A), SI: *stored = Σ ∫ Ψ_v dV (J)
   * and *dissipation = Σ ∫ Ψ_v/τ dV (W), the rate at which the relaxation
   * dissipates (both 0 without branches); the Debye terms' likewise; the
   * resistive electrodes' lines add to *stored their charges' share of the
   * electrodes' work, Σ q_d (φ_d − V_e) (the field energy is then
   * −Π_field + Q V_e + *stored), and to *dissipation their Joule heat.
   * > 0 return: inverted element. */
  int (*internal_energy)(hfdea_model *m, const double *x, const double *A, double *stored,
                         double *dissipation);
  /* The internal variables' part of the inner electrode's charge at (x, A),
   * C: the Debye terms' polarization (the ideal dielectric's is observe's;
   * *charge = 0 without terms).  NULL: none.  > 0 return: inverted element. */
  int (*internal_charge)(hfdea_model *m, const double *x, const double *A, double *charge);
  /* The Maxwell branches' share of the observed reactions at (x, A), SI,
   * added: *clamp_force += the top clamp's, *hold_force += the weight's or
   * the held length's (N); observe gives the elastic and electric share.
   * NULL: the DAE takes the row w of internal_eval (no clamp dofs).
   * > 0 return: inverted element. */
  int (*internal_reactions)(hfdea_model *m, const double *x, const double *A,
                            double *clamp_force, double *hold_force);
  /* The internal variables internal_reactions reads, as at most
   * HFDEA_REACTION_RANGES index ranges [lo, hi) of A (a transient
   * interpolates only those at its history rows); returns their count.
   * NULL: it reads them all. */
  int (*reaction_internal)(const hfdea_model *m, hfdea_index lo[], hfdea_index hi[]);
  /* The transient's static rows: the residual with the wall's viscous rate
   * terms at (x, ẋ) (the Kelvin-Voigt stress in the momentum rows, the bulk
   * viscosity κ τ_b J̇ in the pressure rows), rows' loads and replacements as
   * in residual.  > 0 return: inverted element. */
  int (*rate_residual)(hfdea_model *m, const double *x, const double *xdot, double *r);
  /* Its iteration matrix ∂r/∂x + cj ∂r/∂ẋ on the static pattern (writes
   * colptr, rowval and values as jacobian). */
  int (*rate_jacobian)(hfdea_model *m, const double *x, const double *xdot, double cj,
                       hfdea_index *colptr, hfdea_index *rowval, double *values);
  /* The potential Π(x) whose gradient is the static residual (mass and
   * voltage control): strain energy, -(ε/2)|E|² enthalpy, weights; in J. */
  int (*energy)(hfdea_model *m, const double *x, double *potential);
  void (*destroy)(hfdea_model *m);
} hfdea_model_ops;

/* Common header of every model; implementations embed it first. */
struct hfdea_model {
  const hfdea_model_ops *ops;
  hfdea_index n;            /* unknowns                                 */
  hfdea_index nnz;          /* structural nonzeros of the Jacobian      */
  double length_scale;      /* m   H = B - A                            */
  double stress_scale;      /* Pa  mu0                                  */
  double voltage_scale;     /* V   H sqrt(mu0 / ε)                      */
  double bulk_damping_time; /* s   η_bulk / κ of the wall (0: none)      */
  double wall_damping_time; /* s   Kelvin-Voigt η / μ0 of the wall (0: none) */
  double *unknown_scale;    /* n: typical magnitude of each unknown (KINSOL uscale) */
  unsigned char *is_potential; /* n: 1 for the potentials (φ, V_e), which change
                                  sign with the voltage; the rest is even in it */
  hfdea_index w_index;      /* row/column of w                          */
  hfdea_index ve_index;     /* row/column of V_e                        */
};

/* Create the model the scenario names (axisymmetric or long-fiber).
 *   s     in   validated scenario (read, not kept)
 *   out   out  new model, owned by the caller (hfdea_model_free)
 * Returns HFDEA_OK, HFDEA_ERR_UNSUPPORTED or HFDEA_ERR_MEMORY. */
int hfdea_model_create(const hfdea_scenario *s, hfdea_model **out);

/* Free `*m` (may be NULL) and set it to NULL. */
void hfdea_model_free(hfdea_model **m);

/* The axisymmetric model's structured layout, for solvers that use the mesh's
 * rows (the multigrid prototype of bench/mg): a const view into the model,
 * valid while it lives.  Node (i, j) = i + nodes_r j, i across the wall, j
 * along the fiber (mesh/mesh.h); u_r, u_z, φ on every node, p on the corner
 * nodes (i and j even).  A dof index shared by many nodes is a global unknown
 * (w on the bottom row's u_z, V_e on the bore's φ); one no node holds (the
 * sealed core's pressure) is global too. */
typedef struct hfdea_axi_layout {
  int nr, nz;                       /* elements across the wall and along the fiber */
  int nodes_r, nodes_z;             /* 2 nr + 1 and 2 nz + 1                        */
  const double *Z;                  /* nodes_r nodes_z: reference Z (units of H)    */
  const hfdea_index (*node_dof)[4]; /* node -> dof of u_r, u_z, φ, p; < 0: eliminated */
} hfdea_axi_layout;

/* The layout of an axisymmetric model.
 *   m     in   the model (borrowed)
 *   out   out  the view (pointers into m, not owned)
 * Returns HFDEA_OK, or HFDEA_ERR_UNSUPPORTED for any other model. */
int hfdea_model_axisymmetric_layout(const hfdea_model *m, hfdea_axi_layout *out);

#endif /* HFDEA_MODEL_H */
