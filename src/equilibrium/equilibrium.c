/* Equilibrium backends: FEM model + KINSOL, or the analytic long tube
 * (equilibrium.h says the interface). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analytic/longtube.h"
#include "core/constants.h"
#include "hfdea/status.h"
#include "material/material.h"
#include "solver/static_solver.h"
#include "equilibrium/equilibrium.h"

/* Accepted states kept for the voltage predictor besides the last one: the
 * start of a level is a polynomial in V² of degree up to this. */
enum { PREDICTOR_HISTORY = 5 };

struct hfdea_equilibrium {
  const hfdea_scenario *scenario;
  /* FEM */
  hfdea_model *model;
  hfdea_static_solver *solver;
  double *x, *x_trial;
  /* the accepted states before x (x_hist[0] the newest) and their voltages,
   * while only the voltage changed: the start of the next voltage level is
   * extrapolated from them (n_hist of them are valid) */
  double *x_hist[PREDICTOR_HISTORY], v_hist[PREDICTOR_HISTORY], v_last;
  int n_hist, have_last; /* have_last: x was solved under c_last, v_last */
  /* the long tube's state mapped onto the model (tube_vector) under the
   * control of x (t_last), of each x_hist (t_hist) and of the next solve
   * (t_trial), and whether it exists: the predictor extrapolates the FEM
   * state's difference from it */
  double *t_last, *t_hist[PREDICTOR_HISTORY], *t_trial;
  int t_last_ok, t_hist_ok[PREDICTOR_HISTORY];
  hfdea_control c_last;
  /* analytic */
  int analytic;
  hfdea_longtube_params tube;
  int tube_start; /* FEM: the first solve may start from the long tube's state */
  hfdea_longtube_state state;
  int have_state;
  long analytic_iterations;
  double voltage_scale;
};

/* The analytic long tube of the scenario (the analytic model itself, and
 * the start of a FEM model's first solve). */
static hfdea_longtube_params tube_params(const hfdea_scenario *s) {
  return (hfdea_longtube_params){.hyper = s->material.hyperelastic,
                                 .A = s->geometry.inner_radius,
                                 .B = s->geometry.outer_radius,
                                 /* relaxed: Debye terms are at rest */
                                 .permittivity = HFDEA_EPSILON0 *
                                                 hfdea_static_relative_permittivity(&s->material),
                                 .sealed = s->core.type == HFDEA_CORE_SEALED,
                                 .sealed_a2lz = 0.0};
}

int hfdea_equilibrium_create(const hfdea_scenario *s, hfdea_equilibrium **out) {
  *out = NULL;
  hfdea_equilibrium *e = calloc(1, sizeof *e);
  if (!e) HFDEA_ERROR(HFDEA_ERR_MEMORY, "equilibrium");
  e->scenario = s;
  e->tube = tube_params(s);
  const int tube_rc = hfdea_longtube_check(&e->tube);
  if (s->model == HFDEA_MODEL_ANALYTIC) {
    e->analytic = 1;
    if (tube_rc != HFDEA_OK) {
      free(e);
      HFDEA_CALL(tube_rc);
    }
    e->voltage_scale = (s->geometry.outer_radius - s->geometry.inner_radius) *
                       sqrt(hfdea_material_mu0(&s->material.hyperelastic) / e->tube.permittivity);
    *out = e;
    return HFDEA_OK;
  }
  if (tube_rc != HFDEA_OK) hfdea_error_clear(); /* no tube start, that is all */
  e->tube_start = tube_rc == HFDEA_OK;
  int rc = hfdea_model_create(s, &e->model);
  if (rc == HFDEA_OK) rc = hfdea_static_solver_create(e->model, &e->solver);
  if (rc == HFDEA_OK) {
    e->x = malloc(sizeof(double) * (size_t)e->model->n);
    e->x_trial = malloc(sizeof(double) * (size_t)e->model->n);
    e->t_last = malloc(sizeof(double) * (size_t)e->model->n);
    e->t_trial = malloc(sizeof(double) * (size_t)e->model->n);
    if (!e->x || !e->x_trial || !e->t_last || !e->t_trial) rc = HFDEA_ERR_MEMORY;
    for (int k = 0; k < PREDICTOR_HISTORY; k++) {
      if (!(e->x_hist[k] = malloc(sizeof(double) * (size_t)e->model->n))) rc = HFDEA_ERR_MEMORY;
      if (!(e->t_hist[k] = malloc(sizeof(double) * (size_t)e->model->n))) rc = HFDEA_ERR_MEMORY;
    }
  }
  if (rc != HFDEA_OK) {
    hfdea_equilibrium_free(&e);
    HFDEA_CALL(rc);
  }
  e->model->ops->reference_state(e->model, e->x);
  e->voltage_scale = e->model->voltage_scale;
  *out = e;
  return HFDEA_OK;
}

