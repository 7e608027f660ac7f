/* The equilibrium floor: one interface over the discrete models (KINSOL on
 * a FEM model, equilibrium.c) and the analytic long tube, and the
 * continuation on top of it (continuation.c): load paths with step cutting,
 * the loaded 0 V reference, the capacitance probe, strains.  Every study,
 * bench and test that wants an equilibrium uses this header; below it are
 * the models and the solvers, above it the studies.
 *
 * Why a floor of its own: the static, transient and frequency studies, the
 * sweeps and the benches all start from "solve the loaded reference, then
 * follow the control"; written once here, the study files only orchestrate. */
#ifndef HFDEA_EQUILIBRIUM_H
#define HFDEA_EQUILIBRIUM_H

#include <stddef.h>

#include "hfdea/scenario.h"
#include "model/model.h"
#include "solver/klu_linsol.h"

typedef struct hfdea_equilibrium hfdea_equilibrium;

typedef struct hfdea_equilibrium_stats {
  long newton_iterations;  /* cumulative */
  long krylov_iterations;  /* of the Newton–Krylov steps on kept factors */
  long residual_evals;
  long jacobian_evals;
  double residual_seconds, jacobian_seconds, solve_seconds;
  long n_unknowns, nnz;
  hfdea_klu_stats klu;     /* the KLU work inside solve_seconds */
} hfdea_equilibrium_stats;

/* Create the equilibrium solver of the scenario's model (axisymmetric,
 * long-fiber or analytic). */
int hfdea_equilibrium_create(const hfdea_scenario *s, hfdea_equilibrium **out);

/* Solve under control `c`, starting from the last accepted state.  On success
 * the new state is accepted and its observables written; on failure the last
 * accepted state is kept.  HFDEA_ERR_SOLVER when no equilibrium was found. */
int hfdea_equilibrium_solve(hfdea_equilibrium *e, const hfdea_control *c, hfdea_observables *obs);

/* Solve under `c` (a small change of the last accepted control, such as
 * the capacitance probe's voltage) and return to the last accepted state
 * exactly; the probe's state still informs the next solve's start.  On
 * failure the accepted state is kept (HFDEA_ERR_SOLVER). */
int hfdea_equilibrium_probe(hfdea_equilibrium *e, const hfdea_control *c, hfdea_observables *obs);

/* Polish each converged FEM solve to round-off (default on: the transient
 * and frequency studies start from the state); the static study and the
 * benches turn it off (hfdea_static_solver_set_polish). */
void hfdea_equilibrium_set_polish(hfdea_equilibrium *e, int on);

/* Voltage scale of the model (V): probes and step sizes are set against it. */
double hfdea_equilibrium_voltage_scale(const hfdea_equilibrium *e);

void hfdea_equilibrium_get_stats(const hfdea_equilibrium *e, hfdea_equilibrium_stats *st);

void hfdea_equilibrium_free(hfdea_equilibrium **e);

/* ---- shared pieces (common.c) ------------------------------------------- */

/* A one-parameter family of controls: s = 0 is `from`, s = 1 is `to`. */
typedef struct hfdea_path {
  hfdea_control from, to;
} hfdea_path;

hfdea_control hfdea_path_at(const hfdea_path *p, double s);

/* Follow the path from s = 0 to 1, doubling the step after a success and
 * halving it after a failure (at most 12 halvings in a row).
 *   obs     out  observables of the last converged state
 *   s_good  out  last converged parameter (1 on success)
 *   s_bad   out  the failed parameter closest beyond s_good (on failure)
 *   why     out  message of the last failed solve (may be NULL)
 * Returns HFDEA_OK, HFDEA_ERR_SOLVER (the bracket says where), or another error. */
int hfdea_follow(hfdea_equilibrium *eq, const hfdea_path *p, hfdea_observables *obs,
                 double *s_good, double *s_bad, char *why, size_t why_size);

/* The loaded equilibrium at 0 V: the reference of every strain. */
typedef struct hfdea_reference {
  double hanging_mass;     /* kg: given, or solved for from load.prestretch */
  hfdea_observables obs;   /* the loaded 0 V state                           */
  hfdea_control control;   /* its control (length-controlled if fixed_length) */
  double capacitance;      /* F at 0 V                                       */
} hfdea_reference;

/* Solve the reference state of scenario s (the equilibrium ends there). */
int hfdea_loaded_reference(hfdea_equilibrium *eq, const hfdea_scenario *s,
                           hfdea_reference *ref);

/* Capacitance q/V of a converged state; at 0 V from a tiny-voltage probe
 * (the equilibrium is returned to control c). */
int hfdea_capacitance(hfdea_equilibrium *eq, const hfdea_control *c, const hfdea_observables *o,
                      double *C);

/* Axial, inner radial, outer radial and thickness strain relative to ref. */
void hfdea_strains(const hfdea_observables *ref, const hfdea_observables *o, double strain[4]);

/* The FEM model and its current static state (NULL for the analytic model). */
hfdea_model *hfdea_equilibrium_model(hfdea_equilibrium *e);
const double *hfdea_equilibrium_state(const hfdea_equilibrium *e);

#endif
