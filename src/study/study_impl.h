/* Private to src/study: one "equilibrium" interface over the discrete models
 * (KINSOL on a FEM model) and the analytic long tube, so the static loops
 * are written once. */
#ifndef HFDEA_STUDY_IMPL_H
#define HFDEA_STUDY_IMPL_H

#include "hfdea/scenario.h"
#include "hfdea/study.h"
#include "model/model.h"

typedef struct hfdea_equilibrium hfdea_equilibrium;

typedef struct hfdea_equilibrium_stats {
  long newton_iterations;  /* cumulative */
  long residual_evals;
  long jacobian_evals;
  double residual_seconds, jacobian_seconds, solve_seconds;
  long n_unknowns, nnz;
} hfdea_equilibrium_stats;

/* Create the equilibrium solver of the scenario's model (axisymmetric,
 * long-fiber or analytic). */
int hfdea_equilibrium_create(const hfdea_scenario *s, hfdea_equilibrium **out);

/* Solve under control `c`, starting from the last accepted state.  On success
 * the new state is accepted and its observables written; on failure the last
 * accepted state is kept.  HFDEA_ERR_SOLVER when no equilibrium was found. */
int hfdea_equilibrium_solve(hfdea_equilibrium *e, const hfdea_control *c, hfdea_observables *obs);

/* Voltage scale of the model (V): probes and step sizes are set against it. */
double hfdea_equilibrium_voltage_scale(const hfdea_equilibrium *e);

void hfdea_equilibrium_get_stats(const hfdea_equilibrium *e, hfdea_equilibrium_stats *st);

void hfdea_equilibrium_free(hfdea_equilibrium **e);

/* Static study: every protocol level, steady.csv and summary.json in `dir`. */
int hfdea_study_static(const hfdea_scenario *s, const char *dir, const hfdea_run_options *opt);

#endif