void hfdea_equilibrium_set_polish(hfdea_equilibrium *e, int on) {
  if (e->solver) hfdea_static_solver_set_polish(e->solver, on);
}

double hfdea_equilibrium_voltage_scale(const hfdea_equilibrium *e) { return e->voltage_scale; }

/* Wall weight (N): the analytic tube reports the section at mid-length, which
 * carries the mass and half the wall; the clamp carries all of it. */
static double wall_weight(const hfdea_scenario *s) {
  const hfdea_geometry *g = &s->geometry;
  return s->material.density * s->load.gravity * HFDEA_PI *
         (g->outer_radius * g->outer_radius - g->inner_radius * g->inner_radius) * g->length;
}

/* The long tube under control c.
 *   guess  in   an earlier state to continue from, or NULL
 *   st     out  the state */
static int tube_solve(const hfdea_equilibrium *e, const hfdea_control *c,
                      const hfdea_longtube_state *guess, hfdea_longtube_state *st) {
  const hfdea_scenario *s = e->scenario;
  const double L0 = s->geometry.length, Ww = wall_weight(s);
  double F = c->hanging_mass * s->load.gravity + 0.5 * Ww;
  if (s->core.type == HFDEA_CORE_SEALED) /* the liquid hangs on the bottom cap */
    F += s->core.liquid_density * s->load.gravity * HFDEA_PI * s->geometry.inner_radius *
         s->geometry.inner_radius * L0;
  const double lz = c->length / L0, Q = c->charge / L0;
  if (c->charge_control)
    return c->length_control ? hfdea_longtube_solve_length_charge(&e->tube, Q, lz, guess, st)
                             : hfdea_longtube_solve_force_charge(&e->tube, Q, F, guess, st);
  return c->length_control ? hfdea_longtube_solve_length(&e->tube, c->voltage, lz, guess, st)
                           : hfdea_longtube_solve_force(&e->tube, c->voltage, F, guess, st);
}

static int analytic_solve(hfdea_equilibrium *e, const hfdea_control *c, hfdea_observables *o) {
  const hfdea_scenario *s = e->scenario;
  const double L0 = s->geometry.length, Ww = wall_weight(s);
  hfdea_longtube_state st;
  HFDEA_CALL(tube_solve(e, c, e->have_state ? &e->state : NULL, &st));
  e->state = st;
  e->have_state = 1;
  e->analytic_iterations += st.newton_iterations;
  memset(o, 0, sizeof *o);
  o->voltage = st.voltage;
  o->far_voltage = st.voltage; /* ideal electrodes */
  o->length = st.lambda_z * L0;
  o->inner_radius = st.a;
  o->outer_radius = st.b;
  o->charge = st.charge_per_ref_length * L0;
  o->inner_charge_density = st.inner_charge_density;
  o->outer_charge_density = st.outer_charge_density;
  o->max_field = st.max_field;
  o->hold_force = st.axial_force - 0.5 * Ww; /* mass (+ liquid) on the bottom cap */
  o->clamp_force = o->hold_force + Ww;
  o->lumen_pressure = st.lumen_pressure;
  o->bore_volume = HFDEA_PI * st.a * st.a * o->length;
  return HFDEA_OK;
}

/* The new s = V² is extrapolated at most this many times the spread of the
 * states' s values beyond the newest (1). */
#define MAX_EXTRAPOLATION_SPREAD 4.0
/* States whose s differ by less than this fraction of the distance to the
 * new s count as one (1): a 0 V state and the capacitance probe's, say. */
#define MIN_NODE_SEPARATION 1e-3

/* Same control apart from the voltage (voltage control on both). */
static int voltage_only_change(const hfdea_control *a, const hfdea_control *b) {
  return !a->charge_control && !b->charge_control && a->length_control == b->length_control &&
         a->hanging_mass == b->hanging_mass && a->length == b->length;
}

