/* Continuation over the equilibrium interface: load paths with step
 * cutting, the loaded 0 V reference every strain is measured from, the
 * capacitance probe at 0 V, and the strains of a state.  Written against
 * equilibrium.h only, so it serves the FEM models and the long tube alike. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "equilibrium/equilibrium.h"
#include "hfdea/status.h"

enum { MAX_STEP_CUTS = 12 }; /* halvings of a continuation step before giving up */
/* Voltage probe for the capacitance at 0 V, relative to V_ref (1).  Q(V) is
 * odd, so Q / V of the probe is C(0) to O(probe²): fiber I's C rises by 9e-4
 * from 0 to 250 V, so 1e-4 V_ref (0.76 V) is off by 8e-11.  Smaller probes
 * are no better: the solver's absolute residual tolerance then leaves the
 * probe's potential, which also starts the first voltage level, relatively
 * inexact (~1e-5 at 1e-6 V_ref). */
#define CAPACITANCE_PROBE 1e-4

hfdea_control hfdea_path_at(const hfdea_path *p, double s) {
  hfdea_control c = p->to;
  c.voltage = p->from.voltage + s * (p->to.voltage - p->from.voltage);
  c.charge = p->from.charge + s * (p->to.charge - p->from.charge);
  c.hanging_mass = p->from.hanging_mass + s * (p->to.hanging_mass - p->from.hanging_mass);
  c.length = p->from.length + s * (p->to.length - p->from.length);
  return c;
}

int hfdea_follow(hfdea_equilibrium *eq, const hfdea_path *p, hfdea_observables *obs,
                 double *s_good, double *s_bad, char *why, size_t why_size) {
  double s = 0.0, ds = 1.0;
  int cuts = 0;
  *s_good = 0.0;
  *s_bad = 1.0;
  while (s < 1.0) {
    const double trial = fmin(1.0, s + ds);
    const hfdea_control c = hfdea_path_at(p, trial);
    int rc = hfdea_equilibrium_solve(eq, &c, obs);
    if (rc == HFDEA_OK) {
      s = trial;
      *s_good = s;
      ds *= 2.0;
      continue;
    }
    if (rc != HFDEA_ERR_SOLVER) return rc;
    *s_bad = trial;
    if (why) snprintf(why, why_size, "%s", hfdea_error_message());
    if (++cuts > MAX_STEP_CUTS) return HFDEA_ERR_SOLVER;
    hfdea_error_clear();
    ds *= 0.5;
  }
  return HFDEA_OK;
}

int hfdea_loaded_reference(hfdea_equilibrium *eq, const hfdea_scenario *s,
                           hfdea_reference *ref) {
  hfdea_observables obs;
  double s_good, s_bad;
  char why[512] = "";
  memset(ref, 0, sizeof *ref);
  hfdea_control c0 = {.length = s->geometry.length};
  ref->hanging_mass = s->load.hanging_mass;
  if (s->load.prestretch_given) {
    /* the mass that holds the prescribed prestretch: length control, then
     * read the force on the bottom cap */
    hfdea_path p = {.from = c0, .to = c0};
    p.from.length_control = p.to.length_control = 1;
    p.to.length = s->load.prestretch * s->geometry.length;
    int rc = hfdea_follow(eq, &p, &obs, &s_good, &s_bad, why, sizeof why);
    if (rc != HFDEA_OK)
      HFDEA_ERROR(rc, "could not stretch the fiber to the prestretch %g: %s", s->load.prestretch,
                  why);
    ref->hanging_mass = obs.hold_force / s->load.gravity;
  }
  hfdea_path p = {.from = c0, .to = c0};
  p.from.hanging_mass = s->load.prestretch_given ? ref->hanging_mass : 0.0;
  p.to.hanging_mass = ref->hanging_mass;
  int rc = hfdea_follow(eq, &p, &obs, &s_good, &s_bad, why, sizeof why);
  if (rc == HFDEA_ERR_SOLVER) {
    /* the solver's own frames are summed up in `why`: this message leads */
    hfdea_error_clear();
    HFDEA_ERROR(rc, "no equilibrium under the hanging mass %g kg at 0 V (the loaded state at "
                "t = 0, last converged at %.3g of the mass): %s. Try a smaller "
                "load.hanging_mass (or load.prestretch), or check the material constants",
                ref->hanging_mass, s_good, why);
  }
  if (rc != HFDEA_OK) HFDEA_ERROR(rc, "no equilibrium under the hanging mass %g kg at 0 V: %s",
                                  ref->hanging_mass, why);
  const double stretch = obs.length / s->geometry.length;
  if (!s->load.prestretch_given && stretch > HFDEA_MAX_PRESTRETCH)
    HFDEA_ERROR(HFDEA_ERR_PHYSICS,
                "load.hanging_mass %g kg stretches the fiber %.4g-fold at 0 V, beyond the %g-fold "
                "that load.prestretch allows and any elastomer holds. A bare number is read in kg "
                "(%g means %g kg); for grams write '%g g'", ref->hanging_mass, stretch,
                HFDEA_MAX_PRESTRETCH, ref->hanging_mass, ref->hanging_mass, ref->hanging_mass);
  ref->obs = obs;
  ref->control = p.to;
  if (s->load.fixed_length) {
    ref->control.length_control = 1;
    ref->control.length = obs.length;
  }
  HFDEA_CALL(hfdea_capacitance(eq, &ref->control, &obs, &ref->capacitance));
  return HFDEA_OK;
}

int hfdea_capacitance(hfdea_equilibrium *eq, const hfdea_control *c, const hfdea_observables *o,
                      double *C) {
  if (fabs(o->voltage) > 0.0) {
    *C = o->charge / o->voltage;
    return HFDEA_OK;
  }
  /* at 0 V: a small voltage about the same state (mechanically unchanged to
   * O(probe²)), and back to the state as it was */
  hfdea_control probe = *c;
  probe.charge_control = 0;
  probe.voltage = CAPACITANCE_PROBE * hfdea_equilibrium_voltage_scale(eq);
  hfdea_observables po;
  HFDEA_CALL(hfdea_equilibrium_probe(eq, &probe, &po));
  *C = po.charge / po.voltage;
  return HFDEA_OK;
}

void hfdea_strains(const hfdea_observables *ref, const hfdea_observables *o, double strain[4]) {
  strain[0] = o->length / ref->length - 1.0;
  strain[1] = o->inner_radius / ref->inner_radius - 1.0;
  strain[2] = o->outer_radius / ref->outer_radius - 1.0;
  strain[3] = (o->outer_radius - o->inner_radius) / (ref->outer_radius - ref->inner_radius) - 1.0;
}

