/* Energy: without viscosity, wall damping or drag, after a voltage step the
 * kinetic energy of the weight plus the potential Π (strain energy, field
 * enthalpy — the stored field energy minus the source's work at constant
 * voltage — and gravity) stays constant over many periods of the mass
 * oscillation, to a small multiple of the integrator's tolerance.  Both FEM
 * models, massless wall (density 0), so the weight is the only inertia.
 * Also checks that the potential is the residual's primitive: Π(x + h e_i)
 * differences equal the static residual. */
#include <stdlib.h>

#include "check.h"
#include "fixtures.h"
#include "hfdea/status.h"
#include "solver/transient.h"
#include "equilibrium/equilibrium.h"
#include "workdir.h"

/* 1 kV from t = 0 on; the initial state is the loaded equilibrium at 0 V */
static double step_source(void *ctx, double t) {
  (void)ctx;
  (void)t;
  return 1000.0;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  for (int model = 0; model < 2; model++) {
    hfdea_scenario s;
    fixture_fiber1(&s);
    s.model = model ? HFDEA_MODEL_LONG_FIBER : HFDEA_MODEL_AXISYMMETRIC;
    s.geometry.length = 2e-3;
    s.mesh.axial_elements = 2;
    s.material.density = 0.0;
    s.material.wall_damping = 0;
    hfdea_equilibrium *eq = NULL;
    CHECK(hfdea_equilibrium_create(&s, &eq) == HFDEA_OK);
    hfdea_reference ref;
    CHECK(hfdea_loaded_reference(eq, &s, &ref) == HFDEA_OK);
    hfdea_model *m = hfdea_equilibrium_model(eq);
    /* Π is the primitive of the static residual: central differences */
    {
      const double *x = hfdea_equilibrium_state(eq);
      double *xp = malloc(sizeof(double) * (size_t)m->n), *r = malloc(sizeof(double) * (size_t)m->n);
      CHECK(m->ops->set_control(m, &ref.control) == HFDEA_OK);
      hfdea_control c = ref.control;
      c.voltage = 0.0;
      m->ops->set_control(m, &c);
      for (hfdea_index i = 0; i < m->n; i++) xp[i] = x[i] + 0.01 * ((i * 7919) % 13 - 6) / 6.0;
      xp[m->ve_index] = 0.0;
      CHECK(m->ops->residual(m, xp, r) == HFDEA_OK);
      const double H = m->length_scale;
      const double scale = 2.0 * 3.14159265358979323846 * m->stress_scale * H * H * H;
      double worst = 0.0, rmax = 0.0;
      for (hfdea_index i = 0; i < m->n; i++) {
        if (i == m->ve_index) continue; /* voltage control replaces that row */
        const double h = 1e-6, x0 = xp[i];
        double ep, em;
        xp[i] = x0 + h;
        CHECK(m->ops->energy(m, xp, &ep) == HFDEA_OK);
        xp[i] = x0 - h;
        CHECK(m->ops->energy(m, xp, &em) == HFDEA_OK);
        xp[i] = x0;
        worst = fmax(worst, fabs((ep - em) / (2 * h) / scale - r[i]));
        rmax = fmax(rmax, fabs(r[i]));
      }
      printf("%s: |dΠ/dx - r| / max|r| = %.2e\n", m->ops->name, worst / rmax);
      CHECK(worst < 1e-6 * rmax);
      free(xp);
      free(r);
    }
    double drift[2];
    for (int pass = 0; pass < 2; pass++) {
    const double rtol = pass ? 1e-10 : 1e-8;
    hfdea_transient_params prm = {.control = ref.control, .rtol = rtol, .atol = 1e-12,
                                  .source = step_source};
    hfdea_transient *tr = NULL;
    CHECK(hfdea_transient_create(m, hfdea_equilibrium_state(eq), 0.0, &prm, &tr) == HFDEA_OK);
    if (!tr) return 1;
    /* the step at t = 0: the potential and pressure jump, the weight starts at rest */
    double t = 0.0;
    CHECK(hfdea_transient_reinit_jump(tr) == HFDEA_OK);
    CHECK(hfdea_transient_set_stop(tr, 10.0) == HFDEA_OK);
    double ke, pe, etot = 0.0, emin = 1e300, emax = -1e300, ke_max = 0.0;
    const int samples = 400;
    const double t_end = 2.0; /* ~20 periods of the ~10 Hz mass mode */
    for (int k = 1; k <= samples; k++) {
      if (hfdea_transient_advance(tr, t_end * k / samples, &t) != HFDEA_OK ||
          hfdea_transient_energy(tr, &ke, &pe) != HFDEA_OK) {
        hfdea_error_print(stderr);
        CHECK(0);
        break;
      }
      const double e = ke + pe;
      if (k == 1) etot = fabs(e);
      emin = fmin(emin, e);
      emax = fmax(emax, e);
      ke_max = fmax(ke_max, ke);
    }
    hfdea_transient_stats st;
    hfdea_transient_get_stats(tr, &st);
    printf("%s, rtol %.0e: over %.1f s (~20 periods, %ld steps) the energy (%.4e J) varies by "
           "%.3e J = %.2e of it; of the oscillation's %.3e J that is %.2e\n",
           m->ops->name, rtol, t_end, st.steps, etot, emax - emin, (emax - emin) / etot, ke_max,
           (emax - emin) / ke_max);
    CHECK(ke_max > 0.0);
    /* conserved to a small multiple of the tolerance ... */
    CHECK((emax - emin) < 100.0 * rtol * etot);
    drift[pass] = (emax - emin) / ke_max;
    hfdea_transient_free(&tr);
    if (model == 0) { drift[1] = 0.0; break; } /* the 2-D pass at 1e-10 is slow */
    }
    /* ... and what varies is the BDF's numerical damping of the oscillation,
     * which vanishes as the tolerance shrinks */
    if (model == 1) CHECK(drift[1] < 0.1 * drift[0]);
    hfdea_equilibrium_free(&eq);
  }
  CHECK_DONE();
}