/* Lagrange weights w[k] at t of the nodes t_k (k < n, distinct). */
static void lagrange_weights(const double *tk, int n, double t, double *w) {
  for (int k = 0; k < n; k++) {
    w[k] = 1.0;
    for (int j = 0; j < n; j++)
      if (j != k) w[k] *= (t - tk[j]) / (tk[k] - tk[j]);
  }
}

/* A potential is known only to the solver's absolute tolerance, so its
 * shape ψ = φ / V from a state at |V| below this fraction of the new |V| is
 * used only when no other state has one (1). */
#define MIN_POTENTIAL_FRACTION 1e-3

/* Interpolation nodes among the accepted states (newest first): those whose
 * s is apart from the nodes already taken and, for the potentials
 * (`potential`), whose V is not 0 nor, unless nothing else is, small.
 * Returns how many (at most n_states): their state index and s. */
static int predictor_nodes(const double *vs, int n_states, double V_new, int potential, int *idx,
                           double *sk) {
  const double s_new = V_new * V_new;
  int n = 0;
  for (int pass = 0; pass < 2 && n == 0; pass++)
    for (int k = 0; k < n_states; k++) {
      const double s = vs[k] * vs[k];
      if (potential &&
          (vs[k] == 0.0 || (pass == 0 && fabs(vs[k]) < MIN_POTENTIAL_FRACTION * fabs(V_new))))
        continue;
      int apart = 1;
      for (int j = 0; j < n; j++)
        apart &= fabs(s - sk[j]) > MIN_NODE_SEPARATION * fabs(s_new - sk[j]);
      if (!apart) continue;
      idx[n] = k;
      sk[n++] = s;
    }
  return n;
}

/* The long tube under control c (voltage control), mapped onto the model
 * (model op tube_state) into out.  1 if it exists, 0 if not (charge control,
 * no tube solution, a model without the op). */
static int tube_vector(const hfdea_equilibrium *e, const hfdea_control *c, double *out) {
  if (!e->tube_start || !e->model->ops->tube_state || c->charge_control) return 0;
  hfdea_longtube_state st;
  if (tube_solve(e, c, NULL, &st) != HFDEA_OK) {
    hfdea_error_clear();
    return 0;
  }
  e->model->ops->tube_state(e->model, st.lambda_z, st.a, c->voltage, out);
  return 1;
}

/* Start of a voltage level, extrapolated from the last accepted states
 * (up to 1 + PREDICTOR_HISTORY).  The equations are invariant under V -> -V
 * with the potentials' signs flipped, so the displacements and pressures are
 * smooth functions of s = V² and a potential is V times one: both are
 * extrapolated as polynomials in s (for the potentials through states of
 * nonzero V, so a 0 V state followed by the capacitance probe already gives
 * the field's shape).  What is extrapolated is the difference from the long
 * tube's state under the same control (t_*, when it exists for every state
 * used): near-uniform fibers differ from it by little and smoothly, so the
 * start is close to the answer even with a single earlier state, and the
 * tube's own response to the new voltage comes exactly.  0 if not applicable
 * (then the level starts from the last state). */
static int extrapolated_start(const hfdea_equilibrium *e, const hfdea_control *c, int t_ok,
                              double *xt) {
  if (!e->have_last || !voltage_only_change(c, &e->c_last)) return 0;
  const double *xs[1 + PREDICTOR_HISTORY] = {e->x}, *ts[1 + PREDICTOR_HISTORY] = {e->t_last};
  double vs[1 + PREDICTOR_HISTORY] = {e->v_last};
  int tube = e->t_last_ok;
  for (int k = 0; k < e->n_hist; k++) {
    xs[1 + k] = e->x_hist[k];
    ts[1 + k] = e->t_hist[k];
    vs[1 + k] = e->v_hist[k];
    tube &= e->t_hist_ok[k];
  }
  const int n_states = 1 + e->n_hist;
  const double V = c->voltage, s_new = V * V;
  int ie[1 + PREDICTOR_HISTORY], io[1 + PREDICTOR_HISTORY];
  double se[1 + PREDICTOR_HISTORY], so[1 + PREDICTOR_HISTORY], we[1 + PREDICTOR_HISTORY],
      wo[1 + PREDICTOR_HISTORY];
  const int ne = predictor_nodes(vs, n_states, V, 0, ie, se);
  const int no = predictor_nodes(vs, n_states, V, 1, io, so);
  tube = tube && t_ok;
  if (!tube && ne < 2 && no < 1) return 0;
  /* no far extrapolation beyond the states' spread of s */
  double spread = 0.0;
  for (int k = 1; k < ne; k++) spread = fmax(spread, fabs(se[k] - se[0]));
  if (ne >= 2 && fabs(s_new - se[0]) > MAX_EXTRAPOLATION_SPREAD * spread) return 0;
  lagrange_weights(se, ne, s_new, we);
  lagrange_weights(so, no, s_new, wo);
  for (int k = 0; k < no; k++) wo[k] *= V / vs[io[k]]; /* φ = V ψ(s), ψ_k = φ_k / V_k */
  const hfdea_index n = e->model->n;
  const unsigned char *odd = e->model->is_potential;
  for (hfdea_index i = 0; i < n; i++) {
    const double t_new = tube ? e->t_trial[i] : 0.0;
    double v = t_new;
    if (odd[i] && no == 0) {
      if (!tube) v = xs[0][i]; /* no field shape known: the last state's */
    } else if (odd[i]) {
      for (int k = 0; k < no; k++) v += wo[k] * (xs[io[k]][i] - (tube ? ts[io[k]][i] : 0.0));
    } else {
      for (int k = 0; k < ne; k++) v += we[k] * (xs[ie[k]][i] - (tube ? ts[ie[k]][i] : 0.0));
    }
    xt[i] = v;
  }
  return 1;
}

