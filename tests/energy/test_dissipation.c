/* Energy with dissipation: a viscoelastic fiber (the paper's two Maxwell
 * branches) with a damped hanging weight, driven by V = dc + a sin(2πft).
 * Its energy E = ½ vᵀMv + Π(x) + q V_e + Σ∫Ψ_v (kinetic; strain, field
 * enthalpy and gravity; the field term that turns the enthalpy into the
 * stored field energy; the branches' stored energy) changes as the source
 * works and the branches and the drag dissipate:
 *     ∫ V dq  -  [E(t) - E(0)]  =  ∫ (Σ∫Ψ_v/τ + c v²) dt
 * (the wall's own Kelvin-Voigt damping is off: its dissipation is not
 * computed).  Each side comes from different code: the charge and the
 * energies of the states IDA returns, against the dissipation rate of the
 * branches' relaxation (hfdea_visco_qp_energy) and of the drag, integrated
 * by Simpson's rule; they must agree to 100 rtol (rtol = 1e-9), relative
 * to the energy dissipated, at every sample (measured: 3e-8 long-fiber,
 * 2e-8 axisymmetric).  Over the last cycle
 * the loop area ∮ V dq (the source's work, the state nearly back) equals the
 * energy dissipated (to 3e-8), and the transient study's summary
 * (hysteresis.source_work_J, the trapezoid over history.csv rows 1 ms
 * apart) reports the same number to 1e-4 (measured: 2e-6).
 * Both FEM models (the axisymmetric one on a short 2 x 2 mesh), the wall
 * massless so that the weight is the only inertia.  With Debye terms too
 * (long-fiber): E gains their over-polarization energy Σ∫Ψ_D and D their
 * relaxation's 2Ψ_D/τ, q their polarization (docs/dielectric-relaxation.md),
 * each from its own code again.  With resistive electrodes (axisymmetric,
 * core and outer electrode, their line's time ~ the drive's period): E gains
 * the line charges' share of the electrodes' work Σ q_d (φ_d − V_e), D the
 * lines' Joule heat ∫ G φ,z² (docs/resistive-electrodes.md). */
#include <stdlib.h>

#include "check.h"
#include "core/constants.h"
#include "fixtures.h"
#include "frequency/fr_common.h"
#include "hfdea/status.h"
#include "hfdea/study.h"
#include "solver/transient.h"
#include "equilibrium/equilibrium.h"
#include "transient/tr_common.h"
#include "workdir.h"

#define DC 1500.0      /* V   bias                                   */
#define AMP 500.0      /* V   amplitude                              */
#define FREQ 0.5       /* Hz                                         */
#define SAMPLE 1e-3    /* s   between samples (Simpson pairs)         */
#define LINE_SIGMA 3e-8  /* S/m    the core: a line time of ~0.3 s    */
#define LINE_SHEET 1e12  /* ohm/sq the outer electrode, about as slow */
enum { CYCLES = 3 };

static double sine_source(void *ctx, double t) {
  (void)ctx;
  return DC + AMP * sin(2.0 * HFDEA_PI * FREQ * t);
}

/* Energy E and dissipation rate D of the integrator's current state. */
typedef struct sample {
  double t, V, q, E, D;
} sample;

