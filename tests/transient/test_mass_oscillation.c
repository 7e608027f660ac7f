/* Natural frequency of the hanging mass (docs/physics.md §9): after a small
 * voltage jump the elastic fiber (no Maxwell branches, no drag) oscillates
 * about the new static length at f = (1/2π) √(k / (m + m_wall/3)), k = dF/dl
 * the tangent axial stiffness of the static solver at the new level, and the
 * first overshoot is twice the static change.
 *
 * The hanging mass is light (m_wall/m ≈ 0.2) so that the wall's m_wall/3 is
 * ~7 % of the effective mass — a frequency 3 % off if the wall's share were
 * missing, six times the 0.5 % tolerance; the same frequency without it is
 * printed.  Long-fiber model (lumped m + m_wall/3 on w); then the
 * axisymmetric model with sliding ends, whose consistent wall mass must give
 * the same effective mass.  For the continuous rod with end mass the exact
 * frequency obeys x tan x = m_wall/m (x = ωL/c): Rayleigh's m_wall/3 is off by
 * (m_wall/m)²/90 ≈ 5e-4 — within the tolerance, so the 2-D model passes only
 * if its consistent mass matrix carries the wall's inertia right.  A sharper
 * check holds the 2-D frequency to the rod's (times √(1 - ζ²)) within 1.5e-4:
 * the consistent mass must reproduce that 5e-4 departure from m_wall/3.
 *
 * The wall's own damping stays on (material.wall_damping): ζ = ω τ_v/2 with
 * τ_v = B √(ρ/μ0) shifts the frequency by ζ²/2 (< 1e-4) and lowers the first
 * overshoot by ≈ πζ/2; the measured decrement is printed and the overshoot
 * check allows 2 %. */
#include "check.h"
#include "fixtures.h"
#include "tr_common.h"
#include "workdir.h"

typedef struct osc_result {
  double f_meas, f_pred, f_nowall, f_rod, overshoot_ratio, zeta, k, dl_static;
  int periods;
} osc_result;