/* Start of the first solve: the incompressible long tube under the same
 * control, mapped onto the model.  Away from clamped ends and electrode
 * edges it is close to the answer (at 0 V under the hanging mass, the
 * uniform uniaxial stretch is nearly exact), where the reference state is a
 * large deformation away, so Newton needs a few iterations instead of a line
 * search, and its first Jacobian is already the loaded fiber's.  0 if not
 * applicable (then the solve starts from the reference state). */
static int tube_start(const hfdea_equilibrium *e, int t_ok, double *xt) {
  if (e->have_last || !t_ok) return 0;
  memcpy(xt, e->t_trial, sizeof(double) * (size_t)e->model->n);
  return 1;
}

int hfdea_equilibrium_solve(hfdea_equilibrium *e, const hfdea_control *c, hfdea_observables *o) {
  if (e->analytic) return analytic_solve(e, c, o);
  hfdea_model *m = e->model;
  HFDEA_CALL(m->ops->set_control(m, c));
  const size_t bytes = sizeof(double) * (size_t)m->n;
  int rc = HFDEA_ERR_SOLVER;
  /* the long tube under c, once per solve: the start, and kept with the state */
  const int t_ok = tube_vector(e, c, e->t_trial);
  if (extrapolated_start(e, c, t_ok, e->x_trial) || tube_start(e, t_ok, e->x_trial)) {
    e->x_trial[m->ve_index] = c->voltage / m->voltage_scale;
    rc = hfdea_static_solver_solve(e->solver, e->x_trial);
    if (rc == HFDEA_OK) rc = m->ops->observe(m, e->x_trial, o);
    /* not from there: from the last state, exactly as without the predictor,
     * so whether an equilibrium is found does not depend on it */
    if (rc != HFDEA_OK) hfdea_error_clear();
  }
  if (rc != HFDEA_OK) {
    memcpy(e->x_trial, e->x, bytes);
    /* Start the prescribed global unknowns at their targets: continuation
     * from the last state, shifted to the new load. */
    if (!c->charge_control) e->x_trial[m->ve_index] = c->voltage / m->voltage_scale;
    HFDEA_CALL(hfdea_static_solver_solve(e->solver, e->x_trial));
    HFDEA_CALL(m->ops->observe(m, e->x_trial, o));
  }
  if (e->have_last && voltage_only_change(c, &e->c_last)) {
    double *oldest = e->x_hist[PREDICTOR_HISTORY - 1];
    double *oldest_t = e->t_hist[PREDICTOR_HISTORY - 1];
    for (int k = PREDICTOR_HISTORY - 1; k > 0; k--) {
      e->x_hist[k] = e->x_hist[k - 1];
      e->t_hist[k] = e->t_hist[k - 1];
      e->t_hist_ok[k] = e->t_hist_ok[k - 1];
      e->v_hist[k] = e->v_hist[k - 1];
    }
    e->x_hist[0] = oldest;
    memcpy(e->x_hist[0], e->x, bytes);
    e->t_hist[0] = oldest_t;
    memcpy(e->t_hist[0], e->t_last, bytes);
    e->t_hist_ok[0] = e->t_last_ok;
    e->v_hist[0] = e->v_last;
    e->n_hist = e->n_hist < PREDICTOR_HISTORY ? e->n_hist + 1 : PREDICTOR_HISTORY;
  } else {
    e->n_hist = 0;
  }
  memcpy(e->x, e->x_trial, bytes);
  double *t = e->t_last;
  e->t_last = e->t_trial;
  e->t_trial = t;
  e->t_last_ok = t_ok;
  e->v_last = c->voltage;
  e->c_last = *c;
  e->have_last = 1;
  return HFDEA_OK;
}

