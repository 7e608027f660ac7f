/* Standard-linear-solid creep (docs/physics.md §4, §9): a neo-Hookean fiber (μ0)
 * with one Maxwell branch (G, τ) of the same form, a tiny hanging mass with
 * near-critical drag, a small voltage jump.  After the fast mass transient
 * the length creeps as l∞ − l(t) ∝ exp(−t/τ_r), τ_r = τ (μ0 + G)/μ0 in the
 * small-strain limit: the electrostatic stress acts as a (nearly) constant
 * stress step on a spring μ0 in parallel with a Maxwell arm (G, τ).  l∞ is
 * the KINSOL static state at the new voltage (branches relaxed).  τ_r is
 * fitted from ln(l∞ − l) by least squares over 0.1 .. 3 τ_r and must agree to
 * 1 %; the residual of the straight-line fit shows the exponential is clean.
 *
 * Neglected, each below 1 %:
 *  - finite strain: the prestrain of the 1 mg mass and half the wall weight
 *    is ~4e-5 and the step's strain ~5e-5, so the moduli about the loaded
 *    state differ from μ0, G by O(strain) ~ 1e-4;
 *  - electrostatic softening: the Maxwell stress grows as the wall thins, a
 *    negative stiffness ~ (V/V_ref)² ≈ 1e-3 of μ0 (V = 250 V, V_ref =
 *    H √(μ0/ε) ≈ 7.5 kV) that shifts τ_r by ~ G/(μ0+G) · 1e-3;
 *  - drag and inertia: the dashpot c on the mass in parallel with the solid
 *    lengthens the slow time constant by c/k∞ (k∞ the relaxed stiffness):
 *    c is set to 2 √(k0 M) (critical for the instantaneous stiffness k0 ≈
 *    2 k∞), so c/k∞ = 2 √(2 M/k∞) ≈ 2 ms against τ_r = 1 s, 2e-3 — the
 *    prediction includes this first-order term and prints it; inertia adds
 *    O((M/k) / τ_r²) ~ 1e-6;
 *  - the wall's own Kelvin-Voigt damping (τ_v ≈ 2e-5 s): a dashpot c_v/k ~
 *    τ_v, relative 2e-5. */
#include "check.h"
#include "fixtures.h"
#include "tr_common.h"
#include "workdir.h"

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const double t0 = hfdea_wall_clock();
  hfdea_scenario s;
  fixture_fiber1(&s);
  fixture_set_hyper(&s, HFDEA_HYPER_NEO_HOOKEAN);
  const double mu0 = s.material.hyperelastic.mu;
  s.model = HFDEA_MODEL_LONG_FIBER;
  s.mesh.radial_elements = 4;
  s.load.hanging_mass = 1.0e-6;
  const double G = mu0, tau = 0.5;
  s.material.n_branches = 1;
  s.material.branch[0] = (hfdea_maxwell_branch){G, tau};
  const double V1 = 250.0;
  const double tau_r = tau * (mu0 + G) / mu0;

  /* relaxed stiffness and the drag */
  hfdea_equilibrium *eq_s = NULL, *eq_t = NULL;
  hfdea_reference ref, ref_t;
  hfdea_observables o1, o0;
  CHECK(tr_static(&s, V1, &eq_s, &ref, &o1) == HFDEA_OK);
  double k_inf = 0.0;
  CHECK(tr_axial_stiffness(eq_s, ref.hanging_mass, V1, o1.length, 1e-5, &k_inf) == HFDEA_OK);
  const double M = ref.hanging_mass + tr_wall_mass(&s) / 3.0;
  const double k0 = k_inf * (mu0 + G) / mu0;
  s.load.mass_damping = 2.0 * sqrt(k0 * M);
  const double c_over_k = s.load.mass_damping / k_inf;
  const double tau_r_drag = tau_r + c_over_k;
  const double l0 = ref.obs.length, l_inf = o1.length;
  printf("G/mu0 %.3g, tau %.3g s: tau_r = tau (mu0+G)/mu0 = %.6g s; drag c %.3e N s/m, "
         "c/k_inf %.3e s (prediction with drag %.6g s)\n",
         G / mu0, tau, tau_r, s.load.mass_damping, c_over_k, tau_r_drag);
  printf("static: l0 %.9e m, l_inf %.9e m, creep strain total %.3e\n", l0, l_inf,
         l_inf / l0 - 1.0);

  /* transient: jump 0 -> V1 at t = 0 from the relaxed 0 V state */
  CHECK(tr_static(&s, 0.0, &eq_t, &ref_t, &o0) == HFDEA_OK);
  tr_step st = {.V0 = 0.0, .V1 = V1, .rise = 0.0};
  tr_history h;
  const double t_end = 3.2 * tau_r;
  CHECK(tr_run_step(eq_t, &ref_t.control, &st, 1e-9, 1e-13, 0.0, t_end, tau_r / 200.0, &h) ==
        HFDEA_OK);
  /* least squares ln(l_inf - l) = a - t / tau_fit over [0.1, 3] tau_r */
  double S = 0, St = 0, Sy = 0, Stt = 0, Sty = 0;
  int np = 0;
  for (int i = 0; i < h.n; i++) {
    if (h.t[i] < 0.1 * tau_r || h.t[i] > 3.0 * tau_r) continue;
    const double d = l_inf - h.length[i];
    CHECK(d > 0.0);
    if (d <= 0.0) break;
    const double y = log(d);
    S += 1;
    St += h.t[i];
    Sy += y;
    Stt += h.t[i] * h.t[i];
    Sty += h.t[i] * y;
    np++;
  }
  const double slope = (S * Sty - St * Sy) / (S * Stt - St * St);
  const double icpt = (Sy - slope * St) / S;
  const double tau_fit = -1.0 / slope;
  double max_res = 0.0;
  for (int i = 0; i < h.n; i++) {
    if (h.t[i] < 0.1 * tau_r || h.t[i] > 3.0 * tau_r) continue;
    max_res = fmax(max_res, fabs(log(l_inf - h.length[i]) - (icpt + slope * h.t[i])));
  }
  /* instantaneous and creep parts: the jump goes to l0 + dl (μ0/(μ0+G)) */
  const double dl_inf = l_inf - l0;
  const double dl_inst = l_inf - exp(icpt) - l0;
  printf("fit over %d samples: tau_fit %.6g s, rel. to tau_r %+.3e, to the drag-corrected "
         "%+.3e; max |ln residual| %.2e\n",
         np, tau_fit, tau_fit / tau_r - 1.0, tau_fit / tau_r_drag - 1.0, max_res);
  printf("instantaneous part of the change %.5f (small strain: mu0/(mu0+G) = %.5f)\n",
         dl_inst / dl_inf, mu0 / (mu0 + G));
  printf("end: l_inf - l(t_end) = %.3e of the change; %ld steps, %.2f s integration\n",
         (l_inf - h.length[h.n - 1]) / dl_inf, h.stats.steps, h.wall_seconds);
  CHECK_REL(tau_fit, tau_r, 1e-2, 0.0);
  CHECK_REL(tau_fit, tau_r_drag, 3e-3, 0.0); /* the first-order drag term included */
  CHECK(max_res < 1e-2);
  CHECK_REL(dl_inst / dl_inf, mu0 / (mu0 + G), 1e-2, 0.0);
  tr_history_free(&h);
  hfdea_equilibrium_free(&eq_s);
  hfdea_equilibrium_free(&eq_t);
  printf("total %.2f s\n", hfdea_wall_clock() - t0);
  CHECK_DONE();
}