static int oscillation(hfdea_scenario *s, double V1, osc_result *res) {
  hfdea_equilibrium *eq_s = NULL, *eq_t = NULL;
  hfdea_reference ref, ref_t;
  hfdea_observables o1, o0;
  /* static: the state at the new level, and k there */
  HFDEA_CALL(tr_static(s, V1, &eq_s, &ref, &o1));
  const double l0 = ref.obs.length, l1 = o1.length;
  HFDEA_CALL(tr_axial_stiffness(eq_s, ref.hanging_mass, V1, l1, 1e-5, &res->k));
  const double mw = tr_wall_mass(s), m = ref.hanging_mass;
  const double M = m + mw / 3.0;
  res->f_pred = sqrt(res->k / M) / (2.0 * TR_PI);
  res->f_nowall = sqrt(res->k / m) / (2.0 * TR_PI);
  res->dl_static = l1 - l0;
  /* continuous rod (stiffness k, mass m_wall) with end mass m: x tan x = m_wall/m,
   * ω = x √(k/m_wall); bisection on (0, π/2) */
  const double beta = mw / m;
  double lo = 0.0, hi = 0.5 * TR_PI - 1e-12;
  for (int it = 0; it < 200; it++) {
    const double x = 0.5 * (lo + hi);
    if (x * tan(x) > beta) hi = x;
    else lo = x;
  }
  res->f_rod = 0.5 * (lo + hi) * sqrt(res->k / mw) / (2.0 * TR_PI);
  /* transient: the 0 V loaded state, jump to V1 */
  HFDEA_CALL(tr_static(s, 0.0, &eq_t, &ref_t, &o0));
  const double T = 1.0 / res->f_pred;
  const int periods = 6;
  tr_step st = {.V0 = 0.0, .V1 = V1, .rise = 0.0};
  tr_history h;
  HFDEA_CALL(tr_run_step(eq_t, &ref_t.control, &st, 1e-9, 1e-12, 0.0, (periods + 0.25) * T,
                         T / 400.0, &h));
  /* zero crossings of l - l1 */
  double tc[64];
  const int nc = tr_crossings(h.t, h.length, h.n, l1, 0.0, tc, 64);
  res->periods = (nc - 1) / 2;
  res->f_meas = nc >= 3 ? (nc - 1) / (2.0 * (tc[nc - 1] - tc[0])) : 0.0;
  /* first overshoot: the maximum of l - l0 over the first period */
  int i_end = 0;
  while (i_end < h.n && h.t[i_end] < T) i_end++;
  double *d = calloc((size_t)h.n + 1, sizeof(double));
  for (int i = 0; i < h.n; i++) d[i] = h.length[i] - l0;
  const double sign = res->dl_static > 0.0 ? 1.0 : -1.0;
  const double peak1 = tr_extremum(d, 1, i_end, sign, NULL);
  res->overshoot_ratio = peak1 / res->dl_static;
  /* decrement from the first and last peaks of l - l1 */
  int i_last0 = 0;
  while (i_last0 < h.n && h.t[i_last0] < (periods - 1) * T) i_last0++;
  for (int i = 0; i < h.n; i++) d[i] = h.length[i] - l1;
  const double a1 = tr_extremum(d, 1, i_end, sign, NULL);
  const double an = tr_extremum(d, i_last0, h.n, sign, NULL);
  res->zeta = log(a1 / an) / (2.0 * TR_PI * (periods - 1));
  printf("  %s: m %.3e kg, m_wall %.3e kg, k %.6e N/m, static dl %.6e m (strain %.3e)\n",
         hfdea_model_name(s->model), m, mw, res->k, res->dl_static, res->dl_static / l0);
  printf("  f measured %.6f Hz over %d periods, predicted (m + m_wall/3) %.6f Hz, "
         "rel. diff %+.2e; without the wall's mass %.6f Hz (%+.2e)\n",
         res->f_meas, res->periods, res->f_pred, res->f_meas / res->f_pred - 1.0, res->f_nowall,
         res->f_nowall / res->f_pred - 1.0);
  if (s->model == HFDEA_MODEL_AXISYMMETRIC)
    printf("  continuous rod with end mass (x tan x = m_wall/m): %.6f Hz (%+.2e from m_wall/3); "
           "damped sqrt(1 - zeta^2) f_rod: measured rel. diff %+.2e\n",
           res->f_rod, res->f_rod / res->f_pred - 1.0,
           res->f_meas / (res->f_rod * sqrt(1.0 - res->zeta * res->zeta)) - 1.0);
  printf("  first overshoot / static change %.5f (want 2), decrement zeta %.2e "
         "(damped prediction %.5f)\n",
         res->overshoot_ratio, res->zeta, 1.0 + exp(-TR_PI * res->zeta));
  printf("  integration: %ld steps, %.2f s wall, %d samples\n", h.stats.steps, h.wall_seconds,
         h.n);
  free(d);
  tr_history_free(&h);
  hfdea_equilibrium_free(&eq_s);
  hfdea_equilibrium_free(&eq_t);
  return HFDEA_OK;
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  const double t0 = hfdea_wall_clock();
  hfdea_scenario s;
  osc_result r;
  /* long-fiber: fiber I, 20 mm */
  fixture_long_fiber1(&s);
  s.load.hanging_mass = 1.0e-5;
  s.load.mass_damping = 0.0;
  CHECK(oscillation(&s, 200.0, &r) == HFDEA_OK);
  CHECK_REL(r.f_meas, r.f_pred, 5e-3, 0.0);
  CHECK_REL(r.overshoot_ratio, 2.0, 2e-2, 0.0);
  CHECK(r.periods >= 5);
  CHECK(fabs(r.f_nowall / r.f_pred - 1.0) > 4 * 5e-3); /* the check sees the wall's mass */
  /* axisymmetric, sliding ends, full electrodes: 16 mm, m_wall/m = 0.22 */
  fixture_fiber1(&s);
  s.model = HFDEA_MODEL_AXISYMMETRIC;
  s.geometry.length = 16e-3;
  s.mesh.radial_elements = 2;
  s.mesh.axial_elements = 8;
  s.load.hanging_mass = 8.0e-6;
  s.load.mass_damping = 0.0;
  CHECK(oscillation(&s, 200.0, &r) == HFDEA_OK);
  CHECK_REL(r.f_meas, r.f_pred, 5e-3, 0.0);
  CHECK_REL(r.overshoot_ratio, 2.0, 2e-2, 0.0);
  CHECK(r.periods >= 5);
  CHECK(fabs(r.f_nowall / r.f_pred - 1.0) > 4 * 5e-3);
  /* sharper: the consistent mass reproduces the continuous rod's (m_wall/m)²/90
   * departure from Rayleigh's m_wall/3 (here 4.8e-4) to 1.5e-4 */
  CHECK_REL(r.f_meas, r.f_rod * sqrt(1.0 - r.zeta * r.zeta), 1.5e-4, 0.0);
  printf("total %.2f s\n", hfdea_wall_clock() - t0);
  CHECK_DONE();
}