int hfdea_equilibrium_probe(hfdea_equilibrium *e, const hfdea_control *c, hfdea_observables *o) {
  if (e->analytic) {
    const hfdea_longtube_state saved = e->state;
    const int had = e->have_state;
    const int rc = analytic_solve(e, c, o);
    e->state = saved;
    e->have_state = had;
    return rc;
  }
  if (!e->have_last) HFDEA_ERROR(HFDEA_ERR_INTERNAL, "a probe needs an accepted state");
  const hfdea_control back = e->c_last;
  const int voltage_only = voltage_only_change(c, &back);
  if (!voltage_only) {
    /* the probe's solve drops the history (another control), so its first
     * slot keeps the accepted state to return to */
    memcpy(e->x_hist[0], e->x, sizeof(double) * (size_t)e->model->n);
    memcpy(e->t_hist[0], e->t_last, sizeof(double) * (size_t)e->model->n);
    e->t_hist_ok[0] = e->t_last_ok;
    e->v_hist[0] = e->v_last;
  }
  const int rc = hfdea_equilibrium_solve(e, c, o);
  if (rc != HFDEA_OK) {
    e->model->ops->set_control(e->model, &back); /* the accepted state's loads */
    if (!voltage_only) e->n_hist = 0;              /* its first slot is taken */
    HFDEA_CALL(rc);
  }
  /* The state before the probe is the newest of the history now (a voltage
   * probe's solve pushed it there; under another control it was put there
   * above): swap it back, exactly, not re-solved from the probe's state (7
   * Krylov iterations at 7e4 unknowns); a voltage probe's state takes its
   * place in the history, another control's leaves none. */
  double *x = e->x, *t = e->t_last;
  e->x = e->x_hist[0];
  e->x_hist[0] = x;
  e->t_last = e->t_hist[0];
  e->t_hist[0] = t;
  const int t_ok = e->t_last_ok;
  e->t_last_ok = e->t_hist_ok[0];
  e->t_hist_ok[0] = t_ok;
  const double v = e->v_last;
  e->v_last = e->v_hist[0];
  e->v_hist[0] = v;
  e->c_last = back;
  if (!voltage_only) e->n_hist = 0;
  return e->model->ops->set_control(e->model, &back);
}

void hfdea_equilibrium_get_stats(const hfdea_equilibrium *e, hfdea_equilibrium_stats *st) {
  memset(st, 0, sizeof *st);
  if (e->analytic) {
    st->newton_iterations = e->analytic_iterations;
    return;
  }
  hfdea_static_stats ss;
  hfdea_static_solver_stats(e->solver, &ss);
  st->newton_iterations = ss.newton_iterations_total;
  st->krylov_iterations = ss.krylov_iterations;
  st->residual_evals = ss.residual_evals;
  st->jacobian_evals = ss.jacobian_evals;
  st->residual_seconds = ss.residual_seconds;
  st->jacobian_seconds = ss.jacobian_seconds;
  st->solve_seconds = ss.solve_seconds;
  st->klu = ss.klu;
  st->n_unknowns = (long)e->model->n;
  st->nnz = (long)e->model->nnz;
}

void hfdea_equilibrium_free(hfdea_equilibrium **pe) {
  if (!pe || !*pe) return;
  hfdea_equilibrium *e = *pe;
  hfdea_static_solver_free(&e->solver);
  hfdea_model_free(&e->model);
  free(e->x);
  free(e->x_trial);
  for (int k = 0; k < PREDICTOR_HISTORY; k++) {
    free(e->x_hist[k]);
    free(e->t_hist[k]);
  }
  free(e->t_last);
  free(e->t_trial);
  free(e);
  *pe = NULL;
}

hfdea_model *hfdea_equilibrium_model(hfdea_equilibrium *e) { return e->model; }

const double *hfdea_equilibrium_state(const hfdea_equilibrium *e) { return e->x; }