static int take(hfdea_transient *tr, hfdea_model *m, hfdea_index n_int, double c, sample *out) {
  hfdea_transient_observables o;
  double ke = 0.0, pi = 0.0, ve = 0.0, vd = 0.0, t = 0.0;
  const double *y, *yp;
  HFDEA_CALL(hfdea_transient_observe(tr, &o));
  HFDEA_CALL(hfdea_transient_energy(tr, &ke, &pi));
  HFDEA_CALL(hfdea_transient_get_state(tr, &t, &y, &yp));
  /* y = [x | v | A] (no series resistance): A is the tail */
  const double *A = y + hfdea_transient_size(tr) - n_int;
  HFDEA_CALL(m->ops->internal_energy(m, y, A, &ve, &vd));
  *out = (sample){.t = o.time, .V = o.o.voltage, .q = o.o.charge,
                  .E = ke + pi + o.o.charge * o.o.voltage + ve,
                  .D = vd + c * o.mass_velocity * o.mass_velocity};
  return HFDEA_OK;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  for (int run = 0; run < 4; run++) {
    /* runs: long-fiber, axisymmetric, long-fiber with two Debye terms too,
     * axisymmetric with resistive electrodes */
    const int model = run == 1 || run == 3, debye = run == 2, lines = run == 3;
    hfdea_scenario s;
    fixture_fiber1(&s);
    s.model = model ? HFDEA_MODEL_AXISYMMETRIC : HFDEA_MODEL_LONG_FIBER;
    if (model) {
      s.geometry.length = 2e-3;
      s.mesh.axial_elements = 2;
      s.mesh.radial_elements = 2;
    }
    /* the wall's own Kelvin-Voigt damping off, and the wall massless: its
     * microsecond modes would ring undamped (test_energy.c does the same) */
    s.material.wall_damping = 0;
    s.material.density = 0.0;
    s.material.n_branches = 2;
    s.material.branch[0] = (hfdea_maxwell_branch){24.5e3, 1.0};
    s.material.branch[1] = (hfdea_maxwell_branch){8.2e3, 10.0};
    s.load.mass_damping = 0.015;
    if (debye) {
      /* relaxing at the drive's time scale: their loss is a large part */
      s.material.n_debye = 2;
      s.material.debye[0] = (hfdea_debye_term){0.8, 0.3};
      s.material.debye[1] = (hfdea_debye_term){0.4, 3.0};
    }
    if (lines) {
      s.electrodes.core_conductivity = LINE_SIGMA;
      s.electrodes.outer_sheet_resistance = LINE_SHEET;
    }
    const double c = s.load.mass_damping;
    hfdea_equilibrium *eq = NULL;
    hfdea_reference ref;
    hfdea_observables o0;
    CHECK(tr_static(&s, DC, &eq, &ref, &o0) == HFDEA_OK);
    hfdea_model *m = hfdea_equilibrium_model(eq);
    hfdea_dynamics dyn;
    CHECK(m->ops->dynamics(m, &dyn) == HFDEA_OK);
    hfdea_control c0 = ref.control;
    c0.voltage = DC;
    const double rtol = 1e-9;
    hfdea_transient_params prm = {.control = c0, .rtol = rtol, .atol = 1e-13,
                                  .source = sine_source};
    hfdea_transient *tr = NULL;
    CHECK(hfdea_transient_create(m, hfdea_equilibrium_state(eq), 0.0, &prm, &tr) == HFDEA_OK);
    if (!tr) return 1;
    const double t_end = CYCLES / FREQ, t_cycle = t_end - 1.0 / FREQ;
    CHECK(hfdea_transient_set_stop(tr, 2.0 * t_end) == HFDEA_OK);
    const long n = (long)(t_end / SAMPLE + 0.5);
    sample a, b, first, at_cycle = {0};
    CHECK(take(tr, m, dyn.n_internal, c, &a) == HFDEA_OK);
    first = a;
    /* Simpson over each pair of intervals; the source work by the same
     * rule on V dq/dt would need the current, so it is V dq with q's
     * samples, Simpson on the parametrization by t */
    double work = 0.0, diss = 0.0, worst = 0.0, work_cycle = 0.0, diss_cycle = 0.0;
    for (long k = 2; k <= n; k += 2) {
      double t = 0.0;
      sample mid;
      if (hfdea_transient_advance(tr, (k - 1) * SAMPLE, &t) != HFDEA_OK ||
          take(tr, m, dyn.n_internal, c, &mid) != HFDEA_OK ||
          hfdea_transient_advance(tr, k * SAMPLE, &t) != HFDEA_OK ||
          take(tr, m, dyn.n_internal, c, &b) != HFDEA_OK) {
        hfdea_error_print(stderr);
        CHECK(0);
        break;
      }
      /* ∫ V dq = ∫ V q'(t) dt: q' of the quadratic through the three samples */
      const double h = SAMPLE, qa = (-3 * a.q + 4 * mid.q - b.q) / (2 * h),
                   qm = (b.q - a.q) / (2 * h), qb = (a.q - 4 * mid.q + 3 * b.q) / (2 * h);
      const double dw = h / 3.0 * (a.V * qa + 4 * mid.V * qm + b.V * qb);
      const double dd = h / 3.0 * (a.D + 4 * mid.D + b.D);
      work += dw;
      diss += dd;
      if (b.t > t_cycle + 0.5 * h) {
        work_cycle += dw;
        diss_cycle += dd;
      } else {
        at_cycle = b;
      }
      worst = fmax(worst, fabs(work - (b.E - first.E) - diss));
      a = b;
    }
    const double dE_cycle = b.E - at_cycle.E;
    printf("%s%s: over %.0f s, source work %.6e J, energy change %.6e J, dissipated %.6e J; "
           "worst |work - change - dissipated| %.2e J = %.2e of the dissipated\n",
           m->ops->name, debye ? " with Debye terms" : lines ? " with resistive electrodes" : "", t_end, work, b.E - first.E, diss, worst, worst / diss);
    printf("  last cycle: loop area ∮V dq %.6e J, energy change %.2e J, dissipated %.6e J "
           "(%+.2e)\n", work_cycle, dE_cycle, diss_cycle,
           (work_cycle - dE_cycle) / diss_cycle - 1.0);
    CHECK(diss > 0.0);
    CHECK(worst < 1e2 * rtol * diss);
    CHECK_REL(work_cycle - dE_cycle, diss_cycle, 1e2 * rtol, 0.0);
    CHECK(fabs(dE_cycle) < 0.1 * diss_cycle); /* nearly periodic: the loop ~ closed */
    hfdea_transient_free(&tr);
    hfdea_equilibrium_free(&eq);
    if (run) continue;

    /* the transient study's loop over the last cycle, from history.csv */
    s.study = HFDEA_STUDY_TRANSIENT;
    s.protocol = (hfdea_protocol){.type = HFDEA_PROTOCOL_SINE, .dc = DC, .amplitude = AMP,
                                  .frequency = FREQ, .cycles = CYCLES};
    s.output.history_interval = SAMPLE;
    s.output.plots = 0;
    s.solver.rtol = rtol;
    s.solver.atol = 1e-13;
    hfdea_run_options opt = {.output_directory = "study", .quiet = 1};
    CHECK(hfdea_study_run(&s, &opt) == HFDEA_OK);
    const double w_study = fr_summary("study", "hysteresis.source_work_J");
    printf("  transient study: hysteresis.source_work_J %.6e J (%+.2e from this loop's ∮V dq)\n",
           w_study, w_study / work_cycle - 1.0);
    CHECK_REL(w_study, work_cycle, 1e-4, 0.0);
  }
  CHECK_DONE();
}
